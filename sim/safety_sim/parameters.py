"""The sim node's parameters, declared once from this ROS-free table.

``config/safety_sim.yaml`` mirrors it exactly (a test checks names and defaults). Every parameter
is read-only: it is fixed when the node starts (set it with ``--ros-args -p name:=value`` or a
params file).

The scenario parameters (``SCENARIO_PARAMETERS``: the person's entry time, speed, path and
direction, the lighting's intensity, tint and direction, object places) are unset by default:
``UNSET`` (-1.0) for numbers, 'default' for the direction. Unset keeps today's seeded draw
exactly; a set value replaces that one draw. ``scene_kwargs`` turns them into the keyword
arguments of the simulation cores.
"""

from __future__ import annotations

import math
from typing import Any, Iterable, Mapping

from safety_common import parameters as common
from safety_common.parameters import ParamSpec

from . import household, simulation
from .appearance import CHOICES as APPEARANCE_CHOICES
from .household import SCENARIOS as HOUSEHOLD_SCENARIOS
from .lighting import ELEVATION_RANGE, LIGHTING_SCALE_RANGE, TINT_RANGE
from .simulation import SCENARIOS as LUNAR_SCENARIOS

NODE_NAME = "sim_node"
#: environment -> its scenarios (the scenario parameter must be one of its environment's)
ENVIRONMENTS: dict[str, tuple[str, ...]] = {
    "lunar_habitat": LUNAR_SCENARIOS,
    "household": HOUSEHOLD_SCENARIOS,
}
ALL_SCENARIOS: tuple[str, ...] = LUNAR_SCENARIOS + HOUSEHOLD_SCENARIOS

#: the value of an unset numeric scenario parameter (outside every one's range)
UNSET = -1.0
#: the value of an unset person_direction
UNSET_DIRECTION = "default"
#: numeric scenario parameter -> (low, high, the environment it applies to or None: both)
SCENARIO_RANGES: dict[str, tuple[float, float, str | None]] = {
    "exact_entry_time": (0.0, 3600.0, None),
    "person_speed": (*simulation.PERSON_SPEED_RANGE, None),
    **{name: (*r, "lunar_habitat") for name, r in simulation.PATH_RANGES.items()},
    "person_lane_x": (*household.LANE_X_RANGE, "household"),
    "lighting_intensity": (*LIGHTING_SCALE_RANGE, None),
    "lighting_tint_r": (*TINT_RANGE, None),
    "lighting_tint_g": (*TINT_RANGE, None),
    "lighting_tint_b": (*TINT_RANGE, None),
    "lighting_azimuth": (0.0, 360.0, None),
    "lighting_elevation": (round(math.degrees(ELEVATION_RANGE[0]), 6),
                           round(math.degrees(ELEVATION_RANGE[1]), 6), None),
    **{name: (*r, "lunar_habitat") for name, r in simulation.SAMPLE_RANGES.items()},
    **{name: (*r, "household") for name, r in household.OBSTACLE_RANGES.items()},
}
DIRECTION_CHOICES: tuple[str, ...] = (UNSET_DIRECTION,) + household.DIRECTIONS


def _unset_note(name: str) -> str:
    lo, hi, env = SCENARIO_RANGES[name]
    where = f" {env} only." if env else ""
    return f" {lo:g} .. {hi:g}; {UNSET:g}: unset, as the seed draws it.{where}"


_SCENARIO_DESCRIPTIONS = {
    "exact_entry_time": "Sim time (s) at which the person's torso enters the workspace, exactly "
                        "(no seeded shift; astronaut_entry_time is then ignored).",
    "person_speed": "Walking speed (m/s) of the astronaut (household: the passer-by).",
    "person_start_y": "y (m) where the astronaut's walk starts (at x = 5.5, beyond the "
                      "workspace's x = 2.5 edge); they walk straight to (person_stop_x, "
                      "person_lane_y). Unset: on the lane, parallel to the rail.",
    "person_lane_y": "y (m) of the astronaut's lane, where they stop beside the bench.",
    "person_stop_x": "x (m) where the astronaut stops beside the bench and turns to the robot.",
    "person_lane_x": "x (m) of the passer-by's lane (the table's far edge is at 0.70, the "
                     "workspace's at 1.10).",
    "lighting_intensity": "Multiplier of the lights' diffuse intensity, replacing lighting_scale "
                          "and the seeded draw.",
    "lighting_tint_r": "Red factor of the lights' colour.",
    "lighting_tint_g": "Green factor of the lights' colour.",
    "lighting_tint_b": "Blue factor of the lights' colour.",
    "lighting_azimuth": "Azimuth (deg, from +x towards +y) the key light shines towards; the "
                        "fill light turns with it.",
    "lighting_elevation": "Elevation (deg below the horizon) of the key light's direction; the "
                          "fill light moves with it.",
    "sample_x": "x (m) of the sample on the bench (within the jitter the task's waypoints grasp).",
    "sample_y": "y (m) of the sample on the bench (within the jitter the task's waypoints grasp).",
    "obstacle_x": "x (m) of the cereal box on the table (supervise_collision: replaces the "
                  "seeded obstacle pose; elsewhere an occluder or obstacle where it is put).",
    "obstacle_y": "y (m) of the cereal box on the table, at least 0.1 m from the tool and cup.",
}
SCENARIO_PARAMETERS: tuple[ParamSpec, ...] = tuple(
    ParamSpec(name, UNSET, text + _unset_note(name), minimum=UNSET, maximum=SCENARIO_RANGES[name][1])
    for name, text in _SCENARIO_DESCRIPTIONS.items()) + (
    ParamSpec("person_direction", UNSET_DIRECTION,
              "Which way the passer-by walks: right_to_left (towards -y, as by default) or "
              "left_to_right; default: unset. household only.", choices=DIRECTION_CHOICES),)


PARAMETERS: tuple[ParamSpec, ...] = (
    ParamSpec("environment", "lunar_habitat",
              "Scene: lunar_habitat (iMETRO UR10e stows a sample) or household (Valkyrie hands a "
              "tool to a person).", choices=tuple(ENVIRONMENTS)),
    ParamSpec("scenario", "abort_on_astronaut",
              "Scenario of the environment. lunar_habitat: safe_stowage (the astronaut never "
              "enters), abort_on_astronaut (the astronaut walks into the workspace at "
              "astronaut_entry_time), help_sample_falls (the sample slips out of the gripper onto "
              "the floor). household: safe_handoff (no hazard), slow_down_passerby (a person walks "
              "through the workspace at astronaut_entry_time), supervise_collision (an object "
              "stands in the arm's path).", choices=ALL_SCENARIOS),
    ParamSpec("seed", 0, "Randomisation seed (entry time +-1 s and paths; lighting and objects "
              "when randomised); deterministic.", minimum=0, maximum=2**31 - 1),
    ParamSpec("astronaut_entry_time", 7.0,
              "Nominal sim time (s) at which the astronaut's (household: the passer-by's) torso "
              "enters the workspace; the seed shifts it by up to +-1 s.", minimum=0.0, maximum=3600.0),
    ParamSpec("camera_rate", 10.0, "Rate (Hz, sim time) of camera/image_raw and sim/ground_truth_hazards.",
              minimum=0.1, maximum=60.0),
    ParamSpec("camera_width", 320, "Width (px) of the workspace camera image.", minimum=16, maximum=1280),
    ParamSpec("camera_height", 240, "Height (px) of the workspace camera image.", minimum=16, maximum=960),
    ParamSpec("joint_state_rate", 50.0, "Rate (Hz, sim time) of joint_states and sim/end_effector_pose.",
              minimum=1.0, maximum=500.0),
    ParamSpec("command_lookahead", 0.04,
              "Seconds (sim) a joint_command setpoint moves on along its velocities, from its "
              "stamp, like a robot driver's setpoint interpolation: the arm moves smoothly "
              "between the executor's ticks; 0 makes every setpoint a step.",
              minimum=0.0, maximum=0.2),
    ParamSpec("real_time_factor", 1.0,
              "Sim seconds per wall second; the node steps physics in a 10 ms wall timer.",
              minimum=0.05, maximum=20.0),
    ParamSpec("wait_for_graph", False,
              "Hold the simulation at t = 0 until a node publishes joint_command and one "
              "subscribes to camera/image_raw, so scenario timing does not depend on how fast "
              "the other nodes start."),
    ParamSpec("wait_for_evaluators", 0,
              "With wait_for_graph: also wait for this many subscribers on "
              "sim/ground_truth_hazards (a bag recorder or trial evaluator), so they see t = 0.",
              minimum=0, maximum=16),
    ParamSpec("duration", 0.0,
              "Sim seconds after which the node exits cleanly (exit code 0); 0 runs forever.",
              minimum=0.0, maximum=1.0e6),
    ParamSpec("lighting_scale", 1.0, "Multiplier of the lights' diffuse intensity (unless "
              "randomize_lighting).", minimum=LIGHTING_SCALE_RANGE[0], maximum=LIGHTING_SCALE_RANGE[1]),
    ParamSpec("randomize_lighting", False,
              "Draw the lighting from the seed: intensity 0.2x-2.0x, an RGB tint (0.8-1.2 per "
              "channel) and the lights' directions."),
    ParamSpec("depth_enabled", True,
              "Publish every camera's depth stream (<camera>/depth/image_rect_raw, 32FC1 metres, "
              "NaN invalid) and its depth/camera_info, rendered only while someone subscribes."),
    ParamSpec("depth_noise_seed", 0,
              "Seed of the depth sensors' noise (with seed and the camera): the same values give "
              "the same depth frames, whatever the lighting.", minimum=0, maximum=2**31 - 1),
    ParamSpec("randomize_objects", False,
              "Shift and turn the objects a little by seed (lunar: the sample +-2 cm along the "
              "bench; household: tool +-1.5 cm, cup and box +-3 cm); the written task waypoints "
              "still grasp them."),
    ParamSpec("appearance", "default",
              "How the people look (safety_sim.appearance): default (the orange suit and shirts "
              "of the scene files, no extras), random (clothes or suit, colours from the whole "
              "hue circle and greys, patterns, skin, hair, headwear and body size from the seed; "
              "maybe a second person and orange or skin-coloured distractor objects), or a "
              "preset: white_eva (white EVA suit; household: white clothes), blue_shirt.",
              choices=APPEARANCE_CHOICES),
    ParamSpec("joint_command_publishers", ["*"],
              "Nodes that may publish joint_command: node names, /namespace/names or fnmatch "
              "patterns. While another one publishes (or two under one name) every joint command "
              "is refused and the impostor reported. ['*'] allows any node and watches nothing; "
              "the launch files name the executor."),
) + SCENARIO_PARAMETERS


def defaults(specs: Iterable[ParamSpec] = PARAMETERS) -> dict[str, Any]:
    """Return the defaults of the sim's parameters as a name -> value mapping."""
    return common.defaults(specs)


def validate(values: Mapping[str, Any], specs: Iterable[ParamSpec] = PARAMETERS) -> list[str]:
    """Reasons why ``values`` are not acceptable (unknown names, e.g. use_sim_time, are skipped)."""
    reasons = common.validate(specs, values)
    env, scenario = values.get("environment"), values.get("scenario")
    if env in ENVIRONMENTS and isinstance(scenario, str) and scenario in ALL_SCENARIOS \
            and scenario not in ENVIRONMENTS[env]:
        reasons.append(f"scenario={scenario!r} is not a {env} scenario; expected one of "
                       f"{list(ENVIRONMENTS[env])}")
    for name, (lo, hi, only) in SCENARIO_RANGES.items():
        value = values.get(name)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value == UNSET:
            continue  # type errors are reported above
        if not lo <= value <= hi:
            reasons.append(f"{name}={value} is outside {lo:g} .. {hi:g} (or {UNSET:g}: unset)")
        elif only is not None and env in ENVIRONMENTS and env != only:
            reasons.append(f"{name} applies to {only} only, not {env}")
    direction = values.get("person_direction")
    if env == "lunar_habitat" and isinstance(direction, str) and direction != UNSET_DIRECTION:
        reasons.append("person_direction applies to household only, not lunar_habitat")
    return reasons


def scene_kwargs(values: Mapping[str, Any]) -> dict[str, Any]:
    """The simulation core's keyword arguments for the scenario parameters that are set in
    `values` (validated): the environment's own, unset ones left out (the seeded draw)."""
    env = values.get("environment", "lunar_habitat")
    out: dict[str, Any] = {}
    for name, (_, _, only) in SCENARIO_RANGES.items():
        value = values.get(name, UNSET)
        if value != UNSET and (only is None or only == env) and not name.startswith("lighting_tint"):
            out[name] = float(value)
    tint = [values.get(f"lighting_tint_{c}", UNSET) for c in "rgb"]
    if any(v != UNSET for v in tint):
        out["lighting_tint"] = tuple(None if v == UNSET else float(v) for v in tint)
    direction = values.get("person_direction", UNSET_DIRECTION)
    if env == "household" and direction != UNSET_DIRECTION:
        out["person_direction"] = direction
    return out
