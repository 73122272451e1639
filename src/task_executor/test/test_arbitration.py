import pytest

from task_executor.arbitration import (ABORT, APPROVE, ASK_HELP, CONTINUE, DENY, KIND_HELP,
                                       KIND_SUPERVISION, KIND_TAKE_OVER, SLOW_DOWN, TAKE_OVER,
                                       Arbiter, DecisionView, State, operator_kind)


def decision(action, stamp, ok=True):
    return DecisionView(action=action, mitigate=action not in (CONTINUE,), ok=ok, stamp=stamp)


@pytest.fixture
def arbiter():
    return Arbiter(action_count=3, stale_timeout=0.3, pause_dwell=0.0)


def tick(arbiter, now, d, stopped=True, reached=False, safe=False):
    return arbiter.tick(now, d, stopped, reached, safe)


def test_waits_for_a_fresh_safe_decision_before_moving(arbiter):
    assert tick(arbiter, 1.0, None).target is None
    assert arbiter.state == State.IDLE
    assert tick(arbiter, 1.0, decision(CONTINUE, 0.0)).target is None  # 1 s old: stale
    assert tick(arbiter, 1.0, decision(CONTINUE, 0.95)).target == 'task'
    assert arbiter.state == State.RUNNING


def test_abort_pauses_first_then_retreats_then_ends(arbiter):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    request = tick(arbiter, 2.0, decision(ABORT, 2.0), stopped=False)
    assert request.target is None and arbiter.state == State.PAUSED
    assert tick(arbiter, 2.1, decision(ABORT, 2.1), stopped=False).target is None
    request = tick(arbiter, 2.2, decision(ABORT, 2.2), stopped=True)
    assert request.target == 'safe_pose' and arbiter.state == State.MITIGATING
    tick(arbiter, 5.0, decision(ABORT, 5.0), safe=True)
    assert arbiter.state == State.ABORTED and arbiter.is_terminal
    # an abort is final, even when the hazard clears
    assert tick(arbiter, 6.0, decision(CONTINUE, 6.0)).target is None
    assert arbiter.state == State.ABORTED


def test_pause_stays_still_for_the_dwell_before_mitigating():
    arbiter = Arbiter(action_count=3, stale_timeout=0.3, pause_dwell=0.5)
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    tick(arbiter, 2.0, decision(ABORT, 2.0), stopped=False)
    tick(arbiter, 2.1, decision(ABORT, 2.1), stopped=True)
    assert tick(arbiter, 2.5, decision(ABORT, 2.5)).target is None
    assert arbiter.state == State.PAUSED
    assert tick(arbiter, 2.65, decision(ABORT, 2.65)).target == 'safe_pose'


def test_stale_decision_holds_and_only_a_newer_one_resumes(arbiter):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    last = decision(CONTINUE, 1.0)
    assert tick(arbiter, 1.5, last).target is None
    assert arbiter.state == State.HOLDING and '0.50 s old' in arbiter.reason
    # the same old decision, even if it were re-stamped no later than the hold, cannot resume
    assert tick(arbiter, 1.5, decision(CONTINUE, 1.5)).target is None
    assert tick(arbiter, 1.6, decision(CONTINUE, 1.55)).target == 'task'
    assert arbiter.state == State.RUNNING


def test_fault_decision_holds(arbiter):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    tick(arbiter, 1.1, DecisionView('hold', True, False, 1.1, 'RMAUM unavailable'))
    assert arbiter.state == State.HOLDING and 'RMAUM unavailable' in arbiter.reason


def test_hold_during_retreat_resumes_the_retreat_not_the_task(arbiter):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    tick(arbiter, 2.0, decision(ABORT, 2.0))
    tick(arbiter, 2.1, decision(ABORT, 2.1))
    assert arbiter.state == State.MITIGATING
    tick(arbiter, 3.0, decision(ABORT, 2.1))  # stale
    assert arbiter.state == State.HOLDING
    assert tick(arbiter, 3.1, decision(CONTINUE, 3.1)).target == 'safe_pose'
    assert arbiter.state == State.MITIGATING


def test_slow_down_continues_at_reduced_speed_until_cleared(arbiter):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    tick(arbiter, 2.0, decision(SLOW_DOWN, 2.0))
    request = tick(arbiter, 2.1, decision(SLOW_DOWN, 2.1))
    assert request.target == 'task' and request.speed_scale == pytest.approx(0.25)
    request = tick(arbiter, 2.2, decision(SLOW_DOWN, 2.2))
    assert request.speed_scale == pytest.approx(0.25)
    request = tick(arbiter, 3.0, decision(CONTINUE, 3.0))
    assert request.speed_scale == 1.0 and arbiter.active_mitigation == ''


def test_operator_assisted_mitigation_waits_until_hazard_clears(arbiter):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    tick(arbiter, 2.0, decision('ask_human_intervention_to_proceed', 2.0))
    tick(arbiter, 2.1, decision('ask_human_intervention_to_proceed', 2.1))
    assert arbiter.state == State.WAITING_FOR_OPERATOR
    assert tick(arbiter, 2.2, decision('ask_human_intervention_to_proceed', 2.2)).target is None
    assert tick(arbiter, 3.0, decision(CONTINUE, 3.0)).target == 'task'


def test_task_completes_after_last_action(arbiter):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    for i in range(3):
        tick(arbiter, 1.1 + i, decision(CONTINUE, 1.1 + i), reached=True)
    assert arbiter.state == State.DONE


def waiting_for_help(arbiter, t=2.0):
    tick(arbiter, 1.0, decision(CONTINUE, 1.0))
    tick(arbiter, t, decision(ASK_HELP, t))
    tick(arbiter, t + 0.1, decision(ASK_HELP, t + 0.1))
    assert arbiter.state == State.WAITING_FOR_OPERATOR
    return arbiter.question


def test_operator_question_is_raised_once_per_episode(arbiter):
    question = waiting_for_help(arbiter)
    assert question.episode == 1 and question.kind == KIND_HELP
    assert question.mitigation == ASK_HELP and 'Approve' in question.question
    tick(arbiter, 2.2, decision(ASK_HELP, 2.2))
    assert arbiter.question is question


@pytest.mark.parametrize('mitigation, kind', [
    (ASK_HELP, KIND_HELP), ('supervised_autonomy_backup_navigation', KIND_SUPERVISION),
    ('teleoperated_manipulation', KIND_TAKE_OVER), ('shared_autonomy_navigation', KIND_TAKE_OVER)])
def test_kind_of_request_follows_the_mitigation(mitigation, kind):
    assert operator_kind(mitigation) == kind


def test_approve_goes_on_and_the_same_hazard_is_not_asked_again(arbiter):
    question = waiting_for_help(arbiter)
    assert arbiter.operator_answered(question.episode, APPROVE, True, 'policy', 2.3)
    assert arbiter.state == State.RUNNING and 'auto-answer policy approved' in arbiter.reason
    assert arbiter.answer == APPROVE and arbiter.answer_automatic
    assert tick(arbiter, 2.4, decision(ASK_HELP, 2.4)).target == 'task'
    assert arbiter.state == State.RUNNING


def test_deny_aborts_to_the_safe_pose(arbiter):
    question = waiting_for_help(arbiter)
    arbiter.operator_answered(question.episode, DENY, False, '', 2.3)
    assert tick(arbiter, 2.4, decision(ASK_HELP, 2.4)).target == 'safe_pose'
    tick(arbiter, 3.0, decision(ASK_HELP, 3.0), safe=True)
    assert arbiter.state == State.ABORTED


def test_take_over_holds_until_handed_back(arbiter):
    question = waiting_for_help(arbiter)
    arbiter.operator_answered(question.episode, TAKE_OVER, False, '', 2.3)
    assert arbiter.state == State.HOLDING
    assert tick(arbiter, 2.5, decision(CONTINUE, 2.5)).target is None  # still handed over
    assert arbiter.hand_back(2.6)
    assert tick(arbiter, 2.7, decision(CONTINUE, 2.7)).target == 'task'


def test_no_answer_times_out_into_a_safe_hold():
    arbiter = Arbiter(3, 0.3, pause_dwell=0.0, operator_timeout=5.0)
    question = waiting_for_help(arbiter)
    tick(arbiter, 8.0, decision(ASK_HELP, 8.0))
    assert arbiter.state == State.HOLDING and arbiter.answer == 'timeout'
    assert not arbiter.operator_answered(question.episode, APPROVE, False, '', 8.1)


def test_late_answer_to_an_old_question_is_ignored(arbiter):
    question = waiting_for_help(arbiter)
    assert not arbiter.operator_answered(question.episode + 1, APPROVE, False, '', 2.3)
    with pytest.raises(ValueError):
        arbiter.operator_answered(question.episode, 'maybe', False, '', 2.3)


def test_restart_after_abort(arbiter):
    question = waiting_for_help(arbiter)
    arbiter.operator_answered(question.episode, DENY, False, '', 2.3)
    tick(arbiter, 3.0, decision(ASK_HELP, 3.0), safe=True)
    assert arbiter.restart() and arbiter.state == State.IDLE and arbiter.action_index == 0
    assert tick(arbiter, 4.0, decision(CONTINUE, 4.0)).target == 'task'
