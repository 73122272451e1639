from pathlib import Path

import pytest

from safety_reporter.operator_policy import load_policy

SHIPPED = Path(__file__).resolve().parents[1] / 'config' / 'auto_operator_policy.yaml'


def test_shipped_policy_answers_most_specific_first():
    policy = load_policy(SHIPPED)
    assert policy.answer(0, 'ask_human_intervention_to_proceed').answer == 'deny'
    assert policy.answer(1, 'supervised_autonomy_backup_navigation').answer == 'approve'
    assert policy.answer(2, 'teleoperated_navigation').answer == 'approve'  # by kind
    # a predicted object collision is never approved automatically: nobody can clear the path
    assert policy.answer(3, 'teleoperated_manipulation').answer == 'deny'
    assert policy.answer(4, 'shared_autonomy_manipulation').answer == 'deny'
    assert policy.answer(0, 'abort_task').answer == 'deny'  # default


@pytest.mark.parametrize('text, fragment', [
    ('by_kind: {}\n', 'needs a "default"'),
    ('default: {answer: maybe}\n', 'default.answer'),
    ('default: {answer: deny}\nby_kind: {sometimes: {answer: deny}}\n', 'sometimes'),
    ('default: [unclosed\n', 'malformed YAML'),
])
def test_bad_policies_name_the_problem(tmp_path, text, fragment):
    path = tmp_path / 'policy.yaml'
    path.write_text(text)
    with pytest.raises(ValueError, match='policy.yaml') as excinfo:
        load_policy(path)
    assert fragment in str(excinfo.value)
