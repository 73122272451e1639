"""Helpers of the fault-injection graph tests (not a test file): listen, find, kill, measure.

The graph runs as child processes of the test (launch_testing runs the launch service in the
test's own process), so a node is found among this process's descendants by its executable,
never by a name pattern across the machine, where other graphs may run.
"""
from __future__ import annotations

import math
import os
import signal
import time
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from rcl_interfaces.srv import SetParameters
from rclpy.parameter import Parameter
from std_srvs.srv import Trigger

from safety_common import qos
from safety_interfaces.msg import HazardArray, MitigationDecision, SafetyReport, TaskStatus

EXECUTABLES = {'hazard_detector': 'lib/hazard_detector/hazard_detector',
               'risk_mitigator': 'lib/risk_mitigator/risk_mitigator',
               'task_executor': 'lib/task_executor/task_executor',
               'safety_reporter': 'lib/safety_reporter/safety_reporter',
               'sim_node': 'lib/safety_sim/sim_node',
               'relay': 'lib/safety_tools/relay_node'}
STILL_SPEED = 0.01  # m/s
SPEED_WINDOW = 0.04  # s of sim time between the two poses of a speed sample


def sec(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def _ppid(pid: int) -> int:
    with open(f'/proc/{pid}/stat') as f:
        return int(f.read().rsplit(')', 1)[1].split()[1])


def descendants(root: int | None = None) -> list[int]:
    """Return the pids of the processes below `root` (default: this one)."""
    root = os.getpid() if root is None else root
    parents = {}
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                parents[int(entry.name)] = _ppid(int(entry.name))
            except (OSError, ValueError, IndexError):
                continue
    out, frontier = [], [root]
    while frontier:
        parent = frontier.pop()
        children = [p for p, pp in parents.items() if pp == parent]
        out += children
        frontier += children
    return out


def node_pids(node: str, name: str | None = None) -> list[int]:
    """Return the pids of our own processes running `node`'s executable (and `__node:=name`)."""
    found = []
    for pid in descendants():
        try:
            args = Path(f'/proc/{pid}/cmdline').read_bytes().split(b'\0')
        except OSError:
            continue
        text = [a.decode(errors='replace') for a in args]
        if any(a.endswith(EXECUTABLES[node]) for a in text[:2]) and (
                name is None or f'__node:={name}' in text):
            found.append(pid)
    return found


def kill(node: str) -> int:
    """SIGKILL our one process running `node` (a crash: no clean-up); return its pid."""
    pids = node_pids(node)
    if len(pids) != 1:
        raise RuntimeError(f'expected one {node} process of this test, found {pids}')
    os.kill(pids[0], signal.SIGKILL)
    return pids[0]


def rss_kib(pid: int) -> int | None:
    """Return the resident set size (VmRSS, KiB) of `pid`, None if it is gone."""
    try:
        for line in Path(f'/proc/{pid}/status').read_text().splitlines():
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def speeds(poses, t0=-math.inf, t1=math.inf):
    """Return [(t, speed m/s)] of the end effector from poses stamped in [t0, t1] (sim time)."""
    samples = sorted((sec(p.header.stamp), p.pose.position) for p in poses
                     if t0 <= sec(p.header.stamp) <= t1)
    out, j = [], 0
    for i, (t, p) in enumerate(samples):
        while j < i and t - samples[j + 1][0] >= SPEED_WINDOW:
            j += 1
        if j < i and t - samples[j][0] >= SPEED_WINDOW - 1e-6:
            q = samples[j][1]
            out.append((t, math.dist((p.x, p.y, p.z), (q.x, q.y, q.z)) / (t - samples[j][0])))
    return out


ALLOWED_EXITS = (0, -2, -15)  # clean, SIGINT, SIGTERM: how launch ends a graph


def assert_clean_exits(proc_info, proc_output, allowed=ALLOWED_EXITS, lines=30) -> None:
    """Like launch_testing's assertExitCodes, but a failure shows what the process printed last.

    CI keeps only the end of a run's output; a node's traceback at shutdown is long gone by
    then, so the failure message carries it.
    """
    failed = []
    for info in proc_info:
        if info.returncode in allowed:
            continue
        try:
            events = proc_output[info.action]
        except KeyError:
            events = []
        text = b''.join(e.text for e in events).decode(errors='replace').splitlines()
        failed.append(f'{info.process_name} exited with code {info.returncode}; its last '
                      f'output:\n' + '\n'.join(text[-lines:]))
    assert not failed, '\n\n'.join(failed)


class GraphListener:
    """Listen to the graph like an operator's tool, with deep histories; spin on demand."""

    def __init__(self, name='fault_test_listener', decisions=True, hazards=False):
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.poses, self.status, self.reports, self.decisions = [], [], [], []
        self.hazards, self.truth, self.diagnostics = [], [], []
        sub = self.node.create_subscription
        sub(PoseStamped, 'sim/end_effector_pose', self.poses.append, qos.SENSOR_DATA)
        sub(TaskStatus, 'task_status', self.status.append, qos.EVALUATOR)
        sub(SafetyReport, 'safety_report', self.reports.append, qos.EVALUATOR)
        sub(HazardArray, 'sim/ground_truth_hazards', self.truth.append, qos.EVENT_STREAM)
        sub(DiagnosticArray, '/diagnostics', self._on_diagnostics, qos.EVENT_STREAM)
        if decisions:
            sub(MitigationDecision, 'mitigation_decision', self.decisions.append, qos.EVALUATOR)
        if hazards:
            sub(HazardArray, 'hazards', self.hazards.append, qos.EVALUATOR)
        self._restart = self.node.create_client(Trigger, 'task_executor/restart')

    def _on_diagnostics(self, msg):
        self.diagnostics += [(time.monotonic(), s) for s in msg.status]

    def close(self):
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)

    def spin_until(self, condition, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if condition():
                return True
            self.executor.spin_once(timeout_sec=0.02)
        return bool(condition())

    def spin_for(self, seconds: float) -> None:
        self.spin_until(lambda: False, seconds)

    # what the graph is doing now

    @property
    def state(self) -> str | None:
        return self.status[-1].state_name if self.status else None

    def sim_now(self) -> float:
        return sec(self.poses[-1].header.stamp) if self.poses else 0.0

    def speed_now(self) -> float:
        recent = speeds(self.poses[-20:])
        return recent[-1][1] if recent else 0.0

    def restart_task(self, timeout: float = 10.0) -> bool:
        """Call task_executor/restart (after the task ended); return whether it restarted."""
        if not self._restart.wait_for_service(timeout_sec=timeout):
            return False
        future = self._restart.call_async(Trigger.Request())
        self.spin_until(future.done, timeout)
        return future.done() and future.result().success

    def set_parameters(self, node: str, timeout: float = 10.0, **values) -> bool:
        """Set parameters of `node` through its parameter service; return whether all took."""
        client = self.node.create_client(SetParameters, f'{node}/set_parameters')
        try:
            if not client.wait_for_service(timeout_sec=timeout):
                return False
            future = client.call_async(SetParameters.Request(
                parameters=[Parameter(k, value=v).to_parameter_msg() for k, v in values.items()]))
            self.spin_until(future.done, timeout)
            return future.done() and all(r.successful for r in future.result().results)
        finally:
            self.node.destroy_client(client)

    def watchdog_entries(self, since_wall: float = -math.inf):
        return [s for t, s in self.diagnostics
                if t >= since_wall and s.name == 'task_executor: input watchdog']
