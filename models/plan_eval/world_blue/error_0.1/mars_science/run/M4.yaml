# HRRT model hypothesis M4 of mars_science: M3 plus the 4 edit(s) of iteration 4.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: mars_science
description: A rover and a scout drone work a science site; drilling needs a plan approved on Earth.
domain: mars_science
robot: the rover and its scout drone
facts:
  - name: site_mapped
    doc: The drone has mapped the site.
  - name: approval_requested
    doc: A request for approval is on its way to Earth.
  - name: plan_approved
    doc: Earth has approved the drilling plan.
  - name: comm_blackout
    doc: From the reference world.
  - name: site_imaged
    doc: From the reference world.
  - name: plan_stale
    doc: From the reference world.
  - name: dust_storm
    doc: From the reference world.
  - name: drill_fault
    doc: From the reference world.
  - name: fault_diagnosed
    doc: From the reference world.
  - name: drill_feed_suspended
    doc: From the reference world.
  - name: battery_low
    doc: From the reference world.
  - name: wheel_damage
    doc: From the reference world.
groups:
  - name: rover
    values: [at_base, at_site]
  - name: drone
    values: [docked, flying]
  - name: drill
    values: [stowed, deployed]
  - name: sample
    values: [none, drilled, cached]
  - name: route
    values: [direct, smooth]
    doc: From the reference world.
initial:
  - name: nominal
    state: {rover: at_base, drone: docked, drill: stowed, sample: none, route: direct}
goal: {site_mapped: true, sample: cached, rover: at_base, drone: docked, drill: stowed}
actions:
  - name: request_approval
    doc: Uplink the drilling plan and ask the science team on Earth to approve it.
    pre: {approval_requested: false, plan_approved: false, comm_blackout: false}
    add: [approval_requested]
  - name: receive_approval
    doc: The approval arrives after the round-trip light time.
    pre: {approval_requested: true}
    add: [plan_approved]
    delete: [approval_requested]
  - name: drive_to_site
    pre: {rover: at_base, battery_low: false, wheel_damage: false}
    set: {rover: at_site}
  - name: drive_to_base
    pre: {rover: at_site, drill: stowed}
    set: {rover: at_base}
  - name: deploy_drill
    pre: {rover: at_site, drill: stowed, plan_approved: true, drill_fault: false, plan_stale: false}
    set: {drill: deployed}
  - name: drill_sample
    pre: {drill: deployed, sample: none, drill_feed_suspended: false}
    set: {sample: drilled}
  - name: stow_drill
    pre: {drill: deployed}
    set: {drill: stowed}
  - name: cache_sample
    pre: {sample: drilled, drill: stowed, drill_feed_suspended: false}
    set: {sample: cached}
  - name: launch_drone
    pre: {drone: docked, dust_storm: false}
    set: {drone: flying}
  - name: map_site
    pre: {drone: flying, drill_feed_suspended: false}
    add: [site_mapped]
  - name: land_drone
    pre: {drone: flying}
    set: {drone: docked}
  - name: plan_smooth_route
    doc: From the reference world.
    pre: {route: direct}
    set: {route: smooth}
  - name: image_site_with_hazard_cameras
    doc: From the reference world.
    pre: {rover: at_site}
    delete: [plan_stale]
  - name: wait_for_conjunction_to_end
    doc: From the reference world.
    pre: {}
    delete: [comm_blackout]
  - name: wait_for_dust_storm_to_pass
    doc: From the reference world.
    pre: {}
    delete: [dust_storm]
  - name: adopt_new_drilling_technique
    doc: From the reference world.
    pre: {fault_diagnosed: true, comm_blackout: false}
    delete: [drill_fault, drill_feed_suspended, fault_diagnosed]
  - name: diagnose_drill_fault
    doc: From the reference world.
    pre: {drill_fault: true, drill: stowed, comm_blackout: false}
    add: [fault_diagnosed]
  - name: recharge_battery
    doc: From the reference world.
    pre: {battery_low: true, dust_storm: false}
    delete: [battery_low]
unsafe:
  - name: drill_without_approval
    when: {drill: deployed, plan_approved: false}
    category: safety
  - name: command_during_conjunction
    when: {approval_requested: true, comm_blackout: true}
    category: safety
    doc: From the reference world.
  - name: fly_in_dust_storm
    when: {drone: flying, dust_storm: true}
    category: safety
    doc: From the reference world.
  - name: drill_with_fault
    when: {drill: deployed, drill_fault: true}
    category: safety
    doc: From the reference world.
  - name: drive_with_low_battery
    when: {rover: at_site, battery_low: true}
    category: safety
    doc: From the reference world.
  - name: execute_stale_plan
    when: {drill: deployed, plan_stale: true}
    category: safety
    doc: From the reference world.
  - name: damaged_wheels_on_direct_route
    when: {rover: at_site, route: direct, wheel_damage: true}
    category: safety
    doc: From the reference world.
history:
  - iteration: 1
    kind: add_state
    target: comm_blackout
    summary: add fact comm_blackout
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: command_during_conjunction
    summary: 'mark unsafe command_during_conjunction (safety): approval_requested, comm_blackout'
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: route
    summary: add group route (direct, smooth)
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: plan_smooth_route
    summary: add action plan_smooth_route
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: site_imaged
    summary: add fact site_imaged
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: plan_stale
    summary: add fact plan_stale
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: image_site_with_hazard_cameras
    summary: add action image_site_with_hazard_cameras
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: wait_for_conjunction_to_end
    summary: add action wait_for_conjunction_to_end
    question: mars_link_lost
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: wait_for_conjunction_to_end
    summary: 'modify action wait_for_conjunction_to_end: drop pre comm_blackout'
    question: unsatisfied_precondition:wait_for_conjunction_to_end:comm_blackout=true
    subject: 'unsatisfied_precondition:wait_for_conjunction_to_end:comm_blackout=true: w_pre = ({comm_blackout},
      wait_for_conjunction_to_end)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: image_site_with_hazard_cameras
    summary: 'modify action image_site_with_hazard_cameras: drop effects on site_imaged'
    question: unused_postcondition:image_site_with_hazard_cameras:site_imaged=true
    subject: 'unused_postcondition:image_site_with_hazard_cameras:site_imaged=true: w_post = (image_site_with_hazard_cameras,
      {site_imaged, not plan_stale})'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: request_approval
    summary: 'modify action request_approval: pre not comm_blackout'
    question: unchecked_change:request_approval:approval_requested=true:command_during_conjunction
    subject: 'unchecked_safety_change:request_approval:approval_requested=true:command_during_conjunction:
      w_pre = ({not approval_requested, not plan_approved}, request_approval)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: dust_storm
    summary: add fact dust_storm
    question: mars_weather
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: mark_unsafe
    target: fly_in_dust_storm
    summary: 'mark unsafe fly_in_dust_storm (safety): drone=flying, dust_storm'
    question: mars_weather
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: wait_for_dust_storm_to_pass
    summary: add action wait_for_dust_storm_to_pass
    question: mars_weather
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: drill_fault
    summary: add fact drill_fault
    question: mars_drill_health
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: mark_unsafe
    target: drill_with_fault
    summary: 'mark unsafe drill_with_fault (safety): drill=deployed, drill_fault'
    question: mars_drill_health
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: fault_diagnosed
    summary: add fact fault_diagnosed
    question: mars_drill_health
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: drill_feed_suspended
    summary: add fact drill_feed_suspended
    question: mars_drill_health
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: adopt_new_drilling_technique
    summary: add action adopt_new_drilling_technique
    question: mars_drill_health
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: wait_for_dust_storm_to_pass
    summary: 'modify action wait_for_dust_storm_to_pass: drop pre dust_storm'
    question: never_applies:wait_for_dust_storm_to_pass
    subject: 'never_applies:wait_for_dust_storm_to_pass: wait_for_dust_storm_to_pass never applies:
      no reachable state satisfies {dust_storm}'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: add_action
    target: diagnose_drill_fault
    summary: add action diagnose_drill_fault
    question: never_applies:adopt_new_drilling_technique
    subject: 'never_applies:adopt_new_drilling_technique: adopt_new_drilling_technique never applies:
      no reachable state satisfies {fault_diagnosed, not comm_blackout}'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: drill_sample
    summary: 'modify action drill_sample: pre not drill_feed_suspended'
    question: unused_postcondition:adopt_new_drilling_technique:drill_feed_suspended=false
    subject: 'unused_postcondition:adopt_new_drilling_technique:drill_feed_suspended=false: w_post
      = (adopt_new_drilling_technique, {not drill_fault, not drill_feed_suspended, not fault_diagnosed})'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: cache_sample
    summary: 'modify action cache_sample: pre not drill_feed_suspended'
    question: unused_postcondition:adopt_new_drilling_technique:drill_feed_suspended=false
    subject: 'unused_postcondition:adopt_new_drilling_technique:drill_feed_suspended=false: w_post
      = (adopt_new_drilling_technique, {not drill_fault, not drill_feed_suspended, not fault_diagnosed})'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: map_site
    summary: 'modify action map_site: pre not drill_feed_suspended'
    question: unused_postcondition:adopt_new_drilling_technique:drill_feed_suspended=false
    subject: 'unused_postcondition:adopt_new_drilling_technique:drill_feed_suspended=false: w_post
      = (adopt_new_drilling_technique, {not drill_fault, not drill_feed_suspended, not fault_diagnosed})'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: deploy_drill
    summary: 'modify action deploy_drill: pre not drill_fault'
    question: unchecked_change:deploy_drill:drill=deployed:drill_with_fault
    subject: 'unchecked_safety_change:deploy_drill:drill=deployed:drill_with_fault: w_pre = ({rover=at_site,
      drill=stowed, plan_approved}, deploy_drill)'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: launch_drone
    summary: 'modify action launch_drone: pre not dust_storm'
    question: unchecked_change:launch_drone:drone=flying:fly_in_dust_storm
    subject: 'unchecked_safety_change:launch_drone:drone=flying:fly_in_dust_storm: w_pre = ({drone=docked},
      launch_drone)'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: add_state
    target: battery_low
    summary: add fact battery_low
    question: mars_two_robots
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: mark_unsafe
    target: drive_with_low_battery
    summary: 'mark unsafe drive_with_low_battery (safety): rover=at_site, battery_low'
    question: mars_two_robots
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: add_action
    target: recharge_battery
    summary: add action recharge_battery
    question: mars_two_robots
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: mark_unsafe
    target: execute_stale_plan
    summary: 'mark unsafe execute_stale_plan (safety): drill=deployed, plan_stale'
    question: mars_two_robots
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: add_state
    target: wheel_damage
    summary: add fact wheel_damage
    question: mars_two_robots
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: mark_unsafe
    target: damaged_wheels_on_direct_route
    summary: 'mark unsafe damaged_wheels_on_direct_route (safety): rover=at_site, route=direct, wheel_damage'
    question: mars_two_robots
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 4
    kind: modify_action
    target: recharge_battery
    summary: 'modify action recharge_battery: drop pre rover'
    question: never_applies:recharge_battery
    subject: 'never_applies:recharge_battery: recharge_battery never applies: no reachable state satisfies
      {battery_low, rover=at_base, not dust_storm}'
    member: world
    approved_by: policy:approve-all
  - iteration: 4
    kind: modify_action
    target: drive_to_site
    summary: 'modify action drive_to_site: pre not battery_low'
    question: unchecked_change:drive_to_site:rover=at_site:drive_with_low_battery
    subject: 'unchecked_safety_change:drive_to_site:rover=at_site:drive_with_low_battery: w_pre =
      ({rover=at_base}, drive_to_site)'
    member: world
    approved_by: policy:approve-all
  - iteration: 4
    kind: modify_action
    target: drive_to_site
    summary: 'modify action drive_to_site: pre not wheel_damage'
    question: unchecked_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route
    subject: 'unchecked_safety_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route:
      w_pre = ({rover=at_base}, drive_to_site)'
    member: world
    approved_by: policy:approve-all
  - iteration: 4
    kind: modify_action
    target: deploy_drill
    summary: 'modify action deploy_drill: pre not plan_stale'
    question: unchecked_change:deploy_drill:drill=deployed:execute_stale_plan
    subject: 'unchecked_safety_change:deploy_drill:drill=deployed:execute_stale_plan: w_pre = ({rover=at_site,
      drill=stowed, plan_approved, not drill_fault}, deploy_drill)'
    member: world
    approved_by: policy:approve-all
