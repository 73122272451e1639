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

Input watchdogs (task_executor/watchdog.py; heartbeat stamps, not DDS deadlines, see there):
the control loop also holds when the safety reports stop (`report_timeout`), and a wall-time
timer watches the sim clock, because when the simulator dies the sim-time control loop stops
with it. A clock stopped for `clock_timeout` wall seconds is a reported fault and a hold; sim
time going back means the simulator restarted with a fresh world, so the executor starts over
from the measured joints and the first action, again only on a fresh, safe assessment. The
timer also publishes the watchdog's view on /diagnostics ("task_executor: input watchdog"), so
a fault is reported even while the reporter or the clock is down. A hold is a protective stop:
every joint at rest within `stop_time`, from the measured joints only when the loop is on time
(see ON_TIME_WALL).

Speed and separation monitoring (task_executor/separation.py, task_executor/executor.py): the
person hazard's measured distance on `hazards` (the detector's depth evidence) feeds the
SeparationMonitor, and every control tick takes its verdict: full speed, a reduced speed that
keeps the separation above S_p, or a protective stop. The verdict is published latched on
`separation_state` (on change and at 10 Hz) and on /diagnostics ("task_executor: speed and
separation"). Hazard arrays without a person distance (depth off, nobody there) leave the
executor as without monitoring.

Impostors (safety_common.publisher_watch): decisions may come only from `decision_publishers`,
hazards (the person distances) only from `hazard_publishers`, joint commands only from
`joint_command_publishers` (this node), and the operator service may
have one server, of `operator_servers`. While the graph or the decisions' sequence numbers show
anyone else, the executor holds (an input fault naming the impostor, ERROR on /diagnostics),
acts on no decision and takes no distance that came meanwhile, asks the operator nothing and
takes no answer.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from safety_common import qos
from safety_common.run import run_node
from safety_common.parameters import declare_all
from safety_common.publisher_watch import PUBLISHER, SERVER, RosPublisherWatch, channel_watches
from safety_common.timeutil import stamp_to_sec
from safety_interfaces.msg import (HazardArray, MitigationDecision, SafetyReport,
                                   SeparationState, TaskStatus)
from safety_interfaces.srv import OperatorRequest
from task_executor.arbitration import (ABORT, ASK_HELP, CONTINUE, SLOW_DOWN, Arbiter,
                                      DecisionView, OperatorQuestion, State)
from task_executor.executor import TaskExecutor
from task_executor.kinematics import TcpJacobian
from task_executor.parameters import NODE_NAME, PARAMETERS, SEPARATION_OWN, SEPARATION_PREFIX
from task_executor.separation import (SEPARATION_PARAMETERS, SeparationMonitor,
                                      SeparationParameters, SeparationResult)
from task_executor.task import load_task
from task_executor.watchdog import ClockWatch, HeartbeatWatch

GRIPPER_JOINT = 'gripper_joint'
STATUS_PERIOD = 0.1  # seconds
WATCHDOG_PERIOD = 0.1  # wall seconds
DIAGNOSTICS_PERIOD = 1.0  # wall seconds
BRAKE_FROM_MAX_AGE = 0.05  # s: a joint state this fresh tells where the arm is for a stop
# s: a joint state stamped this far ahead of the loop's clock is its freshest news (the loop
# can take it before the /clock message of its instant); further ahead, it is not this world's
BRAKE_FROM_MAX_LEAD = 0.5
# wall s: a stop starts from the measurement only if it came, and the loop last ran, this
# recently. After a stall, stamps read fresh against a clock as old as they are, while the
# arm ran on: braking from there pulled iMETRO back at 0.5 m/s (test_fault_injection_graph)
ON_TIME_WALL = 0.05
DIAGNOSTIC_OK, DIAGNOSTIC_WARN, DIAGNOSTIC_ERROR, DIAGNOSTIC_STALE = 0, 1, 2, 3  # levels
WATCHED = {'decision_publishers': ('mitigation_decision', PUBLISHER),
           'hazard_publishers': ('hazards', PUBLISHER),
           'joint_command_publishers': ('joint_command', PUBLISHER),
           'operator_servers': ('operator_request', SERVER)}
ANSWERS = {OperatorRequest.Response.ANSWER_APPROVE: 'approve',
           OperatorRequest.Response.ANSWER_DENY: 'deny',
           OperatorRequest.Response.ANSWER_TAKE_OVER: 'take_over'}


#: the hazard of a person in the workspace (both hazard tables), which carries the distance
PERSON_HAZARD = 'human_enters_workspace'
FUTURE_STAMP_LIMIT = 10.0  # seconds a decision may be stamped ahead of the node clock
MITIGATION_PREFIXES = ('supervised_', 'teleoperated_', 'shared_autonomy_')
KNOWN_MITIGATIONS = (ABORT, SLOW_DOWN, ASK_HELP)


def decision_problem(msg, ahead: float) -> str:
    """Return why a MitigationDecision cannot be acted on ('' when it can).

    `ahead` is how far (s) its stamp lies ahead of this node's clock.
    """
    if msg.status != MitigationDecision.STATUS_OK:
        return ''  # a hold already
    numbers = {'autonomy_level': msg.autonomy_level, 'total_risk': msg.total_risk,
               'risk_threshold': msg.risk_threshold}
    numbers.update({f'action_utilities[{i}]': v for i, v in enumerate(msg.action_utilities)})
    numbers.update({f'hazard_risks[{i}]': v for i, v in enumerate(msg.hazard_risks)})
    bad = [f'{k}={v}' for k, v in numbers.items() if not math.isfinite(v)]
    if bad:
        return f'non-finite fields ({", ".join(bad)})'
    if ahead > FUTURE_STAMP_LIMIT:  # the clocks disagree (wall time against sim time?)
        return f'stamped {ahead:.2f} s ahead of this node\'s clock (limit {FUTURE_STAMP_LIMIT:g} s)'
    if msg.action == CONTINUE:
        return 'continue_task with mitigate set' if msg.mitigate else ''
    if msg.action not in KNOWN_MITIGATIONS and not msg.action.startswith(MITIGATION_PREFIXES):
        return f'unknown action {msg.action!r}'
    if not msg.mitigate:
        return f'{msg.action} without mitigate set'
    return ''


def person_distance(msg) -> tuple[float | None, bool]:
    """Return the smallest measured person distance (m) of a HazardArray (None without one),
    and whether the person hazard is there without a measured distance."""
    distances = [h.min_distance for h in msg.hazards if math.isfinite(h.min_distance)]
    unmeasured = any(h.name == PERSON_HAZARD and not math.isfinite(h.min_distance)
                     for h in msg.hazards)
    return (min(distances) if distances else None), unmeasured


def separation_parameters(params: dict) -> SeparationParameters:
    """Return the monitoring's terms from the node's parameters."""
    return SeparationParameters(**{
        p.name: params[p.name if p.name in SEPARATION_OWN else SEPARATION_PREFIX + p.name]
        for p in SEPARATION_PARAMETERS})


def separation_message(result: SeparationResult | None, robot: str, mode: int,
                       stamp) -> SeparationState:
    """Return the SeparationState of a verdict (None: not monitored)."""
    msg = SeparationState(robot=robot, mode=mode, speed_scale=1.0,
                          distance=math.nan, protective_distance=math.nan)
    msg.header.stamp = stamp
    if result is None:
        msg.reason = ('collaborative action: power and force limiting bounds the end effector'
                      if mode == SeparationState.MODE_EXEMPT
                      else 'no measured person distance: speed as without monitoring')
        return msg
    msg.verdict = result.kind
    msg.speed_scale = float(result.speed_scale)
    msg.allowed_speed = float(result.speed)
    msg.approach_speed = float(result.approach_speed)
    if result.separation is not None:
        msg.distance = float(result.separation)
    if result.protective_distance is not None:
        msg.protective_distance = float(result.protective_distance)
    msg.reason = result.reason
    return msg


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
        self._kinematics = None
        try:
            self._task = load_task(params['task_file'] or default_task_file(self._robot))
            for key in ('max_joint_velocity', 'max_joint_acceleration', 'tcp_lever_arms'):
                values = list(params[key])
                if len(values) != len(self._task.joint_names) or not all(
                        math.isfinite(v) and v > 0 for v in values):
                    raise ValueError(f'{key} needs {len(self._task.joint_names)} positive values, '
                                     f'got {values}')
            self._kinematics = (TcpJacobian(params['kinematics_model'], self._task.joint_names,
                                            params['tcp_site'])
                                if params['kinematics_model'] else None)
        except Exception as e:  # noqa: BLE001 - without a task the arm must stay still
            self._task = None
            self._task_error = f'cannot run the task: {e}'
            self.get_logger().error(self._task_error)
        self._executor: TaskExecutor | None = None
        self._decision: DecisionView | None = None
        self._measured: dict[str, float] = {}
        self._last_tick: float | None = None
        self._last_status_key = None
        self._last_status_time = -math.inf
        self._ee_speed = 0.0
        self._last_ee: tuple[float, np.ndarray] | None = None
        self._measured_velocity: dict[str, float] = {}
        self._measured_at: float | None = None
        self._measured_wall = -math.inf  # monotonic s of the last joint state
        self._last_tick_wall = -math.inf  # monotonic s of the last control tick
        self._reports = HeartbeatWatch('safety report', 'the safety_reporter',
                                       params['report_timeout'],
                                       'Holding: the operator cannot see what the robot does.')
        self._clock_watch = ClockWatch(params['clock_timeout'])
        self._sim_time = bool(self.get_parameter('use_sim_time').value)
        self._clock_fault = ''  # set by the wall-time watchdog
        self._report_fault = ''  # set by the control loop
        self._watch = RosPublisherWatch(self, channel_watches(NODE_NAME, params, WATCHED),
                                        self._on_watch_change)
        self._restart_note = ''
        self._last_diagnostics = (None, -math.inf)  # (message, wall time)
        self._ssm_error = ''
        self._separation: SeparationMonitor | None = None
        if params['ssm_enabled']:
            try:
                self._separation = SeparationMonitor(separation_parameters(params))
            except ValueError as e:  # a monitor that cannot be built must not be skipped
                self._ssm_error = f'speed and separation monitoring unusable: {e}'
                self.get_logger().error(self._ssm_error)
        self._ssm_state: SeparationState | None = None
        self._last_ssm_key = None
        self._last_ssm_time = -math.inf

        self._command_pub = self.create_publisher(JointState, 'joint_command', qos.COMMAND)
        self._status_pub = self.create_publisher(TaskStatus, 'task_status', qos.LATCHED)
        self.create_subscription(MitigationDecision, 'mitigation_decision',
                                 self._watch.callback('mitigation_decision', self._on_decision),
                                 qos.LATCHED)
        self.create_subscription(JointState, 'joint_states', self._on_joint_states,
                                 qos.LATEST_STATE)
        # every pose for the governor's measured speed (depth 1 would average over a stall)
        self.create_subscription(PoseStamped, 'sim/end_effector_pose', self._on_ee_pose,
                                 qos.SENSOR_DATA)
        self.create_subscription(SafetyReport, 'safety_report', self._on_report, qos.LATCHED)
        self._separation_pub = self.create_publisher(SeparationState, 'separation_state',
                                                     qos.LATCHED)
        if self._separation is not None:
            self.create_subscription(HazardArray, 'hazards',
                                     self._watch.callback('hazards', self._on_hazards),
                                     qos.LATCHED)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics',
                                                      qos.EVENT_STREAM)
        self.add_post_set_parameters_callback(self._on_parameters_set)
        self._operator = self.create_client(OperatorRequest, 'operator_request')
        self._asked_episode = 0
        self.create_service(Trigger, '~/restart', self._on_restart)
        self.create_service(Trigger, '~/hand_back', self._on_hand_back)
        self.create_timer(1.0 / params['control_rate'], self._on_control_tick)
        self.create_timer(WATCHDOG_PERIOD, self._on_watchdog,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _on_decision(self, msg: MitigationDecision, suspect: bool = False) -> None:
        stamp = stamp_to_sec(msg.header.stamp)
        now = self.get_clock().now().nanoseconds * 1e-9
        problem = 'it came while an impostor publishes decisions' if suspect \
            else decision_problem(msg, stamp - now)
        if problem:  # an untrustworthy decision is a fault: hold, and say why
            self.get_logger().error(f'rejected decision: {problem}', throttle_duration_sec=2.0)
        self._decision = DecisionView(  # a stamp a little ahead ages from now, not the future
            action=msg.action, mitigate=msg.mitigate,
            ok=msg.status == MitigationDecision.STATUS_OK and not problem,
            stamp=min(stamp, now),
            explanation=f'rejected decision: {problem}' if problem else msg.explanation)

    def _on_hazards(self, msg: HazardArray, suspect: bool = False) -> None:
        if suspect or msg.detector_status == HazardArray.STATUS_ERROR:
            return  # no assessment: the reading ages (and the decision holds)
        distance, unmeasured = person_distance(msg)
        if distance is None and unmeasured and self._separation.tracking:
            return  # the tracked person is still there, unmeasured: the reading ages (a hold)
        try:
            self._separation.observe(stamp_to_sec(msg.header.stamp), distance)
        except Exception as e:  # noqa: BLE001 - a reading that breaks the monitor is a fault
            self._ssm_error = f'speed and separation monitoring failed on a reading: {e!r}'
            self.get_logger().error(self._ssm_error, throttle_duration_sec=2.0)

    def _separation_verdict(self, now: float) -> SeparationResult | None:
        """Return this tick's monitoring verdict, None without a measured person distance."""
        if self._separation is None or not self._separation.tracking:
            return None
        return self._separation.assess(now)

    def _on_report(self, msg: SafetyReport) -> None:
        self._reports.beat(stamp_to_sec(msg.header.stamp))

    def _on_joint_states(self, msg: JointState) -> None:
        self._measured.update({n: p for n, p in zip(msg.name, msg.position) if math.isfinite(p)})
        self._measured_velocity = {n: v for n, v in zip(msg.name, msg.velocity)
                                   if math.isfinite(v)}
        self._measured_at = stamp_to_sec(msg.header.stamp)
        self._measured_wall = time.monotonic()

    def _brake_from(self, measured: list[float] | None, now: float,
                    on_time: bool) -> list[float] | None:
        """Return where the arm is now, from a fresh measurement moved on by its velocity.

        None unless the loop is `on_time` and the joint state came within ON_TIME_WALL.
        """
        age = now - self._measured_at if self._measured_at is not None else math.inf
        if measured is None or not on_time \
                or time.monotonic() - self._measured_wall > ON_TIME_WALL \
                or not -BRAKE_FROM_MAX_LEAD <= age <= BRAKE_FROM_MAX_AGE:
            return None  # an old measurement would pull the arm back: brake from the command
        return [q + self._measured_velocity.get(n, 0.0) * max(age, 0.0)
                for n, q in zip(self._task.joint_names, measured)]

    def _on_ee_pose(self, msg: PoseStamped) -> None:
        t = stamp_to_sec(msg.header.stamp)
        p = np.array([msg.pose.position.x, msg.pose.position.y, msg.pose.position.z])
        if not np.all(np.isfinite(p)):  # unknown speed: the governor must slow down, not speed up
            self.get_logger().error(f'end-effector pose is not finite ({p.tolist()}); treating '
                                    'its speed as unknown', throttle_duration_sec=2.0)
            self._ee_speed, self._last_ee = math.inf, None
            return
        if self._last_ee is not None and t > self._last_ee[0]:
            self._ee_speed = float(np.linalg.norm(p - self._last_ee[1]) / (t - self._last_ee[0]))
        self._last_ee = (t, p)

    def _measured_task_joints(self) -> list[float] | None:
        if self._task is None or not all(n in self._measured for n in self._task.joint_names):
            return None
        return [self._measured[n] for n in self._task.joint_names]

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _clock_went_back(self, now: float) -> bool:
        """Check the sim clock; start over (and return True) if the simulator restarted."""
        if not self._sim_time:
            return False
        before = self._clock_watch.observe(now, time.monotonic())
        if before is None:
            return False
        self._restart_note = (f'the simulator restarted (sim time went back from {before:.2f} s '
                              f'to {now:.2f} s) with a fresh world: the task starts over from its '
                              'first action, on a fresh, safe assessment')
        self.get_logger().error(self._restart_note)
        # everything measured or decided belongs to the old world
        self._executor = None
        self._decision = None
        self._measured.clear()
        self._measured_at = None
        self._last_ee, self._ee_speed = None, 0.0
        self._last_tick = None
        self._last_status_time = -math.inf
        self._reports.reset()
        self._asked_episode = 0
        if self._separation is not None:
            self._separation = SeparationMonitor(self._separation.params)
        return True

    @property
    def _impostor_fault(self) -> str:
        problem = self._watch.problem()
        return f'impostor: {problem}' if problem else ''

    @property
    def _input_fault(self) -> str:
        return self._impostor_fault or self._clock_fault or self._report_fault \
            or self._ssm_error

    def _on_watch_change(self) -> None:
        """Hold at once when an impostor appears (the control loop would, a tick later)."""
        fault = self._impostor_fault
        if fault and self._executor is not None and self._executor.arbiter.fault(self._now(),
                                                                                 fault):
            self._publish_status(self._now(), force=True)

    def _on_watchdog(self) -> None:
        """Wall-time checks: the sim clock (its stop freezes the control loop) and diagnostics."""
        now = self._now()
        self._clock_went_back(now)
        fault = self._clock_watch.fault(time.monotonic()) if self._sim_time else ''
        if fault and fault != self._clock_fault:
            self.get_logger().error(f'input fault: {fault}')
            if self._executor is not None:
                self._executor.arbiter.fault(now, fault)
            self._clock_fault = fault
            self._publish_status(now, force=True)  # the control loop cannot: it is frozen
        self._clock_fault = fault
        self._publish_diagnostics(now)

    def _on_control_tick(self) -> None:
        now = self._now()
        if self._clock_went_back(now):
            self._publish_status(now)
            return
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
                    max_acceleration=self._params['max_joint_acceleration'],
                    lever_arms=self._params['tcp_lever_arms'],
                    stop_time=self._params['stop_time'],
                    tcp_speed_model=self._kinematics.speed if self._kinematics else None,
                    max_tick_time=self._params['max_tick_time'])
                self._last_tick = now
            self._publish_status(now)
            return
        dt = now - self._last_tick if self._last_tick is not None else 0.0
        self._last_tick = now
        wall = time.monotonic()
        on_time = wall - self._last_tick_wall <= ON_TIME_WALL
        self._last_tick_wall = wall
        if dt < 0.0 or dt > 1.0:  # sim time jumped (reset): do not integrate a huge step
            dt = 0.0
        fault = self._reports.fault(now)
        if fault and fault != self._report_fault:
            self.get_logger().error(f'input fault: {fault}')
        self._report_fault = fault
        separation = self._separation_verdict(now)
        command = self._executor.tick(now, dt, self._decision, measured, self._ee_speed,
                                      self._input_fault, self._brake_from(measured, now, on_time),
                                      separation)
        exempt = separation is not None and self._executor.separation_exempt()
        self._publish_separation(now, None if exempt else separation,
                                 SeparationState.MODE_EXEMPT if exempt
                                 else SeparationState.MODE_INACTIVE if separation is None
                                 else SeparationState.MODE_ACTIVE)
        self._ask_operator_if_needed()
        msg = JointState()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.name = list(command.joint_names) + [GRIPPER_JOINT]
        msg.position = list(command.positions) + [command.gripper]
        # the robot's driver moves each setpoint on along its velocity until the next tick
        msg.velocity = list(command.velocities) + [0.0]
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
            elif param.name == 'stop_time':
                self._params[param.name] = param.value
                if self._executor is not None:
                    self._executor.stop_time = param.value
            elif param.name == 'report_timeout':
                self._reports.timeout = param.value
            elif param.name == 'clock_timeout':
                self._clock_watch.timeout = param.value

    def _ask_operator_if_needed(self) -> None:
        arbiter = self._executor.arbiter
        question = arbiter.question
        if question is None or question.episode == self._asked_episode \
                or arbiter.state != State.WAITING_FOR_OPERATOR:
            return
        if self._watch.problem('operator_request'):  # it would reach the impostor, or not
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
        impostor = self._watch.problem('operator_request')
        if impostor:  # the answer may be the impostor's: ask again once it is gone
            self.get_logger().error(f'operator answer ignored: {impostor}')
            if self._asked_episode == question.episode:
                self._asked_episode = 0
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

    def _publish_diagnostics(self, now: float) -> None:
        """Publish the watchdog's view: on change, and every DIAGNOSTICS_PERIOD wall seconds."""
        decision = self._decision
        arbiter = self._executor.arbiter if self._executor is not None else None
        impostor = self._impostor_fault
        stale = self._input_fault or ('' if arbiter is None
                                      else arbiter.decision_fault(decision, now))
        message = stale or 'all inputs fresh'
        ssm = self._ssm_state
        wall = time.monotonic()
        key = (message, None if ssm is None else (ssm.mode, ssm.verdict))
        if key == self._last_diagnostics[0] and wall - self._last_diagnostics[1] \
                < DIAGNOSTICS_PERIOD:
            return
        self._last_diagnostics = (key, wall)
        report_age = self._reports.age(now)
        values = [('decision_age', 'none' if decision is None else f'{now - decision.stamp:.3f}'),
                  ('report_age', 'none' if report_age is None else f'{report_age:.3f}'),
                  ('clock_stalled_for', f'{self._clock_watch.stalled_for(wall):.3f}'),
                  ('state', 'not started' if arbiter is None else arbiter.state.name.lower())]
        array = DiagnosticArray()
        array.header.stamp = self.get_clock().now().to_msg()
        array.status.append(DiagnosticStatus(
            level=bytes([DIAGNOSTIC_ERROR if impostor else DIAGNOSTIC_STALE if stale
                         else DIAGNOSTIC_OK]),
            name='task_executor: input watchdog', message=message, hardware_id=self._robot,
            values=[KeyValue(key=k, value=v) for k, v in values]))
        array.status.append(self._separation_diagnostic(ssm))
        self._diagnostics_pub.publish(array)

    def _separation_diagnostic(self, ssm: SeparationState | None) -> DiagnosticStatus:
        """The monitoring on /diagnostics: WARN while it slows or stops the robot."""
        if self._ssm_error or ssm is None:
            message = self._ssm_error or ('off (ssm_enabled false)' if self._separation is None
                                          else 'no verdict yet')
            level = DIAGNOSTIC_ERROR if self._ssm_error else DIAGNOSTIC_OK
            values = []
        else:
            message = ssm.reason
            level = DIAGNOSTIC_WARN if ssm.verdict in ('reduced', 'stop', 'hold') \
                else DIAGNOSTIC_OK
            values = [('verdict', ssm.verdict or 'inactive'),
                      ('distance', f'{ssm.distance:.3f}'),
                      ('approach_speed', f'{ssm.approach_speed:.3f}'),
                      ('protective_distance', f'{ssm.protective_distance:.3f}'),
                      ('speed_scale', f'{ssm.speed_scale:.3f}')]
        return DiagnosticStatus(level=bytes([level]), name='task_executor: speed and separation',
                                message=message, hardware_id=self._robot,
                                values=[KeyValue(key=k, value=v) for k, v in values])

    def _publish_separation(self, now: float, result: SeparationResult | None,
                            mode: int) -> None:
        """Publish the monitoring's verdict: on change, and every STATUS_PERIOD."""
        msg = separation_message(result, self._robot, mode, self.get_clock().now().to_msg())
        self._ssm_state = msg
        key = (msg.mode, msg.verdict, round(msg.speed_scale, 2),
               round(msg.distance, 2) if math.isfinite(msg.distance) else None)
        if key == self._last_ssm_key and now - self._last_ssm_time < STATUS_PERIOD:
            return
        if key[:2] != (self._last_ssm_key or (None, None))[:2]:
            self.get_logger().info(f'speed and separation: {msg.reason}')
        self._last_ssm_key, self._last_ssm_time = key, now
        self._separation_pub.publish(msg)

    def _publish_status(self, now: float, force: bool = False) -> None:
        status = TaskStatus()
        status.header.stamp = self.get_clock().now().to_msg()
        status.robot = self._robot
        status.end_effector_speed = self._ee_speed
        if self._executor is None:
            status.state = State.HOLDING if self._task is None else State.IDLE
            status.reason = self._task_error or '; '.join(
                filter(None, (self._restart_note, 'waiting for joint states')))
            status.action_count = len(self._task.actions) if self._task else 0
        else:
            arbiter = self._executor.arbiter
            status.state = int(arbiter.state)
            status.current_action = self._executor.current_action
            status.action_index = arbiter.action_index
            status.action_count = arbiter.action_count
            status.active_mitigation = arbiter.active_mitigation
            status.reason = arbiter.reason
            if arbiter.state == State.IDLE and self._restart_note:
                status.reason = f'{self._restart_note}; {arbiter.reason}'
            elif arbiter.state != State.IDLE:
                self._restart_note = ''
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
        elif now - self._last_status_time < STATUS_PERIOD and not force:
            return
        self._last_status_key = key
        self._last_status_time = now
        self._status_pub.publish(status)


def main(args=None) -> None:
    run_node(TaskExecutorNode, args)


if __name__ == '__main__':
    main()
