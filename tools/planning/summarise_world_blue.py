"""Write iterations.md: per domain and iteration, the questions, the edits and world success.

Reads every ``<domain>/run`` (hrrt redteam with --blue world:...) and the ``table1.csv`` that
hrrt plan-table wrote for these runs, given as the first argument; the runs are under
RUNS (default: models/plan_eval/world_blue).  With RATE and SEED, each domain's run is repeated in memory
with that error rate and seed to count the expert's wrong answers (the run is deterministic,
so the repetition is the run).  Run from the repository root:
  PYTHONPATH=src/hrrt python tools/planning/summarise_world_blue.py TABLE_DIR OUT.md \
      [RUNS [RATE SEED]]
"""

import csv
import sys
from pathlib import Path

import yaml

from hrrt.planreport import DOMAINS, clopper_pearson

ROOT = Path(__file__).resolve().parents[2]
RUNS = ROOT / "models" / "plan_eval" / "world_blue"


def _flips(domain: str, rate: float, seed: int) -> tuple[int, int]:
    from hrrt.blueteam import ApproveAll
    from hrrt.model import load_model
    from hrrt.redteam import red_team
    from hrrt.world_blue import WorldBlueTeam

    models = ROOT / "models" / "hrrt" / domain
    blue = WorldBlueTeam.from_file(models / "world.pddl", rate, seed)
    red_team(load_model(models / "M0.yaml"), blue, ApproveAll(), iterations=8)
    return len(blue.expert.log), blue.expert.flips


def main(table_dir: str, out: str, root: Path = RUNS, rate: float | None = None,
         seed: int = 0) -> None:
    """Write the per-iteration summary of every domain to ``out``."""
    rows = list(csv.DictReader(open(Path(table_dir) / "table1.csv", encoding="utf-8")))
    world = {(r["domain"], r["hypothesis"]): r for r in rows}
    lines = ["| domain | iteration | questions | answered unknown | edits applied | "
             "M_i valid in the world [95 % CI] | valid under M_i |",
             "|---|---:|---:|---:|---:|---|---:|"]
    totals = {"questions": 0, "unknown": 0, "edits": 0}
    for d in DOMAINS:
        run = Path(root) / d / "run"
        session = yaml.safe_load((run / "session.yaml").read_text(encoding="utf-8"))
        index = yaml.safe_load((run / "hypotheses.yaml").read_text(encoding="utf-8"))
        n_iter = index["iterations_run"]
        for i in range(0, n_iter + 1):
            answers = [a for a in session["answers"] if a.get("iteration") == i]
            unknown = sum(1 for a in answers if a["answer"].startswith("unknown"))
            edits = sum(1 for a in answers for e in a.get("edits") or [] if e.get("approved"))
            totals["questions"] += len(answers)
            totals["unknown"] += unknown
            totals["edits"] += edits
            r = world.get((d, f"M{i}"))
            if r is None:
                cell, under = "(no M%d: saturation)" % i, ""
            else:
                k, n = int(r["world_success"]), int(r["n"])
                lo, hi = clopper_pearson(k, n) or (0.0, 0.0)
                cell = f"{k}/{n} [{lo:.3f}, {hi:.3f}]"
                under = f"{r['success']}/{n}"
            q = "-" if i == 0 else str(len(answers))
            lines.append(f"| {d} | {i} | {q} | {'-' if i == 0 else unknown} | "
                         f"{'-' if i == 0 else edits} | {cell} | {under} |")
    lines += ["", f"Over all domains: {totals['questions']} questions, {totals['unknown']} "
                  f"answered unknown, {totals['edits']} edits applied."]
    if rate is not None:
        probes = flips = 0
        for d in DOMAINS:
            p, f = _flips(d, rate, seed)
            probes += p
            flips += f
        lo, hi = clopper_pearson(flips, probes) or (0.0, 0.0)
        lines.append(f"The expert (error rate {rate}, seed {seed}) gave {probes} yes/no "
                     f"answers, {flips} of them wrong: {flips / probes:.3f} "
                     f"[{lo:.3f}, {hi:.3f}].")
    Path(out).write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(args[0], args[1], Path(args[2]) if len(args) > 2 else RUNS,
         float(args[3]) if len(args) > 3 else None, int(args[4]) if len(args) > 4 else 0)
