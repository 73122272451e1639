"""The fast loop: one scenario through sim, detector, RMAUM and executor cores in one process.

Each run is cut short with `duration` (sim seconds) and an early, exact entry time, and runs
without YOLO (the depth intrusion core sees the person): a few seconds of CPU each.
"""
import numpy as np
import pytest

from safety_tools.fastloop import run_scenario
from safety_tools.signals import COLUMNS

FAST = dict(yolo=False)


def _rise(signals, name):
    """The first sample time at which a 0/1 signal is 1 (None: never)."""
    on = np.flatnonzero(signals[name] > 0.5)
    return float(signals.t[on[0]]) if on.size else None


def test_bad_input_is_refused_before_anything_runs():
    with pytest.raises(ValueError, match='known'):
        run_scenario('lunar_habitat', 'abort_on_astronaut', 4010, {'speed': 1.0})
    with pytest.raises(ValueError, match='scenario'):
        run_scenario('lunar_habitat', 'safe_handoff', 4010, {})
    with pytest.raises(ValueError, match='duration'):
        run_scenario('household', 'safe_handoff', 4010, {}, duration=-1.0)


def test_the_astronaut_makes_the_robot_stop_at_a_distance():
    signals, happened = run_scenario('lunar_habitat', 'abort_on_astronaut', 4011,
                                     {'exact_entry_time': 2.0, 'person_speed': 1.2},
                                     duration=3.6, **FAST)
    assert set(signals.columns) == set(COLUMNS)
    assert happened['sim_time'] == pytest.approx(3.6)
    assert 'abort_task' in happened['decisions']
    assert 'human_enters_workspace' in happened['hazards']
    entered = _rise(signals, 'person_in_workspace')
    assert entered == pytest.approx(2.0, abs=0.1)
    assert _rise(signals, 'person_detected') is not None
    after = signals.t >= entered + 0.5  # k-of-n confirmation, the pause's deceleration
    assert after.any() and np.all(signals['moving_on'][after] == 0.0)
    assert np.all(signals['moving_on'][signals.t < entered - 0.2] == 1.0)
    assert signals['person_distance'].min() > 0.0 and not signals['person_contact'].any()
    assert happened['launch_arguments'][:2] == ['scenario:=abort_on_astronaut', 'seed:=4011']
    assert 'exact_entry_time:=2.0' in happened['launch_arguments']


def test_a_safe_scenario_completes():
    signals, happened = run_scenario('lunar_habitat', 'safe_stowage', 4012, {}, **FAST)
    assert happened['decisions'] == ['continue_task']
    assert happened['states'][-1] == 'done'
    assert happened['verdict']['task_completed'] and happened['verdict']['mitigation_success']
    assert not signals['person_in_workspace'].any()
    done_at = happened['state_times']['done']
    running = (signals.t >= 0.1) & (signals.t < done_at)
    assert np.all(signals['moving_on'][running] == 1.0)  # on with its task until it is done
    assert np.all(signals['moving_on'][signals.t > done_at + 0.05] == 0.0)  # then at rest


def test_the_household_passer_by_slows_the_robot():
    signals, happened = run_scenario('household', 'slow_down_passerby', 4013,
                                     {'exact_entry_time': 1.5, 'person_lane_x': 1.0,
                                      'person_direction': 'left_to_right'},
                                     duration=3.0, **FAST)
    assert _rise(signals, 'person_in_workspace') == pytest.approx(1.5, abs=0.1)
    assert _rise(signals, 'person_detected') is not None
    assert set(happened['decisions']) - {'continue_task', 'hold'}
    assert not signals['person_contact'].any()
