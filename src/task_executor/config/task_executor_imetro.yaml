# iMETRO's overrides of config/task_executor.yaml (the defaults are iMETRO's).
task_executor:
  ros__parameters:
    robot: imetro
    # the reduced-speed cap from the arm's Jacobian: the lever-arm bound held the retreat to the
    # safe pose at 0.085 m/s (47 s); with the Jacobian it runs at 0.15 m/s (about 15 s)
    kinematics_model: package://safety_sim/scenes/lunar_habitat.xml
    tcp_site: ee_site
    # speed and separation monitoring, measured terms (docs/executor.md):
    # latency: the detector node's whole assessment with depth, p95 147.0 ms
    # (benchmarks/results, node_depth), plus frame to decision over DDS, p99 27.8 ms (latency)
    ssm_latency: 0.175
    # T_s = stop_time + tracking_lag = 0.284 s: the slowest of 210 measured protective stops
    # (bench_protective_stop.py, seed 211: max 283.8 ms, p99 272.3 ms)
    ssm_tracking_lag: 0.184
    # Z_d: the depth detector's p95 min-distance error in the workspace, 11.1 cm
    # (models/detector/depth_eval_2, lunar_habitat heldout, seed 104)
    ssm_detector_error: 0.111
