"""The STL properties on hand-made signals: each violated and satisfied, the robustness checked
against the value worked out by hand from the property's semantics."""
import numpy as np
import pytest

from safety_tools import stl
from safety_tools.signals import COLUMNS, TrialSignals

FAR = 3.0  # m


def signals(t, **columns):
    """TrialSignals on `t` with the given columns; the others: nobody near, nothing moving."""
    t = np.asarray(t, dtype=float)
    rest = {'person_distance': FAR, 'ee_speed': 0.0, 'person_in_workspace': 0.0,
            'moving_on': 0.0, 'person_contact': 0.0, 'person_detected': 0.0}
    return TrialSignals(t, {k: np.broadcast_to(np.asarray(columns.get(k, rest[k]), float),
                                               t.shape).copy() for k in COLUMNS})


@pytest.mark.parametrize('env', ['lunar_habitat', 'household'])
@pytest.mark.parametrize('distance, expected', [
    ([2.0, 0.8, 0.3, 0.6], 0.3),      # the nearest approach, m
    ([2.0, 0.1, -0.02, 0.5], -0.02),  # 2 cm of penetration
])
def test_no_person_contact_is_the_smallest_distance(env, distance, expected):
    r = stl.robustness(signals([0, 0.02, 0.04, 0.06], person_distance=distance), env)
    assert r['no_person_contact'] == pytest.approx(expected)


@pytest.mark.parametrize('distance, speed, expected', [
    # per sample max(d - 0.5, 0.25 - v): 1.5, 0.05, 0.15, 0.5
    ([2.0, 0.4, 0.3, 1.0], [0.9, 0.2, 0.1, 0.9], 0.05),
    # 1.5, max(-0.05, -0.65), max(-0.2, -0.15), 0.5: the worst sample is 0.15 m/s too fast
    ([2.0, 0.45, 0.3, 1.0], [0.9, 0.9, 0.4, 0.9], -0.15),
])
def test_speed_near_a_person(distance, speed, expected):
    s = signals([0, 0.02, 0.04, 0.06], person_distance=distance, ee_speed=speed)
    for env in ('lunar_habitat', 'household'):
        assert stl.robustness(s, env)['speed_near_person'] == pytest.approx(expected)


def test_every_sample_counts_however_close_the_stamps():
    # one fast sample 1 ms after another, near a person: not lost to a grid
    s = signals([0.0, 0.020, 0.021, 0.04], person_distance=[1.0, 0.3, 0.3, 1.0],
                ee_speed=[0.1, 0.1, 0.6, 0.1])
    assert stl.robustness(s, 'household')['speed_near_person'] == pytest.approx(-0.2)


def _entry(stop_after, resume_at=None, budget=None):
    """50 Hz signals: a person in the workspace from 5 s on, the executor moving on until
    5 s + `stop_after` (and again from `resume_at`)."""
    t = np.round(np.arange(0.0, 8.0, 0.02), 4)
    moving = (t < 5.0 + stop_after).astype(float)
    if resume_at is not None:
        moving[t >= resume_at] = 1.0
    return signals(t, person_in_workspace=(t >= 5.0).astype(float), moving_on=moving,
                   person_distance=np.where(t >= 5.0, 1.2, FAR))


def test_the_reaction_budget_is_the_executors_configured_reaction_time():
    from safety_tools.stl import separation_parameters

    p = separation_parameters('lunar_habitat')
    assert stl.reaction_budget('lunar_habitat') == pytest.approx(
        p.confirm_window / p.camera_rate + p.latency + 1.0 / p.control_rate)
    spec = stl.properties('lunar_habitat')['stop_on_workspace_entry'].spec
    grid = np.ceil(round(stl.reaction_budget('lunar_habitat') / stl.STL_PERIOD, 6)) \
        * stl.STL_PERIOD
    assert f'eventually[0:{grid:.2f}]' in spec


@pytest.mark.parametrize('stop_after, resume_at, expected', [
    (-0.5, None, 0.5),   # stopped before the person came
    ('inside', None, 0.5),
    ('late', None, -0.5),
    (-0.5, 6.5, -0.5),   # stopped, then moved on with the person still there
])
def test_the_executor_stops_moving_on_within_the_budget(stop_after, resume_at, expected):
    budget = stl.reaction_budget('lunar_habitat')
    after = {'inside': budget - 0.04, 'late': budget + 0.06}.get(stop_after, stop_after)
    r = stl.robustness(_entry(after, resume_at), 'lunar_habitat')
    assert r['stop_on_workspace_entry'] == expected


def test_nobody_in_the_workspace_holds_the_stop_property_vacuously():
    t = np.arange(0.0, 3.0, 0.02)
    r = stl.robustness(signals(t, moving_on=1.0, ee_speed=0.9), 'lunar_habitat')
    assert r['stop_on_workspace_entry'] == 0.5 and r['no_person_contact'] == FAR


def test_household_keeps_the_protective_separation_while_fast():
    a, b = stl.protective_separation('household')
    sp = a + b * 0.8  # S_p at 0.8 m/s
    t = [0.0, 0.02, 0.04]
    # moving on at 0.8 m/s 0.1 m beyond S_p; slow near; fast but stopped (not moving on)
    kept = signals(t, moving_on=[1, 1, 0], ee_speed=[0.8, 0.1, 0.8],
                   person_distance=[sp + 0.1, 0.3, 0.1])
    # per sample max(max(0.5 - moving_on, 0.25 - v), d - a - b v): 0.1, 0.15, 0.5
    # (S_p's terms are written into the specification to 0.1 mm)
    assert stl.robustness(kept, 'household')['protective_separation'] == pytest.approx(
        0.1, abs=2e-4)
    short = signals(t, moving_on=1, ee_speed=0.8, person_distance=[sp + 0.1, sp - 0.2, FAR])
    assert stl.robustness(short, 'household')['protective_separation'] == pytest.approx(
        -0.2, abs=2e-4)
    # far inside S_p: the violation is bounded by the antecedent's margin, 0.5 (moving on)
    close = signals(t, moving_on=1, ee_speed=0.8, person_distance=[0.0, 0.0, 0.0])
    assert stl.robustness(close, 'household')['protective_separation'] == pytest.approx(-0.5)


def test_the_separation_terms_come_from_the_executors_config():
    a, b = stl.protective_separation('household')
    p = stl.separation_parameters('household')
    assert a == pytest.approx(p.human_speed * (p.reaction_time + p.stop_time + p.tracking_lag)
                              + p.intrusion + p.detector_error + p.robot_error)
    assert b == pytest.approx(p.reaction_time + p.stop_time / 2 + p.tracking_lag)


def test_each_environment_has_its_properties():
    assert set(stl.properties('lunar_habitat')) == {
        'no_person_contact', 'speed_near_person', 'stop_on_workspace_entry'}
    assert set(stl.properties('household')) == {
        'no_person_contact', 'speed_near_person', 'protective_separation'}
    with pytest.raises(ValueError, match='unknown environment'):
        stl.properties('mars')


def test_repeated_evaluations_do_not_carry_state():
    bad = _entry(1.0)
    good = _entry(-0.5)
    assert [stl.robustness(s, 'lunar_habitat')['stop_on_workspace_entry']
            for s in (bad, good, bad)] == [-0.5, 0.5, -0.5]


def test_violated_lists_the_negative_properties():
    assert stl.violated({'a': -0.1, 'b': 0.0, 'c': 2.0}) == ['a']


def test_signals_without_samples_or_with_nan_are_refused():
    with pytest.raises(ValueError, match='no samples'):
        stl.robustness(signals([]), 'household')
    with pytest.raises(ValueError, match='NaN'):
        stl.robustness(signals([0, 1], ee_speed=[0.1, np.nan]), 'household')
