# HRRT model hypothesis M1 of travel: M0 plus the 11 edit(s) of iteration 1.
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
    pre: {traveller: home, flight_booked: true}
    set: {traveller: home_airport}
  - name: check_in_bag
    pre: {traveller: home_airport, bag_checked: false}
    add: [bag_checked]
  - name: fly_abroad
    pre: {traveller: home_airport, bag_checked: true, passport_expiring: false, visa_cleared: true}
    delete: [bag_checked, flight_booked]
    set: {traveller: abroad}
  - name: go_to_foreign_airport
    pre: {traveller: abroad, flight_booked: true}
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
unsafe:
  - name: entry_with_expiring_passport
    when: {traveller: abroad, passport_expiring: true}
    category: safety
  - name: entry_without_visa
    when: {traveller: abroad, visa_required: true, visa_obtained: false}
    category: safety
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
