# HRRT model hypothesis M3 of mars_science: M2 plus the 1 edit(s) of iteration 3.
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
  - name: dust_storm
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
    pre: {rover: at_base}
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
  - name: wait_for_conjunction_to_end
    doc: From the reference world.
    pre: {comm_blackout: true}
    delete: [comm_blackout]
  - name: wait_for_dust_storm_to_pass
    doc: From the reference world.
    pre: {dust_storm: true}
    delete: [dust_storm]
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
    kind: add_action
    target: wait_for_conjunction_to_end
    summary: add action wait_for_conjunction_to_end
    question: mars_link_lost
    subject: general question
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
  - iteration: 3
    kind: modify_action
    target: launch_drone
    summary: 'modify action launch_drone: pre not dust_storm'
    question: unchecked_change:launch_drone:drone=flying:fly_in_dust_storm
    subject: 'unchecked_safety_change:launch_drone:drone=flying:fly_in_dust_storm: w_pre = ({drone=docked},
      launch_drone)'
    member: world
    approved_by: policy:approve-all
