"""Every node's config/<pkg>.yaml mirrors the parameters its code declares, value for value."""
import importlib
from pathlib import Path

import pytest

from safety_common.parameters import defaults, load_node_config

ROOT = Path(__file__).resolve().parents[1]

NODES = [
    ('hazard_detector', ROOT / 'src/hazard_detector/config/hazard_detector.yaml'),
    ('risk_mitigator', ROOT / 'src/risk_mitigator/config/risk_mitigator.yaml'),
    ('task_executor', ROOT / 'src/task_executor/config/task_executor.yaml'),
    ('safety_reporter', ROOT / 'src/safety_reporter/config/safety_reporter.yaml'),
    ('safety_sim', ROOT / 'sim/config/safety_sim.yaml'),
]


@pytest.mark.parametrize('package, config', NODES, ids=[n for n, _ in NODES])
def test_config_file_mirrors_declared_defaults(package, config):
    module = importlib.import_module(f'{package}.parameters')
    assert load_node_config(config, module.NODE_NAME) == defaults(module.PARAMETERS)


@pytest.mark.parametrize('package, config', NODES, ids=[n for n, _ in NODES])
def test_every_parameter_is_described(package, config):
    module = importlib.import_module(f'{package}.parameters')
    assert all(len(p.description) > 10 for p in module.PARAMETERS)
