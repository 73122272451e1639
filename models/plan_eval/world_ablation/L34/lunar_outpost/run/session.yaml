# Blue-team session recorded by tools/planning/world_ablation.py for model lunar_outpost
# (blue team: world model models/hrrt/lunar_outpost/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: lunar_outpost
answers:
  - question: unsatisfied_precondition:admit_crew_to_airlock:crew=outside
    iteration: 1
    asked: The precondition crew=outside of admit_crew_to_airlock holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is crew=outside a precondition of admit_crew_to_airlock? yes; which actions achieve it?
      none
  - question: unsatisfied_precondition:pressurise_airlock:airlock=vacuum
    iteration: 1
    asked: The precondition airlock=vacuum of pressurise_airlock holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is airlock=vacuum a precondition of pressurise_airlock? yes; which actions achieve it?
      depressurise_airlock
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
  - question: unsatisfied_precondition:admit_crew_to_habitat:crew=in_airlock
    iteration: 1
    asked: The precondition crew=in_airlock of admit_crew_to_habitat holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is crew=in_airlock a precondition of admit_crew_to_habitat? yes; which actions achieve
      it? admit_crew_to_airlock
  - question: unused_postcondition:grasp_sample:gripper=closed
    iteration: 1
    asked: After grasp_sample, gripper=closed holds, but no precondition, goal, unsafe condition or
      check uses it. Should a later action rely on it (a missing precondition), or is the effect superfluous?
    member: world
    answer: does grasp_sample make gripper=closed? yes; a precondition of no modelled action
  - question: unused_postcondition:pressurise_airlock:airlock=pressurised
    iteration: 1
    asked: After pressurise_airlock, airlock=pressurised holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does pressurise_airlock make airlock=pressurised? yes; a precondition of open_inner_hatch
    edits:
      - edit:
          kind: modify_action
          name: open_inner_hatch
          pre:
            airlock: pressurised
        approved: true
        by: policy:approve-all
  - question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    asked: approach_sample (robot) makes arm_moving, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking astronaut_in_workspace first. Should
      approach_sample check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {arm_pose=at_sample, arm_moving, gripper=open, sample=at_site, astronaut_in_workspace}
      unsafe? yes: approach_sample must first have not astronaut_in_workspace'
    edits:
      - edit:
          kind: modify_action
          name: approach_sample
          pre:
            astronaut_in_workspace: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:carry_to_container:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    asked: carry_to_container (robot) makes arm_moving, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking astronaut_in_workspace first. Should
      carry_to_container check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {arm_pose=at_container, arm_moving, sample=in_gripper, astronaut_in_workspace} unsafe?
      yes: carry_to_container must first have not astronaut_in_workspace'
    edits:
      - edit:
          kind: modify_action
          name: carry_to_container
          pre:
            astronaut_in_workspace: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:retreat:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    asked: retreat (robot) makes arm_moving, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking astronaut_in_workspace first. Should
      retreat check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {arm_pose=safe_pose, arm_moving, gripper=open, astronaut_in_workspace} unsafe? yes:
      retreat must first have not astronaut_in_workspace'
    edits:
      - edit:
          kind: modify_action
          name: retreat
          pre:
            astronaut_in_workspace: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut
    iteration: 1
    asked: astronaut_enters (human) makes astronaut_in_workspace, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking arm_moving first. Should astronaut_enters
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {astronaut_in_workspace, crew=in_habitat, arm_moving} unsafe? yes: astronaut_enters
      must first have not arm_moving'
    edits:
      - edit:
          kind: modify_action
          name: astronaut_enters
          pre:
            arm_moving: false
        approved: true
        by: policy:approve-all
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
  - question: unsatisfied_precondition:replace_airlock_seal:airlock_seal_leak=true
    iteration: 2
    asked: The precondition airlock_seal_leak of replace_airlock_seal holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is airlock_seal_leak a precondition of replace_airlock_seal? yes; which actions achieve
      it? none
  - question: unsatisfied_precondition:replace_airlock_seal:crew=in_airlock
    iteration: 2
    asked: The precondition crew=in_airlock of replace_airlock_seal holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is crew=in_airlock a precondition of replace_airlock_seal? yes; which actions achieve
      it? admit_crew_to_airlock
  - question: unchecked_change:open_outer_hatch:outer_hatch=open:outer_hatch_open_under_pressure
    iteration: 2
    asked: open_outer_hatch (robot) makes outer_hatch=open, part of the unsafe condition outer_hatch_open_under_pressure
      (outer_hatch=open, airlock=pressurised), without checking airlock=pressurised first. Should
      open_outer_hatch check first (a precondition, or a validation action before it)?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:open_outer_hatch:outer_hatch=open:outer_hatch_open_under_pressure/no_check_possible
    iteration: 2
    asked: If open_outer_hatch cannot be checked beforehand, which contingency brings the robot from
      outer_hatch_open_under_pressure back to a safe state, and is it in the model?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:pressurise_airlock:airlock=pressurised:pressurised_with_leaking_seal
    iteration: 2
    asked: pressurise_airlock (robot) makes airlock=pressurised, part of the unsafe condition pressurised_with_leaking_seal
      (airlock=pressurised, airlock_seal_leak), without checking airlock_seal_leak first. Should pressurise_airlock
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {airlock=pressurised, outer_hatch=closed, airlock_seal_leak} unsafe? yes: pressurise_airlock
      must first have not airlock_seal_leak'
    edits:
      - edit:
          kind: modify_action
          name: pressurise_airlock
          pre:
            airlock_seal_leak: false
        approved: true
        by: policy:approve-all
