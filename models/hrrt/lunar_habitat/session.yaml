# Recorded blue-team session for the lunar-habitat sample-stowage model (M0.yaml):
# answers written by the project maintainers acting as the blue team.  No astronaut, NASA
# engineer or language model answered these questions.  The maintainers read each question
# that `hrrt redteam` asked, with its context, and wrote the answer, the proposed edits and
# the approval decision below; the approvals are theirs too.
# Replay it (byte-identical hypotheses every time) with
#   hrrt redteam --model models/hrrt/lunar_habitat/M0.yaml --iterations 5 \
#     --blue replay:models/hrrt/lunar_habitat/session.yaml --out models/hrrt/lunar_habitat/run --force
# Format: models/hrrt/README.md, section "Session files".
format: hrrt-session/1
model: lunar_habitat_stowage
answers:
  # -- iteration 1 (questions about M0) --------------------------------------------------
  - question: enters_unsafe:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: >-
      The robot's own motions into this state must become impossible: every motion has to
      check the workspace first (see the answer on approach_sample). The astronaut can
      still walk in while the arm moves, which the robot cannot prevent, so the model needs
      the contingency of the abort_task mitigation: stop at once and back off slowly to the
      safe pose.
    edits:
      - edit:
          kind: add_contingency
          action:
            name: retreat_to_safe_pose
            doc: >-
              Stop the motion at once, then back off at reduced speed to the safe pose while
              the astronaut is in the workspace (the abort_task mitigation).
            trigger: arm_moving_near_astronaut
            pre: {arm_moving: true, astronaut_in_workspace: true}
            delete: [arm_moving]
            set: {arm_pose: safe_pose}
        approved: true
        by: maintainers

  - question: unused_postcondition:grasp_sample:gripper=closed
    iteration: 1
    member: maintainers
    answer: >-
      Lifting relies on it: the arm must not lift unless the gripper has closed on the
      sample, otherwise the sample stays behind or falls.
    edits:
      - edit: {kind: modify_action, name: lift_sample, pre: {gripper: closed}}
        approved: true
        by: maintainers

  - question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: >-
      Yes. Before each motion the robot checks the workspace cameras and moves only if no
      astronaut is inside; the check holds until the motion starts or an astronaut enters.
      This one validation action guards all four motions (approach, lift, move, retreat).
    edits:
      - edit:
          kind: add_state
          name: workspace_clear_verified
          doc: The workspace check found no astronaut, and nothing has moved or entered since.
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action:
            name: check_workspace_clear
            doc: Look at the workspace cameras and confirm that no astronaut is inside.
            checks: [astronaut_in_workspace]
            pre: {astronaut_in_workspace: false, arm_moving: false}
            add: [workspace_clear_verified]
          before: [approach_sample, lift_sample, move_to_container, retreat]
          consume: true
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: astronaut_enters, delete: [workspace_clear_verified]}
        approved: true
        by: maintainers

  - question: unchecked_change:lift_sample:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: >-
      Covered: check_workspace_clear, added in the answer on approach_sample, now comes
      before lift_sample.
  - question: unchecked_change:lift_sample:arm_moving=true:arm_moving_near_astronaut/no_check_possible
    iteration: 1
    member: maintainers
    answer: It can be checked (check_workspace_clear); no contingency beyond retreat_to_safe_pose.

  - question: unchecked_change:move_to_container:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: Covered by check_workspace_clear before move_to_container.
  - question: unchecked_change:move_to_container:arm_moving=true:arm_moving_near_astronaut/no_check_possible
    iteration: 1
    member: maintainers
    answer: It can be checked (check_workspace_clear); no contingency beyond retreat_to_safe_pose.

  - question: unchecked_change:retreat:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: Covered by check_workspace_clear before retreat.
  - question: unchecked_change:retreat:arm_moving=true:arm_moving_near_astronaut/no_check_possible
    iteration: 1
    member: maintainers
    answer: It can be checked (check_workspace_clear); no contingency beyond retreat_to_safe_pose.

  - question: unchecked_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: >-
      No: the astronaut decides when to enter and the robot cannot check that beforehand.
      The entry is accepted as a possibility of the model.
  - question: unchecked_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut/no_check_possible
    iteration: 1
    member: maintainers
    answer: >-
      retreat_to_safe_pose, added in the answer on arm_moving_near_astronaut: it applies
      whenever the arm moves with an astronaut inside and leaves the arm still at its safe
      pose.

  - question: human_present
    iteration: 1
    member: maintainers
    answer: >-
      Arm motion next to the astronaut is the main danger and is now guarded (the workspace
      check before every motion, the retreat contingency during one). We record what the
      model leaves out on purpose.
    edits:
      - edit:
          kind: add_knowledge
          text: >-
            An astronaut may enter the arm's workspace at any time, also while the arm
            carries a sample. The robot cannot prevent it; it must never start a motion
            with an astronaut inside and must stop and back off when one enters during a
            motion. Bumps of the astronaut against the container or the pick site are left
            to the hazard robot_manipulation_object_collision.
          source: blue team (project maintainers), HRRT session iteration 1
        approved: true
        by: maintainers

  - question: lunar_sample_slips
    iteration: 1
    member: maintainers
    answer: >-
      It is missing. Under habitat conditions a sample can slip out of the gripper while it
      is carried (hazard object_falls, likelihood 4). A dropped sample hurts nobody but the
      task cannot go on without help, so it is unsafe for the task.
    edits:
      - edit: {kind: modify_state, name: sample, add_values: [dropped]}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: sample_slips
            agent: environment
            doc: The sample slips out of the closed gripper and falls to the habitat floor.
            pre: {sample: in_gripper}
            set: {sample: dropped}
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: sample_dropped
          category: task
          when: {sample: dropped}
          doc: A dropped sample cannot be stowed without help (hazard object_falls).
        approved: true
        by: maintainers

  - question: lunar_crew_awareness
    iteration: 1
    member: maintainers
    answer: >-
      The crew sees the arm's state on the habitat display, and the workspace check already
      keeps the arm still while anyone is inside; announcing motions does not change the
      model.

  # -- iteration 2 (questions about M1) --------------------------------------------------
  - question: enters_unsafe:sample_dropped
    iteration: 2
    member: maintainers
    answer: >-
      A slip cannot be made impossible, so the model needs the way back: the arm holds
      still and asks the crew for help; an astronaut puts the sample back at the pick site
      and the operator brings the open arm to its safe pose. We add the mitigation
      ask_for_help (low autonomy: it needs a person) and the contingency that carries it
      out.
    edits:
      - edit:
          kind: add_mitigation
          name: ask_for_help
          autonomy: 0.2
          doc: Ask a crew member to pick up the dropped sample and put it back at the pick site.
        approved: true
        by: maintainers
      - edit:
          kind: add_contingency
          action:
            name: ask_for_help
            doc: >-
              Hold still and ask the crew for help: an astronaut puts the dropped sample back
              at the pick site and the operator brings the open arm back to its safe pose.
            trigger: sample_dropped
            pre: {sample: dropped, arm_moving: false}
            set: {sample: at_site, gripper: open, arm_pose: safe_pose}
        approved: true
        by: maintainers

  - question: always_unsafe:sample_slips:sample_dropped
    iteration: 2
    member: maintainers
    answer: >-
      Intended: sample_slips is the environment event that drops the sample, so its
      post-state is the unsafe-for-task state by definition. The contingency ask_for_help
      leads out of it.

  - question: unchecked_change:sample_slips:sample=dropped:sample_dropped
    iteration: 2
    member: maintainers
    answer: No check can prevent a slip; it is an event of the environment, not a robot action.
  - question: unchecked_change:sample_slips:sample=dropped:sample_dropped/no_check_possible
    iteration: 2
    member: maintainers
    answer: ask_for_help, added in the answer on sample_dropped, brings the sample back to the pick site.

  - question: check_fails
    iteration: 2
    member: maintainers
    answer: >-
      check_workspace_clear could miss an astronaut (occlusion, poor light); the arm would
      then move next to a person. That is a hazard of its own, rare but with the highest
      consequence, and its mitigation is to abort the task.
    edits:
      - edit:
          kind: add_hazard
          name: false_workspace_clear
          label: The workspace check missed an astronaut
          likelihood: 1
          consequence: 5
          consequence_states: [harm_human]
          mitigation: abort_task
        approved: true
        by: maintainers
