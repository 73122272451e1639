"""The rclpy adapter of publisher_watch on a real (private) graph: topics and a service."""
import rclpy
import pytest
from std_msgs.msg import String
from std_srvs.srv import Trigger

from safety_common import qos
from safety_common.publisher_watch import SERVER, ChannelWatch, RosPublisherWatch
from safety_common.testing import RosHarness


@pytest.fixture
def harness():
    with RosHarness() as h:
        yield h


def _watcher(harness, changes):
    node = harness.add(rclpy.create_node('watcher', context=harness.context))
    watch = RosPublisherWatch(node, [ChannelWatch('decisions', ('mitigator',)),
                                     ChannelWatch('ask', ('operator',), SERVER)],
                              lambda: changes.append(watch.problem()), period=0.05)
    return node, watch


def test_an_unexpected_publisher_is_named_and_forgotten_when_it_leaves(harness):
    changes, got = [], []
    node, watch = _watcher(harness, changes)
    node.create_subscription(String, 'decisions',
                             watch.callback('decisions', lambda m, s: got.append((m.data, s))),
                             qos.LATCHED)
    mitigator = harness.add(rclpy.create_node('mitigator', context=harness.context))
    real = mitigator.create_publisher(String, 'decisions', qos.LATCHED)
    assert harness.spin_until(lambda: real.get_subscription_count() > 0)
    for i in range(3):  # one at a time: the latched queue is one deep
        real.publish(String(data=f'real {i}'))
        assert harness.spin_until(lambda: len(got) == i + 1)
    assert [s for _, s in got] == [False] * 3 and watch.problem() == ''

    rogue = harness.add(rclpy.create_node('rogue', context=harness.context))
    forged = rogue.create_publisher(String, 'decisions', qos.LATCHED)
    assert harness.spin_until(lambda: '/rogue' in watch.problem('decisions'))
    assert 'not an allowed publisher of decisions' in changes[-1]
    forged.publish(String(data='forged'))
    assert harness.spin_until(lambda: any(d == 'forged' for d, _ in got))
    assert got[-1] == ('forged', True)

    harness.nodes.remove(rogue)
    harness.executor.remove_node(rogue)
    rogue.destroy_node()
    assert harness.spin_until(lambda: watch.problem() == '')
    assert changes[-1] == ''


def test_a_copied_name_interleaving_is_caught_by_the_sequence(harness):
    changes, got = [], []
    node, watch = _watcher(harness, changes)
    node.create_subscription(String, 'decisions',
                             watch.callback('decisions', lambda m, s: got.append((m.data, s))),
                             qos.LATCHED)
    real = harness.add(rclpy.create_node('mitigator', context=harness.context))
    copy = harness.add(rclpy.create_node('mitigator', context=harness.context))
    a = real.create_publisher(String, 'decisions', qos.LATCHED)
    b = copy.create_publisher(String, 'decisions', qos.LATCHED)
    assert harness.spin_until(lambda: a.get_subscription_count() and b.get_subscription_count())
    harness.spin_until(lambda: False, timeout=0.3)  # both in the watcher's graph
    assert watch.problem() == ''  # a second of a name may be a restarted node's ghost ...
    for i in range(4):
        a.publish(String(data=f'a {i}'))
        harness.spin_until(lambda: len(got) == 2 * i + 1)
        b.publish(String(data=f'b {i}'))
        harness.spin_until(lambda: len(got) == 2 * i + 2)
    # ... until both speak
    assert 'goes back' in watch.problem() and 'call themselves /mitigator' in watch.problem()
    assert all(s for _, s in got[3:])  # the copy's first step back may pass for a restart


def test_a_second_server_is_an_impostor(harness):
    changes = []
    node, watch = _watcher(harness, changes)
    operator = harness.add(rclpy.create_node('operator', context=harness.context))
    operator.create_service(Trigger, 'ask', lambda req, res: res)
    assert not harness.spin_until(lambda: bool(watch.problem()), timeout=1.0)
    second = harness.add(rclpy.create_node('operator', context=harness.context))
    second.create_service(Trigger, 'ask', lambda req, res: res)
    assert harness.spin_until(lambda: '2 servers of ask' in watch.problem('ask'))
    assert watch.problem('decisions') == ''
