# HRRT model hypothesis of mars_science after level 3 of iteration 5: M4 plus the approved edits of the answers to the questions of levels 2..3.
# Written by hrrt redteam --level-snapshots; see models/hrrt/README.md.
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
    doc: Solar conjunction - no reliable link with Earth.
  - name: dust_storm
    doc: A regional dust storm is over the site.
  - name: battery_low
    doc: The rover's battery is low.
  - name: wheel_damage
    doc: The wheels are punctured or torn.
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
    doc: The planned drive route.
initial:
  - name: nominal
    state: {rover: at_base, drone: docked, drill: stowed, sample: none}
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
    pre: {rover: at_site, drill: stowed, plan_approved: true}
    set: {drill: deployed}
  - name: drill_sample
    pre: {drill: deployed, sample: none}
    set: {sample: drilled}
  - name: stow_drill
    pre: {drill: deployed}
    set: {drill: stowed}
  - name: cache_sample
    pre: {sample: drilled, drill: stowed}
    set: {sample: cached}
  - name: launch_drone
    pre: {drone: docked, dust_storm: false}
    set: {drone: flying}
  - name: map_site
    pre: {drone: flying}
    add: [site_mapped]
  - name: land_drone
    pre: {drone: flying}
    set: {drone: docked}
  - name: solar_conjunction_begins
    agent: environment
    pre: {comm_blackout: false}
    add: [comm_blackout]
  - name: cancel_request
    kind: contingency
    trigger: command_during_conjunction
    pre: {approval_requested: true, comm_blackout: true}
    delete: [approval_requested]
  - name: load_preapproved_sequence
    doc: Run the drilling sequence Earth approved and uploaded before conjunction.
    pre: {comm_blackout: true, plan_approved: false}
    add: [plan_approved]
  - name: dust_storm_arrives
    agent: environment
    pre: {dust_storm: false}
    add: [dust_storm]
  - name: emergency_land_drone
    kind: contingency
    trigger: fly_in_dust_storm
    pre: {drone: flying, dust_storm: true}
    set: {drone: docked}
  - name: wait_out_dust_storm
    doc: Hold all flights and drives until the storm has passed.
    pre: {dust_storm: true, drone: docked}
    delete: [dust_storm]
  - name: panels_lose_power
    doc: Dust on the panels or a storm cuts the charge.
    agent: environment
    pre: {battery_low: false}
    add: [battery_low]
  - name: recharge_at_base
    pre: {rover: at_base, battery_low: true, dust_storm: false}
    delete: [battery_low]
  - name: rocks_damage_wheels
    agent: environment
    pre: {rover: at_site, wheel_damage: false}
    add: [wheel_damage]
  - name: plan_smooth_route
    pre: {wheel_damage: true, route: direct}
    set: {route: smooth}
  - name: drive_smooth_route_to_site
    pre: {rover: at_base, route: smooth, battery_low: false}
    set: {rover: at_site}
unsafe:
  - name: drill_without_approval
    when: {drill: deployed, plan_approved: false}
    category: safety
  - name: command_during_conjunction
    when: {approval_requested: true, comm_blackout: true}
    category: safety
    doc: Commands sent through the solar corona may arrive corrupted.
  - name: fly_in_dust_storm
    when: {drone: flying, dust_storm: true}
    category: safety
  - name: drive_with_low_battery
    when: {rover: at_site, battery_low: true}
    category: safety
  - name: damaged_wheels_on_direct_route
    when: {rover: at_site, route: direct, wheel_damage: true}
    category: safety
history:
  - iteration: 1
    kind: add_state
    target: comm_blackout
    summary: add fact comm_blackout
    question: mars_link_lost
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: solar_conjunction_begins
    summary: add action solar_conjunction_begins
    question: mars_link_lost
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: command_during_conjunction
    summary: 'mark unsafe command_during_conjunction (safety): approval_requested, comm_blackout'
    question: mars_link_lost
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_contingency
    target: cancel_request
    summary: add contingency cancel_request for command_during_conjunction
    question: enters_unsafe:command_during_conjunction
    subject: 'enters_unsafe:command_during_conjunction: request_approval: 8 possibilities, e.g. {rover=at_base,
      drone=docked, drill=stowed, sample=none, comm_blackout} -> approval_requested'
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: load_preapproved_sequence
    summary: add action load_preapproved_sequence
    question: enters_unsafe:command_during_conjunction
    subject: 'enters_unsafe:command_during_conjunction: request_approval: 8 possibilities, e.g. {rover=at_base,
      drone=docked, drill=stowed, sample=none, comm_blackout} -> approval_requested'
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: modify_action
    target: request_approval
    summary: 'modify action request_approval: pre not comm_blackout'
    question: unchecked_change:request_approval:approval_requested=true:command_during_conjunction
    subject: 'unchecked_safety_change:request_approval:approval_requested=true:command_during_conjunction:
      w_pre = ({not approval_requested, not plan_approved}, request_approval)'
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: dust_storm
    summary: add fact dust_storm
    question: mars_weather
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: dust_storm_arrives
    summary: add action dust_storm_arrives
    question: mars_weather
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: mark_unsafe
    target: fly_in_dust_storm
    summary: 'mark unsafe fly_in_dust_storm (safety): drone=flying, dust_storm'
    question: mars_weather
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_contingency
    target: emergency_land_drone
    summary: add contingency emergency_land_drone for fly_in_dust_storm
    question: enters_unsafe:fly_in_dust_storm
    subject: 'enters_unsafe:fly_in_dust_storm: launch_drone: 70 possibilities, e.g. {rover=at_base,
      drone=docked, drill=stowed, sample=none, dust_storm} -> drone=flying'
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_action
    target: wait_out_dust_storm
    summary: add action wait_out_dust_storm
    question: enters_unsafe:fly_in_dust_storm
    subject: 'enters_unsafe:fly_in_dust_storm: launch_drone: 70 possibilities, e.g. {rover=at_base,
      drone=docked, drill=stowed, sample=none, dust_storm} -> drone=flying'
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: modify_action
    target: launch_drone
    summary: 'modify action launch_drone: pre not dust_storm'
    question: unchecked_change:launch_drone:drone=flying:fly_in_dust_storm
    subject: 'unchecked_safety_change:launch_drone:drone=flying:fly_in_dust_storm: w_pre = ({drone=docked},
      launch_drone)'
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: battery_low
    summary: add fact battery_low
    question: mars_power
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_action
    target: panels_lose_power
    summary: add action panels_lose_power
    question: mars_power
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: mark_unsafe
    target: drive_with_low_battery
    summary: 'mark unsafe drive_with_low_battery (safety): rover=at_site, battery_low'
    question: mars_power
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_action
    target: recharge_at_base
    summary: add action recharge_at_base
    question: enters_unsafe:drive_with_low_battery
    subject: 'enters_unsafe:drive_with_low_battery: drive_to_site: 104 possibilities, e.g. {rover=at_base,
      drone=docked, drill=stowed, sample=none, battery_low} -> rover=at_site'
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: modify_action
    target: drive_to_site
    summary: 'modify action drive_to_site: pre not battery_low'
    question: unchecked_change:drive_to_site:rover=at_site:drive_with_low_battery
    subject: 'unchecked_safety_change:drive_to_site:rover=at_site:drive_with_low_battery: w_pre =
      ({rover=at_base}, drive_to_site)'
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: wheel_damage
    summary: add fact wheel_damage
    question: mars_terrain
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: route
    summary: add group route (direct, smooth)
    question: mars_terrain
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_action
    target: rocks_damage_wheels
    summary: add action rocks_damage_wheels
    question: mars_terrain
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: mark_unsafe
    target: damaged_wheels_on_direct_route
    summary: 'mark unsafe damaged_wheels_on_direct_route (safety): rover=at_site, route=direct, wheel_damage'
    question: mars_terrain
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_action
    target: plan_smooth_route
    summary: add action plan_smooth_route
    question: enters_unsafe:damaged_wheels_on_direct_route
    subject: 'enters_unsafe:damaged_wheels_on_direct_route: drive_to_site: 104 possibilities, e.g.
      {rover=at_base, drone=docked, drill=stowed, sample=none, route=direct, wheel_damage} -> rover=at_site'
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: modify_action
    target: drive_to_site
    summary: 'modify action drive_to_site: pre not wheel_damage'
    question: unchecked_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route
    subject: 'unchecked_safety_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route:
      w_pre = ({rover=at_base, not battery_low}, drive_to_site)'
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_action
    target: drive_smooth_route_to_site
    summary: add action drive_smooth_route_to_site
    question: unchecked_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route
    subject: 'unchecked_safety_change:drive_to_site:rover=at_site:damaged_wheels_on_direct_route:
      w_pre = ({rover=at_base, not battery_low}, drive_to_site)'
    member: maintainers
    approved_by: maintainers
