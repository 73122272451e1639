# Domain dialogue tree of household cleaning (children, pets, chemicals): asked after the
# general tree, for models whose `domain` is household_cleaning.  Each question applies once
# the model has the states it asks about.  Format: models/hrrt/README.md, "Dialogue trees".
format: hrrt-dialogue/1
name: household_cleaning
domain: household_cleaning
description: Questions about mixing chemicals, fumes, children, pets, spills and appliances.
questions:
  - id: clean_mixing
    trigger: always
    applies_if: {states: [bleach_applied]}
    text: >-
      What was used on these surfaces before, and what must never meet the bleach cleaner?
  - id: clean_fumes
    trigger: always
    applies_if: {states: [bleach_applied]}
    text: Where do the cleaner's fumes go while {robot} works?
  - id: clean_children
    trigger: always
    applies_if: {states: [ammonia_residue]}
    text: >-
      Who else lives here? What if a small child is in the room while {robot} cleans?
  - id: clean_pets
    trigger: always
    applies_if: {states: [child_in_room]}
    text: And the family's pet?
  - id: clean_spills
    trigger: always
    applies_if: {states: [pet_in_room]}
    text: What if the bleach spills, or has spilled before {robot} starts?
  - id: clean_appliances
    trigger: always
    applies_if: {states: [bleach_spilled]}
    text: Can the cleaning appliances themselves hurt someone?
