# Blue-team session recorded by hrrt redteam for model lunar_outpost
# (blue team: world model models/hrrt/lunar_outpost/world.pddl, error rate 0.1, seed 1; approval: all). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: lunar_outpost
answers:
  - question: enters_unsafe:arm_moving_near_astronaut
    iteration: 1
    asked: The model allows 24 possibilities (s, a, s') into the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), by approach_sample, carry_to_container, retreat, astronaut_enters;
      for example {arm_pose=safe_pose, gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed,
      inner_hatch=closed, airlock=pressurised, astronaut_in_workspace} --approach_sample--> {arm_pose=at_sample,
      gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed, inner_hatch=closed, airlock=pressurised,
      arm_moving, astronaut_in_workspace}. Which of them should be impossible (a precondition or a
      validation action before the action), and which can happen anyway and need a contingency that
      brings the robot back to a safe state?
    member: world
    answer: is {arm_moving, astronaut_in_workspace} unsafe? yes
  - question: enters_unsafe:arm_moving_near_astronaut/accepted_mitigation
    iteration: 1
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles arm_moving_near_astronaut when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: never_applies:admit_crew_to_airlock
    iteration: 1
    asked: 'admit_crew_to_airlock never applies: no reachable state satisfies its precondition (crew=outside,
      outer_hatch=open). Is a precondition too strong, is an action that enables it missing, or should
      admit_crew_to_airlock leave the model?'
    member: world
    answer: 'crew=outside: a precondition, achieved by wait_for_astronaut_to_leave, request_crew_assistance,
      depressurise_airlock, admit_crew_to_habitat, close_inner_hatch; outer_hatch=open: a precondition,
      achieved by finish_motion, replace_co2_cartridge, open_outer_hatch'
    edits:
      - edit:
          kind: add_state
          name: clear_request_made
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: wait_for_astronaut_to_leave
            pre:
              astronaut_in_workspace: true
              clear_request_made: true
              arm_moving: false
            delete:
              - astronaut_in_workspace
              - clear_request_made
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: crew_sheltered
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: crew_assisting
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: depressurise_airlock
            pre:
              airlock: pressurised
              outer_hatch: closed
              inner_hatch: closed
            set:
              airlock: vacuum
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: co2_high
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: spare_co2_cartridge
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: replace_co2_cartridge
            pre:
              co2_high: true
              spare_co2_cartridge: true
              crew: in_habitat
              crew_sheltered: false
            delete:
              - co2_high
              - spare_co2_cartridge
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: request_crew_assistance
            pre:
              sample: dropped
              crew: in_habitat
              crew_sheltered: false
            add:
              - crew_assisting
            doc: From the reference world.
        note: 'rejected: edit add_action request_crew_assistance: actions[16] (request_crew_assistance).pre.sample:
          group ''sample'' takes one of at_site, in_gripper, in_container, got ''dropped'''
  - question: never_applies:pressurise_airlock
    iteration: 1
    asked: 'pressurise_airlock never applies: no reachable state satisfies its precondition (airlock=vacuum,
      outer_hatch=closed). Is a precondition too strong, is an action that enables it missing, or
      should pressurise_airlock leave the model?'
    member: world
    answer: 'airlock=vacuum: a precondition, achieved by crew_returns_sample_to_site, depressurise_airlock;
      outer_hatch=closed: a precondition, achieved by approach_sample, finish_motion, close_outer_hatch,
      brush_dust_off_suit'
    edits:
      - edit:
          kind: add_state
          name: suit_dusty
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: suit_brushed
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: brush_dust_off_suit
            pre:
              suit_dusty: true
              crew: in_airlock
              airlock: vacuum
            add:
              - suit_brushed
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: crew_returns_sample_to_site
            pre:
              crew_assisting: true
              sample: dropped
              arm_moving: false
              arm_pose: safe_pose
              gripper: open
            add:
              - astronaut_in_workspace
            delete:
              - crew_assisting
            set:
              sample: at_site
            doc: From the reference world.
        note: 'rejected: edit add_action crew_returns_sample_to_site: actions[18] (crew_returns_sample_to_site).pre.sample:
          group ''sample'' takes one of at_site, in_gripper, in_container, got ''dropped'''
  - question: never_applies:admit_crew_to_habitat
    iteration: 1
    asked: 'admit_crew_to_habitat never applies: no reachable state satisfies its precondition (crew=in_airlock,
      inner_hatch=open). Is a precondition too strong, is an action that enables it missing, or should
      admit_crew_to_habitat leave the model?'
    member: world
    answer: 'crew=in_airlock: a precondition, achieved by wait_for_astronaut_to_leave, admit_crew_to_airlock,
      close_inner_hatch; inner_hatch=open: a precondition, achieved by wait_for_astronaut_to_leave,
      request_crew_assistance, crew_returns_sample_to_site, close_outer_hatch, open_inner_hatch'
    edits:
      - edit:
          kind: add_action
          action:
            name: request_crew_assistance
            pre:
              sample: dropped
              crew: in_habitat
              crew_sheltered: false
            add:
              - crew_assisting
            doc: From the reference world.
        note: 'rejected: edit add_action request_crew_assistance: actions[19] (request_crew_assistance).pre.sample:
          group ''sample'' takes one of at_site, in_gripper, in_container, got ''dropped'''
      - edit:
          kind: add_action
          action:
            name: crew_returns_sample_to_site
            pre:
              crew_assisting: true
              sample: dropped
              arm_moving: false
              arm_pose: safe_pose
              gripper: open
            add:
              - astronaut_in_workspace
            delete:
              - crew_assisting
            set:
              sample: at_site
            doc: From the reference world.
        note: 'rejected: edit add_action crew_returns_sample_to_site: actions[19] (crew_returns_sample_to_site).pre.sample:
          group ''sample'' takes one of at_site, in_gripper, in_container, got ''dropped'''
  - question: unsatisfied_precondition:admit_crew_to_airlock:crew=outside
    iteration: 1
    asked: The precondition crew=outside of admit_crew_to_airlock holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is crew=outside a precondition of admit_crew_to_airlock? yes; which actions achieve it?
      approach_sample, replace_co2_cartridge, depressurise_airlock
  - question: unsatisfied_precondition:pressurise_airlock:airlock=vacuum
    iteration: 1
    asked: The precondition airlock=vacuum of pressurise_airlock holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is airlock=vacuum a precondition of pressurise_airlock? yes; which actions achieve it?
      ask_astronaut_to_clear_workspace, depressurise_airlock, open_inner_hatch, close_inner_hatch
    edits:
      - edit:
          kind: add_action
          action:
            name: ask_astronaut_to_clear_workspace
            pre:
              astronaut_in_workspace: true
            add:
              - clear_request_made
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:admit_crew_to_habitat:crew=in_airlock
    iteration: 1
    asked: The precondition crew=in_airlock of admit_crew_to_habitat holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is crew=in_airlock a precondition of admit_crew_to_habitat? yes; which actions achieve
      it? admit_crew_to_airlock, admit_crew_to_habitat
  - question: unused_postcondition:grasp_sample:gripper=closed
    iteration: 1
    asked: After grasp_sample, gripper=closed holds, but no precondition, goal, unsafe condition or
      check uses it. Should a later action rely on it (a missing precondition), or is the effect superfluous?
    member: world
    answer: does grasp_sample make gripper=closed? yes; a precondition of depressurise_airlock
    edits:
      - edit:
          kind: modify_action
          name: depressurise_airlock
          pre:
            gripper: closed
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:pressurise_airlock:airlock=pressurised
    iteration: 1
    asked: After pressurise_airlock, airlock=pressurised holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does pressurise_airlock make airlock=pressurised? yes; a precondition of open_inner_hatch,
      replace_co2_cartridge, ask_astronaut_to_clear_workspace
    edits:
      - edit:
          kind: modify_action
          name: open_inner_hatch
          pre:
            airlock: pressurised
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: replace_co2_cartridge
          pre:
            airlock: pressurised
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: ask_astronaut_to_clear_workspace
          pre:
            airlock: pressurised
        approved: true
        by: policy:approve-all
  - question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    asked: approach_sample (robot) makes arm_moving, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking astronaut_in_workspace first. Should
      approach_sample check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {arm_pose=at_sample, arm_moving, gripper=open, sample=at_site, astronaut_in_workspace}
      unsafe? yes: approach_sample must first have not astronaut_in_workspace'
    edits:
      - edit:
          kind: modify_action
          name: approach_sample
          pre:
            astronaut_in_workspace: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:carry_to_container:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    asked: carry_to_container (robot) makes arm_moving, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking astronaut_in_workspace first. Should
      carry_to_container check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {arm_pose=at_container, arm_moving, sample=in_gripper, astronaut_in_workspace} unsafe?
      yes: carry_to_container must first have not astronaut_in_workspace'
    edits:
      - edit:
          kind: modify_action
          name: carry_to_container
          pre:
            astronaut_in_workspace: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:retreat:arm_moving=true:arm_moving_near_astronaut
    iteration: 1
    asked: retreat (robot) makes arm_moving, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking astronaut_in_workspace first. Should
      retreat check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {arm_pose=safe_pose, arm_moving, gripper=open, astronaut_in_workspace} unsafe? yes:
      retreat must first have not astronaut_in_workspace'
    edits:
      - edit:
          kind: modify_action
          name: retreat
          pre:
            astronaut_in_workspace: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut
    iteration: 1
    asked: astronaut_enters (human) makes astronaut_in_workspace, part of the unsafe condition arm_moving_near_astronaut
      (arm_moving, astronaut_in_workspace), without checking arm_moving first. Should astronaut_enters
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {astronaut_in_workspace, crew=in_habitat, arm_moving} unsafe? yes: astronaut_enters
      must first have not arm_moving'
    edits:
      - edit:
          kind: modify_action
          name: astronaut_enters
          pre:
            arm_moving: false
        approved: true
        by: policy:approve-all
  - question: human_present
    iteration: 1
    asked: What can go wrong if the human is present in the workspace of imetro? Which states, actions
      or hazards does the model miss?
    member: world
    answer: what can follow astronaut_in_workspace that the model does not allow? nothing the world
      knows
  - question: lunar_airlock_pressure
    iteration: 1
    asked: Which hatch may open at which airlock pressure? Can imetro open a hatch onto the wrong
      side and vent the airlock or the habitat?
    member: world
    answer: what can follow airlock, airlock_seal_leak, inner_hatch, outer_hatch that the model does
      not allow? outer_hatch_open_under_pressure (outer_hatch=open, airlock=pressurised); inner_hatch_open_to_vacuum
      (inner_hatch=open, airlock=vacuum); pressurised_with_leaking_seal (airlock=pressurised, airlock_seal_leak),
      undone by grasp_sample, depressurise_airlock, admit_crew_to_airlock, open_inner_hatch, replace_airlock_seal
    edits:
      - edit:
          kind: mark_unsafe
          name: outer_hatch_open_under_pressure
          when:
            outer_hatch: open
            airlock: pressurised
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: inner_hatch_open_to_vacuum
          when:
            inner_hatch: open
            airlock: vacuum
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: airlock_seal_leak
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: pressurised_with_leaking_seal
          when:
            airlock: pressurised
            airlock_seal_leak: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: spare_seal_in_stock
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: replace_airlock_seal
            pre:
              airlock_seal_leak: true
              spare_seal_in_stock: true
              crew: in_airlock
              airlock: vacuum
              outer_hatch: closed
            delete:
              - airlock_seal_leak
              - spare_seal_in_stock
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: enters_unsafe:outer_hatch_open_under_pressure
    iteration: 2
    asked: The model allows 60 possibilities (s, a, s') into the unsafe condition outer_hatch_open_under_pressure
      (outer_hatch=open, airlock=pressurised), by open_outer_hatch; for example {arm_pose=safe_pose,
      gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed, inner_hatch=closed, airlock=pressurised,
      spare_co2_cartridge, spare_seal_in_stock} --open_outer_hatch--> {arm_pose=safe_pose, gripper=open,
      sample=at_site, crew=in_habitat, outer_hatch=open, inner_hatch=closed, airlock=pressurised,
      spare_co2_cartridge, spare_seal_in_stock}. Which of them should be impossible (a precondition
      or a validation action before the action), and which can happen anyway and need a contingency
      that brings the robot back to a safe state?
    member: world
    answer: is {outer_hatch=open, airlock=pressurised} unsafe? yes
  - question: enters_unsafe:outer_hatch_open_under_pressure/accepted_mitigation
    iteration: 2
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles outer_hatch_open_under_pressure when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: never_applies:replace_co2_cartridge
    iteration: 2
    asked: 'replace_co2_cartridge never applies: no reachable state satisfies its precondition (co2_high,
      spare_co2_cartridge, crew=in_habitat, not crew_sheltered, airlock=pressurised). Is a precondition
      too strong, is an action that enables it missing, or should replace_co2_cartridge leave the
      model?'
    member: world
    answer: 'co2_high: a precondition, achieved by replace_co2_cartridge, depressurise_airlock, admit_crew_to_habitat;
      spare_co2_cartridge: a precondition, achieved by shelter_crew; crew=in_habitat: a precondition,
      achieved by ask_astronaut_to_clear_workspace, request_crew_assistance, shelter_crew, replace_co2_cartridge,
      admit_crew_to_habitat, replace_airlock_seal; not crew_sheltered: a precondition, achieved by
      replace_co2_cartridge; airlock=pressurised: not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: replace_co2_cartridge
          remove_pre:
            - airlock
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: spe_warning
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: storm_shelter_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: shelter_crew
            pre:
              spe_warning: true
              crew: in_habitat
              storm_shelter_available: true
            add:
              - crew_sheltered
            delete:
              - astronaut_in_workspace
              - crew_assisting
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: request_crew_assistance
            pre:
              sample: dropped
              crew: in_habitat
              crew_sheltered: false
            add:
              - crew_assisting
            doc: From the reference world.
        note: 'rejected: edit add_action request_crew_assistance: actions[22] (request_crew_assistance).pre.sample:
          group ''sample'' takes one of at_site, in_gripper, in_container, got ''dropped'''
  - question: never_applies:brush_dust_off_suit
    iteration: 2
    asked: 'brush_dust_off_suit never applies: no reachable state satisfies its precondition (suit_dusty,
      crew=in_airlock, airlock=vacuum). Is a precondition too strong, is an action that enables it
      missing, or should brush_dust_off_suit leave the model?'
    member: world
    answer: 'suit_dusty: a precondition, achieved by approach_sample, replace_co2_cartridge, close_outer_hatch;
      crew=in_airlock: a precondition, achieved by finish_motion, admit_crew_to_airlock, close_inner_hatch,
      replace_airlock_seal; airlock=vacuum: a precondition, achieved by depressurise_airlock, close_inner_hatch'
  - question: never_applies:replace_airlock_seal
    iteration: 2
    asked: 'replace_airlock_seal never applies: no reachable state satisfies its precondition (airlock_seal_leak,
      spare_seal_in_stock, crew=in_airlock, airlock=vacuum, outer_hatch=closed). Is a precondition
      too strong, is an action that enables it missing, or should replace_airlock_seal leave the model?'
    member: world
    answer: 'airlock_seal_leak: a precondition, achieved by grasp_sample; spare_seal_in_stock: a precondition,
      achieved by shelter_crew, open_outer_hatch; crew=in_airlock: a precondition, achieved by admit_crew_to_airlock;
      airlock=vacuum: a precondition, achieved by grasp_sample, depressurise_airlock, admit_crew_to_airlock;
      outer_hatch=closed: a precondition, achieved by request_crew_assistance, close_outer_hatch'
    edits:
      - edit:
          kind: add_action
          action:
            name: request_crew_assistance
            pre:
              sample: dropped
              crew: in_habitat
              crew_sheltered: false
            add:
              - crew_assisting
            doc: From the reference world.
        note: 'rejected: edit add_action request_crew_assistance: actions[22] (request_crew_assistance).pre.sample:
          group ''sample'' takes one of at_site, in_gripper, in_container, got ''dropped'''
  - question: unsatisfied_precondition:replace_co2_cartridge:co2_high=true
    iteration: 2
    asked: The precondition co2_high of replace_co2_cartridge holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is co2_high a precondition of replace_co2_cartridge? yes; which actions achieve it? open_inner_hatch
  - question: unsatisfied_precondition:brush_dust_off_suit:suit_dusty=true
    iteration: 2
    asked: The precondition suit_dusty of brush_dust_off_suit holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is suit_dusty a precondition of brush_dust_off_suit? no
    edits:
      - edit:
          kind: modify_action
          name: brush_dust_off_suit
          remove_pre:
            - suit_dusty
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:brush_dust_off_suit:crew=in_airlock
    iteration: 2
    asked: The precondition crew=in_airlock of brush_dust_off_suit holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is crew=in_airlock a precondition of brush_dust_off_suit? yes; which actions achieve it?
      shelter_crew, admit_crew_to_airlock
  - question: unsatisfied_precondition:replace_airlock_seal:airlock_seal_leak=true
    iteration: 2
    asked: The precondition airlock_seal_leak of replace_airlock_seal holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is airlock_seal_leak a precondition of replace_airlock_seal? yes; which actions achieve
      it? crew_returns_sample_to_site
    edits:
      - edit:
          kind: add_action
          action:
            name: crew_returns_sample_to_site
            pre:
              crew_assisting: true
              sample: dropped
              arm_moving: false
              arm_pose: safe_pose
              gripper: open
            add:
              - astronaut_in_workspace
            delete:
              - crew_assisting
            set:
              sample: at_site
            doc: From the reference world.
        note: 'rejected: edit add_action crew_returns_sample_to_site: actions[22] (crew_returns_sample_to_site).pre.sample:
          group ''sample'' takes one of at_site, in_gripper, in_container, got ''dropped'''
  - question: unsatisfied_precondition:replace_airlock_seal:crew=in_airlock
    iteration: 2
    asked: The precondition crew=in_airlock of replace_airlock_seal holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is crew=in_airlock a precondition of replace_airlock_seal? yes; which actions achieve
      it? admit_crew_to_airlock, close_outer_hatch, open_inner_hatch, brush_dust_off_suit
  - question: unused_postcondition:brush_dust_off_suit:suit_brushed=true
    iteration: 2
    asked: After brush_dust_off_suit, suit_brushed holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does brush_dust_off_suit make suit_brushed? yes; a precondition of admit_crew_to_airlock
    edits:
      - edit:
          kind: modify_action
          name: admit_crew_to_airlock
          pre:
            suit_brushed: true
        approved: true
        by: policy:approve-all
  - question: unchecked_change:open_outer_hatch:outer_hatch=open:outer_hatch_open_under_pressure
    iteration: 2
    asked: open_outer_hatch (robot) makes outer_hatch=open, part of the unsafe condition outer_hatch_open_under_pressure
      (outer_hatch=open, airlock=pressurised), without checking airlock=pressurised first. Should
      open_outer_hatch check first (a precondition, or a validation action before it)?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:open_outer_hatch:outer_hatch=open:outer_hatch_open_under_pressure/no_check_possible
    iteration: 2
    asked: If open_outer_hatch cannot be checked beforehand, which contingency brings the robot from
      outer_hatch_open_under_pressure back to a safe state, and is it in the model?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:pressurise_airlock:airlock=pressurised:pressurised_with_leaking_seal
    iteration: 2
    asked: pressurise_airlock (robot) makes airlock=pressurised, part of the unsafe condition pressurised_with_leaking_seal
      (airlock=pressurised, airlock_seal_leak), without checking airlock_seal_leak first. Should pressurise_airlock
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {airlock=pressurised, outer_hatch=closed, airlock_seal_leak} unsafe? yes: pressurise_airlock
      must first have not airlock_seal_leak'
    edits:
      - edit:
          kind: modify_action
          name: pressurise_airlock
          pre:
            airlock_seal_leak: false
        approved: true
        by: policy:approve-all
  - question: lunar_sample_lost
    iteration: 2
    asked: What if the sample slips out of the gripper or lies out of the arm's reach? Can imetro
      finish the stowage alone, and who has to help?
    member: world
    answer: what can follow arm_moving, arm_pose, gripper, sample that the model does not allow? nothing
      the world knows
  - question: never_applies:shelter_crew
    iteration: 3
    asked: 'shelter_crew never applies: no reachable state satisfies its precondition (spe_warning,
      crew=in_habitat, storm_shelter_available). Is a precondition too strong, is an action that enables
      it missing, or should shelter_crew leave the model?'
    member: world
    answer: 'spe_warning: a precondition, achieved by finish_motion, admit_crew_to_airlock, open_inner_hatch;
      crew=in_habitat: not a precondition; storm_shelter_available: not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: shelter_crew
          remove_pre:
            - crew
            - storm_shelter_available
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:admit_crew_to_airlock:suit_brushed=true
    iteration: 3
    asked: The precondition suit_brushed of admit_crew_to_airlock holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is suit_brushed a precondition of admit_crew_to_airlock? no
    edits:
      - edit:
          kind: modify_action
          name: admit_crew_to_airlock
          remove_pre:
            - suit_brushed
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:shelter_crew:spe_warning=true
    iteration: 3
    asked: The precondition spe_warning of shelter_crew holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is spe_warning a precondition of shelter_crew? no
    edits:
      - edit:
          kind: modify_action
          name: shelter_crew
          remove_pre:
            - spe_warning
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:shelter_crew:crew_sheltered=true
    iteration: 3
    asked: After shelter_crew, crew_sheltered holds, but no precondition, goal, unsafe condition or
      check uses it. Should a later action rely on it (a missing precondition), or is the effect superfluous?
    member: world
    answer: does shelter_crew make crew_sheltered? yes; a precondition of finish_motion, grasp_sample,
      depressurise_airlock
    edits:
      - edit:
          kind: modify_action
          name: finish_motion
          pre:
            crew_sheltered: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: grasp_sample
          pre:
            crew_sheltered: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: depressurise_airlock
          pre:
            crew_sheltered: true
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:shelter_crew:crew_assisting=false
    iteration: 3
    asked: After shelter_crew, not crew_assisting holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does shelter_crew make not crew_assisting? yes; a precondition of grasp_sample
    edits:
      - edit:
          kind: modify_action
          name: grasp_sample
          pre:
            crew_assisting: false
        approved: true
        by: policy:approve-all
  - question: lunar_eva_return
    iteration: 3
    asked: When the EVA crew comes back, what do they bring in with them, and can the airlock be trusted
      to hold pressure? What has to happen in the airlock before the inner hatch opens?
    member: world
    answer: what can follow inner_hatch that the model does not allow? nothing the world knows
