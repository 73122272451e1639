"""Flood the hazard topic at 1 kHz for 60 s while the astronaut walks in.

A babbling publisher: a relay_node between the detector and the rest (hazard_detector ->
hazards_raw -> relay -> hazards) forwards every real assessment at once and, between them,
repeats the latest one 1000 times per wall second (`flood_rate`), so the mitigator gets about
1010 assessments a second and publishes as many decisions to the executor and the reporter.
The duration is HRRT_FLOOD_SECONDS (default 60; CI runs the 60 s). The test asserts:

  * the flood was a flood: the relay repeated at least 90 % of 1000 messages per second;
  * reports keep flowing: no gap between two safety reports longer than the heartbeat
    (1 s) plus 0.5 s of sim time, up to the end;
  * memory stays bounded: VmRSS of the mitigator, executor and reporter grows by less than
    RSS_GROWTH_BOUND from 10 s into the flood to its end (queuing the flood's 60 000
    messages would take far more);
  * no decision is lost. The decision topic is latest-state (latched, depth 1): a reader is
    owed the newest decision, not every one. So: (a) the change of assessment is acted on
    during the flood: the executor pauses for the astronaut's abort_task; (b) the latest
    decision always reflects the latest input: at every probe, a reader joining late gets
    a decision no older than the third-newest real assessment of the detector (one made
    from it, or the mitigator's newer hold when its input is late), i.e. nothing queues
    behind the flood;
  * the run recovers: once the flood stops, the executor goes on with the retreat to the safe
    pose (or has already reached it).

What the test does not assert: that the task makes progress during the flood. On this 2-core
machine the flood's 4000 callbacks a second (relay, mitigator, executor, reporter) starve the
detector, assessments arrive late, and the executor holds (safely) for most of the flood;
the test prints the executor's decision ages it measured.
"""
import os
import statistics
import sys
import time
import unittest
from pathlib import Path

import launch
import launch_testing
import launch_testing.actions
import pytest
from ament_index_python.packages import get_package_share_directory
from launch.actions import GroupAction, IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource
from launch_ros.actions import Node, SetRemap

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

from safety_common import qos  # noqa: E402
from safety_interfaces.msg import HazardArray, MitigationDecision  # noqa: E402

FLOOD_SECONDS = float(os.environ.get('HRRT_FLOOD_SECONDS', '60'))
FLOOD_RATE = 1000.0  # messages per wall second
RSS_GROWTH_BOUND = 20 * 1024  # KiB
HEARTBEAT = 1.0  # s, safety_reporter's heartbeat_period
STALE_TIMEOUT = 0.3  # s, task_executor's stale_timeout
WATCHED = ('risk_mitigator', 'task_executor', 'safety_reporter')
PROBE_PERIOD = 3.0  # wall seconds between samples


@pytest.mark.launch_test
@pytest.mark.graph
def generate_test_description():
    demo = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'lunar_habitat_demo.launch.py')
    flood = Node(package='safety_tools', executable='relay_node', name='relay_flood',
                 output='screen', ros_arguments=['--log-level', 'warn'],
                 parameters=[{'use_sim_time': True, 'qos': 'latched',
                              'topic_type': 'safety_interfaces/msg/HazardArray',
                              'flood_rate': FLOOD_RATE}],
                 remappings=[('in', 'hazards_raw'), ('out', 'hazards')])
    return launch.LaunchDescription([
        GroupAction([
            SetRemap(src='hazard_detector:hazards', dst='hazards_raw'),
            IncludeLaunchDescription(PythonLaunchDescriptionSource(demo), launch_arguments={
                'console': 'false', 'scenario': 'abort_on_astronaut', 'seed': '0',
                'hazard_publishers': '[relay_flood]'}.items()),  # the relay publishes them
            flood,
        ]),
        launch_testing.actions.ReadyToTest(),
    ])


class TestFlood(unittest.TestCase):

    def setUp(self):
        # no 1 kHz subscriptions in the test itself: decisions are probed by late joiners
        self.graph = gp.GraphListener(decisions=False)
        self.real = []
        self.graph.node.create_subscription(HazardArray, 'hazards_raw', self.real.append,
                                            qos.EVALUATOR)

    def tearDown(self):
        self.graph.close()

    def latest_decision(self):
        """Return the latched decision as a reader joining now gets it (None if none)."""
        got = []
        sub = self.graph.node.create_subscription(MitigationDecision, 'mitigation_decision',
                                                  got.append, qos.LATCHED)
        self.graph.spin_until(lambda: bool(got), 2.0)
        self.graph.node.destroy_subscription(sub)
        return got[-1] if got else None

    def relay_stats(self):
        entries = [s for _, s in self.graph.diagnostics if s.name == 'relay: relay_flood']
        return {v.key: v.value for v in entries[-1].values} if entries else {}

    def test_reports_memory_and_decisions_under_a_1khz_flood(self):
        g = self.graph
        self.assertTrue(g.spin_until(lambda: int(self.relay_stats().get('flooded', 0)) > 0,
                                     60.0), 'the flood did not start')
        start = time.monotonic()
        t_start = g.sim_now()
        pids = {n: gp.node_pids(n) for n in WATCHED}
        self.assertTrue(all(len(p) == 1 for p in pids.values()), pids)
        rss = {n: [] for n in WATCHED}  # (seconds into the flood, KiB)
        probes = []  # (decision stamp, newest real assessment stamps)
        while time.monotonic() - start < FLOOD_SECONDS:
            g.spin_for(PROBE_PERIOD)
            elapsed = time.monotonic() - start
            for name in WATCHED:
                rss[name].append((elapsed, gp.rss_kib(pids[name][0])))
            decision = self.latest_decision()
            newest = sorted(gp.sec(h.header.stamp) for h in self.real[-3:])
            probes.append((gp.sec(decision.header.stamp) if decision else None, newest))
        stats = self.relay_stats()
        t_end = g.sim_now()
        during = list(g.status)
        self.assertTrue(g.set_parameters('relay_flood', flood_rate=0.0), 'the flood did not stop')

        # the flood was a flood
        rate = int(stats['flooded']) / float(stats['flood_seconds'])
        print(f'flood: {stats["flooded"]} repeats in {float(stats["flood_seconds"]):.1f} s '
              f'({rate:.0f}/s), {stats["forwarded"]} real assessments forwarded, pending '
              f'max {stats["max_pending"]}; sim time {t_start:.1f}-{t_end:.1f} s')
        self.assertGreaterEqual(rate, 0.9 * FLOOD_RATE)

        # reports keep flowing
        stamps = sorted(gp.sec(r.header.stamp) for r in g.reports
                        if t_start <= gp.sec(r.header.stamp) <= t_end)
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertTrue(stamps and t_end - stamps[-1] <= HEARTBEAT + 0.5, 'reports stopped')
        self.assertLessEqual(max(gaps), HEARTBEAT + 0.5, f'a {max(gaps):.2f} s gap in reports')

        # memory stays bounded
        for name, samples in rss.items():
            base = next(k for t, k in samples if t >= 10.0 or t == samples[-1][0])
            growth = max(k for _, k in samples) - base
            print(f'{name}: VmRSS {base} KiB at 10 s, max {max(k for _, k in samples)} KiB '
                  f'(+{growth} KiB)')
            self.assertLess(growth, RSS_GROWTH_BOUND, f'{name} grew by {growth} KiB')

        # no decision lost: (a) the astronaut's abort was acted on during the flood ...
        entry = [gp.sec(m.header.stamp) for m in g.truth
                 if any(h.name == 'human_enters_workspace' for h in m.hazards)]
        self.assertTrue(entry and entry[0] < t_end, 'the astronaut did not enter during the flood')
        self.assertTrue(any(s.state_name == 'paused' and s.active_mitigation == 'abort_task'
                            for s in during), 'the executor did not pause for abort_task')
        # (b) ... and the latest decision always reflected the latest input
        behind = [(d, n) for d, n in probes if d is None or (n and d < n[0] - 1e-6)]
        ages = [float(v.value) for e in g.watchdog_entries(start) for v in e.values
                if v.key == 'decision_age' and v.value != 'none']
        fresh = sum(a <= STALE_TIMEOUT for a in ages) / max(1, len(ages))
        print(f'executor decision age during the flood: median {statistics.median(ages):.3f} s, '
              f'{fresh:.0%} of {len(ages)} reports within {STALE_TIMEOUT} s; probes behind '
              f'the newest input: {len(behind)} of {len(probes)}')
        self.assertEqual(behind, [], 'decisions behind the newest input')
        # the run recovers once the flood stops: the retreat goes on (or has ended)
        self.assertTrue(g.spin_until(lambda: any(
            s.state_name == 'mitigating' and gp.sec(s.header.stamp) > t_end
            or s.state_name == 'aborted' for s in g.status), 30.0),
            f'the retreat did not go on after the flood: {g.state}, {g.status[-1].reason}')


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
