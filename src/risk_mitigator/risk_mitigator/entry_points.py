"""Console scripts: each installs the shutdown signal handlers before its node's imports."""
from safety_common.run import entry_point

risk_mitigator = entry_point('risk_mitigator.risk_mitigator_node:main')
