"""The detector core: image in, confirmed hazards (with risk from the hazard table) out.

Per frame: check the image's health (shape, size, exposure), find the colour blobs, run the
YOLO detector when one is attached, fuse the two per object (`fusion.fuse`), match the
observations against the hazard rules, confirm them over time (k-of-n hysteresis) and attach the
hazard table's likelihood, consequence and risk. A YOLO model that cannot be loaded or fails on
a frame never stops the blobs: the assessment is then STATUS_DEGRADED with the reason.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, Sequence

import cv2
import numpy as np
import yaml

from hazard_detector.colour_blob import ColourSpec, find_blobs
from hazard_detector.fusion import fuse
from hazard_detector.rules import Evidence, HazardRule, apply_rules
from hazard_detector.self_occlusion import SelfOcclusion
from hazard_detector.temporal_filter import HysteresisFilter
from hrrt.knowledge import EnvironmentKnowledge, load_environment
from hrrt.risk import hazard_risk

STATUS_OK, STATUS_DEGRADED, STATUS_ERROR = 0, 1, 2

#: image health, on the mean of V = max(R, G, B) (the darkest useful render, 0.15x light with
#: the ambient scaled too, has a mean V of about 23; the brightest, 2.2x, 60 % of pixels at V >= 250)
DARK_ERROR_MEAN_V = 8.0
DARK_WARN_MEAN_V = 15.0
SATURATED_V = 250
SATURATED_ERROR_FRACTION = 0.95
SATURATED_WARN_FRACTION = 0.85


def image_health(rgb: Any) -> tuple[int, str]:
    """Return (status, reason) for an image before it is assessed; (STATUS_OK, '') when usable.

    STATUS_ERROR: not an HxWx3 uint8 array, zero size, all dark (mean V < 8), all saturated
    (>= 95 % of pixels at V >= 250). STATUS_DEGRADED: very dark (mean V < 15) or mostly
    saturated (>= 85 %): assessed, but detections may be missed.
    """
    if not isinstance(rgb, np.ndarray):
        return STATUS_ERROR, f'image is not an array ({type(rgb).__name__})'
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        return STATUS_ERROR, f'image must be HxWx3 RGB, got shape {rgb.shape}'
    if rgb.dtype != np.uint8:
        return STATUS_ERROR, f'image must be uint8, got {rgb.dtype}'
    if rgb.shape[0] == 0 or rgb.shape[1] == 0:
        return STATUS_ERROR, f'empty image ({rgb.shape[1]}x{rgb.shape[0]})'
    v = rgb.max(axis=2)
    mean_v = float(v.mean())
    if mean_v < DARK_ERROR_MEAN_V:
        return STATUS_ERROR, (f'image is dark (mean V {mean_v:.1f} < {DARK_ERROR_MEAN_V:g}): '
                              'lens covered, lights off or exposure failed')
    saturated = float(np.count_nonzero(v >= SATURATED_V)) / v.size
    if saturated >= SATURATED_ERROR_FRACTION:
        return STATUS_ERROR, (f'image is saturated ({saturated:.0%} of pixels at V >= {SATURATED_V}, '
                              f'mean V {mean_v:.1f}): overexposed or blinded')
    if mean_v < DARK_WARN_MEAN_V:
        return STATUS_DEGRADED, f'image is very dark (mean V {mean_v:.1f}): detections may be missed'
    if saturated >= SATURATED_WARN_FRACTION:
        return STATUS_DEGRADED, (f'image is mostly saturated ({saturated:.0%} of pixels at '
                                 f'V >= {SATURATED_V}): detections may be missed')
    return STATUS_OK, ''


class ObjectDetector(Protocol):
    """What the detector needs of a YOLO detector (`yolo.YoloDetector`)."""

    names: Sequence[str]

    def detect(self, rgb: np.ndarray) -> list: ...


@dataclass(frozen=True)
class DetectedHazard:
    """A confirmed hazard with its table values and the region of its latest evidence."""

    name: str
    source: str
    confidence: float
    likelihood: int
    consequence: int
    risk: float
    consequence_states: tuple[str, ...]
    region: tuple[int, int, int, int]  # x, y, width, height in pixels; zeros when none

    @classmethod
    def from_table(cls, knowledge, name: str, source: str, confidence: float = 0.0,
                   region: tuple[int, int, int, int] = (0, 0, 0, 0)) -> DetectedHazard:
        """Return hazard `name` with the likelihood, consequence and risk of `knowledge`'s
        hazard table (an `hrrt.knowledge.EnvironmentKnowledge`)."""
        table = knowledge.hazard(name)
        return cls(name=name, source=source, confidence=confidence,
                   likelihood=table.likelihood, consequence=table.consequence,
                   risk=hazard_risk(table.likelihood, table.consequence),
                   consequence_states=tuple(table.consequence_states), region=region)


@dataclass
class Assessment:
    """One frame's assessment: status, a message when not OK, and the confirmed hazards."""

    status: int
    message: str = ''
    hazards: list[DetectedHazard] = field(default_factory=list)
    #: share of the self-occlusion region the robot's own body hides; None when not checked
    self_occluded: float | None = None


@dataclass(frozen=True)
class DetectorConfig:
    """Colours, rules and filter settings, as read from a colour-configuration file."""

    environment: str
    colours: tuple[ColourSpec, ...]
    rules: tuple[HazardRule, ...]
    normalise_lighting: bool = True
    #: (colour, YOLO class) pairs that are evidence of the same object, e.g. the suit and person
    fusion_pairs: tuple[tuple[str, str], ...] = ()
    #: a blob joins a box when at least this share of it lies inside the box
    fusion_min_overlap: float = 0.5
    #: the image region (normalised polygon) whose view the robot's own body may block, and the
    #: share of it hidden above which assessments are DEGRADED (`self_occlusion`); None: unused
    self_occlusion_region: tuple[tuple[float, float], ...] | None = None
    self_occlusion_degraded: float = 0.5
    self_occlusion_region_name: str = ''

    @property
    def yolo_classes(self) -> set[str]:
        """The YOLO classes the rules and the fusion pairs name."""
        return {r.yolo_class for r in self.rules if r.yolo_class} | {c for _, c in self.fusion_pairs}


def load_detector_config(path: str | Path) -> DetectorConfig:
    """Read a detector configuration file; errors name the file and the field."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding='utf-8'))
    except OSError as e:
        raise ValueError(f'{path}: cannot read detector configuration: {e}') from e
    except yaml.YAMLError as e:
        raise ValueError(f'{path}: malformed YAML: {e}') from e
    if not isinstance(data, dict):
        raise ValueError(f'{path}: expected a mapping at the top level')
    try:
        colours = tuple(ColourSpec(name=name, **_tuples(spec))
                        for name, spec in data['colours'].items())
        regions = data.get('regions', {})
        rules = []
        for i, rule in enumerate(data['rules']):
            region = rule['region']
            polygon = regions[region] if isinstance(region, str) else region
            if 'colour' not in rule and 'class' not in rule:
                raise ValueError(f'rule {i} ({rule.get("hazard")!r}) needs a colour, a class or both')
            rules.append(HazardRule(hazard=rule['hazard'], colour=rule.get('colour'),
                                    polygon=tuple(tuple(map(float, p)) for p in polygon),
                                    inside=rule.get('when', 'inside') == 'inside',
                                    yolo_class=rule.get('class'),
                                    yolo_alone_min_confidence=float(
                                        rule.get('yolo_alone_min_confidence', 0.0)),
                                    anchor=str(rule.get('anchor', 'bottom_centre'))))
        fusion = data.get('fusion') or {}
        pairs = tuple((str(c), str(k)) for c, k in (fusion.get('pairs') or {}).items())
        occlusion = data.get('self_occlusion') or {}
        occluded_region, occluded_name = None, ''
        if occlusion:
            region = occlusion['region']
            occluded_name = region if isinstance(region, str) else 'self_occlusion.region'
            occluded_region = tuple(tuple(map(float, p)) for p in
                                    (regions[region] if isinstance(region, str) else region))
        config = DetectorConfig(environment=data['environment'], colours=colours,
                                rules=tuple(rules),
                                normalise_lighting=bool(data.get('normalise_lighting', True)),
                                fusion_pairs=pairs,
                                fusion_min_overlap=float(fusion.get('min_overlap', 0.5)),
                                self_occlusion_region=occluded_region,
                                self_occlusion_degraded=float(
                                    occlusion.get('degraded_fraction', 0.5)),
                                self_occlusion_region_name=occluded_name)
        if not 0.0 < config.fusion_min_overlap <= 1.0:
            raise ValueError(f'fusion.min_overlap must be in (0, 1], got {config.fusion_min_overlap}')
        if not 0.0 < config.self_occlusion_degraded <= 1.0:
            raise ValueError('self_occlusion.degraded_fraction must be in (0, 1], got '
                             f'{config.self_occlusion_degraded}')
    except KeyError as e:
        raise ValueError(f'{path}: missing field {e}') from e
    except (TypeError, ValueError) as e:
        raise ValueError(f'{path}: {e}') from e
    names = {c.name for c in config.colours}
    for rule in config.rules:
        if rule.colour and rule.colour not in names:
            raise ValueError(f'{path}: rule for {rule.hazard!r} names unknown colour {rule.colour!r}')
    for colour, _ in config.fusion_pairs:
        if colour not in names:
            raise ValueError(f'{path}: fusion pair names unknown colour {colour!r}')
    return config


def _tuples(spec: dict[str, Any]) -> dict[str, Any]:
    return {k: tuple(v) if isinstance(v, list) else v for k, v in spec.items()}


class HazardDetector:
    """Assess frames: colour blobs (+ YOLO, fused), hazard rules, k-of-n hysteresis, table risk.

    `yolo` is an attached object detector (`yolo.YoloDetector`) or None for blobs only;
    `yolo_error`, when not empty, says why a requested YOLO detector is missing: every
    assessment is then STATUS_DEGRADED with that reason (the blobs still run).
    """

    def __init__(self, config: DetectorConfig, knowledge: EnvironmentKnowledge | None = None,
                 window: int = 3, k_on: int = 2, k_off: int = 0,
                 yolo: ObjectDetector | None = None, yolo_error: str = ''):
        self.config = config
        self.knowledge = knowledge or load_environment(config.environment)
        known = {h.name for h in self.knowledge.hazards}
        unknown = sorted({r.hazard for r in config.rules} - known)
        if unknown:
            raise ValueError(f'rules name hazards not in the {self.knowledge.environment} '
                             f'hazard table: {", ".join(unknown)}')
        self._filter = HysteresisFilter(window, k_on, k_off)
        self._last_evidence: dict[str, Evidence] = {}
        self.yolo: ObjectDetector | None = None
        self.yolo_error = ''
        self.attach_yolo(yolo, yolo_error)
        self.self_occlusion: SelfOcclusion | None = None
        self.self_occlusion_error = ''

    def attach_self_occlusion(self, occlusion: SelfOcclusion | None, error: str = '') -> None:
        """Check every frame for the robot's own body hiding the configured region (None: do
        not; `error`: why the requested check cannot run, which makes every frame DEGRADED)."""
        self.self_occlusion, self.self_occlusion_error = occlusion, error

    def attach_yolo(self, yolo: ObjectDetector | None, error: str = '') -> None:
        """Use `yolo` from the next frame on (None: blobs only; `error`: why it is missing)."""
        self.yolo, self.yolo_error = None, error
        if yolo is not None:
            missing = sorted(self.config.yolo_classes - set(yolo.names))
            if missing:
                self.yolo_error = (f'YOLO model lacks the classes the rules use: '
                                   f'{", ".join(missing)}')
            else:
                self.yolo = yolo

    def assess(self, rgb: np.ndarray, boxes: Sequence | None = None,
               boxes_problem: str = '') -> Assessment:
        """Return the assessment of one RGB frame.

        With `boxes` (the YOLO boxes of a recent frame, from `async_yolo.AsyncYolo`) the
        attached detector is not run on this frame; `boxes_problem` says why there are none
        to use (stale, failed), and makes the assessment STATUS_DEGRADED with that reason.
        """
        status, message = image_health(rgb)
        if status == STATUS_ERROR:
            self.reset()
            return Assessment(STATUS_ERROR, message)
        reasons = [message] if message else []
        if self.yolo_error:
            status = STATUS_DEGRADED
            reasons.append(f'YOLO unavailable ({self.yolo_error}); colour blobs only')
        height, width = rgb.shape[:2]
        occluded, problem = self._self_occlusion(width / height)
        if problem:
            status = STATUS_DEGRADED
            reasons.append(problem)
        blobs = find_blobs(rgb, self.config.colours, self.config.normalise_lighting)
        if boxes_problem:
            status = STATUS_DEGRADED
            reasons.append(f'{boxes_problem}; colour blobs only')
        if boxes is not None:
            boxes = list(boxes)
        else:
            boxes = []
            if self.yolo is not None:
                try:
                    boxes = self.yolo.detect(rgb)
                except (cv2.error, ValueError, RuntimeError) as e:
                    status = STATUS_DEGRADED
                    reasons.append(f'YOLO failed on this frame '
                                   f'({str(e).strip().splitlines()[-1]}); colour blobs only')
        observations = fuse(blobs, boxes, dict(self.config.fusion_pairs),
                            self.config.fusion_min_overlap) if boxes else blobs
        evidence = apply_rules(self.config.rules, observations, width, height)
        self._last_evidence.update(evidence)
        confirmed = self._filter.update({name: e.confidence for name, e in evidence.items()})
        hazards = []
        for name, confidence in sorted(confirmed.items()):
            latest = evidence.get(name) or self._last_evidence.get(name)
            hazards.append(DetectedHazard.from_table(
                self.knowledge, name, latest.source if latest else 'colour_blob', confidence,
                latest.region if latest else (0, 0, 0, 0)))
        for name in list(self._last_evidence):
            if name not in confirmed:
                del self._last_evidence[name]
        return Assessment(status, '; '.join(reasons), hazards, occluded)

    def _self_occlusion(self, aspect: float) -> tuple[float | None, str]:
        """Return (share hidden by the robot, why this frame may miss what it hides or '')."""
        unknown = 'cannot tell whether the robot hides a person from the camera'
        if self.self_occlusion_error:
            return None, f'self model unavailable ({self.self_occlusion_error}): {unknown}'
        if self.self_occlusion is None:
            return None, ''
        if not self.self_occlusion.joints_set:
            return None, f'no recent joint state: {unknown}'
        occluded = self.self_occlusion.fraction(aspect)
        if occluded >= self.config.self_occlusion_degraded:
            return occluded, (f"the robot's own body hides {occluded:.0%} of the image region "
                              f"{self.config.self_occlusion_region_name!r}: a person there may "
                              'be missed')
        return occluded, ''

    def set_confirmation(self, window: int, k_on: int, k_off: int) -> None:
        """Use a new k-of-n window from the next frame on (ValueError if inconsistent)."""
        self._filter = HysteresisFilter(window, k_on, k_off)
        self._last_evidence.clear()

    def reset(self) -> None:
        """Forget the temporal history (after a gap in the image stream)."""
        self._filter.reset()
        self._last_evidence.clear()


def load_self_occlusion(config: DetectorConfig, model_path: str | Path, camera: str,
                        robot_bodies: Sequence[str]) -> tuple[SelfOcclusion | None, str]:
    """Build the self-occlusion check of `config`: (check, '') or (None, why it cannot run)."""
    if config.self_occlusion_region is None:
        return None, (f'the {config.environment} detector configuration has no '
                      'self_occlusion region')
    try:
        return SelfOcclusion(model_path, camera, robot_bodies, config.self_occlusion_region), ''
    except (ValueError, OSError) as e:
        return None, str(e)


def self_occlusion_from_parameters(config: DetectorConfig, params: dict[str, Any]
                                   ) -> tuple[SelfOcclusion | None, str]:
    """Build the check the node's `self_model`, `self_model_camera` and `self_model_bodies`
    (comma-separated) parameters ask for: (check, '') or (None, why it cannot run)."""
    bodies = [b.strip() for b in params.get('self_model_bodies', '').split(',') if b.strip()]
    return load_self_occlusion(config, params['self_model'], params.get('self_model_camera', ''),
                               bodies)


def load_yolo(path: str | Path, conf_threshold: float = 0.35, iou_threshold: float = 0.45,
              backend: str = 'auto') -> tuple[ObjectDetector | None, str]:
    """Load the ONNX YOLO detector at `path`: (detector, '') or (None, why it cannot be used)."""
    try:
        from hazard_detector.yolo import YoloDetector

        return YoloDetector(path, conf_threshold=conf_threshold, iou_threshold=iou_threshold,
                            backend=backend), ''
    except Exception as e:  # noqa: BLE001 - any load failure degrades to blobs, never crashes
        return None, str(e)
