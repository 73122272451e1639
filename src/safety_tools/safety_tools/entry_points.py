"""Console scripts: each installs the shutdown signal handlers before its node's imports."""
from safety_common.run import entry_point

relay_node = entry_point('safety_tools.relay_node:main')
