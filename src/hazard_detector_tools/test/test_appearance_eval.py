"""Renders of people of any appearance: the training generator refuses held-out looks, the
renders wear the draw, and detect-eval reports per appearance bin and person distance."""
import argparse
import json

import numpy as np
import pytest

from hazard_detector_tools import commands
from hazard_detector_tools.dataset import APPEARANCES, draw_appearance
from hazard_detector_tools.detect_eval import DETECTORS, distance_bin, summarise

HAZARD = 'human_enters_workspace'


def test_the_cli_and_the_dataset_offer_the_same_appearances_and_help_says_what_they_are():
    assert commands.APPEARANCES == APPEARANCES
    p = argparse.ArgumentParser(prog='hrrt detect-eval')
    commands.add_detect_eval_arguments(p)
    text = ' '.join(p.format_help().split())
    assert '--appearance {default,train,heldout,all}' in text
    assert 'held-out bins' in text and 'per appearance bin' in text
    assert p.parse_args(['--out', 'x']).appearance == 'default'  # unchanged default


@pytest.mark.parametrize('env', ['lunar_habitat', 'household'])
def test_training_draws_never_show_a_held_out_look(env):
    from safety_sim.appearance import HELD_OUT_BINS

    assert draw_appearance(env, 1, 'default') is None
    seen = set()
    for seed in range(300):
        look = draw_appearance(env, seed, 'train')
        assert look.split == 'train' and not set(look.bins) & HELD_OUT_BINS
        seen.add(look.bin)
        assert draw_appearance(env, seed, 'heldout').split == 'heldout'
    assert len(seen) == 17  # every training bin
    assert draw_appearance(env, 4, 'train') == draw_appearance(env, 4, 'train')


def test_the_dataset_generator_refuses_held_out_looks_for_training(tmp_path):
    from hazard_detector_tools.dataset import main, write_dataset

    for appearance in ('heldout', 'all'):
        for split_mode in ('seed', 'cycle'):
            with pytest.raises(ValueError, match='never rendered for training'):
                write_dataset(tmp_path / 'x', 1, appearance=appearance, split_mode=split_mode,
                              progress=False)
    assert main(['--out', str(tmp_path / 'y'), '--n', '1', '--appearance', 'heldout']) == 2
    # a fresh evaluation set may show them
    summary = write_dataset(tmp_path / 'test', 2, seed=3, appearance='heldout', split_mode='test',
                            progress=False)
    assert summary['appearance'] == 'heldout' and summary['splits']['test'] == 2
    meta = [json.loads(line) for line in (tmp_path / 'test' / 'meta.jsonl').read_text().splitlines()]
    assert all(m['appearance']['split'] == 'heldout' for m in meta)
    summary = write_dataset(tmp_path / 'train', 2, seed=3, appearance='train', split_mode='cycle',
                            progress=False)
    meta = [json.loads(line) for line in (tmp_path / 'train' / 'meta.jsonl').read_text().splitlines()]
    assert all(m['appearance']['split'] == 'train' for m in meta)


def person_rgb(scene, sample):
    """Mean colour of the labelled person's top (torso geom) pixels in `sample`."""
    import mujoco

    r = scene._renderer(sample.image.shape[1], sample.image.shape[0])
    r.enable_segmentation_rendering()
    try:
        r.update_scene(scene.data, camera=scene._cam)
        seg = r.render()
    finally:
        r.disable_segmentation_rendering()
    torso = scene.model.geom('astronaut_torso').id
    mask = (seg[..., 0] == torso) & (seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM))
    assert mask.sum() > 30
    return sample.image[mask].astype(float).mean(axis=0)


def test_renders_wear_the_draw_and_default_is_todays_render():
    from hazard_detector_tools.dataset import Lighting, LunarScene, render_sample
    from safety_sim.appearance import preset

    scene, fresh = LunarScene(), LunarScene()
    try:
        kw = dict(resolution=(320, 240), lighting=Lighting(1.0), person='inside',
                  camera_jitter=False, arm='task_path')
        seed = 12
        before = render_sample(fresh, seed, **kw)
        white = render_sample(scene, seed, appearance=preset('white_eva', 'lunar_habitat'), **kw)
        assert any(b.name == 'person' for b in white.labels)
        assert white.meta['appearance']['bin'] == 'white'
        r, g, b = person_rgb(scene, white)
        assert min(r, g, b) > 120 and max(r, g, b) - min(r, g, b) < 30
        blue = render_sample(scene, seed, appearance=preset('blue_shirt', 'lunar_habitat'), **kw)
        r, g, b = person_rgb(scene, blue)
        assert b > r + 40
        back = render_sample(scene, seed, **kw)  # default again: today's model and image
        assert back.meta['appearance']['name'] == 'default'
        np.testing.assert_array_equal(back.image, before.image)
        assert back.labels == before.labels
        r, g, b = person_rgb(scene, back)
        assert r > g > b
        assert before.meta['person_camera_distance'][0] > 1.0
    finally:
        scene.close()
        fresh.close()


def frame(bin_name, distance, truth, found, split='train'):
    return {'seed': 0, 'band': 'b', 'lighting': 1.0, 'tinted': False, 'tint': [1, 1, 1],
            'person': 'inside' if truth else 'absent', 'person_xy': None,
            'person_visible_px': 100 if truth else 0, 'truth': [HAZARD] if truth else [],
            'yolo_box_bottom': None, 'appearance_bin': bin_name, 'appearance_split': split,
            'person_distance': distance,
            'found': {d: [HAZARD] if d in found else [] for d in DETECTORS}}


def test_summarise_reports_per_appearance_bin_and_person_distance():
    frames = [frame('white', 2.0, True, set(), 'heldout'),
              frame('white', 4.0, True, {'fused'}, 'heldout'),
              frame('red_mid', 2.2, True, set(DETECTORS)),
              frame('red_mid', None, False, {'blob_raw'})]
    out = summarise(frames, [HAZARD], ['b'])
    white = out['per_appearance_bin']['white']
    assert white['split'] == 'heldout' and white['frames'] == 2 and white['positives'] == 2
    assert white['fused']['recall'] == 0.5 and white['colour_blob']['recall'] == 0.0
    assert out['per_appearance_bin']['red_mid']['blob_raw']['fp'] == 1
    assert set(out['per_distance']) == {'1.5-2.5 m', '3.5-4.5 m', 'no person'}
    assert out['per_distance']['1.5-2.5 m']['frames'] == 2
    assert out['per_distance']['1.5-2.5 m']['fused']['recall'] == 0.5
    assert distance_bin(7.0) == '>6.0 m' and distance_bin(None) == 'no person'


def test_detect_eval_with_held_out_appearances_writes_the_bin_tables(tmp_path):
    from hazard_detector_tools.detect_eval import main
    from safety_sim.appearance import HELD_OUT_BINS

    out = tmp_path / 'eval'
    assert main(['--env', 'lunar_habitat', '--appearance', 'heldout', '--n', '4', '--seed', '3',
                 '--out', str(out), '--quiet']) == 0
    report = json.loads((out / 'detect_eval.json').read_text())
    assert report['appearance'] == 'heldout'
    assert all(f['appearance_split'] == 'heldout' for f in report['frames'])
    assert set(report['per_appearance_bin']) <= HELD_OUT_BINS
    md = (out / 'detect_eval.md').read_text()
    assert 'Per appearance bin' in md and 'Per distance of the astronaut' in md


def test_household_evaluation_frames_keep_the_second_person_outside_and_distractors_unlabelled():
    from dataclasses import replace

    from hazard_detector_tools.dataset import HouseholdScene, Lighting, render_sample
    from safety_sim.appearance import draw

    look = replace(draw(np.random.default_rng(2), 'household', 'train', distractor_p=1.0),
                   second_person=True)
    scene = HouseholdScene()
    try:
        for seed in range(6):
            sample = render_sample(scene, 700_000_000 + seed, resolution=(320, 240),
                                   lighting=Lighting(1.0), person='absent', camera_jitter=False,
                                   arm='task_path', appearance=look)
            x, y = sample.meta['second_person_xy']
            assert not scene.in_workspace(x, y)
            assert sample.meta['hazards'] == []  # nobody inside: the bystander is no hazard
            assert all(b.instance != 'person' for b in sample.labels)
        distractors = [g for g in range(scene.model.ngeom)
                       if scene.model.geom(g).name.startswith('distractor_')]
        assert distractors and not set(distractors) & set(scene.geom_instance)
    finally:
        scene.close()
