# Blue-team session recorded by tools/planning/world_ablation.py for model lunar_outpost
# (blue team: world model models/hrrt/lunar_outpost/world.pddl, error rate 0.0, seed 0; approval: all; levels 3 only).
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
