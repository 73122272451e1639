"""The depth worker and how depth joins a colour assessment (ROS-free)."""
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hazard_detector.depth_intrusion import DepthSetup, Intrinsics, PersonEvidence
from hazard_detector.depth_worker import (DepthFrame, DepthResult, DepthRules, DepthWorker,
                                          choose_gl_backend, depth_problem, describe_person,
                                          join_depth)
from hazard_detector.detector import (STATUS_DEGRADED, STATUS_ERROR, STATUS_OK, Assessment,
                                      DetectedHazard)

CONFIG = Path(__file__).resolve().parents[1] / 'config'
HAZARD = 'human_enters_workspace'


def table(name):
    return DetectedHazard(name, 'depth', 0.0, 1, 5, 0.2, ('harm_human',), (0, 0, 0, 0))


def person(zone='workspace', distance=0.4):
    return PersonEvidence(3, zone, (2.0, 0.5, 1.0), (0.5, 0.4, 1.7), 1.8, 0.5, 900,
                          (-1.0, 0.0, 0.0), distance, 'wrist', distance - 0.1)


def test_depth_confirmed_person_joins_the_colour_assessment():
    results = {'workspace_camera': DepthResult('workspace_camera', 10.0, '', {HAZARD: 1.0},
                                               (person(),)),
               'approach_camera': DepthResult('approach_camera', 10.0)}
    joined = join_depth(10.05, Assessment(STATUS_OK), results, 0.5, table)
    assert joined.status == STATUS_OK and joined.message == ''
    assert [(h.name, h.source, h.confidence) for h in joined.hazards] == [
        (HAZARD, 'depth@workspace_camera', 1.0)]
    assert joined.hazards[0].likelihood == 1 and joined.hazards[0].consequence == 5


def test_a_hazard_colour_and_depth_both_see_keeps_the_colour_entry_and_names_depth():
    colour = replace(table(HAZARD), source='fused', confidence=0.8, region=(1, 2, 3, 4))
    results = {'workspace_camera': DepthResult('workspace_camera', 10.0, '', {HAZARD: 1.0})}
    joined = join_depth(10.0, Assessment(STATUS_OK, hazards=[colour]), results, 0.5, table)
    assert len(joined.hazards) == 1
    h = joined.hazards[0]
    assert h.source == 'fused+depth@workspace_camera' and h.confidence == 1.0
    assert h.region == (1, 2, 3, 4)


@pytest.mark.parametrize('result, stamp, words', [
    (None, 10.0, 'no depth stream from cam'),
    (DepthResult('cam', 10.0, 'depth frame 100% invalid'), 10.0, 'depth of cam unusable '
                                                                  '(depth frame 100% invalid)'),
    (DepthResult('cam', 9.0), 10.0, '1.000 s older than the colour frame (at most 0.5 s)'),
    (DepthResult('cam', 11.0), 10.0, '1.000 s newer than the colour frame'),
])
def test_a_depth_camera_that_cannot_join_makes_the_assessment_error(result, stamp, words):
    assert words in depth_problem('cam', result, stamp, 0.5)
    colour = replace(table(HAZARD), source='colour_blob', confidence=0.9)
    joined = join_depth(stamp, Assessment(STATUS_DEGRADED, 'YOLO stale', [colour]),
                        {'cam': result}, 0.5, table)
    assert joined.status == STATUS_ERROR
    assert joined.message.startswith('YOLO stale; ') and words in joined.message
    assert joined.hazards == [colour]  # what colour saw is still said
    # an assessment already in ERROR keeps its own reason first
    broken = join_depth(stamp, Assessment(STATUS_ERROR, 'image is dark'), {'cam': result}, 0.5,
                        table)
    assert broken.status == STATUS_ERROR and broken.message.startswith('image is dark; ')


def test_a_person_one_camera_confirms_is_named_while_another_camera_is_late():
    results = {'workspace_camera': DepthResult('workspace_camera', 10.0, '', {HAZARD: 1.0}),
               'approach_camera': DepthResult('approach_camera', 8.0)}
    joined = join_depth(10.0, Assessment(STATUS_OK), results, 0.5, table)
    assert joined.status == STATUS_ERROR and 'depth of approach_camera is 2.000 s older' \
        in joined.message
    assert [(h.name, h.source) for h in joined.hazards] == [(HAZARD, 'depth@workspace_camera')]


def test_people_outside_the_person_zone_raise_nothing_and_are_described():
    from hazard_detector.depth_intrusion import DepthAssessment

    rules = DepthRules()
    assert rules.evidence(DepthAssessment(1.0, persons=(person('approach', 2.5),))) == {}
    assert rules.evidence(DepthAssessment(1.0, persons=(person(),))) == {HAZARD: 1.0}
    line = describe_person('approach_camera', person('approach', 2.5))
    assert line == ('approach_camera: person (track 3) in the approach zone, 2.50 m from the '
                    'robot (2.40 m if its near side is hidden)')
    far = replace(person('approach'), min_distance_to_robot=math.inf)
    assert 'distance to the robot unknown' in describe_person('c', far)


def test_objects_are_collision_evidence_only_when_a_hazard_is_named():
    from hazard_detector.depth_intrusion import DepthAssessment, ObjectEvidence

    box = ObjectEvidence((1.0, 0.0, 1.0), (0.2, 0.2, 0.2), 0.05, 60, 0.3)
    frame = DepthAssessment(1.0, objects=(box,))
    assert DepthRules().evidence(frame) == {}
    collision = DepthRules(object_hazard='robot_manipulation_object_collision')
    assert collision.evidence(frame) == {'robot_manipulation_object_collision': 1.0}


def test_gl_backend_is_egl_headless_and_never_overrides():
    env = {}
    assert choose_gl_backend(env) == 'egl' and env['MUJOCO_GL'] == 'egl'
    assert choose_gl_backend({'MUJOCO_GL': 'osmesa'}) == 'osmesa'
    assert choose_gl_backend({'DISPLAY': ':0'}) == 'glfw'


sim_lunar = pytest.importorskip('safety_sim.simulation')


@pytest.fixture
def white_astronaut_rig():
    sim = sim_lunar.LunarHabitatSim(scenario='abort_on_astronaut', astronaut_entry_time=1.0,
                                    camera_width=160, camera_height=120)
    for material in ('suit', 'helmet'):
        sim.model.mat_rgba[sim.model.material(material).id] = (0.95, 0.95, 0.95, 1.0)
    setup = replace(DepthSetup.load(CONFIG / 'depth_lunar_habitat.yaml'),
                    self_model=str(sim_lunar.SCENE_PATH))
    worker = DepthWorker(setup.scene, setup.detectors(), DepthRules(), window=3, k_on=2, k_off=0)
    assert worker.wait_ready(30.0) == ''
    yield sim, worker
    worker.close()
    sim.close()


def _step(sim, worker, camera, depth=None):
    names, q = sim.joint_positions()
    worker.set_joints(names, q)
    info = sim.camera_info(camera)
    k = Intrinsics.from_k(info.k.ravel(), info.width, info.height)
    worker.submit(DepthFrame(camera, sim.time, sim.render_depth(camera) if depth is None
                             else depth, '32FC1', k))
    assert worker.wait_idle(30.0)
    return worker.latest(camera)


def test_a_white_suited_astronaut_is_confirmed_after_k_on_depth_frames(white_astronaut_rig):
    sim, worker = white_astronaut_rig
    camera = sim.camera_name
    while not sim.astronaut_in_workspace:
        sim.step_for(0.1)
    sim.step_for(0.3)  # well inside
    first = _step(sim, worker, camera)
    assert first.reason == '' and any(p.zone == 'workspace' for p in first.persons)
    assert first.confirmed == {}  # one frame is not enough (k_on = 2)
    sim.step_for(0.1)
    second = _step(sim, worker, camera)
    assert second.confirmed == {HAZARD: 1.0}
    # an unusable frame resets the confirmation: the next good one alone confirms nothing
    blind = _step(sim, worker, camera, np.full((120, 160), np.nan, np.float32))
    assert '100% invalid' in blind.reason and blind.confirmed == {}
    sim.step_for(0.1)
    assert _step(sim, worker, camera).confirmed == {}


def test_the_node_module_and_the_depth_scene_do_not_import_the_simulator():
    """On the robot there is no simulator: the node chooses EGL itself and loads the MJCF."""
    import os
    import subprocess
    import sys

    code = ('import os, sys\n'
            'import hazard_detector.hazard_detector_node\n'
            'from hazard_detector.depth_intrusion import DepthSetup\n'
            f'DepthSetup.load({str(CONFIG / "depth_lunar_habitat.yaml")!r}).scene()\n'
            'print(os.environ.get("MUJOCO_GL"), any(m.split(".")[0] == "safety_sim" '
            'for m in sys.modules))\n')
    env = {k: v for k, v in os.environ.items() if k not in ('MUJOCO_GL', 'DISPLAY',
                                                           'WAYLAND_DISPLAY')}
    env['PYTHONPATH'] = os.pathsep.join(p for p in sys.path if p)
    run = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=120, env=env)
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.split()[-2:] == ['egl', 'False']
