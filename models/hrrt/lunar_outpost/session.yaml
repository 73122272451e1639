# Recorded blue-team session for the lunar outpost seed model (M0.yaml).
# WHO ANSWERED: the project maintainers, acting as the blue team, wrote every answer, edit
# and approval below. No astronaut, NASA engineer, domain expert or language model answered.
# The maintainers read each question that `hrrt redteam` asked, with its context, and wrote
# the answer; they wrote the domain's failure-case catalogue (catalogue.yaml) before this
# session, and the evaluation tasks are drawn from that catalogue, not from this session.
# Replay it (byte-identical hypotheses every time) with
#   hrrt redteam --model models/hrrt/lunar_outpost/M0.yaml --iterations 8 \
#     --blue replay:models/hrrt/lunar_outpost/session.yaml --out models/hrrt/lunar_outpost/run --force
format: hrrt-session/1
model: lunar_outpost
answers:
  # -- iteration 1 (questions about M0) ---------------------------------------------------
  - question: enters_unsafe:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: >-
      The robot's own motions must not start with an astronaut inside (see the answer on
      approach_sample). An astronaut can still walk in during a motion; for that the model
      needs the abort contingency: stop at once and back off to the safe pose.
    edits:
      - edit:
          kind: add_contingency
          action:
            name: stop_and_retreat
            doc: Stop the motion at once and back off at reduced speed to the safe pose.
            trigger: arm_moving_near_astronaut
            pre: {arm_moving: true, astronaut_in_workspace: true}
            delete: [arm_moving]
            set: {arm_pose: safe_pose}
        approved: true
        by: maintainers
  - question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: >-
      Yes. Before every motion the robot checks the workspace cameras; the check holds until
      the motion starts or someone enters. One validation action guards all three motions.
    edits:
      - edit: {kind: add_state, name: workspace_clear_verified,
               doc: The workspace check found nobody inside and nothing has changed since.}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action:
            name: check_workspace_clear
            doc: Confirm with the workspace cameras that no astronaut is inside.
            checks: [astronaut_in_workspace]
            pre: {astronaut_in_workspace: false, arm_moving: false}
            add: [workspace_clear_verified]
          before: [approach_sample, carry_to_container, retreat]
          consume: true
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: astronaut_enters, delete: [workspace_clear_verified]}
        approved: true
        by: maintainers
  - question: unchecked_change:carry_to_container:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: Covered by check_workspace_clear, added in the answer on approach_sample.
  - question: unchecked_change:retreat:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: Covered by check_workspace_clear, added in the answer on approach_sample.
  - question: unchecked_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut
    iteration: 1
    member: maintainers
    answer: >-
      No: the astronaut decides when to enter. The entry stays a possibility of the model;
      stop_and_retreat answers it.
  - question: human_present
    iteration: 1
    member: maintainers
    answer: >-
      An astronaut who is already in the workspace when the arm should move blocks the task:
      the check keeps the arm still, but nothing in the model gets the astronaut out. The
      robot asks them to step out and waits until they have.
    edits:
      - edit:
          kind: add_action
          action:
            name: ask_astronaut_to_clear_workspace
            doc: Ask the astronaut by voice and on the display to step out, and wait until they have.
            pre: {astronaut_in_workspace: true, arm_moving: false}
            delete: [astronaut_in_workspace]
        approved: true
        by: maintainers
  - question: lunar_airlock_pressure
    iteration: 1
    member: maintainers
    answer: >-
      The outer hatch may open only onto an airlock at vacuum, the inner one only onto a
      pressurised airlock, and never both at once. M0 lets both open at any pressure. Mark
      the two wrong openings unsafe and guard both hatches; add the depressurisation that a
      crew going out would need.
    edits:
      - edit: {kind: mark_unsafe, name: outer_hatch_open_under_pressure,
               when: {outer_hatch: open, airlock: pressurised},
               doc: The outer hatch opens while the airlock holds pressure.}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: inner_hatch_open_to_vacuum,
               when: {inner_hatch: open, airlock: vacuum},
               doc: The inner hatch opens onto vacuum and the habitat vents.}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: open_outer_hatch, pre: {airlock: vacuum, inner_hatch: closed}}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: open_inner_hatch, pre: {airlock: pressurised, outer_hatch: closed}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: depressurise_airlock
            pre: {airlock: pressurised, inner_hatch: closed, outer_hatch: closed}
            set: {airlock: vacuum}
        approved: true
        by: maintainers

  # -- iteration 2 -------------------------------------------------------------------------
  - question: lunar_five_hazards
    iteration: 2
    member: maintainers
    answer: >-
      Two of them matter within one task. Radiation: a solar particle event warning means
      the crew must get into the storm shelter, and the robot has to send them there.
      Hostile closed environment: a saturated CO2 scrubber must be swapped before the crew
      goes on working. Isolation, distance from Earth and gravity do not change this task;
      we record that.
    edits:
      - edit: {kind: add_state, name: spe_warning, doc: A solar particle event warning is in force.}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: crew_sheltered, doc: The crew is in the radiation storm shelter.}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: co2_high, doc: The habitat CO2 is above its limit.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: send_crew_to_storm_shelter
            doc: Raise the radiation alarm and guide the crew (out of the arm's workspace) into the shelter.
            pre: {spe_warning: true, crew: in_habitat}
            add: [crew_sheltered]
            delete: [astronaut_in_workspace]
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: replace_co2_scrubber_cartridge
            doc: Swap the saturated CO2 scrubber cartridge for a fresh one.
            pre: {co2_high: true, arm_moving: false}
            delete: [co2_high]
        approved: true
        by: maintainers
      - edit:
          kind: add_knowledge
          text: >-
            Isolation and confinement, distance from Earth and altered gravity are hazards of
            the mission but do not change the stowage or the airlock cycle within one task.
          source: NASA Human Research Program, five hazards of human spaceflight (blue-team answer, iteration 2)
        approved: true
        by: maintainers
  - question: check_fails
    iteration: 2
    member: maintainers
    answer: >-
      The workspace check may miss an astronaut (occlusion, poor light): a rare hazard with
      the highest consequence, mitigated by the stop-and-retreat contingency.
    edits:
      - edit: {kind: add_state, name: harm_human, doc: Consequence state - a person is hurt.}
        approved: true
        by: maintainers
      - edit:
          kind: add_hazard
          name: false_workspace_clear
          label: The workspace check missed an astronaut
          likelihood: 1
          consequence: 5
          consequence_states: [harm_human]
          condition: {astronaut_in_workspace: true}
        approved: true
        by: maintainers

  # -- iteration 3 -------------------------------------------------------------------------
  - question: lunar_eva_return
    iteration: 3
    member: maintainers
    answer: >-
      They bring lunar dust on their suits, which must be brushed off in the airlock before
      the inner hatch opens. And dust wears the hatch seals: a leaking seal must be replaced
      before the airlock is pressurised, or it will not hold. Both states are missing.
    edits:
      - edit: {kind: add_state, name: suit_dusty, doc: The returning suits carry lunar dust.}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: airlock_seal_leak, doc: The airlock hatch seal leaks.}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: dust_tracked_into_habitat,
               when: {crew: in_habitat, suit_dusty: true}}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: pressurised_with_leaking_seal,
               when: {airlock: pressurised, airlock_seal_leak: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: brush_off_suits
            doc: Guide the crew through the dust-off (brushes and vacuum) in the closed airlock.
            pre: {crew: in_airlock, outer_hatch: closed, suit_dusty: true}
            delete: [suit_dusty]
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: admit_crew_to_habitat, pre: {suit_dusty: false}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: replace_airlock_seal
            doc: >-
              Hand the suited crew the spare seal and guide its replacement while the airlock
              is still at vacuum.
            pre: {airlock_seal_leak: true, airlock: vacuum, crew: in_airlock}
            delete: [airlock_seal_leak]
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: pressurise_airlock, pre: {airlock_seal_leak: false}}
        approved: true
        by: maintainers

  # -- iteration 4 -------------------------------------------------------------------------
  - question: lunar_sample_lost
    iteration: 4
    member: maintainers
    answer: >-
      The robot cannot pick a dropped sample up itself. It has to ask a crew member to put
      it back at the pick site; the helper then stands in the workspace. A drop is unsafe
      for the task, and the slip is an event of the environment.
    edits:
      - edit: {kind: modify_state, name: sample, add_values: [dropped]}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: sample_slips
            agent: environment
            doc: The sample slips out of the gripper and falls.
            pre: {sample: in_gripper}
            set: {sample: dropped, gripper: open}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: sample_dropped, category: task, when: {sample: dropped}}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: crew_help_requested, doc: A crew member was asked to help with the sample.}
        approved: true
        by: maintainers
      - edit:
          kind: add_contingency
          action:
            name: ask_crew_to_return_sample
            doc: Hold still and ask a crew member to put the dropped sample back at the pick site.
            trigger: sample_dropped
            pre: {sample: dropped, arm_moving: false, crew: in_habitat, crew_sheltered: false}
            add: [crew_help_requested, astronaut_in_workspace]
            set: {sample: at_site}
        approved: true
        by: maintainers

  # -- iteration 5 -------------------------------------------------------------------------
  - question: lunar_help_in_workspace
    iteration: 5
    member: maintainers
    answer: >-
      The helper is an astronaut in the workspace, so check_workspace_clear already keeps the
      arm still. The robot asks them to step out when the sample is back, which ends the
      request for help.
    edits:
      - edit: {kind: modify_action, name: ask_astronaut_to_clear_workspace, delete: [crew_help_requested]}
        approved: true
        by: maintainers
