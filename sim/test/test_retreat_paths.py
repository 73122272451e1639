"""An abort from anywhere on either robot's task path retreats without touching the scene."""
from pathlib import Path

import mujoco
import pytest
import yaml

from safety_sim import household, simulation
from safety_sim.retreat_paths import RetreatChecker, retreat_contacts
from safety_sim.waypoints import TaskWaypoints, Waypoint

CONFIG = Path(__file__).resolve().parents[2] / "src" / "task_executor" / "config"
ROBOTS = {
    "imetro": (simulation.SCENE_PATH, simulation.SAFE_POSE_KEY, ["sample"]),
    "valkyrie": (household.SCENE_PATH, household.SAFE_POSE_KEY, ["tool"]),
}


def committed(robot):
    """The robot's committed task file, and its actions' via poses."""
    doc = yaml.safe_load((CONFIG / f"{robot}_task.yaml").read_text())
    wp = TaskWaypoints(doc["joint_names"], doc["safe_pose"],
                       [Waypoint(a["name"], a["positions"], a["gripper"]) for a in doc["actions"]])
    via = {a["name"]: a["retreat_via"] for a in doc["actions"] if a.get("retreat_via")}
    return wp, via


def checker(robot, wp):
    scene, key, task_bodies = ROBOTS[robot]
    return RetreatChecker(mujoco.MjModel.from_xml_path(str(scene)), wp.joint_names, key, task_bodies)


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_every_abort_retreat_of_the_committed_task_is_clear(robot):
    wp, via = committed(robot)
    touched = retreat_contacts(checker(robot, wp), wp, via)
    assert all(not hits for hits in touched.values()), touched


def test_straight_out_of_the_container_would_hit_its_wall():
    # what 4 of 22 help_sample_falls trials did before place_in_container had a via pose
    wp, _ = committed("imetro")
    touched = retreat_contacts(checker("imetro", wp), wp, {})
    assert touched["approach_sample"] == [] and touched["move_to_container"] == []
    low = [names for s, names in touched["place_in_container"] if s >= 0.8]
    assert low and all("container_wall_nx" in names for names in low), touched


def test_the_checker_sees_a_pose_inside_the_bench():
    wp, _ = committed("imetro")
    check = checker("imetro", wp)
    grasp = wp.actions[1].positions  # grasp_sample: fingertips just above the bench top
    assert check.contacts(grasp) == set()
    lift = wp.joint_names.index("lift_joint")
    pressed = list(grasp)
    pressed[lift] -= 0.15  # lift 15 cm lower: through the bench top
    assert check.contacts(pressed), "a hand pushed into the bench touches nothing?"
