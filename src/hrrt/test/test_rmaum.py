"""Tests of the RMAUM: label rule, dataset, training, JSON model and decisions."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hrrt.rmaum import (
    CONTINUE_ACTION,
    Decision,
    ModelLoadError,
    RmaumModel,
    feature_names,
    generate_dataset,
    label_for,
    model_card,
    split_by_combination,
    train,
)

HUMAN = "human_enters_workspace"
FALLS = "object_falls"
NAV = "robot_navigation_object_collision"
MANIP = "robot_manipulation_object_collision"
INHAND = "robot_inhand_manipulation_object_collision"
MAP = "environment_map_collision"


# --------------------------------------------------------------------------- label rule

@pytest.mark.parametrize(
    ("present", "expected"),
    [
        ([HUMAN], "abort_task"),
        ([HUMAN, FALLS], "abort_task"),
        ([FALLS], "ask_human_intervention_to_proceed"),
        ([NAV, MANIP], "teleoperated_manipulation"),
        ([NAV], "teleoperated_navigation"),
        ([NAV, MAP], "teleoperated_navigation"),
        ([MAP], "supervised_autonomy_backup_navigation"),
        ([INHAND, MAP, NAV], "teleoperated_manipulation"),
        ([HUMAN, FALLS, NAV, MANIP, INHAND, MAP], "abort_task"),
    ],
)
def test_label_rule_lunar(lunar, present, expected):
    assert label_for(lunar, present) == expected


@pytest.mark.parametrize(
    ("present", "expected"),
    [
        ([HUMAN], "lower_joint_velocities_torques"),
        ([HUMAN, INHAND], "teleoperated_manipulation"),
        ([HUMAN, MANIP], "shared_autonomy_manipulation"),
        ([MANIP, NAV], "shared_autonomy_navigation"),
        ([HUMAN, FALLS], "ask_human_intervention_to_proceed"),
        ([NAV, MAP], "supervised_autonomy_backup_navigation"),
    ],
)
def test_label_rule_household(household, present, expected):
    assert label_for(household, present) == expected


def test_label_rule_rejects_bad_input(lunar):
    with pytest.raises(ValueError, match="gas_leak"):
        label_for(lunar, ["gas_leak"])
    with pytest.raises(ValueError):
        label_for(lunar, [])
    with pytest.raises(TypeError):
        label_for(lunar, HUMAN)


# --------------------------------------------------------------------------- dataset

def test_feature_layout(lunar):
    names = feature_names(lunar)
    assert names[:3] == [f"present:{HUMAN}", f"risk:{HUMAN}", f"autonomy:{HUMAN}"]
    assert names[-3:] == ["total_risk", "max_consequence", "n_present"]
    assert len(names) == 3 * len(lunar.hazards) + 3


def test_generate_dataset_is_deterministic_and_complete(knowledge):
    X, y, combos, names = generate_dataset(knowledge, seed=3, perturbations_per_combo=4)
    X2, y2, combos2, _ = generate_dataset(knowledge, seed=3, perturbations_per_combo=4)
    n_combos = 2 ** len(knowledge.hazards) - 1
    assert X.shape == (n_combos * 5, len(names))
    assert np.array_equal(X, X2) and np.array_equal(y, y2) and np.array_equal(combos, combos2)
    assert sorted(set(combos.tolist())) == list(range(1, n_combos + 1))
    X3, _, _, _ = generate_dataset(knowledge, seed=4, perturbations_per_combo=4)
    assert not np.array_equal(X, X3)
    present = X[:, [names.index(f"present:{h}") for h in knowledge.hazard_names]]
    # Present hazards have confidence in [0.5, 1]; the nominal row of each combo has 1.
    assert np.all((present == 0) | ((present >= 0.5) & (present <= 1.0)))
    assert np.all(X[:, names.index("n_present")] == (present > 0).sum(axis=1))
    # Perturbed likelihoods stay within +-1 of the table and inside 1..5.
    for i, h in enumerate(knowledge.hazards):
        conf = X[:, names.index(f"present:{h.name}")]
        on = conf > 0
        likelihood = X[on, names.index(f"risk:{h.name}")] * 25 / (conf[on] * h.consequence)
        assert np.all(np.abs(likelihood - h.likelihood) <= 1 + 1e-9)
        assert np.all((likelihood >= 1 - 1e-9) & (likelihood <= 5 + 1e-9))


def test_split_holds_out_whole_combinations(knowledge):
    X, y, combos, _ = generate_dataset(knowledge, seed=0, perturbations_per_combo=2)
    train_idx, test_idx = split_by_combination(y, combos, seed=0)
    assert set(combos[train_idx]).isdisjoint(set(combos[test_idx]))
    assert len(train_idx) + len(test_idx) == len(y)
    assert set(y[train_idx]) == set(y)
    assert 0.15 <= len(set(combos[test_idx])) / len(set(combos)) <= 0.3


# --------------------------------------------------------------------------- training

@pytest.fixture(scope="module")
def small(lunar):
    """Train a small lunar model (2 perturbations per combination)."""
    return train(lunar, seed=1, perturbations_per_combo=2)


def test_json_reproduces_sklearn_predict_proba(small, lunar, tmp_path):
    model, _ = small
    X, y, combos, _ = generate_dataset(lunar, seed=1, perturbations_per_combo=2)
    _, test_idx = split_by_combination(y, combos, seed=1)
    reference = model.estimator.predict_proba(X[test_idx])
    assert list(model.estimator.classes_) == list(model.classes)
    loaded = RmaumModel.load(model.to_json(tmp_path / "small.json"))
    assert loaded.estimator is None
    np.testing.assert_allclose(loaded.predict_proba(X[test_idx]), reference, rtol=0, atol=1e-9)
    np.testing.assert_allclose(model.predict_proba(X[test_idx]), reference, rtol=0, atol=1e-9)


def test_saved_json_contents(small, tmp_path):
    model, metrics = small
    data = json.loads(model.to_json(tmp_path / "m.json").read_text())
    assert data["format_version"] == 1
    assert (data["environment"], data["robot"]) == ("lunar_habitat", "imetro")
    # the six published hazards plus false_workspace_clear, found by red-teaming
    assert len(data["knowledge"]["hazards"]) == 7 and len(data["knowledge"]["actions"]) == 5
    assert data["risk_threshold"] == pytest.approx(0.32)
    assert len(data["data_sha256"]) == 64
    assert set(data["versions"]) >= {"python", "numpy", "sklearn"}
    assert data["metrics"]["accuracy"] == metrics["accuracy"]
    assert data["seed"] == 1
    assert set(data["scaler"]) == {"mean", "scale"}


def test_training_is_deterministic(lunar, small):
    again, _ = train(lunar, seed=1, perturbations_per_combo=2)
    assert again.data_sha256 == small[0].data_sha256
    np.testing.assert_array_equal(again.coef, small[0].coef)


def test_metrics_keys(small):
    _, metrics = small
    for key in ("accuracy", "brier_score", "per_class", "confusion_matrix", "n_train_rows",
                "n_test_rows", "n_train_combos", "n_test_combos"):
        assert key in metrics
    cm = np.array(metrics["confusion_matrix"]["matrix"])
    assert cm.sum() == metrics["n_test_rows"]
    assert 0.0 <= metrics["brier_score"] <= 2.0


def test_held_out_accuracy_on_unseen_combinations(trained):
    _, metrics = trained
    assert metrics["n_test_combos"] >= 10
    assert metrics["accuracy"] >= 0.98


def test_inference_does_not_import_sklearn(small, tmp_path):
    path = small[0].to_json(tmp_path / "m.json")
    code = (
        "import sys\n"
        "from hrrt.rmaum import RmaumModel\n"
        f"m = RmaumModel.load({str(path)!r})\n"
        "d = m.decide({'human_enters_workspace': 1.0})\n"
        "assert 'sklearn' not in sys.modules, 'sklearn imported'\n"
        "print(d.action)\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            env=_child_env(), check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "abort_task"


def _child_env():
    import os
    from pathlib import Path

    env = dict(os.environ)
    src = str(Path(__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join(p for p in (src, env.get("PYTHONPATH")) if p)
    return env


# --------------------------------------------------------------------------- load errors

@pytest.fixture
def saved(small, tmp_path):
    """Return (path, data) of a freshly saved small model."""
    path = small[0].to_json(tmp_path / "model.json")
    return path, json.loads(path.read_text())


def _rewrite(path, data):
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_load_missing_file(tmp_path):
    with pytest.raises(ModelLoadError, match="not found"):
        RmaumModel.load(tmp_path / "nope.json")


@pytest.mark.parametrize("keep", [0.0, 0.3, 0.9])
def test_load_truncated_json(saved, keep):
    path, _ = saved
    text = path.read_text()
    path.write_text(text[: int(len(text) * keep)])
    with pytest.raises(ModelLoadError, match="not valid JSON"):
        RmaumModel.load(path)


def test_load_binary_garbage(saved):
    path, _ = saved
    path.write_bytes(b"\x80\x04\x95 pickle?")
    with pytest.raises(ModelLoadError, match="cannot read|not valid JSON"):
        RmaumModel.load(path)


def _drop_first_feature(d):
    d["feature_names"] = d["feature_names"][1:]


def _rename_feature(d):
    d["feature_names"][0] = "present:alien_invasion"


def _extra_class(d):
    d["classes"][0] = "fly_away"


def _short_coef_row(d):
    d["coef"][1] = d["coef"][1][:-1]


def _missing_coef_row(d):
    d["coef"] = d["coef"][:-1]


def _nan_coef(d):
    d["coef"][0][0] = float("nan")


def _inf_intercept(d):
    d["intercept"][0] = float("inf")


def _string_coef(d):
    d["coef"][0][0] = "1.0"


def _bad_version(d):
    d["format_version"] = 99


def _bad_knowledge(d):
    d["knowledge"]["hazards"][0]["likelihood"] = 9


def _wrong_env(d):
    d["environment"] = "household"


def _no_coef(d):
    del d["coef"]


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (_drop_first_feature, "feature_names do not match"),
        (_rename_feature, "feature_names do not match"),
        (_extra_class, "not mitigating actions"),
        (_short_coef_row, "shape mismatch in coef"),
        (_missing_coef_row, "shape mismatch in coef"),
        (_nan_coef, "NaN or infinite"),
        (_inf_intercept, "NaN or infinite"),
        (_string_coef, "numbers only"),
        (_bad_version, "format_version 99"),
        (_bad_knowledge, r"hazards\[0\]\.likelihood"),
        (_wrong_env, "does not match"),
        (_no_coef, "missing field.*coef"),
    ],
)
def test_load_rejects_mismatched_json(saved, mutate, message):
    path, data = saved
    mutate(data)
    with pytest.raises(ModelLoadError, match=message):
        RmaumModel.load(_rewrite(path, data))


def test_load_error_is_value_error(tmp_path):
    assert issubclass(ModelLoadError, ValueError)


# --------------------------------------------------------------------------- decide

def test_decide_no_hazard_continues(lunar_model):
    decision = lunar_model.decide({})
    assert isinstance(decision, Decision)
    assert decision.action == CONTINUE_ACTION
    assert decision.mitigate is False
    assert decision.autonomy_level == 1.0
    assert decision.total_risk == 0.0
    assert decision.hazard_risks == {}
    assert decision.risk_threshold == pytest.approx(0.32)
    assert decision.unknown_hazards == ()
    assert lunar_model.decide({HUMAN: 0.0, FALLS: 0.0}).action == CONTINUE_ACTION


def test_decide_astronaut_aborts(lunar_model):
    decision = lunar_model.decide({HUMAN: 0.9})
    assert decision.action == "abort_task"
    assert decision.mitigate is True
    assert decision.autonomy_level == 0.0
    assert decision.hazard_risks == {HUMAN: pytest.approx(0.2)}
    assert "Astronaut entered the workspace" in decision.explanation
    assert "1×5/25" in decision.explanation and "abort_task" in decision.explanation
    assert list(decision.utilities) == list(lunar_model.knowledge.action_names)
    assert sum(decision.utilities.values()) == pytest.approx(1.0)
    assert max(decision.utilities, key=decision.utilities.get) == "abort_task"


@pytest.mark.parametrize(
    ("state", "expected"),
    [
        ({HUMAN: 1.0, FALLS: 0.8}, "abort_task"),
        ({FALLS: 1.0}, "ask_human_intervention_to_proceed"),
        ({NAV: 0.7, MANIP: 1.0}, "teleoperated_manipulation"),
        ({MAP: 1.0}, "supervised_autonomy_backup_navigation"),
    ],
)
def test_decide_lunar_cases(lunar_model, state, expected):
    assert lunar_model.decide(state).action == expected


@pytest.mark.parametrize(
    ("state", "expected"),
    [
        ({HUMAN: 1.0}, "lower_joint_velocities_torques"),
        ({HUMAN: 1.0, INHAND: 1.0}, "teleoperated_manipulation"),
        ({FALLS: 0.6}, "ask_human_intervention_to_proceed"),
    ],
)
def test_decide_household_cases(household_model, state, expected):
    assert household_model.decide(state).action == expected


def test_decide_unknown_hazard_is_conservative(household_model):
    decision = household_model.decide({"gas_leak": 0.4, MANIP: 1.0})
    assert decision.action == "ask_human_intervention_to_proceed"  # lowest autonomy (0.0)
    assert decision.mitigate is True
    assert decision.autonomy_level == 0.0
    assert decision.unknown_hazards == ("gas_leak",)
    assert decision.hazard_risks["gas_leak"] == pytest.approx(1.0)  # max L 5 x C 5
    assert "gas_leak" in decision.explanation


def test_decide_total_risk_and_threshold(lunar_model):
    decision = lunar_model.decide({HUMAN: 1.0, FALLS: 1.0}, risk_threshold=0.5)
    assert decision.total_risk == pytest.approx(1 - 0.8 * 0.68)
    assert decision.risk_threshold == 0.5
    forced = lunar_model.decide({}, risk_threshold=0.0)
    assert forced.mitigate is True and forced.action != CONTINUE_ACTION


@pytest.mark.parametrize(
    ("state", "error"),
    [
        ({HUMAN: 1.5}, ValueError),
        ({HUMAN: -0.1}, ValueError),
        ({HUMAN: math.nan}, ValueError),
        ({HUMAN: "high"}, TypeError),
        ({1: 0.5}, TypeError),
        ([HUMAN], TypeError),
    ],
)
def test_decide_rejects_bad_confidences(lunar_model, state, error):
    with pytest.raises(error):
        lunar_model.decide(state)


@pytest.mark.parametrize("threshold", [-0.1, 1.1, math.inf])
def test_decide_rejects_bad_threshold(lunar_model, threshold):
    with pytest.raises(ValueError, match="risk_threshold"):
        lunar_model.decide({}, risk_threshold=threshold)


def test_decision_is_frozen(lunar_model):
    decision = lunar_model.decide({})
    with pytest.raises(AttributeError):
        decision.action = "abort_task"


def test_model_card(trained, tmp_path):
    model, metrics = trained
    card = model_card(model, metrics)
    assert card.startswith(f"# RMAUM model card: {model.environment}")
    for needle in ("Label rule", "Accuracy", "Brier", "| action | precision | recall",
                   "Confusion matrix", "Top features per action", "hrrt train-rmaum",
                   model.data_sha256, "sklearn"):
        assert needle in card


def test_trained_model_follows_label_rule_on_every_combination(trained):
    model, _ = trained
    k = model.knowledge
    for combo_id in range(1, 2 ** len(k.hazards)):
        present = [h.name for i, h in enumerate(k.hazards) if combo_id >> i & 1]
        assert model.decide({h: 1.0 for h in present}).action == label_for(k, present), present


SHIPPED = Path(__file__).resolve().parents[3] / "models" / "rmaum"


@pytest.mark.skipif(not SHIPPED.is_dir(), reason="shipped models/rmaum not in this checkout")
@pytest.mark.parametrize("env", ["lunar_habitat", "household"])
def test_shipped_model_loads_and_matches_knowledge(env):
    from hrrt.knowledge import load_environment

    model = RmaumModel.load(SHIPPED / f"{env}.json")
    assert model.knowledge == load_environment(env)
    assert model.metrics["accuracy"] >= 0.98
    assert (SHIPPED / f"{env}.md").is_file() and (SHIPPED / f"{env}_confusion.png").is_file()
    for combo_id in range(1, 2 ** len(model.knowledge.hazards)):
        present = [h.name for i, h in enumerate(model.knowledge.hazards) if combo_id >> i & 1]
        assert model.decide({h: 1.0 for h in present}).action == label_for(
            model.knowledge, present)
