"""Benchmark HRRT2: enumeration time against the number of states and actions.

Synthetic models of two families, both with one unsafe condition:

* ``toggles``: k facts, each with a set and a clear action (2k actions); every one of the
  2^k states is reachable and has k applicable actions: k * 2^k possibilities.
* ``dials``: k groups of 4 values, each with a turn action per value (4k actions, each
  applicable to one value); 4^k states, k possibilities each.
* ``ladder``: one group of k values and k actions, each stepping one value up; k states,
  one applicable action each (this family grows the number of actions).
* ``ladder_x_toggles``: a ladder of k values times 10 toggles: k * 1024 states,
  k + 20 actions.

Prints a Markdown table (times are the best of --repeat runs) and, with --plot PNG, writes
a log-log plot of time against possibilities (matplotlib, Agg backend).  The hrrt2 time
covers compiling the model to bitmasks and enumerating every possibility; the per-action
partial-state analysis, which hrrt2 computes on first use, has a column of its own.

    PYTHONPATH=src/hrrt .venv/bin/python benchmarks/bench_hrrt2.py --plot benchmarks/hrrt2.png

``--quick`` runs the small cases only, once: it checks that the script runs, it measures nothing.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src" / "hrrt"))

from hrrt.levels import hrrt2, partial_transitions  # noqa: E402
from hrrt.model import Model, model_from_dict  # noqa: E402
from targets import Target, number, verdict  # noqa: E402

TARGET_POSSIBILITIES = 100_000
TARGET_SECONDS = 1.0


def toggles(k: int) -> Model:
    """Return the model of k independent toggles (2^k states, k * 2^k possibilities)."""
    actions: list[dict[str, Any]] = []
    for i in range(k):
        actions.append({"name": f"set_{i}", "pre": {f"f{i}": False}, "add": [f"f{i}"]})
        actions.append({"name": f"clear_{i}", "pre": {f"f{i}": True}, "delete": [f"f{i}"]})
    return model_from_dict({
        "format": "hrrt-model/1", "name": f"toggles_{k}",
        "facts": [f"f{i}" for i in range(k)],
        "initial": [{"name": "zero"}],
        "actions": actions,
        "unsafe": [{"name": "both", "when": {"f0": True, "f1": True}}],
    }, f"toggles({k})")


def dials(k: int, n: int = 4) -> Model:
    """Return the model of k dials with n positions (n^k states, k possibilities each)."""
    values = [f"p{j}" for j in range(n)]
    actions = [{"name": f"turn_{i}_{j}", "pre": {f"d{i}": values[j]},
                "set": {f"d{i}": values[(j + 1) % n]}}
               for i in range(k) for j in range(n)]
    return model_from_dict({
        "format": "hrrt-model/1", "name": f"dials_{k}",
        "groups": [{"name": f"d{i}", "values": values} for i in range(k)],
        "initial": [{"name": "zero"}],
        "actions": actions,
        "unsafe": [{"name": "top", "when": {"d0": values[-1], "d1": values[-1]}}],
    }, f"dials({k})")


def ladder(k: int, toggle_count: int = 0) -> Model:
    """Return a ladder of k values (k actions), optionally times ``toggle_count`` toggles."""
    values = [f"v{j}" for j in range(k)]
    actions: list[dict[str, Any]] = [
        {"name": f"step_{j}", "pre": {"step": values[j]}, "set": {"step": values[j + 1]}}
        for j in range(k - 1)]
    actions.append({"name": "finish", "pre": {"step": values[-1], "done": False},
                    "add": ["done"]})
    for i in range(toggle_count):
        actions.append({"name": f"set_{i}", "pre": {f"f{i}": False}, "add": [f"f{i}"]})
        actions.append({"name": f"clear_{i}", "pre": {f"f{i}": True}, "delete": [f"f{i}"]})
    return model_from_dict({
        "format": "hrrt-model/1", "name": f"ladder_{k}",
        "facts": ["done"] + [f"f{i}" for i in range(toggle_count)],
        "groups": [{"name": "step", "values": values}],
        "initial": [{"name": "bottom"}],
        "actions": actions,
        "unsafe": [{"name": "top", "when": {"step": values[-1], "done": True}}],
    }, f"ladder({k})")


def measure(model: Model, repeat: int) -> tuple[float, float, Any]:
    """Return the best times of ``repeat`` runs: enumeration, partial transitions; the result.

    The enumeration time is that of ``hrrt2()`` (compiling the model to bitmasks and the
    breadth-first enumeration of every possibility); the partial-state analysis of each
    action, which ``hrrt2`` leaves to first use, is timed on its own.
    """
    best = best_partial = float("inf")
    result = None
    for _ in range(repeat):
        start = time.perf_counter()
        result = hrrt2(model, bound=10_000_000)
        best = min(best, time.perf_counter() - start)
        start = time.perf_counter()
        partial_transitions(model)
        best_partial = min(best_partial, time.perf_counter() - start)
    return best, best_partial, result


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per model (best is kept)")
    parser.add_argument("--max-k", type=int, default=15, help="largest toggle count")
    parser.add_argument("--plot", type=Path, default=None, metavar="PNG",
                        help="write a log-log plot of time vs possibilities")
    parser.add_argument("--quick", action="store_true",
                        help="small cases, one run each: checks that it runs; not a measurement")
    args = parser.parse_args(argv)
    ladders, crossed = (10, 100, 1000, 10_000, 100_000), (10, 30, 100, 300)
    if args.quick:
        args.repeat, args.max_k = 1, min(args.max_k, 8)
        ladders, crossed = (10, 100), (10,)
    cases = [("toggles", k, toggles(k)) for k in range(4, args.max_k + 1)]
    cases += [("dials", k, dials(k)) for k in range(2, 8) if 4 ** k * k <= 2 ** args.max_k
              * args.max_k]
    cases += [("ladder", k, ladder(k)) for k in ladders]
    cases += [("ladder_x_toggles", k, ladder(k, 10)) for k in crossed]
    print(f"HRRT2 benchmark on {platform.python_implementation()} {platform.python_version()}, "
          f"{platform.machine()}; best of {args.repeat}")
    print()
    print("| family | k | state bits | actions | states | possibilities | entering unsafe "
          "| hrrt2 time (s) | possibilities/s | partial transitions (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    rows = []
    for family, k, model in cases:
        seconds, partial, result = measure(model, args.repeat)
        rows.append((family, result.n_possibilities, seconds))
        bits = result.space.n_bits
        print(f"| {family} | {k} | {bits} | {len(model.actions)} | {result.n_states} | "
              f"{result.n_possibilities} | {result.n_entering} | {seconds:.4f} | "
              f"{result.n_possibilities / seconds:,.0f} | {partial:.4f} |", flush=True)
    print()
    target = Target(f"{TARGET_POSSIBILITIES} possibilities", TARGET_SECONDS, "s")
    print(f"Target: {TARGET_POSSIBILITIES} possibilities in {target.text}. "
          "Smallest case of each family at or above it:")
    for family in dict.fromkeys(r[0] for r in rows):
        over = [(p, s) for f, p, s in rows if f == family and p >= TARGET_POSSIBILITIES]
        if over:
            poss, secs = min(over)
            print(f"- {family}: {poss} possibilities in {number(secs)} s: "
                  f"{verdict(secs, target)}")
        else:
            print(f"- {family}: no case reaches {TARGET_POSSIBILITIES} possibilities")
    if args.plot is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
        for family in sorted({r[0] for r in rows}):
            xs = [p for f, p, _ in rows if f == family]
            ys = [s for f, _, s in rows if f == family]
            ax.loglog(xs, ys, marker="o", label=family)
        ax.axhline(TARGET_SECONDS, color="grey", linestyle="--", linewidth=0.8)
        ax.axvline(TARGET_POSSIBILITIES, color="grey", linestyle=":", linewidth=0.8)
        ax.set_xlabel("possibilities (s, a, s')")
        ax.set_ylabel("HRRT2 time (s)")
        ax.set_title("HRRT2 enumeration time")
        ax.legend()
        fig.tight_layout()
        args.plot.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.plot)
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
