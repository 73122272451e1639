"""ROS glue for the task executor: decisions and joint states in, joint commands and status out.

The control loop is a timer on the node clock (sim time in simulation). Each tick feeds the
latest decision to the arbiter and commands the next joint positions. The executor never moves
on a missing, stale (older than `stale_timeout` by its assessment stamp) or faulty decision,
and it needs joint states before it starts. Task status is latched, published on every change
and at 10 Hz.

Operator-assisted mitigations send one OperatorRequest per question to the `operator_request`
service with `call_async` (never blocking the control loop); the answer is applied when the
future completes, and a question without an answer times out into a safe hold. The services
`~/restart` (after an abort or the end of the task) and `~/hand_back` (after the operator took
over) are std_srvs/Trigger. Single-threaded executor: callbacks only store the latest messages.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from safety_common import qos
from safety_common.run import run_node
from safety_common.parameters import declare_all
from safety_common.timeutil import stamp_to_sec
from safety_interfaces.msg import MitigationDecision, TaskStatus
from safety_interfaces.srv import OperatorRequest
from task_executor.arbitration import Arbiter, DecisionView, OperatorQuestion, State
from task_executor.executor import TaskExecutor
from task_executor.parameters import NODE_NAME, PARAMETERS
from task_executor.task import load_task

GRIPPER_JOINT = 'gripper_joint'
STATUS_PERIOD = 0.1  # seconds
ANSWERS = {OperatorRequest.Response.ANSWER_APPROVE: 'approve',
           OperatorRequest.Response.ANSWER_DENY: 'deny',
           OperatorRequest.Response.ANSWER_TAKE_OVER: 'take_over'}


def default_task_file(robot: str) -> Path:
    """Return the installed task of `robot`."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('task_executor')) / 'config' / f'{robot}_task.yaml'


class TaskExecutorNode(Node):
    """Execute the task, pausing for mitigations and holding on stale or faulty input."""

    def __init__(self, **node_options):
        super().__init__(NODE_NAME, **node_options)
        params = declare_all(self, PARAMETERS)
        self._robot = params['robot']
        self._params = params
        self._task_error = ''
        try:
            self._task = load_task(params['task_file'] or default_task_file(self._robot))
            for key in ('max_joint_velocity', 'max_joint_acceleration'):
                values = list(params[key])
                if len(values) != len(self._task.joint_names) or not all(
                        math.isfinite(v) and v > 0 for v in values):
                    raise ValueError(f'{key} needs {len(self._task.joint_names)} positive values, '
                                     f'got {values}')
        except Exception as e:  # noqa: BLE001 - without a task the arm must stay still
            self._task = None
            self._task_error = f'no task: {e}'
            self.get_logger().error(self._task_error)
        self._executor: TaskExecutor | None = None
        self._decision: DecisionView | None = None
        self._measured: dict[str, float] = {}
        self._last_tick: float | None = None
        self._last_status_key = None
        self._last_status_time = -math.inf
        self._ee_speed = 0.0
        self._last_ee: tuple[float, np.ndarray] | None = None

        self._command_pub = self.create_publisher(JointState, 'joint_command', qos.COMMAND)
        self._status_pub = self.create_publisher(TaskStatus, 'task_status', qos.LATCHED)
        self.create_subscription(MitigationDecision, 'mitigation_decision', self._on_decision,
                                 qos.LATCHED)
        self.create_subscription(JointState, 'joint_states', self._on_joint_states,
                                 qos.SENSOR_DATA)
        self.create_subscription(PoseStamped, 'sim/end_effector_pose', self._on_ee_pose,
                                 qos.SENSOR_DATA)
        self.add_post_set_parameters_callback(self._on_parameters_set)
        self._operator = self.create_client(OperatorRequest, 'operator_request')
        self._asked_episode = 0
        self.create_service(Trigger, '~/restart', self._on_restart)
        self.create_service(Trigger, '~/hand_back', self._on_hand_back)
        self.create_timer(1.0 / params['control_rate'], self._on_control_tick)

    def _on_decision(self, msg: MitigationDecision) -> None:
        self._decision = DecisionView(
            action=msg.action, mitigate=msg.mitigate, ok=msg.status == MitigationDecision.STATUS_OK,
            stamp=stamp_to_sec(msg.header.stamp), explanation=msg.explanation)

    def _on_joint_states(self, msg: JointState) -> None:
        self._measured.update({n: p for n, p in zip(msg.name, msg.position) if math.isfinite(p)})

    def _on_ee_pose(self, msg: PoseStamped) -> None:
        t = stamp_to_sec(msg.header.stamp)
        p = np.array([msg.pose.position.x, msg.pose.position.y, msg.pose.position.z])
        if self._last_ee is not None and t > self._last_ee[0]:
            self._ee_speed = float(np.linalg.norm(p - self._last_ee[1]) / (t - self._last_ee[0]))
        self._last_ee = (t, p)

    def _measured_task_joints(self) -> list[float] | None:
        if self._task is None or not all(n in self._measured for n in self._task.joint_names):
            return None
        return [self._measured[n] for n in self._task.joint_names]

    def _on_control_tick(self) -> None:
        now = self.get_clock().now().nanoseconds * 1e-9
        measured = self._measured_task_joints()
        if self._executor is None:
            if measured is not None:
                self._executor = TaskExecutor(
                    self._task, Arbiter(len(self._task.actions), self._params['stale_timeout'],
                                        self._params['slow_speed_scale'],
                                        self._params['retreat_speed_scale'],
                                        self._params['pause_dwell'],
                                        self._params['operator_timeout'],
                                        tuple(a.name for a in self._task.actions)),
                    start=measured, max_velocity=self._params['max_joint_velocity'],
                    max_acceleration=self._params['max_joint_acceleration'])
                self._last_tick = now
            self._publish_status(now)
            return
        dt = now - self._last_tick if self._last_tick is not None else 0.0
        self._last_tick = now
        if dt < 0.0 or dt > 1.0:  # sim time jumped (reset): do not integrate a huge step
            dt = 0.0
        command = self._executor.tick(now, dt, self._decision, measured, self._ee_speed)
        self._ask_operator_if_needed()
        msg = JointState()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.name = list(command.joint_names) + [GRIPPER_JOINT]
        msg.position = list(command.positions) + [command.gripper]
        self._command_pub.publish(msg)
        self._publish_status(now)

    def _on_parameters_set(self, params) -> None:
        # safety limits apply at once; the rest (task, rates, joint limits) at start-up
        live = {'stale_timeout', 'slow_speed_scale', 'retreat_speed_scale', 'pause_dwell',
                'operator_timeout'}
        for param in params:
            if param.name in live:
                self._params[param.name] = param.value
                if self._executor is not None:
                    setattr(self._executor.arbiter, param.name, param.value)

    def _ask_operator_if_needed(self) -> None:
        arbiter = self._executor.arbiter
        question = arbiter.question
        if question is None or question.episode == self._asked_episode \
                or arbiter.state != State.WAITING_FOR_OPERATOR:
            return
        if not self._operator.service_is_ready():  # ask as soon as an operator is there
            self.get_logger().error('no operator service (operator_request) is available yet; '
                                    'holding, and asking as soon as one appears',
                                    throttle_duration_sec=5.0)
            return
        self._asked_episode = question.episode
        request = OperatorRequest.Request(kind=question.kind, robot=self._robot,
                                          mitigation=question.mitigation,
                                          question=question.question)
        future = self._operator.call_async(request)
        future.add_done_callback(lambda f, q=question: self._on_operator_answer(q, f))
        self.get_logger().warning(f'asked the operator: {question.question}')

    def _on_operator_answer(self, question: OperatorQuestion, future) -> None:
        try:
            response = future.result()
            answer = ANSWERS[response.answer]
        except Exception as e:  # noqa: BLE001 - a broken answer is no answer: keep holding
            self.get_logger().error(f'operator request failed: {e!r}')
            return
        now = self.get_clock().now().nanoseconds * 1e-9
        if self._executor.arbiter.operator_answered(question.episode, answer, response.automatic,
                                                    response.note, now):
            who = 'auto-answer policy' if response.automatic else 'operator'
            self.get_logger().warning(f'{who} answered {answer}: {response.note}')

    def _on_restart(self, request, response):
        response.success = self._executor is not None and self._executor.arbiter.restart()
        response.message = 'task restarted' if response.success else \
            'nothing to restart: the task has not ended'
        return response

    def _on_hand_back(self, request, response):
        now = self.get_clock().now().nanoseconds * 1e-9
        response.success = self._executor is not None and self._executor.arbiter.hand_back(now)
        response.message = 'control handed back; resuming on a fresh assessment' \
            if response.success else 'control was not handed over'
        return response

    def _publish_status(self, now: float) -> None:
        status = TaskStatus()
        status.header.stamp = self.get_clock().now().to_msg()
        status.robot = self._robot
        status.end_effector_speed = self._ee_speed
        if self._executor is None:
            status.state = State.HOLDING if self._task is None else State.IDLE
            status.reason = self._task_error or 'waiting for joint states'
            status.action_count = len(self._task.actions) if self._task else 0
        else:
            arbiter = self._executor.arbiter
            status.state = int(arbiter.state)
            status.current_action = self._executor.current_action
            status.action_index = arbiter.action_index
            status.action_count = arbiter.action_count
            status.active_mitigation = arbiter.active_mitigation
            status.reason = arbiter.reason
            status.at_safe_pose = self._executor.at_safe_pose(self._measured_task_joints())
            if arbiter.question is not None:
                status.operator_question = arbiter.question.question
                status.operator_answer = arbiter.answer
                status.operator_automatic = arbiter.answer_automatic
                status.operator_note = arbiter.answer_note
        status.state_name = State(status.state).name.lower()
        key = (status.state, status.current_action, status.active_mitigation, status.reason,
               status.at_safe_pose, status.operator_answer)
        if key != self._last_status_key:
            self.get_logger().info(f'[{status.state_name}] {status.current_action}: '
                                   f'{status.reason}')
        elif now - self._last_status_time < STATUS_PERIOD:
            return
        self._last_status_key = key
        self._last_status_time = now
        self._status_pub.publish(status)


def main(args=None) -> None:
    run_node(TaskExecutorNode, args)


if __name__ == '__main__':
    main()
