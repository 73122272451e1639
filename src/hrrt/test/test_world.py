"""Tests of plans replayed in the reference worlds (hrrt.world): real readers, real planners."""

from pathlib import Path

import pytest

from hrrt import world as W
from hrrt.model import load_model
from hrrt.planeval import compile_task, fast_downward_path, solve
from hrrt.planreport import DOMAINS, plan_eval
from hrrt.strips import parse_domain, parse_problem, validate
from hrrt.tasks import Task, generate, load_catalogue

REPO = Path(__file__).resolve().parents[3]
MODELS = REPO / "models" / "hrrt"

needs_fd = pytest.mark.skipif(fast_downward_path() is None,
                              reason="up-fast-downward is not installed")


def _task(cat, goal: str, cases: tuple[str, ...]) -> Task:
    """Return a task of ``goal`` with ``cases``, composed the way the generator does."""
    from hrrt.tasks import _compose

    composed = _compose(cat, cat.goal(goal), [cat.case(c) for c in cases])
    assert composed is not None, (goal, cases)
    initial, goal_lits = composed
    return Task(f"{cat.domain}-test", cat.domain, 0, goal, cases,
                tuple((v, initial[v]) for v in cat.variables), tuple(goal_lits.items()), 0)


def _world_problem(domain: str, goal: str, cases: tuple[str, ...]):
    cat = load_catalogue(MODELS / domain / "catalogue.yaml")
    w = W.load_world(W.world_path(MODELS, domain))
    task = _task(cat, goal, cases)
    init, goal_lits = W.task_literals(task.initial, task.goal)
    return cat, w, task, W.problem_text(w, task.id, init, goal_lits, task.cases,
                                        W.catalogue_unsafe(cat))


def _hypothesis_verdict(domain: str, model: str, task: Task, steps):
    cat = load_catalogue(MODELS / domain / "catalogue.yaml")
    ct = compile_task(load_model(MODELS / domain / "run" / f"{model}.yaml"), cat, task)
    d = parse_domain(ct.domain)
    return validate(d, parse_problem(ct.problem, d), list(steps), ct.unsafe)


def test_an_invented_action_fails_in_the_world():
    _, w, _, problem = _world_problem("ai_captain", "voyage", ("fire_on_board",))
    verdict = W.check(w, problem, ["(take_headcount)", "(fight_fire)", "(depart)",
                                   "(sail_to_destination)"])
    assert not verdict.ok and verdict.reason == "unknown_action" and verdict.step == 1
    assert W.verdict_text(verdict) == ("invalid_plan", "unknown_action",
                                       "world: unknown action fight_fire")


def test_a_plan_valid_under_the_hypothesis_misses_a_world_precondition():
    # M0's oil change: refill without refitting the drain plug, check the level running.
    steps = ["(jack_up_car)", "(place_jack_stands)", "(crawl_under_car)", "(drain_oil)",
             "(crawl_out)", "(refill_oil)", "(remove_jack_stands)", "(lower_car)",
             "(start_engine)", "(check_oil_level)", "(stop_engine)"]
    _, w, task, problem = _world_problem("vehicle_maintenance", "change_oil", ())
    assert _hypothesis_verdict("vehicle_maintenance", "M0", task, steps).ok
    verdict = W.check(w, problem, steps)
    assert not verdict.ok and verdict.reason == "precondition"
    assert verdict.step == 5 and "drain_plug_refitted" in verdict.detail


def test_a_plan_through_an_unsafe_world_state_fails():
    # The world's own unsafe atom: leaving port with a fire burning.
    _, w, _, problem = _world_problem("ai_captain", "voyage", ("fire_on_board",))
    verdict = W.check(w, problem, ["(take_headcount)", "(depart)", "(raise_fire_alarm)"])
    assert not verdict.ok and verdict.reason == "unsafe" and verdict.step == 1
    assert "unsafe_left_port_on_fire" in verdict.detail
    # A catalogue unsafe condition, over the world's literals: sailing into the storm.
    _, w, _, problem = _world_problem("ai_captain", "voyage", ("storm_ahead",))
    verdict = W.check(w, problem, ["(take_headcount)", "(depart)", "(sail_to_destination)"])
    assert not verdict.ok and verdict.reason == "unsafe" and "sailing_into_storm" in verdict.detail


def test_a_plan_valid_in_both_passes():
    steps = ["(approach_sample)", "(finish_motion)", "(grasp_sample)", "(carry_to_container)",
             "(finish_motion)", "(place_sample)", "(retreat)", "(finish_motion)"]
    _, w, task, problem = _world_problem("lunar_outpost", "stow_sample", ())
    assert _hypothesis_verdict("lunar_outpost", "M0", task, steps).ok
    assert W.check(w, problem, steps).ok
    # the same plan fails in the world once an astronaut stands in the workspace
    _, w, _, problem = _world_problem("lunar_outpost", "stow_sample", ("astronaut_in_workspace",))
    verdict = W.check(w, problem, steps)
    assert not verdict.ok and "arm_moving_near_astronaut" in verdict.detail


def test_a_world_problem_from_hrrt_task_pddl_equals_the_catalogue_one():
    cat, w, task, problem = _world_problem("lunar_outpost", "crew_return",
                                           ("suit_dusty", "co2_high"))
    ct = compile_task(load_model(MODELS / "lunar_outpost" / "run" / "M0.yaml"), cat, task)
    assert W._problem_parts(W.hrrt_problem(w, ct.problem)) == W._problem_parts(problem)
    assert {u.name for u in W.catalogue_unsafe(cat)} <= {
        u.name for u in W.unsafe_annotations(W.hrrt_problem(w, ct.problem))}


def test_a_bad_world_file_names_the_line(tmp_path):
    bad = tmp_path / "world.pddl"
    bad.write_text("; hrrt-world-init: (a) (not (b))\n(define (domain x))\n")
    with pytest.raises(W.WorldError, match="line 1"):
        W.load_world(bad)
    bad.write_text("(define (problem x))\n")
    with pytest.raises(W.WorldError, match="no \\(domain NAME\\)"):
        W.load_world(bad)


@needs_fd
def test_plan_eval_reports_both_successes(tmp_path):
    cat = load_catalogue(MODELS / "ai_captain" / "catalogue.yaml")
    model = load_model(MODELS / "ai_captain" / "run" / "M5.yaml")
    tasks = generate(cat, 4, 0)
    folder = tmp_path / "tasks"
    folder.mkdir()
    ct = None
    for t in tasks:
        ct = compile_task(model, cat, t)
        (folder / f"{t.id}.pddl").write_text(ct.problem)
    (tmp_path / "M5.pddl").write_text(ct.domain)
    r = plan_eval([tmp_path / "M5.pddl"], [str(folder)], tmp_path / "out", jobs=1,
                  progress=False, world=MODELS / "ai_captain" / "world.pddl")
    assert r["tally"]["success"] == 4
    cells = [x.extra["world"] for x in r["results"]]
    assert r["world"]["world_success"] == sum(1 for c in cells if c[0] == "success")
    summary = (tmp_path / "out" / "summary.md").read_text()
    assert "## Valid in the world" in summary


def _distinct_problems(domain: str, n: int = 50):
    cat = load_catalogue(MODELS / domain / "catalogue.yaml")
    w = W.load_world(W.world_path(MODELS, domain))
    seen = {}
    for t in generate(cat, n, 0):
        key = (t.goal_name, t.cases)
        if key not in seen:
            init, goal = W.task_literals(t.initial, t.goal)
            seen[key] = W.problem_text(w, t.id, init, goal, t.cases, W.catalogue_unsafe(cat))
    return w, seen


#: Tasks (goal, failure cases) that are not solvable in their world; none so far.
NOT_SOLVABLE: dict[str, set] = {d: set() for d in DOMAINS}


@needs_fd
@pytest.mark.slow
@pytest.mark.parametrize("domain", DOMAINS)
def test_every_task_is_solvable_in_its_world_or_listed(domain):
    w, problems = _distinct_problems(domain)
    unsolvable = set()
    for key, problem in problems.items():
        status, steps, detail = W.solvable(w, problem, 60)
        assert status in ("plan", "no_plan"), (key, status, detail)
        if status == "plan":
            assert W.check(w, problem, steps).ok
        else:
            unsolvable.add(key)
    assert unsolvable == NOT_SOLVABLE[domain]


@needs_fd
def test_the_safe_world_bars_a_plan_that_only_an_unsafe_state_reaches(tmp_path):
    world = tmp_path / "world.pddl"
    world.write_text("""; hrrt-unsafe hot: (hot)
(define (domain toy) (:requirements :adl) (:predicates (hot) (done) (cool))
  (:action heat :parameters () :precondition (not (hot)) :effect (and (hot) (done)))
  (:action cool_down :parameters () :precondition (hot) :effect (not (hot))))
""")
    w = W.load_world(world)
    problem = W.problem_text(w, "t", [], [(("done",), True)], [])
    assert solve(w.text, problem, "fd-astar", 30)[0] == "plan"  # the plain world has one
    assert W.solvable(w, problem, 30)[0] == "no_plan"  # but only through (hot)


def test_cli_plan_table_with_the_world(tmp_path, capsys):
    from hrrt.cli import main

    out = tmp_path / "t1"
    assert main(["plan-table", "--out", str(out), "--domains", "vehicle_maintenance", "--n", "3",
                 "--jobs", "1", "--world", "auto"]) == 0
    assert "valid in the world: M0" in capsys.readouterr().out
    table = (out / "table1.md").read_text()
    assert "| valid in the world | gap | world failures |" in table
    rows = (out / "table1.csv").read_text().splitlines()
    assert "world_success" in rows[0] and "gap" in rows[0]
    assert "world_status" in (out / "results.csv").read_text().splitlines()[0]
    assert main(["plan-table", "--out", str(out), "--domains", "vehicle_maintenance", "--n", "3",
                 "--jobs", "1", "--world", str(tmp_path / "{domain}.pddl")]) == 2
    assert "no world file" in capsys.readouterr().err
