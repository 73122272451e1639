"""The household MJCF: loads, Valkyrie's joints/actuators/sites/camera, proportions, colours."""
import colorsys

import mujoco
import numpy as np
import pytest

from safety_sim import household
from safety_sim.household import (GRIPPER_CLOSED, JOINT_NAMES, LEFT_ARM_JOINT_NAMES,
                                  RIGHT_ARM_JOINT_NAMES, SCENE_PATH, TASK_JOINT_NAMES)


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(SCENE_PATH))


def test_scene_is_package_data_and_loads(model):
    assert SCENE_PATH.is_file() and SCENE_PATH.parent.name == "scenes"
    assert model.opt.timestep == pytest.approx(0.002)
    assert model.opt.gravity[2] == pytest.approx(-9.81)
    for name in JOINT_NAMES:
        assert model.joint(name).id >= 0
        assert model.actuator(name).id >= 0  # one position actuator per exposed joint
    assert model.nu == len(JOINT_NAMES) == 16
    assert TASK_JOINT_NAMES == ("waist_yaw_joint",) + RIGHT_ARM_JOINT_NAMES
    assert [n.replace("right_", "") for n in RIGHT_ARM_JOINT_NAMES] == [
        "shoulder_pitch_joint", "shoulder_roll_joint", "shoulder_yaw_joint", "elbow_joint",
        "wrist_yaw_joint", "wrist_roll_joint", "wrist_pitch_joint"]
    assert [n.replace("left_", "") for n in LEFT_ARM_JOINT_NAMES] == [
        n.replace("right_", "") for n in RIGHT_ARM_JOINT_NAMES]
    for site in ("ee_site", "tool_grasp_site", "tool_handoff_site", "person_palm"):
        assert model.site(site).id >= 0
    assert model.camera("head_camera").id >= 0
    for body in ("person", "passerby"):
        assert model.body(body).mocapid >= 0
    assert model.equality("grasp_weld").id >= 0 and model.equality("handoff_weld").id >= 0
    assert model.key("safe_pose").id >= 0
    assert model.vis.quality.shadowsize == 0
    assert not model.light_castshadow.any()
    assert tuple(model.joint("gripper_joint").range) == pytest.approx((0.0, GRIPPER_CLOSED))
    # ee_site is in the right hand
    assert model.body(int(model.site_bodyid[model.site("ee_site").id])).name == "right_hand"


def _fk(model, q):
    data = mujoco.MjData(model)
    for n, v in q.items():
        data.qpos[model.jnt_qposadr[model.joint(n).id]] = v
    mujoco.mj_forward(model, data)
    return data


def test_valkyrie_proportions(model):
    data = _fk(model, {n: 0.0 for n in JOINT_NAMES})  # arms hanging straight down
    sh = data.body("right_shoulder_pitch_link").xpos
    elbow = data.body("right_elbow_link").xpos
    wrist = data.body("right_wrist_roll_link").xpos
    assert np.linalg.norm(elbow - sh) == pytest.approx(0.32)  # upper arm ~0.3 m
    assert np.linalg.norm(wrist - elbow) == pytest.approx(0.30)  # forearm ~0.3 m
    assert sh[2] == pytest.approx(1.42) and sh[1] == pytest.approx(-0.26)
    assert np.allclose(data.body("left_shoulder_pitch_link").xpos, sh * [1, -1, 1])
    # the arm hangs down at zero; the head tops out near Valkyrie's 1.8 m
    ee = data.site("ee_site").xpos
    assert ee[2] < sh[2] - 0.7 and abs(ee[0]) < 1e-6
    head = data.geom("head_shell")
    assert 1.75 <= head.xpos[2] + model.geom("head_shell").size[2] <= 1.9
    cam = data.cam_xpos[model.camera("head_camera").id]
    assert cam[2] == pytest.approx(1.66) and cam[0] > 0.1
    # the head camera looks forward and down at the table
    view = -data.cam_xmat[model.camera("head_camera").id].reshape(3, 3)[:, 2]
    assert view[0] > 0.6 and view[2] < -0.6 and abs(view[1]) < 1e-9


def test_joint_axes_and_mirrored_ranges(model):
    for side in ("right", "left"):
        axes = [model.jnt_axis[model.joint(f"{side}_{j}_joint").id] for j in (
            "shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_yaw", "wrist_roll", "wrist_pitch")]
        assert np.allclose(axes, [[0, 1, 0], [1, 0, 0], [0, 0, 1], [0, 1, 0], [0, 0, 1], [1, 0, 0], [0, 1, 0]])
    r = model.joint("right_shoulder_roll_joint").range
    lft = model.joint("left_shoulder_roll_joint").range
    assert tuple(lft) == pytest.approx((-r[1], -r[0]))
    assert model.jnt_axis[model.joint("waist_yaw_joint").id] == pytest.approx([0, 0, 1])


def _is_orange(rgba) -> bool:
    h, s, v = colorsys.rgb_to_hsv(*rgba[:3])
    return 10 / 360 <= h <= 70 / 360 and s >= 0.4 and v >= 0.2


def test_only_the_shirts_are_orange(model):
    shirt = model.material("shirt").id
    assert _is_orange(model.mat_rgba[shirt])
    worn = set()
    for g in range(model.ngeom):
        mat = model.geom_matid[g]
        rgba = model.mat_rgba[mat] if mat >= 0 else model.geom_rgba[g]
        if mat == shirt:
            worn.add(model.geom(g).name.split("_")[0])
            continue
        assert not _is_orange(rgba), f"geom {model.geom(g).name} is orange-ish: {rgba}"
    assert worn == {"person", "passerby"}
    # the robot is white, grey and black
    bodies = {g: model.body(int(model.geom_bodyid[g])).name for g in range(model.ngeom)}
    robot = [g for g, b in bodies.items() if b in ("pelvis", "torso", "head") or b.startswith(("right_", "left_"))]
    assert len(robot) >= 40
    for g in robot:
        r, gr, b = model.mat_rgba[model.geom_matid[g]][:3]
        assert max(r, gr, b) - min(r, gr, b) < 0.05, model.geom(g).name  # unsaturated
    # the tool is green
    h, s, _ = colorsys.rgb_to_hsv(*model.mat_rgba[model.material("tool_grip").id][:3])
    assert 90 / 360 < h < 150 / 360 and s > 0.5


def test_initial_state(make_household):
    sim = make_household(scenario="safe_handoff")
    sim.step_for(1.0)
    assert sim.ground_truth_hazards() == []
    for name in ("tool", "cup", "cereal_box"):
        resting = household.TABLE_HEIGHT + (0.009 if name == "tool" else 0.0)
        assert sim.object_position(name)[2] == pytest.approx(resting, abs=3e-3)
    lo, hi = household.TABLE_X
    assert lo < sim.tool_position()[0] < hi
    # hands at the safe pose: in front of the chest, well above the table
    ee, _ = sim.end_effector_pose()
    assert ee[2] > household.TABLE_HEIGHT + 0.2
    names, q = sim.joint_positions()
    assert names == list(JOINT_NAMES)
    assert q == pytest.approx([sim.safe_pose()[n] for n in names], abs=2e-3)
    # nobody in the workspace, the tool is on the table
    assert not sim.person_in_workspace and not sim.passerby_in_workspace
    assert not sim.tool_held_by_robot and not sim.tool_held_by_person


def test_gaze_stabilisation_keeps_the_head_camera_still(make_household):
    sim = make_household(scenario="safe_handoff")
    cam = sim.model.camera("head_camera").id
    pos0, rot0 = sim.data.cam_xpos[cam].copy(), sim.data.cam_xmat[cam].copy()
    sim.set_joint_targets({"waist_yaw_joint": 0.5})
    sim.step_for(1.5)
    assert sim.joint_position_dict()["waist_yaw_joint"] == pytest.approx(0.5, abs=5e-3)
    assert np.allclose(sim.data.cam_xpos[cam], pos0, atol=2e-3)
    assert np.allclose(sim.data.cam_xmat[cam], rot0, atol=5e-3)


def test_position_actuators_track_closely(make_household):
    sim = make_household(scenario="safe_handoff")
    target = dict(zip(household.TASK_JOINT_NAMES, (0.2, -0.4, -0.1, 0.2, -1.2, 0.3, 0.2, 0.4)))
    target.update({"left_elbow_joint": -1.5, "left_shoulder_pitch_joint": -0.2})
    sim.set_joint_targets(target)
    sim.step_for(1.5)
    q = sim.joint_position_dict()
    for n, v in target.items():
        assert q[n] == pytest.approx(v, abs=3e-3), n
    _, vel = sim.joint_velocities()
    assert np.abs(vel).max() < 1e-2


def test_unknown_and_bad_targets(make_household):
    sim = make_household()
    assert sim.set_joint_targets({"no_such_joint": 1.0, "waist_yaw_joint": 9.0}) == ["no_such_joint"]
    assert sim.joint_targets()["waist_yaw_joint"] == pytest.approx(1.2)  # clamped to the range
    with pytest.raises(ValueError):
        sim.set_joint_targets({"right_elbow_joint": float("nan")})
    with pytest.raises(ValueError):
        make_household(scenario="abort_on_astronaut")
    with pytest.raises(ValueError):
        make_household(lighting_scale=3.0)
