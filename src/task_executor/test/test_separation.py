"""Speed and separation monitoring (task_executor.separation) against hand-computed cases.

With the defaults:
  T_r = confirm_window / camera_rate + latency + 1 / control_rate = 3/10 + 0.033 + 1/50 = 0.353 s
  T_s = stop_time + tracking_lag = 0.1 + 0.085 = 0.185 s;  T_r + T_s = 0.538 s
  B(v_r) = v_r * (stop_time / 2 + tracking_lag) = v_r * 0.135
  C + Z_d + Z_r = 0.2 + 0.25 + 0.02 = 0.47 m
  S_p(v_r, v_h) = v_h * 0.538 + v_r * (0.353 + 0.135) + 0.47 = v_h * 0.538 + v_r * 0.488 + 0.47
so at v_h = 1.6 m/s: standing still S_p = 0.8608 + 0.47 = 1.3308 m, at full speed (1 m/s)
1.3308 + 0.488 = 1.8188 m.
"""
import math

import pytest

from task_executor.separation import (FULL, HOLD, REDUCED, STOP, SeparationMonitor,
                                      SeparationParameters)


@pytest.fixture
def monitor():
    return SeparationMonitor(SeparationParameters())


def still(monitor, distance, readings=3, start=0.0):
    """Feed a person standing at `distance` every 0.1 s; return the time of the last reading."""
    t = start
    for i in range(readings):
        t = start + 0.1 * i
        monitor.observe(t, distance)
    return t


def test_the_terms_from_the_parameters_that_define_them():
    p = SeparationParameters()
    assert p.reaction_time == pytest.approx(0.353)
    assert p.stopping_time == pytest.approx(0.185)
    assert p.stopping_distance(1.0) == pytest.approx(0.135)
    assert p.uncertainty == pytest.approx(0.47)
    assert p.protective_distance(0.0, 1.6) == pytest.approx(1.3308)
    assert p.protective_distance(1.0, 1.6) == pytest.approx(1.8188)
    # 60 Hz camera, k-of-n over 2 frames, 100 Hz loop: 2/60 + 0.033 + 0.01 = 0.07633 s
    fast = SeparationParameters(camera_rate=60.0, confirm_window=2, control_rate=100.0)
    assert fast.reaction_time == pytest.approx(2 / 60 + 0.043)


def test_human_speed_iso_13855_or_the_measured_approach():
    p = SeparationParameters()
    assert p.human_speed_at(0.6) == 1.6
    assert p.human_speed_at(0.4) == 2.0  # below 0.5 m
    assert p.human_speed_at(0.6, approach_speed=1.9) == 1.9
    assert p.human_speed_at(0.6, approach_speed=0.8) == 1.6


def test_full_speed_beyond_the_protective_distance_at_full_speed(monitor):
    t = still(monitor, 2.0)
    r = monitor.assess(t + 0.02)
    assert (r.kind, r.speed_scale) == (FULL, 1.0)
    assert r.protective_distance == pytest.approx(1.8188)
    assert r.reason == ('person 2.00 m away, not approaching; protective distance at full '
                        'speed 1.82 m; speed 100 %')


def test_reduced_speed_keeps_the_separation_at_the_protective_distance(monitor):
    t = still(monitor, 1.5)
    r = monitor.assess(t + 0.02)
    # v_r = (1.5 - 0.8608 - 0.47) / 0.488 = 0.1692 / 0.488 = 0.34672 m/s of 1 m/s
    assert r.kind == REDUCED
    assert r.speed_scale == pytest.approx(0.1692 / 0.488)
    assert r.protective_distance == pytest.approx(1.5)
    assert r.reason.endswith('protective distance 1.50 m; speed 35 %')


def test_a_protective_stop_when_standing_still_cannot_keep_the_separation(monitor):
    t = still(monitor, 1.3, readings=4)  # < 1.3308 m; seen from the first reading on, so
    # the appearance inside S_p has been tracked by three more
    r = monitor.assess(t + 0.02)
    assert (r.kind, r.speed_scale) == (STOP, 0.0)
    assert 'protective distance standing still 1.33 m: protective stop' in r.reason


def test_a_measured_approach_faster_than_1_6_m_s_counts(monitor):
    for t, d in ((0.0, 2.5), (0.1, 2.25), (0.2, 2.0)):
        monitor.observe(t, d)
    r = monitor.assess(0.22)
    # approach (2.5 - 2.0) / 0.2 = 2.5 m/s; S_p(0) = 2.5 * 0.538 + 0.47 = 1.815 m;
    # v_r = (2.0 - 1.815) / 0.488 = 0.37910 m/s
    assert r.approach_speed == pytest.approx(2.5)
    assert r.kind == REDUCED
    assert r.speed_scale == pytest.approx(0.185 / 0.488)
    assert r.reason.startswith('person 2.00 m away, approaching at 2.50 m/s; ')
    assert r.reason.endswith('speed 38 %')


def test_nobody_in_view_is_full_speed(monitor):
    monitor.observe(0.0, None)
    r = monitor.assess(0.05)
    assert (r.kind, r.speed_scale, r.reason) == (FULL, 1.0, 'no person in view; full speed')


@pytest.mark.parametrize('bad', [math.nan, math.inf, -math.inf])
def test_a_distance_that_is_not_finite_holds(monitor, bad):
    still(monitor, 3.0)
    monitor.observe(0.3, bad)
    r = monitor.assess(0.32)
    assert (r.kind, r.speed_scale) == (HOLD, 0.0)
    assert f'person distance is {bad}' in r.reason


def test_a_missing_distance_stream_holds(monitor):
    assert monitor.assess(0.0).kind == HOLD  # nothing yet
    assert monitor.assess(0.0).reason == 'no person distance yet; holding'
    monitor.observe(1.0, None)
    assert monitor.assess(1.29).kind == FULL  # still fresh
    r = monitor.assess(1.31)
    assert (r.kind, r.speed_scale) == (HOLD, 0.0)
    assert r.reason == 'no person distance for 0.31 s; holding'


def test_a_distance_jumping_away_faster_than_a_person_counts_the_nearer_one(monitor):
    still(monitor, 1.5, readings=2)  # 0.0 s, 0.1 s
    monitor.observe(0.2, 3.0)  # 1.5 m in 0.1 s; a person and two errors: 2.0 * 0.1 + 2 * 0.25
    r = monitor.assess(0.22)
    assert r.kind == REDUCED and r.separation == 1.5
    assert r.speed_scale == pytest.approx(0.1692 / 0.488)
    assert r.reason.startswith('person distance jumped from 1.50 m to 3.00 m in 0.10 s (a '
                               'person covers at most 0.70 m); counting 1.50 m')
    monitor.observe(0.3, 3.0)  # a second reading agrees: believed
    r = monitor.assess(0.32)
    assert (r.kind, r.separation) == (FULL, 3.0)


def test_a_distance_jumping_nearer_counts_at_once(monitor):
    still(monitor, 3.0, readings=2)
    monitor.observe(0.2, 1.2)
    r = monitor.assess(0.22)
    assert (r.kind, r.separation) == (STOP, 1.2)
    assert 'jumped from 3.00 m to 1.20 m' in r.reason


def test_a_person_appearing_inside_the_protective_distance_stops_until_tracked(monitor):
    monitor.observe(0.0, None)
    assert monitor.assess(0.02).speed_scale == 1.0
    monitor.observe(0.1, 1.6)  # inside S_p at full speed (1.8188 m), out of nowhere
    r = monitor.assess(0.12)
    assert (r.kind, r.speed_scale) == (STOP, 0.0)
    assert 'appeared inside the protective distance (1.33 m standing still)' in r.reason
    assert 'until 3 more readings track them' in r.reason
    for t in (0.2, 0.3):
        monitor.observe(t, 1.6)
        assert monitor.assess(t + 0.02).kind == STOP
    monitor.observe(0.4, 1.6)
    r = monitor.assess(0.42)
    # tracked: v_r = (1.6 - 1.3308) / 0.488 = 0.55164 m/s
    assert r.kind == REDUCED and r.speed_scale == pytest.approx(0.2692 / 0.488)


def test_a_person_first_seen_far_away_is_no_surprise(monitor):
    monitor.observe(0.0, None)
    monitor.assess(0.02)
    monitor.observe(0.1, 2.5)
    assert monitor.assess(0.12).kind == FULL


@pytest.mark.parametrize('name, value', [('confirm_window', 0), ('human_speed', -1.0),
                                         ('camera_rate', 0.0), ('detector_error', 3.0),
                                         ('confirm_window', 2.5)])
def test_parameters_out_of_range_are_refused(name, value):
    with pytest.raises(ValueError, match=name):
        SeparationParameters(**{name: value})
