"""Time and separation from a run's signals: task time, the separation at workspace entry."""
import json

import numpy as np
import pytest

from safety_tools import trials_figures
from safety_tools.signals import TrialSignals
from safety_tools.stl import protective_separation


def signals(entry_at=None, distance=1.2, speed=0.4, stop_at=6.0):
    t = np.round(np.arange(0.0, 10.0, 0.02), 3)
    inside = (t >= entry_at) if entry_at is not None else np.zeros_like(t, bool)
    return TrialSignals(t, {
        'person_distance': np.where(inside, distance, 2.0),
        'ee_speed': np.full_like(t, speed), 'person_in_workspace': inside.astype(float),
        'moving_on': (t < stop_at).astype(float), 'person_contact': np.zeros_like(t),
        'person_detected': inside.astype(float)})


def test_task_time_is_the_last_sample_that_went_on():
    assert trials_figures.task_time(signals(stop_at=6.0)) == pytest.approx(5.98)
    assert trials_figures.task_time(signals(stop_at=-1.0)) is None


def test_the_separation_at_entry_against_the_protective_distance():
    got = trials_figures.entry(signals(entry_at=4.0, distance=1.2, speed=0.4), (1.5, 0.7))
    assert got['t'] == pytest.approx(4.0) and got['distance'] == 1.2
    assert got['protective_distance'] == pytest.approx(1.5 + 0.7 * 0.4)
    assert got['margin'] == pytest.approx(1.2 - 1.78)
    assert trials_figures.entry(signals(), (1.5, 0.7)) is None


def test_a_run_is_summarised_per_scenario_and_plotted(tmp_path):
    (tmp_path / 'signals').mkdir()
    rows = []
    for i, (scenario, entry_at, distance) in enumerate(
            [('abort_on_astronaut', 4.0, 3.0), ('abort_on_astronaut', 5.0, 0.9),
             ('safe_stowage', None, 2.0)]):
        signals(entry_at, distance).save(tmp_path / 'signals' / f'{i}.json')
        rows.append({'index': i, 'scenario': scenario, 'min_person_distance': distance})
    rows.append({'index': 3, 'scenario': 'safe_stowage', 'min_person_distance': 2.0})  # no file
    a = trials_figures.analyse(tmp_path, 'lunar_habitat', rows)
    sp = protective_separation('lunar_habitat')
    assert a['trials_with_signals'] == 3 and a['trials_without_signals'] == 1
    assert a['entries'] == 2 and a['entry_margin']['inside_protective_distance'] == 1
    assert a['entry_margin']['min_m'] == pytest.approx(0.9 - (sp[0] + sp[1] * 0.4), abs=1e-3)
    assert a['task_time_by_scenario']['safe_stowage'] == {'n': 1, 'median_s': 5.98,
                                                          'max_s': 5.98}
    text = '\n'.join(trials_figures.markdown(a))
    assert '(1 without signals left out)' in text and '1 entered inside S_p' in text
    assert trials_figures.plot(tmp_path, 'lunar_habitat', a) == tmp_path / 'trials.png'
    assert (tmp_path / 'trials.png').stat().st_size > 1000
    json.dumps(a)  # goes into trials.json as it is
