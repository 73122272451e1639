"""Risk math of the HRRT hazard table.

* hazard risk: ``R = (L / 5) * (C / 5)`` for likelihood L and consequence C on 1..5,
  so R lies in [0.04, 1];
* safety: ``S = 1 - R``;
* state (total) risk of independent hazards: ``R_state = 1 - prod_i (1 - R_i)``;
* default threshold R*: the risk of the least consequential hazard of the environment
  (lowest consequence; ties broken by the lowest risk among them).
"""

from __future__ import annotations

import math
from numbers import Real
from typing import Iterable

from hrrt.knowledge import EnvironmentKnowledge

__all__ = ["default_threshold", "hazard_risk", "safety", "total_risk"]


def _finite(value: object, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"{what} must be a real number, got {type(value).__name__}: {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return number


def _unit(value: object, what: str) -> float:
    number = _finite(value, what)
    if not 0.0 <= number <= 1.0:
        raise ValueError(f"{what} must lie in [0, 1], got {value!r}")
    return number


def hazard_risk(likelihood: float, consequence: float) -> float:
    """Return the normalised risk (L/5) * (C/5) of a hazard.

    Likelihood and consequence must be finite numbers in [1, 5] (fractional values are
    accepted, e.g. confidence-weighted ratings); anything else raises ValueError.
    """
    values = []
    for what, value in (("likelihood", likelihood), ("consequence", consequence)):
        number = _finite(value, what)
        if not 1.0 <= number <= 5.0:
            raise ValueError(f"{what} must lie in 1..5, got {value!r}")
        values.append(number)
    return (values[0] / 5.0) * (values[1] / 5.0)


def safety(risk: float) -> float:
    """Return the safety 1 - risk of a risk in [0, 1]."""
    return 1.0 - _unit(risk, "risk")


def total_risk(risks: Iterable[float]) -> float:
    """Return the state-level risk 1 - prod(1 - r_i) of independent hazard risks.

    An empty iterable gives 0.0.  Every risk must be a finite number in [0, 1].
    """
    if isinstance(risks, (str, bytes)):
        raise TypeError(f"risks must be an iterable of numbers, got {risks!r}")
    keep = 1.0
    for i, r in enumerate(risks):
        keep *= 1.0 - _unit(r, f"risks[{i}]")
    return 1.0 - keep


def default_threshold(knowledge: EnvironmentKnowledge) -> float:
    """Return the default risk threshold R*: the risk of the least consequential hazard.

    The least consequential hazard has the lowest consequence; ties are broken by the
    lowest risk among them.
    """
    if not isinstance(knowledge, EnvironmentKnowledge):
        raise TypeError(
            f"default_threshold() expects EnvironmentKnowledge, got {type(knowledge).__name__}"
        )
    lowest = min(h.consequence for h in knowledge.hazards)
    return min(
        hazard_risk(h.likelihood, h.consequence)
        for h in knowledge.hazards
        if h.consequence == lowest
    )
