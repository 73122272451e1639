"""Red-team every domain with the world blue team, asking only the questions of some levels.

A level set is the HRRT levels whose questions the red team puts to the blue team: ``2`` asks
only the questions that HRRT2 findings prompt (and their follow-ups), ``23`` adds those of
HRRT3 findings, ``234`` adds the general and domain questions of HRRT4 (the full method,
the same run as ``hrrt redteam --blue world:...``).  A question of another level is skipped:
it gets no answer, proposes no edit and does not enter the session, so the session's
answers are the questions asked.  Each run stops at saturation or after ITERATIONS.

Writes OUT/L<set>/<domain>/run (the files ``hrrt redteam`` writes) and a
OUT/L<set>/<domain>/catalogue.yaml link, so that ``hrrt plan-table --models OUT/L<set>``
scores the runs.  Run from the repository root:
  PYTHONPATH=src/hrrt python tools/planning/world_ablation.py OUT [ITERATIONS [SETS]]
SETS is comma-separated (default: 2,23,234); ITERATIONS defaults to 10.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from hrrt.blueteam import Answer, ApproveAll, Session
from hrrt.dialogue import Question, trees_for
from hrrt.model import Model, load_model
from hrrt.planreport import DOMAINS
from hrrt.redteam import clean_run_dir, question_level, red_team, write_run
from hrrt.world_blue import WorldBlueTeam

ROOT = Path(__file__).resolve().parents[2]


class LevelFilter:
    """Pass the questions of ``levels`` to ``blue``; leave every other question unanswered."""

    def __init__(self, blue: WorldBlueTeam, levels: frozenset[int]) -> None:
        """Ask ``blue`` only the questions whose level (question_level) is in ``levels``."""
        self.blue = blue
        self.levels = levels
        self.skipped = 0

    def answer(self, question: Question, model: Model, iteration: int) -> Answer:
        """Return the blue team's answer, or an unrecorded empty one for another level."""
        if question_level(question) in self.levels:
            return self.blue.answer(question, model, iteration)
        self.skipped += 1
        return Answer(self.blue.member, "", recorded=False)


def parse_sets(text: str) -> list[str]:
    """Return the level sets of ``text`` ("2,23,234"); raise ValueError on another one."""
    sets = [s.strip() for s in text.split(",") if s.strip()]
    for s in sets:
        if not s or set(s) - set("234") or len(set(s)) != len(s):
            raise ValueError(f"level set {s!r}: expected digits of 2, 3 and 4, e.g. 23")
    if not sets:
        raise ValueError(f"level sets {text!r}: none given")
    return sets


def run_set(out: Path, levels: str, iterations: int) -> None:
    """Red-team the eight domains asking only the questions of ``levels``; write the runs."""
    for n, d in enumerate(DOMAINS, start=1):
        models = ROOT / "models" / "hrrt" / d
        folder = out / f"L{levels}" / d
        run = folder / "run"
        run.mkdir(parents=True, exist_ok=True)
        link = folder / "catalogue.yaml"
        if not link.exists():
            link.symlink_to(os.path.relpath(models / "catalogue.yaml", folder))
        model = load_model(models / "M0.yaml")
        blue = LevelFilter(WorldBlueTeam.from_file(models / "world.pddl"),
                           frozenset(int(c) for c in levels))
        clean_run_dir(run)
        header = (f"Blue-team session recorded by tools/planning/world_ablation.py for model "
                  f"{model.name}\n(blue team: world model models/hrrt/{d}/world.pddl, error "
                  f"rate 0.0, seed 0; approval: all; levels {', '.join(levels)} only).")
        result = red_team(model, blue, ApproveAll(), iterations=iterations,
                          trees=trees_for(model), session=Session(model.name, header=header))
        result.source = "M0.yaml"
        write_run(result, run)
        print(f"[L{levels} {n}/{len(DOMAINS)}] {d}: {len(result.session.entries)} questions, "
              f"{result.hypotheses.iterations_run} iterations ({result.stop_reason}), "
              f"{blue.skipped} skipped", file=sys.stderr, flush=True)


def main(argv: list[str]) -> int:
    """Run the level sets of ``argv`` (OUT [ITERATIONS [SETS]]); return the exit status."""
    if not argv or argv[0] in ("-h", "--help") or len(argv) > 3:
        print(__doc__, file=sys.stderr)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    try:
        iterations = int(argv[1]) if len(argv) > 1 else 10
        if iterations < 1:
            raise ValueError(f"iterations {iterations}: expected a positive integer")
        sets = parse_sets(argv[2] if len(argv) > 2 else "2,23,234")
    except ValueError as exc:
        print(f"world_ablation: {exc}", file=sys.stderr)
        return 2
    for levels in sets:
        run_set(Path(argv[0]), levels, iterations)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
