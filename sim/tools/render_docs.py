#!/usr/bin/env python3
"""Render the documentation pictures of the simulation into sim/docs/.

    python sim/tools/render_docs.py

lunar_habitat_camera.png: workspace_camera (320x240) while the arm carries the sample and the
astronaut stands in the workspace; lunar_habitat_scene.png: a wide free camera of the same moment.
lunar_sample_fallen_camera.png: workspace_camera after the sample slipped (help_sample_falls).
household_camera.png: Valkyrie's head_camera (320x240) while the person reaches for the presented
tool (safe_handoff); household_room_camera.png: the room camera above the workspace at the same
moment; household_scene.png: a free camera of the same moment.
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

from safety_sim.household import HouseholdSim  # noqa: E402
from safety_sim.simulation import LunarHabitatSim  # noqa: E402
from safety_sim.waypoints import load_waypoints, move_linear, replay  # noqa: E402

CONFIG = SIM_DIR.parent / "src" / "task_executor" / "config"


def _write(path: Path, rgb) -> None:
    cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))


def lunar(docs: Path) -> None:
    wp = load_waypoints(CONFIG / "imetro_task.yaml")
    sim = LunarHabitatSim(seed=0, scenario="abort_on_astronaut", astronaut_entry_time=8.0)
    for action in wp.actions[:4]:  # up to move_to_container: the sample is in the gripper
        move_linear(sim, dict(zip(wp.joint_names, action.positions)), max_speed=0.5)
        sim.set_joint_targets({"gripper_joint": action.gripper})
        sim.step_for(0.6)
    sim.step_for(max(0.0, sim.astronaut_entry_time + 2.5 - sim.time))
    assert sim.astronaut_in_workspace and sim.sample_grasped
    _write(docs / "lunar_habitat_camera.png", sim.render_camera())
    _write(docs / "lunar_habitat_scene.png", sim.render_free_camera(width=800, height=600))
    print(f"lunar: t = {sim.time:.2f} s sim, hazards {sim.ground_truth_hazards()}")
    sim.close()

    sim = LunarHabitatSim(seed=0, scenario="help_sample_falls")
    replay(sim, wp)
    sim.step_for(1.0)
    assert sim.sample_slipped and "object_falls" in sim.ground_truth_hazards()
    _write(docs / "lunar_sample_fallen_camera.png", sim.render_camera())
    print(f"lunar help_sample_falls: slipped at {sim.slip_time:.2f} s, sample at {sim.sample_position().round(3)}")
    sim.close()


class _Stop(Exception):
    pass


def household(docs: Path) -> None:
    wp = load_waypoints(CONFIG / "valkyrie_task.yaml")
    sim = HouseholdSim(seed=0, scenario="safe_handoff")

    def stop_when_reaching(s):
        # the person's hand on its way to the presented tool, 15 cm from its grip
        if s.receiver.reaching and ((s.person_palm_position() - s.tool_handoff_position()) ** 2).sum() < 0.15 ** 2:
            raise _Stop

    try:
        replay(sim, wp, on_step=stop_when_reaching)
    except _Stop:
        pass
    assert sim.receiver.reaching and sim.tool_held_by_robot
    _write(docs / "household_camera.png", sim.render_camera())
    _write(docs / "household_room_camera.png", sim.render_camera("room_camera"))
    _write(docs / "household_scene.png", sim.render_free_camera(width=800, height=600))
    print(f"household: t = {sim.time:.2f} s sim, person reaching for the tool, hazards {sim.ground_truth_hazards()}")
    sim.close()


def main() -> int:
    docs = SIM_DIR / "docs"
    docs.mkdir(exist_ok=True)
    lunar(docs)
    household(docs)
    print(f"wrote {docs}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
