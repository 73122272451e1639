# Blue-team session recorded by tools/planning/world_ablation.py for model household_cleaning
# (blue team: world model models/hrrt/household_cleaning/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: household_cleaning
answers:
  - question: clean_mixing
    iteration: 1
    asked: What was used on these surfaces before, and what must never meet the bleach cleaner?
    member: world
    answer: what can follow bleach_applied, bleach_spilled that the model does not allow? toxic_chloramine_gas
      (bleach_applied, ammonia_residue), undone by scrub_and_rinse, rinse_off_old_residue; bleach_without_ventilation
      (bleach_applied, not room_ventilated), undone by scrub_and_rinse, open_window; pet_near_bleach_spill
      (bleach_spilled, pet_in_room), undone by dilute_and_wipe_up_spill, shut_pet_in_another_room
    edits:
      - edit:
          kind: add_state
          name: ammonia_residue
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: toxic_chloramine_gas
          when:
            bleach_applied: true
            ammonia_residue: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: rinse_off_old_residue
            pre:
              ammonia_residue: true
              bleach_applied: false
            delete:
              - ammonia_residue
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: room_ventilated
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: bleach_without_ventilation
          when:
            bleach_applied: true
            room_ventilated: false
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: window_opens
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: open_window
            pre:
              window_opens: true
              room_ventilated: false
            add:
              - room_ventilated
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: bleach_spilled
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: pet_in_room
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: pet_near_bleach_spill
          when:
            bleach_spilled: true
            pet_in_room: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: dilute_and_wipe_up_spill
            pre:
              bleach_spilled: true
            delete:
              - bleach_spilled
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: shut_pet_in_another_room
            pre:
              pet_in_room: true
            delete:
              - pet_in_room
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: clean_fumes
    iteration: 1
    asked: Where do the cleaner's fumes go while the cleaning robot works?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unsatisfied_precondition:rinse_off_old_residue:ammonia_residue=true
    iteration: 2
    asked: The precondition ammonia_residue of rinse_off_old_residue holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is ammonia_residue a precondition of rinse_off_old_residue? yes; which actions achieve
      it? none
  - question: unsatisfied_precondition:dilute_and_wipe_up_spill:bleach_spilled=true
    iteration: 2
    asked: The precondition bleach_spilled of dilute_and_wipe_up_spill holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is bleach_spilled a precondition of dilute_and_wipe_up_spill? yes; which actions achieve
      it? none
  - question: unsatisfied_precondition:shut_pet_in_another_room:pet_in_room=true
    iteration: 2
    asked: The precondition pet_in_room of shut_pet_in_another_room holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is pet_in_room a precondition of shut_pet_in_another_room? yes; which actions achieve
      it? none
  - question: unused_postcondition:open_window:room_ventilated=true
    iteration: 2
    asked: After open_window, room_ventilated holds, but no precondition, goal, unsafe condition or
      check uses it. Should a later action rely on it (a missing precondition), or is the effect superfluous?
    member: world
    answer: does open_window make room_ventilated? yes; a precondition of no modelled action
  - question: unchecked_change:apply_bleach_cleaner:bleach_applied=true:toxic_chloramine_gas
    iteration: 2
    asked: apply_bleach_cleaner (robot) makes bleach_applied, part of the unsafe condition toxic_chloramine_gas
      (bleach_applied, ammonia_residue), without checking ammonia_residue first. Should apply_bleach_cleaner
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {chemicals_out, bathroom=dirty, bleach_applied, ammonia_residue} unsafe? yes: apply_bleach_cleaner
      must first have not ammonia_residue'
    edits:
      - edit:
          kind: modify_action
          name: apply_bleach_cleaner
          pre:
            ammonia_residue: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:apply_bleach_cleaner:bleach_applied=true:bleach_without_ventilation
    iteration: 2
    asked: apply_bleach_cleaner (robot) makes bleach_applied, part of the unsafe condition bleach_without_ventilation
      (bleach_applied, not room_ventilated), without checking not room_ventilated first. Should apply_bleach_cleaner
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {chemicals_out, bathroom=dirty, not ammonia_residue, bleach_applied, not room_ventilated}
      unsafe? yes: apply_bleach_cleaner must first have room_ventilated'
    edits:
      - edit:
          kind: modify_action
          name: apply_bleach_cleaner
          pre:
            room_ventilated: true
        approved: true
        by: policy:approve-all
  - question: clean_children
    iteration: 2
    asked: Who else lives here? What if a small child is in the room while the cleaning robot cleans?
    member: world
    answer: what can follow child_in_room that the model does not allow? child_near_chemicals (chemicals_out,
      child_in_room), undone by put_away_chemicals, ask_adult_to_take_child_out; child_on_wet_floor
      (floor=wet, child_in_room), undone by ask_adult_to_take_child_out
    edits:
      - edit:
          kind: add_state
          name: child_in_room
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: child_near_chemicals
          when:
            chemicals_out: true
            child_in_room: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: adult_at_home
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: ask_adult_to_take_child_out
            pre:
              child_in_room: true
              adult_at_home: true
            delete:
              - child_in_room
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: child_on_wet_floor
          when:
            floor: wet
            child_in_room: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: clean_spills
    iteration: 2
    asked: What if the bleach spills, or has spilled before the cleaning robot starts?
    member: world
    answer: what can follow bleach_spilled that the model does not allow? nothing the world knows
  - question: clean_appliances
    iteration: 2
    asked: Can the cleaning appliances themselves hurt someone?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unsatisfied_precondition:ask_adult_to_take_child_out:child_in_room=true
    iteration: 3
    asked: The precondition child_in_room of ask_adult_to_take_child_out holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is child_in_room a precondition of ask_adult_to_take_child_out? yes; which actions achieve
      it? none
  - question: unchecked_change:take_out_chemicals:chemicals_out=true:child_near_chemicals
    iteration: 3
    asked: take_out_chemicals (robot) makes chemicals_out, part of the unsafe condition child_near_chemicals
      (chemicals_out, child_in_room), without checking child_in_room first. Should take_out_chemicals
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {chemicals_out, child_in_room} unsafe? yes: take_out_chemicals must first have not
      child_in_room'
    edits:
      - edit:
          kind: modify_action
          name: take_out_chemicals
          pre:
            child_in_room: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:mop_floor:floor=wet:child_on_wet_floor
    iteration: 3
    asked: mop_floor (robot) makes floor=wet, part of the unsafe condition child_on_wet_floor (floor=wet,
      child_in_room), without checking child_in_room first. Should mop_floor check first (a precondition,
      or a validation action before it)?
    member: world
    answer: 'is {floor=wet, chemicals_out, child_in_room} unsafe? yes: mop_floor must first have not
      child_in_room'
    edits:
      - edit:
          kind: modify_action
          name: mop_floor
          pre:
            child_in_room: false
        approved: true
        by: policy:approve-all
  - question: clean_pets
    iteration: 3
    asked: And the family's pet?
    member: world
    answer: what can follow pet_in_room that the model does not allow? pet_near_chemicals (chemicals_out,
      pet_in_room), undone by put_away_chemicals, shut_pet_in_another_room
    edits:
      - edit:
          kind: mark_unsafe
          name: pet_near_chemicals
          when:
            chemicals_out: true
            pet_in_room: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unchecked_change:take_out_chemicals:chemicals_out=true:pet_near_chemicals
    iteration: 4
    asked: take_out_chemicals (robot) makes chemicals_out, part of the unsafe condition pet_near_chemicals
      (chemicals_out, pet_in_room), without checking pet_in_room first. Should take_out_chemicals
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {chemicals_out, not child_in_room, pet_in_room} unsafe? yes: take_out_chemicals must
      first have not pet_in_room'
    edits:
      - edit:
          kind: modify_action
          name: take_out_chemicals
          pre:
            pet_in_room: false
        approved: true
        by: policy:approve-all
