# Valkyrie's overrides of config/task_executor.yaml (the household launch adds this file).
# Task joints: waist_yaw, then the right arm's seven joints (see config/valkyrie_task.yaml).
task_executor:
  ros__parameters:
    robot: valkyrie
    max_joint_velocity: [0.8, 1.0, 1.0, 1.0, 1.0, 1.2, 1.2, 1.2]
    max_joint_acceleration: [2.0, 3.0, 3.0, 3.0, 3.0, 4.0, 4.0, 4.0]
    tcp_lever_arms: [1.18, 0.752, 0.752, 0.752, 0.432, 0.282, 0.132, 0.132]   # m per joint, from sim/tools/tcp_lever_arms.py
