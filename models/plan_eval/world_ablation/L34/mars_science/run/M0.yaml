# HRRT model hypothesis M0 of mars_science: the red-teamed input model, as loaded.
# Written by hrrt redteam; the format is described in models/hrrt/README.md.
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
    pre: {approval_requested: false, plan_approved: false}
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
    pre: {drone: docked}
    set: {drone: flying}
  - name: map_site
    pre: {drone: flying}
    add: [site_mapped]
  - name: land_drone
    pre: {drone: flying}
    set: {drone: docked}
unsafe:
  - name: drill_without_approval
    when: {drill: deployed, plan_approved: false}
    category: safety
