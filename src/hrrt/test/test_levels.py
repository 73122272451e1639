"""Tests of HRRT levels 2 and 3 on small models with known answers."""

from pathlib import Path

import pytest

from hrrt.levels import (
    findings,
    hrrt2,
    hrrt2_report,
    hrrt3,
    hrrt3_report,
    partial_transitions,
)
from hrrt.model import load_model, model_from_dict
from hrrt.statespace import StateSpace

DATA = Path(__file__).resolve().parent / "data" / "models"
REPO = Path(__file__).resolve().parents[3]
M0 = REPO / "models" / "hrrt" / "lunar_habitat" / "M0.yaml"


@pytest.fixture(scope="module")
def switches():
    return load_model(DATA / "switches.yaml")


@pytest.fixture(scope="module")
def dial():
    return load_model(DATA / "dial.yaml")


@pytest.fixture(scope="module")
def m0():
    return load_model(M0)


def test_hrrt2_switches_counts(switches):
    r = hrrt2(switches)
    assert (r.n_initial, r.n_states, r.n_possibilities) == (1, 4, 5)
    assert dict(r.per_action) == {"set_a": 2, "clear_a": 2, "set_b": 1, "never": 0}
    assert r.never_applies == ("never",)
    assert r.n_unsafe_states == 1 and r.n_entering == 2
    assert [(e.unsafe, e.action, e.count) for e in r.entering] == [
        ("both", "set_a", 1), ("both", "set_b", 1)]
    example = r.entering[1].example
    assert r.space.format_state(example.source) == "{a}"
    assert r.space.format_state(example.target) == "{a, b, d}"
    assert not r.truncated and r.unsafe_initial == ()


def test_hrrt2_partial_transitions(switches):
    partial = {p.action: p for p in partial_transitions(switches)}
    assert partial["set_b"].must_enter == ("both",) and partial["set_b"].may_enter == ()
    assert partial["set_b"].post == (("a", True), ("b", True), ("d", True))
    assert partial["set_a"].may_enter == ("both",) and partial["set_a"].must_enter == ()
    assert partial["never"].may_enter == ("both",)
    assert partial["clear_a"].must_enter == partial["clear_a"].may_enter == ()
    assert hrrt2(switches).partial == tuple(partial.values())


def test_hrrt2_groups_and_unsafe_initial_state(dial):
    r = hrrt2(dial)
    assert (r.n_initial, r.n_states, r.n_possibilities) == (2, 3, 3)
    assert r.unsafe_initial == (("hot", "too_high"),)
    assert [(e.action, e.count) for e in r.entering] == [("up_mid", 1)]
    assert r.space.n_bits == 2  # three values in a two-bit field
    kinds = [f.id for f in findings(dial, r, hrrt3(dial, r))]
    assert kinds[:2] == ["unsafe_initial_state:hot:too_high", "enters_unsafe:too_high"]


def test_hrrt2_lunar_m0_counts(m0):
    r = hrrt2(m0)
    assert (r.n_states, r.n_possibilities, r.n_unsafe_states, r.n_entering) == (22, 42, 4, 8)
    assert dict(r.per_action) == {
        "approach_sample": 2, "finish_motion": 8, "grasp_sample": 2, "lift_sample": 2,
        "move_to_container": 2, "place_sample": 2, "retreat": 2, "astronaut_enters": 11,
        "astronaut_leaves": 11}
    assert {e.action: e.count for e in r.entering} == {
        "approach_sample": 1, "lift_sample": 1, "move_to_container": 1, "retreat": 1,
        "astronaut_enters": 4}
    assert r.never_applies == ()


def test_hrrt2_bound_truncates():
    facts = [f"f{i}" for i in range(6)]
    m = model_from_dict({
        "format": "hrrt-model/1", "name": "six", "facts": facts,
        "initial": [{"name": "zero"}],
        "actions": [{"name": f"set_{f}", "pre": {f: False}, "add": [f]} for f in facts],
    })
    full = hrrt2(m)
    assert (full.n_states, full.n_possibilities, full.truncated) == (64, 192, False)
    small = hrrt2(m, bound=10)
    assert small.truncated and small.n_states == 10
    with pytest.raises(ValueError, match="bound"):
        hrrt2(m, bound=0)


def test_hrrt2_matches_pyperplan_state_space(switches, dial, m0):
    from hrrt.pddl import ground

    for model in (switches, dial, m0):
        r = hrrt2(model)
        states, edges = set(), 0
        for init in model.initial:
            task = ground(model, init)
            frontier = [task.initial_state]
            seen = {task.initial_state}
            while frontier:
                s = frontier.pop()
                for op in task.operators:
                    if op.applicable(s):
                        edges += 1
                        t = op.apply(s)
                        if t not in seen:
                            seen.add(t)
                            frontier.append(t)
            states |= seen
        if len(model.initial) == 1:
            assert edges == r.n_possibilities, model.name
        assert len(states) == r.n_states, model.name


def test_hrrt3_switches_flags(switches):
    r3 = hrrt3(switches)
    assert [name for name, _, _ in r3.assumptions] == ["set_a", "clear_a", "set_b", "never"]
    assert r3.assumptions[2][1] == (("a", True), ("b", False))
    assert r3.assumptions[2][2] == (("b", True), ("d", True))
    assert [f.subject for f in r3.flagged("unsatisfied_precondition")] == ["never:c=true"]
    assert [f.subject for f in r3.flagged("unused_postcondition")] == ["set_b:d=true"]
    assert [f.subject for f in r3.flagged("unchecked_safety_change")] == [
        "set_a:a=true:both", "set_b:b=true:both", "never:b=true:both"]


def test_hrrt3_lunar_m0_flags(m0):
    r3 = hrrt3(m0)
    assert [f.subject for f in r3.flags] == [
        "grasp_sample:gripper=closed",
        "approach_sample:arm_moving=true:arm_moving_near_astronaut",
        "lift_sample:arm_moving=true:arm_moving_near_astronaut",
        "move_to_container:arm_moving=true:arm_moving_near_astronaut",
        "retreat:arm_moving=true:arm_moving_near_astronaut",
        "astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut",
    ]
    flag = r3.flagged("unchecked_safety_change")[0]
    assert flag.fields["check_var"] == "astronaut_in_workspace"
    assert flag.fields["check_value"] is False
    assert "without checking astronaut_in_workspace first" in flag.summary


def _guarded(**extra_actions):
    actions = [
        {"name": "start", "pre": {"moving": False, "person": False}, "add": ["moving"]},
        {"name": "stop", "pre": {"moving": True}, "delete": ["moving"]},
    ]
    actions += list(extra_actions.values())
    return model_from_dict({
        "format": "hrrt-model/1", "name": "guarded", "facts": ["moving", "person", "ok"],
        "initial": [{"name": "s"}], "actions": actions,
        "unsafe": [{"name": "danger", "when": {"moving": True, "person": True}}],
    })


def test_hrrt3_check_by_precondition_and_by_validation():
    m = _guarded()
    subjects = [f.subject for f in hrrt3(m).flagged("unchecked_safety_change")]
    assert subjects == []  # start excludes person=true by its precondition
    m = _guarded(go={"name": "go", "pre": {"moving": False, "ok": True}, "add": ["moving"]})
    assert [f.subject for f in hrrt3(m).flagged("unchecked_safety_change")] == [
        "go:moving=true:danger"]
    m = _guarded(
        check={"name": "check", "kind": "validation", "checks": ["person"],
               "pre": {"person": False}, "add": ["ok"]},
        go={"name": "go", "pre": {"moving": False, "ok": True}, "add": ["moving"]})
    assert hrrt3(m).flagged("unchecked_safety_change") == ()


def test_hrrt3_jointly_unsatisfiable_precondition():
    m = model_from_dict({
        "format": "hrrt-model/1", "name": "xor", "facts": ["x", "y", "z"],
        "initial": [{"name": "s"}],
        "actions": [
            {"name": "make_x", "pre": {"x": False, "y": False}, "add": ["x"]},
            {"name": "make_y", "pre": {"x": False, "y": False}, "add": ["y"]},
            {"name": "both", "pre": {"x": True, "y": True}, "add": ["z"]},
        ],
        "goal": {"z": True},
    })
    r2 = hrrt2(m)
    assert r2.never_applies == ("both",)
    assert [f.subject for f in hrrt3(m, r2).flagged("unsatisfied_precondition")] == [
        "both:jointly"]


def test_findings_order_and_reports(switches, m0):
    r2 = hrrt2(switches)
    r3 = hrrt3(switches, r2)
    ids = [f.id for f in findings(switches, r2, r3)]
    assert ids == [
        "enters_unsafe:both", "must_enter_unsafe:set_b:both", "never_applies:never",
        "unsatisfied_precondition:never:c=true", "unused_postcondition:set_b:d=true",
        "unchecked_safety_change:set_a:a=true:both", "unchecked_safety_change:set_b:b=true:both",
        "unchecked_safety_change:never:b=true:both"]
    text = hrrt2_report(switches, r2)
    assert "| reachable states | 4 |" in text and "| possibilities (s, a, s') | 5 |" in text
    assert "- never: needs {c}" in text
    text3 = hrrt3_report(m0, hrrt3(m0))
    assert "## Safety-relevant changes without a check before them (5)" in text3
    assert "| grasp_sample | {arm_pose=at_sample, not arm_moving, gripper=open, sample=at_site}" \
        in text3


def test_statespace_encoding(dial, m0):
    space = StateSpace(m0)
    state = space.initial_states()[0]
    assert space.decode(state)["arm_pose"] == "safe_pose"
    assert space.encode(space.decode(state)) == state
    approach = space.actions[0]
    assert approach.applicable(state) is True  # M0 has no workspace check yet
    assert space.actions[1].applicable(state) is False  # finish_motion: the arm is still
    assert space.format_change(state, approach.apply(state)) == "arm_moving, arm_pose=at_sample"
