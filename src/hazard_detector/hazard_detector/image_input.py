"""Turn a raw image (encoding, size, step, bytes) into an RGB array, or say exactly why not."""
from __future__ import annotations

import numpy as np

SUPPORTED_ENCODINGS = ('rgb8', 'bgr8')
#: depth and range encodings (sensor_msgs/image_encodings.hpp): numpy type of one channel
DEPTH_ENCODINGS = {'32FC1': '<f4', '64FC1': '<f8', '16UC1': '<u2', 'mono16': '<u2'}


class ImageError(ValueError):
    """The image cannot be assessed; the message says why."""


def to_rgb(encoding: str, width: int, height: int, step: int, data: bytes) -> np.ndarray:
    """Return an HxWx3 uint8 RGB view of the image fields of a sensor_msgs/Image."""
    if encoding in DEPTH_ENCODINGS:
        raise ImageError(f'unsupported encoding {encoding!r}: a depth or range image'
                         f'{_invalid_depth(encoding, width, height, step, data)}, not a colour '
                         f'frame (supported: {", ".join(SUPPORTED_ENCODINGS)})')
    if encoding not in SUPPORTED_ENCODINGS:
        raise ImageError(f'unsupported encoding {encoding!r} (supported: '
                         f'{", ".join(SUPPORTED_ENCODINGS)})')
    if width <= 0 or height <= 0:
        raise ImageError(f'empty image ({width}x{height})')
    if step < width * 3:
        raise ImageError(f'step {step} is smaller than width*3 = {width * 3}')
    if len(data) != step * height:
        raise ImageError(f'data has {len(data)} bytes, expected step*height = {step * height}')
    rows = np.frombuffer(data, dtype=np.uint8).reshape(height, step)
    rgb = rows[:, :width * 3].reshape(height, width, 3)
    return np.ascontiguousarray(rgb[:, :, ::-1]) if encoding == 'bgr8' else rgb


def _invalid_depth(encoding: str, width: int, height: int, step: int, data: bytes) -> str:
    """Say how many pixels of a float depth image are NaN or infinite (no measurement)."""
    dtype = np.dtype(DEPTH_ENCODINGS[encoding])
    if width <= 0 or height <= 0 or step < width * dtype.itemsize or len(data) != step * height:
        return ''
    rows = np.frombuffer(data, dtype=np.uint8).reshape(height, step)[:, :width * dtype.itemsize]
    depth = np.ascontiguousarray(rows).view(dtype)
    bad = int(np.count_nonzero(~np.isfinite(depth))) if dtype.kind == 'f' else 0
    return f' ({bad} of {depth.size} pixels NaN or infinite)' if bad else ''
