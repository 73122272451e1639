"""Tests of the STRIPS PDDL export: every shipped model round-trips through pyperplan."""

from pathlib import Path

import pytest
import yaml

from hrrt.model import load_model, model_from_dict
from hrrt.pddl import (
    PddlError,
    atom,
    check_round_trip,
    export,
    export_domain,
    export_problem,
    ground,
    parse,
    plan,
    write_pddl,
)

REPO = Path(__file__).resolve().parents[3]
MODELS = REPO / "models" / "hrrt"
DATA = Path(__file__).resolve().parent / "data" / "models"


def _shipped_models():
    """Return every YAML file under models/hrrt that is a model (not a session or index)."""
    out = []
    for path in sorted(MODELS.glob("**/*.yaml")):
        head = yaml.safe_load(path.read_text())
        if isinstance(head, dict) and head.get("format") == "hrrt-model/1":
            out.append(path)
    return out


SHIPPED = _shipped_models()


def test_shipped_models_are_found():
    names = {p.relative_to(MODELS).as_posix() for p in SHIPPED}
    assert "lunar_habitat/M0.yaml" in names
    assert {"lunar_habitat/run/M1.yaml", "lunar_habitat/run/M2.yaml"} <= names


@pytest.mark.parametrize("path", SHIPPED + [DATA / "switches.yaml", DATA / "dial.yaml"],
                         ids=lambda p: p.relative_to(REPO).as_posix())
def test_every_model_round_trips_through_pyperplan(path):
    model = load_model(path)
    check_round_trip(model)  # parses, grounds, and matches every operator
    pddl = export(model)
    for name, problem in pddl.problems:
        task = ground(model, name)
        assert len(task.operators) <= len(model.actions)
        assert parse(pddl.domain, problem).name == f"{model.name}-{name}"


@pytest.mark.parametrize("path", [p for p in SHIPPED if "lunar_habitat" in p.parts],
                         ids=lambda p: p.name)
def test_plan_for_the_lunar_stowage(path):
    model = load_model(path)
    steps = plan(model)
    assert steps is not None
    assert steps[-1] == "finish_motion" and "place_sample" in steps
    assert steps.index("grasp_sample") < steps.index("place_sample")
    if model.action("check_workspace_clear") is not None:
        assert steps[0] == "check_workspace_clear"


def test_export_is_deterministic_and_strips_only():
    model = load_model(MODELS / "lunar_habitat" / "M0.yaml")
    domain = export_domain(model)
    assert domain == export_domain(load_model(MODELS / "lunar_habitat" / "M0.yaml"))
    assert "(:requirements :strips)" in domain
    assert ":parameters ()" in domain and "?" not in domain
    assert "(not-astronaut_in_workspace)" in domain and "(arm_pose-is-at_sample)" in domain
    assert "(or " not in domain and "(when " not in domain
    problem = export_problem(model)
    assert "(not-arm_moving)" in problem and "(sample-is-at_site)" in problem
    assert atom("f", True) == "f" and atom("f", False) == "not-f" and atom("g", "v") == "g-is-v"


def test_committed_pddl_matches_the_export():
    run = MODELS / "lunar_habitat" / "run"
    for yaml_path in sorted(run.glob("M*.yaml")):
        model = load_model(yaml_path)
        pddl = export(model)
        stem = yaml_path.name[:-len(".yaml")]
        assert (run / f"{stem}.domain.pddl").read_text() == pddl.domain
        for name, text in pddl.problems:
            assert (run / f"{stem}.problem.{name}.pddl").read_text() == text


def test_write_pddl_and_unsolvable_goal(tmp_path):
    model = load_model(DATA / "dial.yaml")
    paths = write_pddl(model, tmp_path, "dial")
    assert [p.name for p in paths] == ["dial.domain.pddl", "dial.problem.start.pddl",
                                       "dial.problem.hot.pddl"]
    assert plan(model, "start") == ["up_low", "up_mid"]
    assert plan(model, "hot") == []
    stuck = model_from_dict({
        "format": "hrrt-model/1", "name": "stuck", "facts": ["a", "b"],
        "initial": [{"name": "s"}], "goal": {"b": True},
        "actions": [{"name": "go", "pre": {"a": True}, "add": ["b"]}],
    })
    check_round_trip(stuck)  # pyperplan drops `go`: its static precondition is false
    assert plan(stuck) is None
    with pytest.raises(PddlError, match="no initial state 'nope'"):
        export_problem(model, "nope")
    with pytest.raises(PddlError, match="unknown pyperplan search"):
        plan(model, search="magic")


def test_parse_error_is_a_pddl_error():
    with pytest.raises(PddlError, match="cannot parse"):
        parse("(define (domain x", "(define (problem y)")
