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
