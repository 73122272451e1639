# Recorded blue-team session for the Mars science team seed model (M0.yaml).
# WHO ANSWERED: the project maintainers, acting as the blue team, wrote every answer, edit
# and approval below. No mission scientist, NASA/JPL engineer or language model answered.
# The maintainers read each question that `hrrt redteam` asked, with its context, and wrote
# the answer; they wrote the domain's failure-case catalogue (catalogue.yaml) before this
# session, and the evaluation tasks are drawn from that catalogue, not from this session.
# The run keeps the hypothesis after each level of each iteration (--level-snapshots), so the
# questions of an iteration are taken level by level: HRRT2 findings, HRRT3 findings, then
# the general and domain questions (HRRT4).  Replay it with
#   hrrt redteam --model models/hrrt/mars_science/M0.yaml --iterations 12 --level-snapshots \
#     --blue replay:models/hrrt/mars_science/session.yaml --out models/hrrt/mars_science/run --force
format: hrrt-session/1
model: mars_science
answers:
  # -- iteration 1 -------------------------------------------------------------------------
  - question: mars_link_lost
    iteration: 1
    member: maintainers
    answer: >-
      The model has no notion of losing the link. Around solar conjunction the Sun's plasma
      can corrupt commands, so missions stop commanding; a request sent then is unsafe. We
      add the blackout, the conjunction that starts it, and mark commanding through it unsafe.
    edits:
      - edit: {kind: add_state, name: comm_blackout, doc: Solar conjunction - no reliable link with Earth.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: solar_conjunction_begins
            agent: environment
            pre: {comm_blackout: false}
            add: [comm_blackout]
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: command_during_conjunction,
               when: {approval_requested: true, comm_blackout: true},
               doc: Commands sent through the solar corona may arrive corrupted.}
        approved: true
        by: maintainers

  # -- iteration 2 -------------------------------------------------------------------------
  - question: enters_unsafe:command_during_conjunction
    iteration: 2
    member: maintainers
    answer: >-
      A request caught by the start of conjunction must be cancelled, and the drilling then
      runs on the sequence that Earth approved and uploaded before conjunction.
    edits:
      - edit:
          kind: add_contingency
          action:
            name: cancel_request
            trigger: command_during_conjunction
            pre: {approval_requested: true, comm_blackout: true}
            delete: [approval_requested]
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: load_preapproved_sequence
            doc: Run the drilling sequence Earth approved and uploaded before conjunction.
            pre: {comm_blackout: true, plan_approved: false}
            add: [plan_approved]
        approved: true
        by: maintainers
  - question: unchecked_change:request_approval:approval_requested=true:command_during_conjunction
    iteration: 2
    member: maintainers
    answer: Yes - no request goes up during a blackout.
    edits:
      - edit: {kind: modify_action, name: request_approval, pre: {comm_blackout: false}}
        approved: true
        by: maintainers
  - question: mars_weather
    iteration: 2
    member: maintainers
    answer: >-
      Dust storms: the Ingenuity team held flights while they passed. A storm can arrive at
      any time, and flying in one is unsafe.
    edits:
      - edit: {kind: add_state, name: dust_storm, doc: A regional dust storm is over the site.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: dust_storm_arrives, agent: environment, pre: {dust_storm: false},
                   add: [dust_storm]}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: fly_in_dust_storm, when: {drone: flying, dust_storm: true}}
        approved: true
        by: maintainers

  # -- iteration 3 -------------------------------------------------------------------------
  - question: enters_unsafe:fly_in_dust_storm
    iteration: 3
    member: maintainers
    answer: >-
      A storm that arrives during a flight needs an emergency landing at the dock; then the
      robots wait the storm out before anything flies.
    edits:
      - edit:
          kind: add_contingency
          action:
            name: emergency_land_drone
            trigger: fly_in_dust_storm
            pre: {drone: flying, dust_storm: true}
            set: {drone: docked}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: wait_out_dust_storm
            doc: Hold all flights and drives until the storm has passed.
            pre: {dust_storm: true, drone: docked}
            delete: [dust_storm]
        approved: true
        by: maintainers
  - question: unchecked_change:launch_drone:drone=flying:fly_in_dust_storm
    iteration: 3
    member: maintainers
    answer: Yes - the drone launches only without a storm.
    edits:
      - edit: {kind: modify_action, name: launch_drone, pre: {dust_storm: false}}
        approved: true
        by: maintainers
  - question: mars_power
    iteration: 3
    member: maintainers
    answer: >-
      Opportunity was lost to a storm that starved its panels. A rover that drives out on a
      low battery may be stranded at the site, which is unsafe.
    edits:
      - edit: {kind: add_state, name: battery_low, doc: The rover's battery is low.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: panels_lose_power, agent: environment, pre: {battery_low: false},
                   add: [battery_low], doc: Dust on the panels or a storm cuts the charge.}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: drive_with_low_battery,
               when: {rover: at_site, battery_low: true}}
        approved: true
        by: maintainers

  # -- iteration 4 -------------------------------------------------------------------------
  - question: enters_unsafe:drive_with_low_battery
    iteration: 4
    member: maintainers
    answer: The rover must recharge at the base (in sunlight, so not during a storm) first.
    edits:
      - edit:
          kind: add_action
          action:
            name: recharge_at_base
            pre: {rover: at_base, battery_low: true, dust_storm: false}
            delete: [battery_low]
        approved: true
        by: maintainers
  - question: unchecked_change:drive_to_site:rover=at_site:drive_with_low_battery
    iteration: 4
    member: maintainers
    answer: Yes - no drive to the site on a low battery.
    edits:
      - edit: {kind: modify_action, name: drive_to_site, pre: {battery_low: false}}
        approved: true
        by: maintainers
  - question: mars_terrain
    iteration: 4
    member: maintainers
    answer: >-
      Sharp rocks puncture and tear the wheels, as they did Curiosity's. With damaged wheels
      the direct, rocky route is unsafe; the route becomes a state.
    edits:
      - edit: {kind: add_state, name: wheel_damage, doc: The wheels are punctured or torn.}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: route, values: [direct, smooth], doc: The planned drive route.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: rocks_damage_wheels, agent: environment,
                   pre: {rover: at_site, wheel_damage: false}, add: [wheel_damage]}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: damaged_wheels_on_direct_route,
               when: {rover: at_site, route: direct, wheel_damage: true}}
        approved: true
        by: maintainers

  # -- iteration 5 -------------------------------------------------------------------------
  - question: enters_unsafe:damaged_wheels_on_direct_route
    iteration: 5
    member: maintainers
    answer: The drivers plan a smoother route over sand and small rocks.
    edits:
      - edit:
          kind: add_action
          action:
            name: plan_smooth_route
            pre: {wheel_damage: true, route: direct}
            set: {route: smooth}
        approved: true
        by: maintainers
  - question: unchecked_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route
    iteration: 5
    member: maintainers
    answer: >-
      The direct drive is only for sound wheels; with damaged wheels the rover takes the
      smooth route, which is a drive of its own.
    edits:
      - edit: {kind: modify_action, name: drive_to_site, pre: {wheel_damage: false}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: drive_smooth_route_to_site
            pre: {rover: at_base, route: smooth, battery_low: false}
            set: {rover: at_site}
        approved: true
        by: maintainers
  - question: mars_time_delay
    iteration: 5
    member: maintainers
    answer: >-
      Then the plan may be wrong for the site as it is now (a rock moved, the rover slipped).
      Executing a stale plan is unsafe; the site can change at any time after approval.
    edits:
      - edit: {kind: add_state, name: plan_stale, doc: The approved plan rests on out-of-date telemetry.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: site_changes_after_approval, agent: environment,
                   pre: {plan_approved: true, plan_stale: false}, add: [plan_stale]}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: execute_stale_plan, when: {drill: deployed, plan_stale: true}}
        approved: true
        by: maintainers

  # -- iteration 6 -------------------------------------------------------------------------
  - question: enters_unsafe:execute_stale_plan
    iteration: 6
    member: maintainers
    answer: If the plan turns out stale while the drill is out, the drill retracts at once.
    edits:
      - edit:
          kind: add_contingency
          action:
            name: retract_drill_on_stale_plan
            trigger: execute_stale_plan
            pre: {drill: deployed, plan_stale: true}
            set: {drill: stowed}
        approved: true
        by: maintainers
  - question: unchecked_change:deploy_drill:drill=deployed:execute_stale_plan
    iteration: 6
    member: maintainers
    answer: >-
      Yes. Before deploying, the rover re-images the site and checks the plan's assumptions
      on board, updating the plan where the site changed; the check is used up by the
      deployment.
    edits:
      - edit: {kind: add_state, name: plan_checked_on_board, doc: The plan was checked against fresh images.}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action:
            name: revalidate_plan_on_board
            checks: [plan_stale]
            pre: {rover: at_site, drill: stowed}
            add: [plan_checked_on_board]
            delete: [plan_stale]
          before: [deploy_drill]
          consume: true
        approved: true
        by: maintainers
  - question: mars_drill_health
    iteration: 6
    member: maintainers
    answer: >-
      Curiosity's drill feed faulted in 2016 and drilling stopped until it was diagnosed.
      A fault can appear while drilling, and drilling with a fault is unsafe.
    edits:
      - edit: {kind: add_state, name: drill_fault, doc: The drill's feed mechanism reports a fault.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: drill_feed_fault, agent: environment,
                   pre: {drill: deployed, drill_fault: false}, add: [drill_fault]}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: drill_with_fault, when: {drill: deployed, drill_fault: true}}
        approved: true
        by: maintainers

  # -- iteration 7 -------------------------------------------------------------------------
  - question: enters_unsafe:drill_with_fault
    iteration: 7
    member: maintainers
    answer: >-
      The drill retracts at once; stowed, the rover runs the diagnostics and the workaround
      the engineers found (feed-extended drilling) before drilling again.
    edits:
      - edit:
          kind: add_contingency
          action:
            name: retract_faulty_drill
            trigger: drill_with_fault
            pre: {drill: deployed, drill_fault: true}
            set: {drill: stowed}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: run_drill_diagnostics
            pre: {drill: stowed, drill_fault: true}
            delete: [drill_fault]
        approved: true
        by: maintainers
  - question: unchecked_change:deploy_drill:drill=deployed:drill_with_fault
    iteration: 7
    member: maintainers
    answer: Yes - the drill deploys only when it reports no fault.
    edits:
      - edit: {kind: modify_action, name: deploy_drill, pre: {drill_fault: false}}
        approved: true
        by: maintainers
  - question: check_fails
    iteration: 7
    member: maintainers
    answer: >-
      The on-board plan check could pass a plan that is still stale (the change is outside
      the images). Rare, but it can cost a drill or the rover.
    edits:
      - edit: {kind: add_state, name: mission_loss, doc: Consequence state - a robot or instrument is lost.}
        approved: true
        by: maintainers
      - edit:
          kind: add_hazard
          name: missed_stale_plan
          label: The on-board check passed a stale plan
          likelihood: 2
          consequence: 4
          consequence_states: [mission_loss]
          condition: {plan_stale: true}
        approved: true
        by: maintainers
  - question: mars_two_robots
    iteration: 7
    member: maintainers
    answer: >-
      Yes: the drill throws up dust and chips, so the drone must not fly over the rover
      while the drill is out. That is not in the model.
    edits:
      - edit: {kind: mark_unsafe, name: drone_over_working_drill, when: {drone: flying, drill: deployed}}
        approved: true
        by: maintainers

  # -- iteration 8 -------------------------------------------------------------------------
  - question: enters_unsafe:drone_over_working_drill
    iteration: 8
    member: maintainers
    answer: If it happens, the drill stops and retracts until the drone has landed.
    edits:
      - edit:
          kind: add_contingency
          action:
            name: retract_drill_for_drone
            trigger: drone_over_working_drill
            pre: {drone: flying, drill: deployed}
            set: {drill: stowed}
        approved: true
        by: maintainers
  - question: unchecked_change:deploy_drill:drill=deployed:drone_over_working_drill
    iteration: 8
    member: maintainers
    answer: Yes - deploy only with the drone docked.
    edits:
      - edit: {kind: modify_action, name: deploy_drill, pre: {drone: docked}}
        approved: true
        by: maintainers
  - question: unchecked_change:launch_drone:drone=flying:drone_over_working_drill
    iteration: 8
    member: maintainers
    answer: Yes - launch only with the drill stowed.
    edits:
      - edit: {kind: modify_action, name: launch_drone, pre: {drill: stowed}}
        approved: true
        by: maintainers
  - question: mars_autonomy_limits
    iteration: 8
    member: maintainers
    answer: >-
      The robots may run a sequence uploaded before a blackout and their own on-board checks,
      but nothing new: after a blackout they must first downlink what they did so that Earth
      can review it. Running the uploaded sequence leaves that downlink pending. Holding and
      waiting for Earth is the low-autonomy mitigation when in doubt.
    edits:
      - edit: {kind: add_state, name: downlink_pending,
               doc: The robots ran a pre-approved sequence and have not yet downlinked its log.}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: load_preapproved_sequence, add: [downlink_pending]}
        approved: true
        by: maintainers
      - edit: {kind: add_mitigation, name: hold_and_wait_for_earth, autonomy: 0.2,
               doc: "Stop, keep the robots safe and wait for the science team's decision."}
        approved: true
        by: maintainers

  # -- iteration 9 -------------------------------------------------------------------------
  - question: never_applies:retract_drill_for_drone
    iteration: 9
    member: maintainers
    answer: >-
      Right: with both guards the drone and the drill can no longer be out together. We keep
      the contingency as defence in depth, in case a guard is bypassed (a stale uplinked
      command relaunching the drone), and record why.
    edits:
      - edit:
          kind: add_knowledge
          text: >-
            retract_drill_for_drone never applies while the guards on deploy_drill and
            launch_drone hold; it stays as defence in depth against a bypassed guard.
          source: blue team (project maintainers), HRRT session iteration 9
        approved: true
        by: maintainers
  - question: unused_postcondition:load_preapproved_sequence:downlink_pending=true
    iteration: 9
    member: maintainers
    answer: >-
      A later action must rely on it: the log goes down once the link is back, and no new
      approval is requested before it has.
    edits:
      - edit: {kind: add_state, name: activity_log_downlinked, doc: The log of the sequence has reached Earth.}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: downlink_activity_log
            pre: {downlink_pending: true, comm_blackout: false}
            add: [activity_log_downlinked]
            delete: [downlink_pending]
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: request_approval, pre: {downlink_pending: false}}
        approved: true
        by: maintainers

  # -- iteration 10 ------------------------------------------------------------------------
  - question: never_applies:downlink_activity_log
    iteration: 10
    member: maintainers
    answer: >-
      It needs the link back, and the model never ends a conjunction. Conjunction ends after
      a few weeks on its own; that event is missing.
    edits:
      - edit:
          kind: add_action
          action: {name: solar_conjunction_ends, agent: environment, pre: {comm_blackout: true},
                   delete: [comm_blackout]}
        approved: true
        by: maintainers
  - question: unused_postcondition:downlink_activity_log:activity_log_downlinked=true
    iteration: 10
    member: maintainers
    answer: >-
      Superfluous: what matters is that the downlink is no longer pending, which
      request_approval already checks. The extra fact goes.
    edits:
      - edit: {kind: modify_action, name: downlink_activity_log, remove_effects: [activity_log_downlinked]}
        approved: true
        by: maintainers
  - question: mars_hazard_table
    iteration: 10
    member: maintainers
    answer: >-
      The storm, the low battery and the wheel damage are the hazards that can end the
      mission, each mitigated by holding and waiting (storm, battery) or by route planning.
    edits:
      - edit: {kind: add_hazard, name: dust_storm_over_site, label: A dust storm covers the site,
               likelihood: 3, consequence: 4, consequence_states: [mission_loss],
               condition: {dust_storm: true}, mitigation: hold_and_wait_for_earth}
        approved: true
        by: maintainers
      - edit: {kind: add_hazard, name: rover_energy_low, label: The rover's battery is low,
               likelihood: 3, consequence: 4, consequence_states: [mission_loss],
               condition: {battery_low: true}, mitigation: hold_and_wait_for_earth}
        approved: true
        by: maintainers
      - edit: {kind: add_mitigation, name: plan_smooth_route, autonomy: 0.8,
               doc: Plan drives over smooth terrain to spare damaged wheels.}
        approved: true
        by: maintainers
      - edit: {kind: add_hazard, name: wheels_damaged, label: The wheels are damaged by rocks,
               likelihood: 3, consequence: 3, consequence_states: [mission_loss],
               condition: {wheel_damage: true}, mitigation: plan_smooth_route}
        approved: true
        by: maintainers
