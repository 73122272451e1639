"""Regenerate the scenario bags in test/bags/ from the simulator.

    source scripts/env.sh && python test/bags/make_scenario_bags.py [scenario ...]

For each scenario it launches the demo graph of its robot (sim + four nodes + auto operator)
with a 160x120 camera (320x240 for the fallen sample, which is only ~16 px at that size), records
the sim's output topics until LINGER sim seconds after the task has ended (task_status: done,
or aborted at the safe pose), and writes test/bags/<scenario>/ (MCAP, zstd per message). A run
whose graph dies or whose task does not end keeps no bag. The expected report sequence of each
scenario, expected.yaml, is written by hand from the scenario's definition, not generated here.

Beside the colour images the bags hold each image's camera_info and the depth streams the
robot's detector assesses (iMETRO: the workspace camera; Valkyrie: the head and room cameras),
with their depth/camera_info. The simulator publishes depth as 32FC1 metres (NaN: no return);
the recorder writes it as 16UC1 millimetres (REP 118, 0: no return), one frame each
DEPTH_PERIOD of sim time, decimated to 160 px wide where the camera is wider (its
depth/camera_info scaled to match). The recording graph runs the detector on colour alone (the
launch's default depth:=false): the simulator renders depth because the recorder subscribes to
it, and the arm moves as the colour-only graph commands it, the behaviour the expected.yaml
files describe.

The graph runs at REAL_TIME_FACTOR (a quarter of real time), so that it keeps up on a shared
two-core machine; each message is stamped with the sim time at which it arrived, so a replay at
rate 1 plays the scenario at its own pace.
"""
from __future__ import annotations

import dataclasses
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

HERE = Path(__file__).resolve().parent
TOPICS = ['/clock', '/camera/image_raw', '/camera/camera_info', '/joint_states',
          '/sim/end_effector_pose', '/sim/ground_truth_hazards']
#: the depth streams each robot's detector assesses (config/depth_<environment>.yaml), and the
#: household's second view (the room camera above the workspace), recorded beside the head's
EXTRA_TOPICS = {
    'lunar_habitat_demo.launch.py': ['/camera/depth/image_rect_raw', '/camera/depth/camera_info'],
    'household_demo.launch.py': ['/camera/depth/image_rect_raw', '/camera/depth/camera_info',
                                 '/room_camera/image_raw', '/room_camera/camera_info',
                                 '/room_camera/depth/image_rect_raw',
                                 '/room_camera/depth/camera_info'],
}
IMAGE = 'sensor_msgs/msg/Image'
CAMERA_INFO = 'sensor_msgs/msg/CameraInfo'
CLOCK = 'rosgraph_msgs/msg/Clock'
#: the recording's sim seconds per wall second: at a quarter speed the graph keeps up on a
#: shared two-core machine (each frame has four times the wall time); the bag is stamped in
#: sim time, so a replay at rate 1 runs at the scenario's own pace
REAL_TIME_FACTOR = 0.25
LINGER = 2.0  # sim s recorded after the task ended, so a replay can finish it too
#: the widest depth image recorded: a wider one is decimated by a whole factor (every n-th
#: pixel of every n-th row) and its depth/camera_info scaled to match, as a depth sensor of a
#: lower resolution than its colour camera gives it (the detector pairs the sizes)
DEPTH_MAX_WIDTH = 160
#: sim s between two recorded depth frames (and their depth/camera_info): the simulator's depth
#: comes with every colour frame (10 Hz), and at 16UC1 a 160x120 frame is still 23-29 KB
#: compressed against 8 KB for its colour image (the sensor noise, centimetres at a few metres,
#: fills the millimetre bits); every other one keeps a bag's depth at half that, well within
#: the detector's depth_max_age (0.5 s)
DEPTH_PERIOD = 0.2
# bag name: (launch file, scenario, camera width, height)
SCENARIOS = {
    'imetro_safe_stowage': ('lunar_habitat_demo.launch.py', 'safe_stowage', 160, 120),
    'imetro_abort_on_astronaut': ('lunar_habitat_demo.launch.py', 'abort_on_astronaut', 160, 120),
    'imetro_help_sample_falls': ('lunar_habitat_demo.launch.py', 'help_sample_falls', 320, 240),
    'valkyrie_safe_handoff': ('household_demo.launch.py', 'safe_handoff', 160, 120),
    'valkyrie_slow_down_passerby': ('household_demo.launch.py', 'slow_down_passerby', 160, 120),
    'valkyrie_supervise_collision': ('household_demo.launch.py', 'supervise_collision', 160, 120),
}


def millimetres(metres: np.ndarray) -> np.ndarray:
    """Return depth in metres as REP 118 16UC1: uint16 millimetres, 0 where there is no return.

    NaN, infinite, non-positive and out-of-range values (under 0.5 mm or over 65.535 m) are
    no return.
    """
    mm = np.rint(np.asarray(metres, dtype=np.float64) * 1000.0)
    valid = np.isfinite(mm) & (mm >= 1.0) & (mm <= np.iinfo(np.uint16).max)
    return np.where(valid, mm, 0.0).astype(np.uint16)


def decimation(width: int, height: int, max_width: int = DEPTH_MAX_WIDTH) -> int:
    """Return the whole factor that brings a `width` x `height` depth image to `max_width` or
    less (1: kept as it is); ValueError when no whole factor divides both sides."""
    factor = -(-width // max_width)
    if factor > 1 and (width % factor or height % factor):
        raise ValueError(f'depth image of {width} x {height} px: no whole factor brings it to '
                         f'{max_width} px wide')
    return max(factor, 1)


def depth_to_16uc1(raw: bytes, store, max_width: int = DEPTH_MAX_WIDTH) -> bytes:
    """Return a 32FC1 depth image's CDR bytes re-encoded as 16UC1 millimetres (little-endian),
    decimated to `max_width` or less (see `decimation`).

    The header and frame stay; a 16UC1 image of that width at most is returned as it is.
    """
    from hazard_detector.depth_intrusion import decode_depth_image

    msg = store.deserialize_cdr(raw, IMAGE)
    factor = decimation(msg.width, msg.height, max_width)
    if msg.encoding == '16UC1' and factor == 1:
        return raw
    if msg.encoding != '32FC1':
        raise ValueError(f'depth image encoding {msg.encoding!r}: expected 32FC1 metres')
    metres = decode_depth_image(bytes(msg.data), msg.encoding, msg.width, msg.height, msg.step,
                                bool(msg.is_bigendian))[::factor, ::factor]
    height, width = metres.shape
    data = np.frombuffer(millimetres(metres).astype('<u2').tobytes(), dtype=np.uint8)
    return bytes(store.serialize_cdr(dataclasses.replace(
        msg, encoding='16UC1', is_bigendian=0, width=width, height=height, step=width * 2,
        data=data), IMAGE))


def scale_camera_info(raw: bytes, store, max_width: int = DEPTH_MAX_WIDTH) -> bytes:
    """Return a depth camera_info's CDR bytes for its image decimated as `depth_to_16uc1` does.

    Pixel (u', v') of the decimated image is pixel (n u', n v') of the full one, so fx, fy, cx
    and cy of K and P are divided by n (P's Tx, Ty too); the distortion and R stay.
    """
    msg = store.deserialize_cdr(raw, CAMERA_INFO)
    factor = decimation(msg.width, msg.height, max_width)
    if factor == 1:
        return raw
    k = np.asarray(msg.k, dtype=np.float64).copy()
    k[[0, 2, 4, 5]] /= factor
    p = np.asarray(msg.p, dtype=np.float64).copy()
    p[[0, 2, 3, 5, 6, 7]] /= factor
    return bytes(store.serialize_cdr(dataclasses.replace(
        msg, width=msg.width // factor, height=msg.height // factor, k=k, p=p), CAMERA_INFO))


def record(node, out: Path, topics: Sequence[str],
           convert: Mapping[str, Callable[[bytes], bytes | None]], duration: float,
           should_stop: Callable[[float], bool],
           discovery_timeout: float = 60.0) -> dict[str, int]:
    """Record `topics` into a new MCAP bag at `out`, each message of a topic in `convert`
    rewritten by its function (None: left out), until `duration` wall seconds or
    `should_stop(sim seconds)`.

    As `safety_tools.bag.record` (zstd per message), with the conversion at recording time and
    each message stamped with the sim time of its arrival (the newest /clock, 0 before the
    first), not the wall time. Returns the number of messages written per topic.
    """
    import rclpy
    from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer
    from rosidl_runtime_py.utilities import get_message

    from safety_tools.bag import _qos_matching_publishers
    from safety_tools.typestore import project_typestore

    deadline = time.monotonic() + discovery_timeout
    found: dict[str, str] = {}
    while time.monotonic() < deadline and len(found) < len(topics):
        rclpy.spin_once(node, timeout_sec=0.1)
        types = dict(node.get_topic_names_and_types())
        found = {n: types[n][0] for n in topics if n in types and node.count_publishers(n)}
    missing = [n for n in topics if n not in found]
    if missing:
        raise RuntimeError(f'no publisher for {", ".join(missing)} within '
                           f'{discovery_timeout:.0f} s')
    store = project_typestore()
    writer = Writer(out, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.set_compression(CompressionMode.MESSAGE, CompressionFormat.ZSTD)
    counts = {n: 0 for n in topics}
    sim_ns, last_ns = [0], [-1]
    with writer:
        for name in topics:
            connection = writer.add_connection(name, found[name], typestore=store)
            rewrite = convert.get(name, lambda raw: raw)

            def on_message(raw, connection=connection, name=name, rewrite=rewrite):
                raw = rewrite(bytes(raw))
                if raw is None:
                    return
                if name == '/clock':
                    clock = store.deserialize_cdr(raw, CLOCK).clock
                    sim_ns[0] = max(sim_ns[0], clock.sec * 10**9 + clock.nanosec)
                # strictly increasing (1 ns apart between two clock ticks): the bag's time
                # order is the order of arrival
                last_ns[0] = stamp = max(sim_ns[0], last_ns[0] + 1)
                writer.write(connection, stamp, raw)
                counts[name] += 1

            node.create_subscription(get_message(found[name]), name, on_message,
                                     _qos_matching_publishers(node, name), raw=True)
        started = last_print = time.monotonic()
        while not should_stop(sim_ns[0] / 1e9) and time.monotonic() - started < duration:
            rclpy.spin_once(node, timeout_sec=0.05)
            if time.monotonic() - last_print >= 1.0:
                last_print = time.monotonic()
                print(f'\rrecording {time.monotonic() - started:5.1f} s: ' + ', '.join(
                    f'{n} {c}' for n, c in counts.items()), end='', file=sys.stderr, flush=True)
    print(file=sys.stderr)
    return counts


class TaskEnd:
    """When the task ended, from task_status: done, or aborted with the arm at its safe pose
    (the report console's end), and the executor's distinct states until then."""

    def __init__(self) -> None:
        self.since: float | None = None
        self.states: list[tuple[float, str]] = []

    def on_status(self, msg) -> None:
        stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        if not self.states or self.states[-1][1] != msg.state_name:
            self.states.append((stamp, msg.state_name))
        if msg.state_name == 'done' or (msg.state_name == 'aborted' and msg.at_safe_pose):
            self.since = stamp if self.since is None else self.since
        else:
            self.since = None

    def ended(self, now: float, linger: float) -> bool:
        return self.since is not None and now - self.since >= linger


class EveryPeriod:
    """Keep the first message of each `period` of sim time, by its header stamp; one per topic
    (an image and its camera_info share their stamps, so both keep the same instants)."""

    def __init__(self, store, msgtype: str, period: float) -> None:
        self.store, self.msgtype, self.period = store, msgtype, period
        self.last: int | None = None

    def keep(self, raw: bytes) -> bool:
        stamp = self.store.deserialize_cdr(raw, self.msgtype).header.stamp
        # slots start a quarter period early: a stamp a rounding error off a multiple of the
        # period (frames on the camera's grid) stays in its own slot
        slot = math.floor((stamp.sec + stamp.nanosec * 1e-9) / self.period + 0.25)
        if slot == self.last:
            return False
        self.last = slot
        return True


def depth_converter(store, topic: str, period: float = DEPTH_PERIOD):
    """Return the recording-time conversion of a depth topic: one frame each `period`, images
    as `depth_to_16uc1`, camera_infos as `scale_camera_info`; other messages are dropped."""
    image = topic.endswith('/depth/image_rect_raw')
    every = EveryPeriod(store, IMAGE if image else CAMERA_INFO, period)
    convert = depth_to_16uc1 if image else scale_camera_info

    def rewrite(raw: bytes) -> bytes | None:
        return convert(raw, store) if every.keep(raw) else None
    return rewrite


def make(name: str, launch_file: str, scenario: str, width: int, height: int) -> None:
    import rclpy
    from safety_common import qos
    from safety_interfaces.msg import TaskStatus

    from safety_tools.typestore import project_typestore

    out = HERE / name / 'bag'
    shutil.rmtree(out, ignore_errors=True)
    out.parent.mkdir(exist_ok=True)
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    log = Path(tempfile.gettempdir()) / f'{name}_launch.log'
    # no report console (its 5 s wait for a first report fails a slow start): this script
    # watches task_status and stops LINGER sim seconds after the task ended
    with open(log, 'w') as log_file:
        graph = subprocess.Popen(
            ['ros2', 'launch', 'safety_bringup', launch_file, f'scenario:={scenario}',
             f'camera_width:={width}', f'camera_height:={height}', 'console:=false',
             f'real_time_factor:={REAL_TIME_FACTOR}',
             'wait_for_evaluators:=1'],  # the sim starts once this recorder listens: t = 0 is in
            env=env, stdout=log_file, stderr=subprocess.STDOUT, start_new_session=True)
    topics = TOPICS + EXTRA_TOPICS.get(launch_file, [])
    store = project_typestore()
    convert = {t: depth_converter(store, t) for t in topics if '/depth/' in t}
    end = TaskEnd()
    rclpy.init()
    node = rclpy.create_node('scenario_bag_recorder')
    node.create_subscription(TaskStatus, 'task_status', end.on_status, qos.LATCHED)
    try:
        counts = record(node, out, topics, convert, duration=90.0 / REAL_TIME_FACTOR,
                        should_stop=lambda now: graph.poll() is not None
                        or end.ended(now, LINGER))
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        died = graph.poll()
        if died is None:
            os.killpg(graph.pid, signal.SIGINT)
            graph.wait(timeout=30)
    print(''.join(log.read_text().splitlines(keepends=True)[-30:]))
    print('executor: ' + ', '.join(f'{t:.2f} s {s}' for t, s in end.states))
    print(f'{name}: {counts}')
    if died is not None or end.since is None:
        # a graph that died (a dead node) or a task that never ended did not play the scenario
        shutil.rmtree(out, ignore_errors=True)
        raise RuntimeError(f'{name}: ' + (f'the graph exited {died}' if died is not None else
                                          'the task did not end') + f'; no bag kept ({log})')


def main() -> None:
    chosen = sys.argv[1:] or list(SCENARIOS)
    for name in chosen:
        make(name, *SCENARIOS[name])
        time.sleep(2.0)


if __name__ == '__main__':
    main()
