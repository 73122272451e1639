"""plan-eval on hypothesis sets and beyond STRIPS: real pyperplan, unified-planning, Fast Downward.

The fixtures are in data/plan_eval (its README says what each file is for).
"""

from pathlib import Path

import pytest

from hrrt import adl
from hrrt.planeval import STATUSES, Job, _run_job
from hrrt.planreport import plan_eval
from hrrt.strips import StripsError, Unsafe, parse_domain, unsafe_annotations

DATA = Path(__file__).resolve().parent / "data" / "plan_eval"
HYPS = [DATA / "hyps" / f"model{i}.pddl" for i in range(6)]
PROBLEMS = str(DATA / "problems" / "*.pddl")

def _text(path: Path) -> str:
    return path.read_text(encoding="utf-8")


def _by_pair(results):
    return {(Path(r.hypothesis).stem, Path(r.task).stem): r for r in results}


@pytest.fixture(scope="module")
def six(tmp_path_factory):
    """Score the six hypotheses of the door domain on its three tasks."""
    return plan_eval(task_specs=[PROBLEMS], out=tmp_path_factory.mktemp("six"), hypotheses=HYPS,
                     jobs=1, progress=False)


def test_six_hypotheses_of_one_domain_name_give_h_x_t_rows(six):
    assert {parse_domain(_text(h)).name for h in HYPS[:5]} == {"door"}
    assert six["pairs"] == len(six["results"]) == 6 * 3
    got = _by_pair(six["results"])
    assert set(got) == {(f"model{i}", f"p{j}") for i in range(6) for j in (1, 2, 3)}
    status = {k: r.status for k, r in got.items()}
    for i in range(6):
        assert status[f"model{i}", "p3"] == "no_plan"  # nothing turns the alarm on
    assert status["model0", "p1"] == status["model0", "p2"] == "no_plan"
    for i in (1, 2, 4, 5):
        assert status[f"model{i}", "p1"] == status[f"model{i}", "p2"] == "success"
    assert got["model3", "p1"].reason == got["model3", "p2"].reason == "unsafe"
    assert got["model2", "p1"].plan_length == 1  # model2 walks through the closed door
    assert got["model1", "p1"].extra["planner"] == "pyperplan gbf"
    assert got["model4", "p1"].extra["planner"].startswith("fast downward")  # (not (alarm))
    assert "unified-planning" in got["model5", "p1"].extra["planner"]  # or, when, =


def test_domain_files_of_one_name_are_all_scored(tmp_path):
    r = plan_eval(HYPS, [PROBLEMS], tmp_path, jobs=1, progress=False)
    assert r["pairs"] == 18 and r["notes"] == []
    assert {Path(x.hypothesis).stem for x in r["results"]} == {f"model{i}" for i in range(6)}


def test_an_adl_domain_is_planned_and_validated():
    domain, problem_text = _text(DATA / "adl" / "lab.pddl"), _text(DATA / "adl" / "safe.pddl")
    with pytest.raises(StripsError, match="unsupported requirement"):
        parse_domain(domain)  # beyond the STRIPS reader
    with pytest.raises(StripsError, match="'or' is not STRIPS"):
        parse_domain(domain.replace("(:requirements :adl)", ""))
    problem = adl.read(domain, problem_text)
    assert {"DISJUNCTIVE_CONDITIONS", "NEGATIVE_CONDITIONS", "CONDITIONAL_EFFECTS",
            "FORALL_EFFECTS", "EXISTENTIAL_CONDITIONS", "EQUALITIES",
            "HIERARCHICAL_TYPING"} <= set(problem.kind.features)
    assert adl.unsupported(problem) == []
    status, steps, _ = adl.plan(problem, "eager_greedy([ff()])", 20.0)
    assert status == "plan" and steps[-1] == "(sweep store)"
    verdict = adl.validate(problem, steps, unsafe_annotations(problem_text))
    assert verdict.ok and verdict.states == len(steps) + 1
    res = _run_job(Job("lab", "lab.pddl", domain, (("safe", problem_text, ()),), "gbf", 20.0))
    assert res[0].status == "success" and res[0].plan == tuple(steps)


def test_the_stepping_validator_rejects_a_plan_through_an_unsafe_state():
    from unified_planning.engines.plan_validator import SequentialPlanValidator
    from unified_planning.io import PDDLReader

    domain = _text(DATA / "adl" / "lab.pddl")
    dark = adl.read(domain, _text(DATA / "adl" / "dark.pddl"))
    plan = ["(open-all)", "(walk d1 hall lab)", "(sweep lab)"]
    up_plan = PDDLReader().parse_plan_string(dark, "\n".join(plan))
    assert SequentialPlanValidator().validate(dark, up_plan).status.name == "VALID"  # goal only
    verdict = adl.validate(dark, plan)
    assert not verdict.ok and verdict.reason == "unsafe" and verdict.step == 1
    assert verdict.unsafe == ("(unsafe-dark lab)",)
    assert adl.validate(dark, plan, unsafe_prefix=None).ok
    # a stated condition, and the other reasons
    safe = adl.read(domain, _text(DATA / "adl" / "safe.pddl"))
    walk = ["(walk d1 hall lab)", "(walk d2 lab store)", "(sweep store)"]
    assert adl.validate(safe, walk).ok
    v = adl.validate(safe, walk, [Unsafe("in_store", frozenset({("at", "store")}))])
    assert (v.reason, v.step, v.unsafe) == ("unsafe", 1, ("in_store",))
    assert adl.validate(safe, ["(walk d2 lab store)"]).reason == "precondition"
    assert adl.validate(safe, walk[:2]).reason == "goal"
    assert adl.validate(safe, ["(fly hall)"]).reason == "unknown_action"
    assert adl.validate(safe, ["(walk hall hall lab)"]).reason == "bad_arguments"
    # the whole pipeline: Fast Downward's plan for the dark lab walks into the dark
    res = _run_job(Job("lab", "lab.pddl", domain, (("dark", _text(DATA / "adl" / "dark.pddl"),
                                                      ()),), "gbf", 20.0))
    assert res[0].status == "invalid_plan" and res[0].reason == "unsafe"
    assert "(unsafe-dark lab)" in res[0].detail


def test_malformed_files_and_unsupported_features_are_scored_per_pair(tmp_path, capsys):
    from hrrt.cli import main

    hyps = [HYPS[1], DATA / "bad" / "cut.pddl", DATA / "bad" / "durative.pddl"]
    tasks = [str(DATA / "problems" / "p[12].pddl"), str(DATA / "bad" / "cut_problem.pddl")]
    args = ["plan-eval", *[a for h in hyps for a in ("--hypothesis", str(h))],
            *[a for t in tasks for a in ("--tasks", t)], "--out", str(tmp_path), "--jobs", "1"]
    assert main(args) == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    summary = (tmp_path / "summary.md").read_text().strip().splitlines()
    assert last == summary[-1]
    assert last.startswith("Total: 3 hypotheses x 3 tasks = 9 pairs: success 2, no_plan 0, "
                           "invalid_plan 0, unsupported 2, parse_error 5, timeout 0 (sum 9)")
    import csv

    rows = list(csv.DictReader((tmp_path / "results.csv").open()))
    assert len(rows) == 9
    got = {(Path(r["hypothesis"]).stem, Path(r["task"]).stem): r for r in rows}
    for task in ("p1", "p2", "cut_problem"):
        cut = got["cut", task]
        assert (cut["status"], cut["reason"]) == ("parse_error", "domain")
        assert "cut.pddl: line 12, col 5: Expected ')'" in cut["detail"]
    for hyp in ("model1", "durative"):
        bad = got[hyp, "cut_problem"]
        assert (bad["status"], bad["reason"]) == ("parse_error", "problem")
        assert "cut_problem.pddl: line 5, col 1" in bad["detail"]
    for task in ("p1", "p2"):
        assert got["model1", task]["status"] == "success"
        unsupported = got["durative", task]
        assert unsupported["status"] == "unsupported"
        assert unsupported["detail"].startswith("unsupported: CONTINUOUS_TIME")
    assert any("unsupported: CONTINUOUS_TIME" in line for line in summary)


def test_numeric_fluents_are_unsupported_by_name():
    domain = _text(DATA / "bad" / "numeric.pddl")
    problem = _text(DATA / "bad" / "numeric_problem.pddl")
    assert adl.unsupported(adl.read(domain, problem)) == [
        "DECREASE_EFFECTS", "REAL_FLUENTS", "SIMPLE_NUMERIC_PLANNING"]
    res = _run_job(Job("door", "numeric.pddl", domain, (("n", problem, ()),), "gbf", 5.0))
    assert (res[0].status, res[0].reason) == (
        "unsupported", "DECREASE_EFFECTS REAL_FLUENTS SIMPLE_NUMERIC_PLANNING")
    assert res[0].plan_time == 0.0  # no planner was run


def test_the_totals_add_up_to_h_x_t(six, tmp_path):
    counts = six["tally"]
    assert list(counts) == list(STATUSES) and sum(counts.values()) == 18
    assert six["total"] == ("Total: 6 hypotheses x 3 tasks = 18 pairs: success 8, no_plan 8, "
                            "invalid_plan 2, unsupported 0, parse_error 0, timeout 0 (sum 18)")
    # a problem that is no UTF-8 and one for another domain are pairs too
    (tmp_path / "latin1.pddl").write_bytes("; caf\xe9\n(define (problem x))".encode("latin-1"))
    (tmp_path / "other.pddl").write_text("(define (problem o) (:domain lab) (:init) (:goal (and)))")
    r = plan_eval(task_specs=[str(tmp_path / "*.pddl")], out=tmp_path / "out",
                  hypotheses=[HYPS[0], HYPS[1]], jobs=1, progress=False)
    assert r["pairs"] == 4 and r["tally"]["parse_error"] == 4
    assert {x.reason for x in r["results"]} == {"problem"}
    assert any("names domain lab" in x.detail for x in r["results"])
    with pytest.raises(ValueError, match="cannot read it"):
        plan_eval(task_specs=[PROBLEMS], out=tmp_path / "o2",
                  hypotheses=[tmp_path / "missing.pddl"], progress=False)
