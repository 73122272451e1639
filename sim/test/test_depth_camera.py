"""The RGB-D cameras' depth streams: metres that match the geometry, the sensor model, intrinsics.

The household room camera looks straight down from z = 2.70 m: the floor is a plane at exactly
2.70 m z-depth, the table top (z = 0.90) at 1.80 m, which gives two known ranges.
"""
import numpy as np
import pytest

from safety_sim.depth_sensor import (DEPTH_STREAM, CameraIntrinsics, DepthSensor, DepthSensorModel,
                                     depth_edges, geom_dropout)
from safety_sim.household import ROOM_CAMERA_NAME
from safety_sim.simulation import APPROACH_CAMERA_NAME, WORKSPACE_X

ROOM_CAMERA_HEIGHT = 2.70
TABLE_TOP = 0.90


def _geom_pixels(sim, camera, name):
    _, geom = sim.render_true_depth(camera)
    return geom == sim.model.geom(name).id


def _astronaut_geoms(sim):
    m = sim.model
    return [g for g in range(m.ngeom) if m.body(m.geom_bodyid[g]).name.startswith("astronaut")]


def test_depth_is_metres_of_the_geometry_within_the_noise(make_household):
    sim = make_household()
    true, _ = sim.render_true_depth(ROOM_CAMERA_NAME)
    depth = sim.render_depth(ROOM_CAMERA_NAME)
    assert depth.dtype == np.float32 and depth.shape == (sim.camera_height, sim.camera_width)
    for name, expected in (("floor", ROOM_CAMERA_HEIGHT), ("table_top", ROOM_CAMERA_HEIGHT - TABLE_TOP)):
        px = _geom_pixels(sim, ROOM_CAMERA_NAME, name)
        assert px.sum() > 2000
        # MuJoCo's own depth: the plane's exact distance (float32 rendering); the rest of the
        # geom's pixels are the table top's 2 cm edge faces
        on_plane = px & (np.abs(true - expected) < 2e-3)
        assert on_plane.sum() > 0.9 * px.sum()
        measured = depth[on_plane][np.isfinite(depth[on_plane])]
        sigma = sim.depth_model.sigma(expected)
        assert len(measured) > 1000
        assert abs(float(measured.mean()) - expected) < 4 * sigma / np.sqrt(len(measured)) + 1e-3
        assert abs(float(measured.std()) - sigma) < 0.15 * sigma


def test_noise_grows_with_the_square_of_the_range(make_household):
    sim = make_household()
    true, _ = sim.render_true_depth(ROOM_CAMERA_NAME)
    depth = sim.render_depth(ROOM_CAMERA_NAME)
    stds = {}
    for name in ("floor", "table_top"):
        px = _geom_pixels(sim, ROOM_CAMERA_NAME, name) & np.isfinite(depth)
        assert px.sum() > 2000
        stds[name] = float(np.std(depth[px] - true[px]))
    ratio = stds["floor"] / stds["table_top"]
    expected = (ROOM_CAMERA_HEIGHT / (ROOM_CAMERA_HEIGHT - TABLE_TOP)) ** 2  # 2.25
    assert ratio == pytest.approx(expected, rel=0.12)
    # about 1 % of the range at 2 m
    assert sim.depth_model.sigma(2.0) == pytest.approx(0.02)


def test_range_window_and_nan_invalids(make_sim):
    sim = make_sim(scenario="safe_stowage")
    true, geom = sim.render_true_depth()  # workspace_camera: the far wall lies beyond 6 m
    depth = sim.render_depth()
    model = sim.depth_model
    beyond = true > model.max_range
    assert beyond.sum() > 2000
    assert np.isnan(depth[beyond]).all()
    finite = depth[np.isfinite(depth)]
    assert finite.min() >= model.min_range and finite.max() <= model.max_range
    # no value is invented: invalid pixels are NaN, never 0 or inf
    assert not np.any(depth == 0) and not np.any(np.isinf(depth))
    assert 0.5 < np.isfinite(depth).mean() < 1.0


def test_near_range_limit():
    model = DepthSensorModel(sigma_at_2m=0.0)
    ramp = np.tile(np.linspace(0.05, 8.0, 4000), (4, 1))  # smooth: no depth edges
    sensor = DepthSensor(model, np.zeros(1), np.random.default_rng(0))
    out = sensor.measure(ramp, np.zeros(ramp.shape, int))
    inside = (ramp >= model.min_range) & (ramp <= model.max_range)
    assert np.isnan(out[~inside]).all() and np.isfinite(out[inside]).all()
    assert np.isnan(sensor.measure(ramp, np.full(ramp.shape, -1))).all()  # nothing seen: sky


def test_depth_edges_have_no_returns(make_household):
    sim = make_household()
    true, _ = sim.render_true_depth(ROOM_CAMERA_NAME)
    depth = sim.render_depth(ROOM_CAMERA_NAME)
    edges = depth_edges(true, sim.depth_model.edge_jump)
    # the table's outline against the floor 0.9 m below, the sofa, the robot's arms
    assert edges.sum() > 300
    assert np.isnan(depth[edges]).all()
    table = _geom_pixels(sim, ROOM_CAMERA_NAME, "table_top")
    interior = table & ~edges
    assert np.isfinite(depth[interior]).mean() > 0.95


def test_dark_and_shiny_surfaces_return_less_but_not_nothing(make_sim):
    sim = make_sim(scenario="safe_stowage")
    p = geom_dropout(sim.model, sim.depth_model)
    m = sim.model
    assert p[m.geom("astronaut_visor").id] > p[m.geom("astronaut_boot_left").id] > 0  # dark and shiny
    assert p[m.geom("rail_bar_l").id] == pytest.approx(sim.depth_model.shiny_dropout)  # shiny
    assert p[m.geom("bench_top").id] == 0.0 and p[m.geom("astronaut_torso").id] == 0.0
    true, geom = sim.render_true_depth()
    rail = np.isin(geom, [m.geom("rail_bar_l").id, m.geom("rail_bar_r").id])
    rail &= ~depth_edges(true, sim.depth_model.edge_jump)
    bench = (geom == m.geom("bench_top").id) & ~depth_edges(true, sim.depth_model.edge_jump)
    returns = {"rail": [], "bench": []}
    for _ in range(4):
        depth = sim.render_depth()
        returns["rail"].append(np.isfinite(depth[rail]).mean())
        returns["bench"].append(np.isfinite(depth[bench]).mean())
    assert rail.sum() > 300
    assert np.mean(returns["rail"]) == pytest.approx(1 - sim.depth_model.shiny_dropout, abs=0.05)
    assert np.mean(returns["bench"]) > 0.99


def _darken(model):
    """Switch every light off, the headlight too: complete darkness."""
    for field in ("light_diffuse", "light_ambient", "light_specular"):
        getattr(model, field)[:] = 0.0
    for field in ("diffuse", "ambient", "specular"):
        getattr(model.vis.headlight, field)[:] = 0.0


@pytest.mark.parametrize("camera", [None, APPROACH_CAMERA_NAME])
def test_depth_does_not_depend_on_the_light(make_sim, camera):
    frames, colours = [], []
    for scale in (0.0, 1.0, 2.0):
        sim = make_sim(scenario="abort_on_astronaut", astronaut_entry_time=2.0,
                       lighting_scale=max(scale, 0.2))
        if scale == 0.0:
            _darken(sim.model)
        sim.configure_depth(noise_seed=7)
        sim.step_for(2.5)  # the astronaut inside the workspace
        _, geom = sim.render_true_depth(camera)
        colours.append(np.where((geom >= 0)[..., None], sim.render_camera(camera), 0))  # not the sky
        frames.append([sim.render_depth(camera) for _ in range(2)])
    assert colours[0].max() == 0 and colours[1].mean() > 40  # darkness is complete
    assert not np.array_equal(colours[1], colours[2])
    for later in frames[1:]:
        for a, b in zip(frames[0], later):
            assert np.array_equal(a, b, equal_nan=True)
    assert not np.array_equal(frames[0][0], frames[0][1], equal_nan=True)  # fresh noise per frame


def test_noise_seed_and_stream(make_sim):
    a, b, c = (make_sim(scenario="safe_stowage") for _ in range(3))
    a.configure_depth(noise_seed=1)
    b.configure_depth(noise_seed=1)
    c.configure_depth(noise_seed=2)
    da, db, dc = a.render_depth(), b.render_depth(), c.render_depth()
    assert np.array_equal(da, db, equal_nan=True)
    assert not np.array_equal(da, dc, equal_nan=True)
    assert DEPTH_STREAM not in (0x11, 0x22, 0x33)  # the lighting's, objects' and slip's streams


def test_intrinsics_follow_fovy_and_the_pixel_centre_convention():
    info = CameraIntrinsics.from_fovy(50.0, 320, 240)
    assert info.fx == info.fy == pytest.approx(120.0 / np.tan(np.radians(25.0)))
    assert (info.cx, info.cy) == (159.5, 119.5)
    assert info.p[:, :3].tolist() == info.k.tolist() and not info.p[:, 3].any()
    with pytest.raises(ValueError):
        CameraIntrinsics.from_fovy(0.0, 320, 240)


def test_camera_info_reprojects_a_geom_centre_to_where_segmentation_sees_it(make_sim):
    """The helmet (with its visor: the silhouette of a sphere) on the astronaut's walk."""
    sim = make_sim(scenario="abort_on_astronaut", astronaut_entry_time=5.0)
    m = sim.model
    helmet, visor = m.geom("astronaut_helmet").id, m.geom("astronaut_visor").id
    errors = []
    for t in (2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.5):
        sim.step_for(t - sim.time)
        for camera in (APPROACH_CAMERA_NAME, None):
            _, geom = sim.render_true_depth(camera)
            ys, xs = np.nonzero(np.isin(geom, [helmet, visor]))
            if len(xs) < 200:
                continue  # not (fully) in this view
            info = sim.camera_info(camera)
            position, rotation = sim.camera_pose(camera)
            uv = info.project((sim.data.geom_xpos[helmet] - position) @ rotation)[0]
            errors.append((xs.mean() - uv[0], ys.mean() - uv[1]))
            # the same point through the scene's own projection (continuous pixel coordinates)
            cont = sim.project_to_camera([sim.data.geom_xpos[helmet]], camera)[0]
            assert np.allclose(uv, cont - 0.5)
    errors = np.array(errors)
    assert len(errors) >= 6
    assert np.abs(errors).max() < 0.75
    assert np.all(np.abs(errors.mean(axis=0)) < 0.35)  # cx = w / 2 would be 0.5 px off


def test_approach_camera_sees_the_astronaut_before_the_workspace(make_sim):
    sim = make_sim(scenario="abort_on_astronaut", astronaut_entry_time=6.0)
    astronaut = _astronaut_geoms(sim)
    seen_outside = []
    while sim.time < sim.astronaut_entry_time - 0.2:
        sim.step_for(0.25)
        x = sim.astronaut_position()[0]
        if x <= WORKSPACE_X[1] + 0.3:
            break
        _, geom = sim.render_true_depth(APPROACH_CAMERA_NAME)
        mask = np.isin(geom, astronaut)
        depth = sim.render_depth(APPROACH_CAMERA_NAME)
        _, ws_geom = sim.render_true_depth()
        seen_outside.append((x, int(np.isfinite(depth[mask]).sum()), int(np.isin(ws_geom, astronaut).sum())))
    assert len(seen_outside) >= 5
    assert min(x for x, _, _ in seen_outside) < 3.1 and max(x for x, _, _ in seen_outside) > 5.0
    for x, approach_px, workspace_px in seen_outside:
        assert approach_px > 1000, x  # valid depth on the astronaut, all the way along the lane
        assert workspace_px == 0, x  # workspace_camera ends at x = 2.5 by design


def test_camera_pose_is_the_optical_frame_now(make_household):
    """Valkyrie's head camera rides on the waist, its neck held at -waist (gaze stabilisation):
    after a waist turn the pose read from MuJoCo is still the optical frame, and still the same."""
    sim = make_household()
    position0, rotation0 = sim.camera_pose()
    sim.set_joint_targets({"waist_yaw_joint": 0.4})
    sim.step_for(1.0)
    assert sim.joint_position_dict()["waist_yaw_joint"] == pytest.approx(0.4, abs=1e-3)
    position1, rotation1 = sim.camera_pose()
    assert np.allclose(rotation1 @ rotation1.T, np.eye(3), atol=1e-9)
    assert np.linalg.det(rotation1) == pytest.approx(1.0)
    cam = sim._camera_id(None)
    xmat = sim.data.cam_xmat[cam].reshape(3, 3)
    # optical x right (MuJoCo's x), y down (its -y), z the viewing direction (its -z)
    assert np.allclose(rotation1, np.stack([xmat[:, 0], -xmat[:, 1], -xmat[:, 2]], axis=1))
    assert np.allclose(position1, position0, atol=1e-3) and np.allclose(rotation1, rotation0, atol=2e-3)
