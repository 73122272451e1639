# Domain dialogue tree of the lunar habitat (iMETRO sample stowage): questions specific to
# manipulating samples next to astronauts.  Asked after the general tree, for models whose
# `domain` is lunar_habitat.  Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: lunar_habitat
domain: lunar_habitat
description: Lunar-habitat questions about samples, astronauts and the arm on its rail.
questions:
  - id: lunar_sample_slips
    trigger: always
    applies_if: {states: [sample]}
    text: >-
      What happens if the sample slips out of the gripper while the arm carries it? Is a
      dropped sample a state of the model, and is it unsafe for the task?

  - id: lunar_crew_awareness
    trigger: always
    applies_if: {agents: [human]}
    text: >-
      Does the crew know when the arm is about to move? Should {robot} announce its motions
      or ask an astronaut before it moves?
