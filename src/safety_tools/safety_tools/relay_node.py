"""ROS glue for the fault-injection relay: `in` to `out`, delayed, dropped or flooded.

    ros2 run safety_tools relay_node --ros-args -r in:=hazards_raw -r out:=hazards \
        -p topic_type:=safety_interfaces/msg/HazardArray -p delay_max:=0.2 -p loss:=0.3

Messages stay serialized (a raw subscription, republished as bytes), so any type relays
without being decoded and its stamps pass through untouched. The schedule is the seeded core
in safety_tools/relay.py; releases are checked on the node clock (sim time in simulation)
every `release_period`, so delays are in the same seconds as the stamps. The flood repeats the
latest forwarded message on a wall-time timer. On sim time, messages that come before the first
/clock wait for it and are delayed from then: on the zero clock a 0.5 s delay would end at the
first clock message, however late that comes. Delay, loss, seed, order and flood rate can
change while it runs (`ros2 param set`). The counts go out on /diagnostics every
`stats_period` wall seconds. Single-threaded executor: callbacks are short.
"""
from __future__ import annotations

import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosidl_runtime_py.utilities import get_message

from safety_common import qos
from safety_common.parameters import declare_all
from safety_common.run import run_node
from safety_tools.parameters import RELAY_NODE_NAME, RELAY_PARAMETERS
from safety_tools.relay import FloodClock, RelayConfig, RelaySchedule

PROFILES = {'latched': qos.LATCHED, 'event_stream': qos.EVENT_STREAM,
            'sensor_data': qos.SENSOR_DATA, 'command': qos.COMMAND}
FLOOD_TICK = 0.002  # wall seconds between flood bursts
LIVE = ('delay_min', 'delay_max', 'loss', 'seed', 'reorder', 'flood_rate')


def relay_config(values: dict) -> RelayConfig:
    """Return the core's configuration from parameter values (raises ValueError if invalid)."""
    return RelayConfig(delay_min=values['delay_min'], delay_max=values['delay_max'],
                       loss=values['loss'], seed=values['seed'], reorder=values['reorder'],
                       max_pending=values['max_pending'])


class RelayNode(Node):
    """Forward one topic with seeded delays and losses, optionally flooding it."""

    def __init__(self, **node_options):
        super().__init__(RELAY_NODE_NAME, **node_options)
        self._params = declare_all(self, RELAY_PARAMETERS)
        msg_type = get_message(self._params['topic_type'])
        profile = PROFILES[self._params['qos']]
        self._schedule: RelaySchedule[bytes] = RelaySchedule(relay_config(self._params))
        self._flooded = 0
        self._started = time.monotonic()
        self._latest: bytes | None = None
        self._last_now: float | None = None
        self._before_clock: list[bytes] = []  # arrived while the sim clock had not started
        self._publisher = self.create_publisher(msg_type, 'out', profile)
        self._diagnostics = self.create_publisher(DiagnosticArray, '/diagnostics',
                                                  qos.EVENT_STREAM)
        self.create_subscription(msg_type, 'in', self._on_message, profile, raw=True)
        self.add_on_set_parameters_callback(self._check_together)
        self.add_post_set_parameters_callback(self._on_parameters_set)
        self.create_timer(self._params['release_period'], self._on_release)
        self._wall = Clock(clock_type=ClockType.STEADY_TIME)
        self._flood_timer = None  # only while flooding: an idle 500 Hz timer costs CPU
        self._start_flood()
        self.create_timer(self._params['stats_period'], self._on_stats, clock=self._wall)

    def _start_flood(self) -> None:
        self._flood = FloodClock(self._params['flood_rate'], time.monotonic())
        self._flooded = 0
        if self._params['flood_rate'] > 0 and self._flood_timer is None:
            self._flood_timer = self.create_timer(FLOOD_TICK, self._on_flood, clock=self._wall)
        elif self._params['flood_rate'] == 0 and self._flood_timer is not None:
            self.destroy_timer(self._flood_timer)
            self._flood_timer = None

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _clock_now(self) -> float:
        """Return the node clock's time, first dropping the waiting messages if it went back."""
        now = self._now()
        if self._last_now is not None and now < self._last_now:
            dropped = self._schedule.clear()  # their release times belong to the old clock
            self.get_logger().warning(f'the clock went back: dropped {dropped} waiting messages')
        self._last_now = now
        return now

    def _on_message(self, data: bytes) -> None:
        now = self._clock_now()
        if now <= 0.0:  # sim time, no /clock yet: the delay cannot start
            self._before_clock = (self._before_clock + [data])[-self._params['max_pending']:]
            return
        self._schedule.offer(data, now)
        self._on_release()  # a zero delay goes out at once

    def _on_release(self) -> None:
        now = self._clock_now()
        if now <= 0.0:
            return
        for data in self._before_clock:
            self._schedule.offer(data, now)
        self._before_clock = []
        for data in self._schedule.due(now):
            self._publisher.publish(data)
            if self._latest is None:  # the flood starts with the first forwarded message
                self._flood = FloodClock(self._params['flood_rate'], time.monotonic())
            self._latest = data

    def _on_flood(self) -> None:
        count = self._flood.due(time.monotonic())
        if self._latest is None:
            return
        for _ in range(count):
            self._publisher.publish(self._latest)
        self._flooded += count

    def _check_together(self, params) -> SetParametersResult:
        values = dict(self._params)
        values.update({p.name: p.value for p in params if p.name in values})
        try:
            relay_config(values)
        except ValueError as e:
            return SetParametersResult(successful=False, reason=str(e))
        return SetParametersResult(successful=True)

    def _on_parameters_set(self, params) -> None:
        changed = {p.name: p.value for p in params if p.name in LIVE}
        if not changed:
            return
        self._params.update(changed)
        self._schedule.reconfigure(relay_config(self._params))
        if 'flood_rate' in changed:
            self._start_flood()

    def _on_stats(self) -> None:
        stats = self._schedule.stats
        elapsed = time.monotonic() - self._started
        values = {'received': stats.received, 'dropped': stats.dropped,
                  'overflowed': stats.overflowed, 'forwarded': stats.forwarded,
                  'pending': self._schedule.pending, 'max_pending': stats.max_pending,
                  'flooded': self._flooded, 'wall_seconds': f'{elapsed:.3f}',
                  'flood_seconds': f'{time.monotonic() - self._flood.start:.3f}',
                  'delay': f'{self._params["delay_min"]}-{self._params["delay_max"]} s',
                  'loss': self._params['loss'], 'flood_rate': self._params['flood_rate']}
        array = DiagnosticArray()
        array.header.stamp = self.get_clock().now().to_msg()
        array.status.append(DiagnosticStatus(
            level=bytes([0]), name=f'relay: {self.get_name()}',
            message=f'{stats.forwarded} forwarded, {stats.dropped} dropped, '
                    f'{self._flooded} flooded',
            values=[KeyValue(key=k, value=str(v)) for k, v in values.items()]))
        self._diagnostics.publish(array)


def main(args=None) -> None:
    run_node(RelayNode, args)


if __name__ == '__main__':
    main()
