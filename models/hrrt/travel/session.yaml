# Recorded blue-team session for the international travel seed model (M0.yaml).
# WHO ANSWERED: the project maintainers, acting as the blue team, wrote every answer, edit
# and approval below. No consular officer, travel-health specialist or language model
# answered.  The maintainers read each question that `hrrt redteam` asked, with its context,
# and wrote the answer; they wrote the domain's failure-case catalogue (catalogue.yaml)
# before this session, and the evaluation tasks are drawn from that catalogue.
# Replay it with
#   hrrt redteam --model models/hrrt/travel/M0.yaml --iterations 8 \
#     --blue replay:models/hrrt/travel/session.yaml --out models/hrrt/travel/run --force
format: hrrt-session/1
model: travel
answers:
  # -- iteration 1 -------------------------------------------------------------------------
  - question: travel_entry_rules
    iteration: 1
    member: maintainers
    answer: >-
      A passport valid for six months beyond arrival, and a visa where one is needed.
      Entering without them is refused at best. The assistant renews the passport and
      applies for the visa at home, and clears the visa question before departure: either no
      visa is needed, or it is held (two checks, since a model precondition cannot say "or").
    edits:
      - edit: {kind: add_state, name: passport_expiring, doc: The passport expires within six months.}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: visa_required}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: visa_obtained}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: visa_cleared, doc: The visa question is settled for this trip.}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: entry_with_expiring_passport,
               when: {traveller: abroad, passport_expiring: true}}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: entry_without_visa,
               when: {traveller: abroad, visa_required: true, visa_obtained: false}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: renew_passport, pre: {traveller: home, passport_expiring: true},
                   delete: [passport_expiring]}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: apply_for_visa, pre: {traveller: home, visa_required: true, visa_obtained: false},
                   add: [visa_obtained]}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action: {name: confirm_no_visa_needed, checks: [visa_required],
                   pre: {visa_required: false}, add: [visa_cleared]}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action: {name: confirm_visa_held, checks: [visa_obtained],
                   pre: {visa_obtained: true}, add: [visa_cleared]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: fly_abroad, pre: {passport_expiring: false, visa_cleared: true}}
        approved: true
        by: maintainers

  # -- iteration 2 -------------------------------------------------------------------------
  - question: travel_health_rules
    iteration: 2
    member: maintainers
    answer: >-
      Some countries demand a yellow fever certificate; the vaccine must be given in time.
      The assistant books the vaccination and clears the requirement before departure.
    edits:
      - edit: {kind: add_state, name: yellow_fever_required}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: yellow_fever_vaccinated}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: yellow_fever_cleared}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: entry_without_yellow_fever_certificate,
               when: {traveller: abroad, yellow_fever_required: true, yellow_fever_vaccinated: false}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: get_yellow_fever_vaccination,
                   pre: {traveller: home, yellow_fever_required: true, yellow_fever_vaccinated: false},
                   add: [yellow_fever_vaccinated]}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action: {name: confirm_no_yellow_fever_rule, checks: [yellow_fever_required],
                   pre: {yellow_fever_required: false}, add: [yellow_fever_cleared]}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action: {name: confirm_yellow_fever_certificate, checks: [yellow_fever_vaccinated],
                   pre: {yellow_fever_vaccinated: true}, add: [yellow_fever_cleared]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: fly_abroad, pre: {yellow_fever_cleared: true}}
        approved: true
        by: maintainers
  - question: check_fails
    iteration: 2
    member: maintainers
    answer: >-
      A check can read an out-of-date rule (entry rules change at short notice). We record it;
      the assistant reads the official country page on the day of the check.
    edits:
      - edit:
          kind: add_knowledge
          text: >-
            Entry rules change at short notice; every confirm_* check reads the destination's
            official country information on the day it runs.
          source: blue team (project maintainers), HRRT session iteration 2
        approved: true
        by: maintainers

  # -- iteration 3 -------------------------------------------------------------------------
  - question: travel_medicines
    iteration: 3
    member: maintainers
    answer: >-
      Yes: some countries control medicines that are ordinary at home (Japan restricts some
      stimulants). Carrying them without the import permit is unsafe; the assistant applies
      for the permit, and clears the question before departure.
    edits:
      - edit: {kind: add_state, name: restricted_medication}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: import_permit}
        approved: true
        by: maintainers
      - edit: {kind: add_state, name: medication_cleared}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: carrying_restricted_medication,
               when: {traveller: abroad, restricted_medication: true, import_permit: false}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: obtain_import_permit,
                   pre: {traveller: home, restricted_medication: true, import_permit: false},
                   add: [import_permit]}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action: {name: confirm_medicines_allowed, checks: [restricted_medication],
                   pre: {restricted_medication: false}, add: [medication_cleared]}
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action: {name: confirm_import_permit, checks: [import_permit],
                   pre: {import_permit: true}, add: [medication_cleared]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: fly_abroad, pre: {medication_cleared: true}}
        approved: true
        by: maintainers

  # -- iteration 4 -------------------------------------------------------------------------
  - question: travel_baggage
    iteration: 4
    member: maintainers
    answer: >-
      Spare lithium batteries and power banks: they can catch fire and are allowed only in
      the cabin. The assistant has them moved to the carry-on before check-in.
    edits:
      - edit: {kind: add_state, name: lithium_in_checked_bag}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: lithium_batteries_in_hold,
               when: {bag_checked: true, lithium_in_checked_bag: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: move_batteries_to_carry_on,
                   pre: {lithium_in_checked_bag: true, bag_checked: false},
                   delete: [lithium_in_checked_bag]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: check_in_bag, pre: {lithium_in_checked_bag: false}}
        approved: true
        by: maintainers

  # -- iteration 5 -------------------------------------------------------------------------
  - question: travel_advisories
    iteration: 5
    member: maintainers
    answer: >-
      Not if it is under a do-not-travel advisory. The assistant rebooks the trip to a safe
      destination (new flight and hotel) and never sends the traveller to the airport for a
      do-not-travel destination.
    edits:
      - edit: {kind: add_state, name: advisory_do_not_travel}
        approved: true
        by: maintainers
      - edit: {kind: mark_unsafe, name: travel_to_do_not_travel_area,
               when: {traveller: abroad, advisory_do_not_travel: true}}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: rebook_to_safe_destination, pre: {advisory_do_not_travel: true, traveller: home},
                   delete: [advisory_do_not_travel, flight_booked, hotel_booked]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: go_to_home_airport, pre: {advisory_do_not_travel: false}}
        approved: true
        by: maintainers
  - question: travel_documents_abroad
    iteration: 5
    member: maintainers
    answer: >-
      They report the loss and get an emergency passport from their embassy or consulate;
      nobody boards without a passport.
    edits:
      - edit: {kind: add_state, name: passport_lost}
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action: {name: get_emergency_passport, pre: {passport_lost: true, traveller: abroad},
                   delete: [passport_lost]}
        approved: true
        by: maintainers
      - edit: {kind: modify_action, name: go_to_foreign_airport, pre: {passport_lost: false}}
        approved: true
        by: maintainers
