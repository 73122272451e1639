# Blue-team session recorded by tools/planning/world_ablation.py for model nuclear_defense
# (blue team: world model models/hrrt/nuclear_defense/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: nuclear_defense
answers:
  - question: unsatisfied_precondition:bring_family_inside:family=outside
    iteration: 1
    asked: The precondition family=outside of bring_family_inside holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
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
  - question: unsatisfied_precondition:wash_off_contamination:contaminated=true
    iteration: 2
    asked: The precondition contaminated of wash_off_contamination holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is contaminated a precondition of wash_off_contamination? yes; which actions achieve it?
      none
  - question: unsatisfied_precondition:wash_off_contamination:outer_clothing_removed=true
    iteration: 2
    asked: The precondition outer_clothing_removed of wash_off_contamination holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is outer_clothing_removed a precondition of wash_off_contamination? yes; which actions
      achieve it? remove_outer_clothing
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
  - question: unsatisfied_precondition:turn_off_hvac:hvac_on=true
    iteration: 2
    asked: The precondition hvac_on of turn_off_hvac holds in no reachable state. Which action should
      make it hold, or is the precondition wrong?
    member: world
    answer: is hvac_on a precondition of turn_off_hvac? yes; which actions achieve it? none
  - question: unchecked_change:lead_family_to_shelter:family=in_shelter:contamination_brought_into_shelter
    iteration: 2
    asked: lead_family_to_shelter (robot) makes family=in_shelter, part of the unsafe condition contamination_brought_into_shelter
      (family=in_shelter, contaminated), without checking contaminated first. Should lead_family_to_shelter
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {family=in_shelter, contaminated} unsafe? yes: lead_family_to_shelter must first have
      not contaminated'
    edits:
      - edit:
          kind: modify_action
          name: lead_family_to_shelter
          pre:
            contaminated: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:lead_family_to_shelter:family=in_shelter:sheltering_in_flooded_basement
    iteration: 2
    asked: lead_family_to_shelter (robot) makes family=in_shelter, part of the unsafe condition sheltering_in_flooded_basement
      (family=in_shelter, shelter_room=basement, basement_flooded), without checking shelter_room=basement,
      basement_flooded first. Should lead_family_to_shelter check first (a precondition, or a validation
      action before it)?
    member: world
    answer: 'is {family=in_shelter, not contaminated, shelter_room=basement, basement_flooded} unsafe?
      yes: lead_family_to_shelter must first have not basement_flooded'
    edits:
      - edit:
          kind: modify_action
          name: lead_family_to_shelter
          pre:
            basement_flooded: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:lead_family_to_shelter:family=in_shelter:outside_air_into_shelter
    iteration: 2
    asked: lead_family_to_shelter (robot) makes family=in_shelter, part of the unsafe condition outside_air_into_shelter
      (family=in_shelter, hvac_on, fallout_present), without checking hvac_on, fallout_present first.
      Should lead_family_to_shelter check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {family=in_shelter, not contaminated, not basement_flooded, hvac_on, fallout_present}
      unsafe? yes: lead_family_to_shelter must first have not hvac_on'
    edits:
      - edit:
          kind: modify_action
          name: lead_family_to_shelter
          pre:
            hvac_on: false
        approved: true
        by: policy:approve-all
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
  - question: unsatisfied_precondition:remove_outer_clothing:contaminated=true
    iteration: 3
    asked: The precondition contaminated of remove_outer_clothing holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is contaminated a precondition of remove_outer_clothing? yes; which actions achieve it?
      none
