"""The one `main()` shape of every node of the graph, and how it ends on SIGINT and SIGTERM.

Python's default SIGINT handler raises KeyboardInterrupt wherever the main thread happens to
be. rclpy converts each taken message into Python objects inside its C++ `take_message`, so a
KeyboardInterrupt raised there comes out as pybind11's `RuntimeError: Unable to convert call
argument '0' to Python object` while `rclpy.ok()` is still true: a traceback and exit code 1
for an ordinary Ctrl-C. SIGTERM, left at its default, kills the process without clean-up.

So both signals only set a flag (`ShutdownFlag`), and the spin waits for it; a watcher thread
wakes the spin out of rcl's wait (see there). The handlers are installed before `rclpy.init`,
which chains rclpy's own handler in front of them. Console scripts come through `entry_point`,
which installs the handlers before the node module's imports.
"""
from __future__ import annotations

import importlib
import os
import signal
import threading
from typing import Callable

SHUTDOWN_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class ShutdownFlag:
    """Which shutdown signal arrived, if any: what the handlers set and the spin waits for.

    Two paths set it. The Python handler only assigns an attribute: it may run between any two
    bytecodes of the main thread, even inside rclpy's message conversion or while a Future's
    lock is held, so it must neither raise nor take a lock. But Python runs it only once the
    main thread is back in bytecode, and a spin blocked in rcl's wait may never get there. So
    Python's C-level handler also writes the signal number to a pipe (`signal.set_wakeup_fd`,
    async-signal-safe), and a watcher thread sets the flag and calls `wake` (the node's guard
    condition), which ends the wait.
    """

    def __init__(self) -> None:
        self.signal_name: str | None = None
        self.wake: Callable[[], None] | None = None

    def on_signal(self, signum: int, _frame=None) -> None:
        self.signal_name = signal.Signals(signum).name

    def done(self) -> bool:
        return self.signal_name is not None

    def watch(self, read_fd: int) -> None:
        """Set the flag and wake the spin for each signal number written to `read_fd`."""
        while True:
            try:
                data = os.read(read_fd, 64)
            except InterruptedError:
                continue
            if not data:
                return
            for signum in data:
                if signum in SHUTDOWN_SIGNALS:
                    self.on_signal(signum)
            wake = self.wake
            if wake is not None and self.done():
                try:
                    wake()
                except Exception:  # the node is already being destroyed: nothing to wake
                    pass


_flag: ShutdownFlag | None = None


def shutdown_request() -> ShutdownFlag:
    """Install the SIGINT and SIGTERM handlers (once per process) and return their flag.

    Call it from the main thread before `rclpy.init`, so that rclpy's handler chains to
    Python's (installed after, these would replace rclpy's).
    """
    global _flag
    if _flag is None:
        _flag = ShutdownFlag()
        for signum in SHUTDOWN_SIGNALS:
            signal.signal(signum, _flag.on_signal)
        read_fd, write_fd = os.pipe()
        os.set_blocking(write_fd, False)
        signal.set_wakeup_fd(write_fd, warn_on_full_buffer=False)
        threading.Thread(target=_flag.watch, args=(read_fd,), name='shutdown_signals',
                         daemon=True).start()
    return _flag


def ignore_further_signals() -> None:
    """Ignore SIGINT and SIGTERM for the rest of the process: call it once shutdown is done.

    Python resets its handlers to the defaults while it finalises, so a second signal then (a
    terminal's Ctrl-C reaches a node directly and again through launch) killed a node that had
    already shut down cleanly, with exit code -2. Python leaves an ignored signal ignored, and
    ignoring is process-wide (blocking would hold only for this thread, and any of the DDS
    threads could take the signal). SIGKILL still ends a process that hangs.
    """
    for signum in SHUTDOWN_SIGNALS:
        signal.signal(signum, signal.SIG_IGN)


def entry_point(target: str) -> Callable[[], None]:
    """Return a console-script `main` that installs the shutdown handlers, then imports `target`.

    `target` is 'module:function'. A node's imports (rclpy, numpy, OpenCV, onnxruntime) take
    0.4-0.6 s; a Ctrl-C in them would otherwise end in a KeyboardInterrupt traceback.
    """
    module_name, _, function = target.partition(':')

    def main() -> None:
        shutdown_request()
        getattr(importlib.import_module(module_name), function)()

    main.__doc__ = f'Run {target} with the shutdown signal handlers installed first.'
    return main


def _spin_until(flag: ShutdownFlag, node):
    """Return an rclpy Future that is done when `flag` is, or when `node` sets an `exit_code`
    (rclpy imported only here)."""
    from rclpy.task import Future

    class _ShutdownFuture(Future):
        def done(self) -> bool:
            return (flag.done() or getattr(node, 'exit_code', None) is not None
                    or super().done())

    return _ShutdownFuture()


def run_node(make_node: Callable[[], object], args=None,
             refuse: tuple[type[Exception], ...] = ()) -> None:
    """Init rclpy, build the node (before `try`, so a failing constructor raises), spin, clean up.

    SIGINT, SIGTERM and an external shutdown end the spin quietly, with exit code 0, at any
    moment: during start-up, mid-task, with a service call pending. rclpy can fail to take a
    message while its context shuts down; that is shutdown too, and any other error propagates.
    A start-up that rcl refuses (a malformed parameters file or arguments, a missing security
    enclave, a node it cannot create), invalid parameter values, or an exception of `refuse`
    raised by the constructor end with one line that says why and exit code 2. A node that
    finishes on its own (the report console) sets an `exit_code` attribute: the spin ends, and
    the process exits with that code once the node is cleaned up.
    """
    import sys

    import rclpy
    from rclpy.exceptions import ParameterException
    from rclpy.executors import ExternalShutdownException
    from rclpy.impl.implementation_singleton import rclpy_implementation

    from safety_common.parameters import ParameterError

    stop = shutdown_request()
    try:
        rclpy.init(args=args)
    except rclpy_implementation.RCLError as e:
        sys.exit(_refuse(e))
    try:
        node = make_node()
    except Exception as e:
        if stop.done() or not rclpy.ok():
            # rclpy's handler shuts the context down on a signal: the constructor's next rcl
            # call fails, and that is the requested shutdown, not a refused start
            rclpy.try_shutdown()
            ignore_further_signals()
            return
        if isinstance(e, (ParameterError, ParameterException, rclpy_implementation.RCLError,
                          *refuse)):
            sys.exit(_refuse(e))
        raise
    try:
        stop.wake = node.create_guard_condition(lambda: None).trigger  # see ShutdownFlag
        rclpy.spin_until_future_complete(node, _spin_until(stop, node))
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:
        if rclpy.ok():
            raise
    finally:
        stop.wake = None
        try:
            node.destroy_node()
        except RuntimeError as e:
            # after shutdown, rclpy can fail on a handle it is already tearing down: not the
            # node's failure, but said, not hidden
            if rclpy.ok():
                raise
            print(f'[WARN] {getattr(node, "get_name", lambda: "node")()}: error while shutting '
                  f'down, ignored: {e}', file=sys.stderr)
        rclpy.try_shutdown()
        ignore_further_signals()
    code = getattr(node, 'exit_code', None)
    if code:
        sys.exit(code)


def _refuse(error: Exception) -> int:
    import sys

    import rclpy

    print(f'[FATAL] refusing to start: {" ".join(str(error).split())}', file=sys.stderr)
    rclpy.try_shutdown()
    return 2
