"""The depth worker and how depth joins a colour assessment (ROS-free)."""
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hazard_detector.depth_intrusion import DepthSetup, Intrinsics, PersonEvidence
from hazard_detector.depth_worker import (DepthFrame, DepthResult, DepthRules, DepthWorker,
                                          choose_gl_backend, depth_problem, describe_person,
                                          cluster_box, join_depth, project_box)
from hazard_detector.detector import (STATUS_DEGRADED, STATUS_ERROR, STATUS_OK, Assessment,
                                      DetectedHazard)
from hazard_detector.views import SecondView, view_evidence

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


# a camera at the origin looking along world +x: optical x = -y (right), y = -z (down), z = x
LOOK_ALONG_X = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
K = Intrinsics(320, 240, 200.0, 200.0, 160.0, 120.0)


def test_a_world_box_projects_to_the_pixels_a_pinhole_camera_sees_it_at():
    # a 0.2 m cube 2 m ahead, centred 0.2 m to the left and 0.1 m up: centre at pixel (140, 110)
    box = project_box((1.9, 0.1, 0.0), (2.1, 0.3, 0.2), np.zeros(3), LOOK_ALONG_X, K)
    assert box == pytest.approx((160 - 200 * 0.3 / 1.9, 120 - 200 * 0.2 / 1.9,
                                 160 - 200 * 0.1 / 2.1, 120 - 200 * 0.0 / 2.1))
    assert project_box((-2.1, -0.1, -0.1), (-1.9, 0.1, 0.1), np.zeros(3), LOOK_ALONG_X, K) is None
    # partly outside the image: clipped to it
    wide = project_box((1.0, -5.0, -0.1), (1.2, 5.0, 0.1), np.zeros(3), LOOK_ALONG_X, K)
    assert wide[0] == 0.0 and wide[2] == 320.0


def test_a_person_cluster_box_covers_the_person_seen_and_its_margin():
    # 3 m ahead, 0.5 m wide, points from 0.2 m to 1.8 m high
    seen = PersonEvidence(1, 'workspace', (3.0, 0.0, 1.0), (0.3, 0.5, 1.6), 1.8, 0.5, 900,
                          (0.0, 0.0, 0.0), 0.5, 'lift', 0.4)
    camera = np.array([0.0, 0.0, 1.0])
    box = cluster_box(seen.position, seen.size, seen.top, camera, LOOK_ALONG_X, K, margin=0.0)
    # the extent on either side of the centroid: y -0.5..0.5, z 0.2..1.8, nearest x 2.7
    assert box == pytest.approx((160 - 200 * 0.5 / 2.7, 120 - 200 * 0.8 / 2.7,
                                 160 + 200 * 0.5 / 2.7, 120 + 200 * 0.8 / 2.7))
    wider = cluster_box(seen.position, seen.size, seen.top, camera, LOOK_ALONG_X, K, margin=0.15)
    assert wider[0] < box[0] and wider[3] > box[3]


def colour_person(region, source='colour_blob', confidence=0.9):
    return replace(table(HAZARD), source=source, confidence=confidence, region=region)


def seen_at(camera, *boxes, stamp=10.0, zone='workspace', confirmed=None):
    """A healthy depth result of `camera` with a confirming cluster at each pixel box."""
    return DepthResult(camera, stamp, '', confirmed or {}, tuple(person(zone) for _ in boxes),
                       confirm_boxes=tuple(boxes), image_size=(320, 240))


def test_a_colour_person_counts_only_where_depth_sees_a_person_cluster():
    on_person = colour_person((100, 50, 40, 80))
    elsewhere = colour_person((250, 150, 20, 20))
    depth = {'cam': seen_at('cam', (90.0, 40.0, 150.0, 200.0))}
    kept = join_depth(10.0, Assessment(STATUS_OK, hazards=[on_person]), depth, 0.5, table)
    assert kept.status == STATUS_OK and kept.hazards == [on_person]
    gone = join_depth(10.0, Assessment(STATUS_OK, hazards=[elsewhere]), depth, 0.5, table)
    assert gone.status == STATUS_OK and gone.hazards == []
    nobody = {'cam': DepthResult('cam', 10.0, image_size=(320, 240))}
    assert join_depth(10.0, Assessment(STATUS_OK, hazards=[on_person]), nobody, 0.5,
                      table).hazards == []
    # the share of the region inside the cluster's box decides
    half = colour_person((130, 50, 40, 80))  # x 130..170 against the box's 90..150
    assert join_depth(10.0, Assessment(STATUS_OK, hazards=[half]), depth, 0.5, table,
                      min_overlap=0.5).hazards == [half]
    assert join_depth(10.0, Assessment(STATUS_OK, hazards=[half]), depth, 0.5, table,
                      min_overlap=0.6).hazards == []
    with pytest.raises(ValueError, match='min_overlap'):
        join_depth(10.0, Assessment(STATUS_OK), depth, 0.5, table, min_overlap=0.0)


def test_other_hazards_and_confirm_off_keep_the_colour_path_as_it_is():
    box = replace(table('robot_manipulation_object_collision'), source='colour_blob',
                  confidence=0.7, region=(250, 150, 20, 20))
    elsewhere = colour_person((250, 150, 20, 20))
    depth = {'cam': seen_at('cam')}
    joined = join_depth(10.0, Assessment(STATUS_OK, hazards=[box, elsewhere]), depth, 0.5, table)
    assert joined.hazards == [box]
    off = join_depth(10.0, Assessment(STATUS_OK, hazards=[box, elsewhere]), depth, 0.5, table,
                     confirm=False)
    assert off.hazards == [elsewhere, box]


def test_without_usable_depth_the_colour_person_counts_as_before():
    elsewhere = colour_person((250, 150, 20, 20))
    main = Assessment(STATUS_OK, hazards=[elsewhere])
    for broken in (None, DepthResult('cam', 10.0, 'depth frame 100% invalid'),
                   DepthResult('cam', 8.0)):
        joined = join_depth(10.0, main, {'cam': broken}, 0.5, table)
        assert joined.status == STATUS_ERROR and joined.hazards == [elsewhere]
    # a view without a depth camera of its own: the main camera is not among the results
    other = join_depth(10.0, main, {'approach_camera': seen_at('approach_camera')}, 0.5, table,
                       main_camera='workspace_camera')
    assert other.status == STATUS_OK and other.hazards == [elsewhere]


def test_a_person_depth_confirms_itself_keeps_the_colour_entry_wherever_colour_saw_it():
    elsewhere = colour_person((250, 150, 20, 20), source='fused')
    depth = {'cam': seen_at('cam', (0.0, 0.0, 50.0, 50.0), zone='workspace',
                            confirmed={HAZARD: 1.0})}
    joined = join_depth(10.0, Assessment(STATUS_OK, hazards=[elsewhere]), depth, 0.5, table)
    assert [(h.source, h.region) for h in joined.hazards] == [
        ('fused+depth@cam', (250, 150, 20, 20))]


def test_each_view_is_confirmed_by_its_own_depth_camera():
    """Head camera: an orange cup (no person there); room camera: the person's shirt."""
    view = SecondView('room_camera', max_age=0.3)
    view.update(10.0, Assessment(STATUS_OK, hazards=[colour_person((140, 160, 30, 30),
                                                                 confidence=0.6)]))
    joined_views = view.join(10.0, Assessment(STATUS_OK, hazards=[
        colour_person((20, 200, 15, 15), source='fused', confidence=0.95)]))
    assert [(e.view, e.region) for e in view_evidence(joined_views.hazards[0])] == [
        ('', (20, 200, 15, 15)), ('room_camera', (140, 160, 30, 30))]
    depth = {'head_camera': seen_at('head_camera', (100.0, 20.0, 200.0, 140.0)),
             'room_camera': seen_at('room_camera', (120.0, 140.0, 190.0, 220.0))}
    joined = join_depth(10.0, joined_views, depth, 0.5, table)
    h, = joined.hazards
    assert (h.source, h.confidence, h.region) == ('colour_blob@room_camera', 0.6,
                                                  (140, 160, 30, 30))
    assert [e.view for e in view_evidence(h)] == ['room_camera']
    # the room camera's depth sees nobody there either: nothing is left
    depth['room_camera'] = seen_at('room_camera', (0.0, 0.0, 30.0, 30.0))
    assert join_depth(10.0, joined_views, depth, 0.5, table).hazards == []
    # the head camera's person where the cup was: the head camera's evidence alone stays
    depth['head_camera'] = seen_at('head_camera', (10.0, 190.0, 40.0, 220.0))
    h, = join_depth(10.0, joined_views, depth, 0.5, table).hazards
    assert (h.source, h.region, [e.view for e in view_evidence(h)]) == (
        'fused', (20, 200, 15, 15), [''])
    # both confirmed: the joined hazard as the views gave it
    depth['room_camera'] = seen_at('room_camera', (120.0, 140.0, 190.0, 220.0))
    assert join_depth(10.0, joined_views, depth, 0.5, table).hazards == joined_views.hazards


def test_depth_boxes_are_scaled_to_a_colour_image_of_another_size():
    depth = {'cam': DepthResult('cam', 10.0, '', {}, (person('approach'),),
                                confirm_boxes=((45.0, 20.0, 75.0, 100.0),), image_size=(160, 120))}
    on_person = colour_person((100, 50, 40, 80))  # in 320 x 240 pixels
    assert join_depth(10.0, Assessment(STATUS_OK, hazards=[on_person]), depth, 0.5, table,
                      image_sizes={'cam': (320, 240)}).hazards == [on_person]
    assert join_depth(10.0, Assessment(STATUS_OK, hazards=[on_person]), depth, 0.5,
                      table).hazards == []


def test_person_clusters_in_the_zone_and_person_sized_parts_confirm_colour():
    from hazard_detector.depth_intrusion import (Box, DepthAssessment, ObjectEvidence,
                                                 PersonShape)
    from hazard_detector.depth_worker import confirming_clusters, person_sized_part

    shape = PersonShape()
    torso = ObjectEvidence((0.83, -0.09, 1.26), (0.59, 0.25, 0.77), 0.065, 700, 0.2)
    cup = ObjectEvidence((0.40, 0.30, 0.99), (0.09, 0.08, 0.05), 0.006, 40, 0.3)
    floor_box = ObjectEvidence((1.60, 0.50, 0.15), (0.22, 0.22, 0.30), 0.05, 300, 1.0)
    assert person_sized_part(torso, shape)
    assert not person_sized_part(cup, shape) and not person_sized_part(floor_box, shape)
    zone = Box((-0.6, -1.1, 0.0), (1.1, 1.1, 2.5))
    frame = DepthAssessment(1.0, objects=(torso, cup, floor_box))
    assert confirming_clusters(frame, zone, shape) == [(torso.position, torso.size,
                                                        pytest.approx(1.645))]
    beyond = replace(torso, position=(1.4, -0.09, 1.26))
    assert confirming_clusters(DepthAssessment(1.0, objects=(beyond,)), zone, shape) == []
    assert confirming_clusters(frame, None, shape) == []


def test_the_worker_projects_only_the_clusters_that_confirm(tmp_path):
    """A person in the zone and a person-sized part give boxes; a person beyond it does not."""
    from hazard_detector.depth_intrusion import (Box, DepthAssessment, DepthIntrusionDetector,
                                                 ObjectEvidence)

    inside = person('workspace')
    beyond = replace(person('approach'), position=(4.0, 0.5, 1.0))
    part = ObjectEvidence((2.0, -0.5, 1.2), (0.3, 0.2, 0.6), 0.05, 500, 0.3)

    class Core(DepthIntrusionDetector):
        def assess(self, *args):
            return DepthAssessment(args[5], persons=(inside, beyond), objects=(part,))

    class Scene:
        def set_joints(self, names, positions):
            return 0

        def camera_pose(self, camera):
            return np.zeros(3), LOOK_ALONG_X

        def background(self, camera):
            return None

        def robot_geometry(self):
            return None

    zones = {'workspace': Box((-0.5, -1.0, 0.0), (2.5, 1.8, 2.5)),
             'approach': Box((2.5, -1.0, 0.0), (6.0, 3.2, 2.5))}
    worker = DepthWorker(Scene, {'cam': Core(zones)}, DepthRules(), window=1, k_on=1)
    try:
        assert worker.wait_ready(10.0) == ''
        worker.submit(DepthFrame('cam', 1.0, np.ones((240, 320), np.float32), '32FC1', K))
        assert worker.wait_idle(10.0)
        result = worker.latest('cam')
    finally:
        worker.close()
    assert result.reason == '' and result.image_size == (320, 240) and not result.overhead
    expected = [cluster_box(c.position, c.size, top, np.zeros(3), LOOK_ALONG_X, K)
                for c, top in ((inside, inside.top), (part, 1.5))]
    assert result.confirm_boxes == pytest.approx(expected)
    assert result.confirm_at == pytest.approx([inside.position[:2], part.position[:2]])


def test_an_overhead_camera_places_a_person_who_reaches_in():
    """The hand-off receiver: the head camera sees their front and their reaching arm inside the
    workspace, the room camera above sees their head and shoulders outside it."""
    from hazard_detector.depth_worker import looks_down

    down = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    assert looks_down(down) and not looks_down(LOOK_ALONG_X)
    reaching = replace(person('workspace'), position=(1.05, -0.3, 1.1))
    head = DepthResult('head_camera', 10.0, '', {HAZARD: 1.0}, (reaching,))
    above_outside = replace(person('approach'), position=(1.21, -0.32, 1.5))
    room = DepthResult('room_camera', 10.0, '', {}, (above_outside,), overhead=True)
    joined = join_depth(10.0, Assessment(STATUS_OK), {'head_camera': head, 'room_camera': room},
                        0.5, table)
    assert joined.status == STATUS_OK and joined.hazards == []
    # the room camera places them inside: the head camera's person raises the hazard
    room_inside = replace(room, persons=(replace(above_outside, zone='workspace'),))
    joined = join_depth(10.0, Assessment(STATUS_OK),
                        {'head_camera': head, 'room_camera': room_inside}, 0.5, table)
    assert [h.source for h in joined.hazards] == ['depth@head_camera']
    # the room camera does not see them, or sees someone else far away: the head camera decides
    for persons in ((), (replace(above_outside, position=(2.5, 1.0, 1.5)),)):
        joined = join_depth(10.0, Assessment(STATUS_OK),
                            {'head_camera': head, 'room_camera': replace(room, persons=persons)},
                            0.5, table)
        assert [h.source for h in joined.hazards] == ['depth@head_camera']
    # nor does the head camera's cluster of them confirm what its colour path takes for a person
    shirt = colour_person((150, 60, 30, 40), source='fused')
    head = replace(head, confirm_boxes=((100.0, 0.0, 240.0, 200.0),), confirm_at=((1.05, -0.3),))
    joined = join_depth(10.0, Assessment(STATUS_OK, hazards=[shirt]),
                        {'head_camera': head, 'room_camera': room}, 0.5, table)
    assert joined.hazards == []
    joined = join_depth(10.0, Assessment(STATUS_OK, hazards=[shirt]),
                        {'head_camera': head, 'room_camera': room_inside}, 0.5, table)
    assert [h.source for h in joined.hazards] == ['fused+depth@head_camera']
    # an unusable room camera decides nothing (and makes the assessment ERROR)
    joined = join_depth(10.0, Assessment(STATUS_OK),
                        {'head_camera': head, 'room_camera': replace(room, reason='blinded')},
                        0.5, table)
    assert joined.status == STATUS_ERROR
    assert [h.source for h in joined.hazards] == ['depth@head_camera']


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
    # where the astronaut shows in the image: their torso's pixel lies in a person cluster's box
    torso = sim.data.xpos[sim.model.body('astronaut').id] + np.array([0.0, 0.0, 1.2])
    (u, v), = sim.project_to_camera([torso], camera)
    assert second.image_size == (160, 120)
    assert any(b[0] <= u <= b[2] and b[1] <= v <= b[3] for b in second.confirm_boxes)
    assert not second.overhead  # the workspace camera looks across the habitat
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


def test_frames_an_overhead_camera_overrules_do_not_hold_the_hazard_on():
    """The receiver reaches in for two head-camera frames, then stands back: with the room
    camera above placing them outside throughout, the head camera's filter never turns on, so its
    hold (k_off 0) cannot raise the hazard in the frames after, where no person is in the zone
    for the join's overhead rule to overrule."""
    from hazard_detector.depth_intrusion import Box, DepthAssessment, DepthIntrusionDetector

    down = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    reaching = replace(person('workspace'), position=(1.05, -0.3, 1.1))
    standing = replace(person('approach'), position=(1.15, -0.3, 1.1))
    above = replace(person('approach'), position=(1.21, -0.32, 1.5))
    head_seen = {1.0: reaching, 1.1: reaching, 1.2: standing, 1.3: standing, 1.4: standing}

    def run(room_sees):
        class Core(DepthIntrusionDetector):
            def __init__(self, zones, seen):
                super().__init__(zones)
                self.seen = seen

            def assess(self, *args):
                stamp = args[5]
                return DepthAssessment(stamp, persons=tuple(p for p in (self.seen(stamp),) if p))

        class Scene:
            def set_joints(self, names, positions):
                return 0

            def camera_pose(self, camera):
                return np.zeros(3), (down if camera == 'room_camera' else LOOK_ALONG_X)

            def background(self, camera):
                return None

            def robot_geometry(self):
                return None

        zones = {'workspace': Box((-0.6, -1.1, 0.0), (1.1, 1.1, 2.5)),
                 'approach': Box((-0.6, -3.0, 0.0), (3.0, 3.0, 2.5))}
        worker = DepthWorker(Scene, {'head_camera': Core(zones, head_seen.get),
                                     'room_camera': Core(zones, lambda _: room_sees)},
                             DepthRules(), window=3, k_on=2, k_off=0, overhead_max_age=0.5)
        confirmed = []
        try:
            assert worker.wait_ready(10.0) == ''
            for stamp in sorted(head_seen):
                for camera in ('room_camera', 'head_camera'):
                    worker.submit(DepthFrame(camera, stamp, np.ones((240, 320), np.float32),
                                             '32FC1', K))
                    assert worker.wait_idle(10.0)
                assert worker.latest('room_camera').overhead
                confirmed.append(HAZARD in worker.latest('head_camera').confirmed)
        finally:
            worker.close()
        return confirmed

    assert run(above) == [False] * 5
    # nobody seen from above: the head camera decides, and its filter holds the person on
    assert run(None) == [False, True, True, True, False]
