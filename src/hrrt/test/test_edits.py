"""Tests of the structured model edits that blue-team answers turn into."""

from pathlib import Path

import pytest

from hrrt.edits import EDIT_KINDS, EditError, apply_edit, edit_from_dict
from hrrt.levels import hrrt2, hrrt3
from hrrt.model import HistoryEntry, load_model

REPO = Path(__file__).resolve().parents[3]
M0 = REPO / "models" / "hrrt" / "lunar_habitat" / "M0.yaml"


@pytest.fixture(scope="module")
def m0():
    return load_model(M0)


def test_add_and_modify_state(m0):
    m = apply_edit(m0, {"kind": "add_state", "name": "lights_on", "initial": True,
                        "doc": "Habitat lights."})
    assert m.fact("lights_on").doc == "Habitat lights."
    assert m.initial_assignment(m.initial[0])["lights_on"] is True
    m = apply_edit(m, {"kind": "add_state", "name": "mode", "values": ["auto", "manual"]})
    assert m.group("mode").values == ("auto", "manual")
    m = apply_edit(m, {"kind": "modify_state", "name": "sample", "add_values": ["lost"],
                       "initial": "at_site"})
    assert m.group("sample").values[-1] == "lost"
    with pytest.raises(EditError, match="is a fact, not a group"):
        apply_edit(m, {"kind": "modify_state", "name": "arm_moving", "add_values": ["x"]})
    with pytest.raises(EditError, match="duplicate state name 'arm_moving'"):
        apply_edit(m0, {"kind": "add_state", "name": "arm_moving"})


def test_modify_action(m0):
    m = apply_edit(m0, {"kind": "modify_action", "name": "lift_sample",
                        "pre": {"gripper": "closed"}})
    assert dict(m.action("lift_sample").pre)["gripper"] == "closed"
    m = apply_edit(m, {"kind": "modify_action", "name": "lift_sample",
                       "remove_pre": ["gripper"], "add": ["damage_robot"],
                       "remove_effects": ["arm_moving"], "doc": "Lift."})
    lift = m.action("lift_sample")
    assert "gripper" not in dict(lift.pre) and lift.add == ("damage_robot",)
    assert lift.doc == "Lift."
    with pytest.raises(EditError, match="unknown action 'fly'"):
        apply_edit(m0, {"kind": "modify_action", "name": "fly", "pre": {"arm_moving": False}})
    with pytest.raises(EditError, match="contradictory effect"):
        apply_edit(m0, {"kind": "modify_action", "name": "finish_motion", "add": ["arm_moving"]})
    with pytest.raises(EditError, match="undefined state 'speed'"):
        apply_edit(m0, {"kind": "modify_action", "name": "retreat", "pre": {"speed": True}})
    with pytest.raises(EditError, match="not in the precondition"):
        apply_edit(m0, {"kind": "modify_action", "name": "retreat", "remove_pre": ["sample"]})


def test_validation_action_guards_and_clears_the_flags(m0):
    m = apply_edit(m0, {"kind": "add_state", "name": "clear_verified"})
    m = apply_edit(m, {
        "kind": "add_validation_action",
        "action": {"name": "check_clear", "checks": ["astronaut_in_workspace"],
                   "pre": {"astronaut_in_workspace": False}, "add": ["clear_verified"]},
        "before": ["approach_sample", "lift_sample", "move_to_container", "retreat"]})
    check = m.action("check_clear")
    assert check.kind == "validation"
    for name in ("approach_sample", "lift_sample", "move_to_container", "retreat"):
        action = m.action(name)
        assert dict(action.pre)["clear_verified"] is True
        assert "clear_verified" in action.delete
    subjects = [f.subject for f in hrrt3(m).flagged("unchecked_safety_change")]
    assert subjects == ["astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut"]
    with pytest.raises(EditError, match="must add the fact they require"):
        apply_edit(m0, {"kind": "add_validation_action",
                        "action": {"name": "c", "checks": ["arm_moving"],
                                   "delete": ["damage_robot"]},
                        "before": ["retreat"]})
    with pytest.raises(EditError, match="must be validation"):
        apply_edit(m0, {"kind": "add_validation_action",
                        "action": {"name": "c", "kind": "task", "add": ["damage_robot"]}})


def test_contingency_unsafe_hazard_mitigation_knowledge(m0):
    m = apply_edit(m0, {"kind": "add_contingency", "action": {
        "name": "retreat_to_safe_pose", "trigger": "arm_moving_near_astronaut",
        "pre": {"arm_moving": True, "astronaut_in_workspace": True},
        "delete": ["arm_moving"], "set": {"arm_pose": "safe_pose"}}})
    assert m.action("retreat_to_safe_pose").kind == "contingency"
    assert hrrt2(m).count("retreat_to_safe_pose") == 4
    m = apply_edit(m, {"kind": "mark_unsafe", "name": "robot_damaged",
                       "when": {"damage_robot": True}, "category": "task"})
    assert m.unsafe_condition("robot_damaged").category == "task"
    m = apply_edit(m, {"kind": "add_hazard", "name": "false_clear", "likelihood": 1,
                       "consequence": 5, "consequence_states": ["harm_human"]})
    assert m.hazard("false_clear").risk == pytest.approx(0.2)
    m = apply_edit(m, {"kind": "add_mitigation", "name": "ask_for_help", "autonomy": 0.2,
                       "for_hazards": ["object_falls"]})
    assert m.hazard("object_falls").mitigation == "ask_for_help"
    m = apply_edit(m, {"kind": "add_knowledge", "text": "x y", "source": "blue team"})
    assert m.knowledge[-1].source == "blue team"
    with pytest.raises(EditError, match="unknown unsafe condition or hazard 'nope'"):
        apply_edit(m0, {"kind": "add_contingency", "action": {
            "name": "c", "trigger": "nope", "add": ["damage_robot"]}})
    with pytest.raises(EditError, match="expected an integer in 1..5"):
        apply_edit(m0, {"kind": "add_hazard", "name": "h", "likelihood": 9, "consequence": 1,
                        "consequence_states": ["harm_human"]})


def test_add_action_and_provenance(m0):
    provenance = HistoryEntry(1, "add_action", "sample_slips", "add action sample_slips",
                              "lunar_sample_slips", "general question", "maintainers",
                              "maintainers")
    m = apply_edit(m0, {"kind": "add_action", "action": {
        "name": "sample_slips", "agent": "environment", "pre": {"sample": "in_gripper"},
        "set": {"sample": "at_site"}}}, provenance)
    assert m.action("sample_slips").agent == "environment"
    assert m.history == (provenance,)
    assert m0.history == ()  # edits return a new model


@pytest.mark.parametrize("raw,fragment", [
    ({"kind": "paint"}, "kind: expected one of"),
    ("add a state", "expected an edit mapping"),
    ({"kind": "add_state"}, "missing key(s) name"),
    ({"kind": "add_state", "name": "x", "colour": 1}, "unexpected key(s) colour"),
    ({"kind": "modify_action", "name": "go", "pre": ["a"]},
     "modify_action.pre: expected a mapping"),
    ({"kind": "modify_action", "name": "go", "add": "a"}, "modify_action.add: expected a list"),
    ({"kind": "add_state", "name": "x", "type": "blob"}, "expected fact or group"),
    ({"kind": "add_validation_action", "action": {}, "consume": "yes"}, "expected true or false"),
])
def test_malformed_edits(raw, fragment):
    with pytest.raises(EditError) as info:
        edit_from_dict(raw, "answer 3")
    assert str(info.value).startswith("answer 3")
    assert fragment in str(info.value)


def test_summaries_and_canonical_order():
    edit = edit_from_dict({"before": ["go"], "kind": "add_validation_action",
                           "action": {"name": "check", "checks": ["a"], "add": ["ok"]}})
    assert list(edit.to_dict()) == ["kind", "action", "before"]
    assert edit.summary() == "add validation action check before go"
    assert edit.target == "check"
    assert set(EDIT_KINDS) == {
        "add_state", "modify_state", "add_action", "modify_action", "mark_unsafe",
        "add_validation_action", "add_contingency", "add_hazard", "add_mitigation",
        "add_knowledge"}
    assert edit_from_dict({"kind": "modify_action", "name": "go",
                           "pre": {"a": False}}).summary() == "modify action go: pre not a"
