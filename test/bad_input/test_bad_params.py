"""Invalid parameter files and out-of-range updates.

At start-up, a node given an invalid parameters file refuses to start: one line naming the
node and every bad value, exit code 2, no traceback (`safety_common.run.run_node`). A running
node rejects an invalid update with the reason and keeps its value; an accepted change of a
parameter that changes safety behaviour is applied and logged with its old and new value.
"""
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest
import rclpy
from ament_index_python.packages import get_package_prefix
from rclpy.parameter import Parameter
from sensor_msgs.msg import Image

from hazard_detector.hazard_detector_node import HazardDetectorNode
from risk_mitigator.risk_mitigator_node import RiskMitigatorNode
from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import HazardArray
from task_executor.parameters import PARAMETERS as EXECUTOR_PARAMETERS
from task_executor.task_executor_node import TaskExecutorNode

ROOT = Path(__file__).resolve().parents[2]
RMAUM = str(ROOT / 'models' / 'rmaum' / 'lunar_habitat.json')
COLOURS = str(ROOT / 'src' / 'hazard_detector' / 'config' / 'colours_lunar_habitat.yaml')

# ------------------------------------------------------------------------------- at start-up

BAD_FILES = {  # name: (node, parameters file text, expected line)
    'out_of_range': ('risk_mitigator', 'input_timeout: 0.0',
                     'input_timeout=0.0 is below its minimum 0.05'),
    'wrong_type': ('risk_mitigator', 'risk_threshold: high',
                   "risk_threshold must be a number, got 'high'"),
    'integer_for_a_float': ('risk_mitigator', 'risk_threshold: 1',
                            'risk_threshold must be a floating-point number: write 1.0'),
    'nan': ('risk_mitigator', 'input_timeout: .nan', 'input_timeout must be finite, got nan'),
    'two_bad_values': ('risk_mitigator', 'input_timeout: 99.0\n    risk_threshold: -3.0',
                       'risk_threshold=-3.0 is below its minimum -1.0; input_timeout=99.0 is '
                       'above its maximum 10.0'),  # in declaration order
    'nan_in_a_list': ('task_executor', 'max_joint_velocity: [0.5, .nan]',
                      'max_joint_velocity[1] must be finite, got nan'),
    'malformed_yaml': ('risk_mitigator', 'input_timeout: [0.3',
                       "Couldn't parse params file"),
}


@pytest.mark.parametrize('case', list(BAD_FILES))
def test_invalid_parameters_file_is_refused_at_start_up_with_one_line(tmp_path, case):
    node, text, expected = BAD_FILES[case]
    params = tmp_path / 'params.yaml'
    params.write_text(f'{node}:\n  ros__parameters:\n    {text}\n')
    executable = Path(get_package_prefix(node)) / 'lib' / node / node
    result = subprocess.run([str(executable), '--ros-args', '--params-file', str(params)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2, result.stderr
    assert 'Traceback' not in result.stderr
    fatal = [line for line in result.stderr.splitlines() if line.startswith('[FATAL]')]
    assert len(fatal) == 1 and fatal[0].startswith('[FATAL] refusing to start: ')
    assert expected in fatal[0]
    if case != 'malformed_yaml':
        assert fatal[0].startswith(f'[FATAL] refusing to start: {node}: invalid parameters: ')


# ----------------------------------------------------------------------- on a running node

@pytest.fixture(scope='module')
def nodes(tmp_path_factory):
    task = tmp_path_factory.mktemp('task') / 'task.yaml'
    task.write_text('joint_names: [a, b]\nsafe_pose: [0.0, 0.0]\n'
                    'actions:\n  - {name: reach, positions: [0.3, 0.2], gripper: 0.0}\n')
    harness = RosHarness()
    detector = harness.add(HazardDetectorNode(context=harness.context, parameter_overrides=[
        Parameter('colour_config', value=COLOURS), Parameter('use_yolo', value=False)]))
    mitigator = harness.add(RiskMitigatorNode(context=harness.context, parameter_overrides=[
        Parameter('model_path', value=RMAUM)]))
    executor = harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
        Parameter('task_file', value=str(task))] + [
        Parameter(s.name, value=s.default[:2]) for s in EXECUTOR_PARAMETERS
        if isinstance(s.default, list)]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    yield harness, probe, {'hazard_detector': detector, 'risk_mitigator': mitigator,
                                 'task_executor': executor}
    harness.close()


BAD_UPDATES = {  # name: (node, parameter, value, fragment of the reason)
    'window_zero': ('hazard_detector', 'confirm_window', 0, 'confirm_window'),
    'k_on_above_window': ('hazard_detector', 'confirm_k_on', 4,
                          'confirmation not changed: need 0 <= k_off < k_on <= window'),
    'read_only_environment': ('hazard_detector', 'environment', 'household', 'read-only'),
    'threshold_above_one': ('risk_mitigator', 'risk_threshold', 3.0, '3.0'),
    'timeout_nan': ('risk_mitigator', 'input_timeout', math.nan, 'input_timeout'),
    'threshold_a_string': ('risk_mitigator', 'risk_threshold', 'high', 'type'),
    'stale_timeout_too_long': ('task_executor', 'stale_timeout', 100.0, 'stale_timeout'),
    'velocity_list_nan': ('task_executor', 'max_joint_velocity', [math.nan, 0.5],
                          'max_joint_velocity[0] must be finite, got nan'),
}


@pytest.mark.parametrize('case', list(BAD_UPDATES))
def test_out_of_range_update_is_rejected_with_a_reason_and_changes_nothing(nodes, case):
    _, _, by_name = nodes
    node_name, name, value, fragment = BAD_UPDATES[case]
    node = by_name[node_name]
    before = node.get_parameter(name).value
    result = node.set_parameters([Parameter(name, value=value)])[0]
    assert not result.successful and fragment in result.reason
    assert node.get_parameter(name).value == before


def _assert_logged(capfd, node, text):
    """The node's console (stderr, where rcutils writes, what the operator's terminal shows).

    Not /rosout: on loaded CI machines the probe twice heard one node's line and not the
    other's, within 10 s, from nodes in its own process.
    """
    err = capfd.readouterr().err
    assert any(f'[{node}]' in line and text in line for line in err.splitlines()), err[-2000:]


def test_accepted_safety_change_is_applied_and_logged_with_old_and_new_value(nodes, capfd):
    _, _, by_name = nodes
    executor = by_name['task_executor']
    assert executor.set_parameters([Parameter('stale_timeout', value=0.5)])[0].successful
    assert executor._params['stale_timeout'] == 0.5
    _assert_logged(capfd, 'task_executor', 'parameter stale_timeout changed from 0.3 to 0.5')
    mitigator = by_name['risk_mitigator']
    assert mitigator.set_parameters([Parameter('risk_threshold', value=0.1)])[0].successful
    assert mitigator._mitigator.risk_threshold == 0.1
    _assert_logged(capfd, 'risk_mitigator', 'parameter risk_threshold changed from -1.0 to 0.1')


def test_confirmation_change_applies_from_the_next_frame(nodes):
    harness, probe, by_name = nodes
    received = []
    probe.create_subscription(HazardArray, 'hazards', received.append, qos.LATCHED)
    camera = probe.create_publisher(Image, 'camera/image_raw', qos.SENSOR_DATA)
    assert harness.spin_until(lambda: camera.get_subscription_count() > 0)
    rgb = np.full((240, 320, 3), 90, np.uint8)
    rgb[150:200, 150:170] = (190, 86, 10)  # the suit in the workspace
    frame = Image(height=240, width=320, encoding='rgb8', step=960, data=rgb.tobytes())
    # one frame of the default 2-of-3 window cannot raise the hazard; with 1-of-3 it does
    result = by_name['hazard_detector'].set_parameters([Parameter('confirm_k_on', value=1)])[0]
    assert result.successful
    received.clear()
    for _ in range(50):
        frame.header.stamp = probe.get_clock().now().to_msg()
        camera.publish(frame)
        if harness.spin_until(lambda: bool(received), timeout=0.1):
            break
    assert [h.name for h in received[0].hazards] == ['human_enters_workspace']
