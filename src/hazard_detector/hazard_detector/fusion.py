"""Fuse colour-blob and YOLO evidence into one observation per object.

A colour is paired with the YOLO class it is evidence of (the orange suit with `person`). A blob
belongs to a box of its paired class when most of the blob lies inside the box (intersection
over the blob's area >= `min_overlap`; a suit blob covers only part of a person, so plain IoU
would be too strict). Then:

* box + blob(s): one "fused" observation, confidence noisy-OR 1 - (1 - c_yolo)(1 - c_blob) (two
  independent detectors agreeing are surer than either), box = the union of the box and its
  blobs, carrying both the colour and the class;
* a box with no blob: a "yolo" observation with the box's own confidence (YOLO carries the
  detection when the blob fails under bad light);
* a blob with no box: a "colour_blob" observation with the blob's own confidence (the blob
  carries it when the network misses).

The hazard rules then match an observation by its colour or its class (`rules.HazardRule`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

from hazard_detector.colour_blob import Blob
from hazard_detector.yolo import YoloBox

SOURCE_BLOB, SOURCE_YOLO, SOURCE_FUSED = 'colour_blob', 'yolo', 'fused'


@dataclass(frozen=True)
class Observation:
    """One object seen in a frame, by the blob detector, by YOLO or by both."""

    source: str
    confidence: float
    x: int
    y: int
    width: int
    height: int
    colour: str | None = None
    yolo_class: str | None = None
    blob: Blob | None = None
    box: YoloBox | None = None
    #: every blob the box gathered (`blob` is the most confident): a rule tests each of them,
    #: so fusing never loses a blob's evidence (a shirt split by the table edge or an arm)
    members: tuple[Blob, ...] = ()

    @property
    def region(self) -> tuple[int, int, int, int]:
        return (self.x, self.y, self.width, self.height)

    @property
    def bottom_centre(self) -> tuple[float, float]:
        """The middle of the lower edge: where a standing person touches the floor."""
        return (self.x + self.width / 2.0, float(self.y + self.height))

    @property
    def centre(self) -> tuple[float, float]:
        return (self.x + self.width / 2.0, self.y + self.height / 2.0)


def blob_box(blob: Blob) -> tuple[float, float, float, float]:
    return (float(blob.x), float(blob.y), float(blob.x + blob.width), float(blob.y + blob.height))


def overlap_of_blob(blob: Blob, box: YoloBox) -> float:
    """Share of the blob's bounding box that lies inside the YOLO box."""
    bx0, by0, bx1, by1 = blob_box(blob)
    iw = max(0.0, min(bx1, box.x1) - max(bx0, box.x0))
    ih = max(0.0, min(by1, box.y1) - max(by0, box.y0))
    area = max((bx1 - bx0) * (by1 - by0), 1e-9)
    return iw * ih / area


def iou(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    iw = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    ih = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = iw * ih
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def noisy_or(*confidences: float) -> float:
    p = 1.0
    for c in confidences:
        p *= 1.0 - min(max(float(c), 0.0), 1.0)
    return 1.0 - p


def _from_box(box: YoloBox) -> Observation:
    x, y, w, h = box.xywh
    return Observation(SOURCE_YOLO, box.confidence, x, y, w, h, yolo_class=box.name, box=box)


def _from_blob(blob: Blob) -> Observation:
    return Observation(SOURCE_BLOB, blob.confidence, blob.x, blob.y, blob.width, blob.height,
                       colour=blob.colour, blob=blob)


def fuse(blobs: Sequence[Blob], boxes: Sequence[YoloBox], pairs: Mapping[str, str],
         min_overlap: float = 0.5) -> list[Observation]:
    """Return one observation per object from this frame's `blobs` and YOLO `boxes`.

    `pairs` maps a blob colour to the YOLO class it is evidence of. Every blob joins the most
    confident box of its paired class that contains at least `min_overlap` of it; a box may
    gather several blobs (a suit split by an occluding arm).
    """
    if not 0.0 < min_overlap <= 1.0:
        raise ValueError(f'min_overlap must be in (0, 1], got {min_overlap}')
    ordered = sorted(boxes, key=lambda b: -b.confidence)
    gathered: dict[int, list[Blob]] = {i: [] for i in range(len(ordered))}
    alone: list[Blob] = []
    for blob in blobs:
        cls = pairs.get(blob.colour)
        home = None
        if cls is not None:
            for i, box in enumerate(ordered):
                if box.name == cls and overlap_of_blob(blob, box) >= min_overlap:
                    home = i
                    break
        if home is None:
            alone.append(blob)
        else:
            gathered[home].append(blob)
    out: list[Observation] = []
    for i, box in enumerate(ordered):
        members = gathered[i]
        if not members:
            out.append(_from_box(box))
            continue
        best = max(members, key=lambda b: b.confidence)
        x0 = min([box.x0] + [b.x for b in members])
        y0 = min([box.y0] + [b.y for b in members])
        x1 = max([box.x1] + [b.x + b.width for b in members])
        y1 = max([box.y1] + [b.y + b.height for b in members])
        xi, yi = int(x0), int(y0)
        out.append(Observation(SOURCE_FUSED, noisy_or(box.confidence, best.confidence), xi, yi,
                               max(1, int(round(x1)) - xi), max(1, int(round(y1)) - yi),
                               colour=best.colour, yolo_class=box.name, blob=best, box=box,
                               members=tuple(members)))
    out.extend(_from_blob(b) for b in alone)
    return out
