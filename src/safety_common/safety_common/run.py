"""The one `main()` shape of every node of the graph."""
from __future__ import annotations

from typing import Callable


def run_node(make_node: Callable[[], object], args=None) -> None:
    """Init rclpy, build the node (before `try`, so a failing constructor raises), spin, clean up.

    Ctrl-C and an external shutdown end the spin quietly. rclpy can fail to take a message
    while its context shuts down; that is shutdown too, and any other error propagates.
    """
    import rclpy
    from rclpy.executors import ExternalShutdownException

    rclpy.init(args=args)
    node = make_node()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:
        if rclpy.ok():
            raise
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
