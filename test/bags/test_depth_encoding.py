"""The scenario bags' depth: 16UC1 millimetres (REP 118, 0: no return), as the detector reads it.

The simulator publishes 32FC1 metres; make_scenario_bags.py re-encodes each depth frame as it
records it (and decimates one wider than 160 px, scaling its depth/camera_info). These tests
check the conversion on made-up frames, through the detector's own decoding (decode_depth_image,
then to_metres): the same metres within 0.5 mm, no return where there was none. On the shipped
bags every depth frame is 16UC1 with the depth/camera_info of its stamp and size.
"""
import importlib.util
from pathlib import Path

import numpy as np
import pytest

from hazard_detector.depth_intrusion import DepthIntrusionDetector, decode_depth_image
from safety_tools.bag import read_messages
from safety_tools.typestore import project_typestore

HERE = Path(__file__).resolve().parent
SHIPPED = sorted(p / 'bag' for p in HERE.iterdir() if (p / 'bag' / 'metadata.yaml').exists())
_spec = importlib.util.spec_from_file_location('make_scenario_bags', HERE / 'make_scenario_bags.py')
maker = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(maker)


def _image(store, depth: np.ndarray, encoding: str = '32FC1', big_endian: bool = False,
           pad: int = 0) -> bytes:
    """Return the CDR bytes of a sensor_msgs/Image holding `depth` (rows padded by `pad`)."""
    Image = store.types['sensor_msgs/msg/Image']
    Header = store.types['std_msgs/msg/Header']
    Time = store.types['builtin_interfaces/msg/Time']
    dtype = np.dtype('>f4' if big_endian else '<f4') if encoding == '32FC1' else np.dtype('<u2')
    rows = depth.astype(dtype).view(np.uint8).reshape(depth.shape[0], -1)
    rows = np.hstack([rows, np.zeros((rows.shape[0], pad), np.uint8)])
    msg = Image(header=Header(stamp=Time(sec=12, nanosec=345), frame_id='head_camera'),
                height=depth.shape[0], width=depth.shape[1], encoding=encoding,
                is_bigendian=int(big_endian), step=rows.shape[1],
                data=np.ascontiguousarray(rows).ravel())
    return bytes(store.serialize_cdr(msg, 'sensor_msgs/msg/Image'))


@pytest.fixture(scope='module')
def store():
    return project_typestore()


def test_millimetres_round_and_mark_no_return_as_zero():
    metres = np.array([[1.5, 0.3004, 0.3006, np.nan, np.inf, -np.inf],
                       [0.0, -1.0, 0.0004, 0.0006, 65.535, 65.536]])
    assert maker.millimetres(metres).tolist() == [[1500, 300, 301, 0, 0, 0],
                                                  [0, 0, 0, 1, 65535, 0]]
    assert maker.millimetres(metres).dtype == np.uint16


@pytest.mark.parametrize('big_endian, pad', [(False, 0), (True, 0), (False, 8)])
def test_32fc1_frame_becomes_16uc1_that_the_detector_reads_back(store, big_endian, pad):
    rng = np.random.default_rng(7)
    metres = rng.uniform(0.3, 6.0, (12, 16)).astype(np.float32)
    metres[2, 3] = np.nan
    raw = maker.depth_to_16uc1(_image(store, metres, big_endian=big_endian, pad=pad), store)
    msg = store.deserialize_cdr(raw, 'sensor_msgs/msg/Image')
    assert (msg.encoding, msg.width, msg.height, msg.step, msg.is_bigendian) == \
        ('16UC1', 16, 12, 32, 0)
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec, msg.header.frame_id) == \
        (12, 345, 'head_camera')
    mm = decode_depth_image(bytes(msg.data), msg.encoding, msg.width, msg.height, msg.step,
                            bool(msg.is_bigendian))
    assert mm[2, 3] == 0
    back = DepthIntrusionDetector.to_metres(mm, '16UC1')
    assert np.isnan(back[2, 3]) and np.isnan(back).sum() == 1
    valid = ~np.isnan(metres)
    assert np.abs(back[valid] - metres[valid]).max() <= 0.0005 + 1e-6


def _camera_info(store, width: int, height: int) -> bytes:
    info = store.types['sensor_msgs/msg/CameraInfo']
    header = store.types['std_msgs/msg/Header'](
        stamp=store.types['builtin_interfaces/msg/Time'](sec=3, nanosec=4), frame_id='cam')
    roi = store.types['sensor_msgs/msg/RegionOfInterest'](
        x_offset=0, y_offset=0, height=0, width=0, do_rectify=False)
    fx, cx, cy = 200.0, (width - 1) / 2, (height - 1) / 2
    msg = info(header=header, height=height, width=width, distortion_model='plumb_bob',
               d=np.zeros(5), k=np.array([fx, 0, cx, 0, fx, cy, 0, 0, 1.0]), r=np.eye(3).ravel(),
               p=np.array([fx, 0, cx, 0, 0, fx, cy, 0, 0, 0, 1.0, 0]), binning_x=0, binning_y=0,
               roi=roi)
    return bytes(store.serialize_cdr(msg, 'sensor_msgs/msg/CameraInfo'))


def test_a_wide_depth_image_is_decimated_with_its_camera_info(store):
    assert [maker.decimation(w, h) for w, h in [(160, 120), (320, 240), (640, 480)]] == [1, 2, 4]
    with pytest.raises(ValueError, match='322 x 240'):
        maker.decimation(322, 240)
    metres = np.arange(320 * 240, dtype=np.float32).reshape(240, 320) % 5000 / 1000 + 0.5
    raw = maker.depth_to_16uc1(_image(store, metres), store)
    msg = store.deserialize_cdr(raw, 'sensor_msgs/msg/Image')
    assert (msg.width, msg.height, msg.step) == (160, 120, 320)
    mm = decode_depth_image(bytes(msg.data), '16UC1', 160, 120, 320, False)
    assert np.array_equal(mm, maker.millimetres(metres[::2, ::2]))
    info = store.deserialize_cdr(maker.scale_camera_info(_camera_info(store, 320, 240), store),
                                 'sensor_msgs/msg/CameraInfo')
    assert (info.width, info.height, info.header.frame_id) == (160, 120, 'cam')
    # the decimated pixel (u', v') sees what the full image's pixel (2 u', 2 v') saw
    k = info.k.reshape(3, 3)
    point = np.array([0.3, -0.2, 2.0])
    full = np.array([200.0 * 0.3 / 2.0 + 159.5, 200.0 * -0.2 / 2.0 + 119.5])
    assert np.allclose((k @ point)[:2] / point[2], full / 2)
    assert np.allclose(info.p.reshape(3, 4)[:, :3], k)
    narrow = _camera_info(store, 160, 120)
    assert maker.scale_camera_info(narrow, store) == narrow


def _restamp(store, raw: bytes, msgtype: str, seconds: float) -> bytes:
    import dataclasses

    msg = store.deserialize_cdr(raw, msgtype)
    sec = int(seconds)
    stamp = dataclasses.replace(msg.header.stamp, sec=sec, nanosec=round((seconds - sec) * 1e9))
    header = dataclasses.replace(msg.header, stamp=stamp)
    return bytes(store.serialize_cdr(dataclasses.replace(msg, header=header), msgtype))


def test_depth_is_kept_once_each_period_with_its_camera_info(store):
    # 10 Hz frames whose stamps are a rounding error off the grid, and one frame missing
    times = [0.0, 0.1, 0.2 - 1e-9, 0.3, 0.4 + 1e-9, 0.6 - 1e-9, 0.7, 0.8, 1.0, 1.1]
    image = _image(store, np.full((2, 2), 1.5, np.float32))
    info = _camera_info(store, 2, 2)
    images = maker.depth_converter(store, '/camera/depth/image_rect_raw', period=0.2)
    infos = maker.depth_converter(store, '/camera/depth/camera_info', period=0.2)
    kept_images = [t for t in times
                   if images(_restamp(store, image, 'sensor_msgs/msg/Image', t)) is not None]
    kept_infos = [t for t in times
                  if infos(_restamp(store, info, 'sensor_msgs/msg/CameraInfo', t)) is not None]
    assert kept_images == kept_infos == [0.0, 0.2 - 1e-9, 0.4 + 1e-9, 0.6 - 1e-9, 0.8, 1.0]
    out = store.deserialize_cdr(images(_restamp(store, image, 'sensor_msgs/msg/Image', 1.2)),
                                'sensor_msgs/msg/Image')
    assert out.encoding == '16UC1'


def test_16uc1_passes_through_and_other_encodings_are_refused(store):
    mm = _image(store, np.array([[0, 1500]], np.uint16), encoding='16UC1')
    assert maker.depth_to_16uc1(mm, store) == mm
    rgb = _image(store, np.zeros((2, 2), np.uint16), encoding='mono16')
    with pytest.raises(ValueError, match="'mono16'"):
        maker.depth_to_16uc1(rgb, store)


def _stamp(msg) -> int:
    return msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec


@pytest.mark.parametrize('bag', SHIPPED, ids=[p.parent.name for p in SHIPPED])
def test_shipped_bag_depth_is_16uc1_millimetres_with_its_camera_info(bag):
    cameras = ['/camera'] + (['/room_camera'] if bag.parent.name.startswith('valkyrie_') else [])
    for camera in cameras:
        depth = [m for _, _, _, m in read_messages(bag, [f'{camera}/depth/image_rect_raw'])]
        infos = {_stamp(m): m for _, _, _, m in
                 read_messages(bag, [f'{camera}/depth/camera_info'])}
        colour = {_stamp(m) for _, _, _, m in read_messages(bag, [f'{camera}/image_raw'])}
        assert depth and infos, f'{bag}: no depth from {camera}'
        for msg in depth:
            assert (msg.encoding, msg.is_bigendian, msg.step) == ('16UC1', 0, msg.width * 2)
            assert msg.width <= maker.DEPTH_MAX_WIDTH
            info = infos[_stamp(msg)]  # each frame has the camera_info of its stamp
            assert (info.width, info.height) == (msg.width, msg.height)
            assert info.header.frame_id == msg.header.frame_id
        # registered to the colour image: the same instants (sensor-data QoS may drop a few),
        # one in each DEPTH_PERIOD
        assert len({_stamp(m) for m in depth} & colour) >= 0.9 * len(depth)
        gaps = np.diff([_stamp(m) for m in depth]) / 1e9
        assert gaps.min() > 0 and np.median(gaps) == pytest.approx(maker.DEPTH_PERIOD, abs=0.01)
        mm = decode_depth_image(bytes(depth[-1].data), '16UC1', depth[-1].width,
                                depth[-1].height, depth[-1].step, False)
        metres = DepthIntrusionDetector.to_metres(mm, '16UC1')
        valid = metres[~np.isnan(metres)]
        # a room seen by a sensor of range 0.3 .. 6 m: mostly returns, all within the range
        assert valid.size > 0.4 * mm.size and valid.min() >= 0.3 and valid.max() <= 6.0
