"""A node started like the graph's ends with exit code 0 and no traceback on SIGINT and SIGTERM.

The probe is started the way the packages' console scripts start a node: `entry_point` installs
the signal handlers, then imports the node's module, whose `main` calls `run_node`.

The node under test publishes JointState messages to itself at about 1 kHz, so that signals
arrive while rclpy takes and converts messages (`take_message`): where a KeyboardInterrupt
used to surface as pybind11's `RuntimeError: Unable to convert call argument '0' to Python
object` and exit code 1. The signals come at seeded random moments, from the
moment the console script has installed its handlers (the node module's imports, `rclpy.init`
and the node's constructor follow) to well into the spin. A signal before the interpreter
reaches the console script's first line (its own start, 50-300 ms here) meets Python's
defaults; nothing in the process can change that.
"""
import os
import random
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from safety_common.testing import catches_signal

pytestmark = pytest.mark.graph

NODE = textwrap.dedent('''
    from rclpy.node import Node
    from sensor_msgs.msg import JointState
    from safety_common.run import run_node

    class Chatter(Node):
        def __init__(self):
            super().__init__('run_node_signal_probe')
            self.sub = self.create_subscription(JointState, 'probe_joints', self.on_msg, 10)
            self.pub = self.create_publisher(JointState, 'probe_joints', 10)
            self.msg = JointState(name=[f'j{i}' for i in range(50)], position=[0.1] * 50)
            self.timer = self.create_timer(0.001, lambda: self.pub.publish(self.msg))
            self.received = 0
            print('spinning', flush=True)

        def on_msg(self, msg):
            self.received += 1

    def main():
        run_node(Chatter)
        print('exited cleanly', flush=True)
''')

SEED = 1921  # the signal moments; printed on failure
RUNS_PER_SIGNAL = 6


SOURCE = Path(__file__).resolve().parents[1]  # this tree's safety_common, not the overlay's
CONSOLE_SCRIPT = "from safety_common.run import entry_point; entry_point('signal_probe:main')()"


def _environment(domain: int, probe_dir: Path) -> dict:
    env = dict(os.environ)
    env.update(ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               PYTHONPATH=os.pathsep.join([str(SOURCE), str(probe_dir),
                                           env.get('PYTHONPATH', '')]))
    return env


def _wait_for_handlers(pid: int, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if catches_signal(pid):
            return True
        if not Path(f'/proc/{pid}').exists():
            return False
        time.sleep(0.002)
    return False


@pytest.mark.parametrize('signum', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_signal_at_any_moment_ends_the_node_cleanly(signum, tmp_path):
    (tmp_path / 'signal_probe.py').write_text(NODE)
    env = _environment(60 + int(signum) % 20, tmp_path)
    rng = random.Random(SEED + int(signum))
    # start-up (the interpreter, rclpy.init, the constructor take ~0.3-1 s here) and spinning
    delays = [rng.uniform(0.0, 0.6) for _ in range(RUNS_PER_SIGNAL // 2)]
    delays += [rng.uniform(1.5, 3.0) for _ in range(RUNS_PER_SIGNAL - len(delays))]
    failures = []
    for delay in delays:
        proc = subprocess.Popen([sys.executable, '-c', CONSOLE_SCRIPT], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if not _wait_for_handlers(proc.pid, timeout=20):
            proc.kill()
            failures.append(f'no shutdown handler installed within 20 s\n{proc.communicate()[0]}')
            continue
        time.sleep(delay)
        proc.send_signal(signum)
        try:
            out, _ = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
            failures.append(f'{delay:.3f} s: still running 20 s after {signum.name}\n{out}')
            continue
        if proc.returncode != 0 or 'Traceback' in out or 'exited cleanly' not in out:
            failures.append(f'{delay:.3f} s: exit {proc.returncode}\n{out[-2000:]}')
    assert not failures, (f'{signum.name} (seed {SEED}): {len(failures)} of {len(delays)} '
                          'runs did not end cleanly:\n' + '\n---\n'.join(failures))


FINISHING_NODE = textwrap.dedent('''
    import sys
    from rclpy.node import Node
    from safety_common.run import run_node

    class Finisher(Node):
        def __init__(self):
            super().__init__('run_node_exit_probe')
            self.exit_code = None
            self.timer = self.create_timer(0.2, self.finish)

        def finish(self):
            self.exit_code = int(sys.argv[1])

    run_node(Finisher)
    print('after run_node', flush=True)
''')


@pytest.mark.parametrize('code', [0, 3])
def test_a_node_that_sets_its_exit_code_ends_the_process_with_it(code, tmp_path):
    """The report console's way to finish: the spin ends and the process exits with the code."""
    script = tmp_path / 'finisher.py'
    script.write_text(FINISHING_NODE)
    proc = subprocess.run([sys.executable, str(script), str(code)], capture_output=True,
                          text=True, timeout=60, env=_environment(59, tmp_path))
    assert proc.returncode == code, proc.stdout + proc.stderr
    assert 'Traceback' not in proc.stderr, proc.stderr
    assert ('after run_node' in proc.stdout) == (code == 0), proc.stdout
