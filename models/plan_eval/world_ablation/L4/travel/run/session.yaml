# Blue-team session recorded by tools/planning/world_ablation.py for model travel
# (blue team: world model models/hrrt/travel/world.pddl, error rate 0.0, seed 0; approval: all; levels 4 only).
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
