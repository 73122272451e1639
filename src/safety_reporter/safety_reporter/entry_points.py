"""Console scripts: each installs the shutdown signal handlers before its node's imports."""
from safety_common.run import entry_point

safety_reporter = entry_point('safety_reporter.safety_reporter_node:main')
report_console = entry_point('safety_reporter.report_console_node:main')
auto_operator = entry_point('safety_reporter.auto_operator_node:main')
