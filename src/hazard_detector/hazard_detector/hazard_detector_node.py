"""ROS glue for the hazard detector: camera image in, latched hazard array out.

Images arrive with sensor-data QoS (a stale frame is worth less than a dropped one). Every
frame gets an answer on `hazards`: the confirmed hazards, or STATUS_ERROR with the reason when
the frame cannot be assessed, so downstream nodes fail safe instead of trusting silence.
Single-threaded executor: the callback is short (a few ms) and holds no lock.
"""
from __future__ import annotations

from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from sensor_msgs.msg import Image, RegionOfInterest

from hazard_detector.detector import STATUS_ERROR, Assessment, HazardDetector, load_detector_config
from hazard_detector.image_input import ImageError, to_rgb
from hazard_detector.parameters import NODE_NAME, PARAMETERS
from safety_common import qos
from safety_common.parameters import declare_all
from safety_interfaces.msg import Hazard, HazardArray


def default_colour_config(environment: str) -> Path:
    """Return the installed colour configuration of `environment`."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('hazard_detector')) / 'config' / \
        f'colours_{environment}.yaml'


class HazardDetectorNode(Node):
    """Assess each camera frame and publish the hazard array."""

    def __init__(self, **node_options):
        super().__init__(NODE_NAME, **node_options)
        params = declare_all(self, PARAMETERS)
        self._environment = params['environment']
        self._detector: HazardDetector | None = None
        self._config_error = ''
        try:
            path = params['colour_config'] or default_colour_config(self._environment)
            config = load_detector_config(path)
            self._detector = HazardDetector(config, window=params['confirm_window'],
                                            k_on=params['confirm_k_on'],
                                            k_off=params['confirm_k_off'])
            self.get_logger().info(f'colour configuration {path}: '
                                   f'{", ".join(c.name for c in config.colours)}')
        except Exception as e:  # noqa: BLE001 - any load failure must fail safe, not crash
            self._config_error = f'detector configuration unusable: {e}'
            self.get_logger().error(self._config_error)
        self._publisher = self.create_publisher(HazardArray, 'hazards', qos.LATCHED)
        self.create_subscription(Image, 'camera/image_raw', self._on_image, qos.SENSOR_DATA)

    def _on_image(self, msg: Image) -> None:
        if self._detector is None:
            self._publish(msg, Assessment(STATUS_ERROR, self._config_error))
            return
        try:
            rgb = to_rgb(msg.encoding, msg.width, msg.height, msg.step, bytes(msg.data))
            assessment = self._detector.assess(rgb)
        except ImageError as e:
            self._detector.reset()
            self.get_logger().error(f'cannot assess image: {e}', throttle_duration_sec=2.0)
            assessment = Assessment(STATUS_ERROR, f'cannot assess image: {e}')
        except Exception as e:  # noqa: BLE001 - fail safe on anything unexpected
            self._detector.reset()
            self.get_logger().error(f'detector failed: {e!r}', throttle_duration_sec=2.0)
            assessment = Assessment(STATUS_ERROR, f'detector failed: {e!r}')
        self._publish(msg, assessment)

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
    rclpy.init(args=args)
    node = HazardDetectorNode()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
