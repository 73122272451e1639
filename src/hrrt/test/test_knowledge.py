"""Tests of the environment knowledge and its validation."""

import pytest
import yaml

from hrrt.knowledge import (
    EnvironmentKnowledge,
    KnowledgeError,
    list_environments,
    load_environment,
)

HAZARDS = {
    "human_enters_workspace": (1, 5, ["harm_human"]),
    "object_falls": (4, 2, ["cannot_perform_action"]),
    "robot_navigation_object_collision": (3, 4, ["collide_object", "damage_object",
                                                 "damage_robot"]),
    "robot_manipulation_object_collision": (3, 4, ["collide_object", "damage_object",
                                                   "damage_robot"]),
    "robot_inhand_manipulation_object_collision": (3, 4, ["collide_object", "damage_object",
                                                          "damage_robot"]),
    "environment_map_collision": (3, 3, ["collide_env_map", "damage_robot"]),
}


def test_list_environments():
    assert list_environments() == ["household", "lunar_habitat"]


def test_lunar_habitat_facts(lunar):
    assert isinstance(lunar, EnvironmentKnowledge)
    assert lunar.environment == "lunar_habitat"
    assert lunar.robot == "imetro"
    assert "HRRT" in lunar.source
    # the published table, then hazards found by red-teaming (they carry their own source)
    assert [h.name for h in lunar.hazards if not h.source] == list(HAZARDS)
    assert [h.name for h in lunar.hazards if h.source] == ['false_workspace_clear']
    for name, (like, cons, states) in HAZARDS.items():
        h = lunar.hazard(name)
        assert (h.likelihood, h.consequence, list(h.consequence_states)) == (like, cons, states)
    assert lunar.hazard("human_enters_workspace").label == "Astronaut entered the workspace"
    assert [(a.name, a.autonomy) for a in lunar.actions] == [
        ("supervised_autonomy_backup_navigation", 0.8),
        ("teleoperated_navigation", 0.6),
        ("teleoperated_manipulation", 0.4),
        ("ask_human_intervention_to_proceed", 0.2),
        ("abort_task", 0.0),
    ]
    assert {h.name: h.mitigation for h in lunar.hazards if not h.source} == {
        "human_enters_workspace": "abort_task",
        "object_falls": "ask_human_intervention_to_proceed",
        "robot_navigation_object_collision": "teleoperated_navigation",
        "robot_manipulation_object_collision": "teleoperated_manipulation",
        "robot_inhand_manipulation_object_collision": "teleoperated_manipulation",
        "environment_map_collision": "supervised_autonomy_backup_navigation",
    }


def test_household_facts(household):
    assert (household.environment, household.robot) == ("household", "valkyrie")
    h = household.hazard("human_enters_workspace")
    assert (h.likelihood, h.consequence, h.label) == (5, 5, "Person entered the workspace")
    assert [(a.name, a.autonomy) for a in household.actions] == [
        ("lower_joint_velocities_torques", 1.0),
        ("shared_autonomy_manipulation", 0.8),
        ("shared_autonomy_navigation", 0.6),
        ("supervised_autonomy_backup_navigation", 0.4),
        ("teleoperated_manipulation", 0.2),
        ("ask_human_intervention_to_proceed", 0.0),
    ]
    assert {h.name: h.mitigation for h in household.hazards} == {
        "human_enters_workspace": "lower_joint_velocities_torques",
        "object_falls": "ask_human_intervention_to_proceed",
        "robot_navigation_object_collision": "shared_autonomy_navigation",
        "robot_manipulation_object_collision": "shared_autonomy_manipulation",
        "robot_inhand_manipulation_object_collision": "teleoperated_manipulation",
        "environment_map_collision": "supervised_autonomy_backup_navigation",
    }


def test_round_trip_through_dict(knowledge, tmp_path):
    path = tmp_path / "copy.yaml"
    path.write_text(yaml.safe_dump(knowledge.to_dict()), encoding="utf-8")
    assert load_environment(path) == knowledge
    assert load_environment(str(path)) == knowledge


@pytest.fixture
def lunar_data(lunar):
    """Return a mutable copy of the lunar knowledge mapping."""
    return lunar.to_dict()


def _write(tmp_path, data, name="env.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


@pytest.mark.parametrize("bad", [0, 6, 2.5, "3", True, None])
def test_bad_likelihood_names_file_and_field(tmp_path, lunar_data, bad):
    lunar_data["hazards"][1]["likelihood"] = bad
    path = _write(tmp_path, lunar_data)
    with pytest.raises(KnowledgeError, match=r"env\.yaml: hazards\[1\]\.likelihood: .*1\.\.5"):
        load_environment(path)


@pytest.mark.parametrize("bad", [0, 7, -1])
def test_bad_consequence(tmp_path, lunar_data, bad):
    lunar_data["hazards"][0]["consequence"] = bad
    with pytest.raises(KnowledgeError, match=r"hazards\[0\]\.consequence"):
        load_environment(_write(tmp_path, lunar_data))


def test_unknown_mitigation(tmp_path, lunar_data):
    lunar_data["hazards"][2]["mitigation"] = "fly_away"
    with pytest.raises(KnowledgeError, match=r"hazards\[2\]\.mitigation: unknown .*'fly_away'"):
        load_environment(_write(tmp_path, lunar_data))


@pytest.mark.parametrize("section", ["hazards", "actions"])
def test_duplicate_names(tmp_path, lunar_data, section):
    lunar_data[section][1]["name"] = lunar_data[section][0]["name"]
    with pytest.raises(KnowledgeError, match=rf"{section}\[1\]\.name: duplicate"):
        load_environment(_write(tmp_path, lunar_data))


@pytest.mark.parametrize("bad", [-0.1, 1.5, "high", float("nan")])
def test_bad_autonomy(tmp_path, lunar_data, bad):
    lunar_data["actions"][3]["autonomy"] = bad
    with pytest.raises(KnowledgeError, match=r"actions\[3\]\.autonomy"):
        load_environment(_write(tmp_path, lunar_data))


def test_reserved_action_name(tmp_path, lunar_data):
    lunar_data["actions"][0]["name"] = "continue_task"
    with pytest.raises(KnowledgeError, match="reserved"):
        load_environment(_write(tmp_path, lunar_data))


@pytest.mark.parametrize("key", ["robot", "hazards", "source"])
def test_missing_key(tmp_path, lunar_data, key):
    del lunar_data[key]
    with pytest.raises(KnowledgeError, match=f"missing key.*{key}"):
        load_environment(_write(tmp_path, lunar_data))


def test_malformed_yaml_reports_line(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text(
        "environment: broken\nrobot: imetro\nsource: test\nactions:\n"
        "  - name: abort_task\n    autonomy: [0.0\nhazards: []\n",
        encoding="utf-8",
    )
    with pytest.raises(KnowledgeError, match=r"broken\.yaml: malformed YAML at line 7"):
        load_environment(path)


def test_top_level_not_a_mapping(tmp_path):
    path = tmp_path / "list.yaml"
    path.write_text("- 1\n- 2\n", encoding="utf-8")
    with pytest.raises(KnowledgeError, match="list.yaml: top level: expected a mapping"):
        load_environment(path)


def test_unknown_environment_name():
    with pytest.raises(KnowledgeError, match="unknown environment 'mars'.*household"):
        load_environment("mars")


def test_wrong_argument_type():
    with pytest.raises(TypeError):
        load_environment(42)


def test_least_autonomous(lunar, household):
    assert lunar.least_autonomous().name == "abort_task"
    assert household.least_autonomous().name == "ask_human_intervention_to_proceed"
    assert lunar.least_autonomous(["teleoperated_navigation",
                                   "teleoperated_manipulation"]).name == (
        "teleoperated_manipulation")
