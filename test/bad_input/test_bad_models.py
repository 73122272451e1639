"""Corrupt, truncated and mismatched model files, through the loaders and the nodes.

* RMAUM JSON: the loader raises ValueError naming the file and what is wrong; the
  risk_mitigator refuses to configure and publishes FAULT holds with that reason; a run-time
  `model_path` change to such a file is rejected and the old model keeps deciding.
* YOLO ONNX (with its JSON class list): `load_yolo` returns no detector and the reason; the
  hazard_detector goes on with colour blobs only and every assessment is DEGRADED with it.
"""
import json
import pickle
import shutil
from pathlib import Path

import numpy as np
import pytest
import rclpy
from rclpy.parameter import Parameter
from sensor_msgs.msg import Image

from hazard_detector.detector import load_yolo
from hazard_detector.hazard_detector_node import HazardDetectorNode
from risk_mitigator.model_check import load_checked_model
from risk_mitigator.risk_mitigator_node import RiskMitigatorNode
from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import Hazard, HazardArray, MitigationDecision

ROOT = Path(__file__).resolve().parents[2]
RMAUM = ROOT / 'models' / 'rmaum' / 'lunar_habitat.json'
YOLO = ROOT / 'models' / 'detector' / 'hazard_yolo.onnx'
COLOURS = str(ROOT / 'src' / 'hazard_detector' / 'config' / 'colours_lunar_habitat.yaml')


# ------------------------------------------------------------------------------------- RMAUM

def _edit(change):
    data = json.loads(RMAUM.read_text())
    change(data)
    return json.dumps(data)


def _nan_coef(d):
    d['coef'][0][0] = float('nan')  # json.dumps writes the NaN literal, which json.loads reads


def _other_vocabulary(d):
    d['knowledge']['hazards'][0]['name'] = 'astronaut_sneezes'
    d['feature_names'] = [f.replace('human_enters_workspace', 'astronaut_sneezes')
                          for f in d['feature_names']]


BAD_RMAUM = {
    'truncated': (lambda: RMAUM.read_text()[:len(RMAUM.read_text()) // 2],
                  'not valid JSON (truncated or corrupt?)'),
    'empty': (lambda: '', 'not valid JSON'),
    'pickle_bytes': (lambda: pickle.dumps({'coef': [[1.0]]}), 'cannot read the model file'),
    'json_list': (lambda: '[1, 2, 3]', 'expected a JSON object at the top level'),
    'nan_coefficient': (lambda: _edit(_nan_coef), 'coef contains NaN or infinite values'),
    'future_format_version': (lambda: _edit(lambda d: d.update(format_version=99)),
                              'unsupported format_version 99'),
    'other_environment': (lambda: (ROOT / 'models' / 'rmaum' / 'household.json').read_text(),
                          'this is the household model, not lunar_habitat'),
    'other_vocabulary': (lambda: _edit(_other_vocabulary), 'unexpected: astronaut_sneezes'),
}


def write_model(tmp_path, case):
    content = BAD_RMAUM[case][0]()
    path = tmp_path / f'{case}.json'
    (path.write_bytes if isinstance(content, bytes) else path.write_text)(content)
    return path


@pytest.mark.parametrize('case', list(BAD_RMAUM))
def test_bad_rmaum_file_is_refused_by_the_loader_with_the_reason(tmp_path, case):
    path = write_model(tmp_path, case)
    with pytest.raises(ValueError) as error:
        load_checked_model(path, 'lunar_habitat')
    assert str(path) in str(error.value) and BAD_RMAUM[case][1] in str(error.value)


def start_mitigator(harness, model_path):
    node = harness.add(RiskMitigatorNode(context=harness.context, parameter_overrides=[
        Parameter('model_path', value=str(model_path))]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    decisions = []
    probe.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                              qos.LATCHED)
    hazards = probe.create_publisher(HazardArray, 'hazards', qos.LATCHED)

    def send(timeout=10.0):
        msg = HazardArray(environment='lunar_habitat', hazards=[
            Hazard(name='human_enters_workspace', confidence=1.0)])
        msg.header.stamp = probe.get_clock().now().to_msg()
        hazards.publish(msg)
        harness.spin_until(lambda: any(d.header.stamp == msg.header.stamp for d in decisions),
                           timeout=timeout)
        return next((d for d in decisions if d.header.stamp == msg.header.stamp), None)

    harness.spin_until(lambda: bool(decisions), timeout=10.0)
    return node, decisions, send


@pytest.mark.parametrize('case', ['truncated', 'pickle_bytes', 'nan_coefficient',
                                  'other_environment'])
def test_bad_rmaum_file_makes_the_mitigator_refuse_and_hold(tmp_path, case):
    path = write_model(tmp_path, case)
    with RosHarness() as harness:
        node, decisions, send = start_mitigator(harness, path)
        assert node._state_machine.current_state[1] == 'unconfigured'
        assert send(timeout=0.5) is None  # nothing decided from hazards without a model
        assert decisions and all(d.action == 'hold' and d.status == MitigationDecision.STATUS_FAULT
                                 for d in decisions)
        assert BAD_RMAUM[case][1] in decisions[-1].explanation


def test_run_time_switch_to_a_bad_rmaum_is_rejected_and_the_old_model_stays(tmp_path):
    path = write_model(tmp_path, 'truncated')
    with RosHarness() as harness:
        node, _, send = start_mitigator(harness, RMAUM)
        result = node.set_parameters([Parameter('model_path', value=str(path))])[0]
        assert not result.successful
        assert result.reason.startswith('model not changed: ') and 'not valid JSON' in result.reason
        assert node.get_parameter('model_path').value == str(RMAUM)
        assert send().action == 'abort_task'


# -------------------------------------------------------------------------------------- YOLO

def _sidecar(change):
    data = json.loads(YOLO.with_suffix('.json').read_text())
    change(data)
    return json.dumps(data)


def _flip_a_byte():
    data = bytearray(YOLO.read_bytes())
    data[len(data) // 2] ^= 0xFF
    return bytes(data)


BAD_YOLO = {  # name: (ONNX bytes, sidecar text or None for none, reason)
    'truncated': (lambda: YOLO.read_bytes()[:YOLO.stat().st_size // 2], None,
                  'is not the model its class list describes'),
    'truncated_no_digest': (lambda: YOLO.read_bytes()[:YOLO.stat().st_size // 2],
                            lambda: _sidecar(lambda d: d.pop('onnx_sha256')),
                            'cannot be loaded by onnxruntime (not a complete ONNX file?)'),
    'one_byte_changed': (_flip_a_byte, None, 'corrupt, truncated or replaced'),
    'pickle_bytes': (lambda: pickle.dumps({'weights': [1.0]}),
                     lambda: _sidecar(lambda d: d.pop('onnx_sha256')),
                     'cannot be loaded by onnxruntime'),
    'empty': (lambda: b'', lambda: _sidecar(lambda d: d.pop('onnx_sha256')),
              'cannot be loaded by onnxruntime'),
    'no_class_list': (YOLO.read_bytes, 'missing', "cannot read the model's class list"),
    'class_list_malformed': (YOLO.read_bytes, lambda: '{"classes": [', 'malformed JSON'),
    'class_count_mismatch': (YOLO.read_bytes,
                             lambda: _sidecar(lambda d: d['classes'].append('rover')),
                             'does not match 6 classes'),
    'class_names_not_strings': (YOLO.read_bytes,
                                lambda: _sidecar(lambda d: d.update(classes=[1, 2, 3, 4, 5])),
                                'classes must be distinct, non-empty names'),
    'input_size_wrong': (YOLO.read_bytes, lambda: _sidecar(lambda d: d.update(imgsz=352)),
                         'does not run on a 352x352 input'),
    'input_size_not_a_number': (YOLO.read_bytes, lambda: _sidecar(lambda d: d.update(imgsz='big')),
                                'imgsz must be a multiple of 32'),
}


def write_yolo(tmp_path, case):
    onnx, sidecar, _ = BAD_YOLO[case]
    path = tmp_path / 'hazard_yolo.onnx'
    path.write_bytes(onnx())
    if sidecar is None:
        shutil.copy(YOLO.with_suffix('.json'), path.with_suffix('.json'))
    elif sidecar != 'missing':
        path.with_suffix('.json').write_text(sidecar())
    return path


@pytest.mark.parametrize('backend', ['onnxruntime', 'opencv'])
@pytest.mark.parametrize('case', list(BAD_YOLO))
def test_bad_yolo_model_is_refused_by_the_loader_with_the_reason(tmp_path, case, backend):
    detector, reason = load_yolo(write_yolo(tmp_path, case), backend=backend)
    expected = BAD_YOLO[case][2]
    if backend == 'opencv':
        expected = expected.replace('by onnxruntime', 'by OpenCV DNN')
    assert detector is None and expected in reason, reason


@pytest.mark.parametrize('backend', ['auto', 'onnxruntime', 'opencv'])
def test_good_yolo_model_loads(backend):  # the corpus above is refused for its damage only
    detector, reason = load_yolo(YOLO, backend=backend)
    assert detector is not None and reason == ''
    assert detector.backend == ('onnxruntime' if backend == 'auto' else backend)


def test_unknown_yolo_backend_is_refused():
    detector, reason = load_yolo(YOLO, backend='tensorrt')
    assert detector is None and 'backend must be one of' in reason


def test_bad_yolo_model_degrades_the_detector_to_blobs_with_the_reason(tmp_path):
    path = write_yolo(tmp_path, 'truncated')
    with RosHarness() as harness:
        harness.add(HazardDetectorNode(context=harness.context, parameter_overrides=[
            Parameter('colour_config', value=COLOURS), Parameter('yolo_model', value=str(path))]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        received = []
        probe.create_subscription(HazardArray, 'hazards', received.append, qos.LATCHED)
        camera = probe.create_publisher(Image, 'camera/image_raw', qos.SENSOR_DATA)
        assert harness.spin_until(lambda: camera.get_subscription_count() > 0)
        rgb = np.full((240, 320, 3), 90, np.uint8)
        rgb[150:200, 150:170] = (190, 86, 10)  # an orange suit in the workspace
        msg = Image(height=240, width=320, encoding='rgb8', step=960, data=rgb.tobytes())
        for _ in range(50):
            camera.publish(msg)
            if harness.spin_until(lambda: any(m.hazards for m in received), timeout=0.1):
                break
        found = next(m for m in received if m.hazards)
        assert found.detector_status == HazardArray.STATUS_DEGRADED
        assert 'is not the model its class list describes' in found.status_message
        assert 'colour blobs only' in found.status_message
        assert found.hazards[0].name == 'human_enters_workspace'


@pytest.mark.parametrize('model', ['/nonexistent/robot.xml', 'package://no_such_package/robot.xml'])
def test_bad_kinematics_model_keeps_the_arm_still_and_says_why(model):
    from task_executor.task_executor_node import TaskExecutorNode
    from safety_interfaces.msg import TaskStatus

    with RosHarness() as harness:
        harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
            Parameter('kinematics_model', value=model)]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        status = []
        probe.create_subscription(TaskStatus, 'task_status', status.append, qos.LATCHED)
        assert harness.spin_until(lambda: status, timeout=10.0)
        assert 'kinematics model' in status[-1].reason and model in status[-1].reason
        assert status[-1].state_name in ('idle', 'holding')  # never running
