#!/usr/bin/env python3
"""Compute the joint-space waypoints of Valkyrie's tool hand-over with the IK and print them as YAML.

Usage (from the repository root or anywhere):
    python sim/tools/valkyrie_waypoints.py            # print and write src/task_executor/config/valkyrie_task.yaml
    python sim/tools/valkyrie_waypoints.py --no-write # print only
    python sim/tools/valkyrie_waypoints.py --check    # exit 1 if the written file is out of date
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

SIM_DIR = Path(__file__).resolve().parents[1]
if str(SIM_DIR) not in sys.path:
    sys.path.insert(0, str(SIM_DIR))

from safety_sim.household_waypoints import compute_handoff_waypoints, to_yaml  # noqa: E402

DEFAULT_OUTPUT = SIM_DIR.parent / "src" / "task_executor" / "config" / "valkyrie_task.yaml"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT, help="YAML file to write")
    parser.add_argument("--no-write", action="store_true", help="only print the YAML")
    parser.add_argument("--check", action="store_true", help="compare with --output instead of writing")
    args = parser.parse_args(argv)

    text = to_yaml(compute_handoff_waypoints())
    sys.stdout.write(text)
    if args.check:
        current = args.output.read_text() if args.output.exists() else ""
        if current != text:
            print(f"{args.output} is out of date; run sim/tools/valkyrie_waypoints.py", file=sys.stderr)
            return 1
        return 0
    if not args.no_write:
        args.output.parent.mkdir(parents=True, exist_ok=True)
        args.output.write_text(text)
        print(f"# wrote {args.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
