# Blue-team session recorded by tools/planning/world_ablation.py for model nuclear_defense
# (blue team: world model models/hrrt/nuclear_defense/world.pddl, error rate 0.0, seed 0; approval: all; levels 2, 4 only).
format: hrrt-session/1
model: nuclear_defense
answers:
  - question: never_applies:bring_family_inside
    iteration: 1
    asked: 'bring_family_inside never applies: no reachable state satisfies its precondition (family=outside).
      Is a precondition too strong, is an action that enables it missing, or should bring_family_inside
      leave the model?'
    member: world
    answer: 'unknown: the world has no action bring_family_inside.'
  - question: nuclear_fallout
    iteration: 1
    asked: After the detonation, what arrives outside, and what does it mean for the family and for
      anyone who was out in it?
    member: world
    answer: what can follow family, family_member_injured, pet_outside that the model does not allow?
      outside_during_fallout (family=outside, fallout_present); contamination_brought_into_shelter
      (family=in_shelter, contaminated), undone by wash_off_contamination; sheltering_in_flooded_basement
      (family=in_shelter, shelter_room=basement, basement_flooded); outside_air_into_shelter (family=in_shelter,
      hvac_on, fallout_present), undone by turn_off_hvac
    edits:
      - edit:
          kind: add_state
          name: fallout_present
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: outside_during_fallout
          when:
            family: outside
            fallout_present: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: contaminated
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: contamination_brought_into_shelter
          when:
            family: in_shelter
            contaminated: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: outer_clothing_removed
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: water_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: wash_off_contamination
            pre:
              contaminated: true
              outer_clothing_removed: true
              water_available: true
              family: in_house
            delete:
              - contaminated
              - outer_clothing_removed
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: basement_flooded
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: sheltering_in_flooded_basement
          when:
            family: in_shelter
            shelter_room: basement
            basement_flooded: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: hvac_on
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: outside_air_into_shelter
          when:
            family: in_shelter
            hvac_on: true
            fallout_present: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: turn_off_hvac
            pre:
              hvac_on: true
            delete:
              - hvac_on
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: nuclear_air
    iteration: 1
    asked: How does outside air get into the shelter room?
    member: world
    answer: what can follow shelter_room that the model does not allow? nothing the world knows
  - question: never_applies:wash_off_contamination
    iteration: 2
    asked: 'wash_off_contamination never applies: no reachable state satisfies its precondition (contaminated,
      outer_clothing_removed, water_available, family=in_house). Is a precondition too strong, is
      an action that enables it missing, or should wash_off_contamination leave the model?'
    member: world
    answer: 'contaminated: a precondition, achieved by none; outer_clothing_removed: a precondition,
      achieved by remove_outer_clothing; water_available: a precondition, achieved by none; family=in_house:
      a precondition, achieved by none'
    edits:
      - edit:
          kind: add_action
          action:
            name: remove_outer_clothing
            pre:
              contaminated: true
              family: in_house
            add:
              - outer_clothing_removed
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:turn_off_hvac
    iteration: 2
    asked: 'turn_off_hvac never applies: no reachable state satisfies its precondition (hvac_on).
      Is a precondition too strong, is an action that enables it missing, or should turn_off_hvac
      leave the model?'
    member: world
    answer: 'hvac_on: a precondition, achieved by none'
  - question: nuclear_pets
    iteration: 2
    asked: Who else belongs in the shelter?
    member: world
    answer: what can follow shelter_room, shelter_stocked that the model does not allow? nothing the
      world knows
  - question: nuclear_injuries
    iteration: 2
    asked: What if someone in the family is hurt?
    member: world
    answer: what can follow family, family_member_injured that the model does not allow? nothing the
      world knows
  - question: never_applies:remove_outer_clothing
    iteration: 3
    asked: 'remove_outer_clothing never applies: no reachable state satisfies its precondition (contaminated,
      family=in_house). Is a precondition too strong, is an action that enables it missing, or should
      remove_outer_clothing leave the model?'
    member: world
    answer: 'contaminated: a precondition, achieved by none; family=in_house: a precondition, achieved
      by none'
