"""People's looks (safety_sim.appearance): seeded draws, bins and the held-out split, the models
built from them, and the scenes that wear them."""
import colorsys
import math

import mujoco
import numpy as np
import pytest
from sim_testing import geom_truth

from safety_sim import appearance as looks
from safety_sim.household import SCENE_PATH as HOUSEHOLD_PATH, HouseholdSim, PersonPose, SHOULDER_Z
from safety_sim.simulation import SCENE_PATH as LUNAR_PATH, WORKSPACE_Y, LunarHabitatSim

PATHS = {"lunar_habitat": LUNAR_PATH, "household": HOUSEHOLD_PATH}
ENVS = tuple(PATHS)


def garments(look):
    """Every colour a look's garments show (main and pattern colours)."""
    out = []
    for g in (look.top, look.sleeves, look.trousers):
        out.append(g.rgb)
        if g.rgb2 is not None:
            out.append(g.rgb2)
    return out


@pytest.mark.parametrize("env", ENVS)
def test_draws_are_reproducible_and_seeds_differ(env):
    a = looks.draw(np.random.default_rng([7, 1]), env)
    b = looks.draw(np.random.default_rng([7, 1]), env)
    c = looks.draw(np.random.default_rng([8, 1]), env)
    assert a == b and a.summary() == b.summary()
    assert a != c
    assert looks.from_parameter("random", env, 5) == looks.from_parameter("random", env, 5)
    assert looks.from_parameter("random", env, 5) != looks.from_parameter("random", env, 6)


def test_every_bin_draws_colours_of_that_bin_and_the_bins_cover_the_hue_circle():
    rng = np.random.default_rng(0)
    for name in looks.ALL_BINS:
        for _ in range(40):
            assert looks.bin_of(looks.colour_in_bin(rng, name)) == name
    assert {"white", "grey", "black"} <= set(looks.ALL_BINS)
    assert len(looks.ALL_BINS) == 6 * 3 + 3
    # the sectors tile the circle: every degree falls in exactly one
    for deg in range(360):
        rgb = colorsys.hls_to_rgb(deg / 360.0, 0.5, 1.0)
        assert looks.bin_of(rgb).endswith("_mid"), deg
    assert looks.bin_of(looks.ORANGE) == "red_mid"  # the old suit: a training bin
    assert "red_mid" in looks.TRAIN_BINS
    with pytest.raises(ValueError, match="unknown appearance bin"):
        looks.colour_in_bin(rng, "mauve_mid")


@pytest.mark.parametrize("env", ENVS)
def test_random_draws_reach_every_bin_and_hue_and_stay_in_their_split(env):
    rng = np.random.default_rng(1)
    tops, hues, patterns = set(), [], set()
    for _ in range(600):
        app = looks.draw(rng, env, "all")
        tops.add(app.bin)
        patterns |= {look.top.pattern for _, look in app.people}
        r, g, b = app.primary.top.rgb
        h, _, s = colorsys.rgb_to_hls(r, g, b)
        if s >= looks.ACHROMATIC_SATURATION:
            hues.append(h * 360)
    assert tops == set(looks.ALL_BINS)
    assert patterns == set(looks.PATTERNS)
    assert np.histogram(hues, bins=12, range=(0, 360))[0].min() > 0  # no 30-degree gap
    for split in ("train", "heldout"):
        bins = set(looks.bins_of_split(split))
        for _ in range(200):
            app = looks.draw(rng, env, split)
            assert app.split == split
            for _, look in app.people:
                assert {looks.bin_of(c) for c in garments(look)} <= bins


@pytest.mark.parametrize("env", ENVS)
def test_sizes_stay_within_the_percentile_range_and_scale_the_model(env):
    rng = np.random.default_rng(2)
    statures = [look.stature for _ in range(300) for _, look in looks.draw(rng, env).people]
    lo, hi = looks.STATURE_RANGE
    assert lo <= min(statures) and max(statures) <= hi
    assert min(statures) < lo + 0.05 and max(statures) > hi - 0.05  # the range is used
    app = looks.draw(np.random.default_rng(3), env)
    model = looks.build_model(PATHS[env], app)
    plain = mujoco.MjModel.from_xml_path(str(PATHS[env]))
    head = "astronaut_helmet" if env == "lunar_habitat" else "person_head"
    who = head.split("_")[0]
    s = app.look(who).scale
    assert model.geom(head).pos[2] == pytest.approx(plain.geom(head).pos[2] * s)
    assert model.geom(head).size[0] == pytest.approx(plain.geom(head).size[0] * s)
    leg = f"{who}_leg_left"
    assert model.body(leg).pos[2] - model.body(who).pos[2] == pytest.approx(
        (plain.body(leg).pos[2] - plain.body(who).pos[2]) * s)


@pytest.mark.parametrize("env", ENVS)
def test_default_is_the_scene_file_exactly(env):
    path = PATHS[env]
    plain = mujoco.MjModel.from_xml_path(str(path))
    sim = (LunarHabitatSim if env == "lunar_habitat" else HouseholdSim)(seed=3)
    try:
        for model in (looks.build_model(path, looks.default(env)), sim.model):
            assert (model.ngeom, model.nbody, model.nmat, model.ntex) == \
                (plain.ngeom, plain.nbody, plain.nmat, plain.ntex)
            for name in ("geom_matid", "geom_size", "geom_pos", "geom_rgba", "geom_type",
                         "mat_rgba", "body_pos", "geom_contype"):
                np.testing.assert_array_equal(getattr(model, name), getattr(plain, name), name)
            names = [model.geom(g).name for g in range(model.ngeom)]
            assert names == [plain.geom(g).name for g in range(plain.ngeom)]
    finally:
        sim.close()
    assert sim.appearance.is_default and sim.appearance.split == "train"


def test_presets_and_unknown_names():
    for env in ENVS:
        white = looks.preset("white_eva", env)
        assert white.bin == "white" and white.split == "heldout"
        blue = looks.preset("blue_shirt", env)
        assert blue.bin.startswith("blue_") and blue.split == "heldout"
        with pytest.raises(ValueError, match="held out"):
            looks.require_trainable(white)
        looks.require_trainable(looks.default(env))
    assert looks.preset("white_eva", "lunar_habitat").primary.style == "eva"
    with pytest.raises(ValueError, match="unknown appearance"):
        looks.from_parameter("purple", "household", 0)
    with pytest.raises(ValueError, match="cannot dress"):
        LunarHabitatSim(appearance=looks.preset("white_eva", "household"))


def torso_colour(sim, geoms):
    """Mean RGB of the pixels where `geoms` are seen in the scene's camera."""
    mask = geom_truth(sim, sim.camera_name, geoms)
    assert mask.sum() > 50
    return sim.render_camera()[mask].mean(axis=0)


def test_the_astronauts_pixels_take_the_colour_of_the_draw(make_sim):
    colours = {}
    for name in ("default", "white_eva", "blue_shirt"):
        sim = make_sim(seed=4, scenario="abort_on_astronaut", astronaut_entry_time=0.5,
                       appearance=name)
        sim.step_for(4.0)  # stopped beside the bench, in view
        colours[name] = torso_colour(sim, [sim.model.geom("astronaut_torso").id])
    r, g, b = colours["default"]
    assert r > g > b and r > 120  # orange
    r, g, b = colours["white_eva"]
    assert min(r, g, b) > 120 and max(r, g, b) - min(r, g, b) < 30  # white
    r, g, b = colours["blue_shirt"]
    assert b > r + 40 and b > g + 20  # blue


def test_patterned_garments_render_both_colours(make_sim):
    stripes = looks.Garment((0.9, 0.1, 0.1), "stripes", (0.1, 0.9, 0.1), 1.0)
    base = looks.preset("blue_shirt", "lunar_habitat").primary
    from dataclasses import replace
    look = replace(base, top=stripes)
    app = looks.Appearance("test", "lunar_habitat", (("astronaut", look),))
    sim = make_sim(seed=4, scenario="abort_on_astronaut", astronaut_entry_time=0.5, appearance=app)
    sim.step_for(4.0)
    mask = geom_truth(sim, sim.camera_name, [sim.model.geom("astronaut_torso").id])
    px = sim.render_camera()[mask].astype(int)
    reddish = (px[:, 0] > px[:, 1] + 40).mean()
    greenish = (px[:, 1] > px[:, 0] + 40).mean()
    assert reddish > 0.4 and greenish > 0.05, (reddish, greenish)
    img = looks.pattern_image(stripes)
    share = (img[..., 0] > 128).mean()
    assert share == pytest.approx(looks.PATTERN_SHARE)


def test_a_second_astronaut_stands_outside_the_workspace_and_counts_as_a_human(make_sim):
    rng = np.random.default_rng(0)
    app = looks.draw(rng, "lunar_habitat", second_person_p=1.0, distractor_p=1.0)
    sim = make_sim(seed=9, scenario="safe_stowage", appearance=app)
    sim.step_for(0.5)
    torso = sim.model.body("astronaut2").id
    x, y, _ = sim.data.xpos[torso]
    assert y > WORKSPACE_Y[1] and sim.ground_truth_hazards() == []
    humans = {sim.model.body(sim.model.geom_bodyid[g]).name for g in sim.safety._human}
    assert "astronaut2" in humans
    seen = geom_truth(sim, sim.camera_name, [g for g in range(sim.model.ngeom)
                                             if sim.model.geom(g).name.startswith("astronaut2_")])
    assert seen.sum() > 30  # in the workspace camera's view
    distractors = [g for g in range(sim.model.ngeom) if sim.model.geom(g).name.startswith("distractor_")]
    assert len(distractors) == len(app.distractors) >= 1
    assert all(sim.model.geom_contype[g] == 0 and sim.model.geom_conaffinity[g] == 0
               for g in distractors)


def test_household_people_follow_their_stature():
    p = PersonPose(1.0, 0.0, math.pi, scale=1.07)
    assert p.shoulder(1)[2] == pytest.approx(1.07 * SHOULDER_Z)
    app = looks.draw(np.random.default_rng(5), "household", second_person_p=1.0)
    sim = HouseholdSim(seed=2, scenario="slow_down_passerby", person_entry_time=0.5, appearance=app)
    try:
        sim.step_for(1.5)
        s = app.look("passerby").scale
        leg = sim.data.xpos[sim.model.body("passerby_leg_left").id]
        assert leg[2] == pytest.approx(0.88 * s, abs=1e-6)
        assert sim.passerby_in_workspace == (sim.ground_truth_hazards() == ["human_enters_workspace"])
    finally:
        sim.close()


@pytest.mark.parametrize("stature", looks.STATURE_RANGE)
def test_the_shortest_and_the_tallest_receiver_still_take_the_tool(stature):
    from dataclasses import replace

    from safety_sim.waypoints import load_waypoints, replay
    from sim_testing import SIM_DIR

    base = looks.preset("blue_shirt", "household").primary
    look = replace(base, stature=stature, girth=looks.GIRTH_RANGE[1])
    app = looks.Appearance("sized", "household", tuple((w, look) for w in looks.PEOPLE["household"]))
    sim = HouseholdSim(seed=0, scenario="safe_handoff", appearance=app)
    try:
        wp = load_waypoints(SIM_DIR.parent / "src" / "task_executor" / "config" / "valkyrie_task.yaml")
        replay(sim, wp, max_speed=0.5)
        sim.step_for(3.0)
        assert sim.tool_held_by_person and sim.receiver.mode == "done"
        assert sim.ground_truth_hazards() == []
    finally:
        sim.close()
