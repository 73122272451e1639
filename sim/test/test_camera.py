"""workspace_camera: non-blank images; the orange suit appears after entry and not before."""
import cv2
import mujoco
import numpy as np
import pytest
from sim_testing import SIM_DIR, suit_mask


def _suit_truth(sim) -> np.ndarray:
    """Pixels where a suit-coloured astronaut geom is visible (segmentation render)."""
    r = sim._get_renderer()
    r.enable_segmentation_rendering()
    try:
        r.update_scene(sim.data, camera="workspace_camera")
        seg = r.render()
    finally:
        r.disable_segmentation_rendering()
    suit = sim.model.material("suit").id
    suit_geoms = [g for g in range(sim.model.ngeom) if sim.model.geom_matid[g] == suit]
    return np.isin(seg[..., 0], suit_geoms) & (seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM))


def test_image_is_rgb_and_not_blank(make_sim):
    sim = make_sim(scenario="safe_stowage")
    img = sim.render_camera()
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    assert img.std() > 10
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 50
    # the blue sample is visible on the bench
    hsv = cv2.cvtColor(img, cv2.COLOR_RGB2HSV)
    blue = cv2.inRange(hsv, (100, 150, 50), (125, 255, 255)) > 0
    assert blue.sum() > 5


def test_custom_resolution(make_sim):
    sim = make_sim(camera_width=640, camera_height=480)
    assert sim.render_camera().shape == (480, 640, 3)


def test_suit_not_visible_before_entry_and_visible_after(make_sim):
    sim = make_sim(seed=2, astronaut_entry_time=4.0)
    t_entry = sim.astronaut_entry_time
    while sim.time < t_entry - 0.35:
        img = sim.render_camera()
        assert suit_mask(img).sum() == 0, f"suit visible at t={sim.time:.2f} before entry {t_entry:.2f}"
        sim.step_for(0.25)
    # in the last instants before the torso crosses, only the leading arm/boot shows, at the
    # right image edge (which is the workspace boundary plane x = 2.5)
    sim.step_for(t_entry - 0.1 - sim.time)
    mask = suit_mask(sim.render_camera())
    if mask.any():
        assert np.nonzero(mask)[1].max() >= sim.camera_width - 2
    sim.step_for(2.0)  # standing beside the bench
    assert sim.astronaut_in_workspace
    mask = suit_mask(sim.render_camera())
    assert mask.sum() > 500  # hundreds of pixels at 320x240
    # and it is where the astronaut lane region says
    poly = sim.astronaut_lane_image_polygon().astype(np.int32)
    region = np.zeros(mask.shape, np.uint8)
    cv2.fillPoly(region, [poly], 1)
    assert (mask & (region > 0)).sum() >= 0.99 * mask.sum()


@pytest.mark.parametrize("lighting", [0.2, 1.0, 2.0])
def test_suit_hsv_range_isolates_the_astronaut(make_sim, lighting):
    sim = make_sim(seed=0, astronaut_entry_time=1.0, lighting_scale=lighting)
    sim.step_for(sim.astronaut_entry_time + 2.0)
    img = sim.render_camera()
    truth = _suit_truth(sim)
    mask = suit_mask(img)
    assert truth.sum() > 500
    assert (mask & truth).sum() >= 0.98 * truth.sum()  # nearly every suit pixel is found
    assert (mask & ~truth).sum() <= 5  # nothing else is orange


def test_lighting_scale_changes_brightness(make_sim):
    dark = make_sim(lighting_scale=0.2, scenario="safe_stowage").render_camera()
    bright = make_sim(lighting_scale=2.0, scenario="safe_stowage").render_camera()
    assert bright.mean() > dark.mean() + 30


def test_nothing_orange_while_the_robot_works_without_astronaut(make_sim):
    from safety_sim.waypoints import load_waypoints, replay

    sim = make_sim(scenario="safe_stowage")
    wp = load_waypoints(SIM_DIR.parent / "src" / "task_executor" / "config" / "imetro_task.yaml")
    counts = []

    def look(s):
        if s.step_count % 500 == 0:
            counts.append(int(suit_mask(s.render_camera()).sum()))

    replay(sim, wp, on_step=look)
    assert len(counts) > 5 and max(counts) == 0


def test_free_camera_render(make_sim):
    sim = make_sim()
    img = sim.render_free_camera(width=320, height=240)
    assert img.shape == (240, 320, 3) and img.std() > 10
