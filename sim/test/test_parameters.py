"""config/safety_sim.yaml mirrors the node's parameter table; package files are in place."""
import re

import yaml
from sim_testing import SIM_DIR

from safety_sim.parameters import NODE_NAME, PARAMETERS, defaults, validate

EXPECTED = {
    "scenario": "abort_on_astronaut", "seed": 0, "astronaut_entry_time": 7.0, "camera_rate": 10.0,
    "camera_width": 320, "camera_height": 240, "joint_state_rate": 50.0, "real_time_factor": 1.0,
    "duration": 0.0, "lighting_scale": 1.0,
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


def test_package_files():
    xml = (SIM_DIR / "package.xml").read_text()
    assert "<name>safety_sim</name>" in xml and "maintainers@hrrt-safety.dev" in xml
    for dep in ("rclpy", "sensor_msgs", "geometry_msgs", "rosgraph_msgs", "std_msgs", "safety_interfaces"):
        assert f"<exec_depend>{dep}</exec_depend>" in xml
    setup = (SIM_DIR / "setup.py").read_text()
    assert "sim_node = safety_sim.sim_node:main" in setup
    assert re.search(r"share/' \+ package_name \+ '/scenes'", setup)
    assert (SIM_DIR / "resource" / "safety_sim").is_file()
