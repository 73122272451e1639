# Valkyrie's overrides of config/task_executor.yaml (the household launch adds this file).
# Task joints: waist_yaw, then the right arm's seven joints (see config/valkyrie_task.yaml).
task_executor:
  ros__parameters:
    robot: valkyrie
    max_joint_velocity: [0.8, 1.0, 1.0, 1.0, 1.0, 1.2, 1.2, 1.2]
    max_joint_acceleration: [2.0, 3.0, 3.0, 3.0, 3.0, 4.0, 4.0, 4.0]
    tcp_lever_arms: [1.18, 0.752, 0.752, 0.752, 0.432, 0.282, 0.132, 0.132]   # m per joint, from sim/tools/tcp_lever_arms.py
    # speed and separation monitoring, measured terms (docs/executor.md):
    # latency: the detector node's whole assessment with depth (two depth cameras), p95
    # 375.5 ms (benchmarks/results, node_depth), plus frame to decision over DDS, p99 27.8 ms
    ssm_latency: 0.403
    # T_s = stop_time + tracking_lag = 0.284 s: iMETRO's slowest measured protective stop
    # (bench_protective_stop.py measures iMETRO only; Valkyrie's stop is not measured)
    ssm_tracking_lag: 0.184
    # Z_d: the depth detector's p95 min-distance error in the workspace, 31.1 cm
    # (models/detector/depth_eval_2, household heldout, seed 105)
    ssm_detector_error: 0.311
