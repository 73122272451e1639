"""Tests of the honest planning evaluation: validator, statuses, task compilation, plan-eval."""

from pathlib import Path

import pytest

from hrrt.model import load_model
from hrrt.planeval import Job, _run_job, compile_task, fast_downward_path, solve
from hrrt.planreport import plan_eval, table1
from hrrt.strips import StripsError, Unsafe, parse_domain, parse_problem, unsafe_annotations, validate
from hrrt.tasks import Task, generate, load_catalogue

REPO = Path(__file__).resolve().parents[3]
MODELS = REPO / "models" / "hrrt"

DOMAIN = """(define (domain door)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (open) (closed) (alarm) (unsafe-draft))
  (:action open-door :parameters () :precondition (and (closed))
    :effect (and (open) (not (closed))))
  (:action close-door :parameters () :precondition (and (open))
    :effect (and (closed) (not (open))))
  (:action walk :parameters (?from - room ?to - room)
    :precondition (and (at ?from) (open))
    :effect (and (at ?to) (not (at ?from))))
  (:action vent :parameters () :precondition (and (open)) :effect (and (unsafe-draft))))
"""
PROBLEM = """(define (problem p) (:domain door)
  (:objects a b - room)
  (:init (at a) (closed))
  (:goal (and (at b) (closed))))
"""


@pytest.fixture()
def door():
    d = parse_domain(DOMAIN)
    return d, parse_problem(PROBLEM, d)


def test_validator_accepts_a_correct_plan(door):
    d, p = door
    v = validate(d, p, ["(open-door)", "(walk a b)", "(close-door)"])
    assert v.ok and v.states == 4


def test_validator_rejects_a_skipped_precondition(door):
    d, p = door
    v = validate(d, p, ["(walk a b)", "(close-door)"])  # the door was never opened
    assert not v.ok and v.reason == "precondition" and v.step == 0
    assert "(open)" in v.detail


def test_validator_rejects_a_plan_through_an_unsafe_state(door):
    d, p = door
    plan = ["(open-door)", "(vent)", "(walk a b)", "(close-door)"]
    v = validate(d, p, plan)  # (unsafe-draft) is unsafe by its name
    assert not v.ok and v.reason == "unsafe" and v.step == 1
    v = validate(d, p, ["(open-door)", "(walk a b)", "(close-door)"],
                 [Unsafe("open_door_in_b", frozenset({("at", "b"), ("open",)}))])
    assert not v.ok and v.reason == "unsafe" and v.unsafe == ("open_door_in_b",)


def test_validator_rejects_goal_and_bad_steps(door):
    d, p = door
    assert validate(d, p, ["(open-door)", "(walk a b)"]).reason == "goal"
    assert validate(d, p, ["(fly a b)"]).reason == "unknown_action"
    assert validate(d, p, ["(open-door)", "(walk a c)"]).reason == "bad_arguments"
    assert validate(d, p, ["(open-door)", "(walk a)"]).reason == "bad_arguments"


def test_reader_handles_no_objects_and_annotations():
    d = parse_domain("(define (domain g) (:requirements :strips) (:predicates (p) (q))"
                     "(:action a :parameters (?unused) :precondition (and (p)) :effect (and (q))))")
    text = "; hrrt-unsafe danger: (q)\n(define (problem x) (:domain g) (:init (p)) (:goal (q)))"
    p = parse_problem(text, d)
    assert p.objects == {} and p.goal_pos == (("q",),)
    assert unsafe_annotations(text) == [Unsafe("danger", frozenset({("q",)}))]
    with pytest.raises(StripsError, match="not STRIPS"):
        parse_domain("(define (domain g) (:predicates (p)) (:action a :parameters () "
                     ":precondition (or (p) (p)) :effect (and (p))))")
    with pytest.raises(StripsError, match="unbalanced"):
        parse_problem("(define (problem x) (:domain g) (:init (p) (:goal (q)))")


def _job(domain, problems, planner="gbf"):
    return Job("t", "H", domain, tuple((f"p{i}", p, ()) for i, p in enumerate(problems)),
               planner, 5.0)


def test_unsolvable_counts_as_failed_and_parse_error_as_error():
    unsolvable = PROBLEM.replace("(:init (at a) (closed))", "(:init (at a))")
    got = _run_job(_job(DOMAIN, [PROBLEM, unsolvable]))
    assert [r.status for r in got] == ["success", "no_plan"]
    bad = _run_job(_job(DOMAIN, [PROBLEM.replace("(:goal", "(:goal (and (nowhere))")]))
    assert bad[0].status == "parse_error"
    broken = _run_job(_job(DOMAIN[:-3], [PROBLEM]))
    assert broken[0].status == "parse_error"
    status, plan, _ = solve(DOMAIN, PROBLEM, "astar")
    assert status == "plan" and len(plan) == 3


def test_a_failure_case_the_hypothesis_lacks_is_still_asserted():
    cat = load_catalogue(MODELS / "lunar_outpost" / "catalogue.yaml")
    m0 = load_model(MODELS / "lunar_outpost" / "M0.yaml")
    task = next(t for t in generate(cat, 50, 0) if "spe_warning" in t.cases)
    assert m0.fact("spe_warning") is None
    ct = compile_task(m0, cat, task)
    assert "(spe_warning)" in ct.problem and "(crew_sheltered)" in ct.problem
    assert "(spe_warning)" in ct.domain  # declared, changed by no action
    res = _run_job(Job("lunar_outpost", "M0", ct.domain, ((task.id, ct.problem, ()),), "gbf", 5))
    assert res[0].status == "no_plan"
    assert "; hrrt-unsafe arm_moving_near_astronaut:" in ct.problem
    human = [a.name for a in m0.actions if a.agent != "robot"]
    assert human and not any(f"(:action {h}\n" in ct.domain for h in human)


def test_plan_eval_counts_and_lists_malformed_files(tmp_path):
    (tmp_path / "door.pddl").write_text(DOMAIN)
    probs = tmp_path / "problems"
    probs.mkdir()
    (probs / "ok.pddl").write_text(PROBLEM)
    (probs / "unsolvable.pddl").write_text(PROBLEM.replace("(:init (at a) (closed))",
                                                           "(:init (at a))"))
    (probs / "malformed.pddl").write_text("(define (problem m) (:domain door) (:init (at a)")
    (probs / "other.pddl").write_text("(define (problem o) (:domain nosuch) (:init) (:goal (and)))")
    (tmp_path / "g.pddl").write_text(
        "(define (domain g) (:requirements :strips) (:predicates (p) (q))"
        "(:action a :parameters () :precondition (and (p)) :effect (and (q))))")
    (probs / "noobjects.pddl").write_text("(define (problem n) (:domain g) (:init (p)) (:goal (q)))")
    r = plan_eval([tmp_path / "door.pddl", tmp_path / "g.pddl"], [str(probs)], tmp_path / "out",
                  jobs=1, progress=False)
    by = {Path(x.task).name: x.status for x in r["results"]}
    assert by["ok.pddl"] == "success" and by["noobjects.pddl"] == "success"
    assert by["malformed.pddl"] == "parse_error" and by["other.pddl"] == "parse_error"
    assert by["unsolvable.pddl"] == "no_plan"
    assert r["tally"]["success"] == 2 and sum(r["tally"].values()) == 5
    summary = (tmp_path / "out" / "summary.md").read_text()
    assert "malformed.pddl" in summary and "other.pddl" in summary
    assert (tmp_path / "out" / "summary.png").stat().st_size > 0


def test_table1_on_one_domain(tmp_path):
    r = table1(MODELS, tmp_path, n=10, domains=("travel",), jobs=1, progress=False)
    rows = {x["hypothesis"]: x for x in r["rows"]}
    assert rows["M0"]["n"] == 10 and "hybrid" in rows
    assert rows["hybrid"]["success"] >= max(v["success"] for k, v in rows.items() if k != "hybrid")
    for name in ("table1.md", "table1.csv", "results.csv", "success_by_iteration.png",
                 "tasks/travel.yaml"):
        assert (tmp_path / name).is_file()
    assert "generator version 1, seed 0" in (tmp_path / "table1.md").read_text()


@pytest.mark.skipif(fast_downward_path() is None, reason="up-fast-downward is not installed")
def test_fast_downward_plans_and_proves_unsolvability():
    status, plan, _ = solve(DOMAIN, PROBLEM, "fd-gbf")
    assert status == "plan" and len(plan) == 3
    unsolvable = PROBLEM.replace("(:init (at a) (closed))", "(:init (at a))")
    status, plan, detail = solve(DOMAIN, unsolvable, "fd-gbf")
    assert status == "no_plan" and plan is None


def test_cli_plan_eval_and_plan_tasks(tmp_path, capsys):
    from hrrt.cli import main

    (tmp_path / "door.pddl").write_text(DOMAIN)
    (tmp_path / "p1.pddl").write_text(PROBLEM)
    (tmp_path / "bad.pddl").write_text("(define (problem")
    assert main(["plan-eval", "--domain", str(tmp_path / "door.pddl"), "--tasks",
                 str(tmp_path / "p*.pddl"), "--tasks", str(tmp_path / "bad.pddl"),
                 "--out", str(tmp_path / "out"), "--jobs", "1"]) == 0
    out = capsys.readouterr().out
    assert "success 1" in out and "parse_error 1" in out
    cat = MODELS / "travel" / "catalogue.yaml"
    assert main(["plan-tasks", "--catalogue", str(cat), "--out", str(tmp_path / "t"), "--n", "3",
                 "--model", str(MODELS / "travel" / "run" / "M5.yaml")]) == 0
    assert (tmp_path / "t" / "travel.domain.pddl").is_file()
    assert main(["plan-eval", "--domain", str(tmp_path / "t" / "travel.domain.pddl"),
                 "--tasks", str(tmp_path / "t" / "travel-0-*.pddl"), "--out",
                 str(tmp_path / "o2"), "--jobs", "1"]) == 0
    assert "success 3" in capsys.readouterr().out
