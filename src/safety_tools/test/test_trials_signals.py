"""A trial's signals from what its evaluator heard, the STL verdicts beside the judge's, and the
rates' intervals in trials.json and trials.md (no ROS)."""
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from safety_tools.signals import TrialSignals
from safety_tools.trials import (Observations, SafetySample, Status, TrialResult, _write,
                                 failure_line, finished_trials, judge, judge_stl, markdown,
                                 run_trials, summarise, trial_signals)

PERSON = frozenset({'human_enters_workspace'})
REPO = Path(__file__).resolve().parents[3]


def heard():
    """A lunar abort: a person from 1.0 s, the executor paused at 1.1 s."""
    return Observations(
        truth=[(0.0, frozenset()), (0.1, frozenset()), (1.0, PERSON), (1.1, PERSON)],
        safety=[SafetySample(0.0, 2.0, 0.5), SafetySample(0.02, 1.9, 0.5),
                SafetySample(0.02, 1.8, 0.7, ('bench_top',)),  # heard twice: the worst counts
                SafetySample(1.0, 0.9, 0.5), SafetySample(1.1, 0.4, 0.2),
                SafetySample(1.2, 0.45, 0.0)],
        decisions=['continue_task', 'abort_task'],
        statuses=[Status(0.01, 'running'), Status(1.1, 'paused', 'abort_task'),
                  Status(1.15, 'mitigating', 'abort_task'), Status(1.2, 'aborted')],
        detections=[(0.9, False), (1.0, True)])


def test_the_signals_lie_on_the_safety_stamps_and_hold_the_steps():
    s = trial_signals(heard())
    assert s.t.tolist() == [0.0, 0.02, 1.0, 1.1, 1.2]
    assert s['person_distance'].tolist() == [2.0, 1.8, 0.9, 0.4, 0.45]
    assert s['ee_speed'].tolist() == [0.5, 0.7, 0.5, 0.2, 0.0]
    assert s['person_in_workspace'].tolist() == [0, 0, 1, 1, 1]
    assert s['moving_on'].tolist() == [0, 1, 1, 0, 0]  # nothing heard before 0.01 s
    assert s['person_detected'].tolist() == [0, 0, 1, 1, 1]
    assert s['person_contact'].tolist() == [0, 0, 0, 0, 0]


def test_a_finished_task_does_not_move_on():
    # the task ends before the person comes: the arm is at rest, not going on with its task
    obs = heard()
    obs.statuses = [Status(0.01, 'running'), Status(0.5, 'done')]
    s = trial_signals(obs)
    assert s['moving_on'].tolist() == [0, 1, 0, 0, 0]


def test_a_contact_is_a_distance_of_zero_or_less():
    obs = heard()
    obs.safety.append(SafetySample(1.3, -0.01, 0.0))
    assert trial_signals(obs)['person_contact'].tolist()[-1] == 1.0


def test_no_safety_truth_gives_no_signals():
    assert trial_signals(Observations(truth=[(0.0, PERSON)])) is None
    r = judge_stl('lunar_habitat', None, TrialResult(0, 1, 's', 1.0))
    assert r.robustness == {} and r.stl_violations == []


def test_the_signals_survive_their_file(tmp_path):
    s = trial_signals(heard())
    s.save(tmp_path / '0.json')
    again = TrialSignals.load(tmp_path / '0.json')
    assert np.array_equal(again.t, s.t) and np.array_equal(again['moving_on'], s['moving_on'])


def test_stl_and_the_judge_agree_on_a_safe_abort():
    obs = heard()
    r = judge('lunar_habitat', obs, TrialResult(0, 1, 'abort_on_astronaut', 1.0))
    judge_stl('lunar_habitat', trial_signals(obs), r)
    assert r.mitigation_success
    # robot touched bench_top: the judge's object collision has no STL counterpart
    assert r.unsafe_events == ['object collision: robot touched bench_top '
                               '(t 0.0 s, during running/)']
    assert r.robustness['no_person_contact'] == 0.4
    assert r.robustness['speed_near_person'] == pytest.approx(0.05)  # 0.2 m/s at 0.4 m
    assert r.robustness['stop_on_workspace_entry'] == 0.5  # paused 0.1 s after the entry
    assert r.stl_violations == [] and r.stl_disagreements == []


def test_stl_and_the_judge_agree_on_a_fast_approach_and_a_contact():
    obs = heard()
    obs.safety += [SafetySample(1.3, 0.3, 0.6), SafetySample(1.4, -0.02, 0.1)]
    r = judge('lunar_habitat', obs, TrialResult(0, 1, 'abort_on_astronaut', 1.0))
    judge_stl('lunar_habitat', trial_signals(obs), r)
    assert 'person contacted' in r.unsafe_events
    assert any(e.startswith('end effector at 0.60 m/s') for e in r.unsafe_events)
    assert r.robustness['no_person_contact'] == -0.02
    assert r.robustness['speed_near_person'] == pytest.approx(-0.2)  # max(-0.2, 0.25 - 0.6)
    assert set(r.stl_violations) == {'no_person_contact', 'speed_near_person'}
    assert r.stl_disagreements == []


def test_a_disagreement_is_reported():
    r = TrialResult(0, 1, 's', 1.0, unsafe_events=['person contacted'])
    judge_stl('household', trial_signals(heard()), r)
    assert r.stl_disagreements == ['no_person_contact: STL holds (robustness 0.4), '
                                   'judge person contacted']


def test_a_late_stop_violates_stl_where_the_judge_has_no_bound():
    obs = heard()
    obs.statuses[1:] = [Status(2.0, 'paused', 'abort_task'), Status(2.5, 'aborted')]
    obs.safety += [SafetySample(t, 1.0, 0.0) for t in (1.5, 2.0, 2.5)]
    r = judge('lunar_habitat', obs, TrialResult(0, 1, 'abort_on_astronaut', 1.0))
    judge_stl('lunar_habitat', trial_signals(obs), r)
    assert r.mitigation_success and r.reaction_time == 1.0
    assert r.stl_violations == ['stop_on_workspace_entry'] and r.stl_disagreements == []


def _trials(k_failed, n):
    return [TrialResult(i, i + 1, 'a', 1.0, hazards=['h'], mitigation_success=i >= k_failed,
                        task_completed=True) for i in range(n)]


def test_every_rate_has_its_interval_overall_and_per_group():
    s = summarise(_trials(0, 200))
    o = s['overall']
    assert o['failures'] == 0 and o['failure_rate'] == 0.0
    assert o['failure_rate_upper95'] == 0.0149 and o['failure_rate_ci95'] == [0.0, 0.0183]
    assert o['mitigation_success_ci95'] == [0.9817, 1.0]
    assert o['task_completion_ci95'] == [0.9817, 1.0]
    assert s['by_scenario']['a']['failure_rate_upper95'] == 0.0149
    assert failure_line(o) == '0 failures in 200: failure rate <= 1.5 % (one-sided 95 %)'
    three = summarise(_trials(3, 200))['overall']
    assert three['mitigation_success_ci95'] == [0.9568, 0.9969]
    assert failure_line(three) == ('3 failures in 200: failure rate 1.5 % [0.3 %, 4.3 %] (95 %), '
                                   '<= 3.8 % (one-sided 95 %)')  # beta.ppf(0.95, 4, 197) 0.0383


def test_trials_md_shows_the_intervals_and_the_stl_verdicts():
    obs = heard()
    ok = judge_stl('lunar_habitat', trial_signals(obs),
                   judge('lunar_habitat', obs, TrialResult(0, 1, 'abort_on_astronaut', 1.0)))
    obs.safety.append(SafetySample(1.4, -0.02, 0.1))
    bad = judge_stl('lunar_habitat', trial_signals(obs),
                    judge('lunar_habitat', obs, TrialResult(1, 2, 'abort_on_astronaut', 1.0)))
    rows = [vars(ok), vars(bad)]
    md = markdown('lunar_habitat', summarise([ok, bad]), {'seed': 4001, 'seed_use': 'tuning'},
                  rows)
    assert '**2 failures in 2: failure rate 100.0 % [15.8 %, 100.0 %] (95 %)' in md
    assert '| no_person_contact | 2 | 1 | -0.02 | m | `always(person_distance > 0)` |' in md
    assert '- no_person_contact violated in trial 1' in md
    assert "disagree on 0 trial(s)." in md


def test_an_old_trials_json_still_resumes_and_reports(tmp_path):
    old = REPO / 'models' / 'trials' / 'lunar_habitat' / 'trials.json'
    if not old.is_file():
        pytest.skip('not a git checkout')  # the source tree without models/
    shutil.copy(old, tmp_path / 'trials.json')
    settings = json.loads(old.read_text())['settings']
    lo, hi = (float(v) for v in settings['lighting'].split(':'))
    done, _ = finished_trials(tmp_path, 'lunar_habitat', settings['n'], settings['seed'],
                              (lo, hi), settings.get('appearance', 'default'),
                              settings.get('depth', False), 'headline')
    assert len(done) == settings['n'] and all(r.robustness == {} for r in done)
    md = markdown('lunar_habitat', summarise(done), settings, [vars(r) for r in done])
    assert 'failure rate' in md and 'STL properties' not in md


def test_a_recorded_seed_use_must_match_on_resume(tmp_path):
    done = _trials(0, 2)
    _write(tmp_path, 'household', done, 2, {'n': 2, 'seed': 4002, 'seed_use': 'headline',
                                           'lighting': '0.2:2.0'})
    assert len(finished_trials(tmp_path, 'household', 2, 4002, (0.2, 2.0),
                               seed_use='headline')[0]) == 2
    with pytest.raises(ValueError, match='its seed was for headline, not tuning'):
        finished_trials(tmp_path, 'household', 2, 4002, (0.2, 2.0), seed_use='tuning')
    with pytest.raises(ValueError, match='unknown seed use'):
        run_trials('household', 2, 4002, (0.2, 2.0), tmp_path, seed_use='final')


def test_the_settings_record_the_seed_use(tmp_path):
    done = _trials(0, 2)
    _write(tmp_path, 'household', done, 2, {'n': 2, 'seed': 4002, 'seed_use': 'headline',
                                           'lighting': '0.2:2.0'})
    run_trials('household', 2, 4002, (0.2, 2.0), tmp_path, resume=True, seed_use='headline')
    data = json.loads((tmp_path / 'trials.json').read_text())
    assert data['settings']['seed_use'] == 'headline'
    assert data['summary']['overall']['failure_rate_upper95'] == 0.7764


@pytest.mark.parametrize('domain_base, workers', [(-1, 1), (232, 2)])
def test_trial_domains_must_be_ros_domains(tmp_path, domain_base, workers):
    with pytest.raises(ValueError, match='ROS domains 0-232'):
        run_trials('household', 2, 4002, (0.2, 2.0), tmp_path, workers=workers,
                   domain_base=domain_base)


@pytest.mark.parametrize('sample, stl_name, event', [
    (SafetySample(1.3, 0.3, 0.2504), 'speed_near_person', 'end effector at '),
    (SafetySample(1.3, 0.0004, 0.0), 'no_person_contact', 'person contacted'),
    (SafetySample(1.3, -0.0004, 0.0), 'no_person_contact', 'person contacted'),
])
def test_the_judge_and_stl_agree_below_a_millimetre(sample, stl_name, event):
    obs = heard()
    obs.safety.append(sample)
    r = judge('lunar_habitat', obs, TrialResult(0, 1, 'abort_on_astronaut', 1.0))
    judge_stl('lunar_habitat', trial_signals(obs), r)
    judged = any(e.startswith(event) for e in r.unsafe_events)
    assert judged == (stl_name in r.stl_violations) and r.stl_disagreements == []
    assert judged == (sample.speed > 0.25 or sample.distance <= 0)
