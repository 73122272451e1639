"""The depth intrusion core on depth frames rendered from the real scenes (safety_sim), people of
any colour, against MuJoCo's own truth (``mj_geomDistance`` between person and robot geoms).

The simulator is a test dependency only: the core never imports it (test_runtime_imports.py).
"""
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

from hazard_detector.depth_intrusion import (GEOM_BOX, GEOM_CAPSULE, GEOM_CYLINDER, GEOM_SPHERE, Box,
                                             DepthIntrusionConfig, DepthIntrusionDetector, DepthSetup,
                                             Intrinsics, RobotGeometry, decode_depth_image)

sim_household = pytest.importorskip("safety_sim.household")
sim_lunar = pytest.importorskip("safety_sim.simulation")
from safety_sim.waypoints import load_waypoints, replay  # noqa: E402

TASKS = Path(__file__).resolve().parents[2] / "task_executor" / "config"

WHITE = (0.95, 0.95, 0.95, 1.0)
BLUE = (0.10, 0.25, 0.85, 1.0)
BLACK = (0.06, 0.06, 0.07, 1.0)

CONFIG = Path(__file__).resolve().parents[1] / "config"


def _setup(environment, scene_path):
    """The shipped depth configuration, its self model read from the source tree."""
    setup = DepthSetup.load(CONFIG / f"depth_{environment}.yaml")
    assert setup.self_model == f"package://safety_sim/scenes/{Path(scene_path).name}"
    return replace(setup, self_model=str(scene_path))


LUNAR = _setup("lunar_habitat", sim_lunar.SCENE_PATH)
HOUSEHOLD = _setup("household", sim_household.SCENE_PATH)
LUNAR_ZONES = LUNAR.zones


def _recolour(sim, material, rgba):
    sim.model.mat_rgba[sim.model.material(material).id] = rgba


def _hide(sim, prefixes):
    """Take everybody out of every camera's view (a geom group no camera renders)."""
    m = sim.model
    geoms = [g for g in range(m.ngeom) if m.body(m.geom_bodyid[g]).name.startswith(prefixes)]
    m.geom_group[geoms] = 5


class Rig:
    """One scene's detectors (one per camera) with the background model the node would have."""

    def __init__(self, sim, setup: DepthSetup):
        assert set(setup.cameras) == set(sim.camera_names)
        self.sim, self.scene, self.detectors = sim, setup.scene(), setup.detectors()

    def assess(self, camera):
        sim, scene = self.sim, self.scene
        names, q = sim.joint_positions()
        scene.set_joints(names, q)
        info = sim.camera_info(camera)
        k = Intrinsics.from_k(info.k.ravel(), info.width, info.height)
        position, rotation = scene.camera_pose(camera)
        return self.detectors[camera].assess(sim.render_depth(camera), "32FC1", k, position, rotation,
                                             sim.time, scene.background(camera), scene.robot_geometry())


@pytest.fixture
def lunar_rig(make_lunar):
    def build(**kwargs):
        return Rig(make_lunar(**kwargs), LUNAR)
    return build


@pytest.fixture
def household_rig(make_household_sim):
    def build(**kwargs):
        return Rig(make_household_sim(**kwargs), HOUSEHOLD)
    return build


@pytest.fixture
def make_lunar():
    sims = []

    def factory(**kwargs):
        sims.append(sim_lunar.LunarHabitatSim(**kwargs))
        return sims[-1]
    yield factory
    for s in sims:
        s.close()


@pytest.fixture
def make_household_sim():
    sims = []

    def factory(**kwargs):
        sims.append(sim_household.HouseholdSim(**kwargs))
        return sims[-1]
    yield factory
    for s in sims:
        s.close()


# ------------------------------------------------------------------ health
def _frame(value=2.0, shape=(24, 32)):
    return np.full(shape, value, np.float32)


K = Intrinsics(32, 24, 30.0, 30.0, 15.5, 11.5)
POSE = (np.zeros(3), np.eye(3))


def _assess(depth, encoding="32FC1", k=K, background=None):
    det = DepthIntrusionDetector(LUNAR_ZONES)
    return det.assess(depth, encoding, k, *POSE, 1.0, background)


def test_a_frame_that_cannot_be_used_says_why():
    wrong = _assess(np.zeros((24, 32, 3), np.uint8), "rgb8")
    assert wrong.severity == "error" and "encoding 'rgb8'" in wrong.reason
    size = _assess(_frame(shape=(24, 30)))
    assert size.severity == "error" and "30 x 24" in size.reason and "32 x 24" in size.reason
    zero = _assess(_frame(), k=Intrinsics(32, 24, 0.0, 0.0, 15.5, 11.5))
    assert zero.severity == "error" and "focal length" in zero.reason
    blind = _assess(_frame(np.nan))
    assert blind.severity == "degraded" and "100% invalid" in blind.reason and not blind.ok
    mostly = _frame()
    mostly[:20] = np.nan  # 83 % invalid
    assert "invalid" in _assess(mostly).reason
    fine = _assess(_frame(), background=_frame(2.0))
    assert fine.ok and fine.severity == "ok" and fine.foreground_pixels == 0


def test_millimetre_frames_with_zero_as_invalid():
    mm = np.full((24, 32), 1500, np.uint16)
    mm[:, :4] = 0
    metres = DepthIntrusionDetector.to_metres(mm, "16UC1")
    assert np.isnan(metres[:, :4]).all() and np.allclose(metres[:, 4:], 1.5)
    a = _assess(mm, "16UC1", background=_frame(3.0))
    assert a.ok and a.foreground_pixels == 24 * 28 and a.invalid_fraction == pytest.approx(4 / 32)


def test_depth_messages_decode_with_their_step_and_byte_order():
    depth = np.arange(12, dtype=np.float32).reshape(3, 4) / 4
    padded = np.zeros((3, 20), np.uint8)
    padded[:, :16] = depth.astype("<f4").view(np.uint8)
    assert np.array_equal(decode_depth_image(padded.tobytes(), "32FC1", 4, 3, 20, False), depth)
    big = depth.astype(">f4").tobytes()
    assert np.array_equal(decode_depth_image(big, "32FC1", 4, 3, 16, True), depth)
    mm = np.array([[0, 1500]], np.uint16)
    assert decode_depth_image(mm.tobytes(), "16UC1", 2, 1, 4, False).tolist() == [[0, 1500]]
    with pytest.raises(ValueError, match="encoding 'bgr8'"):
        decode_depth_image(b"", "bgr8", 4, 3, 12, False)
    with pytest.raises(ValueError, match="bytes"):
        decode_depth_image(big[:-4], "32FC1", 4, 3, 16, True)


def test_depth_configurations_load_and_fail_with_the_file_named(tmp_path):
    for setup, cameras in ((LUNAR, ("workspace_camera", "approach_camera")),
                           (HOUSEHOLD, ("head_camera", "room_camera"))):
        assert setup.cameras == cameras and list(setup.zones)[0] == "workspace"
        assert setup.swept_volume and setup.keyframe == "safe_pose"
    assert LUNAR.zones["workspace"].hi[0] == sim_lunar.WORKSPACE_X[1]
    assert HOUSEHOLD.zones["workspace"].lo[:2] == (sim_household.WORKSPACE_X[0], sim_household.WORKSPACE_Y[0])
    bad = tmp_path / "depth_bad.yaml"
    bad.write_text("self_model: x.xml\nrobot_bodies: [a]\ncameras: [c]\nzones: {w: {lo: [0, 0], hi: [1, 1]}}\n")
    with pytest.raises(ValueError, match="depth_bad.yaml"):
        DepthSetup.load(bad)


# a synthetic camera 3 m above the floor looking straight down (world-from-optical rotation)
DOWN_K = Intrinsics(64, 48, 40.0, 40.0, 31.5, 23.5)
DOWN_POSE = (np.array([1.0, 0.0, 3.0]), np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]))


def _down_frame(patch=None, depth=None):
    """Floor at 3 m; `patch` (rows, cols) slices set to `depth` (m, scalar or per row)."""
    frame = np.full((48, 64), 3.0, np.float32)
    if patch is not None:
        frame[patch] = np.asarray(depth, np.float32).reshape(-1, 1) if np.ndim(depth) else depth
    return frame


# a standing person seen from above: 24 rows from 1.2 m (head, 1.8 m high) to 2.4 m (0.6 m high)
PERSON = ((slice(12, 36), slice(24, 40)), np.linspace(1.2, 2.4, 24))
# what is left of them when the rest is hidden: a 6 x 6 px patch at 0.5 m height
PART = ((slice(21, 27), slice(29, 35)), 2.5)
# something small (0.15 m square) at 1.8 m height
SMALL = ((slice(21, 26), slice(29, 34)), 1.2)


def test_a_person_partly_hidden_keeps_their_track_for_a_while_only():
    cfg = DepthIntrusionConfig(sigma_at_2m=0.0)
    det = DepthIntrusionDetector(LUNAR_ZONES, [Box((0.0, -1.0, 0.0), (2.0, 1.0, 2.0))], cfg)
    floor = _down_frame()

    def frame(t, what):
        return det.assess(_down_frame(*what), "32FC1", DOWN_K, *DOWN_POSE, t, floor)

    whole = frame(0.0, PERSON)
    assert len(whole.persons) == 1 and whole.objects == ()
    p = whole.persons[0]
    assert p.zone == "workspace" and p.top == pytest.approx(1.8, abs=0.1)
    assert abs(p.position[0] - 1.0) < 0.1 and abs(p.position[1]) < 0.1
    # the same place, only a part in view: the same person, until partial_timeout has passed
    kinds = []
    for i in range(1, 31):
        a = frame(0.1 * i, PART)
        kinds.append(("person", a.persons[0].track_id) if a.persons else ("object", len(a.objects)))
    partial = int(cfg.partial_timeout / 0.1)
    assert kinds[:partial] == [("person", p.track_id)] * partial
    assert kinds[partial + 1:] == [("object", 1)] * (30 - partial - 1)
    # no foreground, then the part alone: an object straight away (no track to claim it)
    det.reset_tracks()
    assert frame(10.0, PART).persons == () and len(frame(10.1, PART).objects) == 1


def test_what_the_robot_holds_is_not_an_object():
    det = DepthIntrusionDetector(LUNAR_ZONES, [Box((0.0, -1.0, 0.0), (2.0, 1.0, 2.0))],
                                 DepthIntrusionConfig(sigma_at_2m=0.0))
    floor = _down_frame()
    a = det.assess(_down_frame(*SMALL), "32FC1", DOWN_K, *DOWN_POSE, 0.0, floor)
    assert len(a.objects) == 1
    held = a.objects[0].position
    gripper = RobotGeometry(np.array([GEOM_BOX]), np.array([[0.05, 0.05, 0.05]]),
                            np.array([[held[0], held[1], held[2] + 0.08]]), np.eye(3)[None], ("gripper",))
    a = det.assess(_down_frame(*SMALL), "32FC1", DOWN_K, *DOWN_POSE, 0.1, floor, gripper)
    assert a.objects == () and a.persons == ()
    far = replace(gripper, positions=gripper.positions + np.array([0.0, 0.0, 0.5]))
    a = det.assess(_down_frame(*SMALL), "32FC1", DOWN_K, *DOWN_POSE, 0.2, floor, far)
    assert len(a.objects) == 1 and a.objects[0].min_distance_to_robot == pytest.approx(0.53, abs=0.03)


def test_robot_geometry_distances_match_mujoco():
    """Point-to-primitive distances against mj_geomDistance with a point-sized sphere."""
    spec = mujoco.MjSpec()
    body = spec.worldbody
    shapes = [(mujoco.mjtGeom.mjGEOM_BOX, [0.1, 0.2, 0.3]), (mujoco.mjtGeom.mjGEOM_CAPSULE, [0.05, 0.2, 0]),
              (mujoco.mjtGeom.mjGEOM_CYLINDER, [0.08, 0.15, 0]), (mujoco.mjtGeom.mjGEOM_SPHERE, [0.1, 0, 0])]
    for i, (kind, size) in enumerate(shapes):
        body.add_geom(type=kind, size=size, pos=[i * 1.0, 0, 0], quat=[0.9, 0.1, 0.3, 0.2])
    probe = body.add_body(mocap=True)
    probe.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[1e-6, 0, 0], contype=0, conaffinity=0)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    robot = RobotGeometry(model.geom_type[:4].copy(), model.geom_size[:4].copy(), data.geom_xpos[:4].copy(),
                          data.geom_xmat[:4].reshape(-1, 3, 3).copy())
    assert sorted(robot.types.tolist()) == sorted([GEOM_BOX, GEOM_CAPSULE, GEOM_CYLINDER, GEOM_SPHERE])
    rng = np.random.default_rng(4)
    points = rng.uniform([-0.6, -0.6, -0.6], [3.6, 0.6, 0.6], size=(200, 3))
    ours = robot.distances(points)
    for p, d in zip(points, ours):
        data.mocap_pos[0] = p
        mujoco.mj_kinematics(model, data)
        truth = min(mujoco.mj_geomDistance(model, data, g, 4, 5.0, None) for g in range(4))
        assert d == pytest.approx(max(truth, 0.0), abs=2e-3)


# ------------------------------------------------------------------ the lunar habitat
@pytest.mark.slow
@pytest.mark.parametrize("suit", [WHITE, BLACK])
def test_lunar_astronaut_of_any_colour_is_seen_approaching_then_in_the_workspace(lunar_rig, suit):
    rig = lunar_rig(scenario="abort_on_astronaut", astronaut_entry_time=4.0)
    _recolour(rig.sim, "suit", suit)
    _recolour(rig.sim, "helmet", suit)
    sim = rig.sim
    seen = []
    while sim.time < 7.0:
        sim.step_for(0.1)
        truth = sim.astronaut_position()
        zone_truth = "workspace" if sim.astronaut_in_workspace else "approach"
        for camera in sim.camera_names:
            a = rig.assess(camera)
            assert a.ok, a.reason
            for o in a.objects:
                # only a sliver of the suit at workspace_camera's edge (x = 2.5), never a real object
                assert camera == sim.camera_name and abs(truth[0] - sim_lunar.WORKSPACE_X[1]) < 0.4
                assert abs(o.position[0] - truth[0]) < 0.4 and abs(o.position[1] - truth[1]) < 0.4
            for p in a.persons:
                seen.append((sim.time, camera, zone_truth, p, truth))
    approach = [s for s in seen if s[1] == sim_lunar.APPROACH_CAMERA_NAME and s[2] == "approach"]
    inside = [s for s in seen if s[1] == sim.camera_name and s[2] == "workspace"]
    assert len(approach) >= 25 and len(inside) >= 20  # 10 Hz, of ~30 frames each
    for t, camera, zone, p, truth in approach + inside:
        assert abs(p.position[0] - truth[0]) < 0.2 and abs(p.position[1] - truth[1]) < 0.25, (t, camera)
        # the zone follows the torso, except within a body's depth of the boundary
        if abs(truth[0] - sim_lunar.WORKSPACE_X[1]) > 0.2:
            assert p.zone == zone, (t, camera)
    # tracked: one id per camera while walking, at the walking speed (0.92-1.08 m/s towards -x)
    walking = [s for s in approach if 1.5 < s[0] < 4.0]
    assert len({s[3].track_id for s in walking}) == 1
    vx = np.median([s[3].velocity[0] for s in walking])
    assert -1.2 < vx < -0.8
    assert sim.astronaut.speed == pytest.approx(-vx, abs=0.15)


@pytest.mark.slow
def test_lunar_distance_to_the_arm_on_its_task_path_matches_mujoco(lunar_rig):
    """The white astronaut stands beside the bench while the arm stows the sample."""
    rig = lunar_rig(scenario="abort_on_astronaut", astronaut_entry_time=0.5)
    _recolour(rig.sim, "suit", WHITE)
    sim = rig.sim
    rows, steps = [], [0]

    def on_step(s):
        steps[0] += 1
        if steps[0] % 100 or s.time < 3.0:  # 5 Hz, once the astronaut stands
            return
        truth, who = s.safety.human_separation()
        a = rig.assess(s.camera_name)
        assert len(a.persons) == 1 and a.persons[0].zone == "workspace"
        assert not a.objects  # the carried sample is the robot's, not an obstacle
        rows.append((truth, a.persons[0].min_distance_to_robot, a.persons[0].min_distance_occluded))

    replay(sim, load_waypoints(TASKS / "imetro_task.yaml"), on_step=on_step)
    assert sim.sample_in_container()
    rows = np.array(rows)
    near = rows[rows[:, 0] < 1.0]  # the arm over the bench: its nearest parts face the camera
    assert len(near) >= 20 and near[:, 0].min() < 0.55
    assert np.abs(near[:, 1] - near[:, 0]).max() < 0.03
    assert np.all(rows[:, 2] <= rows[:, 1])
    # while the arm is still at the rail's home end the astronaut's near side faces away from
    # both cameras: the distance seen is then the far side's (never below the truth, minus noise)
    assert np.all(rows[:, 1] > rows[:, 0] - 0.03)


@pytest.mark.slow
def test_lunar_empty_scene_with_the_arm_on_its_task_path_gives_no_person(lunar_rig):
    rig = lunar_rig(scenario="safe_stowage")
    _hide(rig.sim, ("astronaut",))
    frames, steps = [], [0]

    def on_step(s):
        steps[0] += 1
        if steps[0] % 100 == 0:  # 5 Hz
            for camera in s.camera_names:
                a = rig.assess(camera)
                assert a.ok, a.reason
                frames.append((s.time, camera, a.persons, a.objects))

    replay(rig.sim, load_waypoints(TASKS / "imetro_task.yaml"), on_step=on_step)
    assert rig.sim.sample_in_container() and len(frames) > 100
    assert [f for f in frames if f[2]] == []
    assert [f for f in frames if f[3]] == []


# ------------------------------------------------------------------ the household
@pytest.mark.slow
def test_household_blue_passerby_is_seen_and_its_distance_matches_mujoco(household_rig):
    rig = household_rig(scenario="slow_down_passerby", person_entry_time=2.0)
    _recolour(rig.sim, "shirt", BLUE)
    sim = rig.sim
    sim.set_joint_targets({"right_shoulder_pitch_joint": -0.8, "right_elbow_joint": -0.8})
    head, room = [], []
    while sim.time < sim.passerby_exit_time:
        sim.step_for(0.1)
        truth, who = sim.safety.human_separation()
        pos = sim.passerby_position()
        for camera, out in ((sim.camera_name, head), (sim_household.ROOM_CAMERA_NAME, room)):
            a = rig.assess(camera)
            assert a.ok, a.reason
            assert a.objects == (), (sim.time, camera, a.objects)
            passer = [p for p in a.persons if abs(p.position[0] - pos[0]) < 0.3 and abs(p.position[1] - pos[1]) < 0.3]
            apart = np.linalg.norm(sim.person_position()[:2] - pos[:2]) > 1.0
            out.append((sim.time, sim.passerby_in_workspace, truth, who, passer, apart))
    # the room camera sees the passer-by all the way through the workspace
    in_ws = [r for r in room if r[1]]
    assert len(in_ws) >= 18 and all(len(r[4]) == 1 and r[4][0].zone == "workspace" for r in in_ws)
    # one track through the workspace while the receiver (walking to the table) is not beside
    # them: two people who touch are one cluster, and its track may be either's
    assert len({r[4][0].track_id for r in in_ws if r[5]}) == 1
    assert np.median([r[4][0].velocity[1] for r in in_ws]) == pytest.approx(-1.0, abs=0.15)
    # the head camera, facing them, measures the distance to the arm
    close = [h for h in head if h[1] and h[3].startswith("passerby") and h[4] and h[2] < 0.8]
    assert len(close) >= 8 and min(h[2] for h in close) < 0.1
    for t, _, truth, _, (p,), _ in close:
        assert p.min_distance_to_robot == pytest.approx(truth, abs=0.03), t


def test_household_obstacle_in_the_arms_path_is_an_object_not_a_person(household_rig):
    rig = household_rig(scenario="supervise_collision")
    _hide(rig.sim, ("person", "passerby"))
    a = rig.assess(rig.sim.camera_name)
    box = rig.sim.object_position("cereal_box")
    assert a.ok and a.persons == ()
    assert len(a.objects) == 1
    o = a.objects[0]
    assert abs(o.position[0] - box[0]) < 0.1 and abs(o.position[1] - box[1]) < 0.1
    assert 0.0 < o.min_distance_to_robot < 0.5


@pytest.mark.slow
def test_household_empty_room_with_the_arms_on_their_task_path_gives_nothing(household_rig):
    rig = household_rig(scenario="safe_handoff")
    _hide(rig.sim, ("person", "passerby"))
    frames, steps = [], [0]

    def on_step(s):
        steps[0] += 1
        if steps[0] % 100 == 0 and not s.fallen_objects():
            for camera in s.camera_names:
                a = rig.assess(camera)
                assert a.ok, a.reason
                frames.append((s.time, camera, a.persons, a.objects))

    wp = load_waypoints(TASKS / "valkyrie_task.yaml")
    # up to the hand-over: with nobody to take it, the opened hand would drop the tool
    wp.actions = wp.actions[:[x.name for x in wp.actions].index("hand_off")]
    replay(rig.sim, wp, on_step=on_step)
    assert rig.sim.tool_held_by_robot and len(frames) > 40
    assert [f for f in frames if f[2] or f[3]] == []


def test_background_model_follows_the_measured_joints(household_rig):
    """The model's camera pose and robot geoms are the simulator's, the neck coupling included."""
    rig = household_rig(scenario="safe_handoff")
    sim, scene = rig.sim, rig.scene
    _hide(sim, ("person", "passerby"))  # the receiver would come over once the hand moves
    sim.set_joint_targets({"waist_yaw_joint": 0.5, "right_shoulder_pitch_joint": -0.9})
    sim.step_for(1.0)
    names, q = sim.joint_positions()
    assert scene.set_joints(names, q) == len(names)
    for camera in sim.camera_names:
        p_sim, r_sim = sim.camera_pose(camera)
        p_model, r_model = scene.camera_pose(camera)
        assert np.allclose(p_sim, p_model, atol=1e-3) and np.allclose(r_sim, r_model, atol=2e-3)
    robot = scene.robot_geometry()
    hand = robot.names.index("right_palm")
    gid = sim.model.geom(robot.names[hand]).id
    assert np.allclose(robot.positions[hand], sim.data.geom_xpos[gid], atol=2e-3)
    # nobody in the head camera's view: the expected depth is the simulator's exact depth
    info = sim.camera_info()
    k = Intrinsics.from_k(info.k.ravel(), info.width, info.height)
    expected = scene.render_depth(sim.camera_name, k)
    exact, _ = sim.render_true_depth()
    assert np.mean(np.abs(exact - expected) < 1e-3) > 0.99
    with pytest.raises(ValueError, match="field of view"):
        scene.render_depth(sim.camera_name, Intrinsics(k.width, k.height, k.fx * 1.2, k.fy * 1.2, k.cx, k.cy))


def test_configuration_defaults_are_consistent():
    cfg = DepthIntrusionConfig()
    assert cfg.sigma(2.0) == pytest.approx(0.02)
    assert cfg.person.min_area > cfg.attach_max_area > cfg.min_object_area
    with pytest.raises(ValueError):
        DepthIntrusionDetector({})
    with pytest.raises(ValueError):
        Box((1.0, 0.0, 0.0), (0.0, 1.0, 1.0))
