; Reference world of the nuclear defense domain: sheltering a family as the sources of
; catalogue.yaml describe them (CDC Radiation Emergencies: get inside, stay inside, stay
; tuned; self-decontamination; potassium iodide; Ready.gov Nuclear Explosion; first aid).
; Facts are (f); group values are (g-is-v).  Read by hrrt.world.
;
; Every task: a battery radio, water to wash with and KI tablets are in the house; the
; first-aid kit is part of the shelter's stock.
; hrrt-world-init: (battery_radio) (water_available) (ki_tablets_in_house)
(define (domain nuclear_defense)
  (:requirements :adl)
  (:predicates
    (radio_on) (shelter_stocked) (fallout_present) (contaminated) (hvac_on) (pet_outside)
    (ki_advised) (ki_taken) (basement_flooded) (family_member_injured) (first_aid_given)
    (family-is-in_house) (family-is-outside) (family-is-in_shelter)
    (shelter_room-is-basement) (shelter_room-is-interior_room)
    (battery_radio) (water_available) (ki_tablets_in_house) (outer_clothing_removed))
  (:action turn_on_radio
    :parameters ()
    :precondition (and (not (radio_on)) (battery_radio))
    :effect (radio_on))
  ; Stocking is of the room chosen for the shelter; a change of room leaves the stock behind.
  (:action stock_shelter
    :parameters ()
    :precondition (and (not (shelter_stocked)) (not (family-is-outside)))
    :effect (shelter_stocked))
  (:action choose_interior_room_shelter
    :parameters ()
    :precondition (and (shelter_room-is-basement) (not (family-is-in_shelter)))
    :effect (and (shelter_room-is-interior_room) (not (shelter_room-is-basement))
                 (not (shelter_stocked))))
  (:action bring_family_inside
    :parameters ()
    :precondition (family-is-outside)
    :effect (and (family-is-in_house) (not (family-is-outside))
                 (when (fallout_present) (contaminated))))
  (:action lead_family_to_shelter
    :parameters ()
    :precondition (family-is-in_house)
    :effect (and (family-is-in_shelter) (not (family-is-in_house))))
  ; Self-decontamination: the outer layer of clothing comes off, then exposed skin and hair
  ; are washed, before joining the others.
  (:action remove_outer_clothing
    :parameters ()
    :precondition (and (contaminated) (family-is-in_house))
    :effect (outer_clothing_removed))
  (:action wash_off_contamination
    :parameters ()
    :precondition (and (contaminated) (outer_clothing_removed) (water_available)
                       (family-is-in_house))
    :effect (and (not (contaminated)) (not (outer_clothing_removed))))
  ; Fans and forced air that draw outside air are shut off.
  (:action turn_off_hvac
    :parameters ()
    :precondition (hvac_on)
    :effect (not (hvac_on)))
  ; A pet comes in only before fallout arrives; someone must step out to fetch it.
  (:action bring_pet_inside
    :parameters ()
    :precondition (and (pet_outside) (not (fallout_present)) (not (family-is-in_shelter)))
    :effect (not (pet_outside)))
  ; KI only on the officials' advice, which the radio brings.
  (:action give_potassium_iodide
    :parameters ()
    :precondition (and (ki_tablets_in_house) (radio_on) (not (ki_taken)))
    :effect (ki_taken))
  ; First aid in the house or the shelter, with the kit of the stocked shelter.
  (:action give_first_aid
    :parameters ()
    :precondition (and (family_member_injured) (shelter_stocked)
                       (or (family-is-in_house) (family-is-in_shelter)))
    :effect (first_aid_given))
)
