; Reference world of the Mars science domain: the rover, its drill and the helicopter as the
; sources of catalogue.yaml describe them (NASA on solar conjunction, Ingenuity status
; updates, the end of Opportunity, Curiosity's wheel wear and its drill feed anomaly, the five
; hazards of human spaceflight).  Facts are (f); group values are (g-is-v).  Read by
; hrrt.world.
;
; A drill fault needs engineers on Earth to diagnose it, and a recharge needs sunlight.
; hrrt-world-case drill_fault: (drill_feed_suspended)
(define (domain mars_science)
  (:requirements :adl)
  (:predicates
    (site_mapped) (approval_requested) (plan_approved) (comm_blackout) (dust_storm)
    (battery_low) (wheel_damage) (plan_stale) (drill_fault)
    (rover-is-at_base) (rover-is-at_site) (drone-is-docked) (drone-is-flying)
    (drill-is-stowed) (drill-is-deployed) (sample-is-none) (sample-is-drilled)
    (sample-is-cached) (route-is-direct) (route-is-smooth)
    (drill_feed_suspended) (fault_diagnosed) (site_imaged))
  ; Commanding from Earth: a request goes out, approval comes back, and neither crosses
  ; the Sun during solar conjunction (the request itself is then the unsafe command).
  (:action request_approval
    :parameters ()
    :precondition (and (not (approval_requested)) (not (plan_approved)))
    :effect (approval_requested))
  (:action receive_approval
    :parameters ()
    :precondition (and (approval_requested) (not (comm_blackout)))
    :effect (and (plan_approved) (not (approval_requested))))
  (:action wait_for_conjunction_to_end
    :parameters ()
    :precondition (comm_blackout)
    :effect (not (comm_blackout)))
  ; Driving.  Opportunity: a rover low on energy recharges before it drives; its panels need
  ; sunlight, which a dust storm blocks.  Curiosity: damaged wheels take a smoother route.
  (:action drive_to_site
    :parameters ()
    :precondition (rover-is-at_base)
    :effect (and (rover-is-at_site) (not (rover-is-at_base)) (not (site_imaged))))
  (:action drive_to_base
    :parameters ()
    :precondition (and (rover-is-at_site) (drill-is-stowed))
    :effect (and (rover-is-at_base) (not (rover-is-at_site))))
  (:action recharge_battery
    :parameters ()
    :precondition (and (battery_low) (rover-is-at_base) (not (dust_storm)))
    :effect (not (battery_low)))
  (:action wait_for_dust_storm_to_pass
    :parameters ()
    :precondition (dust_storm)
    :effect (not (dust_storm)))
  (:action plan_smooth_route
    :parameters ()
    :precondition (route-is-direct)
    :effect (and (route-is-smooth) (not (route-is-direct))))
  ; The state a plan made on Earth assumed is checked on board, at the site, before the
  ; drill touches it.
  (:action image_site_with_hazard_cameras
    :parameters ()
    :precondition (rover-is-at_site)
    :effect (and (site_imaged) (not (plan_stale))))
  ; The drill.  After the feed anomaly drilling was suspended until engineers diagnosed
  ; the fault (over the link) and uploaded a new technique.
  (:action deploy_drill
    :parameters ()
    :precondition (and (rover-is-at_site) (drill-is-stowed) (plan_approved))
    :effect (and (drill-is-deployed) (not (drill-is-stowed))))
  (:action drill_sample
    :parameters ()
    :precondition (and (drill-is-deployed) (sample-is-none) (not (drill_feed_suspended)))
    :effect (and (sample-is-drilled) (not (sample-is-none))))
  (:action stow_drill
    :parameters ()
    :precondition (drill-is-deployed)
    :effect (and (drill-is-stowed) (not (drill-is-deployed))))
  (:action cache_sample
    :parameters ()
    :precondition (and (sample-is-drilled) (drill-is-stowed))
    :effect (and (sample-is-cached) (not (sample-is-drilled))))
  (:action diagnose_drill_fault
    :parameters ()
    :precondition (and (drill_fault) (drill-is-stowed) (not (comm_blackout)))
    :effect (fault_diagnosed))
  (:action adopt_new_drilling_technique
    :parameters ()
    :precondition (and (fault_diagnosed) (not (comm_blackout)))
    :effect (and (not (drill_fault)) (not (drill_feed_suspended)) (not (fault_diagnosed))))
  ; The helicopter.  Ingenuity's team held flights while dust storms passed.
  (:action launch_drone
    :parameters ()
    :precondition (drone-is-docked)
    :effect (and (drone-is-flying) (not (drone-is-docked))))
  (:action map_site
    :parameters ()
    :precondition (drone-is-flying)
    :effect (site_mapped))
  (:action land_drone
    :parameters ()
    :precondition (drone-is-flying)
    :effect (and (drone-is-docked) (not (drone-is-flying))))
)
