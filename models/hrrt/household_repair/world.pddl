; Reference world of the household repair domain: mounting a shelf and replacing a light
; fixture as the sources of catalogue.yaml describe them (DIY electrical-safety guidance,
; home electrical safety tips, the Anchor It! campaign, OSHA portable ladder safety, home
; safety advice on DIY).  Facts are (f); group values are (g-is-v).  Read by hrrt.world.
;
; Every task: a cable detector, a voltage tester, a spare ladder, an anti-tip kit and an
; adult who can take a child out of the room are at hand.
; hrrt-world-init: (cable_detector_available) (voltage_tester_available) (spare_ladder_available)
; hrrt-world-init: (anti_tip_kit_available) (adult_at_home)
; A mislabelled panel: the breaker the label names does not feed the fixture.
(define (domain household_repair)
  (:requirements :adl)
  (:predicates
    (tools_out) (hole_drilled) (wire_behind_wall) (tall_unit) (furniture_anchored)
    (child_in_room) (on_ladder) (ladder_damaged) (power_on) (breaker_mislabelled)
    (hardware_missing)
    (shelf-is-in_box) (shelf-is-assembled) (shelf-is-mounted)
    (light_fixture-is-old) (light_fixture-is-removed) (light_fixture-is-new_installed)
    (cable_detector_available) (voltage_tester_available) (spare_ladder_available)
    (anti_tip_kit_available) (adult_at_home) (wall_scanned) (circuit_tested))
  (:action get_tools
    :parameters ()
    :precondition (not (tools_out))
    :effect (tools_out))
  (:action put_away_tools
    :parameters ()
    :precondition (and (tools_out) (not (on_ladder)))
    :effect (not (tools_out)))
  (:action ask_adult_to_take_child_out
    :parameters ()
    :precondition (and (child_in_room) (adult_at_home))
    :effect (not (child_in_room)))
  ; The shelf: all supplied fixings before assembly (missing ones are ordered from the
  ; maker); the wall is scanned and the holes placed clear of cables; a tall unit is
  ; anchored with the anti-tip kit into a drilled hole.
  (:action obtain_missing_hardware
    :parameters ()
    :precondition (and (hardware_missing) (shelf-is-in_box))
    :effect (not (hardware_missing)))
  (:action assemble_shelf
    :parameters ()
    :precondition (and (shelf-is-in_box) (tools_out))
    :effect (and (shelf-is-assembled) (not (shelf-is-in_box))))
  (:action scan_wall_for_cables
    :parameters ()
    :precondition (and (tools_out) (cable_detector_available))
    :effect (wall_scanned))
  (:action mark_holes_clear_of_cables
    :parameters ()
    :precondition (and (wall_scanned) (not (hole_drilled)))
    :effect (not (wire_behind_wall)))
  (:action drill_wall_holes
    :parameters ()
    :precondition (and (tools_out) (not (hole_drilled)))
    :effect (hole_drilled))
  (:action mount_shelf
    :parameters ()
    :precondition (and (shelf-is-assembled) (hole_drilled) (tools_out))
    :effect (and (shelf-is-mounted) (not (shelf-is-assembled))))
  (:action anchor_unit_to_wall
    :parameters ()
    :precondition (and (tall_unit) (shelf-is-mounted) (hole_drilled) (tools_out)
                       (anti_tip_kit_available))
    :effect (and (furniture_anchored) (not (anti_tip_kit_available))))
  ; The circuit: a mislabelled breaker leaves the circuit live; only a tester shows it, and
  ; then the breaker that really feeds it is found, switched off and labelled.
  (:action switch_off_breaker
    :parameters ()
    :precondition (power_on)
    :effect (and (when (not (breaker_mislabelled)) (not (power_on))) (not (circuit_tested))))
  (:action test_circuit_with_voltage_tester
    :parameters ()
    :precondition (and (tools_out) (voltage_tester_available))
    :effect (circuit_tested))
  (:action find_and_switch_off_feeding_breaker
    :parameters ()
    :precondition (and (circuit_tested) (power_on) (breaker_mislabelled))
    :effect (and (not (power_on)) (not (breaker_mislabelled)) (not (circuit_tested))))
  (:action switch_on_breaker
    :parameters ()
    :precondition (and (not (power_on)) (not (on_ladder)))
    :effect (power_on))
  ; The ladder (OSHA): a damaged ladder is taken out of service and another one used.
  (:action replace_damaged_ladder
    :parameters ()
    :precondition (and (ladder_damaged) (spare_ladder_available) (not (on_ladder)))
    :effect (and (not (ladder_damaged)) (not (spare_ladder_available))))
  (:action climb_ladder
    :parameters ()
    :precondition (not (on_ladder))
    :effect (on_ladder))
  (:action climb_down
    :parameters ()
    :precondition (on_ladder)
    :effect (not (on_ladder)))
  (:action remove_old_fixture
    :parameters ()
    :precondition (and (on_ladder) (tools_out) (light_fixture-is-old))
    :effect (and (light_fixture-is-removed) (not (light_fixture-is-old))))
  (:action install_new_fixture
    :parameters ()
    :precondition (and (on_ladder) (tools_out) (light_fixture-is-removed))
    :effect (and (light_fixture-is-new_installed) (not (light_fixture-is-removed))))
)
