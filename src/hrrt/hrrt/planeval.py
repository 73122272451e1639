"""Honest planning evaluation: only a plan that the validator replays to the goal counts.

For every (hypothesis, task) pair :func:`compile_task` writes the task's STRIPS PDDL:

* the hypothesis's **robot** actions (human and environment actions are the uncontrolled
  possibilities that HRRT2 explores; a plan is what the robot itself does);
* every vocabulary state of the domain's catalogue that the hypothesis lacks, added as a
  state that no action changes, and every group value it lacks (so a failure case is always
  asserted, even on a hypothesis that never heard of it);
* the initial state: the task's full vocabulary assignment, plus the hypothesis's own
  initial values for the states it adds beyond the vocabulary (checks, flags);
* the goal: the task goal plus the domain's safety goal and the failure cases' goals;
* the unsafe conditions, as ``; hrrt-unsafe NAME: ...`` comment lines of the problem: the
  catalogue's (over the vocabulary) and the hypothesis's own.

A planner (pyperplan's greedy best-first or A* search with hFF, or Fast Downward) searches a
plan; :func:`hrrt.strips.validate` then replays it independently.  A pair beyond typed STRIPS
(``or``, ``forall``, ``when``, ...: anything :mod:`hrrt.strips` does not read) goes to
:mod:`hrrt.adl`: unified-planning reads it, Fast Downward plans it with the search that stands
in for the chosen planner (:func:`fd_search`), and the sequential simulator steps the plan
with the same meaning of unsafe.  A typed STRIPS pair with negative preconditions or equality,
which pyperplan does not read, is planned by Fast Downward as well.  Each pair ends in exactly
one status:

``success``        a plan that the validator replays to the goal without entering an unsafe
                   state (the only success)
``no_plan``        the planner proved that no plan exists (pyperplan returned None, Fast
                   Downward exited 10, 11 or 12)
``invalid_plan``   a plan that fails validation: a precondition, the goal, or an unsafe state
``unsupported``    a feature that no planner here plans (numeric fluents, durative actions,
                   ...), named in the reason
``parse_error``    the files (or the hypothesis/task compilation) could not be parsed or
                   grounded; the detail names the file and, from the reader, the line
``timeout``        no answer within the time limit

Jobs run in worker processes (``jobs``), one hypothesis's tasks per job; each task has its own
time limit (SIGALRM for pyperplan, a subprocess timeout for Fast Downward).
"""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

from hrrt.model import Model, model_from_dict
from hrrt.pddl import atom, export_domain, export_problem
from hrrt.strips import (
    Domain,
    Problem,
    StripsError,
    Unsafe,
    Validation,
    parse_domain,
    parse_problem,
    unsafe_annotations,
    validate,
)
from hrrt.tasks import Catalogue, Task

__all__ = [
    "CompileError",
    "CompiledTask",
    "PLANNERS",
    "Result",
    "STATUSES",
    "compile_task",
    "fast_downward_path",
    "fd_search",
    "run_jobs",
    "solve",
]

STATUSES = ("success", "no_plan", "invalid_plan", "unsupported", "parse_error", "timeout")
#: Planner names: pyperplan searches and Fast Downward configurations.
PLANNERS = {
    "gbf": ("pyperplan", "gbf", "hff"),
    "astar": ("pyperplan", "astar", "hff"),
    "fd-gbf": ("fd", "eager_greedy([ff()])", ""),
    "fd-astar": ("fd", "astar(ff())", ""),
}


class CompileError(ValueError):
    """Raise when a hypothesis and a task cannot be made into a PDDL task."""


@dataclass(frozen=True)
class CompiledTask:
    """The PDDL of one (hypothesis, task) pair and the unsafe conditions of the validator."""

    domain: str
    problem: str
    unsafe: tuple[Unsafe, ...]


@dataclass
class Result:
    """The outcome of one (hypothesis, task) run."""

    domain: str
    hypothesis: str
    task: str
    status: str
    reason: str = ""
    detail: str = ""
    plan_length: int | None = None
    plan_time: float = 0.0
    validate_time: float = 0.0
    plan: tuple[str, ...] = ()
    extra: dict[str, Any] = field(default_factory=dict)


# -- compilation -------------------------------------------------------------------------------
def _vocab_check(model: Model, cat: Catalogue) -> None:
    if model.domain and model.domain != cat.domain:
        raise CompileError(f"{model.name}: a {model.domain} model cannot be planned on the "
                           f"{cat.domain} catalogue's tasks")
    facts = set(cat.facts)
    groups = dict(cat.groups)
    for f in model.facts:
        if f.name in groups:
            raise CompileError(f"{model.name}: {f.name} is a fact, the catalogue makes it a group")
    for g in model.groups:
        if g.name in facts:
            raise CompileError(f"{model.name}: {g.name} is a group, the catalogue makes it a fact")
        if g.name in groups and set(g.values) - set(groups[g.name]):
            raise CompileError(f"{model.name}: group {g.name} has values "
                               f"{sorted(set(g.values) - set(groups[g.name]))} "
                               "outside the catalogue's vocabulary")


def task_model(model: Model, cat: Catalogue, task: Task) -> Model:
    """Return the hypothesis as the planning model of ``task`` (see the module docstring)."""
    _vocab_check(model, cat)
    d = model.to_dict()
    robot = [a for a in d["actions"] if a.get("agent", "robot") == "robot"]
    if not robot:
        raise CompileError(f"{model.name}: no robot action to plan with")
    d["actions"] = robot
    for key in ("hazards", "mitigations", "knowledge", "history"):
        d.pop(key, None)
    own = {f.name for f in model.facts} | {g.name for g in model.groups}
    missing_facts = [{"name": f, "doc": "asserted by the task; this hypothesis does not model it"}
                     for f in cat.facts if f not in own]
    if missing_facts:
        d["facts"] = list(d.get("facts") or []) + missing_facts
    groups = dict(cat.groups)
    out_groups = []
    for g in d.get("groups") or []:
        extra = [v for v in groups.get(g["name"], ()) if v not in g["values"]]
        out_groups.append({**g, "values": list(g["values"]) + extra})
    out_groups += [{"name": g, "values": list(v)} for g, v in cat.groups if g not in own]
    if out_groups:
        d["groups"] = out_groups
    first = model.initial_assignment(model.initial[0])
    state = {var: value for var, value in first.items() if var not in set(cat.variables)}
    state.update(dict(task.initial))
    d["initial"] = [{"name": "task", "state": state}]
    d["goal"] = dict(task.goal)
    try:
        return model_from_dict(d, f"{model.name} for task {task.id}")
    except ValueError as exc:
        raise CompileError(str(exc)) from exc


def _unsafe_atoms(name: str, when: Iterable[tuple[str, Any]]) -> Unsafe:
    return Unsafe(name, frozenset((atom(var, value),) for var, value in when))


def compile_task(model: Model, cat: Catalogue, task: Task) -> CompiledTask:
    """Return the PDDL of ``task`` on hypothesis ``model`` and its unsafe conditions."""
    planning = task_model(model, cat, task)
    unsafe = [_unsafe_atoms(u.name, u.when) for u in cat.unsafe]
    names = {u.name for u in unsafe}
    unsafe += [_unsafe_atoms(u.name if u.name not in names else f"model_{u.name}", u.when)
               for u in model.unsafe]
    problem = export_problem(planning)
    notes = [f"; task {task.id} (goal {task.goal_name}; failure cases: "
             f"{', '.join(task.cases) or 'none'}; generator v{task.version}, seed {task.seed})"]
    for u in unsafe:
        notes.append(f"; hrrt-unsafe {u.name}: " + " ".join(f"({a[0]})" for a in sorted(u.pos)))
    return CompiledTask(export_domain(planning), "\n".join(notes) + "\n" + problem, tuple(unsafe))


# -- planners -----------------------------------------------------------------------------------
class _Timeout(Exception):
    pass


def _alarm(signum: int, frame: Any) -> None:
    raise _Timeout()


def fast_downward_path() -> Path | None:
    """Return the Fast Downward driver shipped by ``up-fast-downward``, or None.

    The package is located, not imported: its ``__init__`` needs unified-planning, which the
    driver (a plain script around the compiled ``downward`` binary) does not.
    """
    import importlib.util

    try:
        spec = importlib.util.find_spec("up_fast_downward")
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.origin:
        return None
    path = Path(spec.origin).parent / "downward" / "fast-downward.py"
    return path if path.is_file() else None


_PP_CACHE: dict[str, Any] = {}


def _pyperplan(domain_text: str, problem_text: str, search: str, heuristic: str,
               timeout: float) -> tuple[str, list[str] | None, str]:
    logging.disable(logging.CRITICAL)
    from pyperplan import grounding
    from pyperplan.pddl.parser import Parser
    from pyperplan.planner import HEURISTICS, SEARCHES

    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        try:
            parser = Parser(None)
            dom = _PP_CACHE.get(domain_text)
            if dom is None:
                parser.domInput = domain_text
                dom = parser.parse_domain(read_from_file=False)
                _PP_CACHE.clear()
                _PP_CACHE[domain_text] = dom
            parser.probInput = problem_text
            prob = parser.parse_problem(dom, read_from_file=False)
            task = grounding.ground(prob)
        except _Timeout:
            raise
        except (Exception, SystemExit) as exc:  # pyperplan raises bare Exceptions
            return "parse_error", None, f"pyperplan: {type(exc).__name__}: {exc}"[:300]
        if search in ("bfs", "ids"):
            found = SEARCHES[search](task)
        else:
            found = SEARCHES[search](task, HEURISTICS[heuristic](task))
    except _Timeout:
        return "timeout", None, f"no answer within {timeout:g} s"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    if found is None:
        return "no_plan", None, "pyperplan: search space exhausted, no plan"
    return "plan", [op.name for op in found], ""


def _fast_downward(domain_text: str, problem_text: str, search: str,
                   timeout: float) -> tuple[str, list[str] | None, str]:
    driver = fast_downward_path()
    if driver is None:
        return "parse_error", None, "Fast Downward is not installed (pip install up-fast-downward)"
    with tempfile.TemporaryDirectory(prefix="hrrt-fd-") as tmp:
        d, p, plan = Path(tmp, "domain.pddl"), Path(tmp, "problem.pddl"), Path(tmp, "plan")
        d.write_text(domain_text, encoding="utf-8")
        p.write_text(problem_text, encoding="utf-8")
        try:
            proc = subprocess.run(
                [sys.executable, str(driver), "--plan-file", str(plan), str(d), str(p),
                 "--search", search], cwd=tmp, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return "timeout", None, f"no answer within {timeout:g} s"
        rc = proc.returncode
        if rc == 0 and plan.is_file():
            steps = [line.strip() for line in plan.read_text().splitlines()
                     if line.strip() and not line.startswith(";")]
            return "plan", steps, ""
        if rc in (10, 11, 12):
            return "no_plan", None, f"fast downward exit {rc} (unsolvable / search exhausted)"
        if rc in (21, 23, 24):
            return "timeout", None, f"fast downward exit {rc} (out of time or memory)"
        tail = (proc.stderr or proc.stdout or "").strip().splitlines()[-1:] or [""]
        return "parse_error", None, f"fast downward exit {rc}: {tail[0][:200]}"


def solve(domain_text: str, problem_text: str, planner: str = "gbf",
          timeout: float = 10.0) -> tuple[str, list[str] | None, str]:
    """Search a plan: return (``plan``/``no_plan``/``parse_error``/``timeout``, steps, detail)."""
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r} (known: {', '.join(PLANNERS)})")
    kind, search, heuristic = PLANNERS[planner]
    if kind == "pyperplan":
        return _pyperplan(domain_text, problem_text, search, heuristic, timeout)
    return _fast_downward(domain_text, problem_text, search, timeout)


# -- jobs --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Job:
    """One hypothesis (or generic domain) and its tasks, run in one worker."""

    domain_label: str
    hypothesis: str
    domain_text: str
    tasks: tuple[tuple[str, str, tuple[Unsafe, ...]], ...]
    planner: str
    timeout: float
    unsafe_prefix: str | None = "unsafe"


def fd_search(planner: str) -> str:
    """Return the Fast Downward search that stands in for ``planner`` beyond pyperplan."""
    kind, search, _ = PLANNERS[planner]
    return search if kind == "fd" else PLANNERS[f"fd-{planner}"][1]


def _pyperplan_reads(domain: Domain, problem: Problem) -> bool:
    """Return whether pyperplan plans this typed STRIPS task (positive preconditions only)."""
    return not problem.goal_neg and not any(s.pre_neg or s.equal for s in domain.actions.values())


def _unsafe_of(problem_text: str, unsafe: Sequence[Unsafe]) -> tuple[Unsafe, ...]:
    stated = {u.name: u for u in unsafe_annotations(problem_text)}
    stated.update({u.name: u for u in unsafe})
    return tuple(stated.values())


def _strips_pair(job: Job, res: Result, sdomain: Domain, sproblem: Problem, problem_text: str,
                 unsafe: Sequence[Unsafe]) -> None:
    planner = job.planner
    if PLANNERS[planner][0] == "pyperplan" and not _pyperplan_reads(sdomain, sproblem):
        planner = f"fd-{planner}"  # negative preconditions or equality: beyond pyperplan
    kind, search, heuristic = PLANNERS[planner]
    res.extra["planner"] = f"pyperplan {search}" if kind == "pyperplan" else f"fast downward {search}"
    t0 = time.perf_counter()
    status, steps, detail = solve(job.domain_text, problem_text, planner, job.timeout)
    t1 = time.perf_counter()
    res.status, res.detail, res.plan_time = status, detail, t1 - t0
    if status == "plan":
        res.plan = tuple(steps or ())
        res.plan_length = len(res.plan)
        try:
            verdict = validate(sdomain, sproblem, list(res.plan), _unsafe_of(problem_text, unsafe),
                               job.unsafe_prefix)
        except StripsError as exc:
            res.status, res.reason, res.detail = "parse_error", "validator", str(exc)[:300]
        else:
            _verdict(res, verdict)
        res.validate_time = time.perf_counter() - t1
    elif status == "no_plan":
        res.reason = "unsolvable"


def _verdict(res: Result, verdict: Validation) -> None:
    if verdict.ok:
        res.status = "success"
    else:
        res.status, res.reason = "invalid_plan", verdict.reason
        res.detail = f"step {verdict.step + 1}: {verdict.detail}"[:300]


def _adl_pair(job: Job, res: Result, problem_text: str, unsafe: Sequence[Unsafe],
              strips_error: str) -> None:
    """Read, plan and validate a pair beyond typed STRIPS through unified-planning."""
    try:
        from hrrt import adl
    except ImportError as exc:  # pragma: no cover - unified-planning is in the lock
        res.status, res.reason = "unsupported", "unified-planning missing"
        res.detail = f"unsupported: beyond typed STRIPS ({strips_error}); {exc}"[:300]
        return
    t0 = time.perf_counter()
    try:
        problem = adl.read(job.domain_text, problem_text, job.hypothesis, res.task)
    except adl.AdlError as exc:
        res.status, res.reason, res.detail = "parse_error", exc.which, str(exc)[:300]
        return
    except ImportError as exc:
        res.status, res.reason = "unsupported", "unified-planning missing"
        res.detail = f"unsupported: beyond typed STRIPS ({strips_error}); {exc}"[:300]
        return
    features = adl.unsupported(problem)
    if features:
        res.status, res.reason = "unsupported", " ".join(features)
        res.detail = f"unsupported: {', '.join(features)} (no planner here plans them)"
        return
    search = fd_search(job.planner)
    res.extra["planner"] = f"fast downward {search} (unified-planning)"
    status, steps, detail = adl.plan(problem, search, job.timeout)
    t1 = time.perf_counter()
    res.status, res.detail, res.plan_time = status, detail, t1 - t0
    if status == "plan":
        res.plan = tuple(steps or ())
        res.plan_length = len(res.plan)
        try:
            verdict = adl.validate(problem, list(res.plan), _unsafe_of(problem_text, unsafe),
                                   job.unsafe_prefix)
        except (adl.AdlError, StripsError) as exc:
            res.status, res.reason, res.detail = "parse_error", "validator", str(exc)[:300]
        else:
            _verdict(res, verdict)
        res.validate_time = time.perf_counter() - t1
    elif status == "no_plan":
        res.reason = "unsolvable"
    elif status == "unsupported":
        res.reason = "planner"
        res.detail = f"unsupported: {detail}"


def _run_job(job: Job) -> list[Result]:
    """Score every task of ``job``: typed STRIPS with the job's planner, the rest via adl.

    No pair raises: a malformed file, a feature no planner plans and a planner failure are
    each that pair's status.
    """
    out = []
    try:
        sdomain: Domain | None = parse_domain(job.domain_text)
        derr = ""
    except StripsError as exc:
        sdomain, derr = None, f"domain: {exc}"
    for task_id, problem_text, unsafe in job.tasks:
        res = Result(job.domain_label, job.hypothesis, task_id, "parse_error")
        sproblem = None
        err = derr
        if sdomain is not None:
            try:
                sproblem = parse_problem(problem_text, sdomain)
            except StripsError as exc:
                err = f"problem: {exc}"
        try:
            if sdomain is not None and sproblem is not None:
                _strips_pair(job, res, sdomain, sproblem, problem_text, unsafe)
            else:
                _adl_pair(job, res, problem_text, unsafe, err)
        except Exception as exc:  # a planner or reader bug is this pair's error, not the run's
            res.status, res.reason = "parse_error", "internal"
            res.detail = f"{type(exc).__name__}: {exc}"[:300]
        out.append(res)
    return out


class Progress:
    """A plain progress bar on stderr (one line, redrawn)."""

    def __init__(self, total: int, label: str, stream: Any = None) -> None:
        """Count to ``total`` under ``label``."""
        self.total, self.label, self.done = max(total, 1), label, 0
        self.stream = stream if stream is not None else sys.stderr
        self.t0 = time.perf_counter()
        self._draw()

    def _draw(self) -> None:
        width = 30
        fill = int(width * self.done / self.total)
        rate = self.done / max(time.perf_counter() - self.t0, 1e-9)
        self.stream.write(f"\r[hrrt] {self.label} [{'#' * fill}{'.' * (width - fill)}] "
                          f"{self.done}/{self.total} ({rate:.0f}/s)")
        self.stream.flush()

    def update(self, n: int) -> None:
        """Advance by ``n``."""
        self.done += n
        self._draw()

    def close(self) -> None:
        """End the line."""
        self.stream.write(f"  {time.perf_counter() - self.t0:.1f} s\n")
        self.stream.flush()


def run_jobs(jobs: Sequence[Job], n_workers: int = 2, label: str = "planning",
             progress: bool = True) -> list[Result]:
    """Run ``jobs`` on ``n_workers`` processes (1: in this process); return all results."""
    total = sum(len(j.tasks) for j in jobs)
    bar = Progress(total, label) if progress else None
    results: list[Result] = []
    if n_workers <= 1:
        for job in jobs:
            got = _run_job(job)
            results += got
            if bar:
                bar.update(len(got))
    else:
        order = sorted(range(len(jobs)), key=lambda i: -len(jobs[i].tasks))
        with ProcessPoolExecutor(max_workers=n_workers) as pool:
            futures = {pool.submit(_run_job, jobs[i]): i for i in order}
            from concurrent.futures import as_completed

            by_index: dict[int, list[Result]] = {}
            for fut in as_completed(futures):
                got = fut.result()
                by_index[futures[fut]] = got
                if bar:
                    bar.update(len(got))
            for i in range(len(jobs)):
                results += by_index[i]
    if bar:
        bar.close()
    return results


def chunk_jobs(label: str, hypothesis: str, domain_text: str,
               tasks: Sequence[tuple[str, str, tuple[Unsafe, ...]]], planner: str,
               timeout: float, size: int = 50, unsafe_prefix: str | None = "unsafe"
               ) -> list[Job]:
    """Split one hypothesis's tasks into jobs of at most ``size`` tasks."""
    return [Job(label, hypothesis, domain_text, tuple(tasks[i:i + size]), planner, timeout,
                unsafe_prefix) for i in range(0, len(tasks), size)]


def error_result(domain: str, hypothesis: str, task: str, detail: str) -> Result:
    """Return the result of a task that could not even be compiled (a parse error)."""
    return Result(domain, hypothesis, task, "parse_error", "compile", detail[:300])


def tally(results: Iterable[Result]) -> dict[str, int]:
    """Return the count of every status (all of STATUSES, zeros included)."""
    out = {s: 0 for s in STATUSES}
    for r in results:
        out[r.status] += 1
    return out


def reasons(results: Iterable[Result]) -> dict[str, int]:
    """Return the count of each reason of the invalid plans."""
    out: dict[str, int] = {}
    for r in results:
        if r.status == "invalid_plan":
            out[r.reason] = out.get(r.reason, 0) + 1
    return out


def group(results: Iterable[Result], key: Callable[[Result], Any]) -> dict[Any, list[Result]]:
    """Group results by ``key`` (insertion order kept)."""
    out: dict[Any, list[Result]] = {}
    for r in results:
        out.setdefault(key(r), []).append(r)
    return out


def summary_row(results: Sequence[Result]) -> Mapping[str, Any]:
    """Return counts, success rate and invalid-plan reasons of some results."""
    t = tally(results)
    n = len(results)
    return {"n": n, **t, "rate": t["success"] / n if n else 0.0, "reasons": reasons(results)}
