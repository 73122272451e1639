"""load_task: the committed task files load, and a malformed one is refused with a reason."""
from pathlib import Path

import pytest

from task_executor.task import load_task

CONFIG = Path(__file__).resolve().parents[1] / 'config'
HEAD = 'joint_names: [a, b]\nsafe_pose: [0.0, 0.0]\nactions:\n'


@pytest.mark.parametrize('robot', ['imetro', 'valkyrie'])
def test_committed_task_files_load(robot):
    task = load_task(CONFIG / f'{robot}_task.yaml')
    names = [a.name for a in task.actions]
    assert names[-1] == 'retreat' and len(task.joint_names) == 8
    assert all(a.retreat_via in names for a in task.actions if a.retreat_via)


def test_imetro_retreats_from_the_container_through_the_pose_above_it():
    task = load_task(CONFIG / 'imetro_task.yaml')
    via = {a.name: a.retreat_via for a in task.actions}
    assert via['place_in_container'] == 'move_to_container' and via['approach_sample'] == ''
    assert task.positions_of('move_to_container') == task.actions[3].positions


@pytest.mark.parametrize('text, reason', [
    (HEAD + '  - {name: up, positions: [0.1, 0.2], retreat_via: nowhere}\n',
     "retreat_via names no action of the task: 'nowhere'"),
    (HEAD + '  - {name: up, positions: [0.1]}\n', 'expected 2 joint positions, got 1'),
    (HEAD + '  - {name: up, positions: [0.1, .nan]}\n', 'positions must be finite'),
    (HEAD + '  - {name: up, positions: [0.1, 0.2], collaborative: maybe}\n',
     'expected true or false'),
    (HEAD, 'missing or malformed field'),
    ('joint_names: [a, b]\nsafe_pose: [0.0, 0.0]\nactions: []\n', 'the task has no actions'),
    ('joint_names: [a, b\n', 'malformed YAML'),
], ids=['unknown_via', 'short_positions', 'nan_position', 'bad_flag', 'no_actions_key',
        'empty_actions', 'bad_yaml'])
def test_malformed_task_files_are_refused_with_a_reason(tmp_path, text, reason):
    path = tmp_path / 'task.yaml'
    path.write_text(text)
    with pytest.raises(ValueError) as failure:
        load_task(path)
    assert reason in str(failure.value) and str(path) in str(failure.value)
