import math

import pytest

from safety_common.parameters import ParamSpec, load_node_config, validate

SPECS = (
    ParamSpec('rate', 10.0, 'Hz', minimum=0.1, maximum=100.0),
    ParamSpec('window', 3, 'frames', minimum=1, maximum=30),
    ParamSpec('environment', 'lunar_habitat', 'env'),
    ParamSpec('enabled', True, 'flag'),
)


@pytest.mark.parametrize('values, fragment', [
    ({'rate': 0.0}, 'below its minimum'),
    ({'rate': 1000.0}, 'above its maximum'),
    ({'rate': math.nan}, 'finite'),
    ({'window': 'three'}, 'must be an integer'),
    ({'window': 2.5}, 'must be an integer'),
    ({'rate': 'fast'}, 'must be a number'),
    ({'environment': 3}, 'must be a string'),
    ({'enabled': 1}, 'must be a bool'),
])
def test_rejects_bad_values_with_a_reason(values, fragment):
    reasons = validate(SPECS, values)
    assert len(reasons) == 1 and fragment in reasons[0]


def test_accepts_good_values_and_ignores_foreign_parameters():
    assert validate(SPECS, {'rate': 5, 'window': 2, 'use_sim_time': True}) == []


def test_load_node_config_names_the_missing_section(tmp_path):
    path = tmp_path / 'p.yaml'
    path.write_text('other:\n  ros__parameters: {a: 1}\n')
    assert load_node_config(path, 'other') == {'a': 1}
    with pytest.raises(ValueError, match='no mine.ros__parameters'):
        load_node_config(path, 'mine')
