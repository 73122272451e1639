"""Node tests: hazards in, decision out, over real DDS in a private context."""
from pathlib import Path

import pytest

import rclpy  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402

from risk_mitigator.risk_mitigator_node import RiskMitigatorNode  # noqa: E402
from safety_common import qos  # noqa: E402
from safety_common.testing import RosHarness  # noqa: E402
from safety_interfaces.msg import Hazard, HazardArray, MitigationDecision  # noqa: E402

MODEL = str(Path(__file__).resolve().parents[3] / 'models' / 'rmaum' / 'lunar_habitat.json')


def run_graph(model_path, hazards):
    with RosHarness() as harness:
        harness.add(RiskMitigatorNode(context=harness.context, parameter_overrides=[
            Parameter('model_path', value=model_path)]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        decisions = []
        probe.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                                  qos.LATCHED)
        publisher = probe.create_publisher(HazardArray, 'hazards', qos.LATCHED)
        msg = HazardArray(environment='lunar_habitat', detector_status=0, hazards=hazards)
        msg.header.stamp = probe.get_clock().now().to_msg()
        harness.spin_until(lambda: publisher.get_subscription_count() > 0)
        publisher.publish(msg)
        harness.spin_until(lambda: any(d.header.stamp == msg.header.stamp for d in decisions))
        return [d for d in decisions if d.header.stamp == msg.header.stamp], decisions


def test_astronaut_hazard_gives_a_latched_abort_decision():
    answers, _ = run_graph(MODEL, [Hazard(name='human_enters_workspace', confidence=1.0)])
    assert answers, 'no decision for the hazard array'
    decision = answers[0]
    assert decision.status == MitigationDecision.STATUS_OK
    assert decision.action == 'abort_task' and decision.mitigate
    assert list(decision.hazard_names) == ['human_enters_workspace']
    assert decision.risk_threshold == pytest.approx(0.32)
    assert 'abort_task' in decision.explanation


def test_missing_model_file_makes_every_decision_a_hold(tmp_path):
    answers, _ = run_graph(str(tmp_path / 'missing.json'), [])
    assert answers and answers[0].action == 'hold'
    assert answers[0].status == MitigationDecision.STATUS_FAULT
    assert 'missing.json' in answers[0].explanation


def test_corrupt_model_file_makes_every_decision_a_hold(tmp_path):
    corrupt = tmp_path / 'corrupt.json'
    corrupt.write_text(Path(MODEL).read_text()[:500])
    answers, _ = run_graph(str(corrupt), [Hazard(name='human_enters_workspace', confidence=1.0)])
    assert answers and answers[0].action == 'hold'
