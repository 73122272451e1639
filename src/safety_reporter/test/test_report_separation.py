"""The safety report with speed and separation monitoring's verdict (report_builder)."""
import math

import pytest

from safety_reporter.report_builder import (OK, STALE, WARN, DecisionSnapshot, HazardsSnapshot,
                                            HazardView, ReportBuilder, SeparationSnapshot,
                                            TaskSnapshot, diagnostics)

PERSON = HazardView('human_enters_workspace', 1, 5, 0.2, 0.9)


@pytest.fixture
def builder():
    return ReportBuilder('lunar_habitat', 'imetro',
                         {'human_enters_workspace': 'Astronaut entered the workspace'}, 1.0)


def inputs(t, *found):
    return (HazardsSnapshot(t, 0, '', tuple(found)),
            DecisionSnapshot(t, 0, 'continue_task', False, 'all clear', 0.2, 0.32),
            TaskSnapshot(t, 'running', 'move_to_container', 3, 6, '', 'because', False))


def ssm(t, verdict='reduced', distance=1.42, approach=0.8, protective=1.10, scale=0.6):
    return SeparationSnapshot(t, True, verdict, distance, approach, protective, scale, 'why')


def report(builder, now, separation, *found):
    builder.separation = separation
    return builder.build(now, *inputs(now, *found))


def test_the_report_says_the_distance_the_approach_the_protective_distance_and_the_speed(
        builder):
    r = report(builder, 10.0, ssm(10.0), PERSON)
    assert r.level == WARN
    assert r.separation == ('person 1.42 m away, approaching at 0.8 m/s; protective distance '
                            '1.10 m; speed 60 %')
    assert r.summary.endswith(f'continuing with move_to_container; {r.separation}.')
    entry = [e for e in diagnostics(r, *inputs(10.0, PERSON))
             if e.name == 'safety: speed and separation']
    assert len(entry) == 1 and entry[0].level == WARN and entry[0].message == r.separation


def test_a_protective_stop_is_named(builder):
    r = report(builder, 10.0, ssm(10.0, 'stop', 0.9, 0.0, 1.33, 0.0), PERSON)
    assert r.separation == ('person 0.90 m away, not approaching; protective distance 1.33 m; '
                            'protective stop')


def test_full_speed_keeps_the_level_and_small_changes_do_not_make_a_new_report(builder):
    a = report(builder, 10.0, ssm(10.0, 'full', 2.51, 0.0, 1.82, 1.0))
    assert a.level == OK and a.separation.endswith('speed 100 %')
    b = report(builder, 10.1, ssm(10.1, 'full', 2.53, 0.0, 1.82, 1.0))
    assert a.summary != b.summary and a.content_key() == b.content_key()
    c = report(builder, 10.2, ssm(10.2, 'reduced', 1.62, 0.5, 1.62, 0.45))
    assert c.content_key() != b.content_key()


def test_without_monitoring_or_with_an_old_verdict_the_report_is_as_before(builder):
    plain = builder.build(10.0, *inputs(10.0))
    inactive = report(builder, 10.0, SeparationSnapshot(10.0, False, '', math.nan, 0.0,
                                                        math.nan, 1.0, 'no measured distance'))
    old = report(builder, 10.0, ssm(8.5))
    assert plain.summary == inactive.summary == old.summary == \
        'All clear: move_to_container (4/6).'
    assert inactive.separation == old.separation == ''


def test_a_stale_report_does_not_carry_the_verdict(builder):
    builder.separation = ssm(10.0)
    r = builder.build(10.0, None, *inputs(10.0)[1:])
    assert r.level == STALE and r.separation == ''
