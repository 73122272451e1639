# iMETRO's overrides of config/task_executor.yaml (none: the defaults are iMETRO's).
task_executor:
  ros__parameters:
    robot: imetro
