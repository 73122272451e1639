# iMETRO's overrides of config/task_executor.yaml (the defaults are iMETRO's).
task_executor:
  ros__parameters:
    robot: imetro
    # the reduced-speed cap from the arm's Jacobian: the lever-arm bound held the retreat to the
    # safe pose at 0.085 m/s (47 s); with the Jacobian it runs at 0.15 m/s (about 15 s)
    kinematics_model: package://safety_sim/scenes/lunar_habitat.xml
    tcp_site: ee_site
