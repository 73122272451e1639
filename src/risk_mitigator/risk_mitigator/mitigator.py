"""Decide a mitigation for one hazard assessment, or hold when the decision cannot be trusted.

The RMAUM itself lives in `hrrt.rmaum`; this module adds what the robot needs around it:
a detector error, a missing model or a stale input each produce a FAULT decision with action
"hold", never a guess. So does input that cannot be trusted: a detector status outside the
message's constants, an assessment for another environment, or a confidence that is NaN,
infinite or outside [0, 1] (the RMAUM rejects it). An unknown hazard name is not a fault: it is
decided conservatively (the least autonomous action) with a warning.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable, Mapping

from hrrt.rmaum import RmaumModel

STATUS_OK, STATUS_FAULT, STATUS_STALE = 0, 1, 2
DETECTOR_OK, DETECTOR_DEGRADED, DETECTOR_ERROR = 0, 1, 2
HOLD = 'hold'


@dataclass(frozen=True)
class HazardInput:
    """The fields of a hazard array that a decision depends on."""

    detector_status: int
    status_message: str
    confidences: Mapping[str, float]
    environment: str = ''  # the detector's; empty when not stated


def merge_confidences(pairs: Iterable[tuple[str, float]]) -> dict[str, float]:
    """Return hazard name -> confidence, keeping the highest of repeated names.

    A repeated name must not let a later, lower confidence hide a hazard; a value that is not
    finite is kept, so that the RMAUM rejects the assessment instead of it being dropped.
    """
    merged: dict[str, float] = {}
    for name, value in pairs:
        old = merged.get(name)
        if old is None or (math.isfinite(old) and (not math.isfinite(value) or value > old)):
            merged[name] = value
    return merged


@dataclass(frozen=True)
class DecisionRecord:
    """Everything a MitigationDecision message carries, without ROS types."""

    status: int
    action: str
    mitigate: bool
    autonomy_level: float
    explanation: str
    action_names: tuple[str, ...] = ()
    action_utilities: tuple[float, ...] = ()
    hazard_names: tuple[str, ...] = ()
    hazard_risks: tuple[float, ...] = ()
    total_risk: float = 0.0
    risk_threshold: float = 0.0
    unknown_hazards: tuple[str, ...] = field(default=())
    warnings: tuple[str, ...] = field(default=())


class RiskMitigator:
    """Wrap an RMAUM (or the reason there is none) and turn hazard input into decisions."""

    def __init__(self, model: RmaumModel | None, risk_threshold: float | None = None,
                 model_error: str = ''):
        if model is None and not model_error:
            raise ValueError('without a model, model_error must say why')
        self.model = model
        self.model_error = model_error
        self.risk_threshold = risk_threshold

    def hold(self, reason: str, status: int = STATUS_FAULT) -> DecisionRecord:
        """Return a fail-safe decision (FAULT, or STALE for old input): stand still, say why."""
        return DecisionRecord(status, HOLD, True, 0.0, f'Holding: {reason}.',
                              risk_threshold=self._threshold())

    def decide(self, hazard_input: HazardInput) -> DecisionRecord:
        """Return the decision for one assessment."""
        if self.model is None:
            return self.hold(self.model_error)
        if hazard_input.detector_status == DETECTOR_ERROR:
            return self.hold(f'the hazard detector cannot assess the scene '
                             f'({hazard_input.status_message or "no reason given"})')
        if hazard_input.detector_status not in (DETECTOR_OK, DETECTOR_DEGRADED):
            return self.hold(f'the hazard assessment has an unknown detector status '
                             f'{hazard_input.detector_status}')
        if hazard_input.environment and hazard_input.environment != self.model.environment:
            return self.hold(f'the hazard assessment is for {hazard_input.environment!r}, this '
                             f'RMAUM decides for {self.model.environment!r}')
        try:
            decision = self.model.decide(dict(hazard_input.confidences), self.risk_threshold)
        except (ValueError, TypeError) as e:
            return self.hold(f'the RMAUM rejected the assessment ({e})')
        explanation = decision.explanation
        if hazard_input.detector_status == DETECTOR_DEGRADED:
            explanation += f' Detector degraded: {hazard_input.status_message}.'
        names = tuple(decision.utilities)
        return DecisionRecord(
            status=STATUS_OK, action=decision.action, mitigate=decision.mitigate,
            autonomy_level=float(decision.autonomy_level), explanation=explanation,
            action_names=names, action_utilities=tuple(float(decision.utilities[n]) for n in names),
            hazard_names=tuple(decision.hazard_risks),
            hazard_risks=tuple(float(r) for r in decision.hazard_risks.values()),
            total_risk=float(decision.total_risk), risk_threshold=float(decision.risk_threshold),
            unknown_hazards=tuple(decision.unknown_hazards),
            warnings=tuple(f'unknown hazard {name!r}: not in the {self.model.environment} hazard '
                           'table, treated at the maximum consequence'
                           for name in decision.unknown_hazards))

    def _threshold(self) -> float:
        if self.risk_threshold is not None:
            return float(self.risk_threshold)
        return float(self.model.risk_threshold) if self.model is not None else 0.0
