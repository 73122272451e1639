import pytest

from safety_reporter.report_builder import (ERROR, OK, STALE, WARN, DecisionSnapshot,
                                            HazardsSnapshot, HazardView, ReportBuilder,
                                            TaskSnapshot)

ASTRONAUT = HazardView('human_enters_workspace', 1, 5, 0.2, 0.9)
LABELS = {'human_enters_workspace': 'Astronaut entered the workspace'}


@pytest.fixture
def builder():
    return ReportBuilder('lunar_habitat', 'imetro', LABELS, stale_after=1.0)


def hazards(t, *found, status=0, message=''):
    return HazardsSnapshot(t, status, message, tuple(found))


def decision(t, action='continue_task', status=0, explanation='all clear'):
    return DecisionSnapshot(t, status, action, action != 'continue_task', explanation, 0.2, 0.32)


def task(t, state='running', action='move_to_container', mitigation='', safe=False):
    return TaskSnapshot(t, state, action, 3, 6, mitigation, 'because', safe)


def test_all_clear_is_ok(builder):
    report = builder.build(10.0, hazards(10.0), decision(10.0), task(10.0))
    assert report.level == OK
    assert report.summary == 'All clear: move_to_container (4/6).'


def test_abort_report_says_what_was_seen_the_risk_and_what_was_done(builder):
    report = builder.build(10.0, hazards(10.0, ASTRONAUT), decision(10.0, 'abort_task'),
                           task(10.0, 'aborted', mitigation='abort_task', safe=True))
    assert report.level == WARN
    assert report.summary == ('Astronaut entered the workspace (risk 1×5/25 = 0.20): task '
                              'aborted, arm retreated to its safe pose. Waiting for the operator '
                              'before restarting.')
    assert 'restart' in report.operator_request
    assert report.mitigation == 'abort_task'


@pytest.mark.parametrize('ages, stale', [
    ((2.0, 0.0, 0.0), ('hazards',)),
    ((0.0, 1.5, 0.0), ('decision',)),
    ((0.0, 0.0, 3.0), ('task_status',)),
])
def test_old_inputs_make_the_report_stale(builder, ages, stale):
    now = 10.0
    report = builder.build(now, hazards(now - ages[0]), decision(now - ages[1]),
                           task(now - ages[2]))
    assert report.level == STALE and report.stale_inputs == stale


def test_missing_input_is_stale(builder):
    report = builder.build(10.0, None, decision(10.0), task(10.0))
    assert report.level == STALE and report.stale_inputs == ('hazards',)


def test_detector_error_is_an_error(builder):
    report = builder.build(10.0, hazards(10.0, status=2, message="unsupported encoding 'mono8'"),
                           decision(10.0, 'hold', status=1), task(10.0, 'holding'))
    assert report.level == ERROR and 'mono8' in report.summary


def test_changed_content_changes_the_key_but_confidence_does_not(builder):
    a = builder.build(10.0, hazards(10.0, ASTRONAUT), decision(10.0, 'abort_task'),
                      task(10.0, 'paused', mitigation='abort_task'))
    b = builder.build(10.5, hazards(10.5, HazardView('human_enters_workspace', 1, 5, 0.2, 0.7)),
                      decision(10.5, 'abort_task'), task(10.5, 'paused', mitigation='abort_task'))
    c = builder.build(11.0, hazards(11.0, ASTRONAUT), decision(11.0, 'abort_task'),
                      task(11.0, 'mitigating', mitigation='abort_task'))
    assert a.content_key() == b.content_key() != c.content_key()


def test_mitigator_reporting_stale_hazards_makes_the_report_stale(builder):
    report = builder.build(10.0, hazards(10.0), decision(10.0, 'hold', status=2),
                           task(10.0, 'holding'))
    assert report.level == STALE and report.stale_inputs == ('hazards',)


def test_automatic_operator_answers_are_marked_in_the_report(builder):
    status = TaskSnapshot(10.0, 'mitigating', 'lift_sample', 2, 6,
                          'ask_human_intervention_to_proceed', 'denied', False,
                          operator_question='The robot needs help', operator_answer='deny',
                          operator_automatic=True, operator_note='nobody can fetch it')
    fallen = HazardView('object_falls', 4, 2, 0.32, 1.0)
    report = builder.build(10.0, hazards(10.0, fallen),
                           decision(10.0, 'ask_human_intervention_to_proceed'), status)
    assert 'operator deny (answered automatically by the auto-answer policy: nobody can ' \
           'fetch it)' in report.summary


def test_waiting_for_the_operator_says_what_to_answer(builder):
    status = TaskSnapshot(10.0, 'waiting_for_operator', 'lift_sample', 2, 6,
                          'ask_human_intervention_to_proceed', 'asked', False,
                          operator_question='The robot needs help (...)')
    report = builder.build(10.0, hazards(10.0), decision(10.0, 'continue_task'), status)
    assert report.operator_request.startswith('Answer the robot') \
        and 'needs help' in report.operator_request


def test_diagnostics_have_one_status_per_component_with_matching_levels(builder):
    from safety_reporter.report_builder import diagnostics
    h, d = hazards(10.0, ASTRONAUT), decision(10.0, 'abort_task')
    t = task(10.0, 'paused', mitigation='abort_task')
    entries = {e.name: e for e in diagnostics(builder.build(10.0, h, d, t), h, d, t)}
    assert set(entries) == {'safety: overall', 'safety: hazard_detector',
                            'safety: risk_mitigator', 'safety: task_executor'}
    assert entries['safety: overall'].level == WARN
    assert entries['safety: hazard_detector'].values == (
        ('human_enters_workspace', 'risk 1×5/25 = 0.20'),)
    stale = builder.build(10.0, None, d, t)
    assert {e.name: e.level for e in diagnostics(stale, None, d, t)}[
        'safety: hazard_detector'] == STALE
