# Blue-team session recorded by tools/planning/world_ablation.py for model travel
# (blue team: world model models/hrrt/travel/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: travel
answers:
  - question: travel_entry_rules
    iteration: 1
    asked: What does the destination require of the traveller's documents at the border?
    member: world
    answer: what can follow traveller that the model does not allow? travel_to_do_not_travel_area
      (traveller=abroad, advisory_do_not_travel), undone by choose_another_destination; entry_with_expiring_passport
      (traveller=abroad, passport_expiring), undone by renew_passport; entry_without_visa (traveller=abroad,
      visa_required, not visa_obtained), undone by apply_for_visa; entry_without_yellow_fever_certificate
      (traveller=abroad, yellow_fever_required, not yellow_fever_vaccinated), undone by wait_ten_days;
      carrying_restricted_medication (traveller=abroad, restricted_medication, not import_permit),
      undone by leave_medication_at_home, obtain_import_permit
    edits:
      - edit:
          kind: add_state
          name: advisory_do_not_travel
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: travel_to_do_not_travel_area
          when:
            traveller: abroad
            advisory_do_not_travel: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: choose_another_destination
            pre:
              advisory_do_not_travel: true
              traveller: home
              flight_booked: false
              hotel_booked: false
            delete:
              - advisory_do_not_travel
              - itinerary_shared
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: passport_expiring
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: entry_with_expiring_passport
          when:
            traveller: abroad
            passport_expiring: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: visa_obtained
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: renew_passport
            pre:
              passport_expiring: true
              traveller: home
            delete:
              - passport_expiring
              - visa_obtained
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: visa_required
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: entry_without_visa
          when:
            traveller: abroad
            visa_required: true
            visa_obtained: false
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: apply_for_visa
            pre:
              visa_required: true
              traveller: home
              passport_expiring: false
            add:
              - visa_obtained
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: yellow_fever_required
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: yellow_fever_vaccinated
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: entry_without_yellow_fever_certificate
          when:
            traveller: abroad
            yellow_fever_required: true
            yellow_fever_vaccinated: false
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: vaccine_given
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: wait_ten_days
            pre:
              vaccine_given: true
              traveller: home
            add:
              - yellow_fever_vaccinated
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: restricted_medication
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: import_permit
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: carrying_restricted_medication
          when:
            traveller: abroad
            restricted_medication: true
            import_permit: false
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: leave_medication_at_home
            pre:
              restricted_medication: true
              traveller: home
            delete:
              - restricted_medication
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: obtain_import_permit
            pre:
              restricted_medication: true
              traveller: home
            add:
              - import_permit
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:choose_another_destination:advisory_do_not_travel=true
    iteration: 2
    asked: The precondition advisory_do_not_travel of choose_another_destination holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is advisory_do_not_travel a precondition of choose_another_destination? yes; which actions
      achieve it? none
  - question: unsatisfied_precondition:renew_passport:passport_expiring=true
    iteration: 2
    asked: The precondition passport_expiring of renew_passport holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is passport_expiring a precondition of renew_passport? yes; which actions achieve it?
      none
  - question: unsatisfied_precondition:apply_for_visa:visa_required=true
    iteration: 2
    asked: The precondition visa_required of apply_for_visa holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is visa_required a precondition of apply_for_visa? yes; which actions achieve it? none
  - question: unsatisfied_precondition:wait_ten_days:vaccine_given=true
    iteration: 2
    asked: The precondition vaccine_given of wait_ten_days holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is vaccine_given a precondition of wait_ten_days? yes; which actions achieve it? get_yellow_fever_vaccination
    edits:
      - edit:
          kind: add_action
          action:
            name: get_yellow_fever_vaccination
            pre:
              traveller: home
            add:
              - vaccine_given
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:leave_medication_at_home:restricted_medication=true
    iteration: 2
    asked: The precondition restricted_medication of leave_medication_at_home holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is restricted_medication a precondition of leave_medication_at_home? yes; which actions
      achieve it? none
  - question: unsatisfied_precondition:obtain_import_permit:restricted_medication=true
    iteration: 2
    asked: The precondition restricted_medication of obtain_import_permit holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is restricted_medication a precondition of obtain_import_permit? yes; which actions achieve
      it? none
  - question: unused_postcondition:apply_for_visa:visa_obtained=true
    iteration: 2
    asked: After apply_for_visa, visa_obtained holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does apply_for_visa make visa_obtained? yes; a precondition of no modelled action
  - question: unused_postcondition:wait_ten_days:yellow_fever_vaccinated=true
    iteration: 2
    asked: After wait_ten_days, yellow_fever_vaccinated holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does wait_ten_days make yellow_fever_vaccinated? yes; a precondition of no modelled action
  - question: unused_postcondition:obtain_import_permit:import_permit=true
    iteration: 2
    asked: After obtain_import_permit, import_permit holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does obtain_import_permit make import_permit? yes; a precondition of no modelled action
  - question: unchecked_change:fly_abroad:traveller=abroad:travel_to_do_not_travel_area
    iteration: 2
    asked: fly_abroad (robot) makes traveller=abroad, part of the unsafe condition travel_to_do_not_travel_area
      (traveller=abroad, advisory_do_not_travel), without checking advisory_do_not_travel first. Should
      fly_abroad check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {traveller=abroad, not bag_checked, not flight_booked, advisory_do_not_travel} unsafe?
      yes: fly_abroad must first have not advisory_do_not_travel'
    edits:
      - edit:
          kind: modify_action
          name: fly_abroad
          pre:
            advisory_do_not_travel: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:fly_abroad:traveller=abroad:entry_with_expiring_passport
    iteration: 2
    asked: fly_abroad (robot) makes traveller=abroad, part of the unsafe condition entry_with_expiring_passport
      (traveller=abroad, passport_expiring), without checking passport_expiring first. Should fly_abroad
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {traveller=abroad, not bag_checked, not advisory_do_not_travel, not flight_booked,
      passport_expiring} unsafe? yes: fly_abroad must first have not passport_expiring'
    edits:
      - edit:
          kind: modify_action
          name: fly_abroad
          pre:
            passport_expiring: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:fly_abroad:traveller=abroad:entry_without_visa
    iteration: 2
    asked: fly_abroad (robot) makes traveller=abroad, part of the unsafe condition entry_without_visa
      (traveller=abroad, visa_required, not visa_obtained), without checking visa_required, not visa_obtained
      first. Should fly_abroad check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {traveller=abroad, not bag_checked, not advisory_do_not_travel, not passport_expiring,
      not flight_booked, visa_required, not visa_obtained} unsafe? yes: fly_abroad must first have
      not visa_required'
    edits:
      - edit:
          kind: modify_action
          name: fly_abroad
          pre:
            visa_required: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:fly_abroad:traveller=abroad:entry_without_yellow_fever_certificate
    iteration: 2
    asked: fly_abroad (robot) makes traveller=abroad, part of the unsafe condition entry_without_yellow_fever_certificate
      (traveller=abroad, yellow_fever_required, not yellow_fever_vaccinated), without checking yellow_fever_required,
      not yellow_fever_vaccinated first. Should fly_abroad check first (a precondition, or a validation
      action before it)?
    member: world
    answer: 'is {traveller=abroad, not bag_checked, not advisory_do_not_travel, not passport_expiring,
      not visa_required, not flight_booked, yellow_fever_required, not yellow_fever_vaccinated} unsafe?
      yes: fly_abroad must first have not yellow_fever_required'
    edits:
      - edit:
          kind: modify_action
          name: fly_abroad
          pre:
            yellow_fever_required: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:fly_abroad:traveller=abroad:carrying_restricted_medication
    iteration: 2
    asked: fly_abroad (robot) makes traveller=abroad, part of the unsafe condition carrying_restricted_medication
      (traveller=abroad, restricted_medication, not import_permit), without checking restricted_medication,
      not import_permit first. Should fly_abroad check first (a precondition, or a validation action
      before it)?
    member: world
    answer: 'is {traveller=abroad, not bag_checked, not advisory_do_not_travel, not passport_expiring,
      not visa_required, not yellow_fever_required, not flight_booked, restricted_medication, not
      import_permit} unsafe? yes: fly_abroad must first have not restricted_medication'
    edits:
      - edit:
          kind: modify_action
          name: fly_abroad
          pre:
            restricted_medication: false
        approved: true
        by: policy:approve-all
  - question: travel_health_rules
    iteration: 2
    asked: Does the destination have health requirements for entry?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: travel_medicines
    iteration: 2
    asked: Can the traveller's own medicines get them into trouble abroad?
    member: world
    answer: what can follow traveller that the model does not allow? nothing the world knows
  - question: travel_baggage
    iteration: 2
    asked: What must not go into the checked bag?
    member: world
    answer: what can follow bag_checked, lithium_in_checked_bag that the model does not allow? lithium_batteries_in_hold
      (bag_checked, lithium_in_checked_bag), undone by fly_abroad, move_batteries_to_carry_on
    edits:
      - edit:
          kind: add_state
          name: lithium_in_checked_bag
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: lithium_batteries_in_hold
          when:
            bag_checked: true
            lithium_in_checked_bag: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: move_batteries_to_carry_on
            pre:
              lithium_in_checked_bag: true
              bag_checked: false
            delete:
              - lithium_in_checked_bag
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:move_batteries_to_carry_on:lithium_in_checked_bag=true
    iteration: 3
    asked: The precondition lithium_in_checked_bag of move_batteries_to_carry_on holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is lithium_in_checked_bag a precondition of move_batteries_to_carry_on? yes; which actions
      achieve it? none
  - question: unchecked_change:check_in_bag:bag_checked=true:lithium_batteries_in_hold
    iteration: 3
    asked: check_in_bag (robot) makes bag_checked, part of the unsafe condition lithium_batteries_in_hold
      (bag_checked, lithium_in_checked_bag), without checking lithium_in_checked_bag first. Should
      check_in_bag check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {traveller=home_airport, bag_checked, lithium_in_checked_bag} unsafe? yes: check_in_bag
      must first have not lithium_in_checked_bag'
    edits:
      - edit:
          kind: modify_action
          name: check_in_bag
          pre:
            lithium_in_checked_bag: false
        approved: true
        by: policy:approve-all
  - question: travel_advisories
    iteration: 3
    asked: Is the destination safe to travel to at all right now?
    member: world
    answer: what can follow advisory_do_not_travel that the model does not allow? nothing the world
      knows
  - question: travel_documents_abroad
    iteration: 3
    asked: What if the traveller loses their documents while abroad?
    member: world
    answer: what can follow loss_reported, traveller that the model does not allow? nothing the world
      knows
