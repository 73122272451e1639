"""`hrrt trials --ray`: trials as Ray tasks, each graph in its own ROS domain.

A local Ray (`--ray local`) runs the same code as a cluster's workers: the task runs the trial
with its signals and log in a folder of its own and returns them, and the driver writes them
into OUT. A worker that dies is an errored trial, and the run goes on.
"""
import json
import os

import pytest

from safety_tools import trials


@pytest.fixture
def local_ray():
    import ray

    yield
    if ray.is_initialized():
        ray.shutdown()


@pytest.mark.graph
def test_a_trial_runs_as_a_ray_task_and_its_signals_come_back(tmp_path, local_ray):
    domain = int(os.environ.get('ROS_DOMAIN_ID', '77'))
    summary = trials.run_trials('lunar_habitat', 1, 4005, (0.2, 2.0), tmp_path,
                                domain_base=domain, ray='local', cpus_per_trial=2.0)
    data = json.loads((tmp_path / 'trials.json').read_text())
    trial = data['trials'][0]
    assert data['settings']['engine'] == 'ray local'
    assert trial['error'] == '' and trial['mitigation_success'], trial
    assert summary['overall']['mitigation_success'] == 1.0
    assert (tmp_path / 'signals' / '0.json').is_file()  # written by the driver
    assert not (tmp_path / 'logs').exists()  # a trial that passed leaves no log


def _dies(*args):
    os._exit(3)


def test_a_worker_that_dies_is_an_errored_trial(local_ray):
    import ray

    pool = trials._RayPool('local', 1, 1.0)
    try:
        pool._task = ray.remote(num_cpus=1, max_retries=0)(_dies)
        ref = pool.submit('lunar_habitat', (7, 4005, 'safe_stowage'), 0, 1.0, 10.0, 'default',
                          False, None, None)
        r = pool.result(pool.next_done([ref]))
    finally:
        pool.close()
    assert (r.index, r.seed, r.scenario) == (7, 4005, 'safe_stowage')
    assert "Ray worker failed" in r.error and not r.mitigation_success
