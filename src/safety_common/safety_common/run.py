"""The one `main()` shape of every node of the graph."""
from __future__ import annotations

from typing import Callable


def run_node(make_node: Callable[[], object], args=None) -> None:
    """Init rclpy, build the node (before `try`, so a failing constructor raises), spin, clean up.

    Ctrl-C and an external shutdown end the spin quietly. rclpy can fail to take a message
    while its context shuts down; that is shutdown too, and any other error propagates. A
    start-up that rcl refuses (a malformed parameters file or arguments, a missing security
    enclave, a node it cannot create) or invalid parameter values end with one line that says
    why and exit code 2.
    """
    import sys

    import rclpy
    from rclpy.exceptions import ParameterException
    from rclpy.executors import ExternalShutdownException
    from rclpy.impl.implementation_singleton import rclpy_implementation

    from safety_common.parameters import ParameterError

    try:
        rclpy.init(args=args)
    except rclpy_implementation.RCLError as e:
        sys.exit(_refuse(e))
    try:
        node = make_node()
    except (ParameterError, ParameterException, rclpy_implementation.RCLError) as e:
        sys.exit(_refuse(e))
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:
        if rclpy.ok():
            raise
    finally:
        try:
            node.destroy_node()
        except RuntimeError as e:
            # after shutdown, rclpy can fail on a handle it is already tearing down (a pybind11
            # cast error killed the reporter in 2 of ~10 CI graph runs; where exactly is not
            # yet pinned down): not the node's failure, but said, not hidden
            if rclpy.ok():
                raise
            print(f'[WARN] {getattr(node, "get_name", lambda: "node")()}: error while shutting '
                  f'down, ignored: {e}', file=sys.stderr)
        rclpy.try_shutdown()


def _refuse(error: Exception) -> int:
    import sys

    import rclpy

    print(f'[FATAL] refusing to start: {" ".join(str(error).split())}', file=sys.stderr)
    rclpy.try_shutdown()
    return 2
