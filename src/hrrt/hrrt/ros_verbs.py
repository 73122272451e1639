"""`hrrt` verbs that work beside a running ROS 2 graph: bag, operator, trials, falsify.

The library stays ROS-free: these verbs import rclpy and the `safety_tools` package only when
they run, and say how to get them when the ROS workspace is not sourced.
"""
from __future__ import annotations

import argparse

from typing import Callable

Handler = Callable[[argparse.Namespace], int]

NEEDS_ROS = ('this verb needs the ROS 2 workspace: run `make setup`, then '
             '`source scripts/env.sh`')


def _tools():
    try:
        from safety_tools import commands
    except ImportError as exc:  # not sourced, or rclpy missing
        raise ModuleNotFoundError(f'{NEEDS_ROS} ({exc})', name=exc.name) from exc
    return commands


def bag(parser: argparse.ArgumentParser) -> Handler:
    """Record, play or inspect rosbag2 (MCAP) bags of the safety graph.

    Examples:
      hrrt bag record --out /tmp/run /clock /camera/image_raw /joint_states
      hrrt bag play test/bags/imetro_abort_on_astronaut/bag --rate 2
      hrrt bag info test/bags/imetro_abort_on_astronaut/bag
    """
    try:
        from safety_tools.commands import add_bag_arguments  # the parser needs the sub-verbs
    except ImportError:
        parser.add_argument('rest', nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
    else:
        add_bag_arguments(parser)
    return lambda args: _tools().run_bag(args)


def operator(parser: argparse.ArgumentParser) -> Handler:
    """Show live safety reports and answer the robot's requests for help or supervision.

    Run it beside a graph started with operator:=none. When the robot asks, type
    a (approve), d (deny) or t (take over), optionally followed by a note; h hands control
    back, r restarts an ended task, q quits.
    """
    return lambda args: _tools().run_operator(args)


def trials(parser: argparse.ArgumentParser) -> Handler:
    """Run randomised headless trials of the full graph and judge them against ground truth.

    Example: hrrt trials --env lunar_habitat --n 200 --seed 0 --lighting 0.2:2.0 --out runs/t
    """
    try:
        from safety_tools.commands import add_trials_arguments
    except ImportError:
        parser.add_argument('rest', nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
    else:
        add_trials_arguments(parser)
    return lambda args: _tools().run_trials_command(args)


def falsify(parser: argparse.ArgumentParser) -> Handler:
    """Search scenario parameters for violations of the STL safety properties (fast loop, Ray).

    Examples:
      hrrt falsify --env lunar_habitat --budget 40 --search optuna --seed 4000 --out runs/f
      hrrt falsify --env lunar_habitat --budget 40 --search random --seed 4000 --out runs/f
      hrrt falsify --env household --budget 20 --ray 10.0.0.5:6379 --workers 8 --out runs/h
    """
    try:
        from safety_tools.commands import add_falsify_arguments
    except ImportError:
        parser.add_argument('rest', nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
    else:
        add_falsify_arguments(parser)
    return lambda args: _tools().run_falsify_command(args)


ROS_VERBS = (bag, operator, trials, falsify)
