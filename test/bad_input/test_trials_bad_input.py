"""Bad input to `hrrt trials`: one clear line, exit 2, and no folder that looks like a run.

A trial whose worker fails is not bad input: it is recorded as an errored trial and the run
goes on (test/graph/test_trials_on_ray.py).
"""
import time

import pytest

from hrrt.cli import main

BAD = {  # case: (arguments after --out, the line's expected text)
    'unreachable_ray': (['--ray', '127.0.0.1:9'],
                        '--ray 127.0.0.1:9: no Ray head answers there within 10 s'),
    'not_an_address': (['--ray', 'headnode'], "--ray must be HOST:PORT (or auto), got "
                                              "'headnode'"),
    'no_cpus': (['--ray', 'local', '--cpus-per-trial', '0'],
                '--cpus-per-trial must lie in (0, 64], got 0.0'),
    'no_trials': (['--n', '0'], '--n and --workers must be at least 1'),
    'no_workers': (['--workers', '0'], '--n and --workers must be at least 1'),
    'bad_lighting': (['--lighting', '0.1:3'], 'lighting must satisfy 0.2 <= LO <= HI <= 2.0'),
}


@pytest.mark.parametrize('case', list(BAD))
def test_bad_input_is_one_line_exit_2_and_no_result(tmp_path, capsys, case):
    extra, expected = BAD[case]
    out = tmp_path / 'out'
    argv = ['trials', '--env', 'lunar_habitat', '--n', '2', '--out', str(out), *extra]
    started = time.monotonic()
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.count('\n') == 0 and err.startswith('hrrt trials: error: '), err
    assert expected in err
    assert not out.exists()
    assert time.monotonic() - started < 30.0
