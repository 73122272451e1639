"""Record and play rosbag2 (MCAP, metadata version 9) bags with rosbags, from rclpy.

Recording subscribes with `raw=True`, so the CDR bytes go into the bag untouched, with the
receive time. Each subscription copies its publishers' reliability and durability, so
best-effort camera streams and latched state topics are both recorded. Messages are zstd
compressed per message (rosbag2's `message` mode), which `ros2 bag info` reads.

Playing publishes the raw bytes again with the original spacing divided by `rate`, including
/clock, so nodes with use_sim_time follow the bag's sim time. Publishers use the project's
named QoS profiles by message type (images: sensor data; our safety messages: latched).
"""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import yaml
from rosbags.rosbag2 import CompressionFormat, CompressionMode, Reader, StoragePlugin, Writer

from safety_tools.typestore import project_typestore


class BagError(ValueError):
    """A bag cannot be written or read; the message says why."""


@dataclass(frozen=True)
class TopicInfo:
    """One topic of a bag."""

    name: str
    msgtype: str
    count: int


@dataclass(frozen=True)
class BagInfo:
    """What `hrrt bag info` prints."""

    path: Path
    storage: str
    version: int
    compression: str
    duration: float
    topics: tuple[TopicInfo, ...]


def read_info(path: str | Path) -> BagInfo:
    """Return the topics, counts and duration of a bag; BagError if it is unreadable."""
    path = Path(path)
    try:
        with Reader(path) as reader:
            counts = {c.topic: 0 for c in reader.connections}
            for connection, _, _ in reader.messages():
                counts[connection.topic] += 1
            topics = tuple(TopicInfo(c.topic, c.msgtype, counts[c.topic])
                           for c in sorted(reader.connections, key=lambda c: c.topic))
            duration = reader.duration / 1e9
        meta = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
        return BagInfo(path, meta['storage_identifier'], int(meta['version']),
                       meta.get('compression_format', '') or 'none', duration, topics)
    except BagError:
        raise
    except Exception as e:  # rosbags raises several types for damaged bags
        raise BagError(f'{path}: cannot read the bag ({type(e).__name__}: {e})') from e


def read_messages(path: str | Path, topics: Sequence[str] | None = None):
    """Yield (topic, msgtype, timestamp ns, deserialised message) from a bag, in time order."""
    store = project_typestore()
    try:
        with Reader(path) as reader:
            connections = [c for c in reader.connections if topics is None or c.topic in topics]
            for connection, t, raw in reader.messages(connections=connections):
                yield connection.topic, connection.msgtype, t, \
                    store.deserialize_cdr(raw, connection.msgtype)
    except Exception as e:  # noqa: BLE001
        raise BagError(f'{path}: cannot read the bag ({type(e).__name__}: {e})') from e


def _qos_for_type(msgtype: str):
    from safety_common import qos

    if msgtype == 'sensor_msgs/msg/Image':
        return qos.SENSOR_DATA
    if msgtype == 'rosgraph_msgs/msg/Clock':
        return qos.CLOCK
    if msgtype.startswith('safety_interfaces/msg/'):
        return qos.LATCHED
    return qos.EVENT_STREAM


def _qos_matching_publishers(node, topic: str):
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    infos = node.get_publishers_info_by_topic(topic)
    best_effort = any(i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in infos)
    latched = bool(infos) and all(
        i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
    return QoSProfile(
        depth=10,
        reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


def record(node, out: str | Path, topics: Sequence[str], duration: float | None = None,
           discovery_timeout: float = 10.0, should_stop: Callable[[], bool] = lambda: False,
           progress=sys.stderr) -> dict[str, int]:
    """Record `topics` into a new bag at `out` until `duration` wall seconds or `should_stop`.

    Returns the number of messages written per topic.
    """
    import rclpy
    from rosidl_runtime_py.utilities import get_message

    out = Path(out)
    if out.exists():
        raise BagError(f'{out} already exists; choose a new folder')
    names = [t if t.startswith('/') else '/' + t for t in topics]
    deadline = time.monotonic() + discovery_timeout
    found: dict[str, str] = {}
    while time.monotonic() < deadline and len(found) < len(names):
        rclpy.spin_once(node, timeout_sec=0.1)
        types = dict(node.get_topic_names_and_types())
        found = {n: types[n][0] for n in names if n in types and node.count_publishers(n)}
    missing = [n for n in names if n not in found]
    if missing:
        raise BagError(f'no publisher for {", ".join(missing)} within {discovery_timeout:.0f} s')
    store = project_typestore()
    writer = Writer(out, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.set_compression(CompressionMode.MESSAGE, CompressionFormat.ZSTD)
    counts = {n: 0 for n in names}
    with writer:
        for name in names:
            connection = writer.add_connection(name, found[name], typestore=store)

            def on_message(raw, connection=connection, name=name):
                writer.write(connection, time.time_ns(), raw)
                counts[name] += 1

            node.create_subscription(get_message(found[name]), name, on_message,
                                     _qos_matching_publishers(node, name), raw=True)
        started = last_print = time.monotonic()
        while not should_stop() and (duration is None or time.monotonic() - started < duration):
            rclpy.spin_once(node, timeout_sec=0.05)
            if progress and time.monotonic() - last_print >= 1.0:
                last_print = time.monotonic()
                print(f'\rrecording {time.monotonic() - started:5.1f} s: ' + ', '.join(
                    f'{n} {c}' for n, c in counts.items()), end='', file=progress, flush=True)
    if progress:
        print(file=progress)
    return counts


def play(node, path: str | Path, rate: float = 1.0, topics: Sequence[str] | None = None,
         progress=sys.stderr, should_stop: Callable[[], bool] = lambda: False) -> int:
    """Publish a bag's messages with their original spacing divided by `rate`; return count."""
    import rclpy
    from rosidl_runtime_py.utilities import get_message

    if not rate > 0:
        raise BagError(f'rate must be positive, got {rate}')
    info = read_info(path)
    publishers = {}
    for topic in info.topics:
        if topics is None or topic.name in topics:
            publishers[topic.name] = node.create_publisher(
                get_message(topic.msgtype), topic.name, _qos_for_type(topic.msgtype))
    # give subscribers a moment to match before the first message
    deadline = time.monotonic() + 2.0
    while time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
    sent, first, started = 0, None, time.monotonic()
    try:
        with Reader(path) as reader:
            connections = [c for c in reader.connections if c.topic in publishers]
            for connection, t, raw in reader.messages(connections=connections):
                first = t if first is None else first
                wait = (t - first) / 1e9 / rate - (time.monotonic() - started)
                while wait > 0 and not should_stop():
                    time.sleep(min(wait, 0.05))
                    wait = (t - first) / 1e9 / rate - (time.monotonic() - started)
                if should_stop():
                    break
                publishers[connection.topic].publish(bytes(raw))
                sent += 1
                if progress and sent % 200 == 0:
                    print(f'\rplayed {sent} messages, {(t - first) / 1e9:5.1f} s of the bag',
                          end='', file=progress, flush=True)
    except Exception as e:  # noqa: BLE001 - a damaged bag: stop, say where
        raise BagError(f'{path}: playback stopped after {sent} messages '
                       f'({type(e).__name__}: {e})') from e
    if progress:
        print(f'\rplayed {sent} messages of {info.path}', file=progress)
    return sent
