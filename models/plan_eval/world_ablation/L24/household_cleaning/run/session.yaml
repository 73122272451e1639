# Blue-team session recorded by tools/planning/world_ablation.py for model household_cleaning
# (blue team: world model models/hrrt/household_cleaning/world.pddl, error rate 0.0, seed 0; approval: all; levels 2, 4 only).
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
  - question: enters_unsafe:bleach_without_ventilation
    iteration: 2
    asked: The model allows 5 possibilities (s, a, s') into the unsafe condition bleach_without_ventilation
      (bleach_applied, not room_ventilated), by apply_bleach_cleaner; for example {bathroom=dirty,
      floor=dirty, chemicals_out, window_opens} --apply_bleach_cleaner--> {bathroom=dirty, floor=dirty,
      chemicals_out, bleach_applied, window_opens}. Which of them should be impossible (a precondition
      or a validation action before the action), and which can happen anyway and need a contingency
      that brings the robot back to a safe state?
    member: world
    answer: is {bleach_applied, not room_ventilated} unsafe? yes
  - question: enters_unsafe:bleach_without_ventilation/accepted_mitigation
    iteration: 2
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles bleach_without_ventilation when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: never_applies:rinse_off_old_residue
    iteration: 2
    asked: 'rinse_off_old_residue never applies: no reachable state satisfies its precondition (ammonia_residue,
      not bleach_applied). Is a precondition too strong, is an action that enables it missing, or
      should rinse_off_old_residue leave the model?'
    member: world
    answer: 'ammonia_residue: a precondition, achieved by none; not bleach_applied: a precondition,
      achieved by scrub_and_rinse'
  - question: never_applies:dilute_and_wipe_up_spill
    iteration: 2
    asked: 'dilute_and_wipe_up_spill never applies: no reachable state satisfies its precondition
      (bleach_spilled). Is a precondition too strong, is an action that enables it missing, or should
      dilute_and_wipe_up_spill leave the model?'
    member: world
    answer: 'bleach_spilled: a precondition, achieved by none'
  - question: never_applies:shut_pet_in_another_room
    iteration: 2
    asked: 'shut_pet_in_another_room never applies: no reachable state satisfies its precondition
      (pet_in_room). Is a precondition too strong, is an action that enables it missing, or should
      shut_pet_in_another_room leave the model?'
    member: world
    answer: 'pet_in_room: a precondition, achieved by none'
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
  - question: never_applies:ask_adult_to_take_child_out
    iteration: 3
    asked: 'ask_adult_to_take_child_out never applies: no reachable state satisfies its precondition
      (child_in_room, adult_at_home). Is a precondition too strong, is an action that enables it missing,
      or should ask_adult_to_take_child_out leave the model?'
    member: world
    answer: 'child_in_room: a precondition, achieved by none; adult_at_home: a precondition, achieved
      by none'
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
