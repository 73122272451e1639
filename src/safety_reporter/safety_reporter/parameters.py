"""The safety reporter's parameters, declared once; config/safety_reporter.yaml mirrors them."""
from safety_common.parameters import ParamSpec

NODE_NAME = 'safety_reporter'

PARAMETERS = (
    ParamSpec('environment', 'lunar_habitat',
              'Environment whose hazard labels and safety definitions the reports use.',
              read_only=True),
    ParamSpec('robot', 'imetro', 'Robot the reports are about.', read_only=True),
    ParamSpec('heartbeat_period', 1.0,
              'Seconds between repeated reports when nothing changes (node clock).',
              minimum=0.1, maximum=60.0),
    ParamSpec('stale_after', 1.0,
              'Seconds after which a missing input makes the report STALE (node clock).',
              minimum=0.1, maximum=60.0),
    ParamSpec('check_period', 0.1, 'Seconds between checks for changed or stale inputs.',
              minimum=0.01, maximum=5.0, read_only=True),
    ParamSpec('clock_timeout', 1.0,
              'Wall seconds without the clock advancing, on sim time, after which the report '
              'says the simulator stopped (the sim-time checks stop with it).',
              minimum=0.1, maximum=60.0),
    ParamSpec('run_report_dir', '',
              'Folder for the end-of-run report (Markdown and JSON timeline); empty selects '
              '$ROS_HOME/hrrt_runs (~/.ros/hrrt_runs).', read_only=True),
    ParamSpec('hazard_publishers', ['*'],
              'Nodes that may publish hazards: node names, /namespace/names or fnmatch '
              'patterns. Another publisher, or two under one name, is an impostor: the report '
              "is ERROR and names it. ['*'] allows any node and watches nothing; the launch "
              'files name the graph\'s nodes, here and below.', read_only=True),
    ParamSpec('decision_publishers', ['*'],
              'Nodes that may publish mitigation_decision; decisions that come while another '
              'publishes stay out of the report and the run\'s timeline.', read_only=True),
    ParamSpec('joint_command_publishers', ['*'], 'Nodes that may publish joint_command.',
              read_only=True),
    ParamSpec('operator_servers', ['*'],
              'Nodes that may serve operator_request (one server at a time).', read_only=True),
)

CONSOLE_NODE_NAME = 'report_console'

CONSOLE_PARAMETERS = (
    ParamSpec('exit_on_task_end', True,
              'Print the summary and exit once the task has ended.', read_only=True),
    ParamSpec('linger', 1.0, 'Seconds (node clock) to keep listening after the task ended.',
              minimum=0.0, maximum=60.0, read_only=True),
    ParamSpec('timeout', 120.0, 'Wall seconds after which the console gives up (exit 1); 0: never.',
              minimum=0.0, maximum=3600.0, read_only=True),
    ParamSpec('report_timeout', 5.0,
              'Wall seconds without any safety report after which the run counts as failed.',
              minimum=0.5, maximum=600.0, read_only=True),
    ParamSpec('startup_timeout', 30.0,
              'Wall seconds the first safety report may take (the graph starting on a loaded '
              'machine: models, renderers, discovery); report_timeout applies after it.',
              minimum=0.5, maximum=600.0, read_only=True),
)

AUTO_OPERATOR_NODE_NAME = 'auto_operator'

AUTO_OPERATOR_PARAMETERS = (
    ParamSpec('policy_file', '',
              'Auto-answer policy YAML; empty selects the installed '
              'config/auto_operator_policy.yaml.', read_only=True),
)
