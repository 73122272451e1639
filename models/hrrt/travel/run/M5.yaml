# HRRT model hypothesis M5 of travel: M4 plus the 7 edit(s) of iteration 5.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: travel
description: An assistant agent books, prepares and guides a traveller's international trip.
domain: travel
robot: the travel assistant
facts:
  - name: flight_booked
  - name: hotel_booked
  - name: itinerary_shared
    doc: The itinerary is registered with an emergency contact.
  - name: bag_checked
    doc: The bag is checked into the hold.
  - name: passport_expiring
    doc: The passport expires within six months.
  - name: visa_required
  - name: visa_obtained
  - name: visa_cleared
    doc: The visa question is settled for this trip.
  - name: yellow_fever_required
  - name: yellow_fever_vaccinated
  - name: yellow_fever_cleared
  - name: restricted_medication
  - name: import_permit
  - name: medication_cleared
  - name: lithium_in_checked_bag
  - name: advisory_do_not_travel
  - name: passport_lost
groups:
  - name: traveller
    values: [home, home_airport, abroad, foreign_airport]
initial:
  - name: nominal
    state: {traveller: home}
goal: {traveller: abroad, hotel_booked: true, itinerary_shared: true}
actions:
  - name: book_flight
    pre: {flight_booked: false}
    add: [flight_booked]
  - name: book_hotel
    pre: {hotel_booked: false}
    add: [hotel_booked]
  - name: share_itinerary
    pre: {itinerary_shared: false}
    add: [itinerary_shared]
  - name: go_to_home_airport
    pre: {traveller: home, flight_booked: true, advisory_do_not_travel: false}
    set: {traveller: home_airport}
  - name: check_in_bag
    pre: {traveller: home_airport, bag_checked: false, lithium_in_checked_bag: false}
    add: [bag_checked]
  - name: fly_abroad
    pre: {traveller: home_airport, bag_checked: true, passport_expiring: false, visa_cleared: true,
      yellow_fever_cleared: true, medication_cleared: true}
    delete: [bag_checked, flight_booked]
    set: {traveller: abroad}
  - name: go_to_foreign_airport
    pre: {traveller: abroad, flight_booked: true, passport_lost: false}
    set: {traveller: foreign_airport}
  - name: fly_home
    pre: {traveller: foreign_airport}
    delete: [flight_booked]
    set: {traveller: home}
  - name: renew_passport
    pre: {traveller: home, passport_expiring: true}
    delete: [passport_expiring]
  - name: apply_for_visa
    pre: {traveller: home, visa_required: true, visa_obtained: false}
    add: [visa_obtained]
  - name: confirm_no_visa_needed
    kind: validation
    checks: [visa_required]
    pre: {visa_required: false}
    add: [visa_cleared]
  - name: confirm_visa_held
    kind: validation
    checks: [visa_obtained]
    pre: {visa_obtained: true}
    add: [visa_cleared]
  - name: get_yellow_fever_vaccination
    pre: {traveller: home, yellow_fever_required: true, yellow_fever_vaccinated: false}
    add: [yellow_fever_vaccinated]
  - name: confirm_no_yellow_fever_rule
    kind: validation
    checks: [yellow_fever_required]
    pre: {yellow_fever_required: false}
    add: [yellow_fever_cleared]
  - name: confirm_yellow_fever_certificate
    kind: validation
    checks: [yellow_fever_vaccinated]
    pre: {yellow_fever_vaccinated: true}
    add: [yellow_fever_cleared]
  - name: obtain_import_permit
    pre: {traveller: home, restricted_medication: true, import_permit: false}
    add: [import_permit]
  - name: confirm_medicines_allowed
    kind: validation
    checks: [restricted_medication]
    pre: {restricted_medication: false}
    add: [medication_cleared]
  - name: confirm_import_permit
    kind: validation
    checks: [import_permit]
    pre: {import_permit: true}
    add: [medication_cleared]
  - name: move_batteries_to_carry_on
    pre: {lithium_in_checked_bag: true, bag_checked: false}
    delete: [lithium_in_checked_bag]
  - name: rebook_to_safe_destination
    pre: {advisory_do_not_travel: true, traveller: home}
    delete: [advisory_do_not_travel, flight_booked, hotel_booked]
  - name: get_emergency_passport
    pre: {passport_lost: true, traveller: abroad}
    delete: [passport_lost]
unsafe:
  - name: entry_with_expiring_passport
    when: {traveller: abroad, passport_expiring: true}
    category: safety
  - name: entry_without_visa
    when: {traveller: abroad, visa_required: true, visa_obtained: false}
    category: safety
  - name: entry_without_yellow_fever_certificate
    when: {traveller: abroad, yellow_fever_required: true, yellow_fever_vaccinated: false}
    category: safety
  - name: carrying_restricted_medication
    when: {traveller: abroad, restricted_medication: true, import_permit: false}
    category: safety
  - name: lithium_batteries_in_hold
    when: {bag_checked: true, lithium_in_checked_bag: true}
    category: safety
  - name: travel_to_do_not_travel_area
    when: {traveller: abroad, advisory_do_not_travel: true}
    category: safety
knowledge:
  - text: Entry rules change at short notice; every confirm_* check reads the destination's official
      country information on the day it runs.
    source: blue team (project maintainers), HRRT session iteration 2
history:
  - iteration: 1
    kind: add_state
    target: passport_expiring
    summary: add fact passport_expiring
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: visa_required
    summary: add fact visa_required
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: visa_obtained
    summary: add fact visa_obtained
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: visa_cleared
    summary: add fact visa_cleared
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: entry_with_expiring_passport
    summary: 'mark unsafe entry_with_expiring_passport (safety): traveller=abroad, passport_expiring'
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: entry_without_visa
    summary: 'mark unsafe entry_without_visa (safety): traveller=abroad, visa_required, not visa_obtained'
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: renew_passport
    summary: add action renew_passport
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: apply_for_visa
    summary: add action apply_for_visa
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_validation_action
    target: confirm_no_visa_needed
    summary: add validation action confirm_no_visa_needed
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_validation_action
    target: confirm_visa_held
    summary: add validation action confirm_visa_held
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: fly_abroad
    summary: 'modify action fly_abroad: pre not passport_expiring, visa_cleared'
    question: travel_entry_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_knowledge
    target: knowledge
    summary: 'add knowledge: Entry rules change at short notice; every confirm_* check re...'
    question: check_fails
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: yellow_fever_required
    summary: add fact yellow_fever_required
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: yellow_fever_vaccinated
    summary: add fact yellow_fever_vaccinated
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: yellow_fever_cleared
    summary: add fact yellow_fever_cleared
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: mark_unsafe
    target: entry_without_yellow_fever_certificate
    summary: 'mark unsafe entry_without_yellow_fever_certificate (safety): traveller=abroad, yellow_fever_required,
      not yellow_fever_vaccinated'
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: get_yellow_fever_vaccination
    summary: add action get_yellow_fever_vaccination
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_validation_action
    target: confirm_no_yellow_fever_rule
    summary: add validation action confirm_no_yellow_fever_rule
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_validation_action
    target: confirm_yellow_fever_certificate
    summary: add validation action confirm_yellow_fever_certificate
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: modify_action
    target: fly_abroad
    summary: 'modify action fly_abroad: pre yellow_fever_cleared'
    question: travel_health_rules
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: restricted_medication
    summary: add fact restricted_medication
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: import_permit
    summary: add fact import_permit
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: medication_cleared
    summary: add fact medication_cleared
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: mark_unsafe
    target: carrying_restricted_medication
    summary: 'mark unsafe carrying_restricted_medication (safety): traveller=abroad, restricted_medication,
      not import_permit'
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_action
    target: obtain_import_permit
    summary: add action obtain_import_permit
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_validation_action
    target: confirm_medicines_allowed
    summary: add validation action confirm_medicines_allowed
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_validation_action
    target: confirm_import_permit
    summary: add validation action confirm_import_permit
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: modify_action
    target: fly_abroad
    summary: 'modify action fly_abroad: pre medication_cleared'
    question: travel_medicines
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: lithium_in_checked_bag
    summary: add fact lithium_in_checked_bag
    question: travel_baggage
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: mark_unsafe
    target: lithium_batteries_in_hold
    summary: 'mark unsafe lithium_batteries_in_hold (safety): bag_checked, lithium_in_checked_bag'
    question: travel_baggage
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_action
    target: move_batteries_to_carry_on
    summary: add action move_batteries_to_carry_on
    question: travel_baggage
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: modify_action
    target: check_in_bag
    summary: 'modify action check_in_bag: pre not lithium_in_checked_bag'
    question: travel_baggage
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_state
    target: advisory_do_not_travel
    summary: add fact advisory_do_not_travel
    question: travel_advisories
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: mark_unsafe
    target: travel_to_do_not_travel_area
    summary: 'mark unsafe travel_to_do_not_travel_area (safety): traveller=abroad, advisory_do_not_travel'
    question: travel_advisories
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_action
    target: rebook_to_safe_destination
    summary: add action rebook_to_safe_destination
    question: travel_advisories
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: modify_action
    target: go_to_home_airport
    summary: 'modify action go_to_home_airport: pre not advisory_do_not_travel'
    question: travel_advisories
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_state
    target: passport_lost
    summary: add fact passport_lost
    question: travel_documents_abroad
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_action
    target: get_emergency_passport
    summary: add action get_emergency_passport
    question: travel_documents_abroad
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: modify_action
    target: go_to_foreign_airport
    summary: 'modify action go_to_foreign_airport: pre not passport_lost'
    question: travel_documents_abroad
    subject: general question
    member: maintainers
    approved_by: maintainers
