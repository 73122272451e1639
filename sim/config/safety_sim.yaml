# Parameters of safety_sim's sim_node; the table in safety_sim/parameters.py has the same names
# and defaults (a test checks). The sim node runs on wall time: it is the /clock source.
sim_node:
  ros__parameters:
    scenario: abort_on_astronaut   # safe_stowage | abort_on_astronaut
    seed: 0
    astronaut_entry_time: 7.0      # s sim time, +-1 s by seed (mid move_to_container)
    camera_rate: 10.0              # Hz sim time
    camera_width: 320
    camera_height: 240
    joint_state_rate: 50.0         # Hz sim time
    real_time_factor: 1.0
    duration: 0.0                  # s sim time; 0 = run forever
    lighting_scale: 1.0            # 0.2 .. 2.0
