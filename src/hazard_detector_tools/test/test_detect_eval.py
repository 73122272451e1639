"""detect_eval's scoring, and the `hrrt detect-eval` / `hrrt train-detector` verbs end to end."""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hazard_detector_tools.detect_eval import DETECTORS, draw_placement, summarise

HRRT_SRC = Path(__file__).resolve().parents[2] / 'hrrt'
HAZARD = 'human_enters_workspace'


def frame(band, truth, found, placement='inside', tinted=False):
    """A scored frame as detect_eval records it; `found` lists the detectors that raised."""
    return {'seed': 0, 'band': band, 'lighting': 1.0, 'tinted': tinted, 'tint': [1, 1, 1],
            'person': placement, 'person_xy': None, 'person_visible_px': 100 if truth else 0,
            'truth': [HAZARD] if truth else [], 'yolo_box_bottom': None,
            'found': {d: [HAZARD] if d in found else [] for d in DETECTORS}}


def test_summarise_counts_per_band_tint_and_placement_and_keeps_edges_apart():
    frames = [
        frame('dim', True, {'colour_blob', 'fused'}),                    # raw blob misses
        frame('dim', True, {'colour_blob', 'fused', 'blob_raw'}, tinted=True),
        frame('dim', False, {'blob_raw'}, placement='absent'),           # raw blob false alarm
        frame('bright', True, set(DETECTORS)),
        frame('bright', False, set(DETECTORS), placement='boundary'),   # counted in no metric
    ]
    out = summarise(frames, [HAZARD], ['dim', 'bright'], apart=('boundary',))
    assert out['scored_frames'] == 4 and out['positive_frames'] == 3
    raw = out['per_band']['dim']['blob_raw']
    assert (raw['tp'], raw['fp'], raw['fn']) == (1, 1, 1)
    assert raw['recall'] == 0.5 and raw['precision'] == 0.5
    assert out['per_band']['dim']['colour_blob']['recall'] == 1.0
    assert out['per_band']['bright']['yolo']['recall'] == 1.0
    assert out['overall']['yolo'] == {'precision': 1.0, 'recall': round(1 / 3, 4), 'tp': 1, 'fp': 0,
                                      'fn': 2, 'precision_ci95': [0.025, 1.0],
                                      'recall_ci95': [0.0084, 0.9057]}
    assert out['per_tint']['tinted']['frames'] == 1
    assert out['per_tint']['untinted']['blob_raw']['fn'] == 1
    assert out['per_placement']['boundary'] == {
        'frames': 1, 'scored': False, 'positives': 0, 'yolo_box_frames': 0, 'yolo_box_bottom': None,
        **{f'{d}_raised': 1 for d in DETECTORS}}
    assert out['edge_frames']['fused_raised'] == 1
    assert out['per_placement']['absent']['blob_raw_raised'] == 1
    assert out['invisible_positives'] == 0 and out['overall_visible'] == out['overall']


def test_positives_nobody_can_see_are_counted_apart_as_well():
    hidden = dict(frame('dim', True, set()), person_visible_px=0)  # missed by every detector
    out = summarise([frame('dim', True, {'fused'}), hidden], [HAZARD], ['dim'])
    assert out['invisible_positives'] == 1
    assert out['overall']['fused']['recall'] == 0.5
    visible = out['overall_visible']['fused']
    assert (visible['precision'], visible['recall'], visible['tp'], visible['fp'],
            visible['fn']) == (1.0, 1.0, 1, 0, 0)


def test_placements_are_drawn_by_cumulative_probability():
    placements = (('boundary', 0.15), ('inside', 0.4675), ('absent', 0.3825))
    assert [draw_placement(u, placements) for u in (0.0, 0.149, 0.15, 0.6174, 0.6175, 0.999)] == \
        ['boundary', 'boundary', 'inside', 'inside', 'absent', 'absent']


def test_summarise_splits_the_arm_poses():
    frames = [dict(frame('dim', False, set(), placement='absent'), arm='random'),
              dict(frame('dim', False, {'yolo'}, placement='absent'), arm='task_path'),
              dict(frame('dim', True, set(DETECTORS)), arm='task_path')]
    per_arm = summarise(frames, [HAZARD], ['dim'])['per_arm']
    assert {arm: v['frames'] for arm, v in per_arm.items()} == {'random': 1, 'task_path': 2}
    assert per_arm['task_path']['yolo']['fp'] == 1 and per_arm['random']['yolo']['fp'] == 0


@pytest.mark.parametrize('env, carried', [('lunar_habitat', 'sample_at'), ('household', None)])
def test_the_arm_is_posed_on_its_task_path(env, carried):
    """`arm='task_path'`: every task joint on the straight joint-space line between two
    consecutive poses of the robot's task (iMETRO's rail shifted by at most 0.1 m); the lunar
    sample rides in the gripper while it is carried."""
    import numpy as np

    from hazard_detector_tools.dataset import make_scene

    scene = make_scene(env)
    try:
        path = scene.task_path()
        assert path[0][0] == path[-1][0] == 'safe_pose' and len(path) == 8
        m, d = scene.model, scene.data
        joints = list(path[0][1])
        shift = scene.FIRST_JOINT_SHIFT
        for seed in range(30):
            truth = scene.randomise(np.random.default_rng(seed), person='absent', arm='task_path')
            assert truth['arm'] == 'task_path'
            q = np.array([d.qpos[m.jnt_qposadr[m.joint(j).id]] for j in joints])
            on_a_segment = []
            for (_, a, _), (name, b, _) in zip(path[:-1], path[1:]):
                a, b = np.array([a[j] for j in joints]), np.array([b[j] for j in joints])
                span = b[1:] - a[1:]  # the first joint may be shifted: fit u on the others
                u = float(np.dot(q[1:] - a[1:], span) / max(np.dot(span, span), 1e-12))
                if -1e-6 <= u <= 1 + 1e-6 and np.allclose(q[1:], a[1:] + u * span, atol=1e-6) \
                        and abs(q[0] - (a[0] + u * (b[0] - a[0]))) <= shift + 1e-9:
                    on_a_segment.append(name)
            assert on_a_segment, (seed, q)
            if carried and truth[carried] != 'gripper':
                assert not set(on_a_segment) <= set(scene.CARRYING_ACTIONS), on_a_segment
        with pytest.raises(ValueError, match='arm must be one of'):
            scene.randomise(np.random.default_rng(0), arm='waving')
    finally:
        scene.close()


@pytest.fixture(scope='module')
def household_eval(tmp_path_factory):
    """A tiny `hrrt detect-eval` run on fresh household renders (the real scene and model)."""
    from hrrt.cli import main

    out = tmp_path_factory.mktemp('household_eval')
    assert main(['detect-eval', '--env', 'household', '--n', '10', '--seed', '5', '--out', str(out),
                 '--quiet']) == 0
    return out


def test_hrrt_detect_eval_writes_its_report_with_the_simulators_ground_truth(household_eval):
    report = json.loads((household_eval / 'detect_eval.json').read_text())
    assert report['environment'] == 'household' and report['n'] == 10
    # the household node has a second view, the room camera: scored alone and joined; depth
    # alone and the node's whole detector are evaluated by default
    assert set(report['overall']) == set(DETECTORS) | {'room_blob', 'views', 'depth', 'node'}
    assert report['node_detector'] == 'node' and report['second_view'] == 'room_camera'
    assert report['colour_node_detector'] == 'views'
    assert report['node_rate_hz'] > 0 and report['load_average']['before'] is not None
    for f in report['frames']:
        # the torso rule of the simulator: only the 'inside' placement is in the workspace
        assert (HAZARD in f['truth']) == (f['person'] == 'inside'), f
        assert set(f['found']['views']) == set(f['found']['fused']) | set(f['found']['room_blob'])
    assert (household_eval / 'recall_vs_lighting.png').read_bytes()[:4] == b'\x89PNG'
    md = (household_eval / 'detect_eval.md').read_text()
    assert 'blob_raw' in md and 'fused_raw' in md and 'Per placement' in md
    # Valkyrie's detector checks its own body (hazard_detector_valkyrie.yaml): so does the eval
    assert all(0.0 <= f['self_occluded'] <= 1.0 for f in report['frames'])
    assert report['self_occlusion']['degraded_frames'] == sum(
        f['degraded_by_self'] for f in report['frames'] if f['person'] != 'boundary')
    assert "The robot's own body" in md


@pytest.mark.parametrize('env', ['lunar_habitat', 'household'])
def test_the_sim_lighting_model_is_the_simulators_own(env):
    """`--lighting-model sim` lights a frame as the simulator lights a trial (diffuse scaled,
    ambient only tinted); the default scales every term."""
    import mujoco

    from hazard_detector_tools.dataset import Lighting, make_scene
    from safety_sim import lighting as sim_lighting

    scene = make_scene(env)
    try:
        ambient = scene.model.light_ambient.copy()
        tint = (1.1, 0.9, 0.8)
        scene.set_lighting(Lighting(0.4, tint, scale_all_terms=False))
        model = mujoco.MjModel.from_xml_path(str(scene.sim_module.SCENE_PATH))
        n = sum(sim_lighting.is_directional(model, i) for i in range(model.nlight))
        sim_lighting.Lighting(0.4, tint, (0.0,) * n, (0.0,) * n, True).apply(model)
        for name in ('light_diffuse', 'light_ambient', 'light_specular'):
            assert getattr(scene.model, name) == pytest.approx(getattr(model, name)), name
        assert np.asarray(scene.model.vis.headlight.diffuse) == pytest.approx(
            np.asarray(model.vis.headlight.diffuse))
        scene.set_lighting(Lighting(0.4, tint))
        assert scene.model.light_ambient == pytest.approx(ambient * 0.4 * np.asarray(tint))
    finally:
        scene.close()


def test_hrrt_train_detector_card_includes_the_evaluation(household_eval, tmp_path):
    from hrrt.cli import main

    metrics = tmp_path / 'metrics.json'
    metrics.write_text(json.dumps({'model': 'yolo11n.yaml', 'classes': ['person'], 'imgsz': 320,
                                   'epochs': 1, 'batch': 4, 'seed': 0, 'command': 'test',
                                   'metrics': {}, 'dataset': {'environments': ['household']}}))
    card = tmp_path / 'card.md'
    assert main(['train-detector', '--card', str(metrics), str(card),
                 '--eval-json', str(household_eval / 'detect_eval.json')]) == 0
    text = card.read_text()
    assert 'Hazard detection on fresh renders: household, seed 5, 10 frames' in text
    assert '### What it shows' in text and '`blob_raw`' in text and 'Targets:' in text
    report = json.loads((household_eval / 'detect_eval.json').read_text())
    assert {f['arm'] for f in report['frames']} <= {'random', 'task_path'}
    assert ('Per arm pose of the robot' in text) == (len(report['per_arm']) > 1)
    # twice the same evaluation: its plot and the environment's limits line appear once
    assert main(['train-detector', '--card', str(metrics), str(card),
                 '--eval-json', str(household_eval / 'detect_eval.json'),
                 '--eval-json', str(household_eval / 'detect_eval.json')]) == 0
    text = card.read_text()
    assert text.count('## Hazard detection on fresh renders: household') == 2
    assert text.count('household: no rule uses a YOLO class') == 1


@pytest.mark.parametrize('verb', ['detect-eval', 'train-detector'])
def test_hrrt_verbs_say_what_is_missing_without_the_detector_tools(verb, tmp_path):
    env = dict(os.environ, PYTHONPATH=str(HRRT_SRC))
    run = subprocess.run([sys.executable, '-m', 'hrrt.cli', verb, '--env', 'household',
                          '--out', str(tmp_path)], capture_output=True, text=True, env=env,
                         cwd=tmp_path, timeout=60)
    assert run.returncode == 1, (run.stdout, run.stderr)
    assert (f'hrrt {verb}: error: this verb needs the hazard_detector_tools and hazard_detector '
            'packages') in run.stderr
