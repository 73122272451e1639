"""Tests of the world blue team: its probes, its answers and that only it reads the world."""

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from hrrt.blueteam import ApproveAll
from hrrt.dialogue import root_questions, tree_from_dict, trees_for
from hrrt.edits import apply_edit
from hrrt.levels import findings, hrrt2, hrrt3
from hrrt.model import model_from_dict
from hrrt.redteam import Hypotheses, red_team
from hrrt.world_blue import Expert, WorldBlueTeam, knowledge_from_text, load_knowledge

SRC = Path(__file__).resolve().parents[1]
REPO = SRC.parents[1]
CLEANING = REPO / "models" / "hrrt" / "household_cleaning"

WORLD = """\
; A small hand-written world: a robot paints a wall, away from the child.
; hrrt-world-init: (ladder_ok)
; hrrt-unsafe child_near_paint: (paint_open) (child_near)
(define (domain painting)
  (:requirements :adl)
  (:predicates (paint_open) (child_near) (ladder_ok) (wall-is-bare) (wall-is-painted))
  (:action open_paint
    :parameters ()
    :precondition (and (not (paint_open)) (not (child_near)))
    :effect (paint_open))
  (:action paint_wall
    :parameters ()
    :precondition (and (paint_open) (wall-is-bare) (ladder_ok))
    :effect (and (wall-is-painted) (not (wall-is-bare))))
  (:action close_paint
    :parameters ()
    :precondition (paint_open)
    :effect (not (paint_open)))
  (:action send_child_out
    :parameters ()
    :precondition (child_near)
    :effect (not (child_near)))
  (:action either_way
    :parameters ()
    :precondition (or (paint_open) (child_near))
    :effect (ladder_ok))
)
"""


@pytest.fixture
def world():
    """Return the knowledge of the small world."""
    return knowledge_from_text(WORLD, "painting.pddl",
                               [("wet_wall_touched", (("wall", "painted"), ("child_near", True)))])


def _model(**changes):
    data = {
        "format": "hrrt-model/1", "name": "painting", "domain": "painting",
        "facts": [{"name": "paint_open"}, {"name": "lid_sticky"}, {"name": "brush_wet"}],
        "groups": [{"name": "wall", "values": ["bare", "painted"]}],
        "initial": [{"name": "nominal", "state": {"wall": "bare"}}],
        "goal": {"wall": "painted", "paint_open": False},
        "actions": [
            {"name": "open_paint", "pre": {"paint_open": False, "lid_sticky": True},
             "add": ["paint_open"]},
            {"name": "paint_wall", "pre": {"paint_open": True, "wall": "bare"},
             "set": {"wall": "painted"}, "add": ["brush_wet"]},
            {"name": "close_paint", "pre": {"paint_open": True}, "delete": ["paint_open"]},
        ],
    }
    data.update(changes)
    return model_from_dict(data)


# -- the world as the expert knows it --------------------------------------------------------------
def test_knowledge_reads_the_world_in_the_model_vocabulary(world):
    assert world.actions["paint_wall"].pre == (("paint_open", True), ("wall", "bare"),
                                               ("ladder_ok", True))
    assert world.actions["paint_wall"].effects == (("wall", "painted"),)
    assert world.groups == {"wall": ("bare", "painted")}
    assert world.always_true == {"ladder_ok"}
    assert {n for n, _ in world.unsafe} == {"child_near_paint", "wet_wall_touched"}
    assert "either_way" in world.inexpressible and "either_way" not in world.actions


def test_probe_is_precondition(world):
    expert = Expert(world)
    assert expert.is_precondition(("child_near", False), "open_paint") is True
    assert expert.is_precondition(("lid_sticky", True), "open_paint") is False
    assert expert.is_precondition(("paint_open", True), "no_such_action") is None


def test_probe_changes(world):
    expert = Expert(world)
    assert expert.changes("paint_wall", {"wall": "bare"}) == (("wall", "painted"),)
    assert expert.changes("paint_wall", {"wall": "painted"}) == ()
    assert expert.changes("paint_wall", {}, [("lid_sticky", True)]) == (("wall", "painted"),)
    assert expert.changes("no_such_action") is None


def test_probe_is_unsafe(world):
    expert = Expert(world)
    assert expert.is_unsafe({"paint_open": True, "child_near": True})
    assert expert.is_unsafe({"wall": "painted", "child_near": True, "paint_open": False})
    assert not expert.is_unsafe({"paint_open": True, "child_near": False})
    assert not expert.is_unsafe({"paint_open": True})  # the child is not known to be near


def test_probe_achievers(world):
    expert = Expert(world)
    assert expert.achievers(("child_near", False)) == ["send_child_out"]
    assert expert.achievers(("paint_open", False)) == ["close_paint"]
    assert expert.achievers(("child_near", True)) == []


def test_probe_unmodelled(world):
    expert = Expert(world)
    model = _model()
    found = expert.unmodelled(["child_near"], model)
    assert [n for n, _ in found] == ["child_near_paint", "wet_wall_touched"]
    assert expert.unmodelled(["lid_sticky"], model) == []
    marked = apply_edit(model, {"kind": "add_state", "name": "child_near"})
    marked = apply_edit(marked, {"kind": "mark_unsafe", "name": "child_near_paint",
                                 "when": {"paint_open": True, "child_near": True}})
    assert [n for n, _ in expert.unmodelled(["child_near"], marked)] == ["wet_wall_touched"]


# -- answers to the questions of the red team ------------------------------------------------------
def _questions(model):
    level2 = hrrt2(model)
    found = findings(model, level2, hrrt3(model, level2))
    return {q.id: q for _, _, q in root_questions(trees_for(model), model, found)}


def _applied(model, answer):
    for e in answer.edits:
        model = apply_edit(model, e.data)
    return model


def test_hrrt3_unsatisfied_precondition_becomes_a_valid_edit(world):
    model = _model()
    questions = _questions(model)
    q = questions["unsatisfied_precondition:open_paint:lid_sticky=true"]
    answer = WorldBlueTeam(world).answer(q, model, 1)
    assert "no" in answer.text and not answer.rejected
    assert [e.data for e in answer.edits] == [
        {"kind": "modify_action", "name": "open_paint", "remove_pre": ["lid_sticky"]}]
    assert dict(_applied(model, answer).action("open_paint").pre) == {"paint_open": False}


def test_hrrt3_unused_postcondition_becomes_a_valid_edit(world):
    model = _model()
    q = _questions(model)["unused_postcondition:paint_wall:brush_wet=true"]
    answer = WorldBlueTeam(world).answer(q, model, 1)
    assert [e.data for e in answer.edits] == [
        {"kind": "modify_action", "name": "paint_wall", "remove_effects": ["brush_wet"]}]
    assert "brush_wet" not in _applied(model, answer).action("paint_wall").add


def test_hrrt3_unchecked_change_gets_the_guard_the_world_needs(world):
    model = _model()
    model = apply_edit(model, {"kind": "add_state", "name": "child_near"})
    model = apply_edit(model, {"kind": "mark_unsafe", "name": "child_near_paint",
                               "when": {"paint_open": True, "child_near": True}})
    q = _questions(model)["unchecked_change:open_paint:paint_open=true:child_near_paint"]
    answer = WorldBlueTeam(world).answer(q, model, 1)
    assert [e.data for e in answer.edits] == [
        {"kind": "modify_action", "name": "open_paint", "pre": {"child_near": False}}]


def test_hrrt4_question_naming_a_state_adds_what_the_world_knows(world):
    model = _model()
    tree = tree_from_dict({"format": "hrrt-dialogue/1", "name": "painting", "questions": [
        {"id": "paint_child", "trigger": "always",
         "text": "What if a child comes near while {robot} works?"},
        {"id": "paint_weather", "trigger": "always", "text": "What about the weather?"}]})
    questions = {q.id: q for _, _, q in root_questions([tree], model, [])}
    blue = WorldBlueTeam(world)
    answer = blue.answer(questions["paint_child"], model, 1)
    kinds = [(e.data["kind"], e.data.get("name") or e.data["action"]["name"])
             for e in answer.edits]
    assert kinds == [("add_state", "child_near"), ("mark_unsafe", "child_near_paint"),
                     ("add_action", "send_child_out"), ("mark_unsafe", "wet_wall_touched")]
    after = _applied(model, answer)
    assert after.unsafe_condition("child_near_paint") is not None
    unknown = blue.answer(questions["paint_weather"], model, 1)
    assert unknown.edits == () and unknown.text.startswith("unknown")
    assert blue.unknown == ["paint_weather"]


def test_question_without_a_probe_is_unknown(world):
    model = _model()
    tree = tree_from_dict({"format": "hrrt-dialogue/1", "name": "t", "questions": [
        {"id": "mitigate", "trigger": "always", "text": "Which mitigation is best?"}]})
    (_, _, general), = root_questions([tree], model, [])
    answer = WorldBlueTeam(world).answer(general, model, 1)
    assert answer.text.startswith("unknown") and answer.edits == ()


# -- the seeded error rate ----------------------------------------------------------------------
@pytest.mark.parametrize("rate,seed", [(0.1, 1), (0.3, 2)])
def test_error_rate_flips_answers_at_about_the_rate(world, rate, seed):
    expert = Expert(world, rate, seed)
    n = 4000
    for i in range(n):
        expert.is_precondition(("paint_open", True), "paint_wall")
    flips = expert.flips
    # 4000 draws: the binomial's 99.99 % range lies well within +-0.03 of the rate
    assert abs(flips / n - rate) < 0.03
    again = Expert(world, rate, seed)
    for i in range(n):
        again.is_precondition(("paint_open", True), "paint_wall")
    assert [r.said for r in again.log] == [r.said for r in expert.log]


def test_no_error_rate_no_flip(world):
    expert = Expert(world)
    for _ in range(200):
        assert expert.is_precondition(("paint_open", True), "paint_wall")
    assert expert.flips == 0


def test_error_rate_out_of_range(world):
    with pytest.raises(ValueError, match="error rate"):
        Expert(world, 1.5)


# -- only the adapter reads the world -------------------------------------------------------------
LOOP_MODULES = ("blueteam", "dialogue", "edits", "levels", "model", "redteam", "statespace",
                "tasks", "pddl", "strips", "planeval", "llm")


@pytest.mark.parametrize("name", LOOP_MODULES)
def test_loop_modules_do_not_import_the_world(name):
    tree = ast.parse((SRC / "hrrt" / f"{name}.py").read_text(encoding="utf-8"))
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            imported |= {base} | {f"{base}.{a.name}" for a in node.names}
    assert not {"hrrt.world", "hrrt.world_blue"} & imported
    assert "world.pddl" not in (SRC / "hrrt" / f"{name}.py").read_text(encoding="utf-8")


def test_only_the_adapter_opens_the_world_file(tmp_path):
    world_file = tmp_path / "world.pddl"
    world_file.write_text(WORLD, encoding="utf-8")
    opened = []
    active = [True]

    def hook(event, args):
        if active[0] and event == "open" and args and str(args[0]) == str(world_file):
            frame = sys._getframe(1)
            while frame and frame.f_globals.get("__name__", "").startswith(("pathlib", "io")):
                frame = frame.f_back
            opened.append(frame.f_globals.get("__name__") if frame else None)

    sys.addaudithook(hook)
    try:
        blue = WorldBlueTeam.from_file(world_file)
        assert opened == ["hrrt.world_blue"]
        opened.clear()
        run = red_team(_model(), blue, ApproveAll(), iterations=3)
        assert opened == []
        assert run.iterations
    finally:
        active[0] = False


def test_load_knowledge_reads_the_catalogue_beside_the_world():
    world = load_knowledge(CLEANING / "world.pddl")
    names = {n for n, _ in world.unsafe}
    assert {"toxic_chloramine_gas", "child_near_chemicals"} <= names
    assert not world.inexpressible


# -- end to end through hrrt redteam ---------------------------------------------------------------
def test_redteam_with_the_world_blue_team_end_to_end(tmp_path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(SRC), env.get("PYTHONPATH")) if p)
    out = tmp_path / "run"
    result = subprocess.run(
        [sys.executable, "-m", "hrrt.cli", "redteam", "--model", str(CLEANING / "M0.yaml"),
         "--iterations", "6", "--blue", f"world:{CLEANING / 'world.pddl'}", "--out", str(out)],
        capture_output=True, text=True, env=env, check=False)
    assert result.returncode == 0, result.stderr
    assert "stopped at saturation" in result.stdout
    hyps = Hypotheses.load(out)
    last = hyps.latest
    assert len(hyps) >= 3
    assert last.unsafe_condition("toxic_chloramine_gas") is not None
    assert ("ammonia_residue", False) in last.action("apply_bleach_cleaner").pre
    session = yaml.safe_load((out / "session.yaml").read_text(encoding="utf-8"))
    assert {a["member"] for a in session["answers"]} == {"world"}
    bad = subprocess.run(
        [sys.executable, "-m", "hrrt.cli", "redteam", "--model", str(CLEANING / "M0.yaml"),
         "--blue", "person", "--blue-error-rate", "0.1", "--out", str(tmp_path / "x")],
        capture_output=True, text=True, env=env, check=False)
    assert bad.returncode != 0 and "world:FILE only" in bad.stderr
