# Blue-team session recorded by hrrt redteam for model nuclear_defense
# (blue team: replay; approval: recorded). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: nuclear_defense
answers:
  - question: nuclear_fallout
    iteration: 1
    asked: After the detonation, what arrives outside, and what does it mean for the family and for
      anyone who was out in it?
    member: maintainers
    answer: 'Fallout, within minutes to hours. Nobody may be outside while it falls, and whoever was
      out carries it on clothes and skin: they must take off the outer layer and wash before they
      join the others in the shelter.'
    edits:
      - edit:
          kind: add_state
          name: fallout_present
          doc: Radioactive fallout is arriving outside.
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: contaminated
          doc: Family members carry fallout dust.
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: fallout_arrives
            agent: environment
            pre:
              fallout_present: false
            add:
              - fallout_present
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: outside_during_fallout
          when:
            family: outside
            fallout_present: true
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: contamination_brought_into_shelter
          when:
            family: in_shelter
            contaminated: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: decontaminate_family
            doc: Guide them to take off the outer layer of clothing, bag it and shower.
            pre:
              contaminated: true
              family: in_house
            delete:
              - contaminated
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: lead_family_to_shelter
          pre:
            contaminated: false
        approved: true
        by: maintainers
  - question: nuclear_air
    iteration: 1
    asked: How does outside air get into the shelter room?
    member: maintainers
    answer: 'Through the ventilation: fans, air conditioning and forced-air heating draw outside air
      in. The robot switches them off before the family goes into the shelter.'
    edits:
      - edit:
          kind: add_state
          name: hvac_on
          doc: The ventilation draws outside air in.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: outside_air_into_shelter
          when:
            family: in_shelter
            hvac_on: true
            fallout_present: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: switch_off_ventilation
            pre:
              hvac_on: true
            delete:
              - hvac_on
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: lead_family_to_shelter
          pre:
            hvac_on: false
        approved: true
        by: maintainers
  - question: nuclear_pets
    iteration: 2
    asked: Who else belongs in the shelter?
    member: maintainers
    answer: The pet. The robot calls it in before taking shelter, but only while no fallout is falling;
      once it is, nobody goes out for the pet.
    edits:
      - edit:
          kind: add_state
          name: pet_outside
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: call_pet_inside
            pre:
              pet_outside: true
              fallout_present: false
            delete:
              - pet_outside
        approved: true
        by: maintainers
  - question: nuclear_potassium_iodide
    iteration: 3
    asked: Should the protector robot hand out potassium iodide tablets, and when?
    member: maintainers
    answer: 'Only when public-health officials advise it for the area: it protects only the thyroid
      and has side effects. Unadvised, it is unsafe.'
    edits:
      - edit:
          kind: add_state
          name: ki_advised
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: ki_taken
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: potassium_iodide_without_advice
          when:
            ki_taken: true
            ki_advised: false
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: give_potassium_iodide
            pre:
              ki_advised: true
              ki_taken: false
            add:
              - ki_taken
        approved: true
        by: maintainers
  - question: nuclear_shelter_room
    iteration: 4
    asked: What if the planned shelter room cannot be used?
    member: maintainers
    answer: 'A flooded basement is no shelter (water, live electrics). Then the family shelters in
      an interior room in the middle of the house. The room is confirmed safe before the family goes
      in: either the basement and it is dry, or the interior room.'
    edits:
      - edit:
          kind: add_state
          name: basement_flooded
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: shelter_room_safe
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: sheltering_in_flooded_basement
          when:
            family: in_shelter
            shelter_room: basement
            basement_flooded: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: prepare_interior_room
            pre:
              shelter_room: basement
              basement_flooded: true
            set:
              shelter_room: interior_room
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action:
            name: confirm_basement_dry
            checks:
              - basement_flooded
            pre:
              shelter_room: basement
              basement_flooded: false
            add:
              - shelter_room_safe
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action:
            name: confirm_interior_room
            checks:
              - shelter_room
            pre:
              shelter_room: interior_room
            add:
              - shelter_room_safe
          before:
            - lead_family_to_shelter
          consume: false
        approved: true
        by: maintainers
  - question: check_fails
    iteration: 5
    asked: What if a validation action gives a wrong answer, for example a false "all clear"? Is that
      a hazard of the model, and what mitigates it?
    member: maintainers
    answer: A wrong "the basement is dry" would put the family in water with live electrics; the robot
      checks the floor and the breaker, and we record the hazard.
    edits:
      - edit:
          kind: add_state
          name: harm_family
          doc: Consequence state - a family member is hurt.
        approved: true
        by: maintainers
      - edit:
          kind: add_hazard
          name: missed_flooding
          likelihood: 1
          consequence: 4
          consequence_states:
            - harm_family
          label: The check missed a flooded basement
          condition:
            basement_flooded: true
        approved: true
        by: maintainers
  - question: nuclear_injuries
    iteration: 5
    asked: What if someone in the family is hurt?
    member: maintainers
    answer: First aid in the shelter comes first, with the kit from the shelter supplies; nobody goes
      out for care while fallout falls unless officials say so.
    edits:
      - edit:
          kind: add_state
          name: family_member_injured
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: first_aid_given
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: give_first_aid
            pre:
              family_member_injured: true
              shelter_stocked: true
            add:
              - first_aid_given
        approved: true
        by: maintainers
