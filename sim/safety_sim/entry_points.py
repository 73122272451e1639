"""Console scripts: each installs the shutdown signal handlers before its node's imports."""
from safety_common.run import entry_point

sim_node = entry_point('safety_sim.sim_node:main')
