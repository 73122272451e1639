"""head_camera: the orange shirt shows up once a person is in the workspace (not before), the HSV
range isolates the shirts at 0.2x-2.0x light, and the region polygon tells in from out."""
import numpy as np
import pytest
from sim_testing import SIM_DIR, blob_bottom_centre, geom_truth, hsv_mask, inside, shirt_geoms

from safety_sim.household import (CAMERA_NAME, PERSON_SHIRT_HSV_HIGH, PERSON_SHIRT_HSV_LOW,
                                  HouseholdSim)
from safety_sim.waypoints import load_waypoints, replay

WAYPOINTS = SIM_DIR.parent / "src" / "task_executor" / "config" / "valkyrie_task.yaml"


def shirt_mask(img):
    return hsv_mask(img, PERSON_SHIRT_HSV_LOW, PERSON_SHIRT_HSV_HIGH)


def test_image_is_rgb_and_shows_the_table(make_household):
    sim = make_household(scenario="safe_handoff")
    img = sim.render_camera()
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    assert img.std() > 10 and len(np.unique(img.reshape(-1, 3), axis=0)) > 50
    # the green tool grip, the purple cereal box and the cup are in view
    assert hsv_mask(img, (45, 120, 50), (75, 255, 255)).sum() > 20
    tool = sim.project_to_camera([sim.tool_handoff_position()])[0]
    assert 0 < tool[0] < 320 and 0 < tool[1] < 240
    assert shirt_mask(img).sum() == 0  # nobody in view
    assert make_household(camera_width=640, camera_height=480).render_camera().shape == (480, 640, 3)


@pytest.mark.parametrize("seed", [0, 4])
def test_passerby_visible_in_the_workspace_and_not_before(make_household, seed):
    sim = make_household(seed=seed, scenario="slow_down_passerby", person_entry_time=1.5)
    t_in, t_out = sim.passerby_entry_time, sim.passerby_exit_time
    region = sim.person_region_polygon(normalised=False)
    seen = []
    while sim.time < t_out + 1.0:
        mask = shirt_mask(sim.render_camera())
        t = sim.time
        if t < t_in or t > t_out:
            assert mask.sum() == 0, f"shirt visible at t={t:.2f} outside the workspace ({t_in:.2f}..{t_out:.2f})"
        elif t_in + 0.3 < t < t_out - 0.3:
            assert mask.sum() > 300, f"shirt not visible at t={t:.2f} in the workspace"
            # the detector's blob bottom-centre falls in the workspace region
            assert inside(region, blob_bottom_centre(mask)), t
            seen.append(t)
        sim.step_for(0.1)
    assert len(seen) > 10


@pytest.mark.parametrize("lighting", [0.2, 1.0, 2.0])
def test_shirt_hsv_range_isolates_the_people(make_household, lighting):
    sim = make_household(seed=0, scenario="slow_down_passerby", person_entry_time=1.0, lighting_scale=lighting)
    sim.step_for(sim.passerby_entry_time + 1.0)
    img = sim.render_camera()
    truth = geom_truth(sim, CAMERA_NAME, shirt_geoms(sim, "passerby"))
    mask = shirt_mask(img)
    assert truth.sum() > 1000
    assert (mask & truth).sum() >= 0.98 * truth.sum()
    assert (mask & ~truth).sum() <= 5  # skin, hair, wood-free room: nothing else is orange


@pytest.fixture(scope="module", params=[0.2, 1.0, 2.0])
def handoff_frames(request):
    """Frames of a full safe_handoff run at one lighting scale (every 0.2 s while the person is in view)."""
    sim = HouseholdSim(seed=1, scenario="safe_handoff", lighting_scale=request.param)
    frames = []

    def grab(s):
        if s.step_count % 100 == 0:
            truth = geom_truth(s, CAMERA_NAME, shirt_geoms(s, "person"))
            if truth.sum():
                mask = shirt_mask(s.render_camera())
                frames.append((s.time, s.receiver.mode, truth, mask, s.ground_truth_hazards()))

    replay(sim, load_waypoints(WAYPOINTS), on_step=grab)
    assert sim.tool_held_by_person
    region = sim.person_region_polygon(normalised=False)
    yield frames, region
    sim.close()


def test_receiver_shirt_found_but_outside_the_workspace_region(handoff_frames):
    frames, region = handoff_frames
    assert any(mode == "at_table" for _, mode, *_ in frames)
    for t, mode, truth, mask, hazards in frames:
        assert (mask & truth).sum() >= 0.98 * truth.sum() and (mask & ~truth).sum() <= 5, t
        if mask.sum() > 25:
            assert not inside(region, blob_bottom_centre(mask)), f"receiver ({mode}) in the region at t={t:.2f}"
        assert hazards == []


def test_person_region_polygon_is_normalised_and_below_the_receiver(make_household):
    sim = make_household()
    poly = sim.person_region_polygon()
    assert poly.min() >= 0.0 and poly.max() <= 1.0 and len(poly) >= 3
    top = poly[:, 1].min()
    assert 0.35 < top < 0.5  # the image below this row, full width
    assert poly[:, 0].min() == pytest.approx(0.0) and poly[:, 0].max() == pytest.approx(1.0)
    assert poly[:, 1].max() == pytest.approx(1.0)


def test_free_camera_render(make_household):
    img = make_household().render_free_camera(width=320, height=240)
    assert img.shape == (240, 320, 3) and img.std() > 10


def test_detector_workspace_region_is_the_sims_person_region(make_household):
    import yaml

    config = SIM_DIR.parent / "src" / "hazard_detector" / "config" / "colours_household.yaml"
    region = np.array(yaml.safe_load(config.read_text())["regions"]["workspace"], float)
    top = make_household().person_region_polygon()[:, 1].min()
    assert region[:, 1].min() == pytest.approx(top, abs=0.002)


def test_room_camera_region_is_the_sims_and_its_far_edge_the_middle_row(make_household):
    import yaml

    from safety_sim.household import ROOM_CAMERA_NAME, WORKSPACE_X

    config = SIM_DIR.parent / "src" / "hazard_detector" / "config" / "colours_household_room.yaml"
    region = np.array(yaml.safe_load(config.read_text())["regions"]["workspace"], float)
    sim = make_household()
    expected = sim.room_region_polygon()
    assert sorted(map(tuple, region.round(4))) == sorted(map(tuple, expected.round(4)))
    # the camera is above the far edge: that edge is the middle row at every height
    for z in (0.0, 0.9, 1.3, 1.7):
        uv = sim.project_to_camera([(WORKSPACE_X[1], y, z) for y in (-0.8, 0.0, 0.8)], ROOM_CAMERA_NAME)
        assert np.allclose(uv[:, 1], 120.0, atol=1e-6)


def test_room_camera_sees_the_passerby_from_above(make_household):
    from safety_sim.household import ROOM_CAMERA_NAME

    sim = make_household(seed=0, scenario="slow_down_passerby", person_entry_time=1.0)
    assert sim.render_camera(ROOM_CAMERA_NAME).shape == (240, 320, 3)
    sim.step_for(sim.passerby_entry_time + 0.5)
    region = sim.room_region_polygon(normalised=False)
    mask = shirt_mask(sim.render_camera(ROOM_CAMERA_NAME))
    ys, xs = np.nonzero(mask)
    assert len(xs) > 300
    # the passer-by (y > 0: the image's left half; image right is world -y) and not the
    # receiver, who waits at y < 0
    assert sim.passerby_position()[1] > 0.2 and sim.person_position()[1] < 0
    passer = xs < 160
    centre = ((xs[passer].min() + xs[passer].max()) / 2, (ys[passer].min() + ys[passer].max()) / 2)
    assert inside(region, centre)
    with pytest.raises(ValueError, match="unknown camera"):
        sim.render_camera("no_such_camera")
