# Blue-team session recorded by tools/planning/world_ablation.py for model lunar_outpost
# (blue team: world model models/hrrt/lunar_outpost/world.pddl, error rate 0.0, seed 0; approval: all; levels 2 only).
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
