"""Let plain pytest import every package's ROS-free core straight from the source tree.

The generated message package (safety_interfaces) and rclpy come from the colcon overlay:
run the tests through `make test`, or after `source scripts/env.sh`.

A skipped test is a check that did not run, so skips are listed (`make test` passes -rs) and
only the documented ones below are accepted: any other skip fails the run.
"""
import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
for package_dir in sorted((ROOT / 'src').iterdir()) + [ROOT / 'sim']:
    if (package_dir / 'package.xml').exists() and str(package_dir) not in sys.path:
        sys.path.insert(0, str(package_dir))

os.environ.setdefault('MUJOCO_GL', 'egl')

# (reason pattern, where the skip is expected): the skips a supported set-up may show
EXPECTED_SKIPS = (
    (r"this underlay's Fast DDS has DDS Security", 'a system ROS 2 whose Fast DDS has security'),
    (r'openssl is needed to make the test keystore', 'a machine without openssl'),
    (r'per-thread niceness is Linux behaviour', 'a machine other than Linux'),
    (r'not a git checkout', 'a source tree without its .git'),
)
_unexpected_skips: list[tuple[str, str]] = []


def pytest_runtest_logreport(report):
    if report.skipped and isinstance(report.longrepr, tuple):
        reason = str(report.longrepr[2]).removeprefix('Skipped: ')
        if not any(re.search(pattern, reason) for pattern, _ in EXPECTED_SKIPS):
            _unexpected_skips.append((report.nodeid, reason))


def pytest_terminal_summary(terminalreporter):
    if _unexpected_skips:
        terminalreporter.section('unexpected skips (conftest.py EXPECTED_SKIPS)', red=True)
        for nodeid, reason in _unexpected_skips:
            terminalreporter.line(f'{nodeid}: {reason}')


def pytest_sessionfinish(session):
    if _unexpected_skips and session.exitstatus == 0:
        session.exitstatus = 1
