"""Every node's config/<pkg>.yaml mirrors the parameters its code declares, value for value."""
import importlib
from pathlib import Path

import pytest

from safety_common.parameters import defaults, load_node_config

ROOT = Path(__file__).resolve().parents[1]

NODES = [
    ('safety_reporter.AUTO_OPERATOR', ROOT / 'src/safety_reporter/config/auto_operator.yaml'),
    ('safety_reporter.CONSOLE', ROOT / 'src/safety_reporter/config/report_console.yaml'),
    ('hazard_detector', ROOT / 'src/hazard_detector/config/hazard_detector.yaml'),
    ('risk_mitigator', ROOT / 'src/risk_mitigator/config/risk_mitigator.yaml'),
    ('task_executor', ROOT / 'src/task_executor/config/task_executor.yaml'),
    ('safety_reporter', ROOT / 'src/safety_reporter/config/safety_reporter.yaml'),
    ('safety_sim', ROOT / 'sim/config/safety_sim.yaml'),
]


def table(entry):
    """Return (node name, parameter specs) for 'package' or 'package.PREFIX'."""
    package, _, prefix = entry.partition('.')
    module = importlib.import_module(f'{package}.parameters')
    prefix = f'{prefix}_' if prefix else ''
    return getattr(module, f'{prefix}NODE_NAME'), getattr(module, f'{prefix}PARAMETERS')


@pytest.mark.parametrize('entry, config', NODES, ids=[n for n, _ in NODES])
def test_config_file_mirrors_declared_defaults(entry, config):
    node_name, specs = table(entry)
    assert load_node_config(config, node_name) == defaults(specs)


@pytest.mark.parametrize('entry, config', NODES, ids=[n for n, _ in NODES])
def test_every_parameter_is_described(entry, config):
    _, specs = table(entry)
    assert all(len(p.description) > 10 for p in specs)


@pytest.mark.parametrize('robot_config, scene', [
    ('task_executor.yaml', 'lunar_habitat'), ('task_executor_valkyrie.yaml', 'household')])
def test_configured_lever_arms_bound_the_scene(robot_config, scene):
    """The executor's reduced-speed bound is only as good as its lever arms: they must not be
    shorter than what the scene's kinematic chain allows."""
    import yaml

    from safety_sim.household import TASK_JOINT_NAMES, HouseholdSim
    from safety_sim.lever_arms import lever_arm_bounds
    from safety_sim.simulation import EE_SITE, JOINT_NAMES, LunarHabitatSim

    path = ROOT / 'src/task_executor/config' / robot_config
    arms = yaml.safe_load(path.read_text())['task_executor']['ros__parameters']['tcp_lever_arms']
    sim, joints, site = ((LunarHabitatSim(), JOINT_NAMES[:8], EE_SITE) if scene == 'lunar_habitat'
                         else (HouseholdSim(), TASK_JOINT_NAMES, 'ee_site'))
    with sim:
        needed = lever_arm_bounds(sim.model, joints, site)
    assert len(arms) == len(needed)
    assert all(a >= n for a, n in zip(arms, needed)), (arms, needed)


ROBOT_OVERRIDES = sorted(p for robot in ('imetro', 'valkyrie')
                         for p in (ROOT / 'src').glob(f'*/config/*_{robot}.yaml')
                         if p.stem.rsplit('_', 1)[0] == p.parents[1].name)


@pytest.mark.parametrize('path', ROBOT_OVERRIDES, ids=[p.name for p in ROBOT_OVERRIDES])
def test_a_robots_overrides_are_declared_parameters_with_valid_values(path):
    node_name, specs = table(path.parents[1].name)
    given = load_node_config(path, node_name)
    known = {s.name: s for s in specs}
    assert given and set(given) <= set(known), sorted(set(given) - set(known))
    assert [known[name].check(value) for name, value in given.items()] == [None] * len(given)
