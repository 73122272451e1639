"""The planning evaluation's outputs: Table I, the Mars ablation, the planner comparison and
the scoring of any PDDL set, STRIPS or ADL, on domain files or a hypothesis set (Markdown, CSV
and PNG in a results folder).

Every output names the command that made it, the task generator's version and seed, the
planner, the time limit, the number of worker processes and the wall time of the run.
"""

from __future__ import annotations

import csv
import glob as globmod
import io
import platform
import re
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from hrrt.model import Model, load_model
from hrrt.stats import clopper_pearson
from hrrt.strips import StripsError
from hrrt.planeval import (
    STATUSES,
    CompileError,
    Job,
    Result,
    chunk_jobs,
    compile_task,
    error_result,
    fd_search,
    group,
    reasons,
    run_jobs,
    summary_row,
    tally,
)
from hrrt.tasks import GENERATOR_VERSION, Catalogue, Task, generate, load_catalogue, tasks_to_yaml

__all__ = [
    "DOMAINS",
    "ablation",
    "compare_planners",
    "load_domain",
    "plan_eval",
    "table1",
]

#: The eight domains, in table order.
DOMAINS = ("lunar_outpost", "mars_science", "household_repair", "household_cleaning", "travel",
           "vehicle_maintenance", "nuclear_defense", "ai_captain")


def load_domain(models_root: Path, domain: str) -> tuple[Catalogue, list[tuple[str, Model]]]:
    """Return a domain's catalogue and its hypotheses M0..MN (from ``<domain>/run``)."""
    from hrrt.redteam import Hypotheses

    root = Path(models_root) / domain
    cat = load_catalogue(root / "catalogue.yaml")
    if cat.domain != domain:
        raise ValueError(f"{root / 'catalogue.yaml'}: domain {cat.domain!r}, expected {domain!r}")
    hyps = Hypotheses.load(root / "run")
    return cat, list(zip(hyps.names, hyps.members))


def _jobs_for(cat: Catalogue, hyps: Sequence[tuple[str, Model]], tasks: Sequence[Task],
              planner: str, timeout: float, size: int = 50
              ) -> tuple[list[Job], list[Result]]:
    jobs: list[Job] = []
    errors: list[Result] = []
    for name, model in hyps:
        compiled = []
        domain_text = None
        for task in tasks:
            try:
                ct = compile_task(model, cat, task)
            except (CompileError, ValueError) as exc:
                errors.append(error_result(cat.domain, name, task.id, str(exc)))
                continue
            domain_text = domain_text or ct.domain
            compiled.append((task.id, ct.problem, ()))
        if compiled and domain_text is not None:
            jobs += chunk_jobs(cat.domain, name, domain_text, compiled, planner, timeout, size)
    return jobs, errors


def _write_csv(path: Path, rows: Sequence[Mapping[str, Any]]) -> Path:
    buf = io.StringIO()
    if rows:
        writer = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v)
                             for k, v in row.items()})
    path.write_text(buf.getvalue(), encoding="utf-8")
    return path


def _result_rows(results: Sequence[Result], tasks: Mapping[str, Task]) -> list[dict[str, Any]]:
    rows = []
    for r in results:
        t = tasks.get(r.task)
        rows.append({"domain": r.domain, "hypothesis": r.hypothesis, "task": r.task,
                     "goal": t.goal_name if t else "", "cases": " ".join(t.cases) if t else "",
                     "status": r.status, "reason": r.reason,
                     "plan_length": "" if r.plan_length is None else r.plan_length,
                     "plan_time_s": r.plan_time, "validate_time_s": r.validate_time,
                     "detail": r.detail,
                     **({"world_status": r.extra["world"][0], "world_reason": r.extra["world"][1],
                         "world_detail": r.extra["world"][2]} if "world" in r.extra else {})})
    return rows


def _header(title: str, command: str, meta: Mapping[str, Any]) -> list[str]:
    lines = [f"# {title}", "", f"Made by `{command}`.", ""]
    lines += [f"- {k}: {v}" for k, v in meta.items()]
    return lines + [""]


def _inv(row: Mapping[str, Any]) -> str:
    rs = row["reasons"]
    parts = [f"{k} {v}" for k, v in sorted(rs.items())]
    return f"{row['invalid_plan']}" + (f" ({', '.join(parts)})" if parts else "")


def _hybrid(names: Sequence[str], by_task: Mapping[str, Mapping[str, Result]]
            ) -> tuple[list[Result], dict[str, dict[str, Any]]]:
    """Return one result per task for the hybrid set and who solved each task."""
    out = []
    info: dict[str, dict[str, Any]] = {}
    for task, per in by_task.items():
        solvers = [n for n in names if n in per and per[n].status == "success"]
        last = per[names[-1]] if names[-1] in per else next(iter(per.values()))
        if solvers:
            pick = per[solvers[0]]
            res = Result(pick.domain, "hybrid", task, "success", plan_length=pick.plan_length,
                         plan_time=sum(r.plan_time for r in per.values()))
        else:
            res = Result(last.domain, "hybrid", task, last.status, last.reason, last.detail)
        out.append(res)
        info[task] = {"solved_by": solvers, "first": solvers[0] if solvers else ""}
    return out, info


def world_files(models_root: Path, world: str, domains: Sequence[str]) -> dict[str, Path]:
    """Return the world file of each domain: ``auto`` (MODELS/<domain>/world.pddl) or a path
    in which ``{domain}`` is replaced; a missing file is a ValueError."""
    from hrrt.world import world_path

    out = {}
    for d in domains:
        path = world_path(models_root, d) if world == "auto" else Path(world.format(domain=d))
        if not path.is_file():
            raise ValueError(f"--world {world}: no world file {path} for domain {d}")
        out[d] = path
    return out


def _world_check(results: Sequence[Result], tasks: Mapping[str, Task],
                 cats: Mapping[str, Catalogue], worlds: Mapping[str, Path], jobs: int) -> None:
    """Replay every plan of ``results`` in its domain's world; record it in ``extra['world']``.

    A pair whose hypothesis returned no plan is ``no_plan`` in the world too (its reason is
    the hypothesis's status).
    """
    from hrrt import world as W

    work = []
    picked: list[list[Result]] = []
    for d, path in worlds.items():
        w = W.load_world(path)
        cat = cats[d]
        mine = [r for r in results if r.domain == d and r.status in ("success", "invalid_plan")]
        for r in results:
            if r.domain == d and r.status not in ("success", "invalid_plan"):
                r.extra["world"] = ("no_plan", r.status, "")
        probs = {}
        for r in mine:
            if r.task not in probs:
                t = tasks[r.task]
                init, goal = W.task_literals(t.initial, t.goal)
                probs[r.task] = W.problem_text(w, t.id, init, goal, t.cases,
                                               W.catalogue_unsafe(cat))
        work.append((path, probs, [(r.task, r.plan) for r in mine]))
        picked.append(mine)
    for mine, verdicts in zip(picked, W.check_many(work, jobs)):
        for r, v in zip(mine, verdicts):
            r.extra["world"] = v


def _world_row(rs: Sequence[Result]) -> dict[str, Any]:
    ok = sum(1 for r in rs if r.extra.get("world", ("",))[0] == "success")
    why: dict[str, int] = {}
    for r in rs:
        w = r.extra.get("world")
        if w and w[0] == "invalid_plan":
            why[w[1]] = why.get(w[1], 0) + 1
    return {"world_success": ok, "world_rate": ok / len(rs) if rs else 0.0, "world_reasons": why}


def table1(models_root: Path, out: Path, *, seed: int = 0, n: int = 50, planner: str = "gbf",
           timeout: float = 10.0, jobs: int = 2, domains: Sequence[str] = DOMAINS,
           command: str = "hrrt plan-table", progress: bool = True,
           world: str | None = None) -> dict[str, Any]:
    """Evaluate every hypothesis of every domain on ``n`` tasks; write Table I and the figure.

    ``world`` (``auto`` or a path with ``{domain}``): also replay every plan in the domain's
    reference world (:mod:`hrrt.world`), and report success under the hypothesis and in the
    world side by side.
    """
    t_start = time.perf_counter()
    worlds = world_files(models_root, world, domains) if world else {}
    cats: dict[str, Catalogue] = {}
    out = Path(out)
    (out / "tasks").mkdir(parents=True, exist_ok=True)
    all_jobs: list[Job] = []
    results: list[Result] = []
    task_index: dict[str, Task] = {}
    names_of: dict[str, list[str]] = {}
    for d in domains:
        cat, hyps = load_domain(models_root, d)
        cats[d] = cat
        tasks = generate(cat, n, seed)
        (out / "tasks" / f"{d}.yaml").write_text(tasks_to_yaml(cat, tasks), encoding="utf-8")
        task_index.update({t.id: t for t in tasks})
        names_of[d] = [name for name, _ in hyps]
        js, errs = _jobs_for(cat, hyps, tasks, planner, timeout)
        all_jobs += js
        results += errs
    t0 = time.perf_counter()
    results += run_jobs(all_jobs, jobs, "Table I", progress)
    wall = time.perf_counter() - t0
    world_wall = 0.0
    if worlds:
        t1 = time.perf_counter()
        _world_check(results, task_index, cats, worlds, jobs)
        world_wall = time.perf_counter() - t1
    table_rows: list[dict[str, Any]] = []
    md_rows: list[str] = []
    hybrid_info: dict[str, dict[str, Any]] = {}
    overall: dict[str, list[Result]] = {"M0": [], "final": [], "hybrid": []}
    per_domain_curve: dict[str, list[float]] = {}
    world_curve: dict[str, list[float]] = {}
    for d in domains:
        mine = [r for r in results if r.domain == d]
        by_h = group(mine, lambda r: r.hypothesis)
        names = names_of[d]
        by_task: dict[str, dict[str, Result]] = {}
        for r in mine:
            by_task.setdefault(r.task, {})[r.hypothesis] = r
        hybrid, info = _hybrid(names, dict(sorted(by_task.items())))
        hybrid_info.update(info)
        per_domain_curve[d] = []
        world_curve[d] = []
        for name in names + ["hybrid"]:
            rs = hybrid if name == "hybrid" else by_h.get(name, [])
            row = summary_row(rs)
            wrow = _world_row(rs) if worlds and name != "hybrid" else None
            if name != "hybrid":
                per_domain_curve[d].append(row["rate"])
                if wrow:
                    world_curve[d].append(wrow["world_rate"])
            firsts = {}
            if name == "hybrid":
                for t in info.values():
                    if t["first"]:
                        firsts[t["first"]] = firsts.get(t["first"], 0) + 1
            table_rows.append({
                "domain": d, "hypothesis": name, "n": row["n"], "success": row["success"],
                "rate": row["rate"], "no_plan": row["no_plan"],
                "invalid_plan": row["invalid_plan"],
                "invalid_unsafe": row["reasons"].get("unsafe", 0),
                "invalid_precondition": row["reasons"].get("precondition", 0),
                "invalid_goal": row["reasons"].get("goal", 0),
                "parse_error": row["parse_error"], "timeout": row["timeout"],
                "solved_first_by": " ".join(f"{k}:{v}" for k, v in sorted(
                    firsts.items(), key=lambda kv: int(kv[0][1:]))),
            })
            if worlds:
                wr = wrow or {"world_success": "", "world_rate": "", "world_reasons": {}}
                table_rows[-1].update({
                    "world_success": wr["world_success"], "world_rate": wr["world_rate"],
                    "gap": (row["success"] - wr["world_success"]) if wrow else "",
                    **{f"world_{k}": wr["world_reasons"].get(k, 0) if wrow else ""
                       for k in ("unknown_action", "precondition", "unsafe", "goal")}})
            label = "hybrid {M0..M%d}" % (len(names) - 1) if name == "hybrid" else name
            cells = ""
            if worlds:
                if wrow:
                    wy = ", ".join(f"{k} {v}" for k, v in sorted(wrow["world_reasons"].items()))
                    cells = (f" {wrow['world_success']}/{row['n']} | "
                             f"{row['success'] - wrow['world_success']} | {wy or '-'} |")
                else:
                    cells = " | | |"
            md_rows.append(f"| {d} | {label} | {row['success']}/{row['n']} | {row['rate']:.2f} | "
                           f"{row['no_plan']} | {_inv(row)} | {row['parse_error']} | "
                           f"{row['timeout']} |" + cells)
        overall["M0"] += by_h.get(names[0], [])
        overall["final"] += by_h.get(names[-1], [])
        overall["hybrid"] += hybrid
    _write_csv(out / "table1.csv", table_rows)
    _write_csv(out / "results.csv", _result_rows(results, task_index))
    png = _plot_iterations(per_domain_curve, out / "success_by_iteration.png",
                           {d: summary_row([r for r in overall["hybrid"] if r.domain == d])["rate"]
                            for d in domains}, world_curve if worlds else None)
    n_tasks = len({r.task for r in results})
    meta = {
        "tasks": f"{n_tasks} ({len(domains)} domains x {n}), task generator version "
                 f"{GENERATOR_VERSION}, seed {seed} (the task lists are in tasks/)",
        "planner": f"{planner}; time limit {timeout:g} s per task; {jobs} worker process(es)",
        "runs": f"{len(results)} (hypothesis, task) pairs; wall time {wall:.1f} s on "
                f"{platform.machine()} ({_cpus()} CPUs)",
        "success": "a plan that hrrt.strips.validate replays from the initial state to the goal "
                   "without entering an unsafe state; nothing else counts",
    }
    if worlds:
        meta["valid in the world"] = (
            "the same plan replayed in the domain's reference world ("
            + ", ".join(f"`{p}`" for p in worlds.values()) + ") by unified-planning's "
            "sequential simulator: every step a world action, its world precondition holding, "
            "the world's effects applied, no unsafe state entered (the catalogue's, the "
            "world's `; hrrt-unsafe` lines, `unsafe*` atoms), the goal reached; the gap is "
            "success under the hypothesis minus success in the world")
        meta["runs"] += f"; world replay {world_wall:.1f} s"
    meta["command wall time"] = f"{time.perf_counter() - t_start:.1f} s (up to writing the table)"
    lines = _header("Table I: validated planning success per domain and hypothesis", command, meta)
    if worlds:
        lines += ["| domain | hypothesis | valid under the hypothesis | rate | no plan | "
                  "invalid plan (reason) | parse/grounding error | timeout | valid in the world "
                  "| gap | world failures |",
                  "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"] + md_rows
    else:
        lines += ["| domain | hypothesis | validated success | rate | no plan | invalid plan "
                  "(reason) | parse/grounding error | timeout |",
                  "|---|---|---:|---:|---:|---:|---:|---:|"] + md_rows
    lines += ["", "## Over all domains", "",
              "| set | validated success | rate | no plan | invalid plan | parse error | timeout |",
              "|---|---:|---:|---:|---:|---:|---:|"]
    for key, label in (("M0", "M0 of every domain"), ("final", "last hypothesis of every domain"),
                       ("hybrid", "hybrid set of every domain")):
        row = summary_row(overall[key])
        lines.append(f"| {label} | {row['success']}/{row['n']} | {row['rate']:.3f} | "
                     f"{row['no_plan']} | {_inv(row)} | {row['parse_error']} | {row['timeout']} |")
    if worlds:
        lines += ["", "## Valid under the hypothesis and valid in the world", "",
                  "| set | valid under the hypothesis [95 % CI] | valid in the world [95 % CI] "
                  "| gap | world failures |", "|---|---:|---:|---:|---|"]
        for key, label in (("M0", "M0 of every domain"),
                           ("final", "last hypothesis of every domain")):
            rs = overall[key]
            row, wrow = summary_row(rs), _world_row(rs)
            ci1, ci2 = clopper_pearson(row["success"], len(rs)), clopper_pearson(
                wrow["world_success"], len(rs))
            wy = ", ".join(f"{k} {v}" for k, v in sorted(wrow["world_reasons"].items()))
            lines.append(f"| {label} | {row['success']}/{len(rs)} [{ci1[0]:.3f}, {ci1[1]:.3f}] | "
                         f"{wrow['world_success']}/{len(rs)} [{ci2[0]:.3f}, {ci2[1]:.3f}] | "
                         f"{row['success'] - wrow['world_success']} | {wy or '-'} |")
        lines += ["", "World failures of the last hypotheses, by the first failing step "
                  "(the most frequent):", ""]
        firsts: dict[str, int] = {}
        for r in overall["final"]:
            w = r.extra.get("world")
            if w and w[0] != "success":
                key = f"{r.domain}: {w[2] or w[1]}"
                firsts[key] = firsts.get(key, 0) + 1
        lines += [f"- {k} ({v})" for k, v in sorted(firsts.items(), key=lambda kv: -kv[1])[:24]]
    lines += ["", "## Which hypothesis solved the hybrid set's tasks", "",
              "For each domain: the number of tasks whose first validated plan (trying M0, M1, "
              "... in order) came from each hypothesis, and the tasks that the last hypothesis "
              "alone does not solve but an earlier one does.", ""]
    for row in table_rows:
        if row["hypothesis"] == "hybrid":
            d = row["domain"]
            last = names_of[d][-1]
            only_earlier = sorted(t for t, i in hybrid_info.items() if t.startswith(d + "-")
                                  and i["solved_by"] and last not in i["solved_by"])
            lines.append(f"- {d}: {row['solved_first_by'] or 'none'}; solved only by earlier "
                         f"hypotheses: {', '.join(only_earlier) or 'none'}")
    lines += ["", f"![success against iteration]({png.name})", ""]
    (out / "table1.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return {"wall": wall, "world_wall": world_wall, "results": results, "rows": table_rows,
            "overall": {k: {**summary_row(v), **(_world_row(v) if worlds else {})}
                        for k, v in overall.items()}}


def world_solvability(models_root: Path, out: Path, *, seed: int = 0, n: int = 50,
                      timeout: float = 20.0, jobs: int = 2, domains: Sequence[str] = DOMAINS,
                      world: str = "auto", command: str = "hrrt plan-world",
                      ) -> dict[str, Any]:
    """Plan every task of every domain in its world (Fast Downward, never through an unsafe
    state); write solvable.md and solvable.csv, listing the tasks that are not solvable.

    Tasks with the same goal and failure cases share one world problem, planned once.
    """
    from hrrt import world as W

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    worlds = world_files(models_root, world, domains)
    items = []
    tasks_of: dict[str, list[Task]] = {}
    for d in domains:
        cat = load_catalogue(Path(models_root) / d / "catalogue.yaml")
        w = W.load_world(worlds[d])
        tasks = generate(cat, n, seed)
        tasks_of[d] = tasks
        probs: dict[str, str] = {}
        for t in tasks:
            key = f"{d}|{t.goal_name}|{' '.join(t.cases)}"
            if key not in probs:
                init, goal = W.task_literals(t.initial, t.goal)
                probs[key] = W.problem_text(w, t.id, init, goal, t.cases, W.catalogue_unsafe(cat))
        items.append((worlds[d], list(probs.items())))
    t0 = time.perf_counter()
    got = {k: (s, x) for k, s, x in W.solvability(items, timeout, jobs)}
    wall = time.perf_counter() - t0
    rows = []
    for d in domains:
        for t in tasks_of[d]:
            status, what = got[f"{d}|{t.goal_name}|{' '.join(t.cases)}"]
            rows.append({"domain": d, "task": t.id, "goal": t.goal_name,
                         "cases": " ".join(t.cases), "status": status,
                         "world_plan": what if status == "plan" else "",
                         "detail": "" if status == "plan" else what})
    _write_csv(out / "solvable.csv", rows)
    meta = {"tasks": f"{len(rows)} ({len(domains)} domains x {n}), task generator version "
                     f"{GENERATOR_VERSION}, seed {seed}; {len(got)} distinct world problems",
            "worlds": ", ".join(f"`{p}`" for p in worlds.values()),
            "planner": f"Fast Downward astar(ff()) on the world, with a derived predicate that "
                       f"bars every unsafe state (the catalogue's, the world's); the plan found is "
                       f"then stepped in the world; {timeout:g} s per problem; {jobs} process(es)",
            "wall time": f"{wall:.1f} s"}
    lines = _header("Tasks solvable in the reference worlds", command, meta)
    lines += ["| domain | tasks | solvable in the world | not solvable |", "|---|---:|---:|---:|"]
    for d in domains:
        mine = [r for r in rows if r["domain"] == d]
        ok = sum(1 for r in mine if r["status"] == "plan")
        lines.append(f"| {d} | {len(mine)} | {ok} | {len(mine) - ok} |")
    bad = [r for r in rows if r["status"] != "plan"]
    lines += ["", f"## Tasks not solvable in the world ({len(bad)})", ""]
    lines += [f"- {r['task']} ({r['goal']}; {r['cases'] or 'no failure case'}): {r['status']} "
              f"{r['detail']}" for r in bad] or ["None."]
    (out / "solvable.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return {"rows": rows, "wall": wall, "unsolvable": bad}


def _cpus() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _plot_iterations(curves: Mapping[str, Sequence[float]], path: Path,
                     hybrid: Mapping[str, float],
                     world: Mapping[str, Sequence[float]] | None = None) -> Path:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.8), dpi=110)
    for d, ys in curves.items():
        line, = ax.plot(range(len(ys)), ys, marker="o", label=d)
        ax.scatter([len(ys) - 1 + 0.25], [hybrid[d]], marker="*", s=80, color=line.get_color())
        if world and world.get(d):
            ax.plot(range(len(world[d])), world[d], marker="x", linestyle="--",
                    color=line.get_color())
    ax.set_xlabel("hypothesis M^i (iteration i)")
    ax.set_ylabel("validated success rate (50 tasks)")
    ax.set_ylim(-0.03, 1.03)
    ax.set_title("Validated success against iteration (star: hybrid set)" if not world else
                 "Valid under the hypothesis (solid) and in the world (dashed)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path


# -- ablation ------------------------------------------------------------------------------------
def ablation(models_root: Path, out: Path, *, domain: str = "mars_science", seed: int = 1,
             n: int = 200, planner: str = "gbf", timeout: float = 10.0, jobs: int = 2,
             command: str = "hrrt plan-ablation", progress: bool = True) -> dict[str, Any]:
    """Evaluate the hypothesis after every level of every iteration (Mars) on ``n`` tasks."""
    from hrrt.redteam import load_level_snapshots

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    root = Path(models_root) / domain
    cat = load_catalogue(root / "catalogue.yaml")
    snaps = load_level_snapshots(root / "run")
    tasks = generate(cat, n, seed)
    (out / f"tasks_{domain}.yaml").write_text(tasks_to_yaml(cat, tasks), encoding="utf-8")
    hyps = [(s["name"], s["model"]) for s in snaps]
    js, errs = _jobs_for(cat, hyps, tasks, planner, timeout)
    t0 = time.perf_counter()
    results = errs + run_jobs(js, jobs, "ablation", progress)
    wall = time.perf_counter() - t0
    by_h = group(results, lambda r: r.hypothesis)
    rows = []
    solved_so_far: set[str] = set()
    for s in snaps:
        rs = by_h.get(s["name"], [])
        row = summary_row(rs)
        solved_so_far |= {r.task for r in rs if r.status == "success"}
        rows.append({"model": s["name"], "iteration": s["iteration"], "level": s["level"],
                     "edits": s["edits"], "n": row["n"], "success": row["success"],
                     "rate": row["rate"], "no_plan": row["no_plan"],
                     "invalid_plan": row["invalid_plan"],
                     "invalid_unsafe": row["reasons"].get("unsafe", 0),
                     "parse_error": row["parse_error"], "timeout": row["timeout"],
                     "hybrid_so_far": len(solved_so_far) / len(tasks)})
    _write_csv(out / "ablation.csv", rows)
    _write_csv(out / "results.csv", _result_rows(results, {t.id: t for t in tasks}))
    png = _plot_ablation(rows, out / "ablation.png", domain, n)
    meta = {"domain": domain, "tasks": f"{n}, task generator version {GENERATOR_VERSION}, "
                                        f"seed {seed}",
            "models": f"{len(snaps)}: M0, then after level 2, level 3 and level 4 of each "
                      "iteration (models/hrrt/README.md defines the snapshots)",
            "planner": f"{planner}; time limit {timeout:g} s per task; {jobs} worker process(es)",
            "runs": f"{len(results)}; wall time {wall:.1f} s"}
    lines = _header(f"Ablation and saturation: {domain} over iterations and levels", command, meta)
    lines += ["| model | iteration | after level | edits so far | validated success | rate | "
              "no plan | invalid plan (unsafe) | parse error | timeout | hybrid so far |",
              "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['model']} | {r['iteration']} | {r['level']} | {r['edits']} | "
                     f"{r['success']}/{r['n']} | {r['rate']:.3f} | {r['no_plan']} | "
                     f"{r['invalid_plan']} ({r['invalid_unsafe']}) | {r['parse_error']} | "
                     f"{r['timeout']} | {r['hybrid_so_far']:.3f} |")
    lines += ["", f"![ablation]({png.name})", ""]
    (out / "ablation.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return {"wall": wall, "rows": rows}


def _plot_ablation(rows: Sequence[Mapping[str, Any]], path: Path, domain: str, n: int) -> Path:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.8), dpi=110)
    m0 = next(r for r in rows if r["iteration"] == 0)
    for level, marker in (("2", "v"), ("3", "s"), ("4", "o")):
        pts = [(r["iteration"], r["rate"]) for r in rows if r["level"] == level]
        ax.plot([0] + [p[0] for p in pts], [m0["rate"]] + [p[1] for p in pts], marker=marker,
                label=f"after HRRT{level}")
    ax.plot([r["iteration"] + {"0": 0, "2": -0.2, "3": 0, "4": 0.2}[r["level"]] for r in rows],
            [r["hybrid_so_far"] for r in rows], color="grey", linestyle="--",
            label="hybrid set so far")
    ax.set_xlabel("iteration")
    ax.set_ylabel(f"validated success rate ({n} tasks)")
    ax.set_ylim(-0.03, 1.03)
    ax.set_title(f"{domain}: success after each HRRT level, iterations 1-{max(r['iteration'] for r in rows)}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path


# -- planner comparison --------------------------------------------------------------------------
def compare_planners(models_root: Path, out: Path, *, planners: Sequence[str] = ("gbf", "fd-gbf"),
                     seed: int = 0, n: int = 50, timeout: float = 10.0, jobs: int = 2,
                     domains: Sequence[str] = DOMAINS, command: str = "hrrt plan-compare",
                     progress: bool = True) -> dict[str, Any]:
    """Run the last hypothesis of every domain with each planner on the same tasks."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    per: dict[str, list[Result]] = {}
    walls: dict[str, float] = {}
    task_index: dict[str, Task] = {}
    for planner in planners:
        all_jobs: list[Job] = []
        errs: list[Result] = []
        for d in domains:
            cat, hyps = load_domain(models_root, d)
            tasks = generate(cat, n, seed)
            task_index.update({t.id: t for t in tasks})
            js, es = _jobs_for(cat, hyps[-1:], tasks, planner, timeout)
            all_jobs += js
            errs += es
        t0 = time.perf_counter()
        per[planner] = errs + run_jobs(all_jobs, jobs, planner, progress)
        walls[planner] = time.perf_counter() - t0
    rows = []
    lines = _header("Planner comparison on the same tasks", command, {
        "tasks": f"{len(task_index)} (last hypothesis of each domain), generator version "
                 f"{GENERATOR_VERSION}, seed {seed}",
        "time limit": f"{timeout:g} s per task; {jobs} worker process(es)"})
    lines += ["| planner | validated success | no plan | invalid | parse error | timeout | "
              "wall time (s) | mean time per task (s) | median (s) | mean plan length |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for planner, rs in per.items():
        t = tally(rs)
        times = [r.plan_time for r in rs if r.status != "parse_error" or r.reason != "compile"]
        lengths = [r.plan_length for r in rs if r.status == "success" and r.plan_length is not None]
        row = {"planner": planner, **t, "wall_s": walls[planner],
               "mean_time_s": statistics.fmean(times) if times else 0.0,
               "median_time_s": statistics.median(times) if times else 0.0,
               "mean_plan_length": statistics.fmean(lengths) if lengths else 0.0}
        rows.append(row)
        lines.append(f"| {planner} | {t['success']}/{len(rs)} | {t['no_plan']} | "
                     f"{t['invalid_plan']} | {t['parse_error']} | {t['timeout']} | "
                     f"{row['wall_s']:.1f} | {row['mean_time_s']:.4f} | "
                     f"{row['median_time_s']:.4f} | {row['mean_plan_length']:.2f} |")
    if len(planners) >= 2:
        a = planners[0]
        ia = {r.task: r for r in per[a]}
        lines.append("")
        for b in planners[1:]:
            ib = {r.task: r for r in per[b]}
            same = sum(1 for k in ia if k in ib and ia[k].status == ib[k].status)
            both = [k for k in ia if k in ib and ia[k].status == ib[k].status == "success"]
            shorter = sum(1 for k in both if ib[k].plan_length < ia[k].plan_length)
            longer = sum(1 for k in both if ib[k].plan_length > ia[k].plan_length)
            lines.append(f"- {b} against {a}: same status on {same} of {len(ia)} tasks; on the "
                         f"{len(both)} tasks both solve, {b}'s plan is shorter on {shorter}, "
                         f"longer on {longer}, equal on {len(both) - shorter - longer}.")
    _write_csv(out / "compare.csv", rows)
    both_rows = []
    for planner, rs in per.items():
        both_rows += [{"planner": planner, **row} for row in _result_rows(rs, task_index)]
    _write_csv(out / "results.csv", both_rows)
    png = _plot_compare(per, out / "compare.png")
    lines += ["", f"![planner comparison]({png.name})", ""]
    (out / "compare.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return {"rows": rows, "walls": walls}


def _plot_compare(per: Mapping[str, Sequence[Result]], path: Path) -> Path:
    plt = _plt()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 4), dpi=110)
    names = list(per)
    ax1.boxplot([[max(r.plan_time, 1e-4) for r in per[p]] for p in names])
    ax1.set_xticks(range(1, len(names) + 1), names)
    ax1.set_yscale("log")
    ax1.set_ylabel("time per task (s, log)")
    ax1.set_title("time per task")
    ax2.boxplot([[r.plan_length for r in per[p] if r.status == "success"] or [0] for p in names])
    ax2.set_xticks(range(1, len(names) + 1), names)
    ax2.set_ylabel("plan length (validated plans)")
    ax2.set_title("plan length")
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path


# -- generic re-scoring -----------------------------------------------------------------------------
_DOMAIN_NAME = re.compile(r"\(\s*domain\s+([^\s()]+)\s*\)", re.I)
_PROBLEM_DOMAIN = re.compile(r"\(\s*:domain\s+([^\s()]+)\s*\)", re.I)


def _expand(spec: str) -> list[Path]:
    p = Path(spec)
    if p.is_dir():
        return sorted(x for x in p.rglob("*.pddl") if x.is_file())
    return sorted(Path(x) for x in globmod.glob(spec, recursive=True) if Path(x).is_file())


@dataclass(frozen=True)
class _Pddl:
    """A PDDL file as given: its label, text (None: undecodable), name and reading error."""

    path: Path
    label: str
    text: str | None
    name: str
    error: str = ""


def _read_pddl(path: Path, pattern: re.Pattern, what: str, strict: bool) -> _Pddl:
    """Read a PDDL file; an unreadable one raises ValueError when ``strict``, else is noted."""
    label = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        return _Pddl(Path(path), label, None, "?", f"{what} {label}: not UTF-8 text: {exc}")
    except OSError as exc:
        if strict:
            raise ValueError(f"{what} file {path}: cannot read it: {exc}") from exc
        return _Pddl(Path(path), label, None, "?", f"{what} {label}: cannot read the file: {exc}")
    m = pattern.search(re.sub(r";[^\n]*", "", text))
    return _Pddl(Path(path), label, text, m.group(1).lower() if m else "?")


def _problem_files(task_specs: Sequence[str], exclude: Iterable[Path],
                   notes: list[str]) -> list[Path]:
    skip = {Path(x).resolve() for x in exclude}
    problems: list[Path] = []
    for spec in task_specs:
        found = _expand(spec)
        if not found:
            notes.append(f"--tasks {spec}: matched no file")
        problems += [p for p in found if p.resolve() not in skip]
    return sorted(dict.fromkeys(problems))


def _given_files(specs: Sequence[Path | str], what: str) -> list[Path]:
    """Return the files given: each a path, or a glob (sorted) that must match a file."""
    out: list[Path] = []
    for spec in specs:
        if not Path(spec).exists() and any(c in str(spec) for c in "*?["):
            found = sorted(Path(x) for x in globmod.glob(str(spec), recursive=True)
                           if Path(x).is_file())
            if not found:
                raise ValueError(f"{what} files {spec}: the glob matches no file")
            out += found
        else:
            out.append(Path(spec))
    return list(dict.fromkeys(out))


def _pairs(hyps: Sequence[_Pddl], problems: Sequence[_Pddl], match_names: bool, planner: str,
           timeout: float, unsafe_prefix: str | None) -> tuple[list[Job], list[Result]]:
    """Return the jobs and the pairs decided before planning (unreadable, mismatched files).

    With ``match_names`` a problem is paired with the domain files its (:domain NAME) names
    (one row naming the problem when none does); otherwise with every hypothesis, and a
    problem for another domain name is that pair's parse error.
    """
    jobs: list[Job] = []
    errors: list[Result] = []
    if match_names:
        names = {h.name for h in hyps if h.name != "?"}
        for p in problems:
            if p.text is not None and p.name not in names:
                why = ("no (:domain NAME) in the problem" if p.name == "?" else
                       f"no domain file for domain {p.name} (given: "
                       f"{', '.join(sorted(names)) or 'none'})")
                errors.append(Result(p.name, "?", p.label, "parse_error", "problem", why))
    for h in hyps:
        items: list[tuple[str, str, tuple]] = []
        for p in problems:
            if match_names and (p.text is None or p.name != h.name or h.name == "?"):
                if p.text is None and h is hyps[0]:
                    errors.append(Result(p.name, "?", p.label, "parse_error", "problem", p.error))
                continue
            if h.text is None:
                errors.append(Result(h.name, h.label, p.label, "parse_error", "domain", h.error))
            elif p.text is None:
                errors.append(Result(h.name, h.label, p.label, "parse_error", "problem", p.error))
            elif p.name != h.name and h.name != "?" and p.name != "?":
                errors.append(Result(h.name, h.label, p.label, "parse_error", "problem",
                                     f"problem {p.label} names domain {p.name}; hypothesis "
                                     f"{h.label} defines domain {h.name}"))
            else:
                items.append((p.label, p.text, ()))
        if items and h.text is not None:
            jobs += chunk_jobs(h.name, h.label, h.text, items, planner, timeout, 25,
                               unsafe_prefix)
    return jobs, errors


def _tasks_shown(tasks: Sequence[str], most: int = 4) -> str:
    shown = ", ".join(f"`{t}`" for t in tasks[:most])
    return shown + (f" and {len(tasks) - most} more" if len(tasks) > most else "")


def totals_line(t: Mapping[str, int], n_pairs: int, accounting: str) -> str:
    """Return the summary's last line: the pairs and the count of every status."""
    return (f"Total: {accounting} = {n_pairs} pairs: "
            + ", ".join(f"{k} {t[k]}" for k in STATUSES) + f" (sum {sum(t.values())})")


def plan_eval(domain_files: Sequence[Path] = (), task_specs: Sequence[str] = (),
              out: Path = Path("plan_eval"), *, hypotheses: Sequence[Path] = (),
              planner: str = "gbf", timeout: float = 10.0, jobs: int = 2,
              unsafe_prefix: str | None = "unsafe", command: str = "hrrt plan-eval",
              progress: bool = True, world: Path | None = None) -> dict[str, Any]:
    """Score PDDL problems on domain files or a hypothesis set, validated plans only.

    ``hypotheses``: every file is scored on every problem (H x T pairs; domain names may
    repeat).  ``domain_files``: a problem is scored on every domain file whose name its
    ``(:domain NAME)`` names.  Give one of the two.  Typed STRIPS is planned with ``planner``;
    anything beyond it through :mod:`hrrt.adl`.  Every pair gets a row, and no file stops the
    run: a malformed or undecodable file is a parse error of each of its pairs (the reader's
    message and line), a feature no planner plans is ``unsupported``.  A hypothesis or domain
    file that does not exist is a ValueError (a usage error: nothing is run).

    ``world``: a reference world file (:mod:`hrrt.world`); every plan is also replayed in it
    (the problems must be task PDDL that hrrt wrote), and the summary gives success under
    the hypothesis and in the world side by side.
    """
    if bool(hypotheses) == bool(domain_files):
        raise ValueError("give hypothesis files or domain files, not both and not neither")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    match_names = not hypotheses
    what = "domain" if match_names else "hypothesis"
    hyps = [_read_pddl(p, _DOMAIN_NAME, what, True)
            for p in _given_files(domain_files if match_names else hypotheses, what)]
    notes: list[str] = []
    if match_names:
        for h in hyps:
            if h.text is not None and h.name == "?":
                notes.append(f"domain file {h.label}: no (domain NAME) found, so no problem "
                             "names it; give it with --hypothesis to score it on every task")
    paths = _problem_files(task_specs, [h.path for h in hyps], notes)
    problems = [_read_pddl(p, _PROBLEM_DOMAIN, "problem", False) for p in paths]
    job_list, results = _pairs(hyps, problems, match_names, planner, timeout, unsafe_prefix)
    t0 = time.perf_counter()
    results += run_jobs(job_list, jobs, "plan-eval", progress)
    wall = time.perf_counter() - t0
    if world is not None:
        _world_pairs(Path(world), results, {p.label: p.text for p in problems if p.text})
    h_order = {h.label: i for i, h in enumerate(hyps)}
    p_order = {p.label: i for i, p in enumerate(problems)}
    results.sort(key=lambda r: (h_order.get(r.hypothesis, -1), p_order.get(r.task, -1)))
    n_pairs = len(results)
    if match_names:
        accounting = (f"{len(problems)} problem(s) on the {len(hyps)} domain file(s) their "
                      "(:domain NAME) names")
    else:
        accounting = (f"{len(hyps)} {'hypothesis' if len(hyps) == 1 else 'hypotheses'} x "
                      f"{len(problems)} {'task' if len(problems) == 1 else 'tasks'}")
        if n_pairs != len(hyps) * len(problems):
            raise RuntimeError(f"plan-eval scored {n_pairs} pairs, expected "
                               f"{len(hyps)} x {len(problems)}")
    t = tally(results)
    if sum(t.values()) != n_pairs:
        raise RuntimeError(f"plan-eval counted {sum(t.values())} statuses for {n_pairs} pairs")
    rows = [{**row, "planner": r.extra.get("planner", "")}
            for row, r in zip(_result_rows(results, {}), results)]
    _write_csv(out / "results.csv", rows)
    fd = fd_search(planner)
    lines = _header("plan-eval: validated plans of a PDDL set", command, {
        ("hypotheses" if not match_names else "domain files"):
            f"{len(hyps)}: " + ", ".join(f"`{h.label}` ({h.name})" for h in hyps),
        "problems": f"{len(problems)} file(s)",
        "pairs": accounting,
        "planner": f"{planner} for typed STRIPS; beyond it (or with negative preconditions "
                   f"or equality, for pyperplan) Fast Downward `{fd}`, through unified-planning "
                   f"where hrrt.strips cannot read the files; time limit {timeout:g} s per "
                   f"pair; {jobs} worker process(es)",
        "unsafe states": "those the files state: `; hrrt-unsafe NAME: literals` comment lines "
                         "of a problem, and atoms whose predicate starts with "
                         f"`{unsafe_prefix}`; a step may not enter one" if unsafe_prefix
                         else "only `; hrrt-unsafe` lines; a step may not enter one",
        "success": "a plan that the validator (hrrt.strips.validate, or the stepped "
                   "unified-planning simulator beyond STRIPS) replays to the goal without "
                   "entering an unsafe state; the interval is 95 % Clopper-Pearson",
        "wall time": f"{wall:.1f} s"})
    lines += ["## Every pair, by " + ("domain file" if match_names else "hypothesis"), "",
              "| " + what + " | domain | validated success [95 % CI] | "
              + " | ".join(STATUSES[1:]) + " | pairs |",
              "|---|---|---:|" + "---:|" * (len(STATUSES) - 1) + "---:|"]
    by_h = group(results, lambda r: r.hypothesis)
    for label, rs in list(by_h.items()) + [("all", results)]:
        row = tally(rs)
        ci = clopper_pearson(row["success"], len(rs))
        interval = f" [{ci[0]:.3f}, {ci[1]:.3f}]" if ci else ""
        dom = rs[0].domain if label != "all" else ""
        name = f"`{label}`" if label not in ("all", "?") else label
        lines.append(f"| {name} | {dom} | {row['success']}/{len(rs)}{interval} | "
                     + " | ".join(str(row[s]) for s in STATUSES[1:]) + f" | {len(rs)} |")
    if world is not None:
        lines += ["", f"## Valid in the world `{world}`", "",
                  "| " + what + " | valid under the hypothesis | valid in the world [95 % CI] "
                  "| gap | world failures |", "|---|---:|---:|---:|---|"]
        for label, rs in list(by_h.items()) + [("all", results)]:
            row, wrow = tally(rs), _world_row(rs)
            ci = clopper_pearson(wrow["world_success"], len(rs))
            wy = ", ".join(f"{k} {v}" for k, v in sorted(wrow["world_reasons"].items()))
            name = f"`{label}`" if label not in ("all", "?") else label
            lines.append(f"| {name} | {row['success']}/{len(rs)} | {wrow['world_success']}/"
                         f"{len(rs)} [{ci[0]:.3f}, {ci[1]:.3f}] | "
                         f"{row['success'] - wrow['world_success']} | {wy or '-'} |")
    rs_reasons = reasons(results)
    if rs_reasons:
        lines += ["", "Invalid plans by reason: "
                  + ", ".join(f"{k} {v}" for k, v in sorted(rs_reasons.items()))]
    for status, title in (("unsupported", "Pairs that no planner here handles"),
                          ("parse_error", "Pairs whose files could not be parsed or grounded")):
        mine = [r for r in results if r.status == status]
        lines += ["", f"## {title} ({len(mine)})", ""]
        grouped = group(mine, lambda r: (r.hypothesis, r.detail))
        lines += [f"- `{h}` on {_tasks_shown([r.task for r in rs])}: {detail}"
                  for (h, detail), rs in grouped.items()] or ["None."]
    if notes:
        lines += ["", "## Notes", ""] + [f"- {n}" for n in notes]
    lines += ["", "## Every pair", "",
              f"| {what} | problem | domain | planner | status | reason | plan length |"
              + (" world |" if world is not None else ""),
              "|---|---|---|---|---|---|---:|" + ("---|" if world is not None else "")]
    lines += [f"| `{r.hypothesis}` | `{r.task}` | {r.domain} | {r.extra.get('planner', '')} | "
              f"{r.status} | {r.reason} | {'' if r.plan_length is None else r.plan_length} |"
              + (f" {_world_cell(r)} |" if world is not None else "")
              for r in results]
    png = _plot_statuses(t, out / "summary.png")
    total = totals_line(t, n_pairs, accounting)
    lines += ["", f"![statuses]({png.name})", "", total]
    (out / "summary.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    out_d = {"tally": t, "results": results, "notes": notes, "wall": wall, "pairs": n_pairs,
             "hypotheses": len(hyps), "tasks": len(problems), "total": total}
    if world is not None:
        out_d["world"] = _world_row(results)
    return out_d


def _world_cell(r: Result) -> str:
    w = r.extra.get("world")
    if not w:
        return ""
    return w[0] if w[0] in ("success", "no_plan") else f"{w[0]} ({w[2] or w[1]})"


def _world_pairs(world: Path, results: Sequence[Result], texts: Mapping[str, str]) -> None:
    """Replay every plan of ``results`` in ``world``; record the verdict in ``extra['world']``."""
    from hrrt import world as W

    w = W.load_world(world)
    probs: dict[str, str] = {}
    picked: list[Result] = []
    for r in results:
        if r.status not in ("success", "invalid_plan"):
            r.extra["world"] = ("no_plan", r.status, "")
            continue
        if r.task not in probs:
            try:
                probs[r.task] = W.hrrt_problem(w, texts[r.task])
            except (W.WorldError, StripsError, KeyError) as exc:
                r.extra["world"] = ("parse_error", "world", f"world: {exc}"[:300])
                continue
        picked.append(r)
    verdicts = W.check_many([(str(world), probs, [(r.task, r.plan) for r in picked])], 1)[0]
    for r, v in zip(picked, verdicts):
        r.extra["world"] = v


def _plot_statuses(t: Mapping[str, int], path: Path) -> Path:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=110)
    ax.bar(list(STATUSES), [t[s] for s in STATUSES],
           color=["tab:green", "tab:grey", "tab:red", "tab:brown", "tab:orange", "tab:purple"])
    ax.set_ylabel("(hypothesis, task) pairs")
    ax.set_title("plan-eval: status of every pair")
    ax.tick_params(axis="x", labelsize=8)
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path
