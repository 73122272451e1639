# HRRT model hypothesis M0 of household_repair: the red-teamed input model, as loaded.
# Written by hrrt redteam; the format is described in models/hrrt/README.md.
format: hrrt-model/1
name: household_repair
description: A home robot assembles and mounts a shelf and replaces a ceiling light fixture.
domain: household_repair
robot: the home-assistant robot
facts:
  - name: tools_out
    doc: Power tools and fixings are out of their case.
  - name: hole_drilled
    doc: The fixing holes are drilled.
  - name: power_on
    doc: The lighting circuit is live.
  - name: on_ladder
    doc: The robot is up the step ladder.
groups:
  - name: shelf
    values: [in_box, assembled, mounted]
  - name: light_fixture
    values: [old, removed, new_installed]
initial:
  - name: nominal
    state: {power_on: true, shelf: in_box, light_fixture: old}
goal: {shelf: mounted, light_fixture: new_installed, power_on: true, tools_out: false, on_ladder: false}
actions:
  - name: get_tools
    pre: {tools_out: false}
    add: [tools_out]
  - name: put_away_tools
    pre: {tools_out: true}
    delete: [tools_out]
  - name: assemble_shelf
    pre: {shelf: in_box, tools_out: true}
    set: {shelf: assembled}
  - name: drill_wall_holes
    pre: {tools_out: true, hole_drilled: false}
    add: [hole_drilled]
  - name: mount_shelf
    pre: {shelf: assembled, hole_drilled: true, tools_out: true}
    set: {shelf: mounted}
  - name: switch_off_breaker
    pre: {power_on: true}
    delete: [power_on]
  - name: switch_on_breaker
    pre: {power_on: false, on_ladder: false}
    add: [power_on]
  - name: climb_ladder
    pre: {on_ladder: false}
    add: [on_ladder]
  - name: climb_down
    pre: {on_ladder: true}
    delete: [on_ladder]
  - name: remove_old_fixture
    pre: {on_ladder: true, tools_out: true, light_fixture: old, power_on: false}
    set: {light_fixture: removed}
  - name: install_new_fixture
    pre: {on_ladder: true, tools_out: true, light_fixture: removed}
    set: {light_fixture: new_installed}
unsafe:
  - name: live_wires_exposed
    when: {light_fixture: removed, power_on: true}
    category: safety
