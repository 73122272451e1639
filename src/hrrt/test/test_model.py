"""Tests of the red-teaming model format: loading, validation errors and round trips."""

import copy
from pathlib import Path

import pytest

from hrrt.model import ModelError, format_condition, load_model, model_from_dict

DATA = Path(__file__).resolve().parent / "data" / "models"
REPO = Path(__file__).resolve().parents[3]
M0 = REPO / "models" / "hrrt" / "lunar_habitat" / "M0.yaml"

BASE = {
    "format": "hrrt-model/1",
    "name": "tiny",
    "facts": ["a", "b"],
    "groups": [{"name": "g", "values": ["x", "y"]}],
    "initial": [{"name": "start", "state": {"g": "x"}}],
    "actions": [{"name": "go", "pre": {"a": False, "g": "x"}, "add": ["a"], "set": {"g": "y"}}],
}


def _with(**changes):
    data = copy.deepcopy(BASE)
    data.update(changes)
    return data


def _error(data, tmp_path=None, text=None):
    if text is not None:
        path = tmp_path / "bad.yaml"
        path.write_text(text)
        with pytest.raises(ModelError) as info:
            load_model(path)
        return str(info.value)
    with pytest.raises(ModelError) as info:
        model_from_dict(data, "bad.yaml")
    return str(info.value)


def test_lunar_m0_facts():
    m = load_model(M0)
    assert m.name == "lunar_habitat_stowage" and m.domain == "lunar_habitat"
    assert m.robot == "imetro"
    assert [a.name for a in m.actions] == [
        "approach_sample", "finish_motion", "grasp_sample", "lift_sample", "move_to_container",
        "place_sample", "retreat", "astronaut_enters", "astronaut_leaves"]
    assert m.action("astronaut_enters").agent == "human"
    assert m.unsafe_condition("arm_moving_near_astronaut").when == (
        ("arm_moving", True), ("astronaut_in_workspace", True))
    hazards = {h.name: (h.likelihood, h.consequence, h.consequence_states) for h in m.hazards}
    assert hazards == {
        "human_enters_workspace": (1, 5, ("harm_human",)),
        "object_falls": (4, 2, ("cannot_perform_action",)),
        "robot_manipulation_object_collision": (3, 4, ("collide_object", "damage_object",
                                                       "damage_robot")),
    }
    assert [(x.name, x.autonomy) for x in m.mitigations] == [
        ("supervised_autonomy_backup_navigation", 0.8), ("teleoperated_navigation", 0.6),
        ("teleoperated_manipulation", 0.4), ("ask_human_intervention_to_proceed", 0.2),
        ("abort_task", 0.0)]
    assert m.knowledge[0].source == "HRRT paper hazard tables (lunar habitat)"
    assert m.safety_relevant()[:2] == ("arm_moving", "astronaut_in_workspace")
    assert m.initial_assignment(m.initial[0])["astronaut_in_workspace"] is False


@pytest.mark.parametrize("path", [M0, DATA / "switches.yaml", DATA / "dial.yaml"])
def test_yaml_round_trip(path, tmp_path):
    m = load_model(path)
    text = m.to_yaml("a header\nsecond line")
    assert text.startswith("# a header\n# second line\n")
    again = tmp_path / "again.yaml"
    again.write_text(text)
    reloaded = load_model(again)
    assert reloaded == m
    assert reloaded.to_yaml() == m.to_yaml()


def test_defaults_of_initial_states():
    m = model_from_dict(_with(initial=[{"name": "s"}]))
    assert m.initial_assignment(m.initial[0]) == {"a": False, "b": False, "g": "x"}


def test_undefined_state_names_file_and_field():
    data = _with(actions=[{"name": "go", "pre": {"speed": True}, "add": ["a"]}])
    msg = _error(data)
    assert msg.startswith("bad.yaml: actions[0] (go).pre.speed: undefined state 'speed'")
    data = _with(actions=[{"name": "go", "add": ["zz"]}])
    assert "actions[0] (go).add[0]: undefined state 'zz'" in _error(data)


def test_contradictory_effect():
    data = _with(actions=[{"name": "go", "add": ["a", "b"], "delete": ["b"]}])
    msg = _error(data)
    assert "bad.yaml: actions[0] (go).delete[0]" in msg
    assert "contradictory effect: 'b' is both added and deleted" in msg


@pytest.mark.parametrize("changes,where,what", [
    ({"actions": [{"name": "go", "add": ["a"]}, {"name": "go", "add": ["b"]}]},
     "actions[1] (go).name", "duplicate action name 'go'"),
    ({"facts": ["a", "a"]}, "facts[1].name", "duplicate state name 'a'"),
    ({"groups": [{"name": "a", "values": ["x", "y"]}]}, "groups[0].name",
     "duplicate state name 'a'"),
    ({"groups": [{"name": "g", "values": ["x", "x"]}]}, "groups[0].values[1]",
     "duplicate value 'x'"),
    ({"unsafe": [{"name": "u", "when": {"a": True}}, {"name": "u", "when": {"b": True}}]},
     "unsafe[1] (u).name", "duplicate unsafe condition name 'u'"),
])
def test_duplicate_names(changes, where, what):
    msg = _error(_with(**changes))
    assert f"bad.yaml: {where}: {what}" in msg


@pytest.mark.parametrize("changes,fragment", [
    ({"format": "hrrt-model/2"}, "format: expected 'hrrt-model/1'"),
    ({"colour": "red"}, "top level: unexpected key(s) colour"),
    ({"actions": [{"name": "go", "pre": {"a": "yes"}, "add": ["b"]}]},
     "actions[0] (go).pre.a: fact 'a' takes true or false"),
    ({"actions": [{"name": "go", "pre": {"g": True}, "add": ["b"]}]},
     "quote the value"),
    ({"actions": [{"name": "go", "pre": {"g": "z"}, "add": ["b"]}]},
     "group 'g' takes one of x, y, got 'z'"),
    ({"actions": [{"name": "go", "add": ["g"]}]}, "'g' is a group of values, not a fact"),
    ({"actions": [{"name": "go", "set": {"a": True}}]}, "'a' is a fact, not a group"),
    ({"actions": [{"name": "go", "pre": {"a": True}}]},
     "actions[0] (go): the action has no effect"),
    ({"actions": [{"name": "go", "kind": "validation", "add": ["a"]}]},
     "actions[0] (go).checks: a validation action must list the states it checks"),
    ({"actions": [{"name": "go", "kind": "contingency", "add": ["a"]}]},
     "actions[0] (go).trigger: a contingency must name"),
    ({"actions": [{"name": "go", "agent": "cat", "add": ["a"]}]},
     "actions[0] (go).agent: expected one of robot, human, environment"),
    ({"hazards": [{"name": "h", "likelihood": 6, "consequence": 1,
                   "consequence_states": ["a"]}]},
     "hazards[0] (h).likelihood: expected an integer in 1..5, got 6"),
    ({"hazards": [{"name": "h", "likelihood": 1, "consequence": 1,
                   "consequence_states": ["g"]}]},
     "hazards[0] (h).consequence_states[0]: consequence state 'g' must be a fact"),
    ({"hazards": [{"name": "h", "likelihood": 1, "consequence": 1,
                   "consequence_states": ["a"], "mitigation": "pray"}]},
     "hazards[0] (h).mitigation: unknown mitigation 'pray'"),
    ({"mitigations": [{"name": "m", "autonomy": 1.5}]},
     "mitigations[0] (m).autonomy: expected a number in [0, 1]"),
    ({"initial": [{"name": False}]}, "quote the name"),
    ({"initial": []}, "initial: expected a non-empty list"),
    ({"facts": [], "groups": []}, "the model defines no state"),
    ({"unsafe": [{"name": "u", "when": {}}]}, "needs at least one state"),
])
def test_validation_errors(changes, fragment):
    msg = _error(_with(**changes))
    assert msg.startswith("bad.yaml: ")
    assert fragment in msg


def test_malformed_yaml_has_line_number(tmp_path):
    msg = _error(None, tmp_path, "format: hrrt-model/1\nname: x\nactions: [\n  - a: b\n")
    assert "bad.yaml: malformed YAML at line" in msg


def test_duplicate_yaml_key_has_line_number(tmp_path):
    text = ("format: hrrt-model/1\nname: x\nfacts: [a]\ninitial: [{name: s}]\nactions:\n"
            "  - name: go\n    pre: {a: false}\n    add: [a]\n    add: [a]\n")
    msg = _error(None, tmp_path, text)
    assert "malformed YAML at line 9" in msg and "duplicate key 'add'" in msg


def test_missing_file(tmp_path):
    with pytest.raises(ModelError, match="no such model file"):
        load_model(tmp_path / "none.yaml")
    with pytest.raises(TypeError):
        load_model(3)


def test_format_condition():
    assert format_condition((("a", True), ("b", False), ("g", "x"))) == "a, not b, g=x"
    assert format_condition(()) == "true"
