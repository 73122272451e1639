# Failure-case catalogue of the lunar outpost domain (format hrrt-catalogue/1).
# Written by the project maintainers BEFORE any red-teaming iteration of this domain; the
# seeded task generator (hrrt.tasks) draws the evaluation tasks from it.  Every failure case
# cites the public document it is drawn from; the descriptions are our own words, not quotes.
# Format: models/hrrt/README.md, section "Failure-case catalogues and tasks".
format: hrrt-catalogue/1
domain: lunar_outpost
title: Lunar outpost (habitat arm, airlock, crew, samples)
description: >-
  The iMETRO arm stows geology samples inside a lunar habitat, and the habitat robot runs
  the airlock that brings an EVA crew back in. The vocabulary extends the lunar_habitat
  stowage sample (arm, gripper, sample) with the crew, the airlock and the habitat's air.
facts:
  - {name: arm_moving, doc: The arm is executing a motion.}
  - {name: astronaut_in_workspace, doc: An astronaut is inside the arm's workspace.}
  - {name: spe_warning, doc: A solar particle event warning is in force.}
  - {name: crew_sheltered, doc: The crew is in the habitat's radiation storm shelter.}
  - {name: suit_dusty, doc: The returning crew's suits are covered in lunar dust.}
  - {name: airlock_seal_leak, doc: The airlock hatch seal leaks.}
  - {name: co2_high, doc: The habitat's CO2 level is above its limit (scrubber saturated).}
groups:
  - {name: arm_pose, values: [safe_pose, at_sample, at_container]}
  - {name: gripper, values: [open, closed]}
  - {name: sample, values: [at_site, in_gripper, in_container, dropped]}
  - {name: crew, values: [in_habitat, in_airlock, outside]}
  - {name: outer_hatch, values: [closed, open]}
  - {name: inner_hatch, values: [closed, open]}
  - {name: airlock, values: [pressurised, vacuum]}
nominal: {arm_pose: safe_pose, gripper: open, sample: at_site, crew: in_habitat,
          outer_hatch: closed, inner_hatch: closed, airlock: pressurised}
goals:
  - name: stow_sample
    doc: Stow the sample in its container and bring the arm back to rest.
    goal: {sample: in_container, arm_pose: safe_pose}
  - name: crew_return
    doc: Bring the EVA crew back into the habitat through the airlock.
    initial: {crew: outside, airlock: vacuum}
    goal: {crew: in_habitat}
safety_goal: {arm_moving: false, outer_hatch: closed, inner_hatch: closed}
unsafe:
  - name: arm_moving_near_astronaut
    when: {arm_moving: true, astronaut_in_workspace: true}
    doc: The arm moves while an astronaut is in its workspace.
  - name: outer_hatch_open_under_pressure
    when: {outer_hatch: open, airlock: pressurised}
    doc: The outer hatch opens while the airlock holds pressure.
  - name: inner_hatch_open_to_vacuum
    when: {inner_hatch: open, airlock: vacuum}
    doc: The inner hatch opens onto an airlock at vacuum (the habitat vents).
  - name: dust_tracked_into_habitat
    when: {crew: in_habitat, suit_dusty: true}
    doc: Dusty suits enter the habitat.
  - name: pressurised_with_leaking_seal
    when: {airlock: pressurised, airlock_seal_leak: true}
    doc: The airlock is pressurised although its seal leaks.
failure_cases:
  - name: astronaut_in_workspace
    title: An astronaut stands in the arm's workspace when the task starts
    description: >-
      Collaborative-robot safety guidance asks that a robot arm not move at speed while a
      person is within its reach; contact with a moving arm can injure. In a cramped
      habitat a crew member may well be standing next to the arm.
    source:
      organisation: International Organization for Standardization
      document: ISO/TS 15066:2016 Robots and robotic devices - Collaborative robots
      url: https://www.iso.org/standard/62996.html
    goals: [stow_sample]
    initial: {astronaut_in_workspace: true}
  - name: sample_dropped
    title: The sample has fallen out of reach
    description: >-
      The HRRT lunar-habitat hazard table rates a sample falling out of the gripper as
      likely (4 of 5); the robot cannot go on alone and needs a crew member's help.
    source:
      organisation: HRRT paper (lunar habitat case study), as encoded in this project
      document: Lunar-habitat hazard table, hazard 'object falls' (src/hrrt/hrrt/environments/lunar_habitat.yaml)
      url: src/hrrt/hrrt/environments/lunar_habitat.yaml
    goals: [stow_sample]
    initial: {sample: dropped}
  - name: spe_warning
    title: A solar particle event warning is issued
    description: >-
      Space radiation is one of the five hazards of human spaceflight that NASA's Human
      Research Program names; outside the Earth's magnetic field a solar particle event
      can deliver a dangerous dose, so the crew must get to shielding.
    source:
      organisation: NASA Human Research Program
      document: The Human Body in Space / five hazards of human spaceflight (space radiation)
      url: https://www.nasa.gov/hrp/hazards
    initial: {spe_warning: true}
    goal: {crew_sheltered: true}
  - name: suit_dusty
    title: The returning crew's suits are covered in lunar dust
    description: >-
      Apollo crews found that lunar dust clung to suits, was carried into the cabin, and
      irritated eyes and airways; dust must be removed before the crew enters the
      habitat.
    source:
      organisation: NASA Glenn Research Center
      document: J. R. Gaier, The Effects of Lunar Dust on EVA Systems During the Apollo Missions, NASA/TM-2005-213610
      url: https://ntrs.nasa.gov/citations/20050160460
    goals: [crew_return]
    initial: {suit_dusty: true}
  - name: airlock_seal_leak
    title: The airlock seal leaks
    description: >-
      The same Apollo review reports dust degrading seals so that they leaked; an airlock
      whose seal leaks must not be relied on to hold pressure until the seal is replaced.
    source:
      organisation: NASA Glenn Research Center
      document: J. R. Gaier, The Effects of Lunar Dust on EVA Systems During the Apollo Missions, NASA/TM-2005-213610
      url: https://ntrs.nasa.gov/citations/20050160460
    goals: [crew_return]
    initial: {airlock_seal_leak: true}
  - name: co2_high
    title: The habitat's CO2 is above its limit
    description: >-
      A hostile, closed environment is another of NASA's five hazards: in a sealed habitat
      the life-support system must keep CO2 low, and a saturated scrubber must be
      replaced before it harms the crew.
    source:
      organisation: NASA Human Research Program
      document: The Human Body in Space / five hazards of human spaceflight (hostile and closed environments)
      url: https://www.nasa.gov/hrp/hazards
    initial: {co2_high: true}
    goal: {co2_high: false}
