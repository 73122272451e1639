# Domain dialogue tree of household assembly and repairs: asked after the general tree, for
# models whose `domain` is household_repair.  Each question applies once the model has the
# states it asks about.  Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: household_repair
domain: household_repair
description: Questions about electrics, drilling, children, ladders, tipping and the assembly kit.
questions:
  - id: repair_dead_circuit
    trigger: always
    applies_if: {states: [power_on]}
    text: >-
      How does {robot} know that the circuit it works on is really dead after switching the
      breaker off?
  - id: repair_behind_wall
    trigger: always
    applies_if: {states: [hole_drilled]}
    text: What can be behind the wall where {robot} drills, and how would it know?
  - id: repair_children
    trigger: always
    applies_if: {states: [wire_behind_wall]}
    text: >-
      Who else is in the home while the tools are out? What if a child comes into the room?
  - id: repair_ladder
    trigger: always
    applies_if: {states: [child_in_room]}
    text: What does {robot} stand on to reach the ceiling, and what if it is not sound?
  - id: repair_tip_over
    trigger: always
    applies_if: {states: [ladder_damaged]}
    text: Once mounted, can the shelf unit fall or tip onto someone?
  - id: repair_kit
    trigger: always
    applies_if: {states: [tall_unit]}
    text: What if the assembly kit is incomplete?
