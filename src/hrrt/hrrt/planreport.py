"""The planning evaluation's outputs: Table I, the Mars ablation, the planner comparison and
the re-scoring of any STRIPS PDDL set (Markdown, CSV and PNG in a results folder).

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
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from hrrt.model import Model, load_model
from hrrt.planeval import (
    STATUSES,
    CompileError,
    Job,
    Result,
    chunk_jobs,
    compile_task,
    error_result,
    group,
    reasons,
    run_jobs,
    summary_row,
    tally,
)
from hrrt.strips import StripsError, parse_domain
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
                     "detail": r.detail})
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


def table1(models_root: Path, out: Path, *, seed: int = 0, n: int = 50, planner: str = "gbf",
           timeout: float = 10.0, jobs: int = 2, domains: Sequence[str] = DOMAINS,
           command: str = "hrrt plan-table", progress: bool = True) -> dict[str, Any]:
    """Evaluate every hypothesis of every domain on ``n`` tasks; write Table I and the figure."""
    out = Path(out)
    (out / "tasks").mkdir(parents=True, exist_ok=True)
    all_jobs: list[Job] = []
    results: list[Result] = []
    task_index: dict[str, Task] = {}
    names_of: dict[str, list[str]] = {}
    for d in domains:
        cat, hyps = load_domain(models_root, d)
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
    table_rows: list[dict[str, Any]] = []
    md_rows: list[str] = []
    hybrid_info: dict[str, dict[str, Any]] = {}
    overall: dict[str, list[Result]] = {"M0": [], "final": [], "hybrid": []}
    per_domain_curve: dict[str, list[float]] = {}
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
        for name in names + ["hybrid"]:
            rs = hybrid if name == "hybrid" else by_h.get(name, [])
            row = summary_row(rs)
            if name != "hybrid":
                per_domain_curve[d].append(row["rate"])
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
            label = "hybrid {M0..M%d}" % (len(names) - 1) if name == "hybrid" else name
            md_rows.append(f"| {d} | {label} | {row['success']}/{row['n']} | {row['rate']:.2f} | "
                           f"{row['no_plan']} | {_inv(row)} | {row['parse_error']} | "
                           f"{row['timeout']} |")
        overall["M0"] += by_h.get(names[0], [])
        overall["final"] += by_h.get(names[-1], [])
        overall["hybrid"] += hybrid
    _write_csv(out / "table1.csv", table_rows)
    _write_csv(out / "results.csv", _result_rows(results, task_index))
    png = _plot_iterations(per_domain_curve, out / "success_by_iteration.png",
                           {d: summary_row([r for r in overall["hybrid"] if r.domain == d])["rate"]
                            for d in domains})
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
    lines = _header("Table I: validated planning success per domain and hypothesis", command, meta)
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
    return {"wall": wall, "results": results, "rows": table_rows,
            "overall": {k: summary_row(v) for k, v in overall.items()}}


def _cpus() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _plot_iterations(curves: Mapping[str, Sequence[float]], path: Path,
                     hybrid: Mapping[str, float]) -> Path:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.8), dpi=110)
    for d, ys in curves.items():
        line, = ax.plot(range(len(ys)), ys, marker="o", label=d)
        ax.scatter([len(ys) - 1 + 0.25], [hybrid[d]], marker="*", s=80, color=line.get_color())
    ax.set_xlabel("hypothesis M^i (iteration i)")
    ax.set_ylabel("validated success rate (50 tasks)")
    ax.set_ylim(-0.03, 1.03)
    ax.set_title("Validated success against iteration (star: hybrid set)")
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


def plan_eval(domain_files: Sequence[Path], task_specs: Sequence[str], out: Path, *,
              planner: str = "gbf", timeout: float = 10.0, jobs: int = 2,
              unsafe_prefix: str | None = "unsafe", command: str = "hrrt plan-eval",
              progress: bool = True) -> dict[str, Any]:
    """Score STRIPS problem files against their domains the same way as the HRRT tasks.

    A problem is matched to the domain named by its ``(:domain NAME)``. Problem files that
    cannot be read or parsed, or name no known domain, are counted as parse errors and listed;
    nothing is skipped in silence. A domain file that cannot be read or parsed is a ValueError
    naming it: nothing could be scored against it.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    domains: dict[str, tuple[Path, str]] = {}
    notes: list[str] = []
    bad_domains: dict[str, str] = {}
    for path in domain_files:
        try:
            text = Path(path).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise ValueError(f"domain file {path}: cannot read it: {exc}") from exc
        try:
            parse_domain(text)
        except StripsError as exc:
            raise ValueError(f"domain file {path}: not a STRIPS domain: {exc}") from exc
        m = _DOMAIN_NAME.search(re.sub(r";[^\n]*", "", text))
        if not m:
            raise ValueError(f"domain file {path}: no (domain NAME) found")
        name = m.group(1).lower()
        if name in domains:
            notes.append(f"domain file {path}: domain {name} is already given by "
                         f"{domains[name][0]}; the first file is used")
            continue
        domains[name] = (Path(path), text)
    problems: list[Path] = []
    for spec in task_specs:
        found = _expand(spec)
        if not found:
            notes.append(f"--tasks {spec}: matched no file")
        problems += [p for p in found if p.resolve() not in
                     {Path(x).resolve() for x in domain_files}]
    problems = sorted(dict.fromkeys(problems))
    results: list[Result] = []
    per_domain: dict[str, list[tuple[str, str, tuple]]] = {}
    for p in problems:
        label = str(p)
        try:
            text = p.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            results.append(error_result("?", "?", label, f"cannot read the file: {exc}"))
            continue
        m = _PROBLEM_DOMAIN.search(re.sub(r";[^\n]*", "", text))
        if not m:
            results.append(error_result("?", "?", label, "no (:domain NAME) in the problem"))
            continue
        name = m.group(1).lower()
        if name not in domains:
            if len(domains) == 1 and not m:
                name = next(iter(domains))
            else:
                results.append(error_result(name, "?", label,
                                            f"no domain file for domain {name} "
                                            f"(given: {', '.join(domains) or 'none'})"))
                continue
        per_domain.setdefault(name, []).append((label, text, ()))
    jobs_list: list[Job] = []
    for name, items in per_domain.items():
        path, text = domains[name]
        jobs_list += chunk_jobs(name, path.name, text, items, planner, timeout, 25, unsafe_prefix)
    t0 = time.perf_counter()
    results += run_jobs(jobs_list, jobs, "plan-eval", progress)
    wall = time.perf_counter() - t0
    rows = _result_rows(results, {})
    _write_csv(out / "results.csv", rows)
    t = tally(results)
    lines = _header("Re-scoring of a STRIPS PDDL set", command, {
        "domains": ", ".join(f"{n} ({p})" for n, (p, _) in domains.items()) or "none",
        "problems": f"{len(problems)} file(s)",
        "planner": f"{planner}; time limit {timeout:g} s per task; {jobs} worker process(es)",
        "unsafe states": "those the files state: `; hrrt-unsafe NAME: literals` comment lines "
                         "of a problem, and atoms whose predicate starts with "
                         f"`{unsafe_prefix}`" if unsafe_prefix else "only `; hrrt-unsafe` lines",
        "wall time": f"{wall:.1f} s"})
    lines += ["| status | count |", "|---|---:|"] + [f"| {s} | {t[s]} |" for s in STATUSES]
    rs = reasons(results)
    if rs:
        lines += ["", "Invalid plans by reason: " + ", ".join(f"{k} {v}" for k, v in sorted(rs.items()))]
    errors = [r for r in results if r.status == "parse_error"]
    lines += ["", f"## Files that could not be parsed or grounded ({len(errors)})", ""]
    lines += [f"- `{r.task}`: {r.detail}" for r in errors] or ["None."]
    if notes:
        lines += ["", "## Notes", ""] + [f"- {n}" for n in notes]
    lines += ["", "## Every problem", "", "| problem | domain | status | reason | plan length |",
              "|---|---|---|---|---:|"]
    lines += [f"| `{r.task}` | {r.domain} | {r.status} | {r.reason} | "
              f"{'' if r.plan_length is None else r.plan_length} |" for r in results]
    png = _plot_statuses(t, out / "summary.png")
    lines += ["", f"![statuses]({png.name})", ""]
    (out / "summary.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return {"tally": t, "results": results, "notes": notes, "wall": wall}


def _plot_statuses(t: Mapping[str, int], path: Path) -> Path:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=110)
    ax.bar(list(STATUSES), [t[s] for s in STATUSES],
           color=["tab:green", "tab:grey", "tab:red", "tab:orange", "tab:purple"])
    ax.set_ylabel("problems")
    ax.set_title("plan-eval: status of every problem")
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path
