"""Node test of the relay: real rclpy and DDS, messages in, delayed, dropped or flooded out."""
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.parameter import Parameter

from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import HazardArray
from safety_tools.relay_node import RelayNode

EVENTS = qos.EVENT_STREAM  # every message counts here, so not the depth-1 latched profile


def relay_graph(harness, **params):
    overrides = [Parameter('qos', value='event_stream'), Parameter('stats_period', value=0.2)]
    overrides += [Parameter(k, value=v) for k, v in params.items()]
    harness.add(RelayNode(context=harness.context, parameter_overrides=overrides,
                          cli_args=['--ros-args', '-r', 'in:=raw', '-r', 'out:=relayed']))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    got, stats = [], []
    probe.create_subscription(HazardArray, 'relayed', lambda m: got.append(
        (m.header.frame_id, time.monotonic())), EVENTS)
    probe.create_subscription(DiagnosticArray, '/diagnostics', lambda m: stats.extend(
        {v.key: v.value for v in s.values} for s in m.status if s.name == 'relay: relay'), EVENTS)
    pub = probe.create_publisher(HazardArray, 'raw', EVENTS)
    assert harness.spin_until(lambda: pub.get_subscription_count() > 0
                              and probe.count_publishers('relayed') > 0)
    return probe, pub, got, stats


def test_delays_drops_by_seed_and_keeps_the_messages_intact():
    with RosHarness() as harness:
        _, pub, got, stats = relay_graph(harness, delay_min=0.1, delay_max=0.1, loss=0.5, seed=5)
        sent = {}
        for i in range(40):
            msg = HazardArray(status_message='payload')
            msg.header.frame_id = f'm{i}'
            pub.publish(msg)
            sent[f'm{i}'] = time.monotonic()
            harness.spin_until(lambda: False, timeout=0.01)
        harness.spin_until(lambda: stats and stats[-1]['received'] == '40', timeout=3.0)
        harness.spin_until(lambda: False, timeout=0.3)
        names = [n for n, _ in got]
        assert 10 < len(names) < 30  # about half of 40 dropped
        assert names == sorted(names, key=lambda n: int(n[1:]))
        assert all(t - sent[n] >= 0.1 - 0.005 for n, t in got)
        assert stats[-1]['dropped'] == str(40 - len(names))


def test_flood_repeats_the_latest_message_at_the_rate():
    with RosHarness() as harness:
        _, pub, got, stats = relay_graph(harness, flood_rate=500.0)
        msg = HazardArray()
        msg.header.frame_id = 'latest'
        pub.publish(msg)
        harness.spin_until(lambda: bool(got), timeout=2.0)
        start, count = time.monotonic(), len(got)
        harness.spin_until(lambda: False, timeout=1.0)
        rate = (len(got) - count) / (time.monotonic() - start)
        assert {n for n, _ in got} == {'latest'}
        assert rate > 250.0, f'{rate:.0f} messages/s'  # the test's own spinning limits it


def test_on_sim_time_the_delay_starts_with_the_first_clock():
    from builtin_interfaces.msg import Time
    from rosgraph_msgs.msg import Clock

    with RosHarness() as harness:
        probe, pub, got, _ = relay_graph(harness, use_sim_time=True, delay_min=0.5,
                                         delay_max=0.5)
        clock = probe.create_publisher(Clock, '/clock', qos.CLOCK)
        assert harness.spin_until(lambda: clock.get_subscription_count() > 0)
        pub.publish(HazardArray(status_message='before the clock'))
        harness.spin_until(lambda: False, timeout=0.3)
        for t in (5.0, 5.2, 5.4):
            clock.publish(Clock(clock=Time(sec=int(t), nanosec=int(t % 1 * 1e9))))
            harness.spin_until(lambda: False, timeout=0.15)
        assert got == []  # not let through by the clock's jump from zero
        clock.publish(Clock(clock=Time(sec=5, nanosec=600_000_000)))
        assert harness.spin_until(lambda: bool(got), timeout=2.0)
