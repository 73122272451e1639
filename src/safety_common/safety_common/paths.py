"""Files named the ROS way: package://<package>/<path inside its share directory>."""
from __future__ import annotations

from pathlib import Path

PACKAGE_PREFIX = 'package://'


def resolve_model_path(path: str) -> Path:
    """Return the file of `path`, which may be package://<package>/<relative path>."""
    if path.startswith(PACKAGE_PREFIX):
        package, _, relative = path[len(PACKAGE_PREFIX):].partition('/')
        if not package or not relative:
            raise ValueError(f'{path!r} is not package://<package>/<path>')
        from ament_index_python.packages import (PackageNotFoundError,
                                                 get_package_share_directory)
        try:
            return Path(get_package_share_directory(package)) / relative
        except PackageNotFoundError:
            raise ValueError(f'{path!r}: package {package!r} is not installed') from None
    return Path(path)


def load_mjcf(model_path: str | Path, what: str):
    """Return the MuJoCo model at `model_path` (a file or package://...); ValueError, naming
    `what` (e.g. 'kinematics model') and the file, when it cannot be found or parsed."""
    import mujoco

    try:
        path = resolve_model_path(str(model_path))
    except ValueError as e:
        raise ValueError(f'{what} {e}') from None
    if not path.is_file():
        raise ValueError(f'{what} {str(model_path)!r}: no such file ({path})')
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except ValueError as e:  # MuJoCo's parse errors
        raise ValueError(f'{what} {path}: {" ".join(str(e).split())}') from None
