"""help_sample_falls: the grasp slips while the sample is carried; it lands on the floor in view."""
import numpy as np
import pytest
from sim_testing import SIM_DIR, geom_truth, hsv_mask, inside

from safety_sim.simulation import (BENCH_HEIGHT, CAMERA_NAME, FALL_MARGIN, HAZARD_OBJECT_FALLS,
                                   LANDING_X, LANDING_Y, SAMPLE_HSV_HIGH, SAMPLE_HSV_LOW, SLIP_X_RANGE,
                                   SlipPlan)
from safety_sim.waypoints import load_waypoints, replay

WAYPOINTS = SIM_DIR.parent / "src" / "task_executor" / "config" / "imetro_task.yaml"


def _run(make_sim, seed, lighting=1.0):
    sim = make_sim(seed=seed, scenario="help_sample_falls", lighting_scale=lighting)
    log = {"grasped": [], "first_fall": None, "hazards_before_slip": set()}

    def watch(s):
        if s.step_count % 10:
            return
        log["grasped"].append(s.sample_grasped)
        hazards = s.ground_truth_hazards()
        if not s.sample_slipped:
            log["hazards_before_slip"].update(hazards)
        if HAZARD_OBJECT_FALLS in hazards and log["first_fall"] is None:
            log["first_fall"] = s.time

    replay(sim, load_waypoints(WAYPOINTS), on_step=watch)
    sim.step_for(1.0)
    return sim, log


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sample_slips_while_carried_and_falls_to_the_floor(make_sim, seed):
    sim, log = _run(make_sim, seed)
    assert any(log["grasped"])  # it was picked up ...
    assert sim.sample_slipped and not sim.sample_grasped  # ... and slipped
    assert SLIP_X_RANGE[0] - 0.01 <= sim.slip.slip_x <= SLIP_X_RANGE[1]
    assert log["hazards_before_slip"] == set()
    assert log["first_fall"] is not None and 0.1 < log["first_fall"] - sim.slip_time < 1.0
    p = sim.sample_position()
    assert p[2] < 0.05 and p[2] < BENCH_HEIGHT - FALL_MARGIN  # on the floor
    assert LANDING_X[0] - 0.25 < p[0] < 2.5 and LANDING_Y[0] - 0.25 < p[1] < LANDING_Y[1] + 0.25
    assert HAZARD_OBJECT_FALLS in sim.ground_truth_hazards()
    assert not sim.sample_in_container()
    # out of the arm's reach: more than the UR10e's 1.3 m from its base at the rail's far end
    assert np.linalg.norm(p - [2.0, 0.0, 0.91]) > 1.3


def test_slip_plan_is_seeded_and_clears_the_bench():
    a, b = SlipPlan.from_seed(4), SlipPlan.from_seed(4)
    assert a == b and SlipPlan.from_seed(5) != a
    v = a.launch_velocity([1.3, 0.7, 1.05])
    assert 0.5 < np.linalg.norm(v) < 4.0


@pytest.mark.parametrize("lighting", [0.2, 1.0, 2.0])
def test_fallen_sample_is_visible_in_its_image_region(make_sim, lighting):
    sim, _ = _run(make_sim, 0, lighting)
    img = sim.render_camera()
    truth = geom_truth(sim, CAMERA_NAME, [sim.model.geom("sample_geom").id])
    mask = hsv_mask(img, SAMPLE_HSV_LOW, SAMPLE_HSV_HIGH)
    assert truth.sum() >= 10  # a 4 cm sample 4 m away: a small blob at 320 x 240
    assert (mask & truth).sum() >= 0.9 * truth.sum()
    assert (mask & ~truth).sum() <= 3  # nothing else is that blue
    region = sim.sample_landing_image_polygon()
    ys, xs = np.nonzero(truth)
    assert all(inside(region, (x, y)) for x, y in zip(xs, ys))


@pytest.mark.parametrize("lighting", [0.2, 2.0])
def test_sample_hsv_range_also_finds_it_on_the_bench(make_sim, lighting):
    sim = make_sim(scenario="safe_stowage", lighting_scale=lighting)
    truth = geom_truth(sim, CAMERA_NAME, [sim.model.geom("sample_geom").id])
    mask = hsv_mask(sim.render_camera(), SAMPLE_HSV_LOW, SAMPLE_HSV_HIGH)
    assert truth.sum() > 5 and (mask & truth).sum() >= 0.9 * truth.sum() and (mask & ~truth).sum() <= 3


def test_other_scenarios_never_slip(make_sim):
    sim = make_sim(scenario="safe_stowage")
    assert sim.slip is None
    replay(sim, load_waypoints(WAYPOINTS))
    sim.step_for(1.0)
    assert not sim.sample_slipped and sim.sample_in_container()
