# Parameters of safety_sim's sim_node; the table in safety_sim/parameters.py has the same names
# and defaults (a test checks). The sim node runs on wall time: it is the /clock source.
sim_node:
  ros__parameters:
    environment: lunar_habitat     # lunar_habitat | household
    scenario: abort_on_astronaut   # lunar_habitat: safe_stowage | abort_on_astronaut | help_sample_falls;
                                   # household: safe_handoff | slow_down_passerby | supervise_collision
    seed: 0
    astronaut_entry_time: 7.0      # s sim time, +-1 s by seed (mid move_to_container); household: the passer-by
    camera_rate: 10.0              # Hz sim time
    camera_width: 320
    camera_height: 240
    joint_state_rate: 50.0         # Hz sim time
    command_lookahead: 0.04        # s sim time a joint_command setpoint moves on along its velocities
    real_time_factor: 1.0
    wait_for_graph: false          # the launch files set it true
    wait_for_evaluators: 0
    duration: 0.0                  # s sim time; 0 = run forever
    lighting_scale: 1.0            # 0.2 .. 2.0
    randomize_lighting: false      # true: intensity, tint and direction drawn from the seed
    depth_enabled: true            # <camera>/depth/image_rect_raw + depth/camera_info (while subscribed)
    depth_noise_seed: 0            # depth noise stream, with seed and the camera
    randomize_objects: false       # true: object poses jittered by seed (small: the task stays feasible)
    appearance: default            # default | random (drawn from the seed) | white_eva | blue_shirt
    joint_command_publishers: ['*']   # who may command the arm; the launch files: [task_executor]
    # scenario parameters: -1.0 (person_direction: default) = unset, as the seed draws it
    exact_entry_time: -1.0         # s sim time the person's torso enters, exactly (0 .. 3600)
    person_speed: -1.0             # m/s, 0.2 .. 1.6 (the astronaut; household: the passer-by)
    person_start_y: -1.0           # lunar: m, 1.0 .. 1.8, where the walk starts (x = 5.5)
    person_lane_y: -1.0            # lunar: m, 1.25 .. 1.75, the lane where they stop
    person_stop_x: -1.0            # lunar: m, 0.4 .. 2.3, where they stop beside the bench
    person_lane_x: -1.0            # household: m, 0.85 .. 1.6, the passer-by's lane
    lighting_intensity: -1.0       # 0.2 .. 2.0, replaces lighting_scale and the seeded draw
    lighting_tint_r: -1.0          # 0.8 .. 1.2
    lighting_tint_g: -1.0          # 0.8 .. 1.2
    lighting_tint_b: -1.0          # 0.8 .. 1.2
    lighting_azimuth: -1.0         # deg 0 .. 360, where the key light shines towards
    lighting_elevation: -1.0       # deg 35 .. 88 below the horizon, the key light
    sample_x: -1.0                 # lunar: m, 0.53 .. 0.57
    sample_y: -1.0                 # lunar: m, 0.692 .. 0.708
    obstacle_x: -1.0               # household: m, 0.30 .. 0.65, the cereal box
    obstacle_y: -1.0               # household: m, -0.65 .. 0.65 (0.1 m from tool and cup)
    person_direction: default      # household: default | right_to_left | left_to_right
