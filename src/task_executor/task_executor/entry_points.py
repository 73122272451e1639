"""Console scripts: each installs the shutdown signal handlers before its node's imports."""
from safety_common.run import entry_point

task_executor = entry_point('task_executor.task_executor_node:main')
