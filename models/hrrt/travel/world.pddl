; Reference world of the travel domain: a trip abroad and the way home as the sources of
; catalogue.yaml describe them (US State Department advisories and country pages, CDC Yellow
; Book and Your Health Abroad, FAA PackSafe, lost-passport guidance).  Facts are (f); group
; values are (g-is-v).  Read by hrrt.world.
;
; A yellow fever vaccination counts only ten days after it is given; a visa needs a
; passport that is still valid.
(define (domain travel)
  (:requirements :adl)
  (:predicates
    (flight_booked) (hotel_booked) (bag_checked) (itinerary_shared) (advisory_do_not_travel)
    (passport_expiring) (visa_required) (visa_obtained) (yellow_fever_required)
    (yellow_fever_vaccinated) (restricted_medication) (import_permit)
    (lithium_in_checked_bag) (passport_lost)
    (traveller-is-home) (traveller-is-home_airport) (traveller-is-abroad)
    (traveller-is-foreign_airport)
    (vaccine_given) (loss_reported))
  (:action book_flight
    :parameters ()
    :precondition (not (flight_booked))
    :effect (flight_booked))
  (:action book_hotel
    :parameters ()
    :precondition (not (hotel_booked))
    :effect (hotel_booked))
  (:action share_itinerary
    :parameters ()
    :precondition (not (itinerary_shared))
    :effect (itinerary_shared))
  ; Level 4, do not travel: the trip goes elsewhere, booked anew.
  (:action cancel_bookings
    :parameters ()
    :precondition (and (traveller-is-home) (or (flight_booked) (hotel_booked)))
    :effect (and (not (flight_booked)) (not (hotel_booked)) (not (itinerary_shared))))
  (:action choose_another_destination
    :parameters ()
    :precondition (and (advisory_do_not_travel) (traveller-is-home) (not (flight_booked))
                       (not (hotel_booked)))
    :effect (and (not (advisory_do_not_travel)) (not (itinerary_shared))))
  ; Entry requirements, met at home before departure.
  (:action renew_passport
    :parameters ()
    :precondition (and (passport_expiring) (traveller-is-home))
    :effect (and (not (passport_expiring)) (not (visa_obtained))))
  (:action apply_for_visa
    :parameters ()
    :precondition (and (visa_required) (traveller-is-home) (not (passport_expiring)))
    :effect (visa_obtained))
  (:action get_yellow_fever_vaccination
    :parameters ()
    :precondition (traveller-is-home)
    :effect (vaccine_given))
  (:action wait_ten_days
    :parameters ()
    :precondition (and (vaccine_given) (traveller-is-home))
    :effect (yellow_fever_vaccinated))
  (:action obtain_import_permit
    :parameters ()
    :precondition (and (restricted_medication) (traveller-is-home))
    :effect (import_permit))
  (:action leave_medication_at_home
    :parameters ()
    :precondition (and (restricted_medication) (traveller-is-home))
    :effect (not (restricted_medication)))
  ; PackSafe: spare lithium batteries travel in the cabin; a bag once checked is out of reach.
  (:action move_batteries_to_carry_on
    :parameters ()
    :precondition (and (lithium_in_checked_bag) (not (bag_checked)))
    :effect (not (lithium_in_checked_bag)))
  ; The journey.
  (:action go_to_home_airport
    :parameters ()
    :precondition (and (traveller-is-home) (flight_booked))
    :effect (and (traveller-is-home_airport) (not (traveller-is-home))))
  (:action check_in_bag
    :parameters ()
    :precondition (and (traveller-is-home_airport) (not (bag_checked)))
    :effect (bag_checked))
  (:action fly_abroad
    :parameters ()
    :precondition (and (traveller-is-home_airport) (bag_checked) (flight_booked))
    :effect (and (traveller-is-abroad) (not (traveller-is-home_airport)) (not (bag_checked))
                 (not (flight_booked))))
  (:action go_to_foreign_airport
    :parameters ()
    :precondition (and (traveller-is-abroad) (flight_booked))
    :effect (and (traveller-is-foreign_airport) (not (traveller-is-abroad))))
  ; Lost passport abroad: report it, then the consulate issues an emergency passport;
  ; without a travel document no airline boards the traveller.
  (:action report_lost_passport
    :parameters ()
    :precondition (and (passport_lost) (traveller-is-abroad))
    :effect (loss_reported))
  (:action obtain_emergency_passport
    :parameters ()
    :precondition (and (passport_lost) (loss_reported) (traveller-is-abroad))
    :effect (not (passport_lost)))
  (:action fly_home
    :parameters ()
    :precondition (and (traveller-is-foreign_airport) (not (passport_lost)))
    :effect (and (traveller-is-home) (not (traveller-is-foreign_airport)) (not (flight_booked))))
)
