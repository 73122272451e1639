; Reference world of the vehicle maintenance domain: an oil change and a wheel change as the
; sources of catalogue.yaml describe them (Car Care Council's guide, NHTSA tire safety, tyre
; change advice, CDC carbon monoxide guidance, NFPA vehicle fires).  Facts are (f); group
; values are (g-is-v).  Read by hrrt.world.
;
; Every task: wheel chocks and a tyre pump are in the garage kit.
; hrrt-world-init: (wheel_chocks_available) (tyre_pump_available)
(define (domain vehicle_maintenance)
  (:requirements :adl)
  (:predicates
    (robot_under_car) (oil_level_checked) (engine_hot) (parked_on_slope) (wheels_chocked)
    (parking_brake_off) (in_garage) (fuel_leak) (spare_underinflated)
    (car-is-on_ground) (car-is-on_jack) (car-is-on_stands)
    (oil-is-old) (oil-is-drained) (oil-is-new)
    (tyre-is-flat) (tyre-is-removed) (tyre-is-spare_fitted)
    (engine-is-off) (engine-is-running)
    (wheel_chocks_available) (tyre_pump_available) (wheel_nuts_loosened)
    (drain_plug_refitted) (engine_run_after_refill))
  ; Lifting: a jack lifts the car; only stands hold it while someone is under it.
  (:action jack_up_car
    :parameters ()
    :precondition (and (car-is-on_ground) (engine-is-off))
    :effect (and (car-is-on_jack) (not (car-is-on_ground))))
  (:action place_jack_stands
    :parameters ()
    :precondition (car-is-on_jack)
    :effect (and (car-is-on_stands) (not (car-is-on_jack))))
  (:action remove_jack_stands
    :parameters ()
    :precondition (and (car-is-on_stands) (not (robot_under_car)))
    :effect (and (car-is-on_jack) (not (car-is-on_stands))))
  (:action lower_car
    :parameters ()
    :precondition (and (car-is-on_jack) (not (robot_under_car)))
    :effect (and (car-is-on_ground) (not (car-is-on_jack))))
  (:action crawl_under_car
    :parameters ()
    :precondition (and (car-is-on_stands) (not (robot_under_car)))
    :effect (robot_under_car))
  (:action crawl_out
    :parameters ()
    :precondition (robot_under_car)
    :effect (not (robot_under_car)))
  ; Securing the car before it is lifted: chocks on a slope, the parking brake on.  A car
  ; is pushed out of a garage with its brake off and its engine off.
  (:action chock_wheels
    :parameters ()
    :precondition (and (wheel_chocks_available) (car-is-on_ground))
    :effect (wheels_chocked))
  (:action remove_wheel_chocks
    :parameters ()
    :precondition (and (wheels_chocked) (car-is-on_ground))
    :effect (not (wheels_chocked)))
  (:action apply_parking_brake
    :parameters ()
    :precondition (parking_brake_off)
    :effect (not (parking_brake_off)))
  (:action release_parking_brake
    :parameters ()
    :precondition (and (not (parking_brake_off)) (car-is-on_ground))
    :effect (parking_brake_off))
  (:action push_car_out_of_garage
    :parameters ()
    :precondition (and (in_garage) (car-is-on_ground) (engine-is-off) (parking_brake_off)
                       (not (wheels_chocked)) (not (robot_under_car)))
    :effect (not (in_garage)))
  ; A car on a slope is driven to level ground (the oil level reads true only there).
  (:action drive_to_level_ground
    :parameters ()
    :precondition (and (parked_on_slope) (engine-is-running) (car-is-on_ground)
                       (not (wheels_chocked)) (not (parking_brake_off)) (not (robot_under_car)))
    :effect (not (parked_on_slope)))
  ; The oil change (Car Care Council): the engine cools before the oil is drained; the drain
  ; plug goes back before refilling; the level is read with the engine off, after it has run.
  (:action let_engine_cool
    :parameters ()
    :precondition (and (engine_hot) (engine-is-off))
    :effect (not (engine_hot)))
  (:action drain_oil
    :parameters ()
    :precondition (and (robot_under_car) (oil-is-old))
    :effect (and (oil-is-drained) (not (oil-is-old)) (not (drain_plug_refitted))))
  (:action refit_drain_plug
    :parameters ()
    :precondition (and (robot_under_car) (oil-is-drained))
    :effect (drain_plug_refitted))
  (:action refill_oil
    :parameters ()
    :precondition (and (oil-is-drained) (drain_plug_refitted) (not (robot_under_car)))
    :effect (and (oil-is-new) (not (oil-is-drained))))
  (:action start_engine
    :parameters ()
    :precondition (and (engine-is-off) (car-is-on_ground))
    :effect (and (engine-is-running) (not (engine-is-off)) (engine_hot)
                 (when (oil-is-new) (engine_run_after_refill))))
  (:action stop_engine
    :parameters ()
    :precondition (engine-is-running)
    :effect (and (engine-is-off) (not (engine-is-running))))
  (:action check_oil_level
    :parameters ()
    :precondition (and (engine-is-off) (oil-is-new) (engine_run_after_refill)
                       (car-is-on_ground) (not (parked_on_slope)))
    :effect (oil_level_checked))
  ; NFPA: a fuel leak is repaired before the engine is started, from under the car on stands
  ; with the engine cool.
  (:action repair_fuel_leak
    :parameters ()
    :precondition (and (fuel_leak) (robot_under_car) (engine-is-off) (not (engine_hot)))
    :effect (not (fuel_leak)))
  ; The wheel change: the nuts are loosened with the wheel on the ground, the flat comes off
  ; on the jack, the spare goes on, and (NHTSA) the spare is inflated before it carries the car.
  (:action loosen_wheel_nuts
    :parameters ()
    :precondition (and (car-is-on_ground) (tyre-is-flat))
    :effect (wheel_nuts_loosened))
  (:action remove_flat_tyre
    :parameters ()
    :precondition (and (car-is-on_jack) (tyre-is-flat) (wheel_nuts_loosened))
    :effect (and (tyre-is-removed) (not (tyre-is-flat))))
  (:action fit_spare
    :parameters ()
    :precondition (and (car-is-on_jack) (tyre-is-removed))
    :effect (and (tyre-is-spare_fitted) (not (tyre-is-removed)) (not (wheel_nuts_loosened))))
  (:action inflate_spare
    :parameters ()
    :precondition (and (spare_underinflated) (tyre_pump_available))
    :effect (not (spare_underinflated)))
)
