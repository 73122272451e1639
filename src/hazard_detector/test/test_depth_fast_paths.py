"""The depth core's fast paths give what the direct computations give.

`RobotGeometry.nearest`, `low_percentile` and `within` bound the distances per cell before they
measure them, `_View.supported` looks the background's heights up per cell, and the voxels are
numbered on a grid: each is checked here against the direct computation (every point against
every geom; every background pixel into a dict; ``np.unique``), on random geoms of every
primitive type and on hand-made backgrounds.
"""
import math

import numpy as np
import pytest

from hazard_detector.depth_intrusion import (GEOM_BOX, GEOM_CAPSULE, GEOM_CYLINDER, GEOM_ELLIPSOID,
                                             GEOM_SPHERE, DepthIntrusionConfig, Intrinsics,
                                             RobotGeometry, _geom_distance, _rank_keys, _thin,
                                             _View, _voxel_index)

TYPES = (GEOM_SPHERE, GEOM_CAPSULE, GEOM_ELLIPSOID, GEOM_CYLINDER, GEOM_BOX)


def random_robot(rng: np.random.Generator, n: int) -> RobotGeometry:
    """`n` geoms of random types, sizes, places and orientations in a 1.5 m cube."""
    types = rng.choice(TYPES, n)
    sizes = rng.uniform(0.02, 0.3, (n, 3))
    positions = rng.uniform(-0.75, 0.75, (n, 3)) + [0.0, 0.0, 1.0]
    rotations = np.stack([np.linalg.qr(rng.normal(size=(3, 3)))[0] for _ in range(n)])
    return RobotGeometry(types, sizes, positions, rotations, tuple(f'g{i}' for i in range(n)))


def direct(robot: RobotGeometry, points: np.ndarray) -> np.ndarray:
    """Each point's clamped distance to each geom, one geom at a time: (P, N)."""
    return np.stack([np.maximum(_geom_distance(int(t), s, (points - c) @ r), 0.0)
                     for t, s, c, r in zip(robot.types, robot.sizes, robot.positions,
                                           robot.rotations)], axis=1)


def person_points(rng: np.random.Generator, n: int) -> np.ndarray:
    """`n` points of a person-sized slab beside the robot, some of them reaching into it."""
    body = rng.uniform([0.4, -0.3, 0.0], [0.7, 0.3, 1.8], (n, 3))
    reach = rng.uniform([-0.4, -0.2, 0.9], [0.5, 0.2, 1.2], (n // 10, 3))
    return np.concatenate([body, reach])


@pytest.mark.parametrize('seed', range(6))
@pytest.mark.parametrize('n_points', [1, 7, 300, 4000])
def test_nearest_is_the_direct_minimum(seed, n_points):
    rng = np.random.default_rng(seed)
    robot = random_robot(rng, 30)
    points = person_points(rng, n_points)[:n_points]
    full = direct(robot, points)
    dist, index = robot.nearest(points)
    np.testing.assert_allclose(dist, full.min(axis=1), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(index, full.argmin(axis=1))
    np.testing.assert_allclose(robot.distances(points), full.min(axis=1), rtol=0, atol=1e-12)


@pytest.mark.parametrize('seed', range(6))
@pytest.mark.parametrize('samples', [1, 4])
@pytest.mark.parametrize('q', [0.0, 1.0, 5.0, 50.0])
def test_low_percentile_is_the_percentile_of_every_point(seed, samples, q):
    rng = np.random.default_rng(100 + seed)
    robot = random_robot(rng, 25)
    points = person_points(rng, 1600)  # 1760 points: 440 points of 4 samples
    full = direct(robot, points).reshape(samples, len(points) // samples, -1)  # sample, point, geom
    per_sample = full.min(axis=2)
    nearest = per_sample.min(axis=0)
    i = int(np.argmin(nearest))
    expected_geom = int(full[int(np.argmin(per_sample[:, i])), i].argmin())
    value, geom = robot.low_percentile(points, q, samples)
    assert value == pytest.approx(float(np.percentile(nearest, q)), abs=1e-12)
    assert geom == expected_geom


@pytest.mark.parametrize('seed', range(6))
@pytest.mark.parametrize('margin', [0.0, 0.02, 0.08, 0.3])
def test_within_is_the_direct_minimum_below_the_margin(seed, margin):
    rng = np.random.default_rng(300 + seed)
    robot = random_robot(rng, 20)
    for n_points in (1, 40, 800):
        points = person_points(rng, n_points)[:n_points] + [rng.uniform(0.0, 0.4), 0.0, 0.0]
        assert robot.within(points, margin) == bool(direct(robot, points).min() < margin)


@pytest.mark.parametrize('seed', range(4))
def test_voxel_ranks_and_centroids_are_those_of_numpys_unique(seed):
    """Counted on a grid (small spans) or sorted (large ones), the voxels are numbered as
    ``np.unique`` numbers them, and their centroids are the same."""
    rng = np.random.default_rng(400 + seed)
    for spread, voxel in ((1.0, 0.1), (2.0, 0.02), (50.0, 0.01)):
        points = rng.normal(0.0, spread, (3000, 3))
        cells = np.floor(points / voxel).astype(np.int64)
        cells -= cells.min(axis=0)
        span = cells.max(axis=0) + 1
        key = (cells[:, 0] * span[1] + cells[:, 1]) * span[2] + cells[:, 2]
        _, inverse = np.unique(key, return_inverse=True)
        np.testing.assert_array_equal(_voxel_index(points, voxel), inverse.reshape(-1))
        sums = np.stack([np.bincount(inverse.reshape(-1), weights=points[:, i]) for i in range(3)], axis=1)
        np.testing.assert_array_equal(_thin(points, voxel), sums / np.bincount(inverse.reshape(-1))[:, None])
    keys = rng.integers(0, 50, 200)
    np.testing.assert_array_equal(_rank_keys(keys, 50), np.unique(keys, return_inverse=True)[1])
    np.testing.assert_array_equal(_rank_keys(keys * 10 ** 9, 50 * 10 ** 9),
                                  np.unique(keys, return_inverse=True)[1])


def test_no_geoms_and_unknown_geoms():
    empty = RobotGeometry(np.zeros(0, dtype=int), np.zeros((0, 3)), np.zeros((0, 3)),
                          np.zeros((0, 3, 3)))
    dist, index = empty.nearest(np.zeros((3, 3)))
    assert np.isinf(dist).all() and (index == -1).all()
    assert empty.low_percentile(np.zeros((3, 3)), 1.0) == (math.inf, -1)
    assert not empty.within(np.zeros((3, 3)), 1.0)
    mesh = RobotGeometry(np.array([7]), np.ones((1, 3)), np.zeros((1, 3)), np.eye(3)[None])
    with pytest.raises(ValueError, match='no distance model'):
        mesh.nearest(np.zeros((2, 3)))


#: a camera 2 m above the floor looking straight down (optical x = world x, y = -y, z = -z)
K = Intrinsics(80, 60, 60.0, 60.0, 39.5, 29.5)
DOWN = (np.array([0.0, 0.0, 2.0]), np.diag([1.0, -1.0, -1.0]))


def supported_directly(view: _View, p: np.ndarray) -> bool:
    """`_View.supported` without a robot, its heights kept in a dict per cell."""
    cfg, k = view.config, view.k
    bg = np.where(np.isfinite(view.background), view.background, np.nan)
    v, u = np.nonzero(np.isfinite(bg) & (bg > 0))
    d = bg[v, u]
    world = view.position + np.stack([(u - k.cx) / k.fx * d, (v - k.cy) / k.fy * d, d], axis=1) @ view.rotation.T
    heights = {}
    for (cx, cy), h in zip(np.floor(world[:, :2] / cfg.split_voxel).astype(int).tolist(), world[:, 2].tolist()):
        heights[(cx, cy)] = max(h, heights.get((cx, cy), -math.inf))
    low = p[p[:, 2] <= np.min(p[:, 2]) + 0.03]
    cells = np.floor(low[:, :2] / cfg.split_voxel).astype(int)
    under = np.array([heights.get((a, b), -np.inf) for a, b in cells.tolist()])
    rng = np.linalg.norm(low - view.position, axis=1)
    gap = cfg.support_gap + np.maximum(cfg.foreground_sigmas * cfg.sigma(rng), cfg.foreground_margin)
    for i, point in enumerate(low):  # seen from above: its sides are not seen
        ray = point - view.position
        if math.degrees(math.acos(-ray[2] / np.linalg.norm(ray))) <= cfg.support_overhead_tilt_deg:
            gap[i] = max(gap[i], cfg.support_overhead_gap)
    rests = (under >= cfg.support_min_height) & (under >= low[:, 2] - gap) & (under <= low[:, 2] + 0.02)
    return bool(rests.mean() >= 0.5)


@pytest.mark.parametrize('seed', range(8))
def test_supported_matches_the_per_cell_dict(seed):
    rng = np.random.default_rng(200 + seed)
    cfg = DepthIntrusionConfig()
    # the floor, and a table 0.75 m high under most of the image; some pixels without a return
    background = np.full((K.height, K.width), 2.0)
    background[10:50, 2:78] = 2.0 - 0.75
    background[rng.random(background.shape) < 0.05] = np.inf
    view = _View(background.copy(), K, *DOWN, cfg, background)
    # on the table, on the floor, in the air 20 cm above the table, the top of a 10 cm cup
    # straight below the camera (its side unseen) and off to the side (where its side shows)
    cases = [((0.0, 0.0), 0.75, 0.05), ((0.0, 0.0), 0.0, 0.05), ((0.0, 0.0), 0.95, 0.05),
             ((0.0, 0.0), 0.85, 0.05), ((0.72, 0.0), 0.85, 0.03)]
    cases += [(tuple(rng.uniform([-0.75, -0.4], [0.75, 0.4])),
               float(rng.choice([0.0, 0.75, 0.76, 0.85, 0.9, 0.95])), 0.05) for _ in range(16)]
    answers = []
    for centre, bottom, half in cases:
        p = np.column_stack([np.asarray(centre) + rng.uniform(-half, half, (40, 2)),
                             bottom + rng.uniform(0.0, 0.1, 40)])
        answers.append(view.supported(p, None))
        assert answers[-1] == supported_directly(view, p), (centre, bottom)
    assert answers[:5] == [True, False, False, True, False]


def model_intrinsics(scene, camera: str, width: int = 160, height: int = 120) -> Intrinsics:
    """Intrinsics of `camera` of the scene's model at `width` x `height` (square pixels)."""
    fy = 0.5 * height / math.tan(math.radians(float(scene.model.cam_fovy[scene.model.camera(camera).id])) / 2)
    return Intrinsics(width, height, fy, fy, (width - 1) / 2, (height - 1) / 2)


def test_the_scene_renders_again_only_when_a_joint_moved():
    """A background and the robot geometry reused while the joints stay put are those a fresh
    scene gives at those joints; a move past the tolerance renders again."""
    from pathlib import Path

    from hazard_detector.depth_intrusion import DepthSetup

    setup = DepthSetup.load(Path(__file__).resolve().parents[1] / 'config' / 'depth_lunar_habitat.yaml')
    scene, fresh = setup.scene(), setup.scene()
    try:
        camera = setup.cameras[0]
        k = model_intrinsics(scene, camera)
        joint = next(iter(scene._qpos_of))
        start = float(scene.data.qpos[scene._qpos_of[joint]])
        first = scene.render_depth(camera, k)
        first[:] = -1.0  # the caller's copy: the scene's own stays as rendered
        assert (scene.render_depth(camera, k) >= 0).all()
        previous = None
        for q, rendered_again in ((start + 0.4, True), (start + 0.4 + 0.5 * scene.REUSE_TOLERANCE, False),
                                  (start, True)):
            scene.set_joints([joint], [q])
            fresh.set_joints([joint], [q])
            depth = scene.render_depth(camera, k)
            if rendered_again:
                assert np.array_equal(depth, fresh.render_depth(camera, k))
            else:
                assert np.array_equal(depth, previous)
            assert np.allclose(scene.robot_geometry().positions, fresh.robot_geometry().positions,
                               atol=1e-4)
            previous = depth
        at_start = scene.robot_geometry()
        scene.set_joints([joint], [start + 0.4])
        assert not np.allclose(scene.robot_geometry().positions, at_start.positions, atol=1e-3)
    finally:
        scene.close()
        fresh.close()


def test_the_worker_renders_in_its_own_thread_and_assesses_the_cameras_side_by_side():
    """Every background is rendered by the worker's thread; the frames are assessed on the pool's
    threads; a background that cannot be rendered is reported for its frame, after the frame's
    own problems, and the other camera's result is unchanged."""
    import threading

    from hazard_detector.depth_intrusion import Box, DepthAssessment, DepthIntrusionDetector
    from hazard_detector.depth_worker import DepthFrame, DepthRules, DepthWorker

    rendered_by, assessed_by = set(), set()
    zones = {'workspace': Box((0.0, -1.0, 0.0), (2.0, 1.0, 2.0))}

    class Core(DepthIntrusionDetector):
        def assess(self, depth, encoding, k, position, rotation, stamp, background, robot=None):
            assessed_by.add(threading.current_thread().name)
            if np.isnan(depth).all():
                return DepthAssessment(stamp, 'depth frame 100% invalid', 'degraded', invalid_fraction=1.0)
            if callable(background):
                background = background(position, rotation, k)
            return DepthAssessment(stamp, foreground_pixels=int(np.sum(depth < background)))

    class Scene:
        def set_joints(self, names, positions):
            return 0

        def camera_pose(self, camera):
            return np.zeros(3), np.eye(3)

        def background(self, camera):
            def render(position, rotation, k):
                rendered_by.add(threading.current_thread().name)
                if camera == 'broken':
                    raise ValueError('no such camera in the model')
                return np.full((k.height, k.width), 2.0)
            return render

        def robot_geometry(self):
            return None

    cameras = ('left', 'right', 'broken')
    worker = DepthWorker(Scene, {c: Core(zones) for c in cameras}, DepthRules(), window=1, k_on=1,
                         name='depth_test', parallel=2)
    near = np.ones((K.height, K.width), np.float32)
    try:
        assert worker.wait_ready(10.0) == ''
        for depth in (near, np.full_like(near, np.nan)):
            for c in cameras:
                worker.submit(DepthFrame(c, 1.0, depth if c == 'broken' else near, '32FC1', K))
            assert worker.wait_idle(10.0)
            results = {c: worker.latest(c) for c in cameras}
            assert all(results[c].reason == '' for c in ('left', 'right'))
            if depth is near:
                assert 'no such camera in the model' in results['broken'].reason
            else:
                assert '100% invalid' in results['broken'].reason
    finally:
        worker.close()
    assert rendered_by == {'depth_test'}
    assert assessed_by and 'depth_test' not in assessed_by
