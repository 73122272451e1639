"""The detector core: image in, confirmed hazards (with risk from the hazard table) out."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hazard_detector.colour_blob import ColourSpec, find_blobs
from hazard_detector.rules import Evidence, HazardRule, apply_rules
from hazard_detector.temporal_filter import HysteresisFilter
from hrrt.knowledge import EnvironmentKnowledge, load_environment
from hrrt.risk import hazard_risk

STATUS_OK, STATUS_DEGRADED, STATUS_ERROR = 0, 1, 2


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


@dataclass
class Assessment:
    """One frame's assessment: status, a message when not OK, and the confirmed hazards."""

    status: int
    message: str = ''
    hazards: list[DetectedHazard] = field(default_factory=list)


@dataclass(frozen=True)
class DetectorConfig:
    """Colours, rules and filter settings, as read from a colour-configuration file."""

    environment: str
    colours: tuple[ColourSpec, ...]
    rules: tuple[HazardRule, ...]
    normalise_lighting: bool = True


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
            rules.append(HazardRule(hazard=rule['hazard'], colour=rule['colour'],
                                    polygon=tuple(tuple(map(float, p)) for p in polygon),
                                    inside=rule.get('when', 'inside') == 'inside'))
        config = DetectorConfig(environment=data['environment'], colours=colours,
                                rules=tuple(rules),
                                normalise_lighting=bool(data.get('normalise_lighting', True)))
    except KeyError as e:
        raise ValueError(f'{path}: missing field {e}') from e
    except (TypeError, ValueError) as e:
        raise ValueError(f'{path}: {e}') from e
    names = {c.name for c in config.colours}
    for rule in config.rules:
        if rule.colour not in names:
            raise ValueError(f'{path}: rule for {rule.hazard!r} names unknown colour {rule.colour!r}')
    return config


def _tuples(spec: dict[str, Any]) -> dict[str, Any]:
    return {k: tuple(v) if isinstance(v, list) else v for k, v in spec.items()}


class HazardDetector:
    """Assess frames: colour blobs, hazard rules, k-of-n hysteresis, hazard-table risk."""

    def __init__(self, config: DetectorConfig, knowledge: EnvironmentKnowledge | None = None,
                 window: int = 3, k_on: int = 2, k_off: int = 0):
        self.config = config
        self.knowledge = knowledge or load_environment(config.environment)
        known = {h.name for h in self.knowledge.hazards}
        unknown = sorted({r.hazard for r in config.rules} - known)
        if unknown:
            raise ValueError(f'rules name hazards not in the {self.knowledge.environment} '
                             f'hazard table: {", ".join(unknown)}')
        self._filter = HysteresisFilter(window, k_on, k_off)
        self._last_evidence: dict[str, Evidence] = {}

    def assess(self, rgb: np.ndarray) -> Assessment:
        """Return the assessment of one RGB frame."""
        height, width = rgb.shape[:2]
        blobs = find_blobs(rgb, self.config.colours, self.config.normalise_lighting)
        evidence = apply_rules(self.config.rules, blobs, width, height)
        self._last_evidence.update(evidence)
        confirmed = self._filter.update({name: e.confidence for name, e in evidence.items()})
        hazards = []
        for name, confidence in sorted(confirmed.items()):
            table = self.knowledge.hazard(name)
            latest = evidence.get(name) or self._last_evidence.get(name)
            region = (latest.blob.x, latest.blob.y, latest.blob.width, latest.blob.height) \
                if latest else (0, 0, 0, 0)
            hazards.append(DetectedHazard(
                name=name, source='colour_blob', confidence=confidence,
                likelihood=table.likelihood, consequence=table.consequence,
                risk=hazard_risk(table.likelihood, table.consequence),
                consequence_states=tuple(table.consequence_states), region=region))
        for name in list(self._last_evidence):
            if name not in confirmed:
                del self._last_evidence[name]
        return Assessment(STATUS_OK, '', hazards)

    def reset(self) -> None:
        """Forget the temporal history (after a gap in the image stream)."""
        self._filter.reset()
        self._last_evidence.clear()
