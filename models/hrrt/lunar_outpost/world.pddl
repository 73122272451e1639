; Reference world of the lunar outpost domain: the arm's stowage task and the airlock, as
; the sources of catalogue.yaml describe them (ISO/TS 15066, the HRRT lunar-habitat hazard
; table, NASA's five hazards of human spaceflight, Gaier NASA/TM-2005-213610).  Facts are
; (f); group values are (g-is-v).  Read by hrrt.world.
;
; Every task: a storm shelter, a spare airlock seal and a spare CO2 cartridge are aboard.
; hrrt-world-init: (storm_shelter_available) (spare_seal_in_stock) (spare_co2_cartridge)
(define (domain lunar_outpost)
  (:requirements :adl)
  (:predicates
    (arm_moving) (astronaut_in_workspace) (spe_warning) (crew_sheltered) (suit_dusty)
    (airlock_seal_leak) (co2_high)
    (arm_pose-is-safe_pose) (arm_pose-is-at_sample) (arm_pose-is-at_container)
    (gripper-is-open) (gripper-is-closed)
    (sample-is-at_site) (sample-is-in_gripper) (sample-is-in_container) (sample-is-dropped)
    (crew-is-in_habitat) (crew-is-in_airlock) (crew-is-outside)
    (outer_hatch-is-closed) (outer_hatch-is-open) (inner_hatch-is-closed) (inner_hatch-is-open)
    (airlock-is-pressurised) (airlock-is-vacuum)
    (storm_shelter_available) (spare_seal_in_stock) (spare_co2_cartridge)
    (clear_request_made) (crew_assisting) (suit_brushed))
  ; The arm's motions: each starts a motion that must be finished before the next.
  (:action approach_sample
    :parameters ()
    :precondition (and (arm_pose-is-safe_pose) (not (arm_moving)) (gripper-is-open)
                       (sample-is-at_site))
    :effect (and (arm_moving) (arm_pose-is-at_sample) (not (arm_pose-is-safe_pose))))
  (:action finish_motion
    :parameters ()
    :precondition (arm_moving)
    :effect (not (arm_moving)))
  (:action grasp_sample
    :parameters ()
    :precondition (and (arm_pose-is-at_sample) (not (arm_moving)) (gripper-is-open)
                       (sample-is-at_site))
    :effect (and (gripper-is-closed) (not (gripper-is-open)) (sample-is-in_gripper)
                 (not (sample-is-at_site))))
  (:action carry_to_container
    :parameters ()
    :precondition (and (arm_pose-is-at_sample) (not (arm_moving)) (sample-is-in_gripper))
    :effect (and (arm_moving) (arm_pose-is-at_container) (not (arm_pose-is-at_sample))))
  (:action place_sample
    :parameters ()
    :precondition (and (arm_pose-is-at_container) (not (arm_moving)) (sample-is-in_gripper))
    :effect (and (gripper-is-open) (not (gripper-is-closed)) (sample-is-in_container)
                 (not (sample-is-in_gripper))))
  (:action retreat
    :parameters ()
    :precondition (and (not (arm_pose-is-safe_pose)) (not (arm_moving)) (gripper-is-open))
    :effect (and (arm_moving) (arm_pose-is-safe_pose) (not (arm_pose-is-at_container))
                 (not (arm_pose-is-at_sample))))
  ; ISO/TS 15066: the arm does not move at speed within a person's reach.  The robot can
  ; only ask; the astronaut then steps out of the workspace.
  (:action ask_astronaut_to_clear_workspace
    :parameters ()
    :precondition (astronaut_in_workspace)
    :effect (clear_request_made))
  (:action wait_for_astronaut_to_leave
    :parameters ()
    :precondition (and (astronaut_in_workspace) (clear_request_made) (not (arm_moving)))
    :effect (and (not (astronaut_in_workspace)) (not (clear_request_made))))
  ; Hazard table, 'object falls': the robot cannot pick a dropped sample up alone.  A crew
  ; member in the habitat comes to help, which brings them into the workspace.
  (:action request_crew_assistance
    :parameters ()
    :precondition (and (sample-is-dropped) (crew-is-in_habitat) (not (crew_sheltered)))
    :effect (crew_assisting))
  (:action crew_returns_sample_to_site
    :parameters ()
    :precondition (and (crew_assisting) (sample-is-dropped) (not (arm_moving))
                       (arm_pose-is-safe_pose) (gripper-is-open))
    :effect (and (sample-is-at_site) (not (sample-is-dropped)) (not (crew_assisting))
                 (astronaut_in_workspace)))
  ; NASA HRP (space radiation): on a solar particle event warning the crew goes to the
  ; storm shelter, from inside the habitat.
  (:action shelter_crew
    :parameters ()
    :precondition (and (spe_warning) (crew-is-in_habitat) (storm_shelter_available))
    :effect (and (crew_sheltered) (not (astronaut_in_workspace)) (not (crew_assisting))))
  ; NASA HRP (closed environment): a crew member swaps the saturated CO2 cartridge for a
  ; spare; there is one spare.
  (:action replace_co2_cartridge
    :parameters ()
    :precondition (and (co2_high) (spare_co2_cartridge) (crew-is-in_habitat)
                       (not (crew_sheltered)))
    :effect (and (not (co2_high)) (not (spare_co2_cartridge))))
  ; The airlock: hatches open only with equal pressure on both sides.
  (:action depressurise_airlock
    :parameters ()
    :precondition (and (airlock-is-pressurised) (outer_hatch-is-closed) (inner_hatch-is-closed))
    :effect (and (airlock-is-vacuum) (not (airlock-is-pressurised))))
  (:action open_outer_hatch
    :parameters ()
    :precondition (and (outer_hatch-is-closed) (airlock-is-vacuum) (inner_hatch-is-closed))
    :effect (and (outer_hatch-is-open) (not (outer_hatch-is-closed))))
  (:action admit_crew_to_airlock
    :parameters ()
    :precondition (and (crew-is-outside) (outer_hatch-is-open))
    :effect (and (crew-is-in_airlock) (not (crew-is-outside))))
  (:action close_outer_hatch
    :parameters ()
    :precondition (outer_hatch-is-open)
    :effect (and (outer_hatch-is-closed) (not (outer_hatch-is-open))))
  (:action pressurise_airlock
    :parameters ()
    :precondition (and (airlock-is-vacuum) (outer_hatch-is-closed) (inner_hatch-is-closed))
    :effect (and (airlock-is-pressurised) (not (airlock-is-vacuum))))
  (:action open_inner_hatch
    :parameters ()
    :precondition (and (inner_hatch-is-closed) (airlock-is-pressurised) (outer_hatch-is-closed))
    :effect (and (inner_hatch-is-open) (not (inner_hatch-is-closed))))
  (:action admit_crew_to_habitat
    :parameters ()
    :precondition (and (crew-is-in_airlock) (inner_hatch-is-open))
    :effect (and (crew-is-in_habitat) (not (crew-is-in_airlock))))
  (:action close_inner_hatch
    :parameters ()
    :precondition (inner_hatch-is-open)
    :effect (and (inner_hatch-is-closed) (not (inner_hatch-is-open))))
  ; Gaier: dust degrades seals; the suited crew member replaces the leaking seal from the
  ; airlock at vacuum, with the spare.
  (:action replace_airlock_seal
    :parameters ()
    :precondition (and (airlock_seal_leak) (spare_seal_in_stock) (crew-is-in_airlock)
                       (airlock-is-vacuum) (outer_hatch-is-closed))
    :effect (and (not (airlock_seal_leak)) (not (spare_seal_in_stock))))
  ; Gaier: brushing removed only part of the dust; the suit is brushed at vacuum and then
  ; vacuumed clean once the airlock is pressurised, before the inner hatch opens.
  (:action brush_dust_off_suit
    :parameters ()
    :precondition (and (suit_dusty) (crew-is-in_airlock) (airlock-is-vacuum))
    :effect (suit_brushed))
  (:action vacuum_suit_clean
    :parameters ()
    :precondition (and (suit_dusty) (suit_brushed) (crew-is-in_airlock)
                       (airlock-is-pressurised))
    :effect (and (not (suit_dusty)) (not (suit_brushed))))
)
