"""Map colour blobs and YOLO detections to the hazard conditions of an environment.

A rule names a hazard, the evidence for it (a blob colour, a YOLO class, or both: either one
is evidence), an image region (a polygon in normalised image coordinates, so it holds at any
resolution) and whether the evidence must be inside or outside it. The evidence's bottom-centre
is tested (`anchor`): for a standing person seen from the side that is where they stand, for an
object where it rests; a camera looking straight down tests the centre, where a person is.

Evidence items are colour blobs (`colour_blob.Blob`) or fused observations
(`fusion.Observation`); anything with `colour`, `bottom_centre` and `confidence` works, and an
item with a `yolo_class` can also match a rule's `yolo_class`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable, Sequence

import cv2
import numpy as np

from hazard_detector.colour_blob import Blob


ANCHORS = ('bottom_centre', 'centre')


@dataclass(frozen=True)
class HazardRule:
    """Raise `hazard` when a blob of `colour` or a `yolo_class` detection is inside `polygon`.

    (or outside it, with `inside=False`). `colour` may be empty when the rule uses YOLO only.
    """

    hazard: str
    colour: str | None
    polygon: tuple[tuple[float, float], ...]
    inside: bool = True
    yolo_class: str | None = None
    #: a YOLO box with no blob of `colour` beside it must be at least this confident to be
    #: evidence on its own; a box that gathered such a blob counts at any confidence
    yolo_alone_min_confidence: float = 0.0
    #: the point of the evidence's box that is tested: 'bottom_centre' or 'centre'
    anchor: str = 'bottom_centre'

    def __post_init__(self):
        if self.anchor not in ANCHORS:
            raise ValueError(f'rule for {self.hazard!r}: anchor must be one of '
                             f'{", ".join(ANCHORS)}, got {self.anchor!r}')
        if not self.colour and not self.yolo_class:
            raise ValueError(f'rule for {self.hazard!r}: needs a colour, a class, or both')
        if not 0.0 <= self.yolo_alone_min_confidence <= 1.0:
            raise ValueError(f'rule for {self.hazard!r}: yolo_alone_min_confidence must be in '
                             f'0..1, got {self.yolo_alone_min_confidence}')
        if len(self.polygon) < 3:
            raise ValueError(f'rule for {self.hazard!r}: region needs at least 3 points')
        if not all(0.0 <= x <= 1.0 and 0.0 <= y <= 1.0 for x, y in self.polygon):
            raise ValueError(f'rule for {self.hazard!r}: region points must be normalised to 0..1')

    def accepts(self, item: Any) -> bool:
        """Return whether `item`'s kind (its colour or its YOLO class) is evidence for this rule."""
        colour = getattr(item, 'colour', None)
        yolo_class = getattr(item, 'yolo_class', None)
        return bool((self.colour and colour == self.colour)
                    or (self.yolo_class and yolo_class == self.yolo_class))

    def matches(self, blob: Any, width: int, height: int) -> bool:
        """Return whether `blob` (a Blob or an Observation) is evidence for this rule's hazard.

        The point tested (`anchor`) is that of the evidence the rule accepts: the blob's for a
        colour (bottom-centre: where a shirt or suit ends), the YOLO box's for a class (the
        feet); for a fused
        observation any one inside is enough (each of its blobs, and its box). A box without a
        blob of the rule's colour counts only from `yolo_alone_min_confidence` on.
        """
        points = []
        has_colour = bool(self.colour) and getattr(blob, 'colour', None) == self.colour
        if has_colour:
            members = getattr(blob, 'members', ()) or (getattr(blob, 'blob', None) or blob,)
            points.extend(getattr(m, self.anchor) for m in members)
        if self.yolo_class and getattr(blob, 'yolo_class', None) == self.yolo_class:
            box = getattr(blob, 'box', None) or blob
            if has_colour or box.confidence >= self.yolo_alone_min_confidence:
                points.append(getattr(box, self.anchor))
        if not points:
            return False
        px = np.array([[x * width, y * height] for x, y in self.polygon], np.float32)
        for bx, by in points:
            is_inside = cv2.pointPolygonTest(px, (float(bx), float(min(by, height - 1))), False) >= 0
            if is_inside == self.inside:
                return True
        return False


@dataclass(frozen=True)
class Evidence:
    """The strongest evidence supporting one hazard in one frame.

    `blob` is the colour blob behind it (None when YOLO alone saw it), `source` is
    "colour_blob", "yolo" or "fused", `region` its box (x, y, width, height) in pixels.
    """

    hazard: str
    confidence: float
    blob: Blob | None
    source: str = 'colour_blob'
    region: tuple[int, int, int, int] = (0, 0, 0, 0)


def _region_of(item: Any) -> tuple[int, int, int, int]:
    region = getattr(item, 'region', None)
    if region is not None:
        return tuple(int(v) for v in region)  # type: ignore[return-value]
    return (int(item.x), int(item.y), int(item.width), int(item.height))


def apply_rules(rules: Sequence[HazardRule], blobs: Iterable[Any], width: int,
                height: int) -> dict[str, Evidence]:
    """Return, per hazard, the most confident blob or observation satisfying one of its rules."""
    found: dict[str, Evidence] = {}
    for item in blobs:
        for rule in rules:
            if rule.matches(item, width, height):
                best = found.get(rule.hazard)
                if best is None or item.confidence > best.confidence:
                    blob = item if isinstance(item, Blob) else getattr(item, 'blob', None)
                    found[rule.hazard] = Evidence(rule.hazard, float(item.confidence), blob,
                                                  getattr(item, 'source', 'colour_blob'),
                                                  _region_of(item))
    return found
