"""detect_eval's depth detectors: depth alone, the node's whole detector, the distance error,
lighting down to darkness and the exact rate intervals."""
import argparse
import json

import numpy as np
import pytest

from hazard_detector_tools.commands import parse_lighting
from hazard_detector_tools.detect_eval import (clopper_pearson, distance_errors, draw_frame_lighting,
                                         main)

HAZARD = 'human_enters_workspace'


@pytest.mark.parametrize('k, n, expected', [
    (0, 10, [0.0, 0.3085]),      # the exact interval's upper bound with no success in 10
    (10, 10, [0.6915, 1.0]),
    (5, 10, [0.1871, 0.8129]),
    (297, 300, [0.971, 0.9979]),
])
def test_clopper_pearson_gives_the_exact_interval(k, n, expected):
    assert clopper_pearson(k, n) == pytest.approx(expected, abs=1e-4)


def test_clopper_pearson_has_no_interval_without_trials():
    assert clopper_pearson(0, 0) is None


def test_lighting_goes_down_to_darkness():
    assert parse_lighting('0.0:2.0') == (0.0, 2.0)
    for bad in ('0:0', '-0.1:2', '2:1', 'dark'):
        with pytest.raises(argparse.ArgumentTypeError):
            parse_lighting(bad)
    rng = np.random.default_rng(0)
    scales = [draw_frame_lighting(rng, 0.0, 0.05).scale for _ in range(300)]
    dark = sum(s == 0.0 for s in scales)
    assert 60 < dark < 140 and all(0.0 <= s < 0.05 for s in scales)
    light = draw_frame_lighting(rng, 0.0, 0.05)
    assert light.scale_all_terms  # darkness: the ambient and the headlight go too


def test_the_sim_lighting_model_stops_at_the_simulators_minimum(tmp_path, capsys):
    assert main(['--env', 'lunar_habitat', '--n', '1', '--lighting', '0.1:2.0', '--lighting-model',
                 'sim', '--out', str(tmp_path), '--quiet']) == 2
    assert "the simulator's lighting goes down to 0.2x" in capsys.readouterr().err


def _frame(truth, depth, placement='inside', found=True):
    return {'seed': 0, 'person': placement, 'truth': [HAZARD] if found else [],
            'depth': {'distance_truth': truth, 'distance_depth': depth, 'distance_occluded': depth}}


def test_distance_errors_are_estimate_minus_truth_over_the_frames_depth_saw():
    frames = [_frame(0.50, 0.52), _frame(1.20, 1.10), _frame(2.0, None),
              _frame(0.80, 0.95, placement='outside', found=False),
              {'seed': 1, 'person': 'absent', 'truth': [], 'depth': {'distance_truth': None}}]
    out = distance_errors(frames)
    assert out['frames_with_person'] == 4 and out['frames_matched'] == 3
    assert out['all']['n'] == 3 and out['all']['median_abs'] == pytest.approx(0.10)
    assert out['all']['max_abs'] == pytest.approx(0.15)
    assert out['in_workspace']['n'] == 2 and out['in_workspace']['median_abs'] == pytest.approx(0.06)
    assert out['truth_under_1m']['n'] == 2
    assert out['worst'][0]['truth'] == 0.80


@pytest.fixture(scope='module')
def lunar_depth_eval(tmp_path_factory):
    """A tiny evaluation of the lunar scene with held-out looks, from darkness to 2x."""
    out = tmp_path_factory.mktemp('lunar_depth_eval')
    assert main(['--env', 'lunar_habitat', '--n', '6', '--seed', '900', '--appearance', 'heldout',
                 '--lighting', '0.0:2.0', '--bands', '0.05,1.0,2.0', '--out', str(out),
                 '--quiet']) == 0
    return out


def test_depth_and_the_node_are_scored_with_their_intervals(lunar_depth_eval):
    report = json.loads((lunar_depth_eval / 'detect_eval.json').read_text())
    assert {'depth', 'node'} <= set(report['overall']) and report['node_detector'] == 'node'
    assert report['bands'] == ['0.00-0.05', '0.05-1.00', '1.00-2.00']
    assert report['depth_setup']['cameras'] == ['workspace_camera']
    for d in ('depth', 'node'):
        v = report['overall'][d]
        assert v['tp'] + v['fn'] == report['positive_frames']
        if v['tp'] + v['fn']:
            lo, hi = v['recall_ci95']
            assert lo <= v['recall'] <= hi
        assert all(d in v for v in report['per_distance'].values())
    for f in report['frames']:
        # the node joins depth to its colour assessment: what depth raises, the node raises
        assert set(f['found']['depth']) <= set(f['found']['node']), f['seed']
        cams = f['depth']['cameras']
        assert set(cams) == {'workspace_camera'} and cams['workspace_camera']['reason'] == ''
    dark = [f for f in report['frames'] if f['lighting'] == 0.0]
    assert dark, 'the first band draws darkness'
    # darkness: the colour image is unusable (ERROR), depth still sees
    assert all(f['depth']['node_status'] == 2 for f in dark)
    md = (lunar_depth_eval / 'detect_eval.md').read_text()
    assert "Depth and the node's whole detector" in md and 'mj_geomDistance' in md


def test_the_distance_error_is_reported_against_the_simulators_truth(lunar_depth_eval):
    report = json.loads((lunar_depth_eval / 'detect_eval.json').read_text())
    present = [f for f in report['frames'] if f['person'] != 'absent']
    assert present and all(f['depth']['distance_truth'] is not None for f in present)
    assert all(f['depth']['distance_truth'] is None for f in report['frames']
               if f['person'] == 'absent')
    md = report['min_distance']
    assert md['frames_with_person'] == len(present)
    assert md['all']['n'] == md['frames_matched'] >= 1
    assert md['all']['median_abs'] >= 0.0 and md['all']['p95_abs'] >= md['all']['median_abs']
    for f in present:
        person_geom, robot_geom = f['depth']['truth_geoms']
        assert person_geom.startswith('astronaut') and robot_geom


def test_depth_does_not_change_with_the_light(lunar_depth_eval):
    report = json.loads((lunar_depth_eval / 'detect_eval.json').read_text())
    check = report['depth_light_check']
    assert check['frames'] == 1 and check['unchanged'] == 1
    assert check['checks'][0]['max_abs_diff_m'] == [0.0, 0.0]


def test_no_depth_keeps_the_colour_evaluation(tmp_path):
    out = tmp_path / 'colour'
    assert main(['--env', 'lunar_habitat', '--n', '2', '--seed', '900', '--no-depth', '--out',
                 str(out), '--quiet']) == 0
    report = json.loads((out / 'detect_eval.json').read_text())
    assert not {'depth', 'node'} & set(report['overall'])
    assert report['node_detector'] == 'fused' and 'min_distance' not in report
    assert all(f['depth'] is None for f in report['frames'])
