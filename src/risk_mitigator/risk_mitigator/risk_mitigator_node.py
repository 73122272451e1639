"""ROS glue for the risk mitigator: hazard array in, latched mitigation decision out.

A decision is published for every hazard array, and a fail-safe "hold" decision whenever the
latest hazard array is older than `input_timeout` on the node's clock (sim time in
simulation), so the executor never acts on silence. Single-threaded executor; callbacks are
short dot products.
"""
from __future__ import annotations

from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from hrrt.rmaum import RmaumModel
from risk_mitigator.mitigator import DecisionRecord, HazardInput, RiskMitigator
from risk_mitigator.parameters import NODE_NAME, PARAMETERS
from safety_common import qos
from safety_common.parameters import declare_all
from safety_common.timeutil import stamp_to_sec
from safety_interfaces.msg import HazardArray, MitigationDecision


def default_model_path(environment: str) -> Path:
    """Return the installed RMAUM of `environment`."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('risk_mitigator')) / 'models' / f'{environment}.json'


class RiskMitigatorNode(Node):
    """Decide a mitigation for each hazard assessment."""

    def __init__(self, **node_options):
        super().__init__(NODE_NAME, **node_options)
        params = declare_all(self, PARAMETERS)
        self._environment = params['environment']
        self._input_timeout = params['input_timeout']
        threshold = params['risk_threshold'] if params['risk_threshold'] >= 0.0 else None
        try:
            path = params['model_path'] or default_model_path(self._environment)
            model = RmaumModel.load(path)
            if model.environment != self._environment:
                raise ValueError(f'{path} is the {model.environment} model, not {self._environment}')
            self._mitigator = RiskMitigator(model, threshold)
            self.get_logger().info(f'RMAUM {path}: actions {", ".join(model.knowledge.action_names)}')
        except Exception as e:  # noqa: BLE001 - a robot that cannot assess risk must hold
            self.get_logger().error(f'RMAUM unavailable, every decision will be "hold": {e}')
            self._mitigator = RiskMitigator(None, threshold, model_error=f'RMAUM unavailable ({e})')
        self._last_input_stamp: float | None = None
        self._last_action = ''
        self._publisher = self.create_publisher(MitigationDecision, 'mitigation_decision',
                                                qos.LATCHED)
        self.create_subscription(HazardArray, 'hazards', self._on_hazards, qos.LATCHED)
        self.create_timer(0.1, self._on_watchdog)

    def _on_hazards(self, msg: HazardArray) -> None:
        self._last_input_stamp = stamp_to_sec(msg.header.stamp)
        record = self._mitigator.decide(HazardInput(
            detector_status=msg.detector_status, status_message=msg.status_message,
            confidences={h.name: float(h.confidence) for h in msg.hazards}))
        if record.unknown_hazards:
            self.get_logger().error(
                f'unknown hazard(s) {", ".join(record.unknown_hazards)} are not in the '
                f'{self._environment} hazard table; treated at maximum consequence',
                throttle_duration_sec=2.0)
        self._publish(record, msg.header.stamp)

    def _on_watchdog(self) -> None:
        now = self.get_clock().now()
        if self._last_input_stamp is None:
            record = self._mitigator.hold('no hazard assessment received yet')
        elif now.nanoseconds * 1e-9 - self._last_input_stamp > self._input_timeout:
            age = now.nanoseconds * 1e-9 - self._last_input_stamp
            record = self._mitigator.hold(f'the latest hazard assessment is {age:.2f} s old '
                                          f'(limit {self._input_timeout:.2f} s)')
        else:
            return
        self._publish(record, now.to_msg())

    def _publish(self, record: DecisionRecord, stamp) -> None:
        msg = MitigationDecision()
        msg.header.stamp = stamp
        msg.environment = self._environment
        msg.status = record.status
        msg.action = record.action
        msg.mitigate = record.mitigate
        msg.autonomy_level = record.autonomy_level
        msg.action_names = list(record.action_names)
        msg.action_utilities = list(record.action_utilities)
        msg.hazard_names = list(record.hazard_names)
        msg.hazard_risks = list(record.hazard_risks)
        msg.total_risk = record.total_risk
        msg.risk_threshold = record.risk_threshold
        msg.explanation = record.explanation
        self._publisher.publish(msg)
        if record.action != self._last_action:
            text = f'decision: {record.action}: {record.explanation}'
            if record.mitigate:  # one call site per severity (rclpy requires it)
                self.get_logger().warning(text)
            else:
                self.get_logger().info(text)
            self._last_action = record.action


def main(args=None) -> None:
    rclpy.init(args=args)
    node = RiskMitigatorNode()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
