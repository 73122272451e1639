"""ROS glue for the risk mitigator: hazard array in, latched mitigation decision out.

A lifecycle node: `on_configure` loads and checks the RMAUM and refuses (FAILURE, with the
reason logged) a file that is missing, corrupt or built for another hazard vocabulary;
`on_activate` starts deciding. With `autostart` (the default) it configures and activates
itself at start-up.

The decision publisher is deliberately a plain (always-on) publisher: whenever the node cannot
decide (not active, model unusable, hazard input older than `input_timeout` on the node clock)
it publishes a "hold" decision that says why, so the executor holds on an explicit reason and
the report can show it, instead of on silence. Changing `model_path` at run time reloads the
model; the old one stays in use unless the new one validates. Single-threaded executor;
callbacks are short dot products.

The hazards may come only from the nodes of `hazard_publishers` (safety_common.publisher_watch:
the graph's publishers and the messages' sequence numbers). While another publisher is on the
topic the decision is a fail-safe hold (FAULT) that names it, so the executor holds.
"""
from __future__ import annotations

from pathlib import Path

import rclpy
from rcl_interfaces.msg import SetParametersResult
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn

from risk_mitigator.mitigator import (STATUS_STALE, DecisionRecord, HazardInput, RiskMitigator,
                                      merge_confidences)
from risk_mitigator.model_check import load_checked_model
from risk_mitigator.parameters import NODE_NAME, PARAMETERS
from safety_common import qos
from safety_common.run import run_node
from safety_common.parameters import declare_all
from safety_common.publisher_watch import PUBLISHER, RosPublisherWatch, channel_watches
from safety_common.timeutil import stamp_to_sec
from safety_interfaces.msg import HazardArray, MitigationDecision

WATCHDOG_PERIOD = 0.1  # seconds
FUTURE_STAMP_LIMIT = 10.0  # seconds an assessment may be stamped ahead of the node clock


def default_model_path(environment: str) -> Path:
    """Return the installed RMAUM of `environment`."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('risk_mitigator')) / 'models' / f'{environment}.json'


class RiskMitigatorNode(LifecycleNode):
    """Decide a mitigation for each hazard assessment."""

    def __init__(self, **node_options):
        super().__init__(NODE_NAME, **node_options)
        params = declare_all(self, PARAMETERS)
        self._environment = params['environment']
        self._input_timeout = params['input_timeout']
        self._threshold = params['risk_threshold'] if params['risk_threshold'] >= 0.0 else None
        self._model_path = params['model_path']
        self._mitigator = RiskMitigator(None, self._threshold,
                                        model_error='the risk mitigator is not configured yet')
        self._active = False
        self._pending_model = None
        self._subscription = None
        self._last_input_stamp: float | None = None
        self._last_action = ''
        self._publisher = self.create_publisher(MitigationDecision, 'mitigation_decision',
                                                qos.LATCHED)
        self._watch = RosPublisherWatch(self, channel_watches(
            NODE_NAME, params, {'hazard_publishers': ('hazards', PUBLISHER)}),
            self._on_watch_change)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._on_parameters_set)
        self.create_timer(WATCHDOG_PERIOD, self._on_watchdog)
        if params['autostart'] and self.trigger_configure() == TransitionCallbackReturn.SUCCESS:
            self.trigger_activate()

    # lifecycle

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        path = self._model_path or default_model_path(self._environment)
        try:
            model = load_checked_model(path, self._environment)
        except (ValueError, OSError) as e:
            self.get_logger().error(f'refusing to configure: RMAUM unusable: {e}')
            self._mitigator = RiskMitigator(None, self._threshold,
                                            model_error=f'RMAUM unavailable ({e})')
            return TransitionCallbackReturn.FAILURE
        self._mitigator = RiskMitigator(model, self._threshold)
        self._subscription = self.create_subscription(
            HazardArray, 'hazards', self._watch.callback('hazards', self._on_hazards), qos.LATCHED)
        self.get_logger().info(f'RMAUM {path}: actions {", ".join(model.knowledge.action_names)}')
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._active = True
        return super().on_activate(state)

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._active = False
        return super().on_deactivate(state)

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._active = False
        if self._subscription is not None:
            self.destroy_subscription(self._subscription)
            self._subscription = None
        self._mitigator = RiskMitigator(None, self._threshold,
                                        model_error='the risk mitigator was cleaned up')
        return TransitionCallbackReturn.SUCCESS

    # parameters

    def _on_set_parameters(self, params) -> SetParametersResult:
        for param in params:
            if param.name == 'model_path' and self._mitigator.model is not None:
                path = param.value or default_model_path(self._environment)
                try:
                    self._pending_model = load_checked_model(path, self._environment)
                except (ValueError, OSError) as e:
                    return SetParametersResult(successful=False,
                                               reason=f'model not changed: {e}')
        return SetParametersResult(successful=True)

    def _on_parameters_set(self, params) -> None:
        for param in params:
            if param.name == 'model_path':
                self._model_path = param.value
                if self._pending_model is not None:
                    self._mitigator = RiskMitigator(self._pending_model, self._threshold)
                    self._pending_model = None
                    self.get_logger().info(f'RMAUM reloaded from {param.value or "default"}')
            elif param.name == 'risk_threshold':
                self._threshold = param.value if param.value >= 0.0 else None
                self._mitigator.risk_threshold = self._threshold
            elif param.name == 'input_timeout':
                self._input_timeout = param.value

    # data

    def _impostor_hold(self) -> DecisionRecord | None:
        problem = self._watch.problem()
        return self._mitigator.hold(f'hazard assessments from an impostor ({problem})') \
            if problem else None

    def _on_watch_change(self) -> None:
        record = self._impostor_hold() if self._active else None
        if record is not None:  # hold at once, not at the next assessment or watchdog tick
            self._publish(record, self.get_clock().now().to_msg())

    def _on_hazards(self, msg: HazardArray, suspect: bool = False) -> None:
        if not self._active:
            return
        record = self._impostor_hold()
        if suspect or record is not None:  # never decide on what an impostor may have sent
            self._publish(record or self._mitigator.hold('a suspect hazard assessment'),
                          self.get_clock().now().to_msg())
            return
        stamp = stamp_to_sec(msg.header.stamp)
        now = self.get_clock().now().nanoseconds * 1e-9
        if stamp - now > FUTURE_STAMP_LIMIT:  # the clocks disagree (wall time against sim time?)
            record = self._mitigator.hold(f'the hazard assessment is stamped {stamp - now:.2f} s '
                                          f'ahead of this node\'s clock (limit '
                                          f'{FUTURE_STAMP_LIMIT:g} s)')
            self._publish(record, self.get_clock().now().to_msg())
            return
        # a stamp a little ahead (this node's clock lags) ages from now, never from the future
        self._last_input_stamp = min(stamp, now)
        record = self._mitigator.decide(HazardInput(
            detector_status=msg.detector_status, status_message=msg.status_message,
            confidences=merge_confidences((h.name, float(h.confidence)) for h in msg.hazards),
            environment=msg.environment))
        for warning in record.warnings:
            self.get_logger().error(warning, throttle_duration_sec=2.0)
        self._publish(record, msg.header.stamp)

    def _on_watchdog(self) -> None:
        now = self.get_clock().now()
        if not self._active:
            record = self._mitigator.hold(self._mitigator.model_error
                                          if self._mitigator.model is None
                                          else 'the risk mitigator is not active')
        elif self._watch.problem():
            record = self._impostor_hold()
        elif self._last_input_stamp is None:
            record = self._mitigator.hold('no hazard assessment received yet', STATUS_STALE)
        elif now.nanoseconds * 1e-9 - self._last_input_stamp > self._input_timeout:
            age = now.nanoseconds * 1e-9 - self._last_input_stamp
            record = self._mitigator.hold(f'the latest hazard assessment is {age:.2f} s old '
                                          f'(limit {self._input_timeout:.2f} s)', STATUS_STALE)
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
        msg.hazard_safeties = [1.0 - r for r in record.hazard_risks]
        msg.total_risk = record.total_risk
        msg.total_safety = 1.0 - record.total_risk
        msg.risk_threshold = record.risk_threshold
        msg.explanation = record.explanation
        msg.warnings = list(record.warnings)
        self._publisher.publish(msg)
        if record.action != self._last_action:
            text = f'decision: {record.action}: {record.explanation}'
            if record.mitigate:  # one call site per severity (rclpy requires it)
                self.get_logger().warning(text)
            else:
                self.get_logger().info(text)
            self._last_action = record.action


def main(args=None) -> None:
    run_node(RiskMitigatorNode, args)


if __name__ == '__main__':
    main()
