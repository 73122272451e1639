"""rclpy node over the ROS-free simulation cores: the /clock source of the safety graph.

``environment`` (read-only) picks the core: ``lunar_habitat`` runs ``LunarHabitatSim`` (iMETRO,
camera frame ``workspace_camera``), ``household`` runs ``HouseholdSim`` (Valkyrie, camera frame
``head_camera``, the passer-by entering at ``astronaut_entry_time``). Topics are the same for both.

The node runs on WALL time (a steady-clock timer every 10 ms) and steps the physics so that sim
time advances ``real_time_factor`` times as fast as wall time. Everything it publishes is stamped
with sim time:

    /clock                     rosgraph_msgs/Clock        every tick
    camera/image_raw           sensor_msgs/Image (rgb8)   camera_rate, sensor-data QoS
    room_camera/image_raw      sensor_msgs/Image (rgb8)   household only, as camera/image_raw, the
                                                          fixed camera above the workspace (rendered
                                                          only while someone subscribes)
    approach_camera/image_raw  sensor_msgs/Image (rgb8)   lunar only, likewise: the approach lane
                                                          beyond the workspace's edge
    <cam>/camera_info          sensor_msgs/CameraInfo     beside each colour image (<cam>: camera,
                                                          room_camera, approach_camera), same stamp
    <cam>/depth/image_rect_raw sensor_msgs/Image (32FC1)  depth_enabled: metres, NaN invalid (REP
                                                          118), registered to the colour image,
                                                          rendered only while someone subscribes
    <cam>/depth/camera_info    sensor_msgs/CameraInfo     with each depth frame, same stamp
    joint_states               sensor_msgs/JointState     joint_state_rate
    sim/end_effector_pose      geometry_msgs/PoseStamped  joint_state_rate, frame "world"
    sim/ground_truth_hazards   safety_interfaces/HazardArray  camera_rate (evaluation only)

and it subscribes to ``joint_command`` (sensor_msgs/JointState, name[] + position[], optionally
velocity[]): known joints get new position targets, which move on along the velocities from the
message's stamp for up to ``command_lookahead`` s (safety_sim/servo.py); unknown names are
logged (throttled) and ignored, a message with a NaN/inf value is rejected whole.

Only the nodes of ``joint_command_publishers`` may command the arm (safety_common.publisher_watch:
the graph's publishers and the messages' sequence numbers). While anyone else publishes
joint_command the node refuses every joint command (their messages cannot be told apart: the
arm stays where its last accepted setpoint leads it) and reports the impostor, logged and as
``sim_node: joint_command publishers`` (ERROR) on /diagnostics, until it is gone.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped
from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                SetParametersResult)
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock as ClockMsg
from safety_interfaces.msg import GroundTruthSafety, Hazard, HazardArray
from sensor_msgs.msg import CameraInfo, Image, JointState

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

from safety_common import qos
from safety_common.publisher_watch import PUBLISHER, RosPublisherWatch, channel_watches
from safety_common.run import run_node
from .gl import RenderingUnavailable, check_rendering
from safety_common.timeutil import stamp_to_sec
from .household import HouseholdSim
from .parameters import NODE_NAME, PARAMETERS, scene_kwargs, validate
from .simulation import LunarHabitatSim

TICK_PERIOD = 0.01  # s of wall time between physics updates
MAX_CATCH_UP = 0.25  # s of sim time stepped at most in one tick (no spiral of death)


def stamp(t: float) -> Time:
    """builtin_interfaces/Time for ``t`` seconds."""
    ns = int(round(t * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


class SimNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__(NODE_NAME, **kwargs)
        self.params = self._declare_parameters()
        if self.get_parameter("use_sim_time").value:
            # this node is the clock source; on sim time its own timer would never fire
            self.get_logger().warning("use_sim_time is ignored: sim_node runs on wall time and publishes /clock")
            self.set_parameters([Parameter("use_sim_time", Parameter.Type.BOOL, False)])
        p = self.params
        self.sim = make_sim(p)
        self.sim.servo.lookahead = p["command_lookahead"]
        self.finished = False

        self._clock_pub = self.create_publisher(ClockMsg, "/clock", qos.CLOCK)
        self._image_pub = self.create_publisher(Image, "camera/image_raw", qos.SENSOR_DATA)
        self._extra_image_pubs = {name: self.create_publisher(Image, f"{name}/image_raw", qos.SENSOR_DATA)
                                  for name in self.sim.extra_camera_names}
        self._rgbd = RgbdPublishers(self, self.sim, p["depth_enabled"], p["depth_noise_seed"])
        self._joint_pub = self.create_publisher(JointState, "joint_states", qos.EVENT_STREAM)
        self._ee_pub = self.create_publisher(PoseStamped, "sim/end_effector_pose", qos.EVENT_STREAM)
        self._hazard_pub = self.create_publisher(HazardArray, "sim/ground_truth_hazards", qos.EVENT_STREAM)
        self._safety_pub = self.create_publisher(GroundTruthSafety, "sim/ground_truth_safety", qos.EVENT_STREAM)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, "/diagnostics", qos.EVENT_STREAM)
        self._watch = RosPublisherWatch(self, channel_watches(
            NODE_NAME, p, {"joint_command_publishers": ("joint_command", PUBLISHER)}),
            self._publish_watch_diagnostics)
        self._last_watch_diagnostics = -math.inf  # monotonic s
        self.create_subscription(JointState, "joint_command",
                                 self._watch.callback("joint_command", self._on_joint_command), qos.COMMAND)

        self._camera_period = 1.0 / p["camera_rate"]
        self._joint_period = 1.0 / p["joint_state_rate"]
        self._next_camera = 0.0
        self._next_joint = 0.0
        self._steps_done = 0
        self._wall_clock = Clock(clock_type=ClockType.STEADY_TIME)
        self._publish(force=True)  # t = 0 (also creates the renderer, which takes a moment)
        self._wall_start = time.monotonic()
        self._waiting_for_graph = bool(p["wait_for_graph"])
        self._timer = self.create_timer(TICK_PERIOD, self._on_tick, clock=self._wall_clock)
        self.get_logger().info(
            f"{p['environment']} sim: scenario={p['scenario']} seed={p['seed']} "
            f"person entry at {self.sim.human_entry_time:.2f} s sim, "
            f"real_time_factor={p['real_time_factor']}, duration={p['duration']}, "
            f"lighting x{self.sim.lighting_scale:.2f}{' (randomised)' if p['randomize_lighting'] else ''}")

    # ------------------------------------------------------------------ parameters
    def _declare_parameters(self) -> dict:
        # accept an integer for a float parameter (``-p duration:=5``): promote the override
        overrides = getattr(self, "_parameter_overrides", None)
        if isinstance(overrides, dict):
            for spec in PARAMETERS:
                given = overrides.get(spec.name)
                if (isinstance(spec.default, float) and given is not None
                        and given.type_ == Parameter.Type.INTEGER):
                    overrides[spec.name] = Parameter(spec.name, Parameter.Type.DOUBLE, float(given.value))
        values = {}
        for spec in PARAMETERS:
            descriptor = ParameterDescriptor(description=spec.description, read_only=True)
            if spec.choices:
                descriptor.additional_constraints = "one of: " + ", ".join(spec.choices)
            if isinstance(spec.default, float) and spec.minimum is not None:
                descriptor.floating_point_range = [FloatingPointRange(
                    from_value=float(spec.minimum), to_value=float(spec.maximum), step=0.0)]
            elif isinstance(spec.default, int) and not isinstance(spec.default, bool) and spec.minimum is not None:
                descriptor.integer_range = [IntegerRange(
                    from_value=int(spec.minimum), to_value=int(spec.maximum), step=0)]
            values[spec.name] = self.declare_parameter(spec.name, spec.default, descriptor).value
        reasons = validate(values)
        if reasons:
            raise ValueError("invalid parameters: " + "; ".join(reasons))
        self.add_on_set_parameters_callback(self._on_set_parameters)
        return values

    def _on_set_parameters(self, params) -> SetParametersResult:
        reasons = validate({p.name: p.value for p in params})
        return SetParametersResult(successful=not reasons, reason="; ".join(reasons))

    # ------------------------------------------------------------------ command input
    def _publish_watch_diagnostics(self) -> None:
        problem = self._watch.problem()
        self._last_watch_diagnostics = time.monotonic()
        array = DiagnosticArray(status=[DiagnosticStatus(
            level=bytes([2 if problem else 0]), name="sim_node: joint_command publishers",  # ERROR, OK
            message=f"joint commands refused: impostor: {problem}" if problem else "only the allowed publishers",
            hardware_id=self.params["environment"])])
        array.header.stamp = stamp(self.sim.time)
        self._diagnostics_pub.publish(array)

    def _on_joint_command(self, msg: JointState, suspect: bool = False) -> None:
        problem = self._watch.problem()
        if suspect or problem:  # maybe the impostor's command: the arm must not follow it
            self.get_logger().error(f"joint_command refused: impostor: {problem}", throttle_duration_sec=1.0)
            if time.monotonic() - self._last_watch_diagnostics >= 1.0:
                self._publish_watch_diagnostics()
            return
        if len(msg.position) != len(msg.name) or len(msg.velocity) not in (0, len(msg.name)):
            self.get_logger().warning(
                f"joint_command rejected: {len(msg.name)} names but {len(msg.position)} "
                f"positions and {len(msg.velocity)} velocities", throttle_duration_sec=2.0)
            return
        targets = dict(zip(msg.name, (float(v) for v in msg.position)))
        velocities = dict(zip(msg.name, (float(v) for v in msg.velocity)))
        bad = [n for n in targets
               if not (math.isfinite(targets[n]) and math.isfinite(velocities.get(n, 0.0)))]
        if bad:
            self.get_logger().error(
                f"joint_command rejected: non-finite positions or velocities for {bad}; "
                "nothing applied", throttle_duration_sec=1.0)
            return
        # a stamped command moves on along its velocity from its stamp; an unstamped one from now
        stamp = stamp_to_sec(msg.header.stamp)
        unknown = self.sim.set_joint_targets(targets, velocities,
                                             stamp if 0.0 < stamp <= self.sim.time else None)
        if unknown:
            self.get_logger().warning(f"joint_command: ignoring unknown joints {unknown}",
                                      throttle_duration_sec=5.0)

    # ------------------------------------------------------------------ stepping / publishing
    def _on_tick(self) -> None:
        if self.finished:
            return
        if self._waiting_for_graph:
            if self.count_publishers("joint_command") == 0 \
                    or self.count_subscribers("camera/image_raw") == 0 \
                    or self.count_subscribers("sim/ground_truth_hazards") \
                    < self.params["wait_for_evaluators"]:
                return
            self._waiting_for_graph = False
            self._wall_start = time.monotonic()  # the scenario's clock starts now
            self.get_logger().info("graph ready: simulation started")
        rtf = self.params["real_time_factor"]
        dt = self.sim.timestep
        wanted = int((time.monotonic() - self._wall_start) * rtf / dt) - self._steps_done
        max_steps = max(1, int(MAX_CATCH_UP / dt))
        if wanted > max_steps:
            # fell behind (slow machine): drop the backlog instead of accelerating later
            self.get_logger().warning("sim is slower than real_time_factor; dropping backlog",
                                      throttle_duration_sec=5.0)
            self._steps_done += wanted - max_steps
            wanted = max_steps
        duration = self.params["duration"]
        if duration > 0:
            wanted = min(wanted, max(0, int(round(duration / dt)) - self.sim.step_count))
        if wanted > 0:
            self.sim.step(wanted)
            self._steps_done += wanted
            self._publish()
        if duration > 0 and self.sim.step_count >= int(round(duration / dt)):
            self.finished = True
            self.get_logger().info(f"duration {duration} s sim reached; exiting")
            raise SystemExit(0)

    def _publish(self, force: bool = False) -> None:
        t = self.sim.time
        header_stamp = stamp(t)
        self._clock_pub.publish(ClockMsg(clock=header_stamp))
        if force or t >= self._next_joint - 1e-9:
            self._next_joint = _next_time(self._next_joint, self._joint_period, t)
            self._publish_joint_state(header_stamp)
            self._publish_safety_truth(header_stamp)
        if force or t >= self._next_camera - 1e-9:
            self._next_camera = _next_time(self._next_camera, self._camera_period, t)
            self._publish_camera(header_stamp)
            self._publish_ground_truth(header_stamp)

    def _publish_joint_state(self, header_stamp: Time) -> None:
        names, pos = self.sim.joint_positions()
        _, vel = self.sim.joint_velocities()
        msg = JointState()
        msg.header.stamp = header_stamp
        msg.name = names
        msg.position = [float(v) for v in pos]
        msg.velocity = [float(v) for v in vel]
        self._joint_pub.publish(msg)

        p, q = self.sim.end_effector_pose()
        pose = PoseStamped()
        pose.header.stamp = header_stamp
        pose.header.frame_id = "world"
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = (float(v) for v in p)
        pose.pose.orientation.w, pose.pose.orientation.x, pose.pose.orientation.y, pose.pose.orientation.z = (
            float(v) for v in q)
        self._ee_pub.publish(pose)

    def _publish_safety_truth(self, header_stamp: Time) -> None:
        monitor = self.sim.safety
        msg = GroundTruthSafety()
        msg.header.stamp = header_stamp
        msg.header.frame_id = "world"
        msg.min_human_distance, msg.nearest_human = monitor.human_separation()
        msg.distance_cap = monitor.distmax
        if msg.min_human_distance >= monitor.distmax:
            msg.nearest_human = ""
        msg.robot_contacts = monitor.take_contacts()
        msg.end_effector_speed = self.sim.end_effector_speed()
        self._safety_pub.publish(msg)

    def _publish_camera(self, header_stamp: Time) -> None:
        # the extra views first: a detector joining them to the main view finds them current
        for name, pub in self._extra_image_pubs.items():
            if pub.get_subscription_count() > 0:
                pub.publish(_image_msg(self.sim.render_camera(name), header_stamp, name))
        self._rgbd.publish(header_stamp, {name: pub.get_subscription_count() > 0
                                          for name, pub in self._extra_image_pubs.items()})
        self._image_pub.publish(_image_msg(self.sim.render_camera(), header_stamp, self.sim.camera_name))

    def _publish_ground_truth(self, header_stamp: Time) -> None:
        msg = HazardArray()
        msg.header.stamp = header_stamp
        msg.header.frame_id = "world"
        msg.environment = self.sim.environment
        msg.detector_status = HazardArray.STATUS_OK
        msg.status_message = ""
        msg.hazards = [
            Hazard(name=name, source="ground_truth", confidence=1.0, likelihood=0, consequence=0, risk=0.0)
            for name in self.sim.ground_truth_hazards()
        ]
        self._hazard_pub.publish(msg)

    def destroy_node(self) -> None:
        self.sim.close()
        super().destroy_node()


def make_sim(p: dict):
    """The simulation core the parameters ``p`` ask for (already validated)."""
    common = dict(seed=p["seed"], scenario=p["scenario"], camera_width=p["camera_width"],
                  camera_height=p["camera_height"], lighting_scale=p["lighting_scale"],
                  randomize_lighting=p["randomize_lighting"], randomize_objects=p["randomize_objects"],
                  appearance=p["appearance"], **scene_kwargs(p))
    if p["environment"] == "household":
        return HouseholdSim(person_entry_time=p["astronaut_entry_time"], **common)
    return LunarHabitatSim(astronaut_entry_time=p["astronaut_entry_time"], **common)


def _next_time(scheduled: float, period: float, now: float) -> float:
    """Next publication time: keep the grid, but skip ahead if we fell more than a period behind."""
    nxt = scheduled + period
    if nxt <= now:
        nxt = now + period
    return nxt


class RgbdPublishers:
    """Each camera's camera_info, and its depth stream with its own camera_info.

    Topics follow the colour image's: ``camera/...`` for the scene's camera, ``<name>/...`` for
    an extra one. Every message of one instant carries that instant's stamp and the colour
    image's frame_id: the depth is rendered from the same MuJoCo camera, registered to the colour
    image pixel for pixel, and both share the intrinsics (optical convention: x right, y down,
    z forward). A camera_info goes out while its image does or someone subscribes to it; a depth
    frame is rendered only while its image or camera_info has a subscriber (its noise stream then
    advances: the frames repeat for a seed and a subscription pattern).
    """

    def __init__(self, node: Node, sim, depth_enabled: bool, noise_seed: int) -> None:
        self.sim = sim
        self.depth_enabled = bool(depth_enabled)
        sim.configure_depth(noise_seed=noise_seed)
        self._info_msgs = {name: _camera_info_msg(sim.camera_info(name), name)
                           for name in sim.camera_names}
        self._info_pubs, self._depth_pubs = {}, {}
        for name in sim.camera_names:
            base = "camera" if name == sim.camera_name else name
            self._info_pubs[name] = node.create_publisher(CameraInfo, f"{base}/camera_info", qos.SENSOR_DATA)
            if self.depth_enabled:
                self._depth_pubs[name] = (
                    node.create_publisher(Image, f"{base}/depth/image_rect_raw", qos.SENSOR_DATA),
                    node.create_publisher(CameraInfo, f"{base}/depth/camera_info", qos.SENSOR_DATA))

    def publish(self, header_stamp: Time, extra_images_out: dict) -> None:
        """Publish this instant's camera_infos and depth frames (the colour images' stamp)."""
        for name in self.sim.camera_names:
            info = self._info_msgs[name]
            info.header.stamp = header_stamp
            if extra_images_out.get(name, name == self.sim.camera_name) \
                    or self._info_pubs[name].get_subscription_count() > 0:
                self._info_pubs[name].publish(info)
            if name in self._depth_pubs:
                image_pub, info_pub = self._depth_pubs[name]
                if image_pub.get_subscription_count() > 0 or info_pub.get_subscription_count() > 0:
                    image_pub.publish(_depth_msg(self.sim.render_depth(name), header_stamp, name))
                    info_pub.publish(info)


def _camera_info_msg(intrinsics, frame_id: str) -> CameraInfo:
    """sensor_msgs/CameraInfo of a distortion-free pinhole camera (``CameraIntrinsics``)."""
    msg = CameraInfo()
    msg.header.frame_id = frame_id
    msg.width, msg.height = intrinsics.width, intrinsics.height
    msg.distortion_model = "plumb_bob"
    msg.d = [0.0] * 5
    msg.k = [float(v) for v in intrinsics.k.ravel()]
    msg.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.p = [float(v) for v in intrinsics.p.ravel()]
    return msg


def _depth_msg(depth, header_stamp: Time, frame_id: str) -> Image:
    """sensor_msgs/Image, 32FC1 metres (NaN: no return), little-endian as numpy writes it here."""
    msg = Image()
    msg.header.stamp = header_stamp
    msg.header.frame_id = frame_id
    msg.height, msg.width = int(depth.shape[0]), int(depth.shape[1])
    msg.encoding = "32FC1"
    data = np.ascontiguousarray(depth, dtype="<f4")
    msg.is_bigendian = 0
    msg.step = msg.width * 4
    msg.data.frombytes(data.tobytes())
    return msg


def _image_msg(img, header_stamp: Time, frame_id: str) -> Image:
    msg = Image()
    msg.header.stamp = header_stamp
    msg.header.frame_id = frame_id
    msg.height, msg.width = int(img.shape[0]), int(img.shape[1])
    msg.encoding = "rgb8"
    msg.is_bigendian = 0
    msg.step = msg.width * 3
    msg.data.frombytes(img.tobytes())
    return msg


def main(args=None) -> None:
    try:
        check_rendering("the simulator's cameras")
    except RenderingUnavailable as e:
        print(f'[FATAL] refusing to start: {e}', file=sys.stderr)
        raise SystemExit(2) from None
    run_node(SimNode, args, refuse=(ValueError,))


if __name__ == "__main__":
    main()
