"""Tests of the HRRT4 dialogue trees: loading, validation and question instantiation."""

from pathlib import Path

import pytest

from hrrt.dialogue import (
    TRIGGER_FIELDS,
    DialogueError,
    follow_ups,
    list_trees,
    load_tree,
    root_questions,
    trees_for,
)
from hrrt.levels import FINDING_KINDS, findings, hrrt2, hrrt3
from hrrt.model import load_model

REPO = Path(__file__).resolve().parents[3]
M0 = REPO / "models" / "hrrt" / "lunar_habitat" / "M0.yaml"
DATA = Path(__file__).resolve().parent / "data" / "models"


@pytest.fixture(scope="module")
def m0():
    return load_model(M0)


@pytest.fixture(scope="module")
def m0_findings(m0):
    r2 = hrrt2(m0)
    return findings(m0, r2, hrrt3(m0, r2))


def test_every_finding_kind_can_trigger_a_question(m0_findings):
    assert set(TRIGGER_FIELDS) == {"always"} | set(FINDING_KINDS)
    found = list(m0_findings)
    for name in ("switches.yaml", "dial.yaml"):
        model = load_model(DATA / name)
        r2 = hrrt2(model)
        found += findings(model, r2, hrrt3(model, r2))
    assert {f.kind for f in found} == set(FINDING_KINDS)
    for finding in found:
        assert set(TRIGGER_FIELDS[finding.kind]) <= set(finding.fields), finding.id


def test_shipped_trees():
    assert {"general", "lunar_habitat"} <= set(list_trees())
    general = load_tree("general")
    assert general.domain == ""
    triggers = {n.trigger for n in general.nodes}
    assert {"enters_unsafe", "never_applies", "unchecked_safety_change",
            "unused_postcondition", "always"} <= triggers
    assert load_tree("lunar_habitat").domain == "lunar_habitat"


def test_trees_for_picks_the_domain_tree(m0):
    assert [t.name for t in trees_for(m0)] == ["general", "lunar_habitat"]
    assert [t.name for t in trees_for(load_model(DATA / "dial.yaml"))] == ["general"]


def test_root_questions_of_m0(m0, m0_findings):
    roots = root_questions(trees_for(m0), m0, m0_findings)
    ids = [q.id for _, _, q in roots]
    assert ids == [
        "enters_unsafe:arm_moving_near_astronaut",
        "unused_postcondition:grasp_sample:gripper=closed",
        "unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut",
        "unchecked_change:lift_sample:arm_moving=true:arm_moving_near_astronaut",
        "unchecked_change:move_to_container:arm_moving=true:arm_moving_near_astronaut",
        "unchecked_change:retreat:arm_moving=true:arm_moving_near_astronaut",
        "unchecked_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut",
        "human_present", "lunar_sample_slips", "lunar_crew_awareness",
    ]
    _, _, q = roots[2]
    assert q.text.startswith("approach_sample (robot) makes arm_moving, part of the unsafe "
                             "condition arm_moving_near_astronaut")
    assert q.proposals == ({"kind": "modify_action", "name": "approach_sample",
                            "pre": {"astronaut_in_workspace": False}},)
    assert q.context[0].startswith("HRRT3 unchecked_safety_change:")
    assert q.subject == "unchecked_safety_change:approach_sample:arm_moving=true:" \
                        "arm_moving_near_astronaut"
    human = roots[7][2]
    assert human.finding is None and "imetro" in human.text
    # already asked questions are skipped
    again = root_questions(trees_for(m0), m0, m0_findings, asked=ids[:8])
    assert [q.id for _, _, q in again] == ids[8:]


def test_proposal_without_its_field_is_left_out(m0, m0_findings):
    roots = root_questions(trees_for(m0), m0, m0_findings)
    entering = roots[0][2]
    assert entering.proposals == ()
    enters_astronaut = roots[6][2]  # the others of the unsafe condition: arm_moving (a fact)
    assert enters_astronaut.proposals[0]["pre"] == {"arm_moving": False}


def test_follow_ups(m0, m0_findings):
    node, tree, q = root_questions(trees_for(m0), m0, m0_findings)[2]
    assert follow_ups(node, tree, q, m0, edited=True) == []
    children = follow_ups(node, tree, q, m0, edited=False)
    assert [c.id for _, c in children] == [f"{q.id}/no_check_possible"]
    assert children[0][1].depth == 1
    assert follow_ups(node, tree, q, m0, edited=False, asked=[children[0][1].id]) == []


def _tree(tmp_path, body):
    path = tmp_path / "tree.yaml"
    path.write_text("format: hrrt-dialogue/1\nname: custom\nquestions:\n" + body)
    return path


@pytest.mark.parametrize("body,fragment", [
    ("  - {id: q, trigger: nonsense, text: hi}\n", "trigger: expected one of"),
    ("  - {id: q, trigger: never_applies, text: 'about {unsafe}'}\n",
     "unknown placeholder(s) unsafe for trigger never_applies"),
    ("  - {id: q, trigger: always, text: a}\n  - {id: q, trigger: always, text: b}\n",
     "duplicate question id 'q'"),
    ("  - {id: Q, trigger: always, text: a}\n", "expected a lower_snake_case id"),
    ("  - {id: q, trigger: always, text: a, applies_if: {agents: [cat]}}\n",
     "agents are robot, human, environment"),
    ("  - {id: q, trigger: always, text: a, follow_ups: [{id: r, when: later, text: b}]}\n",
     "when: expected one of always, edited, not_edited"),
    ("  - {id: q, trigger: always}\n", "missing key text"),
    ("  - {id: q, trigger: always, text: 'what {}?'}\n", "needs a field name"),
    ("  - {id: q, trigger: always, text: 'what {'}\n", "bad template"),
])
def test_bad_trees(tmp_path, body, fragment):
    with pytest.raises(DialogueError) as info:
        load_tree(_tree(tmp_path, body))
    assert str(info.value).startswith(str(tmp_path / "tree.yaml"))
    assert fragment in str(info.value)


def test_extra_tree_and_duplicate_ids(tmp_path, m0):
    ok = _tree(tmp_path, "  - {id: extra_question, trigger: always, text: 'Extra for {model}?'}\n")
    trees = trees_for(m0, [ok])
    assert trees[-1].name == "custom"
    dup = tmp_path / "dup.yaml"
    dup.write_text("format: hrrt-dialogue/1\nname: dup\nquestions:\n"
                   "  - {id: human_present, trigger: always, text: again}\n")
    with pytest.raises(DialogueError, match="question id 'human_present' is also in"):
        trees_for(m0, [dup])
    with pytest.raises(DialogueError, match="unknown dialogue tree"):
        load_tree("no_such_tree")
