"""Risk mitigating action-utility model (RMAUM).

The RMAUM maps the hazards believed present in a state to a utility for every mitigating
action of the environment; the decision is the action of highest utility.  It is a
multinomial logistic regression trained on synthetic states generated from the hazard
knowledge, stored as JSON and evaluated without scikit-learn: numpy for batches of rows
(``predict_proba``), plain Python floats for one decision (``decide``, ``utilities``).

Feature layout (``FEATURE_LAYOUT``)
-----------------------------------
For every hazard ``h`` of the knowledge, in the knowledge's hazard order, three features:

``present:h``
    detector confidence that ``h`` holds, in [0, 1]; 0 when absent;
``risk:h``
    confidence * L * C / 25 (the hazard's normalised risk weighted by the confidence);
``autonomy:h``
    confidence * autonomy level of ``h``'s single-hazard mitigation;

followed by three state aggregates:

``total_risk``
    1 - prod_h (1 - risk:h) over the hazards;
``max_consequence``
    max C / 5 over the present hazards (0 when none is present);
``n_present``
    number of present hazards (confidence > 0).

Label rule
----------
The training label of a state is, among the single-hazard mitigations of the hazards
present, the LEAST autonomous one: the most autonomous action that still resolves every
hazard present (an action of lower autonomy also covers what the more autonomous ones do).
Hence in the lunar habitat ``abort_task`` is chosen whenever an astronaut is present.
Equal autonomy levels are broken by action order (the action listed later, i.e. nearer the
least autonomous end of the list, wins); the shipped environments have no ties.

Data
----
:func:`generate_dataset` enumerates every non-empty combination of hazards (2^n - 1) and
emits, for each, one nominal row (confidence 1, tabulated likelihoods) plus
``perturbations_per_combo`` perturbed rows (every present hazard's likelihood nudged by
-1, 0 or +1 and clipped to 1..5; detector confidences drawn uniformly from [0.5, 1]).
The train/test split (:func:`split_by_combination`) holds out whole hazard combinations,
stratified by label, so test states are never seen in training.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import platform
from dataclasses import dataclass, field
from functools import cached_property
from numbers import Real
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from hrrt import __version__
from hrrt.knowledge import EnvironmentKnowledge, KnowledgeError, knowledge_from_dict
from hrrt.risk import default_threshold, total_risk

__all__ = [
    "AGGREGATE_FEATURES",
    "CONTINUE_ACTION",
    "DEFAULT_C",
    "DEFAULT_PERTURBATIONS",
    "DEFAULT_TEST_FRACTION",
    "Decision",
    "FEATURE_LAYOUT",
    "FORMAT",
    "FORMAT_VERSION",
    "ModelLoadError",
    "RmaumModel",
    "encode_state",
    "feature_names",
    "generate_dataset",
    "label_for",
    "model_card",
    "save_confusion_png",
    "split_by_combination",
    "train",
]

#: Per-hazard feature kinds, in column order within each hazard's block.
PER_HAZARD_FEATURES: tuple[str, ...] = ("present", "risk", "autonomy")
#: State-level aggregate features, appended after all hazard blocks.
AGGREGATE_FEATURES: tuple[str, ...] = ("total_risk", "max_consequence", "n_present")
#: Human-readable summary of the feature layout (see the module docstring).
FEATURE_LAYOUT: str = (
    "for each hazard h in knowledge order: present:h (confidence), risk:h "
    "(confidence*L*C/25), autonomy:h (confidence*autonomy of h's mitigation); then "
    "total_risk (1-prod(1-risk:h)), max_consequence (max C/5 over present), "
    "n_present (count of confidence > 0)"
)
FORMAT = "hrrt.rmaum"
FORMAT_VERSION = 1
CONTINUE_ACTION = "continue_task"
DEFAULT_PERTURBATIONS = 30
DEFAULT_TEST_FRACTION = 0.25
DEFAULT_C = 10.0
DEFAULT_MAX_ITER = 20000
DEFAULT_TOL = 1e-8

LABEL_RULE = (
    "among the single-hazard mitigations of the hazards present, the least autonomous "
    "one (the most autonomous action that still resolves every hazard present); equal "
    "autonomy is broken by action order (the later-listed action wins)"
)
DATA_HASH_OF = (
    "sha256 of X (float64, little-endian, C order) + b'\\x00' + the labels y joined "
    "by '\\n' in UTF-8, over the whole generated dataset (train and held-out rows)"
)

ProgressFn = Callable[[str], None]


class ModelLoadError(ValueError):
    """Raise when an RMAUM JSON file is missing, unreadable, corrupt or inconsistent."""


# --------------------------------------------------------------------------- features


def feature_names(knowledge: EnvironmentKnowledge) -> list[str]:
    """Return the RMAUM feature names for ``knowledge`` (see FEATURE_LAYOUT)."""
    names = [f"{kind}:{h}" for h in knowledge.hazard_names for kind in PER_HAZARD_FEATURES]
    return names + list(AGGREGATE_FEATURES)


def _check_confidences(confidences: Mapping[str, float]) -> Mapping[str, float]:
    """Return the confidences as a mapping of name to float in [0, 1]; raise otherwise.

    A dict of str to float in [0, 1] (the common case) is returned as it is, after one
    loop of exact type checks; anything else is checked and converted item by item.
    """
    if type(confidences) is dict:
        for name, value in confidences.items():
            if type(name) is not str or type(value) is not float or not 0.0 <= value <= 1.0:
                break
        else:
            return confidences
    if not isinstance(confidences, Mapping):
        raise TypeError(
            "confidences must be a mapping of hazard name to confidence, got "
            f"{type(confidences).__name__}"
        )
    checked: dict[str, float] = {}
    for name, value in confidences.items():
        if not isinstance(name, str):
            raise TypeError(f"hazard names must be strings, got {name!r}")
        if isinstance(value, bool) or not isinstance(value, Real):
            raise TypeError(
                f"confidence of {name!r} must be a real number, got {type(value).__name__}"
            )
        number = float(value)
        if not math.isfinite(number) or not 0.0 <= number <= 1.0:
            raise ValueError(f"confidence of {name!r} must be a finite number in [0, 1], "
                             f"got {value!r}")
        checked[name] = number
    return checked


def encode_state(
    knowledge: EnvironmentKnowledge,
    confidences: Mapping[str, float],
    likelihoods: Mapping[str, int] | None = None,
) -> np.ndarray:
    """Return the feature vector of a state (hazard name -> detector confidence).

    Hazards missing from ``confidences`` are absent.  ``likelihoods`` optionally overrides
    tabulated likelihoods (used for the perturbed training rows).  Unknown hazard names
    raise ValueError; :meth:`RmaumModel.decide` handles them conservatively instead.
    """
    conf = _check_confidences(confidences)
    unknown = sorted(set(conf) - set(knowledge.hazard_names))
    if unknown:
        raise ValueError(
            f"unknown hazard(s) {', '.join(map(repr, unknown))} for environment "
            f"{knowledge.environment!r} (known: {', '.join(knowledge.hazard_names)})"
        )
    overrides = dict(likelihoods or {})
    values: list[float] = []
    risks: list[float] = []
    max_c = 0.0
    n_present = 0
    for h in knowledge.hazards:
        c = conf.get(h.name, 0.0)
        like = overrides.get(h.name, h.likelihood)
        risk = c * like * h.consequence / 25.0
        autonomy = c * knowledge.action(h.mitigation).autonomy
        values += [c, risk, autonomy]
        risks.append(risk)
        if c > 0.0:
            n_present += 1
            max_c = max(max_c, h.consequence / 5.0)
    values += [total_risk(risks), max_c, float(n_present)]
    return np.asarray(values, dtype=np.float64)


def label_for(knowledge: EnvironmentKnowledge, present: Sequence[str]) -> str:
    """Return the label-rule action for the hazards ``present`` (see the module docstring)."""
    if isinstance(present, str):
        raise TypeError("present must be a sequence of hazard names, not a single string")
    if not present:
        raise ValueError("the label rule needs at least one present hazard")
    mitigations = []
    for name in present:
        try:
            mitigations.append(knowledge.hazard(name).mitigation)
        except KeyError as exc:
            raise ValueError(exc.args[0]) from None
    return knowledge.least_autonomous(mitigations).name


def combination_hazards(knowledge: EnvironmentKnowledge, combo_id: int) -> list[str]:
    """Return the hazards of combination ``combo_id`` (bit i set = i-th hazard present)."""
    n = len(knowledge.hazards)
    if isinstance(combo_id, bool) or not isinstance(combo_id, (int, np.integer)) \
            or not 1 <= combo_id < 2 ** n:
        raise ValueError(f"combo_id must be an integer in 1..{2 ** n - 1}, got {combo_id!r}")
    return [h.name for i, h in enumerate(knowledge.hazards) if combo_id >> i & 1]


def generate_dataset(
    knowledge: EnvironmentKnowledge,
    seed: int,
    perturbations_per_combo: int = DEFAULT_PERTURBATIONS,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str]]:
    """Generate the synthetic RMAUM dataset (X, y, combo_ids, feature_names).

    Every non-empty hazard combination (id = bit mask over the knowledge's hazard order,
    1 .. 2^n - 1) yields one nominal row and ``perturbations_per_combo`` perturbed rows
    (likelihood nudged within +-1, clipped to 1..5; confidences drawn from [0.5, 1]).
    The result depends only on the knowledge, ``seed`` and ``perturbations_per_combo``.
    """
    if not isinstance(knowledge, EnvironmentKnowledge):
        raise TypeError(f"knowledge must be EnvironmentKnowledge, got {type(knowledge).__name__}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if (isinstance(perturbations_per_combo, bool)
            or not isinstance(perturbations_per_combo, (int, np.integer))
            or perturbations_per_combo < 0):
        raise ValueError(
            "perturbations_per_combo must be a non-negative integer, got "
            f"{perturbations_per_combo!r}"
        )
    rng = np.random.default_rng(int(seed))
    rows: list[np.ndarray] = []
    labels: list[str] = []
    combos: list[int] = []
    for combo_id in range(1, 2 ** len(knowledge.hazards)):
        present = combination_hazards(knowledge, combo_id)
        label = label_for(knowledge, present)
        nominal_l = np.array([knowledge.hazard(h).likelihood for h in present])
        for p in range(perturbations_per_combo + 1):
            if p == 0:
                conf = np.ones(len(present))
                like = nominal_l
            else:
                like = np.clip(nominal_l + rng.integers(-1, 2, size=len(present)), 1, 5)
                conf = rng.uniform(0.5, 1.0, size=len(present))
            rows.append(encode_state(
                knowledge,
                {h: float(c) for h, c in zip(present, conf)},
                {h: int(v) for h, v in zip(present, like)},
            ))
            labels.append(label)
            combos.append(combo_id)
    return (np.vstack(rows), np.asarray(labels, dtype=str), np.asarray(combos, dtype=np.int64),
            feature_names(knowledge))


def dataset_sha256(X: np.ndarray, y: np.ndarray) -> str:
    """Return the sha256 hex digest of a dataset (see DATA_HASH_OF)."""
    digest = hashlib.sha256()
    digest.update(np.ascontiguousarray(X, dtype="<f8").tobytes())
    digest.update(b"\x00")
    digest.update("\n".join(str(v) for v in y).encode("utf-8"))
    return digest.hexdigest()


def split_by_combination(
    y: np.ndarray,
    combo_ids: np.ndarray,
    seed: int,
    test_fraction: float = DEFAULT_TEST_FRACTION,
) -> tuple[np.ndarray, np.ndarray]:
    """Return (train_idx, test_idx) holding out whole hazard combinations.

    The split is stratified by label: for every label class, floor(test_fraction * its
    number of combinations) combinations, chosen in a seeded random order, go to the test
    set.  Every class therefore keeps at least (1 - test_fraction) of its combinations in
    training, and a class with fewer than 1 / test_fraction combinations is never held
    out (its few combinations are needed to learn it).
    """
    y = np.asarray(y)
    combo_ids = np.asarray(combo_ids)
    if y.shape != combo_ids.shape or y.ndim != 1:
        raise ValueError(f"y and combo_ids must be 1-D of equal length, got {y.shape} "
                         f"and {combo_ids.shape}")
    if isinstance(test_fraction, bool) or not isinstance(test_fraction, Real) \
            or not 0.0 < float(test_fraction) < 1.0:
        raise ValueError(f"test_fraction must lie in (0, 1), got {test_fraction!r}")
    by_label: dict[str, list[int]] = {}
    for cid in np.unique(combo_ids).tolist():
        labels = set(y[combo_ids == cid].tolist())
        if len(labels) != 1:
            raise ValueError(f"combination {cid} carries several labels {sorted(labels)}")
        by_label.setdefault(labels.pop(), []).append(int(cid))
    rng = np.random.default_rng(int(seed))
    test: list[int] = []
    for label in sorted(by_label):
        combos = by_label[label]
        n_out = int(math.floor(float(test_fraction) * len(combos) + 1e-9))
        test += [int(c) for c in rng.permutation(combos)[:n_out]]
    if not test:
        raise ValueError(
            f"cannot hold out any combination with test_fraction {test_fraction}: every "
            "class has fewer than 1/test_fraction combinations"
        )
    is_test = np.isin(combo_ids, test)
    return np.flatnonzero(~is_test), np.flatnonzero(is_test)


# --------------------------------------------------------------------------- model


def _softmax(scores: np.ndarray) -> np.ndarray:
    shifted = scores - scores.max(axis=-1, keepdims=True)
    exp = np.exp(shifted)
    return exp / exp.sum(axis=-1, keepdims=True)


_FEATURE_WORDS = {
    "total_risk": "total risk",
    "max_consequence": "maximum consequence",
    "n_present": "number of hazards present",
}


def _feature_words(name: str, value: float) -> str:
    kind, _, hazard = name.partition(":")
    if kind == "present":
        return f"{hazard} {'present' if value > 0 else 'absent'}"
    if kind == "risk":
        return f"risk of {hazard}"
    if kind == "autonomy":
        return f"mitigation autonomy for {hazard}"
    return _FEATURE_WORDS.get(name, name)


@dataclass(frozen=True)
class Decision:
    """The RMAUM's decision for one state.

    ``utilities`` covers every mitigating action, most autonomous first (actions the model
    never saw in training get 0); ``hazard_risks`` maps each present hazard (unknown ones
    included) to its risk L*C/25; ``unknown_hazards`` lists hazard names not in the
    knowledge, which force the least autonomous action.
    """

    action: str
    mitigate: bool
    autonomy_level: float
    utilities: dict[str, float]
    hazard_risks: dict[str, float]
    total_risk: float
    risk_threshold: float
    explanation: str
    unknown_hazards: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """Return the decision as a plain JSON-serialisable mapping."""
        return {
            "action": self.action,
            "mitigate": self.mitigate,
            "autonomy_level": self.autonomy_level,
            "utilities": dict(self.utilities),
            "hazard_risks": dict(self.hazard_risks),
            "total_risk": self.total_risk,
            "risk_threshold": self.risk_threshold,
            "explanation": self.explanation,
            "unknown_hazards": list(self.unknown_hazards),
        }


class _DecisionConstants:
    """The per-model constants of :meth:`RmaumModel.decide`, as plain Python floats.

    The standardised score ``intercept + coef @ ((x - mean) / scale)`` is
    ``base + weight @ x`` with ``weight = coef / scale`` and
    ``base = intercept - weight @ mean``; a hazard present with confidence c adds
    ``c * gain[i]`` (its present, risk and autonomy columns together), and the three
    aggregate features add ``aggregate``'s columns.  The model was validated when it was
    loaded (shapes, finite numbers, positive scales), so nothing here is checked per call.
    """

    __slots__ = ("index", "names", "lc", "autonomy", "consequence", "risk", "rating",
                 "base", "gain", "aggregate", "action_class", "action_autonomy", "coef",
                 "words", "mean", "scale", "forced", "forced_autonomy", "unknown_risk",
                 "unknown_rating")

    def __init__(self, model: "RmaumModel") -> None:
        k = model.knowledge
        hazards = k.hazards
        self.index = {h.name: i for i, h in enumerate(hazards)}
        self.names = tuple(h.name for h in hazards)
        self.lc = tuple(h.likelihood * h.consequence / 25.0 for h in hazards)
        self.autonomy = tuple(k.action(h.mitigation).autonomy for h in hazards)
        self.consequence = tuple(h.consequence / 5.0 for h in hazards)
        self.risk = tuple(h.risk for h in hazards)
        self.rating = tuple(f"{h.label} (risk {h.likelihood}×{h.consequence}/25 = "
                            f"{h.risk:.2f})" for h in hazards)
        coef = model.coef.tolist()
        self.mean = tuple(model.scaler_mean.tolist())
        self.scale = tuple(model.scaler_scale.tolist())
        weight = [[c / s for c, s in zip(row, self.scale)] for row in coef]
        self.base = tuple(b - math.fsum(w * m for w, m in zip(row, self.mean))
                          for b, row in zip(model.intercept.tolist(), weight))
        self.gain = tuple(
            tuple(row[3 * i] + lc * row[3 * i + 1] + aut * row[3 * i + 2] for row in weight)
            for i, (lc, aut) in enumerate(zip(self.lc, self.autonomy)))
        self.aggregate = tuple((row[-3], row[-2], row[-1]) for row in weight)
        self.action_class = tuple(
            (a, model.classes.index(a) if a in model.classes else -1) for a in k.action_names)
        self.action_autonomy = {a.name: a.autonomy for a in k.actions}
        self.coef = {c: tuple(row) for c, row in zip(model.classes, coef)}
        self.words = tuple((_feature_words(name, 0.0), _feature_words(name, 1.0))
                           for name in model.feature_names)
        forced = k.least_autonomous()
        self.forced, self.forced_autonomy = forced.name, forced.autonomy
        worst_l = k.max_likelihood
        self.unknown_risk = worst_l * 5 / 25.0
        self.unknown_rating = f"{worst_l}×5/25 = {self.unknown_risk:.2f}"


@dataclass(frozen=True, eq=False)
class RmaumModel:
    """A trained RMAUM: knowledge, standardiser and multinomial logistic coefficients.

    ``coef`` has one row per class (``classes`` order) over the standardised features
    ``(x - scaler_mean) / scaler_scale``.  ``estimator`` holds the fitted scikit-learn
    pipeline when the model comes from :func:`train` (None after :meth:`load`); it is
    never serialised.
    """

    knowledge: EnvironmentKnowledge
    feature_names: tuple[str, ...]
    classes: tuple[str, ...]
    coef: np.ndarray
    intercept: np.ndarray
    scaler_mean: np.ndarray
    scaler_scale: np.ndarray
    risk_threshold: float
    data_sha256: str
    seed: int
    training: dict[str, Any] = field(default_factory=dict)
    metrics: dict[str, Any] = field(default_factory=dict)
    versions: dict[str, str] = field(default_factory=dict)
    estimator: Any = field(default=None, repr=False, compare=False)

    @property
    def environment(self) -> str:
        """Return the environment name."""
        return self.knowledge.environment

    @property
    def robot(self) -> str:
        """Return the robot name."""
        return self.knowledge.robot

    # ---- inference

    def features(self, confidences: Mapping[str, float]) -> np.ndarray:
        """Return the raw feature vector of a state (hazard name -> confidence)."""
        return encode_state(self.knowledge, confidences)

    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        """Return class probabilities (rows of ``X``, columns in ``classes`` order)."""
        X = np.asarray(X, dtype=np.float64)
        single = X.ndim == 1
        X2 = X[None, :] if single else X
        if X2.ndim != 2 or X2.shape[1] != len(self.feature_names):
            raise ValueError(
                f"expected {len(self.feature_names)} features per row, got shape {X.shape}"
            )
        z = (X2 - self.scaler_mean) / self.scaler_scale
        proba = _softmax(z @ self.coef.T + self.intercept)
        return proba[0] if single else proba

    def utilities(self, confidences: Mapping[str, float]) -> dict[str, float]:
        """Return the utility of every mitigating action, most autonomous first."""
        conf = _check_confidences(confidences)
        return self._infer(self._present(conf, None))[0]

    # The hot path of a decision works on plain floats: numpy costs about a microsecond per
    # call, more than the arithmetic of a state of a few hazards.  The standardiser is
    # folded into the weights once per model (_DecisionConstants); a state is then scored
    # from its present hazards only, and the full feature vector is built only for the
    # explanation of a mitigating decision.  The tests check both against encode_state and
    # predict_proba (and scikit-learn's predict_proba) to 1e-12 and 1e-9.  The constants are
    # built on first use: the model's arrays must not be changed in place after that.

    @cached_property
    def _constants(self) -> "_DecisionConstants":
        return _DecisionConstants(self)

    def _present(self, conf: Mapping[str, float], unknown: list[str] | None
                 ) -> list[tuple[int, float]]:
        """Return (hazard index, confidence) of the present hazards, in knowledge order.

        Names not in the knowledge go to ``unknown``, or raise ValueError when it is None.
        """
        index = self._constants.index
        present = []
        for name, c in conf.items():
            i = index.get(name)
            if i is None:
                if unknown is None:
                    raise ValueError(f"unknown hazard {name!r} for environment "
                                     f"{self.knowledge.environment!r}")
                unknown.append(name)
            elif c > 0.0:
                present.append((i, c))
        present.sort()
        return present

    def _infer(self, present: list[tuple[int, float]]
               ) -> tuple[dict[str, float], tuple[float, float, float]]:
        """Return the utilities of a state and its aggregate features (total risk, max C, n)."""
        k = self._constants
        scores = k.base
        keep, max_c = 1.0, 0.0
        for i, c in present:
            scores = [s + c * g for s, g in zip(scores, k.gain[i])]
            keep *= 1.0 - c * k.lc[i]
            if k.consequence[i] > max_c:
                max_c = k.consequence[i]
        total, n = 1.0 - keep, float(len(present))
        scores = [s + total * a + max_c * b + n * d for s, (a, b, d) in zip(scores, k.aggregate)]
        top = max(scores)
        exps = [math.exp(s - top) for s in scores]
        norm = sum(exps)
        utilities = {a: (exps[ci] / norm if ci >= 0 else 0.0) for a, ci in k.action_class}
        return utilities, (total, max_c, n)

    def _features(self, present: list[tuple[int, float]],
                  aggregates: tuple[float, float, float]) -> list[float]:
        """Return the feature vector (FEATURE_LAYOUT) of a state, as floats."""
        k = self._constants
        x = [0.0] * (3 * len(k.lc))
        for i, c in present:
            x[3 * i:3 * i + 3] = (c, c * k.lc[i], c * k.autonomy[i])
        x += aggregates
        return x

    def _state_features(self, conf: Mapping[str, float]) -> list[float]:
        """Return the feature vector the explanation uses (tests compare it to encode_state)."""
        present = self._present(_check_confidences(conf), None)
        return self._features(present, self._infer(present)[1])

    def contributions(self, confidences: Mapping[str, float], action: str) -> dict[str, float]:
        """Return coefficient * standardised value per feature for ``action``'s score."""
        if action not in self.classes:
            raise ValueError(f"action {action!r} is not a class of the model "
                             f"({', '.join(self.classes)})")
        x = self.features(confidences)
        z = (x - self.scaler_mean) / self.scaler_scale
        row = self.coef[self.classes.index(action)]
        return dict(zip(self.feature_names, (row * z).tolist()))

    def decide(
        self,
        confidences: Mapping[str, float],
        risk_threshold: float | None = None,
    ) -> Decision:
        """Decide the mitigation for a state given as hazard name -> detector confidence.

        A hazard is present when its confidence is > 0.  If any hazard is present or the
        total risk reaches the threshold (default: the model's R*), the action of highest
        utility is chosen and ``mitigate`` is True; otherwise the decision is
        ``continue_task``.  Unknown hazard names count as present with consequence 5 and
        the environment's maximum likelihood, and force the least autonomous action.
        """
        conf = _check_confidences(confidences)
        if risk_threshold is None:
            threshold = self.risk_threshold
        else:
            if isinstance(risk_threshold, bool) or not isinstance(risk_threshold, Real):
                raise TypeError(
                    f"risk_threshold must be a real number, got {type(risk_threshold).__name__}"
                )
            threshold = float(risk_threshold)
            if not math.isfinite(threshold) or not 0.0 <= threshold <= 1.0:
                raise ValueError(f"risk_threshold must lie in [0, 1], got {risk_threshold!r}")
        k = self._constants
        unknown: list[str] = []
        present = self._present(conf, unknown)
        hazard_risks = {k.names[i]: k.risk[i] for i, _ in present}
        for name in unknown:
            hazard_risks[name] = k.unknown_risk
        keep = 1.0  # total_risk() of the values, without re-validating them
        for r in hazard_risks.values():
            keep *= 1.0 - r
        state_risk = 1.0 - keep
        utilities, aggregates = self._infer(present)

        if unknown:
            names = ", ".join(repr(n) for n in unknown)
            text = (f"Unknown hazard {names} (treated as risk {k.unknown_rating}) forces the "
                    f"least autonomous action {k.forced}")
            if present:
                text += f"; also present: {', '.join(k.rating[i] for i, _ in present)}"
            text += f"; total risk {state_risk:.2f} (R* {threshold:.2f})."
            return Decision(k.forced, True, k.forced_autonomy, utilities, hazard_risks,
                            state_risk, threshold, text, tuple(unknown))

        if not present and state_risk < threshold:
            text = (f"No hazard present and total risk {state_risk:.2f} < R* "
                    f"{threshold:.2f}: {CONTINUE_ACTION}.")
            return Decision(CONTINUE_ACTION, False, 1.0, utilities, hazard_risks,
                            state_risk, threshold, text, ())

        best, best_u = "", -1.0
        for a, u in utilities.items():  # the highest utility; on a tie the later action
            if u >= best_u:
                best, best_u = a, u
        if present:
            why = (f"{' and '.join(k.rating[i] for i, _ in present)}; total risk "
                   f"{state_risk:.2f} (R* {threshold:.2f}; any present hazard is mitigated)")
        else:
            why = (f"No hazard present but total risk {state_risk:.2f} ≥ R* "
                   f"{threshold:.2f}")
        text = f"{why}; {best} has the highest utility ({best_u:.2f})"
        row = k.coef.get(best)
        if row is not None:
            x = self._features(present, aggregates)
            contrib = [w * ((v - m) / s) for w, v, m, s in zip(row, x, k.mean, k.scale)]
            top = sorted(range(len(contrib)), key=contrib.__getitem__, reverse=True)[:3]
            words = [f"{k.words[j][x[j] > 0]} ({contrib[j]:+.2f})" for j in top]
            text += f"; largest contributions: {', '.join(words)}"
        text += "."
        return Decision(best, True, k.action_autonomy[best], utilities,
                        hazard_risks, state_risk, threshold, text, ())

    # ---- serialisation

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON-serialisable mapping written by :meth:`to_json`."""
        return {
            "format": FORMAT,
            "format_version": FORMAT_VERSION,
            "environment": self.environment,
            "robot": self.robot,
            "knowledge": self.knowledge.to_dict(),
            "feature_layout": FEATURE_LAYOUT,
            "feature_names": list(self.feature_names),
            "classes": list(self.classes),
            "coef": self.coef.tolist(),
            "intercept": self.intercept.tolist(),
            "scaler": {"mean": self.scaler_mean.tolist(), "scale": self.scaler_scale.tolist()},
            "risk_threshold": self.risk_threshold,
            "label_rule": LABEL_RULE,
            "seed": self.seed,
            "data_sha256": self.data_sha256,
            "data_hash_of": DATA_HASH_OF,
            "training": dict(self.training),
            "versions": dict(self.versions),
            "metrics": self.metrics,
        }

    def to_json(self, path: str | os.PathLike[str]) -> Path:
        """Write the model as JSON to ``path`` (parents created) and return the path."""
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        text = json.dumps(self.to_dict(), indent=1, allow_nan=False) + "\n"
        tmp = target.with_name(target.name + ".tmp")
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, target)
        return target

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> "RmaumModel":
        """Load and validate a model written by :meth:`to_json`; raise ModelLoadError."""
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"path must be a str or path, got {type(path).__name__}")
        source = Path(path)
        if not source.is_file():
            raise ModelLoadError(f"RMAUM model file not found: {source}")
        try:
            text = source.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise ModelLoadError(f"{source}: cannot read the model file: {exc}") from exc
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ModelLoadError(
                f"{source}: not valid JSON (truncated or corrupt?) at line {exc.lineno}, "
                f"column {exc.colno}: {exc.msg}"
            ) from None
        return cls.from_dict(data, origin=str(source))

    @classmethod
    def from_dict(cls, data: Any, origin: str = "<model>") -> "RmaumModel":
        """Validate a model mapping (as produced by :meth:`to_dict`); raise ModelLoadError."""
        def fail(message: str) -> ModelLoadError:
            return ModelLoadError(f"{origin}: {message}")

        if not isinstance(data, dict):
            raise fail(f"expected a JSON object at the top level, got {type(data).__name__}")
        if data.get("format") != FORMAT:
            raise fail(f"not an RMAUM model (format {data.get('format')!r}, expected {FORMAT!r})")
        version = data.get("format_version")
        if version != FORMAT_VERSION or isinstance(version, bool):
            raise fail(f"unsupported format_version {version!r} (this hrrt reads "
                       f"{FORMAT_VERSION})")
        required = ("environment", "robot", "knowledge", "feature_names", "classes", "coef",
                    "intercept", "scaler", "risk_threshold", "seed", "data_sha256")
        missing = [k for k in required if k not in data]
        if missing:
            raise fail(f"missing field(s) {', '.join(missing)}")
        try:
            knowledge = knowledge_from_dict(data["knowledge"], f"{origin}: knowledge")
        except KnowledgeError as exc:
            raise ModelLoadError(str(exc)) from None
        for key in ("environment", "robot"):
            if data[key] != getattr(knowledge, key):
                raise fail(f"{key} {data[key]!r} does not match the knowledge's "
                           f"{getattr(knowledge, key)!r}")

        expected = feature_names(knowledge)
        names = data["feature_names"]
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            raise fail("feature_names must be a list of strings")
        if names != expected:
            extra = [n for n in names if n not in expected]
            lacking = [n for n in expected if n not in names]
            detail = (f"unexpected {extra[:3]}" if extra else
                      f"missing {lacking[:3]}" if lacking else "order differs")
            raise fail(f"feature_names do not match the hazard vocabulary of the knowledge "
                       f"({detail}; expected {len(expected)} features in FEATURE_LAYOUT order)")

        classes = data["classes"]
        if (not isinstance(classes, list) or len(classes) < 2
                or not all(isinstance(c, str) for c in classes)):
            raise fail("classes must be a list of at least two action names")
        if len(set(classes)) != len(classes):
            raise fail(f"duplicate classes in {classes}")
        strangers = [c for c in classes if c not in knowledge.action_names]
        if strangers:
            raise fail(f"classes {strangers} are not mitigating actions of the knowledge "
                       f"({', '.join(knowledge.action_names)})")

        n_c, n_f = len(classes), len(expected)
        coef = _numeric_array(data["coef"], "coef", (n_c, n_f), fail)
        intercept = _numeric_array(data["intercept"], "intercept", (n_c,), fail)
        scaler = data["scaler"]
        if not isinstance(scaler, dict) or set(scaler) != {"mean", "scale"}:
            raise fail("scaler must be an object with keys mean and scale")
        mean = _numeric_array(scaler["mean"], "scaler.mean", (n_f,), fail)
        scale = _numeric_array(scaler["scale"], "scaler.scale", (n_f,), fail)
        if np.any(scale <= 0):
            raise fail("scaler.scale must be positive")

        threshold = data["risk_threshold"]
        if (isinstance(threshold, bool) or not isinstance(threshold, (int, float))
                or not math.isfinite(threshold) or not 0.0 <= threshold <= 1.0):
            raise fail(f"risk_threshold must be a number in [0, 1], got {threshold!r}")
        seed = data["seed"]
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise fail(f"seed must be an integer, got {seed!r}")
        digest = data["data_sha256"]
        if not (isinstance(digest, str) and len(digest) == 64
                and all(ch in "0123456789abcdef" for ch in digest)):
            raise fail(f"data_sha256 must be 64 lowercase hex digits, got {digest!r}")
        extras = {}
        for key in ("training", "metrics", "versions"):
            value = data.get(key, {})
            if not isinstance(value, dict):
                raise fail(f"{key} must be an object, got {type(value).__name__}")
            extras[key] = value
        return cls(knowledge, tuple(names), tuple(classes), coef, intercept, mean, scale,
                   float(threshold), digest, seed, extras["training"], extras["metrics"],
                   {str(k): str(v) for k, v in extras["versions"].items()})


def _numeric_array(
    value: Any, name: str, shape: tuple[int, ...], fail: Callable[[str], ModelLoadError]
) -> np.ndarray:
    def walk(item: Any, depth: int) -> None:
        if depth == len(shape):
            if isinstance(item, bool) or not isinstance(item, (int, float)):
                raise fail(f"{name} must hold numbers only, found {item!r}")
            return
        if not isinstance(item, list) or len(item) != shape[depth]:
            got = len(item) if isinstance(item, list) else type(item).__name__
            raise fail(f"shape mismatch in {name}: expected shape {shape} (classes x features "
                       f"as declared), got {got} at depth {depth}")
        for sub in item:
            walk(sub, depth + 1)

    walk(value, 0)
    array = np.asarray(value, dtype=np.float64)
    if not np.all(np.isfinite(array)):
        raise fail(f"{name} contains NaN or infinite values")
    return array


# --------------------------------------------------------------------------- training


def _library_versions() -> dict[str, str]:
    import sklearn  # noqa: PLC0415 - training-only dependency

    return {
        "hrrt": __version__,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "sklearn": sklearn.__version__,
    }


def _evaluate(
    classes: Sequence[str], y_true: np.ndarray, proba: np.ndarray
) -> dict[str, Any]:
    classes = list(classes)
    pred = np.asarray(classes)[np.argmax(proba, axis=1)]
    index = {c: i for i, c in enumerate(classes)}
    matrix = np.zeros((len(classes), len(classes)), dtype=int)
    for t, p in zip(y_true.tolist(), pred.tolist()):
        matrix[index[t], index[p]] += 1
    per_class = {}
    for c, i in index.items():
        predicted, support, hit = int(matrix[:, i].sum()), int(matrix[i].sum()), int(matrix[i, i])
        per_class[c] = {
            "precision": hit / predicted if predicted else None,
            "recall": hit / support if support else None,
            "support": support,
        }
    onehot = (np.asarray(y_true)[:, None] == np.asarray(classes)[None, :]).astype(float)
    return {
        "accuracy": float(np.mean(pred == y_true)),
        "brier_score": float(np.mean(np.sum((proba - onehot) ** 2, axis=1))),
        "per_class": per_class,
        "confusion_matrix": {"labels": classes, "matrix": matrix.tolist()},
    }


def train(
    knowledge: EnvironmentKnowledge,
    seed: int = 0,
    *,
    perturbations_per_combo: int = DEFAULT_PERTURBATIONS,
    test_fraction: float = DEFAULT_TEST_FRACTION,
    C: float = DEFAULT_C,
    max_iter: int = DEFAULT_MAX_ITER,
    progress: ProgressFn | None = None,
) -> tuple[RmaumModel, dict[str, Any]]:
    """Train the RMAUM of ``knowledge``; return the model and its held-out metrics.

    Metrics: ``accuracy`` (held-out), ``train_accuracy``, ``brier_score`` (multiclass:
    mean over rows of sum over classes of (p - onehot)^2, in [0, 2]), ``per_class``
    precision/recall/support (None when undefined), ``confusion_matrix`` (rows true,
    columns predicted), ``n_train_rows``, ``n_test_rows``, ``n_train_combos``,
    ``n_test_combos`` and ``test_combos`` (hazard lists of the held-out combinations).
    """
    from sklearn.linear_model import LogisticRegression  # noqa: PLC0415 - training only
    from sklearn.pipeline import make_pipeline  # noqa: PLC0415
    from sklearn.preprocessing import StandardScaler  # noqa: PLC0415

    say = progress or (lambda message: None)
    if isinstance(C, bool) or not isinstance(C, Real) or not math.isfinite(C) or C <= 0:
        raise ValueError(f"C must be a positive finite number, got {C!r}")
    if isinstance(max_iter, bool) or not isinstance(max_iter, int) or max_iter < 1:
        raise ValueError(f"max_iter must be a positive integer, got {max_iter!r}")
    env = getattr(knowledge, "environment", "?")
    say(f"{env}: generating data ({2 ** len(knowledge.hazards) - 1} hazard combinations x "
        f"{perturbations_per_combo + 1} rows)")
    X, y, combo_ids, names = generate_dataset(knowledge, seed, perturbations_per_combo)
    train_idx, test_idx = split_by_combination(y, combo_ids, seed, test_fraction)
    say(f"{env}: fitting logistic regression on {len(train_idx)} rows "
        f"({len(np.unique(combo_ids[train_idx]))} combinations), "
        f"holding out {len(test_idx)} rows")
    if len(np.unique(y[train_idx])) < 2:
        raise ValueError(f"{env}: training data holds a single class; nothing to learn")
    pipeline = make_pipeline(
        StandardScaler(),
        LogisticRegression(C=float(C), solver="lbfgs", max_iter=max_iter,
                           tol=DEFAULT_TOL),
    )
    pipeline.fit(X[train_idx], y[train_idx])
    scaler, lr = pipeline[0], pipeline[-1]
    classes = tuple(str(c) for c in lr.classes_)
    coef = np.asarray(lr.coef_, dtype=np.float64)
    intercept = np.asarray(lr.intercept_, dtype=np.float64)
    if coef.shape[0] == 1:  # binary: sigmoid(s) == softmax([-s/2, s/2])
        coef = np.vstack([-coef[0] / 2.0, coef[0] / 2.0])
        intercept = np.array([-intercept[0] / 2.0, intercept[0] / 2.0])
    say(f"{env}: evaluating on held-out combinations")
    model = RmaumModel(
        knowledge=knowledge,
        feature_names=tuple(names),
        classes=classes,
        coef=coef,
        intercept=intercept,
        scaler_mean=np.asarray(scaler.mean_, dtype=np.float64),
        scaler_scale=np.asarray(scaler.scale_, dtype=np.float64),
        risk_threshold=default_threshold(knowledge),
        data_sha256=dataset_sha256(X, y),
        seed=int(seed),
        training={
            "perturbations_per_combo": int(perturbations_per_combo),
            "test_fraction": float(test_fraction),
            "C": float(C),
            "max_iter": int(max_iter),
            "tol": DEFAULT_TOL,
            "n_iter": int(np.max(lr.n_iter_)),
            "n_rows": int(len(y)),
            "n_combos": int(len(np.unique(combo_ids))),
            "label_rule": LABEL_RULE,
        },
        versions=_library_versions(),
        estimator=pipeline,
    )
    ordered = [a for a in knowledge.action_names if a in classes]  # most autonomous first
    proba = model.predict_proba(X[test_idx])[:, [classes.index(a) for a in ordered]]
    metrics = _evaluate(ordered, y[test_idx], proba)
    train_pred = np.asarray(classes)[np.argmax(model.predict_proba(X[train_idx]), axis=1)]
    test_combo_ids = sorted(int(c) for c in np.unique(combo_ids[test_idx]))
    metrics.update({
        "train_accuracy": float(np.mean(train_pred == y[train_idx])),
        "n_train_rows": int(len(train_idx)),
        "n_test_rows": int(len(test_idx)),
        "n_train_combos": int(len(np.unique(combo_ids[train_idx]))),
        "n_test_combos": len(test_combo_ids),
        "test_combos": [combination_hazards(knowledge, c) for c in test_combo_ids],
    })
    object.__setattr__(model, "metrics", metrics)
    say(f"{env}: held-out accuracy {metrics['accuracy']:.4f}")
    return model, metrics


# --------------------------------------------------------------------------- model card


def _fmt(value: float | None, digits: int = 3) -> str:
    return "n/a" if value is None else f"{value:.{digits}f}"


def save_confusion_png(
    model: RmaumModel, metrics: Mapping[str, Any], path: str | os.PathLike[str]
) -> Path:
    """Write the held-out confusion matrix of ``metrics`` as a PNG (matplotlib, Agg)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: PLC0415
    from matplotlib.figure import Figure  # noqa: PLC0415

    cm = metrics["confusion_matrix"]
    labels, matrix = list(cm["labels"]), np.asarray(cm["matrix"], dtype=int)
    size = 2.2 + 0.9 * len(labels)
    fig = Figure(figsize=(size + 1.5, size), dpi=100)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    image = ax.imshow(matrix, cmap="Blues")
    fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04)
    ax.set_xticks(range(len(labels)), labels=labels, rotation=45, ha="right", fontsize=8)
    ax.set_yticks(range(len(labels)), labels=labels, fontsize=8)
    ax.set_xlabel("predicted action")
    ax.set_ylabel("label-rule action")
    ax.set_title(f"RMAUM {model.environment}: held-out confusion matrix\n"
                 f"accuracy {metrics['accuracy']:.3f}", fontsize=10)
    top = matrix.max() if matrix.size else 0
    for i in range(matrix.shape[0]):
        for j in range(matrix.shape[1]):
            ax.text(j, i, str(matrix[i, j]), ha="center", va="center", fontsize=8,
                    color="white" if top and matrix[i, j] > top / 2 else "black")
    fig.tight_layout()
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(target, format="png")
    return target


def model_card(
    model: RmaumModel,
    metrics: Mapping[str, Any] | None = None,
    *,
    confusion_png: str | None = None,
    command: str | None = None,
) -> str:
    """Return the Markdown model card of ``model`` (metrics default to the model's own).

    ``confusion_png`` is the file name of the confusion-matrix image to embed (see
    :func:`save_confusion_png`); ``command`` the training command to print.
    """
    m = dict(model.metrics if metrics is None else metrics)
    k = model.knowledge
    t = model.training
    command = command or (f"hrrt train-rmaum --env {model.environment} --out models/rmaum "
                          f"--seed {model.seed}")
    lines = [
        f"# RMAUM model card: {model.environment}",
        "",
        f"Risk mitigating action-utility model of the **{model.environment}** environment "
        f"(robot `{model.robot}`): a multinomial logistic regression that maps the hazards "
        "present in a state to a utility for each mitigating action. Inference is plain numpy "
        "(standardise, dot product, softmax) from the JSON file.",
        "",
        "## Knowledge",
        "",
        f"Source: {k.source}",
        "",
        "| hazard | label | L | C | risk L×C/25 | consequence states "
        "| single-hazard mitigation |",
        "|---|---|---|---|---|---|---|",
    ]
    for h in k.hazards:
        lines.append(f"| `{h.name}` | {h.label} | {h.likelihood} | {h.consequence} | "
                     f"{h.risk:.2f} | {', '.join(h.consequence_states)} | `{h.mitigation}` |")
    lines += ["", "| mitigating action | autonomy |", "|---|---|"]
    lines += [f"| `{a.name}` | {a.autonomy:.1f} |" for a in k.actions]
    lines += [
        "",
        f"Default risk threshold R* = {model.risk_threshold:.2f} (risk of the least "
        "consequential hazard). Any present hazard, or a total risk 1 − ∏(1 − rᵢ) ≥ R*, "
        "is mitigated; otherwise the decision is `continue_task`. Unknown hazard names "
        "force the least autonomous action.",
        "",
        "## Data generation and label rule",
        "",
        f"- Every non-empty combination of the {len(k.hazards)} hazards "
        f"({t.get('n_combos', 2 ** len(k.hazards) - 1)} combinations), each once nominal "
        f"(confidence 1) plus {t.get('perturbations_per_combo', '?')} perturbed variants "
        "(likelihood nudged within ±1, clipped to 1..5; detector confidences drawn from "
        f"[0.5, 1]); {t.get('n_rows', '?')} rows, seed {model.seed}.",
        f"- Features: {FEATURE_LAYOUT}.",
        f"- Label rule: {LABEL_RULE}.",
        f"- Split by hazard combination, stratified by label: {m.get('n_test_combos', '?')} of "
        f"{t.get('n_combos', '?')} combinations held out (floor of "
        f"{t.get('test_fraction', '?')} × each class's combinations), so test states are "
        "never seen in training and every class keeps most of its combinations in training. "
        "A class with fewer than 1/test_fraction combinations is never held out (its "
        "held-out precision/recall read n/a or 0 support below).",
        f"- Model: StandardScaler + LogisticRegression (lbfgs, multinomial, C={t.get('C', '?')},"
        f" max_iter={t.get('max_iter', '?')}, tol={t.get('tol', '?')}, converged in "
        f"{t.get('n_iter', '?')} iterations).",
        "",
        "## Held-out evaluation (unseen hazard combinations)",
        "",
        f"- Accuracy: **{_fmt(m.get('accuracy'), 4)}** on {m.get('n_test_rows', '?')} rows "
        f"({m.get('n_test_combos', '?')} combinations); training accuracy "
        f"{_fmt(m.get('train_accuracy'), 4)} on {m.get('n_train_rows', '?')} rows "
        f"({m.get('n_train_combos', '?')} combinations).",
        f"- Brier score (multiclass, Σ over classes, range 0–2): "
        f"{_fmt(m.get('brier_score'), 4)}.",
        "",
        "| action | precision | recall | support |",
        "|---|---|---|---|",
    ]
    for c, row in m.get("per_class", {}).items():
        lines.append(f"| `{c}` | {_fmt(row.get('precision'))} | {_fmt(row.get('recall'))} | "
                     f"{row.get('support', 0)} |")
    cm = m.get("confusion_matrix")
    if cm:
        lines += ["", "Confusion matrix (rows: label-rule action, columns: predicted):", ""]
        lines.append("| true \\ predicted | " + " | ".join(f"`{c}`" for c in cm["labels"]) + " |")
        lines.append("|---" * (len(cm["labels"]) + 1) + "|")
        for c, row in zip(cm["labels"], cm["matrix"]):
            lines.append(f"| `{c}` | " + " | ".join(str(v) for v in row) + " |")
    if confusion_png:
        lines += ["", f"![Held-out confusion matrix]({confusion_png})"]
    lines += ["", "## Top features per action", "",
              "Largest positive coefficients (standardised features):", ""]
    for i, c in enumerate(model.classes):
        top = np.argsort(-model.coef[i])[:3]
        words = ", ".join(f"`{model.feature_names[j]}` ({model.coef[i, j]:+.2f})" for j in top)
        lines.append(f"- `{c}`: {words}")
    versions = ", ".join(f"{name} {v}" for name, v in model.versions.items())
    lines += [
        "",
        "## Reproduction",
        "",
        "```",
        command,
        "```",
        "",
        f"- Training data sha256: `{model.data_sha256}` ({DATA_HASH_OF}).",
        f"- Versions: {versions or 'unknown'}.",
        f"- Model file format: `{FORMAT}` version {FORMAT_VERSION} (JSON; no pickle).",
        "",
    ]
    return "\n".join(lines)
