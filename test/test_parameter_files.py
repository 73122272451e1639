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
