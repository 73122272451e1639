# Blue-team session recorded by tools/planning/world_ablation.py for model mars_science
# (blue team: world model models/hrrt/mars_science/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: mars_science
answers:
  - question: mars_link_lost
    iteration: 1
    asked: Drilling waits for Earth's approval. What happens to the request and to the robots when
      the link with Earth is unavailable, for example around solar conjunction?
    member: world
    answer: what can follow approval_requested that the model does not allow? command_during_conjunction
      (approval_requested, comm_blackout), undone by receive_approval, wait_for_conjunction_to_end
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
  - question: unsatisfied_precondition:wait_for_conjunction_to_end:comm_blackout=true
    iteration: 2
    asked: The precondition comm_blackout of wait_for_conjunction_to_end holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is comm_blackout a precondition of wait_for_conjunction_to_end? yes; which actions achieve
      it? none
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
      dust_storm), undone by wait_for_dust_storm_to_pass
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
  - question: unsatisfied_precondition:wait_for_dust_storm_to_pass:dust_storm=true
    iteration: 3
    asked: The precondition dust_storm of wait_for_dust_storm_to_pass holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is dust_storm a precondition of wait_for_dust_storm_to_pass? yes; which actions achieve
      it? none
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
