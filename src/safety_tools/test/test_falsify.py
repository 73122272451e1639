"""The falsification engine on a closed-form objective: local Ray, Optuna, the report.

The objective is a small real function of the parameters (a disc of violations around a known
point), so the tests know which simulations violate and where the region lies. The run of the
real fast loop is in test_falsify_fastloop.py.
"""
import json
import math
import os

import pytest

from safety_tools import falsify, falsify_report
from safety_tools.falsify import Dimension

SPACE = [Dimension('scenario', choices=('near', 'far')),
         Dimension('x', 0.0, 1.0, unit='m'), Dimension('y', 0.0, 1.0, unit='m')]
CENTRE, RADIUS = (0.8, 0.2), 0.3


def disc(env, scenario, seed, values):
    """Violated (negative) within RADIUS of CENTRE in the `near` scenario."""
    gap = math.dist((values['x'], values['y']), CENTRE) - RADIUS
    return {'stays_out': gap if scenario == 'near' else 1.0, 'always_true': 2.0}, {'seed': seed}


@pytest.fixture(scope='module')
def ray_local():
    import ray

    falsify.start_ray(None, 1)
    yield
    ray.shutdown()


def run(out, search='optuna', budget=4, evaluate=disc, **kw):
    return falsify.run_falsify('lunar_habitat', budget, search, out, seed=4001,
                               evaluate=evaluate, space=SPACE, **kw)


# --------------------------------------------------------------------------- parameters

def test_param_narrows_a_range_and_the_choices():
    space = falsify.narrow(SPACE, ['x=0.2:0.4', 'scenario=near'])
    assert space[1] == Dimension('x', 0.2, 0.4, unit='m')
    assert space[0].choices == ('near',) and space[2] == SPACE[2]
    dists, fixed = falsify._distributions(space)
    assert fixed == {'scenario': 'near'} and set(dists) == {'x', 'y'}


@pytest.mark.parametrize('param, message', [
    ('speed=0:1', "unknown parameter 'speed' (known: scenario, x, y)"),
    ('x=0.6:0.2', 'low 0.6 is above high 0.2'),
    ('x=-1:0.5', 'leaves its range 0:1 m'),
    ('x=a:b', 'LO:HI must be numbers'),
    ('x', 'must be NAME=LO:HI'),
    ('scenario=nowhere', 'unknown choice nowhere (have: near, far)'),
    ('scenario=0:1', 'takes choices'),
])
def test_a_bad_param_is_one_clear_error(param, message):
    with pytest.raises(ValueError, match=message.replace('(', r'\(').replace(')', r'\)')):
        falsify.narrow(SPACE, [param])


@pytest.mark.parametrize('kw, message', [
    ({'budget': 0}, 'at least 1 simulation, got 0'),
    ({'workers': 0}, '--workers must be at least 1'),
    ({'search': 'grid'}, '--search must be one of random, optuna'),
])
def test_bad_settings_fail_before_anything_is_written(tmp_path, kw, message):
    args = {'budget': 3, 'search': 'optuna', **kw}
    with pytest.raises(ValueError, match=message):
        run(tmp_path / 'out', **args)
    assert not (tmp_path / 'out').exists()


def test_an_unreachable_ray_head_is_one_line_and_quick():
    with pytest.raises(OSError, match=r'--ray 127\.0\.0\.1:9: no Ray head answers there'):
        falsify.check_address('127.0.0.1:9')
    with pytest.raises(ValueError, match='--ray must be HOST:PORT'):
        falsify.check_address('somewhere')


# --------------------------------------------------------------------------- the engine

def test_search_and_random_baseline_share_one_out(tmp_path, ray_local):
    out = tmp_path / 'out'
    run(out, 'optuna', budget=5)
    data = run(out, 'random', budget=5)
    assert set(data['searches']) == {'optuna', 'random'}
    for name, found in data['searches'].items():
        rows = found['simulations']
        assert len(rows) == 5 and found['summary']['finished']
        for r in rows:  # every objective is the minimum of its properties, as disc gives them
            expected, _ = disc('', r['values']['scenario'], 4001, r['values'])
            assert r['robustness'] == pytest.approx(expected, abs=1e-6)
            assert r['objective'] == pytest.approx(min(expected.values()), abs=1e-6)
            assert 0 <= r['values']['x'] <= 1 and r['values']['scenario'] in ('near', 'far')
        bad = [r for r in rows if r['objective'] < 0]
        assert found['summary']['violations'] == len(bad)
        assert found['settings']['seed'] == 4001
    assert data['searches']['random']['settings']['sampler'] == 'random'
    written = json.loads((out / 'falsify.json').read_text())
    assert written['searches']['optuna']['summary'] == data['searches']['optuna']['summary']
    assert (out / 'falsify.png').stat().st_size > 1000
    assert '| optuna | tpe | 4001 | 5/5 |' in (out / 'falsify.md').read_text()
    assert not (out / 'logs').exists()


def test_a_finished_search_is_not_rerun_and_other_settings_cannot_resume(tmp_path, ray_local):
    out = tmp_path / 'out'
    first = run(out, budget=3)['searches']['optuna']['simulations']
    with pytest.raises(ValueError, match='already holds a optuna search: add --resume'):
        run(out, budget=3)
    again = run(out, budget=3, resume=True)['searches']['optuna']['simulations']
    assert again == first
    with pytest.raises(ValueError, match='cannot resume the optuna search .* budget differ'):
        run(out, budget=4, resume=True)


def test_an_interrupted_search_resumes_where_it_stopped(tmp_path, ray_local):
    out = tmp_path / 'out'
    out.mkdir()
    settings = falsify.settings_of('lunar_habitat', 'optuna', 4, 4001, 'tpe', SPACE, 1, None)
    study = falsify.open_study(out, settings, False, falsify.make_sampler('optuna', 'tpe',
                                                                          4001, 1))
    seen = []

    def stop_after_two():
        seen.append(1)
        if len(seen) == 2:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        falsify.search(study, SPACE, 'lunar_habitat', 4, 4001, 1, 130, out, disc,
                       on_result=stop_after_two)
    before = falsify_report.simulations(study)
    assert len(before) == 2
    rows = run(out, budget=4, resume=True)['searches']['optuna']['simulations']
    assert len(rows) == 4 and rows[:2] == before


def test_a_raising_or_crashing_worker_is_an_error_and_the_search_goes_on(tmp_path, ray_local):
    def fragile(env, scenario, seed, values):
        if values['y'] > 0.6 or values['x'] > 0.9:
            print('about to fail at', round(values['x'], 3), flush=True)
            if values['y'] > 0.6:
                os._exit(3)  # the worker process dies mid-simulation
            raise RuntimeError('boom')
        return disc(env, scenario, seed, values)

    data = run(tmp_path / 'out', 'random', budget=4, evaluate=fragile)
    found = data['searches']['random']
    rows = found['simulations']
    assert len(rows) == 4
    errors = [r for r in rows if 'error' in r]
    assert found['summary']['errors'] == len(errors)
    crashed = [r for r in errors if r['values']['y'] > 0.6]
    raised = [r for r in errors if r['values']['y'] <= 0.6]
    assert crashed and raised  # seed 4001 draws both kinds of failure
    for r in errors:  # each failure is recorded with its own log, never as a robustness
        assert 'objective' not in r
        assert f'about to fail at {round(r["values"]["x"], 3)}' in r['log']
    assert all(r['error'] == 'RuntimeError: boom' for r in raised)
    assert all('boom' not in r['error'] for r in crashed)
    ok = [r for r in rows if r['values']['y'] <= 0.6 and r['values']['x'] <= 0.9]
    assert ok and all('objective' in r for r in ok)


def test_every_task_gets_localhost_discovery_and_its_own_domain(tmp_path, ray_local):
    def where(env, scenario, seed, values):
        return {'p': 1.0}, {'range': os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'],
                            'domain': os.environ['ROS_DOMAIN_ID']}

    data = run(tmp_path / 'out', budget=2, evaluate=where, domain_base=45)
    for r in data['searches']['optuna']['simulations']:
        assert r['info'] == {'range': 'LOCALHOST', 'domain': '45'}


# --------------------------------------------------------------------------- the report

def rows_on_a_grid():
    rows, n = [], 0
    for scenario in ('near', 'far'):
        for i in range(8):
            for j in range(8):
                values = {'scenario': scenario, 'x': (i + 0.5) / 8, 'y': (j + 0.5) / 8}
                props, _ = disc('', scenario, 0, values)
                rows.append({'trial': n, 'values': values, 'robustness': props,
                             'objective': min(props.values()),
                             'violated': sorted(k for k, v in props.items() if v < 0)})
                n += 1
    return rows


def test_clusters_find_the_disc_as_one_region_of_the_near_scenario():
    rows = rows_on_a_grid()
    found = falsify_report.clusters(SPACE, rows)
    bad = {r['trial'] for r in rows if r['objective'] < 0}
    assert bad and set().union(*(c['trials'] for c in found)) == bad
    main = max(found, key=lambda c: c['violations'])
    assert main['region']['scenario'] == ['near']
    lo, hi = main['region']['x']
    assert lo <= CENTRE[0] <= hi and lo > 0.3  # the disc's x, not the whole range
    assert main['violations_span']['scenario'] == ['near']
    assert main['properties'] == ['stays_out']
    text = falsify_report.describe_region(SPACE, main['region'])
    assert 'scenario in {near}' in text and 'x in [' in text


def test_no_violation_no_cluster():
    rows = [r for r in rows_on_a_grid() if r['values']['scenario'] == 'far']
    assert falsify_report.clusters(SPACE, rows) == []


def test_proposals_are_hazards_the_knowledge_accepts_with_their_provenance():
    rows = rows_on_a_grid()
    run_ = {'settings': falsify.settings_of('lunar_habitat', 'optuna', len(rows), 4002, 'tpe',
                                            SPACE, 1, None),
            'simulations': rows, 'clusters': falsify_report.clusters(SPACE, rows)}
    data = falsify_report.proposals('lunar_habitat', {'optuna': run_})
    assert len(data['proposals']) == len(run_['clusters'])
    first = data['proposals'][0]
    hazard = first['hazard']
    assert hazard['name'] == 'falsified_optuna_region_1'
    assert hazard['mitigation'] == 'abort_task' and hazard['consequence_states'] == ['harm_human']
    assert 1 <= hazard['likelihood'] <= 5 and 'seed 4002' in hazard['source']
    trials = [s['trial'] for s in first['provenance']['scenarios']]
    assert trials == run_['clusters'][0]['trials']
    assert all(s['robustness']['stays_out'] < 0 for s in first['provenance']['scenarios'])

    # the grid's rows record no detector or RMAUM times: routed nowhere in particular
    assert first['route']['fix'] == 'unknown'


def happened(hazards, raised, decided, expected='abort_task'):
    """A fast-loop `info` dict: truth hazards from 3 s, the detector's and RMAUM's first times."""
    return {'hazards': hazards, 'first_truth': {h: 3.0 for h in hazards},
            'first_raised': raised, 'first_decided': decided,
            'verdict': {'expected_mitigation': expected}}


@pytest.mark.parametrize('info, fix, why', [
    (happened(['human_enters_workspace'], {}, {'continue_task': 0.0}), 'detector',
     'the detector never raised human_enters_workspace (from 3.00 s)'),
    (happened(['human_enters_workspace'], {'human_enters_workspace': 3.2},
              {'continue_task': 0.0, 'lower_velocities': 3.2}), 'knowledge',
     'the RMAUM decided continue_task, lower_velocities, never abort_task'),
    (happened(['human_enters_workspace'], {'human_enters_workspace': 3.2},
              {'continue_task': 0.0, 'abort_task': 3.3}), 'executor',
     'raised human_enters_workspace at 3.20 s; abort_task decided at 3.30 s, and still violated'),
    ({'hazards': ['human_enters_workspace'], 'decisions': ['abort_task']}, 'unknown',
     'recorded no detector or RMAUM times'),
])
def test_a_violation_is_routed_to_the_part_that_failed(info, fix, why):
    got, reason = falsify_report.route_simulation(info)
    assert got == fix and why in reason


def test_a_cluster_goes_where_most_of_its_simulations_do():
    blind = happened(['human_enters_workspace'], {}, {'continue_task': 0.0})
    late = happened(['human_enters_workspace'], {'human_enters_workspace': 3.2},
                    {'abort_task': 3.3})
    route = falsify_report.route_cluster([{'trial': 1, 'info': blind},
                                          {'trial': 2, 'info': late},
                                          {'trial': 3, 'info': blind}])
    assert route['fix'] == 'detector' and route['counts'] == {'detector': 2, 'executor': 1}
    assert route['why'].startswith('trial 1: the detector never raised')


# --------------------------------------------------------------------------- confirmations

@pytest.mark.parametrize('env', ['lunar_habitat', 'household'])
def test_the_full_graph_takes_every_searched_parameter(env):
    from safety_tools.falsify_confirm import declared_arguments, launch_args

    declared = declared_arguments(env)
    point = {'scenario': falsify.search_space(env)[0].choices[0]}
    for d in falsify.search_space(env)[1:]:
        point[d.name] = d.choices[-1] if d.choices else (d.low + d.high) / 2
    names = {a.split(':=')[0] for a in launch_args(point['scenario'], 4005, point)}
    assert names - {'scenario', 'seed'} == set(point) - {'scenario'}
    assert names <= declared


def test_a_violation_replays_on_the_full_graph_with_the_fast_loops_settings():
    values = {'scenario': 'abort_on_astronaut', 'person_speed': 1.311855,
              'appearance': 'white_eva'}
    line = falsify_report.replay('lunar_habitat', 4100, values)['command']
    assert line.startswith('ros2 launch safety_bringup lunar_habitat_demo.launch.py '
                           'scenario:=abort_on_astronaut seed:=4100 ')
    for arg in ('person_speed:=1.311855', 'appearance:=white_eva', 'depth:=true',
                'randomize_lighting:=true', 'randomize_objects:=true'):
        assert f' {arg}' in line
    assert 'wait_for_evaluators' not in line


@pytest.mark.parametrize('verdict, confirmed, words', [
    ({'error': '', 'unsafe_events': [], 'mitigation_success': True,
      'robustness': {'p': 0.3}, 'stl_violations': []}, False, 'not confirmed'),
    ({'error': '', 'unsafe_events': ['person contact'], 'mitigation_success': True,
      'robustness': {'p': -0.1}, 'stl_violations': ['p']}, True,
     'confirmed: person contact; STL violated: p'),
    ({'error': 'graph exited 1: [ERROR] slow to stop', 'unsafe_events': [],
      'mitigation_success': False, 'robustness': {'p': -0.5}, 'stl_violations': ['p']}, True,
     "failed mitigation; STL violated: p (the graph's exit: graph exited 1)"),
    ({'error': 'timed out', 'unsafe_events': [], 'mitigation_success': False,
      'robustness': {'p': 0.2}, 'stl_violations': []}, None, 'error: timed out'),
    ({'error': 'WorkerCrashedError'}, None, 'error: WorkerCrashedError'),
])
def test_a_rerun_is_judged_on_what_the_evaluator_heard(verdict, confirmed, words):
    from safety_tools.falsify_confirm import verdict_status

    status = verdict_status(verdict)
    assert status['confirmed'] is confirmed and words in status['status']


def test_a_lone_violation_is_reported_at_its_point_not_as_a_region():
    rows = [r for r in rows_on_a_grid() if r['objective'] >= 0][:20]
    lone = next(r for r in rows_on_a_grid() if r['objective'] < 0)
    found = falsify_report.clusters(SPACE, rows + [lone])
    json.dumps(found)  # plain JSON, as falsify.json writes it
    assert len(found) == 1 and not found[0]['bounded'] and found[0]['trials'] == [lone['trial']]
    text = falsify_report.describe_cluster(SPACE, found[0])
    x = round(lone['values']['x'], 4)
    assert text.startswith('too few violations (1) to bound a region')
    assert f'x in [{x:g}, {x:g}]' in text
