"""The sim node's parameters, declared once from this ROS-free table.

``config/safety_sim.yaml`` mirrors it exactly (a test checks names and defaults). Every parameter
is read-only: it is fixed when the node starts (set it with ``--ros-args -p name:=value`` or a
params file).
"""

from __future__ import annotations

from typing import Any, Iterable, Mapping

from safety_common import parameters as common
from safety_common.parameters import ParamSpec

from .appearance import CHOICES as APPEARANCE_CHOICES
from .household import SCENARIOS as HOUSEHOLD_SCENARIOS
from .lighting import LIGHTING_SCALE_RANGE
from .simulation import SCENARIOS as LUNAR_SCENARIOS

NODE_NAME = "sim_node"
#: environment -> its scenarios (the scenario parameter must be one of its environment's)
ENVIRONMENTS: dict[str, tuple[str, ...]] = {
    "lunar_habitat": LUNAR_SCENARIOS,
    "household": HOUSEHOLD_SCENARIOS,
}
ALL_SCENARIOS: tuple[str, ...] = LUNAR_SCENARIOS + HOUSEHOLD_SCENARIOS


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
)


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
    return reasons
