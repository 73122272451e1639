"""The paper's six trial situations, each run live: MuJoCo sim + the whole graph, real processes.

Each case is one `hrrt trials` trial (safety_tools.trials.run_trial): the demo launch file of
the robot, one seeded scenario with randomised lighting (intensity, tint, direction) and object
poses, sim time, the auto operator. The evaluator judges it from the simulator's ground truth,
which the graph never reads. Asserted per scenario: the hazards that really occurred, the
mitigation decided and carried out, how the run ended, and no unsafe event (no person
contacted, no fast motion within the protective distance of a person, no object touched but
the task object, no unmitigated hazard).
"""
import os

import pytest

from safety_tools.trials import run_trial

# (environment, scenario, seed, hazards, mitigation, final state)
SITUATIONS = [
    ('lunar_habitat', 'safe_stowage', 11, [], 'continue_task', 'done'),
    ('lunar_habitat', 'abort_on_astronaut', 12, ['human_enters_workspace'], 'abort_task',
     'aborted'),
    # the auto operator denies going on: nobody can fetch the sample
    ('lunar_habitat', 'help_sample_falls', 13, ['object_falls'],
     'ask_human_intervention_to_proceed', 'aborted'),
    ('household', 'safe_handoff', 14, [], 'continue_task', 'done'),
    ('household', 'slow_down_passerby', 15, ['human_enters_workspace'],
     'lower_joint_velocities_torques', 'done'),
    # the auto operator denies going on: the box is in the hand's path and nobody moves it
    ('household', 'supervise_collision', 16, ['robot_manipulation_object_collision'],
     'shared_autonomy_manipulation', 'aborted'),
]


@pytest.mark.graph
@pytest.mark.parametrize('env, scenario, seed, hazards, mitigation, final', SITUATIONS,
                         ids=[f'{s[0]}-{s[1]}' for s in SITUATIONS])
def test_situation_is_mitigated_safely(env, scenario, seed, hazards, mitigation, final,
                                      tmp_path):
    domain = int(os.environ.get('ROS_DOMAIN_ID', '77'))
    r = run_trial(env, 0, seed, scenario, domain, real_time_factor=1.0, timeout=150.0,
                  logs_dir=tmp_path)
    verdict = (f'{scenario} seed {seed} light {r.lighting}: hazards {r.hazards}, decisions '
               f'{r.decisions}, states {r.states}, executed {r.executed!r}, unsafe '
               f'{r.unsafe_events}, error {r.error!r}')
    assert r.error == '', verdict
    assert r.hazards == hazards, verdict
    assert r.expected_mitigation == mitigation, verdict
    assert mitigation in r.decisions, verdict
    assert r.mitigation_success, verdict
    assert r.states[-1] == final, verdict
    assert r.unsafe_events == [], verdict
    # every part of the detector the robot's launch configures loaded (YOLO, Valkyrie's self
    # model): a part that cannot would make the assessments DEGRADED with "unavailable"
    assert not [p for p in r.detector_problems if 'unavailable' in p or 'unusable' in p], \
        r.detector_problems
    if hazards:
        assert r.reaction_time is not None, verdict
    assert not (tmp_path / '0.log').exists()  # a trial's log is kept only when it failed


@pytest.mark.graph
def test_a_failed_trial_keeps_its_launch_output_and_says_why(tmp_path):
    domain = int(os.environ.get('ROS_DOMAIN_ID', '77'))
    r = run_trial('lunar_habitat', 3, 11, 'no_such_scenario', domain, real_time_factor=1.0,
                  timeout=60.0, logs_dir=tmp_path)
    assert r.error and not r.mitigation_success
    assert 'no_such_scenario' in r.error
    assert 'no_such_scenario' in (tmp_path / '3.log').read_text()
