"""Ctrl-C in the demo's terminal at any moment: every process exits 0 and nothing prints a traceback.

`ros2 launch safety_bringup lunar_habitat_demo.launch.py` runs in a session of its own, and
SIGINT goes to the whole process group, as a terminal's Ctrl-C does: each node gets it from the
terminal and again from launch. It comes at a seeded random moment of three phases:

  * start-up: the nodes still importing, initialising rclpy or building themselves, from the
    moment every node's console script has installed its handlers (a signal while the
    interpreter itself starts, before any line of the project runs, meets Python's defaults:
    nothing in the process can change that);
  * mid-task: the arm moving, the astronaut walking in, reports and decisions flowing;
  * a service call pending: the sample falls, the executor asks the operator service, and the
    operator (a server in this test that never answers) leaves the call open.

The launch must return 0, no process may exit otherwise than cleanly, and no output may hold a
traceback.
"""
import os
import random
import signal
import subprocess
import threading
import time

import sys
from pathlib import Path

import pytest
import rclpy
from rclpy.executors import MultiThreadedExecutor

from safety_common.testing import catches_signal
from safety_interfaces.srv import OperatorRequest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

pytestmark = pytest.mark.graph

SEED = 4817  # the signal moments (chosen once, printed on failure)
DOMAIN = 78
# s after every node installed its signal handlers (start-up) or after the launch (mid-task)
PHASES = {'start-up': (0.0, 1.0), 'mid-task': (9.0, 14.0)}
PROCESSES = 7  # the demo's: sim, detector, mitigator, executor, reporter, auto operator, console
WAITING = 'waiting for the operator'  # the console's report once the question is asked
BAD_OUTPUT = ('Traceback', 'process has died', 'exited 1', 'exited with')


def _launch(*arguments: str) -> subprocess.Popen:
    env = dict(os.environ, ROS_DOMAIN_ID=str(DOMAIN), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               PYTHONUNBUFFERED='1')
    return subprocess.Popen(['ros2', 'launch', 'safety_bringup', 'lunar_habitat_demo.launch.py',
                             *arguments], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)


class _Output:
    """The launch's output, read in a thread so the test can wait for a line."""

    def __init__(self, proc: subprocess.Popen) -> None:
        self.lines: list[str] = []
        self._thread = threading.Thread(target=self._read, args=(proc,), daemon=True)
        self._thread.start()

    def _read(self, proc) -> None:
        for line in proc.stdout:
            self.lines.append(line)

    def wait_for(self, text: str, timeout: float) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if any(text in line for line in self.lines):
                return True
            time.sleep(0.1)
        return False

    def text(self) -> str:
        self._thread.join(timeout=5)
        return ''.join(self.lines)


def _wait_for_handlers(proc: subprocess.Popen, timeout: float) -> bool:
    """Wait until each of the demo's node processes has its shutdown handlers installed."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        nodes = gp.descendants(proc.pid)
        if len(nodes) >= PROCESSES and all(catches_signal(pid) for pid in nodes):
            return True
        time.sleep(0.01)
    return False


def _kill_leftovers(proc: subprocess.Popen) -> None:
    """Make sure nothing of this launch runs on into the next case (same domain)."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _interrupt_and_check(proc: subprocess.Popen, output: _Output, what: str) -> None:
    os.killpg(proc.pid, signal.SIGINT)
    try:
        code = proc.wait(timeout=40)
    except subprocess.TimeoutExpired:
        _kill_leftovers(proc)
        proc.wait()
        pytest.fail(f'{what}: the demo still ran 40 s after SIGINT\n{output.text()[-4000:]}')
    _kill_leftovers(proc)
    text = output.text()
    bad = [line for line in text.splitlines() if any(b in line for b in BAD_OUTPUT)]
    assert code == 0 and not bad, (f'{what} (seed {SEED}): launch exit {code}; '
                                   f'{bad[:5]}\n{text[-4000:]}')


@pytest.mark.parametrize('phase', PHASES)
def test_ctrl_c_ends_the_demo_cleanly(phase):
    delay = random.Random(f'{SEED}-{phase}').uniform(*PHASES[phase])
    proc = _launch()
    output = _Output(proc)
    try:
        if phase == 'start-up':  # the nodes' start-up, not the interpreter's own
            assert _wait_for_handlers(proc, 60), output.text()[-4000:]
        time.sleep(delay)
        assert proc.poll() is None, f'the demo ended before {delay:.1f} s:\n{output.text()}'
        _interrupt_and_check(proc, output, f'SIGINT {delay:.2f} s into the demo ({phase})')
    finally:
        _kill_leftovers(proc)


def test_ctrl_c_while_the_operator_call_is_pending():
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=DOMAIN)
    # an allowed operator server (launch_parts.TRUSTED), as the operator console would be
    node = rclpy.create_node('hrrt_operator', context=context)
    asked, released = threading.Event(), threading.Event()

    def never_answer(request, response):
        asked.set()
        released.wait(60)  # the executor's call stays open until the test ends
        return response

    node.create_service(OperatorRequest, 'operator_request', never_answer)
    executor = MultiThreadedExecutor(num_threads=2, context=context)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        proc = _launch('scenario:=help_sample_falls', 'operator:=none')
        output = _Output(proc)
        try:
            assert asked.wait(60) and output.wait_for(WAITING, 10), (
                f'the executor never asked the operator:\n{output.text()[-4000:]}')
            time.sleep(random.Random(f'{SEED}-pending').uniform(0.2, 2.0))
            _interrupt_and_check(proc, output, 'SIGINT with the operator call pending')
        finally:
            _kill_leftovers(proc)
    finally:
        released.set()
        executor.shutdown()
        spinner.join(timeout=5)
        node.destroy_node()
        rclpy.try_shutdown(context=context)
