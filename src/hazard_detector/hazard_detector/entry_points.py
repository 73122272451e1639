"""Console scripts: each installs the shutdown signal handlers before its node's imports."""
from safety_common.run import entry_point

hazard_detector = entry_point('hazard_detector.hazard_detector_node:main')
