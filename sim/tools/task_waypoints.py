#!/usr/bin/env python3
"""Compute the joint-space waypoints of a robot's task with the IK and print them as YAML.

Each action's abort retreat is swept through the scene, and where the straight line to the safe
pose touches something the action gets a `retreat_via` pose (safety_sim.retreat_paths).

iMETRO's lunar stowage (writes src/task_executor/config/imetro_task.yaml) or Valkyrie's tool
hand-over (valkyrie_task.yaml). Usage, from the repository root or anywhere:
    python sim/tools/task_waypoints.py --robot imetro             # print and write the task file
    python sim/tools/task_waypoints.py --robot valkyrie --no-write # print only
    python sim/tools/task_waypoints.py --robot imetro --check     # exit 1 if the file is out of date
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

SIM_DIR = Path(__file__).resolve().parents[1]
if str(SIM_DIR) not in sys.path:
    sys.path.insert(0, str(SIM_DIR))

CONFIG_DIR = SIM_DIR.parent / "src" / "task_executor" / "config"


def waypoints_yaml(robot: str) -> str:
    """Return the task YAML of `robot` (imetro or valkyrie), computed with the IK."""
    import mujoco

    from safety_sim.retreat_paths import with_retreat_vias

    if robot == "imetro":
        from safety_sim.simulation import SAFE_POSE_KEY, SCENE_PATH
        from safety_sim.waypoints import compute_stowage_waypoints, to_yaml

        model = mujoco.MjModel.from_xml_path(str(SCENE_PATH))
        return to_yaml(with_retreat_vias(model, compute_stowage_waypoints(model), SAFE_POSE_KEY, ["sample"]))
    from safety_sim.household import SAFE_POSE_KEY, SCENE_PATH
    from safety_sim.household_waypoints import compute_handoff_waypoints, to_yaml

    model = mujoco.MjModel.from_xml_path(str(SCENE_PATH))
    return to_yaml(with_retreat_vias(model, compute_handoff_waypoints(model), SAFE_POSE_KEY, ["tool"]))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robot", required=True, choices=("imetro", "valkyrie"), help="whose task")
    parser.add_argument("--output", type=Path, help="YAML file to write (default: the robot's task file)")
    parser.add_argument("--no-write", action="store_true", help="only print the YAML")
    parser.add_argument("--check", action="store_true", help="compare with --output instead of writing")
    args = parser.parse_args(argv)
    output = args.output or CONFIG_DIR / f"{args.robot}_task.yaml"

    text = waypoints_yaml(args.robot)
    sys.stdout.write(text)
    if args.check:
        current = output.read_text() if output.exists() else ""
        if current != text:
            print(f"{output} is out of date; run sim/tools/task_waypoints.py --robot {args.robot}",
                  file=sys.stderr)
            return 1
        return 0
    if not args.no_write:
        output.parent.mkdir(parents=True, exist_ok=True)
        output.write_text(text)
        print(f"# wrote {output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
