"""Map colour blobs to the hazard conditions of an environment.

A rule names a hazard, the colour that is evidence for it, an image region (a polygon in
normalised image coordinates, so it holds at any resolution) and whether the evidence must be
inside or outside it. The blob's bottom-centre is tested: for a standing person that is where
they stand, for an object where it rests.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import cv2
import numpy as np

from hazard_detector.colour_blob import Blob


@dataclass(frozen=True)
class HazardRule:
    """Raise `hazard` when a blob of `colour` is `inside` (or outside) `polygon`."""

    hazard: str
    colour: str
    polygon: tuple[tuple[float, float], ...]
    inside: bool = True

    def __post_init__(self):
        if len(self.polygon) < 3:
            raise ValueError(f'rule for {self.hazard!r}: region needs at least 3 points')
        if not all(0.0 <= x <= 1.0 and 0.0 <= y <= 1.0 for x, y in self.polygon):
            raise ValueError(f'rule for {self.hazard!r}: region points must be normalised to 0..1')

    def matches(self, blob: Blob, width: int, height: int) -> bool:
        """Return whether `blob` is evidence for this rule's hazard in a `width`x`height` image."""
        if blob.colour != self.colour:
            return False
        px = np.array([[x * width, y * height] for x, y in self.polygon], np.float32)
        bx, by = blob.bottom_centre
        is_inside = cv2.pointPolygonTest(px, (float(bx), float(min(by, height - 1))), False) >= 0
        return is_inside == self.inside


@dataclass(frozen=True)
class Evidence:
    """The strongest blob supporting one hazard in one frame."""

    hazard: str
    confidence: float
    blob: Blob


def apply_rules(rules: Sequence[HazardRule], blobs: Iterable[Blob], width: int,
                height: int) -> dict[str, Evidence]:
    """Return, per hazard, the most confident blob that satisfies one of its rules."""
    found: dict[str, Evidence] = {}
    for blob in blobs:
        for rule in rules:
            if rule.matches(blob, width, height):
                best = found.get(rule.hazard)
                if best is None or blob.confidence > best.confidence:
                    found[rule.hazard] = Evidence(rule.hazard, blob.confidence, blob)
    return found
