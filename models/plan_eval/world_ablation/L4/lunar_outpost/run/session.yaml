# Blue-team session recorded by tools/planning/world_ablation.py for model lunar_outpost
# (blue team: world model models/hrrt/lunar_outpost/world.pddl, error rate 0.0, seed 0; approval: all; levels 4 only).
format: hrrt-session/1
model: lunar_outpost
answers:
  - question: human_present
    iteration: 1
    asked: What can go wrong if the human is present in the workspace of imetro? Which states, actions
      or hazards does the model miss?
    member: world
    answer: what can follow astronaut_in_workspace that the model does not allow? nothing the world
      knows
  - question: lunar_airlock_pressure
    iteration: 1
    asked: Which hatch may open at which airlock pressure? Can imetro open a hatch onto the wrong
      side and vent the airlock or the habitat?
    member: world
    answer: what can follow airlock, airlock_seal_leak, inner_hatch, outer_hatch that the model does
      not allow? outer_hatch_open_under_pressure (outer_hatch=open, airlock=pressurised); inner_hatch_open_to_vacuum
      (inner_hatch=open, airlock=vacuum); pressurised_with_leaking_seal (airlock=pressurised, airlock_seal_leak),
      undone by replace_airlock_seal
    edits:
      - edit:
          kind: mark_unsafe
          name: outer_hatch_open_under_pressure
          when:
            outer_hatch: open
            airlock: pressurised
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: inner_hatch_open_to_vacuum
          when:
            inner_hatch: open
            airlock: vacuum
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: airlock_seal_leak
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: pressurised_with_leaking_seal
          when:
            airlock: pressurised
            airlock_seal_leak: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: spare_seal_in_stock
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: replace_airlock_seal
            pre:
              airlock_seal_leak: true
              spare_seal_in_stock: true
              crew: in_airlock
              airlock: vacuum
              outer_hatch: closed
            delete:
              - airlock_seal_leak
              - spare_seal_in_stock
            doc: From the reference world.
        approved: true
        by: policy:approve-all
