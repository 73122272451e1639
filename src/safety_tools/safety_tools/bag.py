"""Record and play rosbag2 (MCAP, metadata version 9) bags with rosbags, from rclpy.

Recording subscribes with `raw=True`, so the CDR bytes go into the bag untouched, with the
receive time. Each subscription copies its publishers' reliability and durability, so
best-effort camera streams and latched state topics are both recorded. Messages are zstd
compressed per message (rosbag2's `message` mode), which `ros2 bag info` reads.

Playing publishes the raw bytes again with the original spacing divided by `rate`, including
/clock, so nodes with use_sim_time follow the bag's sim time. Publishers use the project's
named QoS profiles by message type (images: sensor data; our safety messages: latched).

A damaged bag (a truncated .mcap from a recorder that was killed or a copy cut short, a missing
metadata.yaml) is never silently empty: `read_info` raises a BagError that says where the
damage is and how much of the recording before it is intact, `salvage` reads that intact part
record by record (MCAP frames every record with its length, so everything before the damage can
be recovered), `recover` writes it into a new, complete bag, and `play` plays it and then fails.
"""
from __future__ import annotations

import struct
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator, Sequence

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


@dataclass
class Salvage:
    """What a record-by-record scan of a bag's .mcap files found intact."""

    path: Path
    files: tuple[Path, ...] = ()
    #: why the scan stopped early ('' when every file was read to its end)
    problem: str = ''
    #: the size of the file where the scan stopped
    file_size: int = 0
    counts: dict[str, int] = field(default_factory=dict)
    types: dict[str, str] = field(default_factory=dict)
    first: int | None = None  # ns
    last: int | None = None  # ns

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    @property
    def duration(self) -> float:
        return (self.last - self.first) / 1e9 if self.first is not None else 0.0

    def summary(self) -> str:
        """Return one line: where the damage is and what before it is intact."""
        if self.problem:
            where = (f'{self.files[-1].name} ({self.file_size} bytes) is damaged: {self.problem}'
                     if self.files else self.problem)
            if not self.total:
                return f'{where}; no message before it is intact'
            before = f'the {self.total} messages recorded before it'
        else:
            where, before = 'its .mcap data reads to the end', f'all {self.total} messages'
        topics = ', '.join(f'{t} {n}' for t, n in sorted(self.counts.items()))
        return (f'{where}; {before} ({self.duration:.2f} s: {topics}) are intact and can be '
                'recovered')


_MAGIC = b'\x89MCAP0\r\n'
_OP_SCHEMA, _OP_CHANNEL, _OP_MESSAGE, _OP_CHUNK, _OP_DATA_END = 0x03, 0x04, 0x05, 0x06, 0x0F
_RECORDS = {0x01: 'header', 0x02: 'footer', 0x03: 'schema', 0x04: 'channel', 0x05: 'message',
            0x06: 'chunk', 0x07: 'message index', 0x08: 'chunk index', 0x0F: 'data end'}
_ZSTD_FRAME = b'\x28\xb5\x2f\xfd'


class _Damaged(Exception):
    """A record that is cut short or inconsistent; the scan stops there."""


def _string(buf: bytes, pos: int) -> tuple[str, int]:
    (n,) = struct.unpack_from('<I', buf, pos)
    if pos + 4 + n > len(buf):
        raise _Damaged('a string runs past its record')
    return buf[pos + 4:pos + 4 + n].decode('utf-8'), pos + 4 + n


def _zstd():
    try:
        from compression import zstd  # Python >= 3.14
    except ImportError:
        from backports import zstd
    return zstd


def _mcap_files(path: Path) -> tuple[Path, ...]:
    if path.is_file():
        return (path,)
    try:
        meta = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
        files = tuple(path / f for f in meta['relative_file_paths'])
        if files and all(f.is_file() for f in files):
            return files
    except Exception:  # noqa: BLE001 - a missing or damaged metadata.yaml: list the folder
        pass
    return tuple(sorted(path.glob('*.mcap')))


def _scan_records(buf: bytes, end: int, schemas: dict, channels: dict, base: int,
                  top: bool) -> Iterator[tuple[str, str, int, bytes]]:
    """Yield (topic, msgtype, log time, payload) of the complete records in buf[:end]."""
    pos = 8 if top else 0
    while pos < end:
        if pos + 9 > end:
            raise _Damaged(f'it ends inside a record header at byte {base + pos}')
        op, = buf[pos:pos + 1]
        (length,) = struct.unpack_from('<Q', buf, pos + 1)
        body_end = pos + 9 + length
        if body_end > end:
            if top and op == _OP_CHUNK:  # a chunk cut short: read what it holds so far
                yield from _partial_chunk(buf[pos + 9:end], schemas, channels, base)
            kind = _RECORDS.get(op, f'0x{op:02x}')
            raise _Damaged(f'truncated: the {kind} record at byte {base + pos} needs '
                           f'{length} bytes, the file ends {end - pos - 9} bytes into it')
        body = buf[pos + 9:body_end]
        if op == _OP_SCHEMA:
            sid, = struct.unpack_from('<H', body, 0)
            schemas[sid] = _string(body, 2)[0]
        elif op == _OP_CHANNEL:
            cid, sid = struct.unpack_from('<HH', body, 0)
            channels[cid] = (_string(body, 4)[0], schemas.get(sid, ''))
        elif op == _OP_MESSAGE:
            if length < 22:
                raise _Damaged(f'message record at byte {base + pos} is too short')
            cid, _, log_time, _ = struct.unpack_from('<HIQQ', body, 0)
            if cid not in channels:
                raise _Damaged(f'message at byte {base + pos} names unknown channel {cid}')
            topic, msgtype = channels[cid]
            yield topic, msgtype, log_time, body[22:]
        elif op == _OP_CHUNK and top:
            yield from _whole_chunk(body, schemas, channels, base + pos + 9)
        elif op == _OP_DATA_END and top:
            return
        pos = body_end


def _chunk_header(body: bytes, limit: int) -> tuple[int, str, int, int, int]:
    if limit < 36:
        raise _Damaged('chunk header cut short')
    _, _, size, crc = struct.unpack_from('<QQQI', body, 0)
    compression, pos = _string(body, 28)
    if pos + 8 > limit:
        raise _Damaged('chunk header cut short')
    (records,) = struct.unpack_from('<Q', body, pos)
    return size, compression, crc, pos + 8, records


def _whole_chunk(body: bytes, schemas: dict, channels: dict, base: int):
    import zlib

    size, compression, crc, pos, n = _chunk_header(body, len(body))
    data = body[pos:pos + n]
    if compression == 'zstd':
        data = _zstd().decompress(data)
    elif compression == 'lz4':
        from lz4.frame import decompress
        data = decompress(data)
    elif compression:
        raise _Damaged(f'unknown chunk compression {compression!r}')
    if len(data) != size or (crc and zlib.crc32(data) != crc):
        raise _Damaged(f'the chunk at byte {base - 9} fails its size or CRC check')
    yield from _scan_records(data, len(data), schemas, channels, base, top=False)


def _partial_chunk(body: bytes, schemas: dict, channels: dict, base: int):
    try:
        _, compression, _, pos, _ = _chunk_header(body, len(body))
    except (_Damaged, struct.error):
        return
    data = body[pos:]
    if compression == 'zstd':
        try:
            data = _zstd().ZstdDecompressor().decompress(data)  # what the stream holds so far
        except Exception:  # noqa: BLE001 - damaged inside the stream: nothing more to read
            return
    elif compression:
        return  # lz4 frames cannot be read cut short
    try:
        yield from _scan_records(data, len(data), schemas, channels, base, top=False)
    except (_Damaged, struct.error):
        return


def salvage(path: str | Path) -> tuple[Salvage, list[tuple[str, str, int, bytes]]]:
    """Read every intact message of a bag, record by record, stopping at the first damage.

    Returns the scan's summary and the messages as (topic, msgtype, log time ns, CDR bytes),
    decompressed (rosbag2 `message` mode: one zstd frame per message), in time order.
    """
    path = Path(path)
    state = Salvage(path, _mcap_files(path))
    if not state.files:
        state.problem = 'no .mcap file found'
        return state, []
    out = []
    zstd = _zstd()
    for file in state.files:
        buf = file.read_bytes()
        state.file_size = len(buf)
        schemas: dict[int, str] = {}
        channels: dict[int, tuple[str, str]] = {}
        try:
            if buf[:8] != _MAGIC:
                raise _Damaged('no MCAP magic at the start' if buf else 'the file is empty')
            for topic, msgtype, t, data in _scan_records(buf, len(buf), schemas, channels, 0,
                                                         top=True):
                if data[:4] == _ZSTD_FRAME:
                    try:
                        data = zstd.decompress(data)
                    except Exception as e:  # noqa: BLE001 - zstd raises its own error type
                        raise _Damaged(f'a {topic} message does not decompress ({e})') from e
                out.append((topic, msgtype, t, data))
                state.counts[topic] = state.counts.get(topic, 0) + 1
                state.types[topic] = msgtype
                state.first = t if state.first is None else min(state.first, t)
                state.last = t if state.last is None else max(state.last, t)
        except (_Damaged, struct.error, UnicodeDecodeError) as e:
            state.problem = str(e) if isinstance(e, _Damaged) else f'unreadable record ({e})'
            state.files = state.files[:state.files.index(file) + 1]
            break
    out.sort(key=lambda m: m[2])  # stable: file order among equal times
    return state, out


def recover(path: str | Path, out: str | Path) -> Salvage:
    """Write the intact messages of a damaged bag into a new, complete bag at `out`."""
    out = Path(out)
    if out.exists():
        raise BagError(f'{out} already exists; choose a new folder')
    state, messages = salvage(path)
    store = project_typestore()
    writer = Writer(out, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.set_compression(CompressionMode.MESSAGE, CompressionFormat.ZSTD)
    with writer:
        connections = {t: writer.add_connection(t, m, typestore=store)
                       for t, m in sorted(state.types.items())}
        for topic, _, t, data in messages:
            writer.write(connections[topic], t, data)
    return state


def read_info(path: str | Path) -> BagInfo:
    """Return the topics, counts and duration of a bag; BagError if it is unreadable.

    For a damaged bag the error says where the damage is and what before it is intact
    (`salvage`, `recover`).
    """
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
        reason = f'{path}: cannot read the bag ({type(e).__name__}: {e})'
        if path.exists():
            reason += f'; {salvage(path)[0].summary()}'
        raise BagError(reason) from e


def _bag_typestore(reader):
    """Return the project's typestore, with the bag's own definitions of this project's
    messages where it holds them: a bag recorded before a message gained fields still reads."""
    from rosbags.typesys import Stores, get_typestore, get_types_from_msg

    project = project_typestore()
    own = {}
    for c in reader.connections:
        msgdef = getattr(c, 'msgdef', None)
        if c.msgtype.startswith('safety_interfaces/') and msgdef is not None \
                and getattr(msgdef.format, 'name', '') == 'MSG' and msgdef.data:
            own.update({k: v for k, v in get_types_from_msg(msgdef.data, c.msgtype).items()
                        if k.startswith('safety_interfaces/')})
    if not own:
        return project
    store = get_typestore(Stores.ROS2_JAZZY)
    store.register({**{k: v for k, v in project.fielddefs.items()
                       if k.startswith('safety_interfaces/')}, **own})
    return store


def read_messages(path: str | Path, topics: Sequence[str] | None = None):
    """Yield (topic, msgtype, timestamp ns, deserialised message) from a bag, in time order.

    Messages deserialise by the definitions the bag was recorded with (`_bag_typestore`)."""
    try:
        with Reader(path) as reader:
            store = _bag_typestore(reader)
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
    try:
        info = read_info(path)
        damaged = None
    except BagError as e:
        state, intact = salvage(path)
        if not intact:
            raise
        # play what was recorded before the damage, then fail with the reason
        damaged = (str(e), intact)
        info = BagInfo(Path(path), 'mcap', 0, 'unknown', state.duration, tuple(
            TopicInfo(t, state.types[t], n) for t, n in sorted(state.counts.items())))
        if progress:
            print(f'warning: {e}; playing the {len(intact)} intact messages', file=progress)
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

    def messages():
        if damaged is not None:
            return ((topic, t, raw) for topic, _, t, raw in damaged[1] if topic in publishers)
        return _reader_messages(path, publishers)

    try:
        for topic, t, raw in messages():
            first = t if first is None else first
            wait = (t - first) / 1e9 / rate - (time.monotonic() - started)
            while wait > 0 and not should_stop():
                time.sleep(min(wait, 0.05))
                wait = (t - first) / 1e9 / rate - (time.monotonic() - started)
            if should_stop():
                break
            publishers[topic].publish(bytes(raw))
            sent += 1
            if progress and sent % 200 == 0:
                print(f'\rplayed {sent} messages, {(t - first) / 1e9:5.1f} s of the bag',
                      end='', file=progress, flush=True)
    except Exception as e:  # noqa: BLE001 - a damaged bag: stop, say where
        raise BagError(f'{path}: playback stopped after {sent} messages '
                       f'({type(e).__name__}: {e})') from e
    # let reliable subscribers take the last messages before the caller destroys the node
    deadline = time.monotonic() + 0.5
    while time.monotonic() < deadline and not should_stop():
        rclpy.spin_once(node, timeout_sec=0.05)
    if progress:
        print(f'\rplayed {sent} messages of {info.path}', file=progress)
    if damaged is not None:
        raise BagError(f'played only the {sent} intact messages: {damaged[0]}')
    return sent


def _reader_messages(path, publishers):
    with Reader(path) as reader:
        connections = [c for c in reader.connections if c.topic in publishers]
        for connection, t, raw in reader.messages(connections=connections):
            yield connection.topic, t, raw
