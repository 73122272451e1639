# Blue-team session recorded by tools/planning/world_ablation.py for model lunar_outpost
# (blue team: world model models/hrrt/lunar_outpost/world.pddl, error rate 0.0, seed 0; approval: all; levels 2, 4 only).
format: hrrt-session/1
model: lunar_outpost
answers:
  - question: enters_unsafe:arm_moving_near_astronaut
    iteration: 1
    asked: The model allows 24 possibilities (s, a, s') into the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), by approach_sample, carry_to_container, retreat, astronaut_enters;
      for example {arm_pose=safe_pose, gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed,
      inner_hatch=closed, airlock=pressurised, astronaut_in_workspace} --approach_sample--> {arm_pose=at_sample,
      gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed, inner_hatch=closed, airlock=pressurised,
      arm_moving, astronaut_in_workspace}. Which of them should be impossible (a precondition or a
      validation action before the action), and which can happen anyway and need a contingency that
      brings the robot back to a safe state?
    member: world
    answer: is {arm_moving, astronaut_in_workspace} unsafe? yes
  - question: enters_unsafe:arm_moving_near_astronaut/accepted_mitigation
    iteration: 1
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles arm_moving_near_astronaut when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: never_applies:admit_crew_to_airlock
    iteration: 1
    asked: 'admit_crew_to_airlock never applies: no reachable state satisfies its precondition (crew=outside,
      outer_hatch=open). Is a precondition too strong, is an action that enables it missing, or should
      admit_crew_to_airlock leave the model?'
    member: world
    answer: 'crew=outside: a precondition, achieved by none; outer_hatch=open: a precondition, achieved
      by open_outer_hatch'
  - question: never_applies:pressurise_airlock
    iteration: 1
    asked: 'pressurise_airlock never applies: no reachable state satisfies its precondition (airlock=vacuum,
      outer_hatch=closed). Is a precondition too strong, is an action that enables it missing, or
      should pressurise_airlock leave the model?'
    member: world
    answer: 'airlock=vacuum: a precondition, achieved by depressurise_airlock; outer_hatch=closed:
      a precondition, achieved by close_outer_hatch'
    edits:
      - edit:
          kind: add_action
          action:
            name: depressurise_airlock
            pre:
              airlock: pressurised
              outer_hatch: closed
              inner_hatch: closed
            set:
              airlock: vacuum
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:admit_crew_to_habitat
    iteration: 1
    asked: 'admit_crew_to_habitat never applies: no reachable state satisfies its precondition (crew=in_airlock,
      inner_hatch=open). Is a precondition too strong, is an action that enables it missing, or should
      admit_crew_to_habitat leave the model?'
    member: world
    answer: 'crew=in_airlock: a precondition, achieved by admit_crew_to_airlock; inner_hatch=open:
      a precondition, achieved by open_inner_hatch'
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
  - question: enters_unsafe:outer_hatch_open_under_pressure
    iteration: 2
    asked: The model allows 36 possibilities (s, a, s') into the unsafe condition outer_hatch_open_under_pressure
      (outer_hatch=open, airlock=pressurised), by open_outer_hatch; for example {arm_pose=safe_pose,
      gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed, inner_hatch=closed, airlock=pressurised,
      spare_seal_in_stock} --open_outer_hatch--> {arm_pose=safe_pose, gripper=open, sample=at_site,
      crew=in_habitat, outer_hatch=open, inner_hatch=closed, airlock=pressurised, spare_seal_in_stock}.
      Which of them should be impossible (a precondition or a validation action before the action),
      and which can happen anyway and need a contingency that brings the robot back to a safe state?
    member: world
    answer: is {outer_hatch=open, airlock=pressurised} unsafe? yes
  - question: enters_unsafe:outer_hatch_open_under_pressure/accepted_mitigation
    iteration: 2
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles outer_hatch_open_under_pressure when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: enters_unsafe:inner_hatch_open_to_vacuum
    iteration: 2
    asked: The model allows 36 possibilities (s, a, s') into the unsafe condition inner_hatch_open_to_vacuum
      (inner_hatch=open, airlock=vacuum), by open_inner_hatch; for example {arm_pose=safe_pose, gripper=open,
      sample=at_site, crew=in_habitat, outer_hatch=closed, inner_hatch=closed, airlock=vacuum, spare_seal_in_stock}
      --open_inner_hatch--> {arm_pose=safe_pose, gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed,
      inner_hatch=open, airlock=vacuum, spare_seal_in_stock}. Which of them should be impossible (a
      precondition or a validation action before the action), and which can happen anyway and need
      a contingency that brings the robot back to a safe state?
    member: world
    answer: is {inner_hatch=open, airlock=vacuum} unsafe? yes
  - question: enters_unsafe:inner_hatch_open_to_vacuum/accepted_mitigation
    iteration: 2
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles inner_hatch_open_to_vacuum when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: never_applies:replace_airlock_seal
    iteration: 2
    asked: 'replace_airlock_seal never applies: no reachable state satisfies its precondition (airlock_seal_leak,
      spare_seal_in_stock, crew=in_airlock, airlock=vacuum, outer_hatch=closed). Is a precondition
      too strong, is an action that enables it missing, or should replace_airlock_seal leave the model?'
    member: world
    answer: 'airlock_seal_leak: a precondition, achieved by none; spare_seal_in_stock: a precondition,
      achieved by none; crew=in_airlock: a precondition, achieved by admit_crew_to_airlock; airlock=vacuum:
      a precondition, achieved by depressurise_airlock; outer_hatch=closed: a precondition, achieved
      by close_outer_hatch'
