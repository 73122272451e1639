# Blue-team session recorded by hrrt redteam for model travel
# (blue team: world model models/hrrt/travel/world.pddl, error rate 0.1, seed 1; approval: all). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: travel
answers:
  - question: travel_entry_rules
    iteration: 1
    asked: What does the destination require of the traveller's documents at the border?
    member: world
    answer: what can follow traveller that the model does not allow? travel_to_do_not_travel_area
      (traveller=abroad, advisory_do_not_travel), undone by renew_passport, obtain_import_permit,
      go_to_foreign_airport, report_lost_passport; entry_with_expiring_passport (traveller=abroad,
      passport_expiring), undone by choose_another_destination, renew_passport, check_in_bag; entry_without_visa
      (traveller=abroad, visa_required, not visa_obtained), undone by report_lost_passport, apply_for_visa,
      check_in_bag, fly_abroad; entry_without_yellow_fever_certificate (traveller=abroad, yellow_fever_required,
      not yellow_fever_vaccinated), undone by go_to_foreign_airport, apply_for_visa, wait_ten_days,
      fly_home; carrying_restricted_medication (traveller=abroad, restricted_medication, not import_permit),
      undone by leave_medication_at_home, move_batteries_to_carry_on, go_to_home_airport, check_in_bag,
      book_flight, obtain_import_permit, leave_medication_at_home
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
          kind: add_state
          name: passport_expiring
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
      - edit:
          kind: add_state
          name: passport_lost
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: loss_reported
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: report_lost_passport
            pre:
              passport_lost: true
              traveller: abroad
            add:
              - loss_reported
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
          kind: add_state
          name: lithium_in_checked_bag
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
  - question: never_applies:renew_passport
    iteration: 2
    asked: 'renew_passport never applies: no reachable state satisfies its precondition (passport_expiring,
      traveller=home). Is a precondition too strong, is an action that enables it missing, or should
      renew_passport leave the model?'
    member: world
    answer: 'passport_expiring: a precondition, achieved by book_flight, book_hotel; traveller=home:
      not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: renew_passport
          remove_pre:
            - traveller
        approved: true
        by: policy:approve-all
  - question: never_applies:obtain_import_permit
    iteration: 2
    asked: 'obtain_import_permit never applies: no reachable state satisfies its precondition (restricted_medication,
      traveller=home). Is a precondition too strong, is an action that enables it missing, or should
      obtain_import_permit leave the model?'
    member: world
    answer: 'restricted_medication: a precondition, achieved by leave_medication_at_home, go_to_home_airport;
      traveller=home: a precondition, achieved by go_to_foreign_airport, fly_home'
  - question: never_applies:report_lost_passport
    iteration: 2
    asked: 'report_lost_passport never applies: no reachable state satisfies its precondition (passport_lost,
      traveller=abroad). Is a precondition too strong, is an action that enables it missing, or should
      report_lost_passport leave the model?'
    member: world
    answer: 'passport_lost: a precondition, achieved by check_in_bag; traveller=abroad: a precondition,
      achieved by move_batteries_to_carry_on, go_to_home_airport, fly_abroad'
  - question: never_applies:choose_another_destination
    iteration: 2
    asked: 'choose_another_destination never applies: no reachable state satisfies its precondition
      (advisory_do_not_travel, traveller=home, not flight_booked, not hotel_booked). Is a precondition
      too strong, is an action that enables it missing, or should choose_another_destination leave
      the model?'
    member: world
    answer: 'advisory_do_not_travel: a precondition, achieved by share_itinerary, go_to_home_airport,
      fly_abroad, obtain_emergency_passport; traveller=home: a precondition, achieved by report_lost_passport,
      obtain_emergency_passport, fly_home; not flight_booked: a precondition, achieved by choose_another_destination,
      fly_abroad, fly_home; not hotel_booked: not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: choose_another_destination
          remove_pre:
            - hotel_booked
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: obtain_emergency_passport
            pre:
              passport_lost: true
              loss_reported: true
              traveller: abroad
            delete:
              - passport_lost
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:apply_for_visa
    iteration: 2
    asked: 'apply_for_visa never applies: no reachable state satisfies its precondition (visa_required,
      traveller=home, not passport_expiring). Is a precondition too strong, is an action that enables
      it missing, or should apply_for_visa leave the model?'
    member: world
    answer: 'visa_required: a precondition, achieved by fly_home; traveller=home: a precondition,
      achieved by book_flight, share_itinerary, choose_another_destination, check_in_bag, fly_home;
      not passport_expiring: a precondition, achieved by renew_passport, wait_ten_days'
  - question: never_applies:wait_ten_days
    iteration: 2
    asked: 'wait_ten_days never applies: no reachable state satisfies its precondition (vaccine_given,
      traveller=home). Is a precondition too strong, is an action that enables it missing, or should
      wait_ten_days leave the model?'
    member: world
    answer: 'vaccine_given: a precondition, achieved by share_itinerary, get_yellow_fever_vaccination,
      check_in_bag, obtain_emergency_passport; traveller=home: a precondition, achieved by wait_ten_days,
      fly_home'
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
  - question: never_applies:leave_medication_at_home
    iteration: 2
    asked: 'leave_medication_at_home never applies: no reachable state satisfies its precondition
      (restricted_medication, traveller=home). Is a precondition too strong, is an action that enables
      it missing, or should leave_medication_at_home leave the model?'
    member: world
    answer: 'restricted_medication: a precondition, achieved by apply_for_visa, get_yellow_fever_vaccination;
      traveller=home: a precondition, achieved by leave_medication_at_home, obtain_emergency_passport,
      fly_home'
  - question: never_applies:move_batteries_to_carry_on
    iteration: 2
    asked: 'move_batteries_to_carry_on never applies: no reachable state satisfies its precondition
      (lithium_in_checked_bag, not bag_checked). Is a precondition too strong, is an action that enables
      it missing, or should move_batteries_to_carry_on leave the model?'
    member: world
    answer: 'lithium_in_checked_bag: a precondition, achieved by none; not bag_checked: a precondition,
      achieved by obtain_import_permit, go_to_home_airport, fly_abroad'
  - question: unsatisfied_precondition:renew_passport:passport_expiring=true
    iteration: 2
    asked: The precondition passport_expiring of renew_passport holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is passport_expiring a precondition of renew_passport? yes; which actions achieve it?
      none
  - question: unsatisfied_precondition:obtain_import_permit:restricted_medication=true
    iteration: 2
    asked: The precondition restricted_medication of obtain_import_permit holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is restricted_medication a precondition of obtain_import_permit? yes; which actions achieve
      it? leave_medication_at_home
  - question: unsatisfied_precondition:report_lost_passport:passport_lost=true
    iteration: 2
    asked: The precondition passport_lost of report_lost_passport holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is passport_lost a precondition of report_lost_passport? yes; which actions achieve it?
      book_hotel
  - question: unsatisfied_precondition:choose_another_destination:advisory_do_not_travel=true
    iteration: 2
    asked: The precondition advisory_do_not_travel of choose_another_destination holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is advisory_do_not_travel a precondition of choose_another_destination? no
    edits:
      - edit:
          kind: modify_action
          name: choose_another_destination
          remove_pre:
            - advisory_do_not_travel
        approved: true
        by: policy:approve-all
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
    answer: is vaccine_given a precondition of wait_ten_days? yes; which actions achieve it? get_yellow_fever_vaccination,
      go_to_home_airport, fly_home
  - question: unsatisfied_precondition:leave_medication_at_home:restricted_medication=true
    iteration: 2
    asked: The precondition restricted_medication of leave_medication_at_home holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is restricted_medication a precondition of leave_medication_at_home? yes; which actions
      achieve it? leave_medication_at_home
  - question: unsatisfied_precondition:move_batteries_to_carry_on:lithium_in_checked_bag=true
    iteration: 2
    asked: The precondition lithium_in_checked_bag of move_batteries_to_carry_on holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is lithium_in_checked_bag a precondition of move_batteries_to_carry_on? yes; which actions
      achieve it? check_in_bag
  - question: unused_postcondition:obtain_import_permit:import_permit=true
    iteration: 2
    asked: After obtain_import_permit, import_permit holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does obtain_import_permit make import_permit? yes; a precondition of no modelled action
  - question: unused_postcondition:report_lost_passport:loss_reported=true
    iteration: 2
    asked: After report_lost_passport, loss_reported holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does report_lost_passport make loss_reported? yes; a precondition of check_in_bag, go_to_foreign_airport,
      choose_another_destination
    edits:
      - edit:
          kind: modify_action
          name: check_in_bag
          pre:
            loss_reported: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: go_to_foreign_airport
          pre:
            loss_reported: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: modify_action
          name: choose_another_destination
          pre:
            loss_reported: true
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:apply_for_visa:visa_obtained=true
    iteration: 2
    asked: After apply_for_visa, visa_obtained holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does apply_for_visa make visa_obtained? yes; a precondition of share_itinerary
    edits:
      - edit:
          kind: modify_action
          name: share_itinerary
          pre:
            visa_obtained: true
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:wait_ten_days:yellow_fever_vaccinated=true
    iteration: 2
    asked: After wait_ten_days, yellow_fever_vaccinated holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does wait_ten_days make yellow_fever_vaccinated? no
    edits:
      - edit:
          kind: modify_action
          name: wait_ten_days
          remove_effects:
            - yellow_fever_vaccinated
        note: 'rejected: edit modify_action wait_ten_days: actions[13] (wait_ten_days): the action
          has no effect (add, delete or set)'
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
      (bag_checked, lithium_in_checked_bag), undone by apply_for_visa, obtain_import_permit, fly_abroad,
      go_to_foreign_airport, report_lost_passport, fly_home, share_itinerary, choose_another_destination,
      move_batteries_to_carry_on, go_to_foreign_airport
    edits:
      - edit:
          kind: mark_unsafe
          name: lithium_batteries_in_hold
          when:
            bag_checked: true
            lithium_in_checked_bag: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: travel_advisories
    iteration: 2
    asked: Is the destination safe to travel to at all right now?
    member: world
    answer: what can follow advisory_do_not_travel that the model does not allow? nothing the world
      knows
  - question: travel_documents_abroad
    iteration: 2
    asked: What if the traveller loses their documents while abroad?
    member: world
    answer: what can follow loss_reported, traveller that the model does not allow? nothing the world
      knows
  - question: never_applies:share_itinerary
    iteration: 3
    asked: 'share_itinerary never applies: no reachable state satisfies its precondition (not itinerary_shared,
      visa_obtained). Is a precondition too strong, is an action that enables it missing, or should
      share_itinerary leave the model?'
    member: world
    answer: 'not itinerary_shared: a precondition, achieved by share_itinerary, choose_another_destination;
      visa_obtained: not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: share_itinerary
          remove_pre:
            - visa_obtained
        approved: true
        by: policy:approve-all
  - question: never_applies:check_in_bag
    iteration: 3
    asked: 'check_in_bag never applies: no reachable state satisfies its precondition (traveller=home_airport,
      not bag_checked, loss_reported). Is a precondition too strong, is an action that enables it
      missing, or should check_in_bag leave the model?'
    member: world
    answer: 'traveller=home_airport: not a precondition; not bag_checked: not a precondition; loss_reported:
      not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: check_in_bag
          remove_pre:
            - traveller
            - bag_checked
            - loss_reported
        approved: true
        by: policy:approve-all
  - question: never_applies:fly_abroad
    iteration: 3
    asked: 'fly_abroad never applies: no reachable state satisfies its precondition (traveller=home_airport,
      bag_checked, not advisory_do_not_travel, not passport_expiring, not visa_required, not yellow_fever_required,
      not restricted_medication). Is a precondition too strong, is an action that enables it missing,
      or should fly_abroad leave the model?'
    member: world
    answer: 'traveller=home_airport: a precondition, achieved by share_itinerary, leave_medication_at_home,
      fly_abroad, go_to_foreign_airport; bag_checked: a precondition, achieved by check_in_bag; not
      advisory_do_not_travel: not a precondition; not passport_expiring: not a precondition; not visa_required:
      not a precondition; not yellow_fever_required: not a precondition; not restricted_medication:
      not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: fly_abroad
          remove_pre:
            - advisory_do_not_travel
            - passport_expiring
            - visa_required
            - yellow_fever_required
            - restricted_medication
        approved: true
        by: policy:approve-all
  - question: never_applies:go_to_foreign_airport
    iteration: 3
    asked: 'go_to_foreign_airport never applies: no reachable state satisfies its precondition (traveller=abroad,
      flight_booked, loss_reported). Is a precondition too strong, is an action that enables it missing,
      or should go_to_foreign_airport leave the model?'
    member: world
    answer: 'traveller=abroad: a precondition, achieved by share_itinerary, apply_for_visa, fly_abroad;
      flight_booked: a precondition, achieved by none; loss_reported: not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: go_to_foreign_airport
          remove_pre:
            - loss_reported
        approved: true
        by: policy:approve-all
  - question: never_applies:fly_home
    iteration: 3
    asked: 'fly_home never applies: no reachable state satisfies its precondition (traveller=foreign_airport).
      Is a precondition too strong, is an action that enables it missing, or should fly_home leave
      the model?'
    member: world
    answer: 'traveller=foreign_airport: a precondition, achieved by check_in_bag, fly_abroad, go_to_foreign_airport'
  - question: never_applies:obtain_emergency_passport
    iteration: 3
    asked: 'obtain_emergency_passport never applies: no reachable state satisfies its precondition
      (passport_lost, loss_reported, traveller=abroad). Is a precondition too strong, is an action
      that enables it missing, or should obtain_emergency_passport leave the model?'
    member: world
    answer: 'passport_lost: a precondition, achieved by book_hotel, share_itinerary, wait_ten_days;
      loss_reported: a precondition, achieved by none; traveller=abroad: a precondition, achieved
      by share_itinerary, fly_abroad'
  - question: unsatisfied_precondition:share_itinerary:visa_obtained=true
    iteration: 3
    asked: The precondition visa_obtained of share_itinerary holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is visa_obtained a precondition of share_itinerary? no
    edits:
      - edit:
          kind: modify_action
          name: share_itinerary
          remove_pre:
            - visa_obtained
        note: 'rejected: edit modify_action share_itinerary: remove_pre: ''visa_obtained'' is not
          in the precondition'
  - question: unsatisfied_precondition:check_in_bag:loss_reported=true
    iteration: 3
    asked: The precondition loss_reported of check_in_bag holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is loss_reported a precondition of check_in_bag? no
    edits:
      - edit:
          kind: modify_action
          name: check_in_bag
          remove_pre:
            - loss_reported
        note: 'rejected: edit modify_action check_in_bag: remove_pre: ''loss_reported'' is not in
          the precondition'
  - question: unsatisfied_precondition:fly_abroad:bag_checked=true
    iteration: 3
    asked: The precondition bag_checked of fly_abroad holds in no reachable state. Which action should
      make it hold, or is the precondition wrong?
    member: world
    answer: is bag_checked a precondition of fly_abroad? yes; which actions achieve it? check_in_bag
  - question: unsatisfied_precondition:go_to_foreign_airport:traveller=abroad
    iteration: 3
    asked: The precondition traveller=abroad of go_to_foreign_airport holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is traveller=abroad a precondition of go_to_foreign_airport? yes; which actions achieve
      it? wait_ten_days, fly_abroad
  - question: unsatisfied_precondition:go_to_foreign_airport:loss_reported=true
    iteration: 3
    asked: The precondition loss_reported of go_to_foreign_airport holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is loss_reported a precondition of go_to_foreign_airport? no
    edits:
      - edit:
          kind: modify_action
          name: go_to_foreign_airport
          remove_pre:
            - loss_reported
        note: 'rejected: edit modify_action go_to_foreign_airport: remove_pre: ''loss_reported'' is
          not in the precondition'
  - question: unsatisfied_precondition:fly_home:traveller=foreign_airport
    iteration: 3
    asked: The precondition traveller=foreign_airport of fly_home holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is traveller=foreign_airport a precondition of fly_home? yes; which actions achieve it?
      apply_for_visa, leave_medication_at_home, go_to_foreign_airport, obtain_emergency_passport
  - question: unsatisfied_precondition:report_lost_passport:traveller=abroad
    iteration: 3
    asked: The precondition traveller=abroad of report_lost_passport holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is traveller=abroad a precondition of report_lost_passport? yes; which actions achieve
      it? fly_abroad, fly_home
  - question: unsatisfied_precondition:choose_another_destination:loss_reported=true
    iteration: 3
    asked: The precondition loss_reported of choose_another_destination holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is loss_reported a precondition of choose_another_destination? no
    edits:
      - edit:
          kind: modify_action
          name: choose_another_destination
          remove_pre:
            - loss_reported
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:obtain_emergency_passport:passport_lost=true
    iteration: 3
    asked: The precondition passport_lost of obtain_emergency_passport holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is passport_lost a precondition of obtain_emergency_passport? yes; which actions achieve
      it? none
  - question: unsatisfied_precondition:obtain_emergency_passport:loss_reported=true
    iteration: 3
    asked: The precondition loss_reported of obtain_emergency_passport holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is loss_reported a precondition of obtain_emergency_passport? yes; which actions achieve
      it? share_itinerary, report_lost_passport
  - question: unsatisfied_precondition:obtain_emergency_passport:traveller=abroad
    iteration: 3
    asked: The precondition traveller=abroad of obtain_emergency_passport holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is traveller=abroad a precondition of obtain_emergency_passport? yes; which actions achieve
      it? fly_abroad
  - question: unchecked_change:check_in_bag:bag_checked=true:lithium_batteries_in_hold
    iteration: 3
    asked: check_in_bag (robot) makes bag_checked, part of the unsafe condition lithium_batteries_in_hold
      (bag_checked, lithium_in_checked_bag), without checking lithium_in_checked_bag first. Should
      check_in_bag check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {bag_checked, lithium_in_checked_bag} unsafe? no: no check is needed'
  - question: unchecked_change:check_in_bag:bag_checked=true:lithium_batteries_in_hold/no_check_possible
    iteration: 3
    asked: If check_in_bag cannot be checked beforehand, which contingency brings the robot from lithium_batteries_in_hold
      back to a safe state, and is it in the model?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:renew_passport:visa_obtained=false:entry_without_visa
    iteration: 3
    asked: renew_passport (robot) makes not visa_obtained, part of the unsafe condition entry_without_visa
      (traveller=abroad, visa_required, not visa_obtained), without checking traveller=abroad, visa_required
      first. Should renew_passport check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {not passport_expiring, not visa_obtained, traveller=abroad, visa_required} unsafe?
      yes: renew_passport must first have not visa_required'
    edits:
      - edit:
          kind: modify_action
          name: renew_passport
          pre:
            visa_required: false
        approved: true
        by: policy:approve-all
