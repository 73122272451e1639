# Blue-team session recorded by hrrt redteam for model mars_science
# (blue team: world model models/hrrt/mars_science/world.pddl, error rate 0.1, seed 1; approval: all). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: mars_science
answers:
  - question: mars_link_lost
    iteration: 1
    asked: Drilling waits for Earth's approval. What happens to the request and to the robots when
      the link with Earth is unavailable, for example around solar conjunction?
    member: world
    answer: what can follow approval_requested that the model does not allow? command_during_conjunction
      (approval_requested, comm_blackout), undone by receive_approval, plan_smooth_route, image_site_with_hazard_cameras,
      cache_sample, request_approval, receive_approval, wait_for_conjunction_to_end, plan_smooth_route,
      map_site
    edits:
      - edit:
          kind: add_state
          name: comm_blackout
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: command_during_conjunction
          when:
            approval_requested: true
            comm_blackout: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: route
          values:
            - direct
            - smooth
          doc: From the reference world.
          initial: direct
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: plan_smooth_route
            pre:
              route: direct
            set:
              route: smooth
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: site_imaged
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: plan_stale
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: image_site_with_hazard_cameras
            pre:
              rover: at_site
            add:
              - site_imaged
            delete:
              - plan_stale
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: wait_for_conjunction_to_end
            pre:
              comm_blackout: true
            delete:
              - comm_blackout
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:wait_for_conjunction_to_end
    iteration: 2
    asked: 'wait_for_conjunction_to_end never applies: no reachable state satisfies its precondition
      (comm_blackout). Is a precondition too strong, is an action that enables it missing, or should
      wait_for_conjunction_to_end leave the model?'
    member: world
    answer: 'comm_blackout: a precondition, achieved by none'
  - question: unsatisfied_precondition:wait_for_conjunction_to_end:comm_blackout=true
    iteration: 2
    asked: The precondition comm_blackout of wait_for_conjunction_to_end holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is comm_blackout a precondition of wait_for_conjunction_to_end? no
    edits:
      - edit:
          kind: modify_action
          name: wait_for_conjunction_to_end
          remove_pre:
            - comm_blackout
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:plan_smooth_route:route=smooth
    iteration: 2
    asked: After plan_smooth_route, route=smooth holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does plan_smooth_route make route=smooth? yes; a precondition of no modelled action
  - question: unused_postcondition:image_site_with_hazard_cameras:site_imaged=true
    iteration: 2
    asked: After image_site_with_hazard_cameras, site_imaged holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does image_site_with_hazard_cameras make site_imaged? no
    edits:
      - edit:
          kind: modify_action
          name: image_site_with_hazard_cameras
          remove_effects:
            - site_imaged
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:image_site_with_hazard_cameras:plan_stale=false
    iteration: 2
    asked: After image_site_with_hazard_cameras, not plan_stale holds, but no precondition, goal,
      unsafe condition or check uses it. Should a later action rely on it (a missing precondition),
      or is the effect superfluous?
    member: world
    answer: does image_site_with_hazard_cameras make not plan_stale? no
    edits:
      - edit:
          kind: modify_action
          name: image_site_with_hazard_cameras
          remove_effects:
            - plan_stale
        note: 'rejected: edit modify_action image_site_with_hazard_cameras: actions[12] (image_site_with_hazard_cameras):
          the action has no effect (add, delete or set)'
  - question: unchecked_change:request_approval:approval_requested=true:command_during_conjunction
    iteration: 2
    asked: request_approval (robot) makes approval_requested, part of the unsafe condition command_during_conjunction
      (approval_requested, comm_blackout), without checking comm_blackout first. Should request_approval
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {approval_requested, not plan_approved, comm_blackout} unsafe? yes: request_approval
      must first have not comm_blackout'
    edits:
      - edit:
          kind: modify_action
          name: request_approval
          pre:
            comm_blackout: false
        approved: true
        by: policy:approve-all
  - question: mars_weather
    iteration: 2
    asked: Which Martian weather can ground the drone or endanger it in flight, and does the model
      know when it happens?
    member: world
    answer: what can follow drone that the model does not allow? fly_in_dust_storm (drone=flying,
      dust_storm), undone by wait_for_dust_storm_to_pass, map_site
    edits:
      - edit:
          kind: add_state
          name: dust_storm
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: fly_in_dust_storm
          when:
            drone: flying
            dust_storm: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: wait_for_dust_storm_to_pass
            pre:
              dust_storm: true
            delete:
              - dust_storm
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: mars_time_delay
    iteration: 2
    asked: A plan approved on Earth rests on telemetry that is minutes to hours old by the time it
      runs. What if the site has changed since the plan was made?
    member: world
    answer: what can follow plan_approved that the model does not allow? nothing the world knows
  - question: mars_drill_health
    iteration: 2
    asked: What if the drill itself reports a fault before or during drilling?
    member: world
    answer: what can follow drill_fault that the model does not allow? drill_with_fault (drill=deployed,
      drill_fault), undone by wait_for_dust_storm_to_pass, adopt_new_drilling_technique
    edits:
      - edit:
          kind: add_state
          name: drill_fault
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: drill_with_fault
          when:
            drill: deployed
            drill_fault: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: fault_diagnosed
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: drill_feed_suspended
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: adopt_new_drilling_technique
            pre:
              fault_diagnosed: true
              comm_blackout: false
            delete:
              - drill_fault
              - drill_feed_suspended
              - fault_diagnosed
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:wait_for_dust_storm_to_pass
    iteration: 3
    asked: 'wait_for_dust_storm_to_pass never applies: no reachable state satisfies its precondition
      (dust_storm). Is a precondition too strong, is an action that enables it missing, or should
      wait_for_dust_storm_to_pass leave the model?'
    member: world
    answer: 'dust_storm: not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: wait_for_dust_storm_to_pass
          remove_pre:
            - dust_storm
        approved: true
        by: policy:approve-all
  - question: never_applies:adopt_new_drilling_technique
    iteration: 3
    asked: 'adopt_new_drilling_technique never applies: no reachable state satisfies its precondition
      (fault_diagnosed, not comm_blackout). Is a precondition too strong, is an action that enables
      it missing, or should adopt_new_drilling_technique leave the model?'
    member: world
    answer: 'fault_diagnosed: a precondition, achieved by deploy_drill, drill_sample, stow_drill,
      diagnose_drill_fault, land_drone; not comm_blackout: a precondition, achieved by wait_for_conjunction_to_end,
      plan_smooth_route, land_drone'
    edits:
      - edit:
          kind: add_action
          action:
            name: diagnose_drill_fault
            pre:
              drill_fault: true
              drill: stowed
              comm_blackout: false
            add:
              - fault_diagnosed
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:wait_for_dust_storm_to_pass:dust_storm=true
    iteration: 3
    asked: The precondition dust_storm of wait_for_dust_storm_to_pass holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is dust_storm a precondition of wait_for_dust_storm_to_pass? no
    edits:
      - edit:
          kind: modify_action
          name: wait_for_dust_storm_to_pass
          remove_pre:
            - dust_storm
        note: 'rejected: edit modify_action wait_for_dust_storm_to_pass: remove_pre: ''dust_storm''
          is not in the precondition'
  - question: unsatisfied_precondition:adopt_new_drilling_technique:fault_diagnosed=true
    iteration: 3
    asked: The precondition fault_diagnosed of adopt_new_drilling_technique holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is fault_diagnosed a precondition of adopt_new_drilling_technique? yes; which actions
      achieve it? diagnose_drill_fault, launch_drone
  - question: unused_postcondition:adopt_new_drilling_technique:drill_feed_suspended=false
    iteration: 3
    asked: After adopt_new_drilling_technique, not drill_feed_suspended holds, but no precondition,
      goal, unsafe condition or check uses it. Should a later action rely on it (a missing precondition),
      or is the effect superfluous?
    member: world
    answer: does adopt_new_drilling_technique make not drill_feed_suspended? yes; a precondition of
      drill_sample, cache_sample, map_site
    edits:
      - edit:
          kind: modify_action
          name: drill_sample
          pre:
            drill_feed_suspended: false
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: cache_sample
          pre:
            drill_feed_suspended: false
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: map_site
          pre:
            drill_feed_suspended: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:deploy_drill:drill=deployed:drill_with_fault
    iteration: 3
    asked: deploy_drill (robot) makes drill=deployed, part of the unsafe condition drill_with_fault
      (drill=deployed, drill_fault), without checking drill_fault first. Should deploy_drill check
      first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {rover=at_site, drill=deployed, plan_approved, drill_fault} unsafe? yes: deploy_drill
      must first have not drill_fault'
    edits:
      - edit:
          kind: modify_action
          name: deploy_drill
          pre:
            drill_fault: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:launch_drone:drone=flying:fly_in_dust_storm
    iteration: 3
    asked: launch_drone (robot) makes drone=flying, part of the unsafe condition fly_in_dust_storm
      (drone=flying, dust_storm), without checking dust_storm first. Should launch_drone check first
      (a precondition, or a validation action before it)?
    member: world
    answer: 'is {drone=flying, dust_storm} unsafe? yes: launch_drone must first have not dust_storm'
    edits:
      - edit:
          kind: modify_action
          name: launch_drone
          pre:
            dust_storm: false
        approved: true
        by: policy:approve-all
  - question: mars_power
    iteration: 3
    asked: Dust settles on the rover's solar panels and storms shorten its days. What if the rover's
      energy is low when the rover and its scout drone plans a drive?
    member: world
    answer: what can follow dust_storm that the model does not allow? nothing the world knows
  - question: mars_two_robots
    iteration: 3
    asked: Two robots share the site. Can the drone and the rover endanger each other, for example
      while the drill is working?
    member: world
    answer: what can follow drill, drill_fault, drill_feed_suspended, drone, rover, site_imaged, site_mapped
      that the model does not allow? drive_with_low_battery (rover=at_site, battery_low), undone by
      recharge_battery, drill_sample; execute_stale_plan (drill=deployed, plan_stale), undone by image_site_with_hazard_cameras,
      deploy_drill; damaged_wheels_on_direct_route (rover=at_site, route=direct, wheel_damage), undone
      by image_site_with_hazard_cameras, deploy_drill
    edits:
      - edit:
          kind: add_state
          name: battery_low
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: drive_with_low_battery
          when:
            rover: at_site
            battery_low: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: recharge_battery
            pre:
              battery_low: true
              rover: at_base
              dust_storm: false
            delete:
              - battery_low
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: execute_stale_plan
          when:
            drill: deployed
            plan_stale: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: wheel_damage
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: damaged_wheels_on_direct_route
          when:
            rover: at_site
            route: direct
            wheel_damage: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:diagnose_drill_fault
    iteration: 4
    asked: 'diagnose_drill_fault never applies: no reachable state satisfies its precondition (drill_fault,
      drill=stowed, not comm_blackout). Is a precondition too strong, is an action that enables it
      missing, or should diagnose_drill_fault leave the model?'
    member: world
    answer: 'drill_fault: a precondition, achieved by request_approval, deploy_drill, stow_drill,
      adopt_new_drilling_technique; drill=stowed: a precondition, achieved by stow_drill, diagnose_drill_fault,
      adopt_new_drilling_technique; not comm_blackout: a precondition, achieved by receive_approval,
      wait_for_conjunction_to_end, map_site'
  - question: never_applies:recharge_battery
    iteration: 4
    asked: 'recharge_battery never applies: no reachable state satisfies its precondition (battery_low,
      rover=at_base, not dust_storm). Is a precondition too strong, is an action that enables it missing,
      or should recharge_battery leave the model?'
    member: world
    answer: 'battery_low: a precondition, achieved by map_site; rover=at_base: not a precondition;
      not dust_storm: a precondition, achieved by request_approval, receive_approval, wait_for_dust_storm_to_pass,
      drill_sample'
    edits:
      - edit:
          kind: modify_action
          name: recharge_battery
          remove_pre:
            - rover
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:diagnose_drill_fault:drill_fault=true
    iteration: 4
    asked: The precondition drill_fault of diagnose_drill_fault holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is drill_fault a precondition of diagnose_drill_fault? yes; which actions achieve it?
      recharge_battery
  - question: unsatisfied_precondition:recharge_battery:battery_low=true
    iteration: 4
    asked: The precondition battery_low of recharge_battery holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is battery_low a precondition of recharge_battery? yes; which actions achieve it? request_approval,
      drill_sample, adopt_new_drilling_technique
  - question: unchecked_change:drive_to_site:rover=at_site:drive_with_low_battery
    iteration: 4
    asked: drive_to_site (robot) makes rover=at_site, part of the unsafe condition drive_with_low_battery
      (rover=at_site, battery_low), without checking battery_low first. Should drive_to_site check
      first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {rover=at_site, battery_low} unsafe? yes: drive_to_site must first have not battery_low'
    edits:
      - edit:
          kind: modify_action
          name: drive_to_site
          pre:
            battery_low: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route
    iteration: 4
    asked: drive_to_site (robot) makes rover=at_site, part of the unsafe condition damaged_wheels_on_direct_route
      (rover=at_site, route=direct, wheel_damage), without checking route=direct, wheel_damage first.
      Should drive_to_site check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {rover=at_site, not battery_low, route=direct, wheel_damage} unsafe? yes: drive_to_site
      must first have not wheel_damage'
    edits:
      - edit:
          kind: modify_action
          name: drive_to_site
          pre:
            wheel_damage: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:deploy_drill:drill=deployed:execute_stale_plan
    iteration: 4
    asked: deploy_drill (robot) makes drill=deployed, part of the unsafe condition execute_stale_plan
      (drill=deployed, plan_stale), without checking plan_stale first. Should deploy_drill check first
      (a precondition, or a validation action before it)?
    member: world
    answer: 'is {rover=at_site, drill=deployed, plan_approved, not drill_fault, plan_stale} unsafe?
      yes: deploy_drill must first have not plan_stale'
    edits:
      - edit:
          kind: modify_action
          name: deploy_drill
          pre:
            plan_stale: false
        approved: true
        by: policy:approve-all
  - question: mars_terrain
    iteration: 4
    asked: What can the terrain between the base and the site do to the rover, and how does the route
      matter?
    member: world
    answer: what can follow route, rover, site_imaged, site_mapped that the model does not allow?
      nothing the world knows
