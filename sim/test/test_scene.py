"""The MJCF scene: loads, has the named joints/sites/camera, UR10e DH geometry, nothing orange."""
import colorsys
import math

import mujoco
import numpy as np
import pytest

from safety_sim import simulation
from safety_sim.simulation import ARM_JOINT_NAMES, JOINT_NAMES, SCENE_PATH

UR10E_DH = [  # (d, a, alpha) of the public UR10e parameters
    (0.1807, 0.0, math.pi / 2),
    (0.0, -0.6127, 0.0),
    (0.0, -0.57155, 0.0),
    (0.17415, 0.0, math.pi / 2),
    (0.11985, 0.0, -math.pi / 2),
    (0.11655, 0.0, 0.0),
]
UR_JOINTS = ARM_JOINT_NAMES[2:]


def _dh_fk(q):
    t = np.eye(4)
    for (d, a, alpha), th in zip(UR10E_DH, q):
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(alpha), math.sin(alpha)
        t = t @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                          [0, sa, ca, d], [0, 0, 0, 1]])
    return t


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
    assert model.nu == len(JOINT_NAMES)
    for site in ("ee_site", "tool0", "container_site"):
        assert model.site(site).id >= 0
    assert model.camera("workspace_camera").id >= 0
    assert model.body("astronaut").mocapid >= 0
    assert model.equality("grasp_weld").id >= 0
    assert model.key("safe_pose").id >= 0
    # no shadows: shadow map off and no light casts shadows
    assert model.vis.quality.shadowsize == 0
    assert not model.light_castshadow.any()


def test_joint_ranges(model):
    assert tuple(model.joint("rail_joint").range) == pytest.approx((0.0, 2.0))
    assert tuple(model.joint("lift_joint").range) == pytest.approx((0.0, 0.7))
    assert tuple(model.joint("gripper_joint").range) == pytest.approx((0.0, 0.025))
    for name in UR_JOINTS:
        lim = math.pi if name == "elbow_joint" else 2 * math.pi
        assert tuple(model.joint(name).range) == pytest.approx((-lim, lim), abs=1e-6)
    assert model.jnt_type[model.joint("rail_joint").id] == mujoco.mjtJoint.mjJNT_SLIDE
    assert np.allclose(model.jnt_axis[model.joint("rail_joint").id], [1, 0, 0])
    assert np.allclose(model.jnt_axis[model.joint("lift_joint").id], [0, 0, 1])


def test_ur10e_links_follow_dh_parameters(model):
    data = mujoco.MjData(model)
    base = model.body("base_link").id
    rng = np.random.default_rng(1)
    for _ in range(5):
        q = rng.uniform(-3.0, 3.0, 6)
        for name, v in zip(UR_JOINTS, q):
            data.qpos[model.jnt_qposadr[model.joint(name).id]] = v
        mujoco.mj_kinematics(model, data)
        rb = data.xmat[base].reshape(3, 3)
        tool = model.site("tool0").id
        p = rb.T @ (data.site_xpos[tool] - data.xpos[base])
        r = rb.T @ data.site_xmat[tool].reshape(3, 3)
        t = _dh_fk(q)
        assert np.allclose(p, t[:3, 3], atol=1e-9)
        assert np.allclose(r, t[:3, :3], atol=1e-9)


def test_link_masses(model):
    masses = [model.body(b).mass[0] for b in ("shoulder_link", "upper_arm_link", "forearm_link",
                                              "wrist_1_link", "wrist_2_link", "wrist_3_link")]
    assert masses == pytest.approx([7.4, 12.9, 3.9, 1.4, 1.4, 0.4])


def _is_orange(rgba) -> bool:
    h, s, v = colorsys.rgb_to_hsv(*rgba[:3])
    return 10 / 360 <= h <= 70 / 360 and s >= 0.4 and v >= 0.2


def test_only_the_astronaut_is_orange(model):
    astronaut_bodies = {model.body(n).id for n in (
        "astronaut", "astronaut_leg_left", "astronaut_leg_right", "astronaut_arm_left", "astronaut_arm_right")}
    suit = model.material("suit").id
    assert _is_orange(model.mat_rgba[suit])
    for g in range(model.ngeom):
        mat = model.geom_matid[g]
        rgba = model.mat_rgba[mat] if mat >= 0 else model.geom_rgba[g]
        if model.geom_bodyid[g] in astronaut_bodies:
            continue
        assert not _is_orange(rgba), f"geom {model.geom(g).name} is orange-ish: {rgba}"
    # the astronaut does wear the suit
    worn = {model.geom_bodyid[g] for g in range(model.ngeom) if model.geom_matid[g] == suit}
    assert worn == astronaut_bodies


def test_sample_and_container_on_the_bench(make_sim):
    sim = make_sim(scenario="safe_stowage")
    sim.step_for(1.0)
    s, c = sim.sample_position(), sim.container_position()
    assert s[2] == pytest.approx(simulation.BENCH_HEIGHT + 0.025, abs=3e-3)  # resting on the top
    assert c[0] - s[0] == pytest.approx(1.0, abs=0.05)  # ~1 m apart along x
    assert not sim.sample_in_container()
    assert sim.ground_truth_hazards() == []
