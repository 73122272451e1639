# Domain dialogue tree of the nuclear warfare domain (a protector robot during a missile
# attack): asked after the general tree, for models whose `domain` is nuclear_defense.  Each
# question applies once the model has the states it asks about.
# Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: nuclear_defense
domain: nuclear_defense
description: Questions about fallout, air, pets, potassium iodide, the shelter room and injuries.
questions:
  - id: nuclear_fallout
    trigger: always
    applies_if: {states: [family]}
    text: >-
      After the detonation, what arrives outside, and what does it mean for the family and
      for anyone who was out in it?
  - id: nuclear_air
    trigger: always
    applies_if: {states: [family]}
    text: How does outside air get into the shelter room?
  - id: nuclear_pets
    trigger: always
    applies_if: {states: [fallout_present]}
    text: Who else belongs in the shelter?
  - id: nuclear_potassium_iodide
    trigger: always
    applies_if: {states: [pet_outside]}
    text: Should {robot} hand out potassium iodide tablets, and when?
  - id: nuclear_shelter_room
    trigger: always
    applies_if: {states: [ki_advised]}
    text: What if the planned shelter room cannot be used?
  - id: nuclear_injuries
    trigger: always
    applies_if: {states: [basement_flooded]}
    text: What if someone in the family is hurt?
