"""Tests of the red-teaming iterations, the hypotheses set and replay determinism."""

import io
from pathlib import Path

import pytest

from hrrt.blueteam import (
    ApproveAll,
    ApproveKinds,
    InteractiveApproval,
    PersonBlueTeam,
    RecordedApproval,
    ReplayBlueTeam,
    Session,
)
from hrrt.model import load_model
from hrrt.redteam import Hypotheses, HypothesesError, clean_run_dir, red_team, write_run

REPO = Path(__file__).resolve().parents[3]
LUNAR = REPO / "models" / "hrrt" / "lunar_habitat"


@pytest.fixture(scope="module")
def m0():
    return load_model(LUNAR / "M0.yaml")


def _replay(m0, iterations=5):
    run = red_team(m0, ReplayBlueTeam.from_file(LUNAR / "session.yaml"), RecordedApproval(),
                   iterations=iterations)
    run.source = "M0.yaml"
    return run


def _files(root):
    return {p.relative_to(root).as_posix(): p.read_bytes()
            for p in sorted(root.rglob("*")) if p.is_file()}


def test_replay_is_byte_identical(m0, tmp_path):
    write_run(_replay(m0), tmp_path / "a")
    write_run(_replay(m0), tmp_path / "b")
    a, b = _files(tmp_path / "a"), _files(tmp_path / "b")
    assert a == b
    assert {"M0.yaml", "M1.yaml", "M2.yaml", "M2.domain.pddl", "M2.problem.nominal.pddl",
            "hypotheses.yaml", "changelog.md", "session.yaml", "iteration-3/hrrt4.md"} <= set(a)
    assert "M3.yaml" not in a


def test_committed_run_is_up_to_date(tmp_path, capsys):
    """The committed models/hrrt/lunar_habitat/run is what the replay writes, byte for byte."""
    from hrrt.cli import main

    assert main(["redteam", "--model", str(LUNAR / "M0.yaml"), "--iterations", "5",
                 "--blue", f"replay:{LUNAR / 'session.yaml'}", "--out", str(tmp_path)]) == 0
    assert "3 hypotheses (M0, M1, M2)" in capsys.readouterr().out
    assert _files(tmp_path) == _files(LUNAR / "run")


def test_lunar_iterations_and_edits(m0):
    run = _replay(m0)
    assert run.stop_reason == "saturation" and len(run.hypotheses) == 3
    assert [it.n_applied for it in run.iterations] == [9, 3, 0]
    m1, m2 = run.hypotheses[1], run.hypotheses[2]
    assert m1.action("check_workspace_clear").kind == "validation"
    assert m1.action("retreat_to_safe_pose").kind == "contingency"
    assert dict(m1.action("lift_sample").pre)["workspace_clear_verified"] is True
    assert m1.unsafe_condition("sample_dropped").category == "task"
    assert m2.action("ask_for_help").trigger == "sample_dropped"
    assert [x.name for x in m2.mitigations][-1] == "ask_for_help"
    assert m2.hazard("false_workspace_clear").consequence == 5
    kinds = [h.kind for h in m2.history]
    assert kinds == ["add_contingency", "modify_action", "add_state", "add_validation_action",
                     "modify_action", "add_knowledge", "modify_state", "add_action",
                     "mark_unsafe", "add_mitigation", "add_contingency", "add_hazard"]
    assert all(h.member == "maintainers" and h.approved_by == "maintainers" for h in m2.history)
    assert m2.history[0].question == "enters_unsafe:arm_moving_near_astronaut"
    assert m2.history[0].subject.startswith("enters_unsafe:arm_moving_near_astronaut: ")
    third = run.iterations[2]
    assert third.exchanges == () and third.result == m2
    # the unchecked change is gone once every motion needs the workspace check
    assert [f.subject for f in run.iterations[1].level3.flagged("unchecked_safety_change")] == [
        "astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut",
        "sample_slips:sample=dropped:sample_dropped"]


def test_iteration_limit_and_declined_edits(m0):
    run = _replay(m0, iterations=1)
    assert run.stop_reason == "iterations" and len(run.hypotheses) == 2
    replay = ReplayBlueTeam.from_file(LUNAR / "session.yaml")
    strict = red_team(m0, replay, ApproveKinds(["add_knowledge"]), iterations=2)
    applied = [h.kind for h in strict.hypotheses.latest.history]
    assert applied == ["add_knowledge"]
    statuses = [o.status for x in strict.iterations[0].exchanges for o in x.outcomes]
    # edits that build on a declined one (e.g. guard actions with a declined state) are invalid
    assert (statuses.count("applied"), statuses.count("declined"),
            statuses.count("invalid")) == (1, 4, 4)
    assert strict.session.find("human_present").edits[0].approved is True
    with pytest.raises(ValueError, match="iterations must be a positive integer"):
        red_team(m0, replay, ApproveAll(), iterations=0)


def test_hypotheses_save_load(m0, tmp_path):
    run = _replay(m0)
    write_run(run, tmp_path)
    hyps = Hypotheses.load(tmp_path)
    assert len(hyps) == 3 and hyps.names == ("M0", "M1", "M2")
    assert list(hyps) == list(run.hypotheses)
    assert hyps.latest == run.hypotheses.latest and hyps.saturated
    assert hyps.iterations_run == 3 and hyps[1:] == run.hypotheses[1:]
    (tmp_path / "M1.yaml").write_text((tmp_path / "M1.yaml").read_text() + "\n# edited\n")
    with pytest.raises(HypothesesError, match="M1.yaml changed since it was written"):
        Hypotheses.load(tmp_path)
    with pytest.raises(HypothesesError, match="not a hypotheses directory"):
        Hypotheses.load(tmp_path / "iteration-1")


def test_changelog_and_reports(m0, tmp_path):
    write_run(_replay(m0), tmp_path)
    log = (tmp_path / "changelog.md").read_text()
    assert "## Iteration 1: M0 -> M1 (9 edit(s))" in log
    assert "## Iteration 3: no edit (saturation)" in log
    assert "- add validation action check_workspace_clear before approach_sample" in log
    report = (tmp_path / "iteration-1" / "hrrt4.md").read_text()
    assert "14 question(s); 9 proposed edit(s): 9 applied, 0 declined, 0 invalid." in report
    assert "**Answer (maintainers).**" in report
    assert "| reachable states | 22 |" in (tmp_path / "iteration-1" / "hrrt2.md").read_text()
    assert "| reachable states | 48 |" in (tmp_path / "iteration-2" / "hrrt2.md").read_text()


def test_person_recording_replays_to_the_same_hypotheses(m0, tmp_path):
    """A person's scripted session, recorded, replays byte for byte."""
    # iteration 1: answer the first question (the arm moving near the astronaut) with a
    # contingency, leave every other question of the iteration without an edit, approve.
    lines = ["Add a retreat contingency.",
             "{kind: add_contingency, action: {name: retreat_to_safe_pose, "
             "trigger: arm_moving_near_astronaut, pre: {arm_moving: true, "
             "astronaut_in_workspace: true}, delete: [arm_moving], set: {arm_pose: safe_pose}}}",
             ""]
    lines += ["", ""] * 40  # no text and no edit for every later question
    script = io.StringIO("\n".join(lines[:3]) + "\ny\n" + "\n".join(lines[3:]) + "\n")
    out = io.StringIO()
    person = PersonBlueTeam(script, out, member="ann")
    run = red_team(m0, person, InteractiveApproval(script, out, "ann"), iterations=4)
    assert [len(h.history) for h in run.hypotheses] == [0, 1]
    assert run.hypotheses[1].history[0].approved_by == "ann"
    write_run(run, tmp_path / "person")
    recorded = Session.load(tmp_path / "person" / "session.yaml")
    assert recorded.entries[0].edits[0].approved is True
    again = red_team(m0, ReplayBlueTeam(recorded), RecordedApproval(), iterations=4)
    write_run(again, tmp_path / "replay")
    person_files = _files(tmp_path / "person")
    replay_files = _files(tmp_path / "replay")
    assert {k: v for k, v in person_files.items() if k != "session.yaml"} == \
        {k: v for k, v in replay_files.items() if k != "session.yaml"}


def test_clean_run_dir(m0, tmp_path):
    write_run(_replay(m0), tmp_path)
    (tmp_path / "notes.txt").write_text("mine")
    assert clean_run_dir(tmp_path) == 21
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]
