"""Conversions between ROS time messages and float seconds."""
from __future__ import annotations


def stamp_to_sec(stamp) -> float:
    """Return a builtin_interfaces/Time as float seconds."""
    return stamp.sec + stamp.nanosec * 1e-9


def sec_to_stamp(seconds: float):
    """Return float seconds as a builtin_interfaces/Time."""
    from builtin_interfaces.msg import Time

    sec = int(seconds // 1)
    nanosec = int(round((seconds - sec) * 1e9))
    if nanosec >= 1_000_000_000:
        sec, nanosec = sec + 1, nanosec - 1_000_000_000
    return Time(sec=sec, nanosec=nanosec)
