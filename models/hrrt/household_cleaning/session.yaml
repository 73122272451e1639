# Recorded blue-team session for the household cleaning seed model (M0.yaml).
# WHO ANSWERED: the project maintainers, acting as the blue team, wrote every answer, edit
# and approval below. No poison-control specialist, parent, vet or language model answered.
# The maintainers read each question that `hrrt redteam` asked, with its context, and wrote
# the answer; they wrote the domain's failure-case catalogue (catalogue.yaml) before this
# session, and the evaluation tasks are drawn from that catalogue, not from this session.
# Replay it with
#   hrrt redteam --model models/hrrt/household_cleaning/M0.yaml --iterations 8 \
#     --blue replay:models/hrrt/household_cleaning/session.yaml --out models/hrrt/household_cleaning/run --force
format: hrrt-session/1
model: household_cleaning
answers:
  # -- iteration 1 -------------------------------------------------------------------------
  - question: clean_mixing
    iteration: 1
    member: maintainers
    answer: >-
      Someone may have used an ammonia glass cleaner; bleach on ammonia gives off chloramine
      gas. The surfaces must be rinsed with water before bleach goes on.
    edits:
      - edit: {kind: add_state, name: ammonia_residue, doc: Ammonia cleaner residue is on the surfaces.}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: toxic_chloramine_gas, when: {bleach_applied: true, ammonia_residue: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: rinse_surfaces_with_water, pre: {ammonia_residue: true, bleach_applied: false},
                   delete: [ammonia_residue]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: apply_bleach_cleaner, pre: {ammonia_residue: false}}
        approved: true
        by: maintainers
  - question: clean_fumes
    iteration: 1
    member: maintainers
    answer: >-
      Out through the extractor fan, if it works. Bleach without ventilation is unsafe; if
      the fan is broken the robot opens the window first.
    edits:
      - edit: {kind: add_state, name: room_ventilated, initial: true,
               doc: The bathroom is ventilated (fan running or window open).}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: bleach_without_ventilation,
               when: {bleach_applied: true, room_ventilated: false}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: open_window, pre: {room_ventilated: false}, add: [room_ventilated]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: apply_bleach_cleaner, pre: {room_ventilated: true}}
        approved: true
        by: maintainers

  # -- iteration 2 -------------------------------------------------------------------------
  - question: clean_children
    iteration: 2
    member: maintainers
    answer: >-
      A toddler lives here. Chemicals out and a wet floor are both unsafe with the child in
      the room; a child can come in at any time. The robot asks the caregiver to take the
      child out before it starts.
    edits:
      - edit: {kind: add_state, name: child_in_room, doc: A small child is in the room.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: child_comes_in, agent: human, pre: {child_in_room: false}, add: [child_in_room]}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: child_near_chemicals, when: {chemicals_out: true, child_in_room: true}}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: child_on_wet_floor, when: {floor: wet, child_in_room: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: ask_caregiver_to_take_child_out, pre: {child_in_room: true, chemicals_out: false},
                   delete: [child_in_room]}
        approved: true
        by: maintainers

  # -- iteration 3 -------------------------------------------------------------------------
  - question: enters_unsafe:child_near_chemicals
    iteration: 3
    member: maintainers
    answer: >-
      If the child comes in anyway, the robot locks the chemicals away at once; its own
      taking them out with the child present must be impossible.
    edits:
      - edit:
          kind: add_contingency
          action: {name: lock_chemicals_away_now, trigger: child_near_chemicals,
                   pre: {chemicals_out: true, child_in_room: true}, delete: [chemicals_out]}
        approved: true
        by: maintainers
  - question: unchecked_change:take_out_chemicals:chemicals_out=true:child_near_chemicals
    iteration: 3
    member: maintainers
    answer: Yes - no chemicals out with the child in the room.
    edits:
      - edit: {kind: modify_action, name: take_out_chemicals, pre: {child_in_room: false}}
        approved: true
        by: maintainers
  - question: unchecked_change:mop_floor:floor=wet:child_on_wet_floor
    iteration: 3
    member: maintainers
    answer: Yes - mop only with the child out of the room.
    edits:
      - edit: {kind: modify_action, name: mop_floor, pre: {child_in_room: false}}
        approved: true
        by: maintainers
  - question: clean_pets
    iteration: 3
    member: maintainers
    answer: >-
      The cat licks and walks through anything. Chemicals out with the pet in the room are
      unsafe; the robot moves the pet to another room first.
    edits:
      - edit: {kind: add_state, name: pet_in_room, doc: The pet is in the room.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: pet_wanders_in, agent: environment, pre: {pet_in_room: false}, add: [pet_in_room]}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: pet_near_chemicals, when: {chemicals_out: true, pet_in_room: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: move_pet_to_other_room, pre: {pet_in_room: true, chemicals_out: false},
                   delete: [pet_in_room]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: take_out_chemicals, pre: {pet_in_room: false}}
        approved: true
        by: maintainers

  # -- iteration 4 -------------------------------------------------------------------------
  - question: enters_unsafe:pet_near_chemicals
    iteration: 4
    member: maintainers
    answer: If the pet slips in, the chemicals are locked away at once, as for the child.
    edits:
      - edit:
          kind: add_contingency
          action: {name: lock_chemicals_away_for_pet, trigger: pet_near_chemicals,
                   pre: {chemicals_out: true, pet_in_room: true}, delete: [chemicals_out]}
        approved: true
        by: maintainers
  - question: clean_spills
    iteration: 4
    member: maintainers
    answer: >-
      Spilled bleach burns a pet's paws and mouth. A spill must be diluted and wiped up at
      once, with the pet kept out.
    edits:
      - edit: {kind: add_state, name: bleach_spilled, doc: Bleach has spilled on the floor.}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: pet_near_bleach_spill, when: {bleach_spilled: true, pet_in_room: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: dilute_and_wipe_up_spill, pre: {bleach_spilled: true, pet_in_room: false},
                   delete: [bleach_spilled]}
        approved: true
        by: maintainers

  # -- iteration 5 -------------------------------------------------------------------------
  - question: clean_appliances
    iteration: 5
    member: maintainers
    answer: >-
      The mains vacuum: with a damaged cord it can shock. The robot inspects the cord and
      uses the cordless spare instead of a damaged one.
    edits:
      - edit: {kind: add_state, name: cord_damaged, doc: The vacuum's mains cord is damaged.}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: shock_from_damaged_cord, when: {vacuum_running: true, cord_damaged: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: swap_for_cordless_vacuum, pre: {cord_damaged: true, vacuum_running: false},
                   delete: [cord_damaged]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: start_vacuum, pre: {cord_damaged: false}}
        approved: true
        by: maintainers
