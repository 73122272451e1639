"""Tables of red teaming against the reference worlds: Table I's headline and the ablation.

``headline TABLE_DIR`` prints Table I of the world blue team's runs (the ``table1.csv`` that
``hrrt plan-table --world ...`` wrote): per domain, M0 and the last hypothesis, valid under the
hypothesis and valid in the world, with 95 % Clopper-Pearson intervals, and the gap.

``ablation OUT SETS`` reads the runs of tools/planning/world_ablation.py (OUT/L<set>/<domain>/run,
each scored into OUT/L<set>/table1; ``SET=DIR`` reads the runs of SET from DIR instead) and
writes OUT/ablation.md, OUT/ablation.csv (one row per
level set, domain and iteration: questions so far, edits so far, world success) and
OUT/ablation.png.  Run from the repository root:
  PYTHONPATH=src/hrrt python tools/planning/world_tables.py headline TABLE_DIR
  PYTHONPATH=src/hrrt python tools/planning/world_tables.py ablation OUT \
      2,3,4,23,24,34,234=models/plan_eval/world_blue
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path
from typing import Any

import yaml

from hrrt.planreport import DOMAINS
from hrrt.stats import clopper_pearson

TARGET = 0.9


def _ci(k: int, n: int) -> str:
    lo, hi = clopper_pearson(k, n) or (0.0, 0.0)
    return f"{k}/{n} [{lo:.3f}, {hi:.3f}]"


def _table(table_dir: Path) -> dict[str, list[dict[str, str]]]:
    path = table_dir / "table1.csv"
    if not path.is_file():
        raise OSError(f"{path}: no such file (run hrrt plan-table --world first)")
    rows: dict[str, list[dict[str, str]]] = {}
    for r in csv.DictReader(open(path, encoding="utf-8")):
        if r["hypothesis"].startswith("M") and r.get("world_success", "") != "":
            rows.setdefault(r["domain"], []).append(r)
    for d in rows:
        rows[d].sort(key=lambda r: int(r["hypothesis"][1:]))
    return rows


def headline(table_dir: Path) -> str:
    """Return Table I (M0 and the last hypothesis per domain, under it and in the world)."""
    rows = _table(table_dir)
    lines = ["| domain | M0 under M0 | M0 in the world | gap (M0) | last | last under itself | "
             "last in the world | gap (last) |",
             "|---|---:|---:|---:|---|---:|---:|---:|"]
    tot = {"u0": 0, "w0": 0, "ul": 0, "wl": 0, "n": 0}
    for d in DOMAINS:
        first, last = rows[d][0], rows[d][-1]
        n = int(first["n"])
        u0, w0 = int(first["success"]), int(first["world_success"])
        ul, wl = int(last["success"]), int(last["world_success"])
        for key, value in (("u0", u0), ("w0", w0), ("ul", ul), ("wl", wl), ("n", n)):
            tot[key] += value
        lines.append(f"| {d} | {_ci(u0, n)} | {_ci(w0, n)} | {u0 - w0} | {last['hypothesis']} | "
                     f"{_ci(ul, n)} | {_ci(wl, n)} | {ul - wl} |")
    n = tot["n"]
    lines.append(f"| **all** | **{_ci(tot['u0'], n)}** | **{_ci(tot['w0'], n)}** | "
                 f"**{tot['u0'] - tot['w0']}** | | "
                 f"**{_ci(tot['ul'], n)}** | **{_ci(tot['wl'], n)}** | "
                 f"**{tot['ul'] - tot['wl']}** |")
    return "\n".join(lines) + "\n"


def _run_counts(run: Path) -> tuple[list[int], list[int]]:
    """Return the questions and the approved edits of each iteration 1..N of ``run``."""
    session = yaml.safe_load((run / "session.yaml").read_text(encoding="utf-8"))
    index = yaml.safe_load((run / "hypotheses.yaml").read_text(encoding="utf-8"))
    qs, es = [], []
    for i in range(1, index["iterations_run"] + 1):
        answers = [a for a in session.get("answers") or [] if a.get("iteration") == i]
        qs.append(len(answers))
        es.append(sum(1 for a in answers for e in a.get("edits") or [] if e.get("approved")))
    return qs, es


def _set_dir(out: Path, spec: str) -> tuple[str, Path]:
    """Return the level set of ``spec`` and its folder: ``234`` is OUT/L234, ``234=DIR`` DIR."""
    s, _, folder = spec.partition("=")
    return s, Path(folder) if folder else out / f"L{s}"


def ablation_rows(out: Path, sets: list[str]) -> list[dict[str, Any]]:
    """Return one row per level set, domain and hypothesis M_i, with its counts so far."""
    rows: list[dict[str, Any]] = []
    for spec in sets:
        s, folder = _set_dir(out, spec)
        table = _table(folder / "table1")
        for d in DOMAINS:
            qs, es = _run_counts(folder / d / "run")
            for r in table[d]:
                i = int(r["hypothesis"][1:])
                rows.append({"levels": s, "domain": d, "hypothesis": r["hypothesis"],
                             "iteration": i, "questions": sum(qs[:i]), "edits": sum(es[:i]),
                             "questions_in_run": sum(qs), "n": int(r["n"]),
                             "success": int(r["success"]),
                             "world_success": int(r["world_success"])})
    return rows


def _last(rows: list[dict[str, Any]], s: str, d: str) -> dict[str, Any]:
    return [r for r in rows if r["levels"] == s and r["domain"] == d][-1]


def _reach(rows: list[dict[str, Any]], s: str, d: str) -> dict[str, Any] | None:
    for r in rows:
        if r["levels"] == s and r["domain"] == d and r["world_success"] >= TARGET * r["n"]:
            return r
    return None


def ablation(out: Path, specs: list[str]) -> Path:
    """Write ablation.md, ablation.csv and ablation.png into ``out``; return the .md path."""
    rows = ablation_rows(out, specs)
    sets = [_set_dir(out, spec)[0] for spec in specs]
    with open(out / "ablation.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = ["| levels asked | questions | edits | last valid under itself | "
             "last valid in the world [95 % CI] | gap | reached after (questions) | "
             "domains at 0.9 in the world | questions to reach 0.9 |",
             "|---|---:|---:|---:|---|---:|---:|---:|---|"]
    for s in sets:
        last = [_last(rows, s, d) for d in DOMAINS]
        n = sum(r["n"] for r in last)
        k = sum(r["world_success"] for r in last)
        u = sum(r["success"] for r in last)
        reached = [(d, _reach(rows, s, d)) for d in DOMAINS]
        hit = [(d, r) for d, r in reached if r is not None]
        where = ", ".join(f"{d} {r['questions']}" for d, r in hit) or "none reaches it"
        lines.append(f"| {'+'.join(s)} | {sum(r['questions_in_run'] for r in last)} | "
                     f"{sum(r['edits'] for r in last)} | {u}/{n} | {_ci(k, n)} | {u - k} | "
                     f"{next(q for q, kk, _ in curve(rows, s) if kk == k)} | "
                     f"{len(hit)}/{len(DOMAINS)} | {where} |")
    lines += ["", "Per domain, the last hypothesis of each level set in the world "
                  "(questions asked in the run in brackets):", "",
              "| domain | " + " | ".join("+".join(s) for s in sets) + " |",
              "|---|" + "---:|" * len(sets)]
    for d in DOMAINS:
        cells = []
        for s in sets:
            r = _last(rows, s, d)
            cells.append(f"{r['hypothesis']} {r['world_success']}/{r['n']} "
                         f"({r['questions_in_run']})")
        lines.append(f"| {d} | " + " | ".join(cells) + " |")
    md = out / "ablation.md"
    md.write_text("\n".join(lines) + "\n", encoding="utf-8")
    _plot(rows, sets, out / "ablation.png")
    return md


def curve(rows: list[dict[str, Any]], s: str) -> list[tuple[int, int, int]]:
    """Return (questions so far, valid in the world, tasks) of the 8 domains per iteration i.

    A domain that saturated before iteration i counts with its last hypothesis.
    """
    iters = max(r["iteration"] for r in rows if r["levels"] == s)
    out = []
    for i in range(iters + 1):
        q = k = n = 0
        for d in DOMAINS:
            mine = [r for r in rows if r["levels"] == s and r["domain"] == d]
            r = mine[min(i, len(mine) - 1)]
            q, k, n = q + r["questions"], k + r["world_success"], n + r["n"]
        out.append((q, k, n))
    return out


def _plot(rows: list[dict[str, Any]], sets: list[str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for s in sets:
        points = curve(rows, s)
        xs = [q for q, _, _ in points]
        ys = [k / n for _, k, n in points]
        ax.plot(xs, ys, marker="o", label=f"levels {'+'.join(s)}")
    ax.axhline(TARGET, color="grey", linestyle=":", label="0.9")
    ax.set_xlabel("questions asked so far (8 domains)")
    ax.set_ylabel("valid in the world (400 tasks)")
    ax.set_ylim(0, 1)
    ax.set_title("World blue team: success in the world per level set")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str]) -> int:
    """Run the verb of ``argv``; return the exit status."""
    try:
        if len(argv) == 2 and argv[0] == "headline":
            sys.stdout.write(headline(Path(argv[1])))
        elif len(argv) == 3 and argv[0] == "ablation":
            print(ablation(Path(argv[1]), [s for s in argv[2].split(",") if s]))
        else:
            print(__doc__, file=sys.stderr)
            return 0 if argv[:1] in (["-h"], ["--help"]) else 2
    except (OSError, KeyError, ValueError) as exc:
        print(f"world_tables: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
