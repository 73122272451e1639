"""Tests of the blue-team adapters (person, replay), sessions and approval policies."""

import io
from pathlib import Path

import pytest

from hrrt.blueteam import (
    ApproveAll,
    ApproveKinds,
    BlueTeamError,
    InteractiveApproval,
    PersonBlueTeam,
    ProposedEdit,
    RecordedApproval,
    ReplayBlueTeam,
    Session,
    SessionEdit,
    SessionEntry,
    screen_edits,
)
from hrrt.dialogue import root_questions, trees_for
from hrrt.edits import edit_from_dict
from hrrt.levels import findings, hrrt2, hrrt3
from hrrt.model import load_model

REPO = Path(__file__).resolve().parents[3]
LUNAR = REPO / "models" / "hrrt" / "lunar_habitat"


@pytest.fixture(scope="module")
def m0():
    return load_model(LUNAR / "M0.yaml")


@pytest.fixture(scope="module")
def questions(m0):
    r2 = hrrt2(m0)
    return [q for _, _, q in root_questions(trees_for(m0), m0, findings(m0, r2, hrrt3(m0, r2)))]


def test_shipped_session_loads():
    session = Session.load(LUNAR / "session.yaml")
    assert session.model == "lunar_habitat_stowage"
    assert "maintainers acting as the blue team" in session.header
    assert {e.member for e in session.entries} == {"maintainers"}
    entry = session.find("enters_unsafe:arm_moving_near_astronaut")
    assert entry.edits[0].edit["kind"] == "add_contingency" and entry.edits[0].approved is True
    assert all(e.approved is True for x in session.entries for e in x.edits)


def test_session_round_trip(tmp_path):
    session = Session("m", [SessionEntry("q1", "ann", "text", [SessionEdit(
        {"kind": "add_knowledge", "text": "t", "source": "s"}, True, "bob", "ok")], 1, "Q?")],
        header="line one\nline two")
    path = session.save(tmp_path / "s.yaml")
    assert path.read_text().startswith("# line one\n# line two\nformat: hrrt-session/1\n")
    again = Session.load(path)
    assert again.to_dict() == session.to_dict()
    assert again.header == "line one\nline two"
    with pytest.raises(BlueTeamError, match="answered twice"):
        session.add(SessionEntry("q1", "ann", ""))


@pytest.mark.parametrize("text,fragment", [
    ("format: hrrt-session/9\nanswers: []\n", "format: expected 'hrrt-session/1'"),
    ("format: hrrt-session/1\nanswers: [{question: q}]\n", "answers[0].member"),
    ("format: hrrt-session/1\nanswers: [{question: q, member: m, edits: [{kind: x}]}]\n",
     "answers[0].edits[0]: expected a mapping with an 'edit' key"),
    ("format: hrrt-session/1\nanswers: [{question: q, member: m, edits: "
     "[{edit: {}, approved: maybe}]}]\n", "answers[0].edits[0].approved"),
    ("format: hrrt-session/1\nanswers:\n  - {question: q, member: m}\n"
     "  - {question: q, member: m}\n", "question 'q' is answered twice"),
    ("format: hrrt-session/1\nanswers: [\n", "malformed YAML at line"),
])
def test_bad_sessions(tmp_path, text, fragment):
    path = tmp_path / "s.yaml"
    path.write_text(text)
    with pytest.raises(BlueTeamError) as info:
        Session.load(path)
    assert str(info.value).startswith(str(path))
    assert fragment in str(info.value)


def test_replay_answers_by_question_id(m0, questions):
    replay = ReplayBlueTeam.from_file(LUNAR / "session.yaml")
    answer = replay.answer(questions[0], m0, 1)
    assert answer.member == "maintainers" and answer.recorded
    assert answer.edits[0].recorded is True and answer.edits[0].recorded_by == "maintainers"
    empty = ReplayBlueTeam(Session("m"))
    missing = empty.answer(questions[0], m0, 1)
    assert not missing.recorded and missing.edits == ()
    assert empty.unanswered == [questions[0].id]
    assert "lunar_crew_awareness" in replay.unused()


def test_person_session_scripted(m0, questions):
    question = questions[2]  # unchecked change of approach_sample, with one proposal
    script = io.StringIO(
        "Check the workspace first.\n"
        "1\n"
        "{kind: modify_action, name: approach_sample, pre: {speed: true}}\n"
        "{not yaml: [\n"
        "7\n"
        "{kind: add_knowledge, text: Astronauts walk in at any time., source: me}\n"
        "\n")
    out = io.StringIO()
    person = PersonBlueTeam(script, out, member="ann")
    answer = person.answer(question, m0, 1)
    shown = out.getvalue()
    assert f"[{question.id}]" in shown and "Context:" in shown and "Proposed edits:" in shown
    assert "rejected: " in shown and "undefined state 'speed'" in shown
    assert "not YAML" in shown and "no proposal 7" in shown
    assert answer.member == "ann" and answer.text == "Check the workspace first."
    assert [e.data["kind"] for e in answer.edits] == ["modify_action", "add_knowledge"]
    with pytest.raises(BlueTeamError, match="input ended"):
        PersonBlueTeam(io.StringIO(""), io.StringIO()).answer(question, m0, 1)


def test_approvals(questions):
    q = questions[0]
    edit = edit_from_dict({"kind": "add_knowledge", "text": "t", "source": "s"})
    proposed = ProposedEdit(edit.to_dict(), True, "ann")
    assert ApproveAll().decide(q, edit, proposed, "m").approved
    assert ApproveKinds(["add_knowledge"]).decide(q, edit, proposed, "m").approved
    declined = ApproveKinds(["mark_unsafe"]).decide(q, edit, proposed, "m")
    assert not declined.approved and "not approved" in declined.note
    with pytest.raises(BlueTeamError, match="unknown or no edit kind"):
        ApproveKinds(["paint"])
    recorded = RecordedApproval().decide(q, edit, proposed, "m")
    assert recorded.approved and recorded.by == "ann"
    assert not RecordedApproval().decide(q, edit, ProposedEdit({}), "m").approved
    out = io.StringIO()
    interactive = InteractiveApproval(io.StringIO("maybe\ny\nn\n"), out, "bob")
    first = interactive.decide(q, edit, proposed, "ann")
    assert first.approved and first.by == "bob"
    assert "Please answer y or n." in out.getvalue()
    assert not interactive.decide(q, edit, proposed, "ann").approved
    with pytest.raises(BlueTeamError, match="input ended"):
        interactive.decide(q, edit, proposed, "ann")


def test_screen_edits(m0):
    valid, rejected = screen_edits(m0, [
        {"kind": "add_state", "name": "verified"},
        {"kind": "modify_action", "name": "retreat", "pre": {"verified": True}},
        {"kind": "modify_action", "name": "retreat", "pre": {"ghost": True}},
        "nonsense",
    ], "test")
    assert [e["kind"] for e in valid] == ["add_state", "modify_action"]
    assert [reason.split(":")[0] for _, reason in rejected] == ["edit modify_action retreat",
                                                                 "test edit 4"]
