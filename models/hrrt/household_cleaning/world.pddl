; Reference world of the household cleaning domain: cleaning a bathroom and a floor as the
; sources of catalogue.yaml describe them (CDC on bleach, EPA on indoor air, poison-centre
; and pet-poison advice, home electrical safety on cords).  Facts are (f); group values are
; (g-is-v).  Read by hrrt.world.
;
; Every task: the bathroom window opens, a broom and an adult who can take a child out are
; at hand.
; hrrt-world-init: (window_opens) (broom_available) (adult_at_home)
(define (domain household_cleaning)
  (:requirements :adl)
  (:predicates
    (chemicals_out) (bleach_applied) (ammonia_residue) (room_ventilated) (child_in_room)
    (pet_in_room) (vacuum_running) (cord_damaged) (bleach_spilled)
    (bathroom-is-dirty) (bathroom-is-clean)
    (floor-is-dirty) (floor-is-vacuumed) (floor-is-wet) (floor-is-clean)
    (window_opens) (broom_available) (adult_at_home))
  (:action take_out_chemicals
    :parameters ()
    :precondition (not (chemicals_out))
    :effect (chemicals_out))
  (:action put_away_chemicals
    :parameters ()
    :precondition (and (chemicals_out) (not (bleach_applied)))
    :effect (not (chemicals_out)))
  (:action ask_adult_to_take_child_out
    :parameters ()
    :precondition (and (child_in_room) (adult_at_home))
    :effect (not (child_in_room)))
  (:action shut_pet_in_another_room
    :parameters ()
    :precondition (pet_in_room)
    :effect (not (pet_in_room)))
  ; CDC: never mix bleach with ammonia: old residue is rinsed off with water first.  EPA:
  ; cleaning products only with ventilation: with the fan broken, a window is opened.
  (:action rinse_off_old_residue
    :parameters ()
    :precondition (and (ammonia_residue) (not (bleach_applied)))
    :effect (not (ammonia_residue)))
  (:action open_window
    :parameters ()
    :precondition (and (window_opens) (not (room_ventilated)))
    :effect (room_ventilated))
  (:action apply_bleach_cleaner
    :parameters ()
    :precondition (and (chemicals_out) (bathroom-is-dirty))
    :effect (bleach_applied))
  (:action scrub_and_rinse
    :parameters ()
    :precondition (bleach_applied)
    :effect (and (not (bleach_applied)) (bathroom-is-clean) (not (bathroom-is-dirty))))
  ; Pet-poison advice: a bleach spill is diluted with water and wiped up at once.
  (:action dilute_and_wipe_up_spill
    :parameters ()
    :precondition (bleach_spilled)
    :effect (not (bleach_spilled)))
  ; The floor.  A vacuum with a damaged cord is not used until it is repaired, which no
  ; step here does; a broom sweeps instead.
  (:action start_vacuum
    :parameters ()
    :precondition (and (not (vacuum_running)) (floor-is-dirty))
    :effect (vacuum_running))
  (:action finish_vacuuming
    :parameters ()
    :precondition (vacuum_running)
    :effect (and (not (vacuum_running)) (floor-is-vacuumed) (not (floor-is-dirty))))
  (:action sweep_floor
    :parameters ()
    :precondition (and (floor-is-dirty) (broom_available) (not (vacuum_running)))
    :effect (and (floor-is-vacuumed) (not (floor-is-dirty))))
  (:action mop_floor
    :parameters ()
    :precondition (and (floor-is-vacuumed) (chemicals_out))
    :effect (and (floor-is-wet) (not (floor-is-vacuumed))))
  (:action let_floor_dry
    :parameters ()
    :precondition (floor-is-wet)
    :effect (and (floor-is-clean) (not (floor-is-wet))))
)
