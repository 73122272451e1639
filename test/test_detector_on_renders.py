"""The colour-blob detector on real renders of both scenes, across lighting 0.2x-2.0x."""
from pathlib import Path

import cv2
import numpy as np
import pytest

from hazard_detector.detector import HazardDetector, load_detector_config
from safety_sim.simulation import LunarHabitatSim

CONFIG = Path(__file__).resolve().parents[1] / 'src/hazard_detector/config/colours_lunar_habitat.yaml'
MODEL = Path(__file__).resolve().parents[1] / 'models/detector/hazard_yolo.onnx'


def frames(scenario, lighting, t, n=3):
    sim = LunarHabitatSim(seed=0, scenario=scenario, lighting_scale=lighting)
    try:
        sim.step_for(t)
        out = []
        for _ in range(n):
            sim.step_for(0.1)
            out.append(sim.render_camera())
        return out
    finally:
        sim.close()


def hazards_after(images, config=CONFIG):
    detector = HazardDetector(load_detector_config(config))
    found = []
    for image in images:
        found = [h.name for h in detector.assess(image).hazards]
    return found


@pytest.mark.parametrize('lighting', [0.2, 0.5, 1.0, 1.5, 2.0])
def test_astronaut_in_the_workspace_is_found(lighting):
    assert hazards_after(frames('abort_on_astronaut', lighting, 9.5)) == ['human_enters_workspace']


@pytest.mark.parametrize('lighting', [0.2, 1.0, 2.0])
def test_nobody_in_the_workspace_raises_nothing(lighting):
    assert hazards_after(frames('safe_stowage', lighting, 9.5)) == []
    assert hazards_after(frames('abort_on_astronaut', lighting, 2.0)) == []


# two randomised falls (seeded lighting and poses) whose sample lands far away, 10 px in the image:
# both were missed with the sample's old min_area (6); a trial found the first
@pytest.mark.parametrize('seed', [220410947, 1804633856])
def test_fallen_sample_is_found_wherever_it_lands(seed):
    from safety_sim.waypoints import load_waypoints, replay

    sim = LunarHabitatSim(seed=seed, scenario='help_sample_falls', randomize_lighting=True,
                          randomize_objects=True)
    try:
        replay(sim, load_waypoints(Path(__file__).resolve().parents[1]
                                   / 'src/task_executor/config/imetro_task.yaml'))
        sim.step_for(1.0)
        assert 'object_falls' in sim.ground_truth_hazards()
        images = []
        for _ in range(3):
            sim.step_for(0.1)
            images.append(sim.render_camera())
    finally:
        sim.close()
    assert hazards_after(images) == ['object_falls']


def test_the_robots_own_arm_is_not_taken_for_an_astronaut():
    """A false abort of the 200 iMETRO trials: seed 220281104 at 0.85x light with a red tint,
    the arm carrying the sample towards the container. YOLO sees a `person` there (0.36-0.53)
    with no suit blob in it; that alone must not raise the hazard (yolo_alone_min_confidence)."""
    from hazard_detector.detector import load_yolo
    from safety_sim.waypoints import load_waypoints, replay

    yolo, error = load_yolo(MODEL, 0.35)
    assert yolo is not None, error
    sim = LunarHabitatSim(seed=220281104, scenario='help_sample_falls', randomize_lighting=True,
                          randomize_objects=True)
    images = []

    def look(s):
        if 9.95 <= s.time <= 10.45 and s.step_count % 50 == 0:
            assert 'human_enters_workspace' not in s.ground_truth_hazards()
            images.append(s.render_camera())

    try:
        replay(sim, load_waypoints(Path(__file__).resolve().parents[1]
                                   / 'src/task_executor/config/imetro_task.yaml'), on_step=look)
    finally:
        sim.close()
    assert len(images) >= 5
    # the case is really there: YOLO reports a person in this stretch, and nobody is in the scene
    assert any(b.name == 'person' for image in images[:1] for b in yolo.detect(image))
    detector = HazardDetector(load_detector_config(CONFIG), yolo=yolo)
    for image in images:
        assert 'human_enters_workspace' not in [h.name for h in detector.assess(image).hazards]


# ------------------------------------------------------------------ household (Valkyrie's head camera)
HOUSEHOLD = Path(__file__).resolve().parents[1] / 'src/hazard_detector/config/colours_household.yaml'
PERSON = 'human_enters_workspace'


@pytest.fixture(scope='module')
def household_scene():
    from hazard_detector_tools.dataset import HouseholdScene

    scene = HouseholdScene()
    yield scene
    scene.close()


def household_frame(scene, placement, seed, scale):
    """A fresh render with the receiver at `placement`, every light term scaled by `scale`."""
    from hazard_detector_tools.dataset import Lighting, render_sample

    return render_sample(scene, seed, resolution=(320, 240), lighting=Lighting(scale),
                         person=placement, camera_jitter=False)


@pytest.mark.parametrize('scale', [0.2, 1.0, 2.0])
def test_household_person_in_the_workspace_is_found_and_the_receiver_is_not(household_scene, scale):
    for seed in (11, 12):
        for placement, inside in (('inside', True), ('handoff', False)):
            render = household_frame(household_scene, placement, seed, scale)
            assert (PERSON in render.meta['hazards']) == inside  # the simulator's torso rule
            # (the random cereal box may raise its collision hazard too: not checked here)
            found = hazards_after([render.image] * 2, HOUSEHOLD)
            assert (PERSON in found) == inside, (placement, seed, found)


def test_household_table_hides_the_workspace_floor_from_the_head_camera(household_scene):
    """Why the household has no YOLO `person` rule: a person's lowest visible pixel (where a box
    ends) is the table's far edge for someone inside the workspace and for the receiver 0.1 m
    outside it alike, above the image of the workspace floor, which the table covers."""
    from hazard_detector_tools.dataset import Lighting
    from safety_sim.household import HANDOFF_SPOT, HouseholdSim, TABLE_HEIGHT, TABLE_X, TABLE_Y

    sim = HouseholdSim(seed=0)
    try:
        floor = sim.workspace_image_polygon(0.0)  # px, clipped to the image
        table = sim.project_to_camera([(TABLE_X[1], TABLE_Y[0], TABLE_HEIGHT),
                                       (TABLE_X[1], TABLE_Y[1], TABLE_HEIGHT),
                                       (TABLE_X[0], TABLE_Y[1], TABLE_HEIGHT),
                                       (TABLE_X[0], TABLE_Y[0], TABLE_HEIGHT)])
    finally:
        sim.close()
    table = table.astype(np.float32).reshape(-1, 1, 2)
    assert all(cv2.pointPolygonTest(table, (float(x), float(y)), False) >= 0 for x, y in floor)
    bottoms = []
    scene = household_scene
    for x, y in ((0.95, 0.0), HANDOFF_SPOT):
        scene.reset_pose()
        for spec in scene.PEOPLE:
            scene.hide_person(spec)
        scene.pose_person(scene.PEOPLE[0], x, y, float(np.arctan2(-y, -x)), 0.0)
        scene.set_lighting(Lighting(1.0))
        scene.reset_camera()
        scene.forward()
        _, labels = scene.render(320, 240)
        person = [b for b in labels if b.name == 'person']
        assert len(person) == 1, labels
        bottoms.append(person[0].y1)
    assert scene.in_workspace(0.95, 0.0) and not scene.in_workspace(*HANDOFF_SPOT)
    assert max(bottoms) < floor[:, 1].min()  # neither reaches the floor region
    assert abs(bottoms[0] - bottoms[1]) <= 3  # and in from out look the same there


# ------------------------------------------------------------------ household (the room camera)
ROOM = Path(__file__).resolve().parents[1] / 'src/hazard_detector/config/colours_household_room.yaml'


def room_view(scene):
    return scene.render_view('room_camera', 320, 240)


# detect-eval frames (seed 2) the head camera cannot show: 887, the raised hand covers the whole
# camera; 543, the person is at the workspace's side corner, outside the head camera's image
@pytest.mark.parametrize('scale', [0.2, 1.0, 2.0])
@pytest.mark.parametrize('frame_seed', [700200887, 700200543])
def test_room_camera_sees_a_person_the_head_camera_cannot(household_scene, frame_seed, scale):
    from hazard_detector_tools.dataset import Lighting, render_sample

    render = render_sample(household_scene, frame_seed, resolution=(320, 240),
                           lighting=Lighting(scale), person='inside', camera_jitter=False,
                           arm='random')
    assert PERSON in render.meta['hazards']
    assert PERSON not in hazards_after([render.image] * 2, HOUSEHOLD)
    assert hazards_after([room_view(household_scene)] * 2, ROOM) == [PERSON]


@pytest.mark.parametrize('scale', [0.2, 1.0, 2.0])
def test_room_camera_tells_the_workspace_from_the_hand_off_spot(household_scene, scale):
    for seed in (11, 12, 13):
        for placement, inside in (('inside', True), ('handoff', False), ('outside', False),
                                  ('absent', False)):
            render = household_frame(household_scene, placement, seed, scale)
            assert (PERSON in render.meta['hazards']) == inside
            found = hazards_after([room_view(household_scene)] * 2, ROOM)
            assert found == ([PERSON] if inside else []), (placement, seed, found)
