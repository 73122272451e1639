"""`hrrt falsify` on the real fast loop and STL: two short simulations on a local Ray.

The simulations are cut at 2 s of sim time (`duration`), which keeps the test at seconds of CPU;
the check is the same as for a whole scenario: what the search records is what the fast loop
and STL give for those parameters, and a recorded point replays to the same robustness.
"""
import json

import pytest

from safety_tools import falsify, stl

SEED = 4004


@pytest.fixture(scope='module')
def searched(tmp_path_factory):
    import ray

    out = tmp_path_factory.mktemp('falsify')
    try:
        data = falsify.run_falsify('lunar_habitat', 2, 'random', out, seed=SEED, duration=2.0,
                                   params=['scenario=abort_on_astronaut'], domain_base=45)
    finally:
        ray.shutdown()
    return out, data


def test_each_simulation_records_every_property_and_their_minimum(searched):
    out, data = searched
    run = data['searches']['random']
    assert run['summary']['simulations'] == 2 and run['summary']['errors'] == 0
    assert run['settings']['duration_s'] == 2.0 and run['settings']['code']['fastloop.py']
    for r in run['simulations']:
        assert set(r['robustness']) == set(stl.ENV_PROPERTIES['lunar_habitat'])
        assert r['objective'] == min(r['robustness'].values())
        assert r['values']['scenario'] == 'abort_on_astronaut'
        assert r['info']['sim_time'] == pytest.approx(2.0, abs=0.05)
        assert r['cpu_s'] > 0
    written = json.loads((out / 'falsify.json').read_text())
    assert written['searches']['random']['simulations'] == run['simulations']
    violations = sorted((out / 'violations').glob('random-*.json'))
    assert len(violations) == run['summary']['violations']


def test_a_recorded_point_replays_to_the_same_robustness(searched):
    _, data = searched
    row = data['searches']['random']['simulations'][0]
    values = {k: v for k, v in row['values'].items() if k != 'scenario'}
    again, _ = falsify.simulate('lunar_habitat', 'abort_on_astronaut', SEED, values,
                                duration=2.0)
    assert again == pytest.approx(row['robustness'], abs=1e-5)
