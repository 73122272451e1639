"""How the safety graph's launch file treats a node that exits, and the robot's config files.

A death while the graph runs ends the launch (exit 1, unless respawn:=true); a bad exit while
the graph shuts down is logged, never raised: raising there skips the exit event's other
handlers, and launch_testing's exit-code record with them.
"""
import importlib.util
import os

import launch
import pytest
from ament_index_python.packages import get_package_share_directory
from launch.actions import LogInfo
from launch.events.process import ProcessExited
from launch_ros.actions import Node


def _launch_module():
    path = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'safety_graph.launch.py')
    spec = importlib.util.spec_from_file_location('safety_graph_launch', path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _exit_event(returncode: int) -> ProcessExited:
    node = Node(package='risk_mitigator', executable='risk_mitigator', name='risk_mitigator')
    return ProcessExited(returncode=returncode, action=node, name='risk_mitigator-3',
                         cmd=['risk_mitigator'], cwd=None, env=None, pid=1234)


def _context(*, shutting_down: bool, respawn: str = 'false') -> launch.LaunchContext:
    context = launch.LaunchContext()
    context.launch_configurations['respawn'] = respawn
    if shutting_down:
        context._set_is_shutdown(True)
    return context


graph = _launch_module()


@pytest.mark.parametrize('code', [0, -2, -15])
def test_a_clean_or_signalled_exit_is_quiet(code):
    assert graph._on_node_exit(_exit_event(code), _context(shutting_down=False)) is None


def test_a_death_while_running_ends_the_launch():
    with pytest.raises(graph.GraphFailure, match='exit 1'):
        graph._on_node_exit(_exit_event(1), _context(shutting_down=False))


def test_a_death_while_running_with_respawn_is_a_logged_fault():
    actions = graph._on_node_exit(_exit_event(-9), _context(shutting_down=False, respawn='true'))
    assert len(actions) == 1 and isinstance(actions[0], LogInfo)


@pytest.mark.parametrize('code', [1, -6, -9])
def test_a_bad_exit_during_shutdown_is_logged_not_raised(code):
    actions = graph._on_node_exit(_exit_event(code), _context(shutting_down=True))
    assert len(actions) == 1 and isinstance(actions[0], LogInfo)
    text = ''.join(part.perform(launch.LaunchContext()) for part in actions[0].msg)
    assert 'ERROR' in text and f'exited {code}' in text


@pytest.mark.parametrize('package', ['hazard_detector', 'task_executor'])
@pytest.mark.parametrize('robot', ['imetro', 'valkyrie'])
def test_each_robot_has_its_overrides_of_the_nodes_that_take_them(package, robot):
    from launch.utilities import perform_substitutions

    from safety_bringup.launch_parts import robot_config
    from safety_common.parameters import load_node_config

    context = launch.LaunchContext()
    context.launch_configurations['robot'] = robot
    path = perform_substitutions(context, [robot_config(package)])
    assert path.endswith(f'{package}_{robot}.yaml') and os.path.isfile(path)
    assert load_node_config(path, package)
