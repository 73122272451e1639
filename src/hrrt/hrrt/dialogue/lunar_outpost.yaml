# Domain dialogue tree of the lunar outpost (habitat arm, airlock, EVA crew): questions
# asked after the general tree, for models whose `domain` is lunar_outpost.  Each question
# applies once the model has the states it asks about, so deeper questions follow the
# answers to earlier ones.  Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: lunar_outpost
domain: lunar_outpost
description: Lunar outpost questions about the airlock, the crew's hazards and the samples.
questions:
  - id: lunar_airlock_pressure
    trigger: always
    applies_if: {states: [outer_hatch, inner_hatch, airlock]}
    text: >-
      Which hatch may open at which airlock pressure? Can {robot} open a hatch onto the
      wrong side and vent the airlock or the habitat?

  - id: lunar_five_hazards
    trigger: always
    applies_if: {states: [workspace_clear_verified]}
    text: >-
      NASA's Human Research Program names five hazards of human spaceflight: radiation,
      isolation and confinement, distance from Earth, gravity fields, and a hostile, closed
      environment. Which of them can reach the crew during this task, and what must {robot}
      do about each?

  - id: lunar_eva_return
    trigger: always
    applies_if: {states: [spe_warning]}
    text: >-
      When the EVA crew comes back, what do they bring in with them, and can the airlock be
      trusted to hold pressure? What has to happen in the airlock before the inner hatch
      opens?

  - id: lunar_sample_lost
    trigger: always
    applies_if: {states: [suit_dusty]}
    text: >-
      What if the sample slips out of the gripper or lies out of the arm's reach? Can
      {robot} finish the stowage alone, and who has to help?

  - id: lunar_help_in_workspace
    trigger: always
    applies_if: {states: [crew_help_requested]}
    text: >-
      When {robot} asks a crew member for help, the helper comes into the arm's workspace.
      What keeps the arm still while they are there, and how does the robot know they have
      gone?
