"""config/safety_sim.yaml mirrors the node's parameter table; package files are in place."""
import re

import yaml
from sim_testing import SIM_DIR

from safety_sim.parameters import NODE_NAME, PARAMETERS, defaults, validate

EXPECTED = {
    "environment": "lunar_habitat", "scenario": "abort_on_astronaut", "seed": 0,
    "astronaut_entry_time": 7.0, "camera_rate": 10.0, "camera_width": 320, "camera_height": 240,
    "joint_state_rate": 50.0, "command_lookahead": 0.04, "real_time_factor": 1.0, "duration": 0.0,
    "lighting_scale": 1.0,
    "randomize_lighting": False, "depth_enabled": True, "depth_noise_seed": 0, "randomize_objects": False, "wait_for_graph": False, "wait_for_evaluators": 0,
    "appearance": "default", "joint_command_publishers": ["*"],
    **{name: -1.0 for name in (
        "exact_entry_time", "person_speed", "person_start_y", "person_lane_y", "person_stop_x",
        "person_lane_x", "lighting_intensity", "lighting_tint_r", "lighting_tint_g",
        "lighting_tint_b", "lighting_azimuth", "lighting_elevation", "sample_x", "sample_y",
        "obstacle_x", "obstacle_y")},
    "person_direction": "default",
}


def test_yaml_mirrors_the_parameter_table():
    doc = yaml.safe_load((SIM_DIR / "config" / "safety_sim.yaml").read_text())
    values = doc[NODE_NAME]["ros__parameters"]
    assert values == defaults()
    assert defaults() == EXPECTED
    for name, value in values.items():  # same types (a float default stays a float)
        assert type(value) is type(EXPECTED[name])
    assert all(spec.description for spec in PARAMETERS)
    assert len({s.name for s in PARAMETERS}) == len(PARAMETERS)  # declared once


def test_validation():
    assert validate(defaults()) == []
    assert validate({"use_sim_time": True}) == []
    assert validate({"scenario": "nope"})
    assert validate({"lighting_scale": 3.0})
    assert validate({"camera_rate": float("nan")})
    assert validate({"seed": 1.5})
    assert validate({"duration": -1.0})
    assert validate({"environment": "moon_base"})
    assert validate({"randomize_lighting": 1})  # a bool, not an int
    assert validate({"randomize_objects": True}) == []
    assert validate({"appearance": "random"}) == [] and validate({"appearance": "white_eva"}) == []
    assert validate({"appearance": "purple"})


def test_scenario_must_belong_to_the_environment():
    assert validate({"environment": "household", "scenario": "safe_handoff"}) == []
    assert validate({"environment": "lunar_habitat", "scenario": "help_sample_falls"}) == []
    reasons = validate({"environment": "household", "scenario": "abort_on_astronaut"})
    assert len(reasons) == 1 and "safe_handoff" in reasons[0]
    assert validate({"environment": "lunar_habitat", "scenario": "supervise_collision"})
    assert validate(dict(defaults(), environment="household"))  # the default scenario is lunar


def test_package_files():
    xml = (SIM_DIR / "package.xml").read_text()
    assert "<name>safety_sim</name>" in xml and "maintainers@hrrt-safety.dev" in xml
    for dep in ("rclpy", "sensor_msgs", "geometry_msgs", "rosgraph_msgs", "std_msgs", "safety_interfaces"):
        assert f"<exec_depend>{dep}</exec_depend>" in xml
    setup = (SIM_DIR / "setup.py").read_text()
    assert "sim_node = safety_sim.entry_points:sim_node" in setup
    assert "entry_point('safety_sim.sim_node:main')" in (SIM_DIR / "safety_sim" / "entry_points.py").read_text()
    assert re.search(r"share/' \+ package_name \+ '/scenes'", setup)
    assert (SIM_DIR / "resource" / "safety_sim").is_file()
