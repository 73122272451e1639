"""ROS glue for the hazard detector: camera image in, latched hazard array out.

Images arrive with sensor-data QoS (a stale frame is worth less than a dropped one). Every
frame gets an answer on `hazards`: the confirmed hazards, or STATUS_ERROR with the reason when
the frame cannot be assessed, so downstream nodes fail safe instead of trusting silence.
Single-threaded executor; the callback is short (the blobs take a few ms). The YOLO model is
optional: with `use_yolo` and a model that loads, its detections are fused with the blobs; a
model that cannot be loaded makes every assessment STATUS_DEGRADED with the reason while the
blobs go on. In `yolo_mode` async (the default) YOLO (15-30 ms) runs in a worker thread
(`async_yolo`): each frame is assessed at once from its own blobs and the boxes of the newest
frame YOLO has finished, and boxes older than `yolo_max_age` make the assessment DEGRADED
instead of being used. In sync mode each frame waits for its own YOLO pass. A change of the k-of-n
confirmation parameters applies from the next frame (the window restarts); one that makes the
window inconsistent (k_on > window, k_off >= k_on) is rejected with the reason.

With `self_model` (the robot's MJCF and camera) the node follows `joint_states` and checks each
frame for the robot's own body hiding the workspace (`self_occlusion`): a frame with more of it
hidden than the colour configuration allows, or with no joint state recent enough to tell, is
DEGRADED with the reason, so the operator knows a person there may be missed.

With `second_view_config` the node also assesses a second camera (`second_camera/image_raw`,
its own colours, rules and k-of-n window; household: the room camera above the workspace) and
joins its latest assessment to each main-camera frame (`views.SecondView`): a hazard either
camera confirms is published; a second view that is silent, stale or unusable makes the
assessment DEGRADED.

With `depth_enabled` the node also assesses the depth stream of each camera of `depth_config`
(`depth_worker`, over the ROS-free `depth_intrusion` core): a person of any colour in the
workspace zone is evidence of human_enters_workspace, confirmed over k-of-n depth frames, and
joins every colour assessment; people in other zones (the lunar approach lane) are logged with
their distance to the robot and raise nothing, as the hazard table has no hazard for them. The
depth runs in a worker thread, since a frame costs more than a colour frame may wait. A
camera's depth is expected from the first frame with `depth_required` (the robots' configs),
else once its topic has a publisher or a frame has come (a bag without depth topics replays
on colour alone); an expected stream that is missing, late, drifting from the colour
stamps or unusable makes the assessment ERROR with the reason, so the robot holds. With
`depth_confirms_colour`, a person the colour path of a camera raises counts only where that
camera's healthy depth shows a person-sized cluster in the workspace zone at the same place
(`depth_worker.join_depth`).
"""
from __future__ import annotations

import math
from dataclasses import replace
from functools import partial
from pathlib import Path

import rclpy
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from geometry_msgs.msg import Point, Vector3
from sensor_msgs.msg import CameraInfo, Image, JointState, RegionOfInterest

from hazard_detector.async_yolo import AsyncYolo
from hazard_detector.depth_intrusion import (DepthIntrusionDetector, DepthSetup, Intrinsics,
                                             decode_depth_image)
from hazard_detector.depth_worker import (DepthFrame, DepthRules, DepthWorker, choose_gl_backend,
                                          depth_problem, describe_person, join_depth)
from hazard_detector.detector import (STATUS_ERROR, Assessment, DetectedHazard, HazardDetector,
                                      load_detector_config, load_yolo,
                                      self_occlusion_from_parameters)
from hazard_detector.image_input import ImageError, to_rgb
from hazard_detector.temporal_filter import HysteresisFilter
from hazard_detector.parameters import NODE_NAME, PARAMETERS
from hazard_detector.views import SecondView
from safety_common import qos
from safety_common.run import run_node
from safety_common.parameters import declare_all
from safety_common.paths import resolve_model_path
from safety_common.timeutil import stamp_to_sec
from safety_interfaces.msg import Hazard, HazardArray

choose_gl_backend()  # before anything imports mujoco: the depth background renders off-screen


def default_colour_config(environment: str) -> Path:
    """Return the installed colour configuration of `environment`."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('hazard_detector')) / 'config' / \
        f'colours_{environment}.yaml'


def default_depth_config(environment: str) -> Path:
    """Return the installed depth configuration of `environment`."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('hazard_detector')) / 'config' / \
        f'depth_{environment}.yaml'


#: the person hazard depth evidence raises (both hazard tables have it)
DEPTH_PERSON_HAZARD = 'human_enters_workspace'
#: s the worker has to load the depth scene before the node says it failed
DEPTH_SCENE_TIMEOUT = 30.0
YOLO_MODEL_FILE = 'hazard_yolo.onnx'
CONFIRM_PARAMETERS = ('confirm_window', 'confirm_k_on', 'confirm_k_off')


def default_yolo_model() -> Path:
    """Return the installed YOLO model (share/hazard_detector/models/hazard_yolo.onnx)."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('hazard_detector')) / 'models' / YOLO_MODEL_FILE


class HazardDetectorNode(Node):
    """Assess each camera frame and publish the hazard array."""

    def __init__(self, **node_options):
        super().__init__(NODE_NAME, **node_options)
        params = declare_all(self, PARAMETERS)
        self._environment = params['environment']
        self._confirm = {k: params[k] for k in CONFIRM_PARAMETERS}
        self._detector: HazardDetector | None = None
        self._second_detector: HazardDetector | None = None
        self._second_view: SecondView | None = None
        self._async_yolo: AsyncYolo | None = None
        self._yolo_max_age = params['yolo_max_age']
        self._config_error = ''
        try:
            path = params['colour_config'] or default_colour_config(self._environment)
            config = load_detector_config(path)
            self._detector = HazardDetector(config, window=params['confirm_window'],
                                            k_on=params['confirm_k_on'],
                                            k_off=params['confirm_k_off'])
            self.get_logger().info(f'colour configuration {path}: '
                                   f'{", ".join(c.name for c in config.colours)}')
            if params['use_yolo']:
                self._attach_yolo(params)
            if params['self_model']:
                self._attach_self_occlusion(params)
            if params['second_view_config']:
                self._attach_second_view(params)
        except Exception as e:  # noqa: BLE001 - any load failure must fail safe, not crash
            self._config_error = f'detector configuration unusable: {e}'
            self._detector, self._second_detector, self._second_view = None, None, None
            self.get_logger().error(self._config_error)
        self._depth: DepthWorker | None = None
        self._depth_topics: dict[str, str] = {}  # camera -> its depth image topic
        self._depth_expected: set[str] = set()
        self._depth_info: dict[str, CameraInfo] = {}
        self._depth_waiting: dict[str, Image] = {}  # a frame that came before any camera_info
        self._depth_required = params['depth_required']
        self._depth_max_age = params['depth_max_age']
        self._depth_confirms_colour = params['depth_confirms_colour']
        self._depth_confirm_min_overlap = params['depth_confirm_min_overlap']
        self._depth_main_camera = ''  # the depth camera of the main (colour) camera
        self._image_sizes: dict[str, tuple[int, int]] = {}  # view -> its colour image's size
        self._depth_error = ''
        self._depth_person = None  # the nearest person of the latest frame's depth
        if params['depth_enabled'] and self._detector is not None:
            try:
                self._attach_depth(params)
            except Exception as e:  # noqa: BLE001 - a depth set-up that cannot load fails safe
                self._depth_error = f'depth intrusion configuration unusable: {e}'
                self.get_logger().error(self._depth_error)
        self._publisher = self.create_publisher(HazardArray, 'hazards', qos.LATCHED)
        self.create_subscription(Image, 'camera/image_raw', self._on_image, qos.SENSOR_DATA)
        self._joint_state_max_age = params['joint_state_max_age']
        self._joint_stamp: float | None = None
        if self._second_view is not None:
            self.create_subscription(Image, 'second_camera/image_raw', self._on_second_image,
                                     qos.SENSOR_DATA)
        if self._detector is not None and (self._detector.self_occlusion is not None
                                           or self._depth is not None):
            self.create_subscription(JointState, 'joint_states', self._on_joint_states,
                                     qos.SENSOR_DATA)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._on_parameters_set)

    def _on_set_parameters(self, params) -> SetParametersResult:
        # the k-of-n window applies at once, so a new combination must be consistent as a whole
        confirm = dict(self._confirm, **{p.name: p.value for p in params
                                         if p.name in CONFIRM_PARAMETERS})
        try:
            HysteresisFilter(confirm['confirm_window'], confirm['confirm_k_on'],
                             confirm['confirm_k_off'])
        except (TypeError, ValueError) as e:
            return SetParametersResult(successful=False, reason=f'confirmation not changed: {e}')
        return SetParametersResult(successful=True)

    def _on_parameters_set(self, params) -> None:
        if not any(p.name in CONFIRM_PARAMETERS for p in params):
            return
        self._confirm.update({p.name: p.value for p in params if p.name in CONFIRM_PARAMETERS})
        for detector in (self._detector, self._second_detector, self._depth):
            if detector is not None:
                detector.set_confirmation(self._confirm['confirm_window'],
                                          self._confirm['confirm_k_on'],
                                          self._confirm['confirm_k_off'])

    def _attach_yolo(self, params: dict) -> None:
        explicit = params['yolo_model']
        try:
            path = Path(explicit) if explicit else default_yolo_model()
        except Exception as e:  # noqa: BLE001 - no share directory: no installed model
            path, explicit = None, ''
            self.get_logger().warning(f'no installed YOLO model ({e}); colour blobs only')
        if path is None:
            return
        if not explicit and not path.is_file():
            self.get_logger().warning(f'no YOLO model installed at {path}; colour blobs only')
            return
        yolo, error = load_yolo(path, params['yolo_confidence'], params['yolo_iou'],
                                params['yolo_backend'])
        self._detector.attach_yolo(yolo, error)
        if self._detector.yolo is not None:
            if params['yolo_mode'] == 'async':
                self._async_yolo = AsyncYolo(self._detector.yolo)
            self.get_logger().info(f'YOLO model {path}: {", ".join(yolo.names)} at '
                                   f'{yolo.imgsz}x{yolo.imgsz} on {yolo.backend}, fused with '
                                   f'the colour blobs ({params["yolo_mode"]})')
        else:
            self.get_logger().error(f'YOLO model unusable, colour blobs only (DEGRADED): '
                                    f'{self._detector.yolo_error}')

    def _attach_second_view(self, params: dict) -> None:
        path = resolve_model_path(params['second_view_config'])
        config = load_detector_config(path)
        if config.environment != self._environment:
            raise ValueError(f'second view {path}: the {config.environment} configuration, not '
                             f'{self._environment}')
        self._second_detector = HazardDetector(config, window=params['confirm_window'],
                                               k_on=params['confirm_k_on'],
                                               k_off=params['confirm_k_off'])
        self._second_view = SecondView(params['second_view_name'], params['second_view_max_age'])
        self._second_logger = self.get_logger().get_child(params['second_view_name'])
        self.get_logger().info(f'second view {params["second_view_name"]} '
                               f'(second_camera/image_raw): colour configuration {path}')

    def _attach_self_occlusion(self, params: dict) -> None:
        occlusion, error = self_occlusion_from_parameters(self._detector.config, params)
        self._detector.attach_self_occlusion(occlusion, error)
        if occlusion is None:
            self.get_logger().error(f'self-occlusion check unusable, every assessment DEGRADED: '
                                    f'{error}')
        else:
            self.get_logger().info(
                f'self model {params["self_model"]}: camera {params["self_model_camera"]}, '
                f'{len(occlusion.joint_names)} joints, {len(occlusion.points)} rays over the '
                f'self-occlusion region')

    def _attach_depth(self, params: dict) -> None:
        path = (resolve_model_path(params['depth_config']) if params['depth_config']
                else default_depth_config(self._environment))
        setup = DepthSetup.load(path)
        zone = params['depth_person_zone']
        if zone not in setup.zones:
            raise ValueError(f'{path}: no zone {zone!r} (depth_person_zone); zones: '
                             f'{", ".join(setup.zones)}')
        known = {h.name for h in self._detector.knowledge.hazards}
        for name in (DEPTH_PERSON_HAZARD, params['depth_object_hazard']):
            if name and name not in known:
                raise ValueError(f'hazard {name!r} is not in the {self._environment} hazard table')
        config = replace(setup.config,
                         max_invalid_fraction=params['depth_max_invalid_fraction'],
                         zone_min_fraction=params['depth_zone_min_fraction'])
        chosen = [c for c in params['depth_cameras'] if c]
        unknown = sorted(set(chosen) - set(setup.cameras))
        if unknown:
            raise ValueError(f'{path}: no camera {", ".join(unknown)} (depth_cameras); cameras: '
                             f'{", ".join(setup.cameras)}')
        cameras = [c for c in setup.cameras if not chosen or c in chosen]
        detectors = {c: DepthIntrusionDetector(setup.zones, setup.swept_volume, config)
                     for c in cameras}
        self._depth = DepthWorker(setup.scene, detectors,
                                  DepthRules(zone, DEPTH_PERSON_HAZARD,
                                             params['depth_object_hazard']),
                                  window=params['confirm_window'], k_on=params['confirm_k_on'],
                                  k_off=params['confirm_k_off'],
                                  overhead_max_age=params['depth_max_age'])
        self._depth_main_camera = setup.cameras[0]
        for camera in cameras:
            # the simulator's (and a driver's) topics: the first camera is the main one
            base = 'camera' if camera == setup.cameras[0] else camera
            self._depth_topics[camera] = f'{base}/depth/image_rect_raw'
            self.create_subscription(Image, f'{base}/depth/image_rect_raw',
                                     partial(self._on_depth_image, camera), qos.SENSOR_DATA)
            self.create_subscription(CameraInfo, f'{base}/depth/camera_info',
                                     partial(self._on_depth_info, camera), qos.SENSOR_DATA)
        error = self._depth.wait_ready(DEPTH_SCENE_TIMEOUT)
        if error:
            self.get_logger().error(f'depth intrusion unusable, assessments ERROR once depth is '
                                    f'expected: {error}')
        self.get_logger().info(
            f'depth configuration {path}: cameras {", ".join(cameras)}; a person in the '
            f'{zone} zone raises {DEPTH_PERSON_HAZARD}'
            + (f', an object in the swept volume {params["depth_object_hazard"]}'
               if params['depth_object_hazard'] else ''))

    def _on_depth_info(self, camera: str, msg: CameraInfo) -> None:
        self._depth_info[camera] = msg
        waiting = self._depth_waiting.get(camera)
        if waiting is not None and \
                stamp_to_sec(waiting.header.stamp) <= stamp_to_sec(msg.header.stamp):
            del self._depth_waiting[camera]
            self._submit_depth(camera, waiting, msg)

    def _on_depth_image(self, camera: str, msg: Image) -> None:
        """Pair each depth frame with the camera_info of its stamp (they may come in either
        order); a frame whose own camera_info never comes is assessed with the latest one."""
        self._depth_expected.add(camera)
        info = self._depth_info.get(camera)
        earlier = self._depth_waiting.pop(camera, None)
        if info is not None and info.header.stamp == msg.header.stamp:
            self._submit_depth(camera, msg, info)
            return
        if earlier is not None and info is not None:
            self._submit_depth(camera, earlier, info)
        self._depth_waiting[camera] = msg  # until a camera_info comes

    def _submit_depth(self, camera: str, msg: Image, info: CameraInfo | None) -> None:
        try:
            depth, problem = None, ''
            try:
                depth = decode_depth_image(bytes(msg.data), msg.encoding, msg.width, msg.height,
                                           msg.step, bool(msg.is_bigendian))
            except ValueError as e:
                problem = str(e)
            intrinsics = None
            if info is not None:
                try:
                    intrinsics = Intrinsics.from_k(info.k, info.width, info.height)
                except ValueError as e:
                    problem = problem or f'camera_info unusable: {e}'
            self._depth.submit(DepthFrame(camera, stamp_to_sec(msg.header.stamp), depth,
                                          msg.encoding, intrinsics, problem))
        except Exception as e:  # noqa: BLE001 - a bad message must never stop the node
            self.get_logger().error(f'depth frame of {camera} dropped: {e!r}',
                                    throttle_duration_sec=2.0)

    def _on_joint_states(self, msg: JointState) -> None:
        if self._depth is not None:
            self._depth.set_joints(msg.name, msg.position)
        occlusion = self._detector.self_occlusion
        if occlusion is not None and occlusion.set_joints(msg.name, msg.position):
            self._joint_stamp = stamp_to_sec(msg.header.stamp)

    def _forget_old_joint_states(self, image: Image) -> None:
        occlusion = self._detector.self_occlusion
        if occlusion is None or self._joint_stamp is None:
            return
        if stamp_to_sec(image.header.stamp) - self._joint_stamp > self._joint_state_max_age:
            occlusion.forget_joints()

    def _on_image(self, msg: Image) -> None:
        if self._detector is None:
            self._publish(msg, Assessment(STATUS_ERROR, self._config_error))
            return
        self._forget_old_joint_states(msg)
        assess = (self._detector.assess if self._async_yolo is None
                  else lambda rgb: self._assess_with_async_yolo(msg, rgb))
        assessment = self._assess_frame(msg, self._detector, assess, self.get_logger())
        if self._second_view is not None:
            assessment = self._second_view.join(stamp_to_sec(msg.header.stamp), assessment)
        if self._depth is not None or self._depth_error:
            assessment = self._join_depth(msg, assessment)
        self._publish(msg, assessment)

    def _join_depth(self, msg: Image, assessment: Assessment) -> Assessment:
        """Join each expected camera's newest depth result to the colour `assessment`."""
        if self._depth_error:
            if assessment.status == STATUS_ERROR:
                return assessment
            return replace(assessment, status=STATUS_ERROR, message='; '.join(
                m for m in (assessment.message, self._depth_error) if m))
        for camera, topic in self._depth_topics.items():
            if camera not in self._depth_expected and (
                    self._depth_required or self.count_publishers(topic) > 0):
                self._depth_expected.add(camera)
        results = {c: self._depth.latest(c) for c in self._depth_topics
                   if c in self._depth_expected}
        for result in results.values():
            for person in (result.persons if result is not None else ()):
                if person.zone != self._depth.rules.person_zone:
                    self.get_logger().info(describe_person(result.camera, person),
                                           throttle_duration_sec=1.0)
        # the nearest person (any zone: one leaving is still the nearest) of any camera whose
        # depth can join: the person hazard's distance, position, size and velocity (speed and
        # separation monitoring)
        stamp = stamp_to_sec(msg.header.stamp)
        near = [p for c, r in results.items()
                if not depth_problem(c, r, stamp, self._depth_max_age) for p in r.persons]
        self._depth_person = min(near, key=lambda p: p.min_distance_to_robot, default=None)
        return join_depth(stamp_to_sec(msg.header.stamp), assessment, results,
                          self._depth_max_age, self._table_hazard, DEPTH_PERSON_HAZARD,
                          self._depth_confirms_colour, self._depth_confirm_min_overlap,
                          self._depth_main_camera,
                          {**self._image_sizes, self._depth_main_camera: (msg.width, msg.height)},
                          self._depth.rules.person_zone)

    def _table_hazard(self, name: str) -> DetectedHazard:
        return DetectedHazard.from_table(self._detector.knowledge, name, 'depth')

    def _on_second_image(self, msg: Image) -> None:
        detector = self._second_detector
        self._image_sizes[self._second_view.name] = (msg.width, msg.height)
        self._second_view.update(stamp_to_sec(msg.header.stamp),
                                 self._assess_frame(msg, detector, detector.assess,
                                                    self._second_logger))

    @staticmethod
    def _assess_frame(msg: Image, detector, assess, logger) -> Assessment:
        """Assess one frame; a bad image or a failing detector is an ERROR that says why.

        Either resets the detector's temporal filter. Each view logs through its own logger,
        so that one view's throttled errors do not hide the other's.
        """
        try:
            return assess(to_rgb(msg.encoding, msg.width, msg.height, msg.step, bytes(msg.data)))
        except ImageError as e:
            detector.reset()
            logger.error(f'cannot assess image: {e}', throttle_duration_sec=2.0)
            return Assessment(STATUS_ERROR, f'cannot assess image: {e}')
        except Exception as e:  # noqa: BLE001 - fail safe on anything unexpected
            detector.reset()
            logger.error(f'detector failed: {e!r}', throttle_duration_sec=2.0)
            return Assessment(STATUS_ERROR, f'detector failed: {e!r}')

    def _assess_with_async_yolo(self, msg: Image, rgb) -> Assessment:
        stamp = stamp_to_sec(msg.header.stamp)
        latest = self._async_yolo.latest()
        self._async_yolo.submit(stamp, rgb)
        boxes, problem = (), ''
        if latest is None:
            problem = 'YOLO has not finished a frame yet'
        elif latest.error:
            problem = f'YOLO failed on the frame stamped {latest.stamp:.3f} s ({latest.error})'
        elif stamp - latest.stamp > self._yolo_max_age:
            problem = (f'YOLO boxes are {stamp - latest.stamp:.3f} s older than this frame '
                       f'(at most {self._yolo_max_age:g} s)')
        elif stamp < latest.stamp:
            problem = (f'YOLO boxes are from a frame {latest.stamp - stamp:.3f} s newer than '
                       'this one (the clock went back)')
        else:
            boxes = latest.boxes
        return self._detector.assess(rgb, boxes=boxes, boxes_problem=problem)

    def destroy_node(self):
        if self._async_yolo is not None:
            self._async_yolo.close()  # the worker must not be in onnxruntime at exit
        if self._depth is not None:
            self._depth.close()  # nor in MuJoCo's renderer
        return super().destroy_node()

    def _publish(self, image: Image, assessment: Assessment) -> None:
        out = HazardArray()
        out.header = image.header
        out.environment = self._environment
        out.detector_status = assessment.status
        out.status_message = assessment.message
        nan = float('nan')
        for h in assessment.hazards:
            x, y, w, hgt = h.region
            hazard = Hazard(
                name=h.name, source=h.source, confidence=float(h.confidence),
                likelihood=h.likelihood, consequence=h.consequence, risk=float(h.risk),
                region=RegionOfInterest(x_offset=x, y_offset=y, width=w, height=hgt),
                consequence_states=list(h.consequence_states),
                min_distance=nan, position=Point(x=nan, y=nan, z=nan))
            person = self._depth_person if h.name == DEPTH_PERSON_HAZARD else None
            if person is not None and math.isfinite(person.min_distance_to_robot):
                hazard.min_distance = float(person.min_distance_to_robot)
                hazard.position = Point(**dict(zip('xyz', map(float, person.position))))
                hazard.size = Vector3(**dict(zip('xyz', map(float, person.size))))
                hazard.velocity = Vector3(**dict(zip('xyz', map(float, person.velocity))))
            out.hazards.append(hazard)
        self._publisher.publish(out)


def main(args=None) -> None:
    run_node(HazardDetectorNode, args)


if __name__ == '__main__':
    main()
