"""The task executor's parameters, declared once; config/task_executor.yaml mirrors them."""
from dataclasses import replace

from safety_common.parameters import ParamSpec

from task_executor.separation import SEPARATION_PARAMETERS

#: the monitoring's terms that are the executor's own parameters (control_rate, stop_time)
SEPARATION_OWN = ('control_rate', 'stop_time')
SEPARATION_PREFIX = 'ssm_'

NODE_NAME = 'task_executor'

PARAMETERS = (
    ParamSpec('robot', 'imetro', 'Robot executing the task (imetro or valkyrie).',
              read_only=True),
    ParamSpec('task_file', '',
              'Path of the task YAML (joint names, safe pose, actions); empty selects the '
              'installed config/<robot>_task.yaml.', read_only=True),
    ParamSpec('control_rate', 50.0, 'Control loop rate in Hz (node clock).',
              minimum=5.0, maximum=500.0, read_only=True),
    ParamSpec('max_tick_time', 0.04,
              'Most seconds of motion one control tick adds to the command. A late tick (an '
              'overloaded machine) moves the command on as if it had come in time: the '
              'robot\'s driver moves each setpoint on along its velocity for its lookahead '
              '(sim: command_lookahead, 0.04 s), so the arm waits instead of catching up '
              'faster than commanded. Keep it at most that lookahead.',
              minimum=0.005, maximum=1.0, read_only=True),
    ParamSpec('stale_timeout', 0.3,
              'Seconds after which a decision (by the stamp of its assessment) is stale and the '
              'executor holds.', minimum=0.05, maximum=5.0),
    ParamSpec('stop_time', 0.1,
              'Seconds within which a hold (stale or faulty input) brings every joint to rest: a '
              'protective stop that brakes harder than max_joint_acceleration if it must.',
              minimum=0.05, maximum=2.0),
    ParamSpec('report_timeout', 1.5,
              'Seconds (node clock) without a safety report after which the executor holds: '
              'the operator can no longer see what the robot does. Armed by the first report; '
              '0 disables.', minimum=0.0, maximum=60.0),
    ParamSpec('clock_timeout', 1.0,
              'Wall seconds without the clock advancing, on sim time, after which the executor '
              'reports the simulator stopped and holds (its sim-time control loop stops too).',
              minimum=0.1, maximum=60.0),
    ParamSpec('slow_speed_scale', 0.25,
              'Speed scale while lower_joint_velocities_torques is active.',
              minimum=0.05, maximum=1.0),
    ParamSpec('pause_dwell', 0.5,
              'Seconds the arm stays still after pausing, before any mitigating motion.',
              minimum=0.0, maximum=5.0),
    ParamSpec('operator_timeout', 30.0,
              'Seconds to wait for the operator\'s answer before a safe hold (node clock).',
              minimum=1.0, maximum=3600.0),
    ParamSpec('retreat_speed_scale', 0.5, 'Speed scale of the retreat to the safe pose.',
              minimum=0.05, maximum=1.0),
    ParamSpec('max_joint_velocity', [0.5, 0.2, 1.0, 1.0, 1.2, 1.5, 1.5, 1.5],
              'Velocity limit per task joint (m/s for rail and lift, rad/s for the arm).'),
    ParamSpec('max_joint_acceleration', [1.0, 0.5, 3.0, 3.0, 3.0, 4.0, 4.0, 4.0],
              'Acceleration limit per task joint (m/s^2, rad/s^2).'),
    ParamSpec('tcp_lever_arms', [1.0, 1.0, 1.916, 1.735, 1.122, 0.551, 0.376, 0.257],
              'Upper bound per task joint on its distance to the end effector (m; 1 for a '
              'prismatic joint), from sim/tools/tcp_lever_arms.py; bounds the end-effector '
              'speed at reduced speed when no kinematics_model is given.'),
    ParamSpec('kinematics_model', '',
              'MJCF (or URDF) file of the robot, a path or package://<package>/<path>: at '
              'reduced speed the end effector\'s speed is capped from its Jacobian at the '
              'current configuration (exact) instead of the summed tcp_lever_arms (a bound '
              'for every configuration, often far below the limit). Empty: lever arms.',
              read_only=True),
    ParamSpec('tcp_site', 'ee_site', 'Site of the end effector in kinematics_model.',
              read_only=True),
    ParamSpec('decision_publishers', ['*'],
              'Nodes that may publish mitigation_decision: node names, /namespace/names or '
              'fnmatch patterns. Another publisher, or two under one name, is an impostor: the '
              "executor holds until it is gone. ['*'] allows any node and watches nothing; the "
              'launch files name the mitigator.', read_only=True),
    ParamSpec('hazard_publishers', ['*'],
              'Nodes that may publish hazards, whose person distances govern the speed (speed '
              'and separation monitoring); another one is an impostor: the executor holds and '
              "takes no distance from it. ['*'] watches nothing; the launch files name the "
              'detector.', read_only=True),
    ParamSpec('joint_command_publishers', ['*'],
              'Nodes that may publish joint_command (this node); another one is an impostor '
              "and the executor holds. ['*'] watches nothing.", read_only=True),
    ParamSpec('operator_servers', ['*'],
              'Nodes that may serve operator_request; another server, or more than one, is an '
              'impostor: the executor holds, asks nothing and takes no answer until it is '
              "gone. ['*'] watches nothing; the launch files name auto_operator and "
              'hrrt_operator.', read_only=True),
    ParamSpec('ssm_enabled', True,
              'Speed and separation monitoring (task_executor/separation.py) from the person '
              'distance on hazards: the speed that keeps the person beyond the protective '
              'separation distance, a protective stop where standing still cannot. Without a '
              'measured distance (depth off, no person) the executor runs as without it.',
              read_only=True),
) + tuple(replace(p, name=SEPARATION_PREFIX + p.name, read_only=True)
          for p in SEPARATION_PARAMETERS if p.name not in SEPARATION_OWN)
