"""The fidelity ceiling: which world tasks a hypothesis in the edits' STRIPS terms could solve.

A hypothesis's plan counts only when its steps are world actions whose world preconditions
hold.  Two restrictions of each reference world bound what any hypothesis can reach:

- ``any_strips``: the world without its actions that have parameters.  A hypothesis is
  propositional, so its steps carry no arguments, and a step without arguments on a world
  action with parameters fails (``hrrt.world.check``: ``bad_arguments``).  Every plan of any
  hypothesis that is valid in the world is a plan of this restricted world.
- ``world_edits``: also without the world actions that the world blue team's edits cannot
  write (a disjunctive, quantified or conditional precondition or effect, a negated group
  value: ``hrrt.world_blue``'s ``inexpressible``), unless M0 already has an action of that
  name.  Its ``add_action`` adds only expressible world actions, and no other edit adds an
  action, so every hypothesis grown from M0 by its edits plans within this world.

Each task of the table (seed 0, 50 per domain) is planned in both restrictions with Fast
Downward, never through an unsafe state (``hrrt.world.solvability``, as ``hrrt plan-world``
does on the whole world).  Where a restriction drops no action it is the whole world, and the
task's status is read from ``models/plan_eval/world/solvable.csv`` (``hrrt plan-world``).
The solvable fraction is an upper bound on the success in the world of every such hypothesis.
Writes OUT/ceiling.md and OUT/ceiling.csv.  Run from the repository root:
  PYTHONPATH=src/hrrt python tools/planning/world_ceiling.py OUT [SEED [N]]
"""

from __future__ import annotations

import csv
import re
import sys
import tempfile
import time
from pathlib import Path

from hrrt import world as W
from hrrt.model import load_model
from hrrt.planreport import DOMAINS
from hrrt.tasks import generate, load_catalogue
from hrrt.world_blue import load_knowledge

ROOT = Path(__file__).resolve().parents[2]
_ACTION = re.compile(r"\(\s*:action\s+([^\s()]+)", re.I)


def _parameterised(text: str) -> set[str]:
    out = set()
    for m in _ACTION.finditer(text):
        end = _block_end(text, m.start())
        if re.search(r":parameters\s*\(\s*[?a-z]", text[m.start():end], re.I):
            out.add(m.group(1).lower())
    return out


def _block_end(text: str, start: int) -> int:
    """Return the index after the parenthesis that closes the one at ``start``."""
    depth, i = 0, start
    while i < len(text):
        c = text[i]
        if c == ";":
            i = text.find("\n", i)
            if i < 0:
                break
            continue
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                return i + 1
        i += 1
    raise ValueError(f"unbalanced parentheses from character {start}")


def without_actions(text: str, drop: set[str]) -> str:
    """Return the world ``text`` without the actions named in ``drop``."""
    out, pos = [], 0
    for m in _ACTION.finditer(text):
        if m.group(1).lower() in drop and m.start() >= pos:
            out.append(text[pos:m.start()])
            pos = _block_end(text, m.start())
    out.append(text[pos:])
    return "".join(out)


def _whole_world(seed: int, n: int) -> dict[str, str]:
    """Return each task's status in the whole world, from ``hrrt plan-world``'s solvable.csv."""
    path = ROOT / "models" / "plan_eval" / "world" / "solvable.csv"
    rows = list(csv.DictReader(open(path, encoding="utf-8")))
    if seed != 0 or n != 50:
        raise ValueError(f"{path} holds seed 0, 50 tasks per domain; run hrrt plan-world "
                         f"for seed {seed}, n {n}")
    return {r["task"]: r["status"] for r in rows}


def main(out: Path, seed: int = 0, n: int = 50) -> Path:
    """Plan every task in both restricted worlds; write ceiling.md and ceiling.csv."""
    out.mkdir(parents=True, exist_ok=True)
    rows, dropped = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        items, tasks_of = [], {}
        for d in DOMAINS:
            models = ROOT / "models" / "hrrt" / d
            text = (models / "world.pddl").read_text(encoding="utf-8")
            m0 = {a.name.lower() for a in load_model(models / "M0.yaml").actions}
            params = _parameterised(text)
            inexpressible = {a.lower() for a in load_knowledge(models / "world.pddl")
                             .inexpressible} - params
            variants = {"any_strips": params,
                        "world_edits": params | (inexpressible - m0)}
            dropped[d] = (sorted(params), sorted(inexpressible - m0),
                          sorted(inexpressible & m0))
            cat = load_catalogue(models / "catalogue.yaml")
            tasks = generate(cat, n, seed)
            tasks_of[d] = tasks
            for v, drop in variants.items():
                if not drop:
                    continue
                path = Path(tmp) / f"{d}.{v}.pddl"
                path.write_text(without_actions(text, drop), encoding="utf-8")
                w = W.load_world(path)
                probs: dict[str, str] = {}
                for t in tasks:
                    key = f"{v}|{d}|{t.goal_name}|{' '.join(t.cases)}"
                    if key not in probs:
                        init, goal = W.task_literals(t.initial, t.goal)
                        probs[key] = W.problem_text(w, t.id, init, goal, t.cases,
                                                    W.catalogue_unsafe(cat))
                items.append((path, list(probs.items())))
        total = sum(len(p) for _, p in items)
        print(f"world_ceiling: planning {total} distinct world problems (Fast Downward)",
              file=sys.stderr, flush=True)
        t0 = time.perf_counter()
        got = {k: (s, x) for k, s, x in W.solvability(items, 20.0, 2)}
        wall = time.perf_counter() - t0
    whole = _whole_world(seed, n)
    for d in DOMAINS:
        for t in tasks_of[d]:
            row = {"domain": d, "task": t.id, "goal": t.goal_name, "cases": " ".join(t.cases)}
            for v in ("any_strips", "world_edits"):
                key = f"{v}|{d}|{t.goal_name}|{' '.join(t.cases)}"
                row[v] = got[key][0] if key in got else whole[t.id]
            rows.append(row)
    with open(out / "ceiling.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = [f"Tasks: seed {seed}, {n} per domain; Fast Downward astar(ff()) in each restricted "
             f"world, never through an unsafe state, 20 s per problem; {total} distinct "
             f"problems planned in {wall:.0f} s.", "",
             "| domain | world actions with parameters | not writable by the edits (not in M0) | "
             "not writable, in M0 | solvable, any STRIPS hypothesis | solvable by the edits "
             "from M0 |", "|---|---|---|---|---:|---:|"]
    tot = {"any_strips": 0, "world_edits": 0}
    for d in DOMAINS:
        mine = [r for r in rows if r["domain"] == d]
        cells = []
        for v in ("any_strips", "world_edits"):
            k = sum(1 for r in mine if r[v] == "plan")
            tot[v] += k
            cells.append(f"{k}/{len(mine)}")
        p, x, x0 = dropped[d]
        lines.append(f"| {d} | {', '.join(p) or '-'} | {', '.join(x) or '-'} | "
                     f"{', '.join(x0) or '-'} | {cells[0]} | {cells[1]} |")
    lines.append(f"| **all** | | | | **{tot['any_strips']}/{len(rows)}** | "
                 f"**{tot['world_edits']}/{len(rows)}** |")
    other = sorted({r[v] for r in rows for v in ("any_strips", "world_edits")} - {"plan"})
    lines += ["", "Statuses other than a plan: " + (", ".join(
        f"{s} {sum(1 for r in rows for v in ('any_strips', 'world_edits') if r[v] == s)}"
        for s in other) or "none") + "."]
    md = out / "ceiling.md"
    md.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return md


if __name__ == "__main__":
    argv = sys.argv[1:]
    if not argv or argv[0] in ("-h", "--help") or len(argv) > 3:
        print(__doc__, file=sys.stderr)
        sys.exit(0 if argv[:1] in (["-h"], ["--help"]) else 2)
    try:
        print(main(Path(argv[0]), int(argv[1]) if len(argv) > 1 else 0,
                   int(argv[2]) if len(argv) > 2 else 50))
    except (OSError, ValueError) as exc:
        print(f"world_ceiling: {exc}", file=sys.stderr)
        sys.exit(2)
