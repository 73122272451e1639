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
"""
from __future__ import annotations

from pathlib import Path

import rclpy
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from sensor_msgs.msg import Image, JointState, RegionOfInterest

from hazard_detector.async_yolo import AsyncYolo
from hazard_detector.detector import (STATUS_ERROR, Assessment, HazardDetector, load_detector_config,
                                      load_yolo, self_occlusion_from_parameters)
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


def default_colour_config(environment: str) -> Path:
    """Return the installed colour configuration of `environment`."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('hazard_detector')) / 'config' / \
        f'colours_{environment}.yaml'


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
        self._publisher = self.create_publisher(HazardArray, 'hazards', qos.LATCHED)
        self.create_subscription(Image, 'camera/image_raw', self._on_image, qos.SENSOR_DATA)
        self._joint_state_max_age = params['joint_state_max_age']
        self._joint_stamp: float | None = None
        if self._second_view is not None:
            self.create_subscription(Image, 'second_camera/image_raw', self._on_second_image,
                                     qos.SENSOR_DATA)
        if self._detector is not None and self._detector.self_occlusion is not None:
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
        for detector in (self._detector, self._second_detector):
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

    def _on_joint_states(self, msg: JointState) -> None:
        if self._detector.self_occlusion.set_joints(msg.name, msg.position):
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
        self._publish(msg, assessment)

    def _on_second_image(self, msg: Image) -> None:
        detector = self._second_detector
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
        return super().destroy_node()

    def _publish(self, image: Image, assessment: Assessment) -> None:
        out = HazardArray()
        out.header = image.header
        out.environment = self._environment
        out.detector_status = assessment.status
        out.status_message = assessment.message
        for h in assessment.hazards:
            x, y, w, hgt = h.region
            out.hazards.append(Hazard(
                name=h.name, source=h.source, confidence=float(h.confidence),
                likelihood=h.likelihood, consequence=h.consequence, risk=float(h.risk),
                region=RegionOfInterest(x_offset=x, y_offset=y, width=w, height=hgt),
                consequence_states=list(h.consequence_states)))
        self._publisher.publish(out)


def main(args=None) -> None:
    run_node(HazardDetectorNode, args)


if __name__ == '__main__':
    main()
