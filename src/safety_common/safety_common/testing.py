"""Helpers for node tests: a private rclpy context, an executor, and waiting for a condition.

Each test gets its own `rclpy.Context`, so tests cannot see each other's nodes or leak
shutdown state (the pattern of rclpy's own test_wait_for_message.py).
"""
from __future__ import annotations

import signal
import time
from pathlib import Path
from typing import Callable

import rclpy
from rclpy.executors import SingleThreadedExecutor


class RosHarness:
    """Own a private context and executor; spin the added nodes until a condition holds."""

    def __init__(self, domain_id: int | None = None):
        self.context = rclpy.Context()
        kwargs = {'domain_id': domain_id} if domain_id is not None else {}
        rclpy.init(context=self.context, **kwargs)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.nodes = []

    def add(self, node):
        """Add `node` to the executor and return it."""
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def spin_until(self, condition: Callable[[], bool], timeout: float = 5.0) -> bool:
        """Spin until `condition()` is true or `timeout` wall seconds passed; return it."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if condition():
                return True
            self.executor.spin_once(timeout_sec=0.02)
        return condition()

    def close(self) -> None:
        """Destroy the nodes and shut the context down."""
        for node in self.nodes:
            self.executor.remove_node(node)
            node.destroy_node()
        self.executor.shutdown()
        rclpy.try_shutdown(context=self.context)

    def __enter__(self) -> 'RosHarness':
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def catches_signal(pid: int, signum: int = signal.SIGTERM) -> bool:
    """Whether process `pid` has its own handler for `signum` installed (the SigCgt mask of
    /proc/PID/status); False once the process is gone."""
    try:
        status = Path(f'/proc/{pid}/status').read_text()
    except OSError:
        return False
    return bool(int(status.split('SigCgt:')[1].split()[0], 16) & (1 << (signum - 1)))
