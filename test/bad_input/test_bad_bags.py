"""Bags with truncated or missing files through `python -m safety_tools bag`.

MCAP frames every record with its length, so a file cut short (a recorder killed, a copy
interrupted) keeps everything written before the cut readable. `bag info` fails with one
line that says where the damage is and what is intact; `salvage` reads the intact messages,
`recover` writes them into a new, complete bag; `bag play` plays them and then fails.
"""
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import rclpy
from rosbags.rosbag2 import Reader
from sensor_msgs.msg import JointState

from safety_common import qos
from safety_common.testing import RosHarness
from safety_tools.bag import BagError, read_info, recover, salvage
from safety_tools.typestore import project_typestore

BAG = Path(__file__).resolve().parents[1] / 'bags' / 'imetro_safe_stowage' / 'bag'


def damaged_copy(tmp_path, keep=None, drop_metadata=False):
    bag = tmp_path / 'bag'
    shutil.copytree(BAG, bag)
    mcap = next(bag.glob('*.mcap'))
    if keep is not None:
        mcap.write_bytes(mcap.read_bytes()[:int(mcap.stat().st_size * keep)])
    if drop_metadata:
        (bag / 'metadata.yaml').unlink()
    return bag


def bag_command(*args, timeout=60):
    return subprocess.run([sys.executable, '-m', 'safety_tools', 'bag', *args],
                          capture_output=True, text=True, timeout=timeout)


def raw_messages(bag):
    """Every message of a bag as rosbags reads it: (topic, type, time, CDR bytes)."""
    with Reader(bag) as reader:
        return [(c.topic, c.msgtype, t, bytes(raw)) for c, t, raw in reader.messages()]


@pytest.fixture(scope='module')
def original():
    return raw_messages(BAG)


@pytest.mark.parametrize('keep', [0.9, 0.5, 0.02])
def test_truncated_bag_info_is_a_clear_error_and_the_part_before_the_cut_is_intact(
        tmp_path, original, keep):
    bag = damaged_copy(tmp_path, keep)
    result = bag_command('info', str(bag))
    assert result.returncode == 2 and 'Traceback' not in result.stderr
    line, = result.stderr.strip().splitlines()
    assert line.startswith(f'error: {bag}: cannot read the bag')
    assert 'bag.mcap (' in line and 'is damaged: truncated: the chunk record at byte' in line
    state, messages = salvage(bag)
    assert f'the {state.total} messages recorded before it' in line and 'are intact' in line
    # what was recorded before the cut is exactly the start of the recording
    assert 0 < state.total < len(original)
    assert messages == original[:state.total]
    out = recover(bag, tmp_path / 'recovered')
    assert out.total == state.total
    info = read_info(tmp_path / 'recovered')  # a complete bag again: rosbags reads it
    assert sum(t.count for t in info.topics) == state.total
    assert raw_messages(tmp_path / 'recovered') == original[:state.total]


def test_bag_without_metadata_is_a_clear_error_and_fully_recoverable(tmp_path, original):
    bag = damaged_copy(tmp_path, drop_metadata=True)
    with pytest.raises(BagError) as error:
        read_info(bag)
    assert f'its .mcap data reads to the end; all {len(original)} messages' in str(error.value)
    assert recover(bag, tmp_path / 'recovered').total == len(original)
    assert sum(t.count for t in read_info(tmp_path / 'recovered').topics) == len(original)


@pytest.mark.parametrize('content, problem', [
    (b'', 'the file is empty; no message before it is intact'),
    (b'not an mcap file at all', 'no MCAP magic at the start; no message before it is intact'),
])
def test_empty_or_foreign_file_says_nothing_is_intact(tmp_path, content, problem):
    bag = damaged_copy(tmp_path)
    next(bag.glob('*.mcap')).write_bytes(content)
    with pytest.raises(BagError, match='cannot read the bag') as error:
        read_info(bag)
    assert problem in str(error.value)


def test_play_of_a_truncated_bag_plays_the_intact_part_then_fails(tmp_path):
    # a tenth: 1.2 s of the bag, 55 joint states, so that a listener matched late still gets some
    bag = damaged_copy(tmp_path, keep=0.1)
    state, intact = salvage(bag)
    expected = state.counts['/joint_states']
    last = [m for m in intact if m[0] == '/joint_states'][-1]
    with RosHarness() as harness:
        probe = harness.add(rclpy.create_node('listener', context=harness.context))
        received = []
        probe.create_subscription(JointState, '/joint_states', received.append,
                                  qos.EVENT_STREAM)
        player = subprocess.Popen([sys.executable, '-m', 'safety_tools', 'bag', 'play', str(bag)],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 60
        while player.poll() is None and time.monotonic() < deadline:
            harness.spin_until(lambda: False, timeout=0.05)
        harness.spin_until(lambda: len(received) >= expected, timeout=2.0)
        _, err = player.communicate(timeout=10)
    assert player.returncode == 2 and 'Traceback' not in err
    assert f'playing the {state.total} intact messages' in err
    assert err.strip().splitlines()[-1].startswith(
        f'error: played only the {state.total} intact messages: {bag}: cannot read the bag')
    # played up to the damage (the first few may go out before this listener is matched)
    assert 0 < len(received) <= expected
    stamp = received[-1].header.stamp
    header = project_typestore().deserialize_cdr(last[3], last[1]).header.stamp
    assert (stamp.sec, stamp.nanosec) == (header.sec, header.nanosec)
