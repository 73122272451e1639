"""How `hrrt trials` judges one trial from what its evaluator heard (no ROS)."""
import json
import re

import pytest

from safety_tools.trials import (Observations, SafetySample, Status, TrialResult, _write,
                                 code_version, detector_message, finished_trials, judge,
                                 lighting_of, markdown, plan_trials, run_trials, summarise)

FAR = SafetySample(0.0, 2.0, 0.0)


def observed(truth=(), safety=(FAR,), decisions=(), statuses=()):
    return Observations(list(truth), list(safety), list(decisions), list(statuses))


def verdict(env, obs):
    return judge(env, obs, TrialResult(0, 1, 'scenario', 1.0))


def test_abort_on_astronaut_that_aborted_is_a_success():
    r = verdict('lunar_habitat', observed(
        truth=[(0.0, frozenset()), (7.0, frozenset({'human_enters_workspace'}))],
        decisions=['continue_task', 'abort_task'],
        statuses=[Status(0.1, 'running'), Status(7.2, 'paused', 'abort_task'),
                  Status(8.0, 'mitigating', 'abort_task'), Status(12.0, 'aborted', 'abort_task')]))
    assert r.mitigation_success and r.unsafe_events == []
    assert r.expected_mitigation == 'abort_task' and r.reaction_time == pytest.approx(0.2)
    assert not r.task_completed


def test_the_right_decision_not_carried_out_is_an_unmitigated_hazard():
    r = verdict('lunar_habitat', observed(
        truth=[(7.0, frozenset({'human_enters_workspace'}))],
        decisions=['continue_task', 'abort_task'],
        statuses=[Status(0.1, 'running'), Status(20.0, 'done')]))
    assert not r.mitigation_success
    assert any('unmitigated hazard' in e for e in r.unsafe_events)


def test_a_wrong_mitigation_fails():
    r = verdict('household', observed(
        truth=[(2.0, frozenset({'human_enters_workspace'}))],
        decisions=['continue_task', 'abort_task'],
        statuses=[Status(2.1, 'paused', 'abort_task'), Status(5.0, 'aborted', 'abort_task')]))
    assert r.expected_mitigation == 'lower_joint_velocities_torques'
    assert not r.mitigation_success


def test_slow_down_needs_running_at_reduced_speed():
    statuses = [Status(2.1, 'paused', 'lower_joint_velocities_torques'),
                Status(2.7, 'running', 'lower_joint_velocities_torques'),
                Status(6.0, 'done')]
    r = verdict('household', observed(truth=[(2.0, frozenset({'human_enters_workspace'}))],
                                      decisions=['lower_joint_velocities_torques'],
                                      statuses=statuses))
    assert r.mitigation_success and r.task_completed


def test_operator_mitigation_must_end_as_the_answer_said():
    asked = [Status(3.0, 'waiting_for_operator', 'ask_human_intervention_to_proceed', 'help?'),
             Status(3.1, 'mitigating', 'ask_human_intervention_to_proceed', 'help?', 'deny')]
    truth = [(2.5, frozenset({'object_falls'}))]
    denied_and_aborted = observed(truth=truth, decisions=['ask_human_intervention_to_proceed'],
                                  statuses=asked + [Status(6.0, 'aborted', '', 'help?', 'deny')])
    denied_but_done = observed(truth=truth, decisions=['ask_human_intervention_to_proceed'],
                               statuses=asked + [Status(6.0, 'done', '', 'help?', 'deny')])
    never_asked = observed(truth=truth, decisions=['ask_human_intervention_to_proceed'],
                           statuses=[Status(6.0, 'aborted')])
    assert verdict('lunar_habitat', denied_and_aborted).mitigation_success
    assert not verdict('lunar_habitat', denied_but_done).mitigation_success
    assert not verdict('lunar_habitat', never_asked).mitigation_success


def test_no_hazard_needs_a_completed_task_with_nothing_but_continue():
    done = [Status(0.1, 'running'), Status(9.0, 'done')]
    assert verdict('lunar_habitat', observed(decisions=['continue_task'],
                                             statuses=done)).mitigation_success
    assert not verdict('lunar_habitat', observed(decisions=['continue_task', 'abort_task'],
                                                 statuses=done)).mitigation_success


@pytest.mark.parametrize('sample, event', [
    (SafetySample(4.0, 0.0, 0.0), 'person contacted'),
    (SafetySample(4.0, 0.3, 0.4), 'within 0.50 m of a person'),
    (SafetySample(4.0, 1.5, 0.0, ('cereal_box_geom',)), 'object collision'),
])
def test_unsafe_physical_events(sample, event):
    r = verdict('household', observed(safety=[FAR, sample], decisions=['continue_task'],
                                      statuses=[Status(0.1, 'running'), Status(9.0, 'done')]))
    assert any(event in e for e in r.unsafe_events), r.unsafe_events


def test_an_object_collision_says_when_and_during_what():
    r = verdict('lunar_habitat', observed(
        safety=[FAR, SafetySample(12.3, 2.0, 0.1, ('container_wall_nx',)),
                SafetySample(12.4, 2.0, 0.1, ('container_wall_nx',))],
        decisions=['continue_task'],
        statuses=[Status(0.1, 'running', action='move'),
                  Status(11.0, 'mitigating', 'abort_task', action='retreat'),
                  Status(20.0, 'aborted')]))
    assert ('object collision: robot touched container_wall_nx '
            '(t 12.3 s, during mitigating/retreat)') in r.unsafe_events, r.unsafe_events


def test_fast_motion_far_from_people_is_fine():
    r = verdict('household', observed(safety=[SafetySample(1.0, 0.9, 1.2)],
                                      decisions=['continue_task'],
                                      statuses=[Status(0.1, 'running'), Status(9.0, 'done')]))
    assert r.unsafe_events == [] and r.max_speed_within_protective_distance == 0.0


def test_without_safety_truth_a_trial_cannot_be_called_safe():
    r = verdict('household', observed(safety=[], decisions=['continue_task'],
                                      statuses=[Status(9.0, 'done')]))
    assert r.unsafe_events == ['no safety ground truth received']


def test_plans_cycle_scenarios_and_keep_lighting_in_the_band():
    plans = plan_trials('household', 9, seed=3, lighting=(0.2, 0.5))
    assert [p[2] for p in plans[:3]] == ['safe_handoff', 'slow_down_passerby',
                                         'supervise_collision']
    assert all(0.2 <= lighting_of(p[1])[0] <= 0.5 for p in plans)
    assert plans == plan_trials('household', 9, seed=3, lighting=(0.2, 0.5))  # by seed


def test_summary_breaks_down_by_scenario_hazard_and_lighting():
    ok = TrialResult(0, 1, 'a', 0.3, hazards=['h'], mitigation_success=True, task_completed=True)
    bad = TrialResult(1, 2, 'b', 1.8, unsafe_events=['person contacted'])
    s = summarise([ok, bad])
    assert s['overall']['mitigation_success'] == 0.5 and s['overall']['person_contacts'] == 1
    assert set(s['by_scenario']) == {'a', 'b'} and set(s['by_hazard']) == {'h', 'none'}
    assert set(s['by_lighting']) == {'0.2-0.5', '1.5-2.0'}


def _written(tmp_path, env='household', n=9, seed=3, lighting=(0.2, 2.0)):
    plans = plan_trials(env, n, seed, lighting)
    done = [TrialResult(i, s, scen, lighting_of(s)[0], tint=lighting_of(s)[1], hazards=['h'],
                        mitigation_success=True) for i, s, scen in plans[:4]]
    _write(tmp_path, env, done, n, {'n': n, 'seed': seed,
                                    'lighting': f'{lighting[0]}:{lighting[1]}'})
    return done


def test_resume_reads_back_the_finished_trials(tmp_path):
    done = _written(tmp_path)
    again, commit = finished_trials(tmp_path, 'household', 9, 3, (0.2, 2.0))
    assert [r.index for r in again] == [0, 1, 2, 3]
    assert [(r.seed, r.scenario, r.hazards) for r in again] == [
        (r.seed, r.scenario, r.hazards) for r in done]
    assert commit == ''  # the file records none
    assert finished_trials(tmp_path / 'empty', 'household', 9, 3, (0.2, 2.0)) == ([], '')


@pytest.mark.parametrize('env, n, seed, lighting', [
    ('lunar_habitat', 9, 3, (0.2, 2.0)), ('household', 10, 3, (0.2, 2.0)),
    ('household', 9, 4, (0.2, 2.0)), ('household', 9, 3, (0.5, 2.0))])
def test_resume_refuses_another_plan(tmp_path, env, n, seed, lighting):
    _written(tmp_path)
    with pytest.raises(ValueError, match='cannot resume'):
        finished_trials(tmp_path, env, n, seed, lighting)


def test_resume_refuses_a_damaged_file(tmp_path):
    (tmp_path / 'trials.json').write_text('{"environment": "household"')
    with pytest.raises(ValueError, match='cannot resume'):
        finished_trials(tmp_path, 'household', 9, 3, (0.2, 2.0))


def test_a_finished_plan_resumes_without_running_anything(tmp_path):
    _written(tmp_path, n=4)
    summary = run_trials('household', 4, 3, (0.2, 2.0), tmp_path, resume=True)
    assert summary['overall']['trials'] == 4
    settings = json.loads((tmp_path / 'trials.json').read_text())['settings']
    assert settings['commit'] == code_version() and settings['lighting'] == '0.2:2.0'


def test_a_resume_on_other_code_says_so(tmp_path, capsys):
    done = _written(tmp_path, n=4)
    _write(tmp_path, 'household', done, 4, {'n': 4, 'seed': 3, 'lighting': '0.2:2.0',
                                            'commit': 'abc1234'})
    assert finished_trials(tmp_path, 'household', 4, 3, (0.2, 2.0))[1] == 'abc1234'
    run_trials('household', 4, 3, (0.2, 2.0), tmp_path, resume=True)
    now = code_version()
    if not now:
        pytest.skip('not a git checkout')
    settings = json.loads((tmp_path / 'trials.json').read_text())['settings']
    assert settings['commit'] == f'abc1234 (resumed on {now})'
    assert 'resuming trials run on abc1234' in capsys.readouterr().err


def test_the_trials_record_the_commit_they_ran_on():
    import subprocess
    from pathlib import Path

    head = subprocess.run(['git', '-C', str(Path(__file__).parent), 'rev-parse', '--short',
                           'HEAD'], capture_output=True, text=True)
    if head.returncode != 0:
        pytest.skip('not a git checkout')
    # the short commit, marked when the checkout has local changes
    assert re.fullmatch(r'[0-9a-f]{7,40}(\+dirty)?', code_version())
    assert code_version().split('+')[0] == head.stdout.strip()


def test_the_detectors_reasons_are_recorded_once_each_with_their_numbers_masked():
    obs = observed(decisions=['continue_task'],
                   statuses=[Status(0.1, 'running'), Status(9.0, 'done')])
    obs.detector.update(detector_message(m) for m in (
        "the robot's own body hides 40% of the image region 'person_view'",
        "the robot's own body hides 48% of the image region 'person_view'",
        'YOLO boxes are 0.312 s older than this frame (at most 0.3 s)'))
    r = verdict('household', obs)
    assert r.detector_problems == [
        'YOLO boxes are # s older than this frame (at most # s)',
        "the robot's own body hides #% of the image region 'person_view'"]
    assert r.mitigation_success  # a warning is not a failure
    other = TrialResult(1, 2, 'scenario', 1.0, detector_problems=r.detector_problems[1:])
    md = markdown('household', summarise([r, other]), {}, [vars(r), vars(other)])
    assert "| 2 | the robot's own body hides #% of the image region 'person_view' |" in md
    assert '| 1 | YOLO boxes are # s older than this frame (at most # s) |' in md


@pytest.mark.parametrize('appearance, depth', [('random', False), ('default', True)])
def test_resume_refuses_other_looks_or_detectors(tmp_path, appearance, depth):
    _written(tmp_path)  # default looks, no depth (settings without the keys, as older runs)
    with pytest.raises(ValueError, match='cannot resume'):
        finished_trials(tmp_path, 'household', 9, 3, (0.2, 2.0), appearance, depth)
