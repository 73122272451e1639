#!/usr/bin/env python3
"""Render the documentation pictures of the lunar-habitat scene into sim/docs/.

    python sim/tools/render_docs.py

lunar_habitat_camera.png: workspace_camera (320x240) while the arm carries the sample and the
astronaut stands in the workspace; lunar_habitat_scene.png: a wide free camera of the same moment.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
SIM_DIR = Path(__file__).resolve().parents[1]
if str(SIM_DIR) not in sys.path:
    sys.path.insert(0, str(SIM_DIR))

import cv2  # noqa: E402

from safety_sim.simulation import LunarHabitatSim  # noqa: E402
from safety_sim.waypoints import load_waypoints, move_linear  # noqa: E402


def main() -> int:
    docs = SIM_DIR / "docs"
    docs.mkdir(exist_ok=True)
    wp = load_waypoints(SIM_DIR.parent / "src" / "task_executor" / "config" / "imetro_task.yaml")
    sim = LunarHabitatSim(seed=0, scenario="abort_on_astronaut", astronaut_entry_time=8.0)
    for action in wp.actions[:4]:  # up to move_to_container: the sample is in the gripper
        move_linear(sim, dict(zip(wp.joint_names, action.positions)), max_speed=0.5)
        sim.set_joint_targets({"gripper_joint": action.gripper})
        sim.step_for(0.6)
    sim.step_for(max(0.0, sim.astronaut_entry_time + 2.5 - sim.time))
    assert sim.astronaut_in_workspace and sim.sample_grasped
    cv2.imwrite(str(docs / "lunar_habitat_camera.png"), cv2.cvtColor(sim.render_camera(), cv2.COLOR_RGB2BGR))
    cv2.imwrite(str(docs / "lunar_habitat_scene.png"),
                cv2.cvtColor(sim.render_free_camera(width=800, height=600), cv2.COLOR_RGB2BGR))
    print(f"t = {sim.time:.2f} s sim, hazards {sim.ground_truth_hazards()}; wrote {docs}")
    sim.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
