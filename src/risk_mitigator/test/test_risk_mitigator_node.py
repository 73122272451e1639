"""Node tests: hazards in, decision out, over real DDS in a private context."""
import json
from pathlib import Path

import pytest
import rclpy
from rclpy.parameter import Parameter

from risk_mitigator.risk_mitigator_node import RiskMitigatorNode
from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import Hazard, HazardArray, MitigationDecision

MODELS = Path(__file__).resolve().parents[3] / 'models' / 'rmaum'
MODEL = str(MODELS / 'lunar_habitat.json')


@pytest.fixture
def graph():
    harnesses = []

    def start(model_path=MODEL, **params):
        harness = RosHarness()
        harnesses.append(harness)
        overrides = [Parameter('model_path', value=model_path)] + [
            Parameter(k, value=v) for k, v in params.items()]
        node = harness.add(RiskMitigatorNode(context=harness.context,
                                             parameter_overrides=overrides))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        decisions = []
        probe.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                                  qos.LATCHED)
        publisher = probe.create_publisher(HazardArray, 'hazards', qos.LATCHED)

        def send(*hazards):
            msg = HazardArray(environment='lunar_habitat', hazards=list(hazards))
            msg.header.stamp = probe.get_clock().now().to_msg()
            publisher.publish(msg)
            harness.spin_until(lambda: any(d.header.stamp == msg.header.stamp
                                           for d in decisions), timeout=3.0)
            return next((d for d in decisions if d.header.stamp == msg.header.stamp), None)

        harness.spin_until(lambda: bool(decisions), timeout=3.0)
        return node, harness, decisions, send

    yield start
    for harness in harnesses:
        harness.close()


def test_astronaut_hazard_gives_a_latched_abort_decision(graph):
    node, harness, decisions, send = graph()
    assert node._state_machine.current_state[1] == 'active'
    decision = send(Hazard(name='human_enters_workspace', confidence=1.0))
    assert decision is not None, 'no decision for the hazard array'
    assert decision.status == MitigationDecision.STATUS_OK
    assert decision.action == 'abort_task' and decision.mitigate
    assert list(decision.hazard_names) == ['human_enters_workspace']
    assert list(decision.hazard_safeties) == pytest.approx([0.8])
    assert decision.total_safety == pytest.approx(1.0 - decision.total_risk)
    assert decision.risk_threshold == pytest.approx(0.32)
    assert len(decision.action_utilities) == len(decision.action_names) == 5
    assert 'abort_task' in decision.explanation and 'contributions' in decision.explanation


def test_unknown_hazard_is_conservative_and_warned_about(graph):
    _, _, _, send = graph()
    decision = send(Hazard(name='alien_invasion', confidence=1.0))
    assert decision.action == 'abort_task'
    assert any('alien_invasion' in w for w in decision.warnings)


def test_silent_detector_gives_stale_holds(graph):
    _, harness, decisions, send = graph(input_timeout=0.2)
    send()
    assert harness.spin_until(lambda: decisions[-1].status == MitigationDecision.STATUS_STALE,
                              timeout=3.0)
    assert decisions[-1].action == 'hold' and 'old' in decisions[-1].explanation


@pytest.mark.parametrize('make_file, fragment', [
    (lambda tmp: tmp / 'missing.json', 'missing.json'),
    (lambda tmp: _write(tmp / 'corrupt.json', Path(MODEL).read_text()[:500]), 'corrupt'),
    (lambda tmp: Path(MODEL.replace('lunar_habitat', 'household')), 'household model'),
])
def test_unusable_model_refuses_to_configure_and_every_decision_holds(graph, tmp_path,
                                                                      make_file, fragment):
    node, harness, decisions, send = graph(str(make_file(tmp_path)))
    assert node._state_machine.current_state[1] == 'unconfigured'
    assert send(Hazard(name='human_enters_workspace', confidence=1.0)) is None  # not consumed
    assert decisions and {d.action for d in decisions} == {'hold'}
    assert all(d.status == MitigationDecision.STATUS_FAULT for d in decisions)
    assert fragment in decisions[-1].explanation


def test_model_with_another_hazard_vocabulary_is_refused(graph, tmp_path):
    data = json.loads(Path(MODEL).read_text())
    data['knowledge']['hazards'][0]['name'] = 'astronaut_sneezes'
    data['feature_names'] = [f.replace('human_enters_workspace', 'astronaut_sneezes')
                             for f in data['feature_names']]
    path = _write(tmp_path / 'renamed.json', json.dumps(data))
    node, _, decisions, _ = graph(str(path))
    assert node._state_machine.current_state[1] == 'unconfigured'
    assert 'astronaut_sneezes' in decisions[-1].explanation


def test_model_path_change_reloads_only_a_valid_model(graph, tmp_path):
    node, harness, decisions, send = graph()
    bad = node.set_parameters([Parameter('model_path', value=str(tmp_path / 'nope.json'))])[0]
    assert not bad.successful and 'nope.json' in bad.reason
    assert send(Hazard(name='human_enters_workspace', confidence=1.0)).action == 'abort_task'
    copy = _write(tmp_path / 'copy.json', Path(MODEL).read_text())
    good = node.set_parameters([Parameter('model_path', value=str(copy))])[0]
    assert good.successful
    assert node.get_parameter('model_path').value == str(copy)
    assert send(Hazard(name='object_falls', confidence=1.0)).action == \
        'ask_human_intervention_to_proceed'


def test_out_of_range_threshold_is_rejected_with_a_reason(graph):
    node, *_ = graph()
    result = node.set_parameters([Parameter('risk_threshold', value=3.0)])[0]
    assert not result.successful and '3.0' in result.reason


def _write(path, text):
    path.write_text(text)
    return path
