"""Let plain pytest import every package's ROS-free core straight from the source tree.

The generated message package (safety_interfaces) and rclpy come from the colcon overlay:
run the tests through `make test`, or after `source scripts/env.sh`.
"""
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
for package_dir in sorted((ROOT / 'src').iterdir()) + [ROOT / 'sim']:
    if (package_dir / 'package.xml').exists() and str(package_dir) not in sys.path:
        sys.path.insert(0, str(package_dir))

os.environ.setdefault('MUJOCO_GL', 'egl')
