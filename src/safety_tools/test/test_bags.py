"""The scenario bags are standard rosbag2 bags, readable without rosbag2's C++."""
import shutil
from pathlib import Path

import pytest

from safety_tools.bag import BagError, read_info, read_messages

BAGS = Path(__file__).resolve().parents[3] / 'test' / 'bags'
SHIPPED = sorted(p / 'bag' for p in BAGS.iterdir() if (p / 'bag' / 'metadata.yaml').exists())
TYPES = {'/clock': 'rosgraph_msgs/msg/Clock', '/joint_states': 'sensor_msgs/msg/JointState',
         '/sim/end_effector_pose': 'geometry_msgs/msg/PoseStamped',
         '/sim/ground_truth_hazards': 'safety_interfaces/msg/HazardArray'}


def camera_topics(camera: str) -> dict[str, str]:
    """Return the topics of one RGB-D camera in the bags: colour, depth, each with its info."""
    return {f'{camera}/image_raw': 'sensor_msgs/msg/Image',
            f'{camera}/camera_info': 'sensor_msgs/msg/CameraInfo',
            f'{camera}/depth/image_rect_raw': 'sensor_msgs/msg/Image',
            f'{camera}/depth/camera_info': 'sensor_msgs/msg/CameraInfo'}


@pytest.mark.parametrize('bag', SHIPPED, ids=[p.parent.name for p in SHIPPED])
def test_shipped_bag_is_mcap_version_9_with_the_right_types(bag):
    info = read_info(bag)
    assert (info.storage, info.version, info.compression) == ('mcap', 9, 'zstd')
    # the household's bags also hold the room camera, the detector's second view
    room = camera_topics('/room_camera') if bag.parent.name.startswith('valkyrie_') else {}
    assert {t.name: t.msgtype for t in info.topics} == TYPES | camera_topics('/camera') | room
    assert all(t.count > 0 for t in info.topics)
    # depth (16UC1, 23-29 KB a 160x120 frame compressed, 5 a second) makes most of it
    assert sum(p.stat().st_size for p in bag.iterdir()) < 20_000_000


@pytest.mark.parametrize('bag', SHIPPED, ids=[p.parent.name for p in SHIPPED])
def test_shipped_bag_messages_deserialise(bag):
    images = [m for topic, _, _, m in read_messages(bag, ['/camera/image_raw'])]
    # 160x120 (320x240 for the fallen sample, which is only ~16 px at that size)
    assert images and (images[0].width, images[0].height, images[0].encoding) in \
        {(160, 120, 'rgb8'), (320, 240, 'rgb8')}
    truth = [m for _, _, _, m in read_messages(bag, ['/sim/ground_truth_hazards'])]
    expected = 'lunar_habitat' if bag.parent.name.startswith('imetro') else 'household'
    assert truth[0].environment == expected


def test_truncated_bag_is_a_clear_error(tmp_path):
    bag = tmp_path / 'bag'
    shutil.copytree(SHIPPED[0], bag)
    mcap = next(bag.glob('*.mcap'))
    mcap.write_bytes(mcap.read_bytes()[: mcap.stat().st_size // 2])
    with pytest.raises(BagError, match='cannot read the bag'):
        read_info(bag)


def test_missing_bag_is_a_clear_error(tmp_path):
    with pytest.raises(BagError, match='nothing'):
        read_info(tmp_path / 'nothing')


def test_hrrt_bag_info_prints_the_topics():
    import subprocess
    import sys

    out = subprocess.run([sys.executable, '-m', 'hrrt.cli', 'bag', 'info', str(SHIPPED[0])],
                         capture_output=True, text=True, check=True).stdout
    assert 'mcap (metadata version 9)' in out and '/camera/image_raw' in out
    bad = subprocess.run([sys.executable, '-m', 'hrrt.cli', 'bag', 'info', '/nonexistent'],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and 'cannot read the bag' in bad.stderr
