"""The decision's hot path must compute exactly what the documented model computes.

``RmaumModel.decide`` and ``utilities`` use per-model constants and plain floats; these
tests compare them, over many random states, with a straightforward reference: the
documented encoder (``encode_state``), the numpy ``predict_proba``, scikit-learn's own
``predict_proba`` of a freshly trained pipeline, and the decision and explanation rules
written out in full below.
"""
import math
import random
from pathlib import Path

import numpy as np
import pytest

from hrrt.rmaum import (
    CONTINUE_ACTION,
    Decision,
    RmaumModel,
    _feature_words,
    encode_state,
)
from hrrt.risk import total_risk

MODELS = Path(__file__).resolve().parents[3] / 'models' / 'rmaum'
ENVIRONMENTS = ['lunar_habitat', 'household']


@pytest.fixture(scope='module', params=ENVIRONMENTS)
def shipped(request):
    """Return the shipped model of each environment."""
    return RmaumModel.load(MODELS / f'{request.param}.json')


def reference_decide(model: RmaumModel, confidences: dict, risk_threshold=None) -> Decision:
    """Return the decision of the documented rules, computed the plain way (numpy path)."""
    k = model.knowledge
    conf = {n: float(c) for n, c in confidences.items()}
    threshold = model.risk_threshold if risk_threshold is None else float(risk_threshold)
    known = {n: c for n, c in conf.items() if n in k.hazard_names}
    unknown = tuple(n for n in conf if n not in k.hazard_names)
    present = [h for h in k.hazards if known.get(h.name, 0.0) > 0.0]
    worst_l = k.max_likelihood
    hazard_risks = {h.name: h.risk for h in present}
    hazard_risks.update({n: worst_l * 5 / 25.0 for n in unknown})
    state_risk = total_risk(hazard_risks.values())
    x = encode_state(k, known)
    z = (x - model.scaler_mean) / model.scaler_scale
    by_class = dict(zip(model.classes, model.predict_proba(x).tolist()))
    utilities = {a: float(by_class.get(a, 0.0)) for a in k.action_names}
    rating = [f"{h.label} (risk {h.likelihood}×{h.consequence}/25 = {h.risk:.2f})"
              for h in present]
    if unknown:
        forced = k.least_autonomous()
        text = (f"Unknown hazard {', '.join(repr(n) for n in unknown)} (treated as risk "
                f"{worst_l}×5/25 = {worst_l * 5 / 25.0:.2f}) forces the least autonomous "
                f"action {forced.name}")
        if rating:
            text += f"; also present: {', '.join(rating)}"
        text += f"; total risk {state_risk:.2f} (R* {threshold:.2f})."
        return Decision(forced.name, True, forced.autonomy, utilities, hazard_risks,
                        state_risk, threshold, text, unknown)
    if not present and state_risk < threshold:
        text = (f"No hazard present and total risk {state_risk:.2f} < R* "
                f"{threshold:.2f}: {CONTINUE_ACTION}.")
        return Decision(CONTINUE_ACTION, False, 1.0, utilities, hazard_risks, state_risk,
                        threshold, text, ())
    order = list(utilities)
    best = max(order, key=lambda a: (utilities[a], order.index(a)))
    if present:
        why = (f"{' and '.join(rating)}; total risk {state_risk:.2f} (R* {threshold:.2f}; "
               "any present hazard is mitigated)")
    else:
        why = f"No hazard present but total risk {state_risk:.2f} ≥ R* {threshold:.2f}"
    text = f"{why}; {best} has the highest utility ({utilities[best]:.2f})"
    if best in model.classes:
        contrib = model.coef[model.classes.index(best)] * z
        top = np.argsort(-contrib, kind="stable")[:3]
        words = [f"{_feature_words(model.feature_names[i], float(x[i]))} "
                 f"({float(contrib[i]):+.2f})" for i in top]
        text += f"; largest contributions: {', '.join(words)}"
    text += "."
    return Decision(best, True, k.action(best).autonomy, utilities, hazard_risks, state_risk,
                    threshold, text, ())


def random_states(model: RmaumModel, n: int, seed: int):
    """Yield (confidences, risk_threshold) covering every branch of a decision."""
    rng = random.Random(seed)
    names = list(model.knowledge.hazard_names)
    for _ in range(n):
        state = {}
        for name in rng.sample(names, len(names)):  # random insertion order
            if rng.random() < 0.45:
                state[name] = rng.choice([1.0, 0.0, rng.uniform(0.5, 1.0),
                                          rng.uniform(0.0, 1.0), 1e-9])
        if rng.random() < 0.08:
            state[rng.choice(['gas_leak', 'meteor', 'zz'])] = rng.uniform(0.0, 1.0)
        if rng.random() < 0.05:  # ints and numpy floats are valid confidences too
            state[rng.choice(names)] = rng.choice([1, 0, np.float64(0.75), np.float32(0.5)])
        threshold = rng.choice([None, None, None, 0.0, 1.0, rng.uniform(0.0, 1.0)])
        yield state, threshold


def test_decisions_and_explanations_match_the_reference(shipped):
    seen = set()
    for state, threshold in random_states(shipped, 3000, seed=7):
        got = shipped.decide(state, threshold)
        want = reference_decide(shipped, state, threshold)
        assert got.action == want.action, state
        assert (got.mitigate, got.autonomy_level) == (want.mitigate, want.autonomy_level)
        assert list(got.utilities) == list(want.utilities)
        for a in want.utilities:
            assert got.utilities[a] == pytest.approx(want.utilities[a], abs=1e-12), (state, a)
        assert got.hazard_risks == want.hazard_risks
        assert list(got.hazard_risks) == list(want.hazard_risks)
        assert got.total_risk == want.total_risk
        assert got.risk_threshold == want.risk_threshold
        assert got.unknown_hazards == want.unknown_hazards
        assert got.explanation == want.explanation, state
        assert got.to_dict().keys() == want.to_dict().keys()
        seen.add((got.mitigate, bool(got.unknown_hazards), 'contributions' in got.explanation))
    assert seen >= {(False, False, False), (True, True, False), (True, False, True)}


def test_utilities_match_predict_proba_of_the_encoded_state(shipped):
    for state, _ in random_states(shipped, 2000, seed=3):
        known = {n: c for n, c in state.items() if n in shipped.knowledge.hazard_names}
        reference = shipped.predict_proba(encode_state(shipped.knowledge, known))
        got = shipped.utilities(known)
        assert list(got) == list(shipped.knowledge.action_names)
        fast = [got[c] for c in shipped.classes]
        np.testing.assert_allclose(fast, reference, rtol=0, atol=1e-12)
        assert math.fsum(got.values()) == pytest.approx(1.0, abs=1e-12)


def test_explanation_features_match_encode_state(shipped):
    for state, _ in random_states(shipped, 500, seed=5):
        known = {n: float(c) for n, c in state.items() if n in shipped.knowledge.hazard_names}
        x = encode_state(shipped.knowledge, known)
        np.testing.assert_allclose(shipped._state_features(known), x, rtol=0, atol=1e-12)


@pytest.mark.parametrize('env', ENVIRONMENTS)
def test_utilities_match_scikit_learn_predict_proba(env, _trained):
    model, _ = _trained(env)
    assert model.estimator is not None
    states = [s for s, _ in random_states(model, 1500, seed=11)]
    known = [{n: c for n, c in s.items() if n in model.knowledge.hazard_names} for s in states]
    X = np.vstack([encode_state(model.knowledge, s) for s in known])
    reference = model.estimator.predict_proba(X)
    classes = [str(c) for c in model.estimator.classes_]
    assert tuple(classes) == model.classes
    for row, state in zip(reference, known):
        got = model.utilities(state)
        np.testing.assert_allclose([got[c] for c in classes], row, rtol=0, atol=1e-9)
        decision = model.decide(state)
        if decision.mitigate and not decision.unknown_hazards:
            order = list(model.knowledge.action_names)
            full = {a: (row[classes.index(a)] if a in classes else 0.0) for a in order}
            best = max(order, key=lambda a: (full[a], order.index(a)))
            assert decision.action == best, state


@pytest.mark.parametrize(('state', 'error'), [
    ({'human_enters_workspace': 1.5}, ValueError),
    ({'human_enters_workspace': -0.0001}, ValueError),
    ({'human_enters_workspace': math.nan}, ValueError),
    ({'human_enters_workspace': math.inf}, ValueError),
    ({'human_enters_workspace': 0.5, 'object_falls': True}, TypeError),
    ({'human_enters_workspace': '0.5'}, TypeError),
    ({('human_enters_workspace',): 0.5}, TypeError),
    ([('human_enters_workspace', 0.5)], TypeError),
])
def test_bad_input_is_rejected_as_the_encoder_rejects_it(state, error):
    model = RmaumModel.load(MODELS / 'lunar_habitat.json')
    with pytest.raises(error) as expected:
        encode_state(model.knowledge, state)
    with pytest.raises(error) as got:
        model.decide(state)
    assert str(got.value) == str(expected.value)
    with pytest.raises(error) as got:
        model.utilities(state)
    assert str(got.value) == str(expected.value)


def test_a_mapping_that_is_not_a_dict_is_decided_like_its_dict(shipped):
    from types import MappingProxyType

    for state, threshold in random_states(shipped, 200, seed=13):
        assert shipped.decide(MappingProxyType(state), threshold) == \
            shipped.decide(dict(state), threshold)


def test_utilities_reject_an_unknown_hazard(shipped):
    with pytest.raises(ValueError, match="unknown hazard 'gas_leak'"):
        shipped.utilities({'gas_leak': 0.5})
    assert shipped.decide({'gas_leak': 0.5}).unknown_hazards == ('gas_leak',)
