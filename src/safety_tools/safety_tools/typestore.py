"""A rosbags typestore that knows ROS 2 Jazzy's messages and this project's own."""
from __future__ import annotations

from pathlib import Path

from rosbags.typesys import Stores, get_typestore, get_types_from_msg

INTERFACE_PACKAGE = 'safety_interfaces'


def interface_dir() -> Path:
    """Return the folder with safety_interfaces' .msg files (installed, else the source tree)."""
    try:
        from ament_index_python.packages import get_package_share_directory

        return Path(get_package_share_directory(INTERFACE_PACKAGE)) / 'msg'
    except (ImportError, LookupError, ValueError):
        return Path(__file__).resolve().parents[2] / INTERFACE_PACKAGE / 'msg'


def project_typestore(msg_dir: Path | None = None):
    """Return a Jazzy typestore with every safety_interfaces message registered."""
    store = get_typestore(Stores.ROS2_JAZZY)
    msg_dir = msg_dir or interface_dir()
    files = sorted(msg_dir.glob('*.msg'))
    if not files:
        raise ValueError(f'no .msg files in {msg_dir}: is safety_interfaces built?')
    types = {}
    for path in files:
        types.update(get_types_from_msg(path.read_text(encoding='utf-8'),
                                        f'{INTERFACE_PACKAGE}/msg/{path.stem}'))
    store.register(types)
    return store
