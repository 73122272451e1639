"""Colour-blob detection that tolerates lighting changes.

Every failure of the published robot trials was a colour-blob false negative under changed
lighting, so the image is normalised before thresholding: an exposure gain brings the bright
end of the frame to a fixed level (lifting dark frames, taming bright ones), gray-world white
balance removes a tint, and CLAHE on the HSV value channel evens out local contrast. Hue and
saturation survive all three, which is what the HSV ranges rely on.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import cv2
import numpy as np


@dataclass(frozen=True)
class ColourSpec:
    """An HSV range (OpenCV scale: H 0-179, S and V 0-255) and the shape a blob must have."""

    name: str
    hsv_low: tuple[int, int, int]
    hsv_high: tuple[int, int, int]
    min_area: float = 25.0  # px, at the image's own resolution
    full_confidence_area: float = 200.0  # px; a blob this large has confidence 1
    min_aspect: float = 0.1  # width / height
    max_aspect: float = 10.0
    #: share of the image height; blobs whose boxes come closer than this are one object (a
    #: shirt seen from above is split by its wearer's head); 0: never merged
    merge_gap: float = 0.0

    def __post_init__(self):
        for field_name in ('hsv_low', 'hsv_high'):
            value = getattr(self, field_name)
            if len(value) != 3 or not all(0 <= int(v) <= 255 for v in value):
                raise ValueError(f'colour {self.name!r}: {field_name} must be 3 values in 0..255, '
                                 f'got {value!r}')
        if not 0 < self.min_area <= self.full_confidence_area:
            raise ValueError(f'colour {self.name!r}: need 0 < min_area <= full_confidence_area, '
                             f'got {self.min_area} and {self.full_confidence_area}')
        if not 0 < self.min_aspect <= self.max_aspect:
            raise ValueError(f'colour {self.name!r}: need 0 < min_aspect <= max_aspect')
        if not 0 <= self.merge_gap < 1:
            raise ValueError(f'colour {self.name!r}: merge_gap is a share of the image height, '
                             f'in 0..1, got {self.merge_gap}')


@dataclass(frozen=True)
class Blob:
    """A connected region of one colour, in pixels."""

    colour: str
    x: int
    y: int
    width: int
    height: int
    area: float
    centroid: tuple[float, float]
    confidence: float

    @property
    def bottom_centre(self) -> tuple[float, float]:
        """Return the middle of the blob's lower edge (where a standing person touches the floor)."""
        return (self.x + self.width / 2.0, float(self.y + self.height))

    @property
    def centre(self) -> tuple[float, float]:
        """Return the middle of the blob's box (a shirt seen from above: where its wearer is)."""
        return (self.x + self.width / 2.0, self.y + self.height / 2.0)


EXPOSURE_TARGET = 200.0  # the 95th percentile of brightness is brought to this level
MAX_EXPOSURE_GAIN = 8.0


def normalise_lighting(rgb: np.ndarray) -> np.ndarray:
    """Return `rgb` exposure-normalised, white-balanced (gray world) and contrast-equalised."""
    # exposure gain and gray-world balance fold into one gain per channel, applied once
    bright = float(np.percentile(rgb[::4, ::4].max(axis=2), 95))
    exposure = float(np.clip(EXPOSURE_TARGET / bright, 1.0 / MAX_EXPOSURE_GAIN,
                             MAX_EXPOSURE_GAIN)) if bright > 1.0 else 1.0
    means = np.array(cv2.mean(rgb)[:3])
    gray = float(means.mean())
    gains = exposure * (gray / np.maximum(means, 1e-3) if gray * exposure > 1.0 else np.ones(3))
    balanced = cv2.transform(rgb, np.diag(gains).astype(np.float32))  # saturates at 255
    hsv = cv2.cvtColor(balanced, cv2.COLOR_RGB2HSV)
    hsv[:, :, 2] = _CLAHE.apply(hsv[:, :, 2])
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)


_CLAHE = cv2.createCLAHE(clipLimit=2.0, tileGridSize=(4, 4))
_KERNEL = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (3, 3))


def find_blobs(rgb: np.ndarray, specs: Sequence[ColourSpec], normalise: bool = True) -> list[Blob]:
    """Return the blobs of every colour in `specs` found in the RGB image `rgb`."""
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f'expected an HxWx3 uint8 RGB image, got shape {rgb.shape} {rgb.dtype}')
    img = normalise_lighting(rgb) if normalise else rgb
    hsv = cv2.cvtColor(img, cv2.COLOR_RGB2HSV)
    blobs: list[Blob] = []
    for spec in specs:
        mask = _hue_range_mask(hsv, spec)
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, _KERNEL)
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, _KERNEL)
        found = list(_blobs_of(mask, spec))
        blobs.extend(merge_blobs(found, spec.merge_gap * rgb.shape[0]) if spec.merge_gap > 0
                     else found)
    return blobs


def _gap(a: Blob, b: Blob) -> float:
    """Pixels between the boxes of `a` and `b` (0 when they touch or overlap)."""
    dx = max(b.x - (a.x + a.width), a.x - (b.x + b.width), 0)
    dy = max(b.y - (a.y + a.height), a.y - (b.y + b.height), 0)
    return float(max(dx, dy))


def merge_blobs(blobs: Sequence[Blob], gap: float) -> list[Blob]:
    """Merge blobs (of one colour) whose boxes are at most `gap` px apart, transitively.

    A merged blob has the union box, the summed area, the area-weighted centroid and the
    confidence of that area. Blobs that each passed the shape checks are merged, so a merged
    blob may be of any aspect.
    """
    groups = [[b] for b in blobs]
    merged = True
    while merged:
        merged = False
        for i in range(len(groups)):
            for j in range(i + 1, len(groups)):
                if any(_gap(a, b) <= gap for a in groups[i] for b in groups[j]):
                    groups[i].extend(groups.pop(j))
                    merged = True
                    break
            if merged:
                break
    out = []
    for group in groups:
        if len(group) == 1:
            out.append(group[0])
            continue
        x0, y0 = min(b.x for b in group), min(b.y for b in group)
        x1 = max(b.x + b.width for b in group)
        y1 = max(b.y + b.height for b in group)
        area = sum(b.area for b in group)
        cx = sum(b.centroid[0] * b.area for b in group) / area
        cy = sum(b.centroid[1] * b.area for b in group) / area
        confidence = max(min(1.0, b.confidence * area / b.area) for b in group)
        out.append(Blob(group[0].colour, x0, y0, x1 - x0, y1 - y0, area, (cx, cy), confidence))
    return out


def _hue_range_mask(hsv: np.ndarray, spec: ColourSpec) -> np.ndarray:
    low, high = np.array(spec.hsv_low, np.uint8), np.array(spec.hsv_high, np.uint8)
    if spec.hsv_low[0] <= spec.hsv_high[0]:
        return cv2.inRange(hsv, low, high)
    # a hue range that wraps through red, e.g. 170..10
    upper = cv2.inRange(hsv, low, np.array([179, spec.hsv_high[1], spec.hsv_high[2]], np.uint8))
    lower = cv2.inRange(hsv, np.array([0, spec.hsv_low[1], spec.hsv_low[2]], np.uint8), high)
    return cv2.bitwise_or(upper, lower)


def _blobs_of(mask: np.ndarray, spec: ColourSpec) -> Iterable[Blob]:
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    for contour in contours:
        area = float(cv2.contourArea(contour))
        if area < spec.min_area:
            continue
        x, y, w, h = cv2.boundingRect(contour)
        aspect = w / max(h, 1)
        if not spec.min_aspect <= aspect <= spec.max_aspect:
            continue
        m = cv2.moments(contour)
        centroid = (m['m10'] / m['m00'], m['m01'] / m['m00']) if m['m00'] else (x + w / 2, y + h / 2)
        confidence = min(1.0, area / spec.full_confidence_area)
        yield Blob(spec.name, x, y, w, h, area, centroid, confidence)
