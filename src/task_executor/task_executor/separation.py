"""Speed and separation monitoring (ISO/TS 15066, ISO 13855): how fast the robot may move.

On every control tick the protective separation distance is

    S_p = v_h * (T_r + T_s) + v_r * T_r + B + C + Z_d + Z_r

where v_h is the person's speed toward the robot, v_r the robot's, T_r the reaction time
from a person's entry into view to the stop command, T_s and B the protective stop's time
and distance, and C, Z_d and Z_r the intrusion distance and the detector's and the robot's
position uncertainties. Every term comes from a parameter that defines it
(`SeparationParameters`):

* T_r = confirm_window / camera_rate + latency + 1 / control_rate: the first frame that sees
  the person comes up to a frame period after the entry, the k-of-n confirmation raises the
  hazard by the n-th frame at the latest, the frame-to-decision latency (its p99), and one
  control tick until the command goes out.
* T_s = stop_time + tracking_lag: the executor's protective stop ramps the commanded velocity
  linearly to zero within `stop_time`, and the arm follows its command `tracking_lag` late.
  B = v_r * (stop_time / 2 + tracking_lag): the ramp's distance and the lag's.
* v_h = human_speed (ISO 13855's 1.6 m/s), human_speed_near (2.0 m/s) closer than
  near_distance (0.5 m), or the measured approach speed where that is higher.

S_p grows linearly in v_r, so the speed that keeps a separation S just at S_p is

    v_r = (S - v_h * (T_r + T_s) - C - Z_d - Z_r) / (T_r + stop_time / 2 + tracking_lag)

The monitor scales the speed by v_r / full_speed, continuously: full speed while S exceeds S_p
at full speed, a protective stop (scale 0) once even standing still cannot keep S above S_p.

Bad input never gives full speed. A distance that is not finite, or no distance for
`max_reading_age`, holds the robot (scale 0). A distance that changes between two readings by
more than a person and the detector's error can explain is not believed: the nearer of the
two counts. A person first seen inside S_p came from nowhere (missed frames, an occlusion):
the robot stops and stays stopped until `confirm_window` plausible readings have tracked them.
Each result says why in words ("person 1.42 m away, approaching at 0.80 m/s; protective
distance 1.10 m; speed 60 %").

ROS-free: the node feeds readings (`observe`) and asks on each tick (`assess`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from safety_common.parameters import ParamSpec

#: the parameters of SSM, with their ranges; SeparationParameters' defaults are these
SEPARATION_PARAMETERS = (
    ParamSpec('human_speed', 1.6, 'm/s: the person\'s speed toward the robot (ISO 13855, K = '
              '1600 mm/s) unless near or measured faster.', minimum=0.5, maximum=5.0),
    ParamSpec('human_speed_near', 2.0, 'm/s: the person\'s speed closer than near_distance '
              '(ISO 13855, K = 2000 mm/s).', minimum=0.5, maximum=5.0),
    ParamSpec('near_distance', 0.5, 'm: below this separation human_speed_near applies.',
              minimum=0.0, maximum=5.0),
    ParamSpec('camera_rate', 10.0, 'Hz: the detector\'s frame rate (sim camera_rate).',
              minimum=1.0, maximum=240.0),
    ParamSpec('confirm_window', 3, 'Frames of the detector\'s k-of-n confirmation (n, '
              'hazard_detector confirm_window): a person is raised by the n-th frame at the '
              'latest.', minimum=1, maximum=30),
    ParamSpec('latency', 0.033, 's: camera frame to mitigation decision, p99 '
              '(benchmarks/bench_latency.py measured ~33 ms).', minimum=0.0, maximum=2.0),
    ParamSpec('control_rate', 50.0, 'Hz: the executor\'s control loop (one tick until the '
              'command goes out).', minimum=5.0, maximum=500.0),
    ParamSpec('stop_time', 0.1, 's: the executor\'s protective stop brings the commanded '
              'velocity to zero within this (task_executor stop_time).',
              minimum=0.01, maximum=2.0),
    ParamSpec('tracking_lag', 0.085, 's: the arm follows its command this late (iMETRO\'s '
              'rail, its slowest joint: (kv + damping) / kp = 0.084 s in the MJCF).',
              minimum=0.0, maximum=1.0),
    ParamSpec('intrusion', 0.2, 'm, C: how far a body part the cameras do not see may reach '
              'toward the robot beyond the measured nearest point.', minimum=0.0, maximum=1.5),
    ParamSpec('detector_error', 0.25, 'm, Z_d: the depth detector\'s p95 error of the '
              'person\'s smallest distance (iMETRO 0.249 m; Valkyrie 0.420 m in the workspace; '
              'models/detector/depth_eval/README.md).', minimum=0.0, maximum=2.0),
    ParamSpec('robot_error', 0.02, 'm, Z_r: the end effector\'s position uncertainty (up to '
              'its speed times the driver\'s 0.04 s lookahead beyond the command).',
              minimum=0.0, maximum=1.0),
    ParamSpec('full_speed', 1.0, 'm/s: the end-effector speed that speed scale 1 gives at '
              'most (iMETRO reached 0.95 m/s on its task).', minimum=0.05, maximum=5.0),
    ParamSpec('max_reading_age', 0.3, 's: a distance older than this is a missing stream '
              '(task_executor stale_timeout).', minimum=0.01, maximum=5.0),
    ParamSpec('speed_window', 0.3, 's of readings the approach speed is measured over (one '
              'frame\'s difference is mostly the detector\'s noise).', minimum=0.0,
              maximum=5.0),
)
_SPECS = {p.name: p for p in SEPARATION_PARAMETERS}


@dataclass(frozen=True)
class SeparationParameters:
    """The terms of S_p; `SEPARATION_PARAMETERS` gives each one's meaning and range."""

    human_speed: float = 1.6
    human_speed_near: float = 2.0
    near_distance: float = 0.5
    camera_rate: float = 10.0
    confirm_window: int = 3
    latency: float = 0.033
    control_rate: float = 50.0
    stop_time: float = 0.1
    tracking_lag: float = 0.085
    intrusion: float = 0.2
    detector_error: float = 0.25
    robot_error: float = 0.02
    full_speed: float = 1.0
    max_reading_age: float = 0.3
    speed_window: float = 0.3

    def __post_init__(self):
        bad = [why for f in fields(self)
               if (why := _SPECS[f.name].check(getattr(self, f.name))) is not None]
        if bad:
            raise ValueError('invalid separation parameters: ' + '; '.join(bad))

    @property
    def reaction_time(self) -> float:
        """T_r, s: entry into view to the stop command."""
        return self.confirm_window / self.camera_rate + self.latency + 1.0 / self.control_rate

    @property
    def stopping_time(self) -> float:
        """T_s, s: the protective stop's ramp and the arm's lag behind it."""
        return self.stop_time + self.tracking_lag

    def stopping_distance(self, robot_speed: float) -> float:
        """B, m: how far the end effector goes from `robot_speed` (m/s) in a protective stop."""
        return robot_speed * (self.stop_time / 2.0 + self.tracking_lag)

    @property
    def uncertainty(self) -> float:
        """C + Z_d + Z_r, m."""
        return self.intrusion + self.detector_error + self.robot_error

    def human_speed_at(self, separation: float, approach_speed: float = 0.0) -> float:
        """v_h, m/s, at `separation` (m), with the measured `approach_speed` (m/s)."""
        nominal = self.human_speed_near if separation < self.near_distance else self.human_speed
        return max(nominal, approach_speed)

    def protective_distance(self, robot_speed: float, human_speed: float) -> float:
        """S_p, m, for the robot at `robot_speed` and the person at `human_speed` (m/s)."""
        return (human_speed * (self.reaction_time + self.stopping_time)
                + robot_speed * self.reaction_time + self.stopping_distance(robot_speed)
                + self.uncertainty)

    def allowed_speed(self, separation: float, human_speed: float) -> float:
        """The robot speed (m/s, >= 0) at which S_p equals `separation`; 0 if none."""
        per_speed = self.reaction_time + self.stop_time / 2.0 + self.tracking_lag
        free = separation - human_speed * (self.reaction_time + self.stopping_time) \
            - self.uncertainty
        return max(0.0, free / per_speed)


FULL, REDUCED, STOP, HOLD = 'full', 'reduced', 'stop', 'hold'


@dataclass(frozen=True)
class SeparationResult:
    """One tick's verdict: the speed scale and why."""

    speed_scale: float  # 0..1 of full speed
    kind: str  # FULL, REDUCED, STOP (the separation demands it) or HOLD (bad input)
    reason: str
    separation: float | None = None  # m, the distance that counted
    approach_speed: float = 0.0  # m/s toward the robot, measured
    protective_distance: float | None = None  # m, S_p at the speed allowed
    speed: float = 0.0  # m/s, the end-effector speed allowed (speed_scale x full_speed)


class SeparationMonitor:
    """Scale the robot's speed so that the person stays beyond the protective distance."""

    def __init__(self, params: SeparationParameters | None = None):
        self.params = params or SeparationParameters()
        self._readings: list[tuple[float, float]] = []  # (stamp, distance) of the current track
        self._raw: tuple[float, float] | None = None  # the last reading as it came
        self._last_stamp: float | None = None  # of any reading, a person or nobody
        self._fault = ''  # why the last reading could not be used
        self._implausible = ''  # why the last distance was not believed
        self._unexplained = 0  # plausible readings still needed after an appearance inside S_p
        self._scale = 0.0  # the last speed scale

    def observe(self, stamp: float, distance: float | None) -> None:
        """Take one reading at `stamp` (s): the person's smallest distance (m), None for nobody."""
        p = self.params
        self._last_stamp = stamp
        self._fault = self._implausible = ''
        if distance is None:
            self._readings, self._raw = [], None
            self._unexplained = 0
            return
        if not math.isfinite(distance):
            self._fault = f'person distance is {distance}'
            self._readings, self._raw = [], None
            return
        raw, self._raw = self._raw, (stamp, distance)
        if not self._readings:
            human = p.human_speed_at(distance)
            limit = p.protective_distance(self._scale * p.full_speed, human)
            if distance <= limit:  # nobody was there a reading ago
                self._unexplained = p.confirm_window
            self._readings = [(stamp, distance)]
            return
        last_stamp, last = self._readings[-1]
        dt = max(stamp - last_stamp, 0.0)
        # a person moves at most human_speed_near, and each reading may err by detector_error;
        # a jump is believed once a second reading agrees with it, and a nearer one at once
        possible = max(p.human_speed_near, self.approach_speed()) * dt + 2.0 * p.detector_error
        agrees = raw is not None and abs(distance - raw[1]) <= \
            max(p.human_speed_near, self.approach_speed()) * max(stamp - raw[0], 0.0) \
            + 2.0 * p.detector_error
        if abs(distance - last) > possible and not agrees:
            self._implausible = (f'person distance jumped from {last:.2f} m to {distance:.2f} m '
                                 f'in {dt:.2f} s (a person covers at most {possible:.2f} m)')
            distance = min(distance, last)
        elif self._unexplained:
            self._unexplained -= 1
        self._readings.append((stamp, distance))
        keep = stamp - max(p.speed_window, dt)
        self._readings = [r for r in self._readings if r[0] >= keep - 1e-9]

    @property
    def tracking(self) -> bool:
        """Return whether a measured person (or a reading that could not be used) is current."""
        return bool(self._readings) or bool(self._fault)

    def approach_speed(self) -> float:
        """Return the measured speed toward the robot, m/s (0 without two readings)."""
        if len(self._readings) < 2:
            return 0.0
        (t0, d0), (t1, d1) = self._readings[0], self._readings[-1]
        return max(0.0, (d0 - d1) / (t1 - t0)) if t1 > t0 else 0.0

    def assess(self, now: float) -> SeparationResult:
        """Return the speed scale at `now` (s) and its reason."""
        result = self._assess(now)
        self._scale = result.speed_scale
        if result.speed_scale > 0.0:
            result = replace(result, speed=result.speed_scale * self.params.full_speed)
        return result

    def _assess(self, now: float) -> SeparationResult:
        p = self.params
        if self._last_stamp is None or now - self._last_stamp > p.max_reading_age:
            age = 'no person distance yet' if self._last_stamp is None else \
                f'no person distance for {now - self._last_stamp:.2f} s'
            return SeparationResult(0.0, HOLD, f'{age}; holding')
        if self._fault:
            return SeparationResult(0.0, HOLD, f'{self._fault}; holding')
        if not self._readings:
            return SeparationResult(1.0, FULL, 'no person in view; full speed')
        separation = self._readings[-1][1]
        approach = self.approach_speed()
        human = p.human_speed_at(separation, approach)
        moving = f'approaching at {approach:.2f} m/s' if approach > 0 else 'not approaching'
        words = f'person {separation:.2f} m away, {moving}'
        if self._implausible:
            words = f'{self._implausible}; counting {separation:.2f} m, {moving}'
        at_full = p.protective_distance(p.full_speed, human)
        standing = p.protective_distance(0.0, human)
        if self._unexplained:
            return SeparationResult(
                0.0, STOP, f'{words}; appeared inside the protective distance '
                f'({standing:.2f} m standing still) with no reading before: protective stop '
                f'until {self._unexplained} more readings track them', separation, approach,
                standing)
        if separation > at_full:
            return SeparationResult(1.0, FULL, f'{words}; protective distance at full speed '
                                    f'{at_full:.2f} m; speed 100 %', separation, approach,
                                    at_full)
        if separation <= standing:
            return SeparationResult(0.0, STOP, f'{words}; protective distance standing still '
                                    f'{standing:.2f} m: protective stop', separation, approach,
                                    standing)
        speed = min(p.allowed_speed(separation, human), p.full_speed)
        scale = speed / p.full_speed
        return SeparationResult(scale, REDUCED, f'{words}; protective distance '
                                f'{p.protective_distance(speed, human):.2f} m; speed '
                                f'{100.0 * scale:.0f} %', separation, approach,
                                p.protective_distance(speed, human))
