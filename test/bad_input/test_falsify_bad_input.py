"""Bad input to `hrrt falsify`: one clear line, exit 2, and nothing written that looks real.

A crashing worker is not bad input to the command: it is recorded as an error simulation and
the search goes on (src/safety_tools/test/test_falsify.py).
"""
import subprocess
import sys
import time

import pytest

from hrrt.cli import main

BAD = {  # case: (arguments after --out, the line's expected text)
    'unknown_parameter': (['--param', 'walking_speed=0.2:1.0'],
                          "--param: unknown parameter 'walking_speed' (known: scenario, "
                          'exact_entry_time, person_speed'),
    'low_above_high': (['--param', 'person_speed=1.2:0.4'],
                       '--param person_speed: low 1.2 is above high 0.4'),
    'outside_its_range': (['--param', 'exact_entry_time=0:30'],
                          '--param exact_entry_time: 0:30 leaves its range 2:14 s'),
    'unknown_scenario': (['--param', 'scenario=moonwalk'],
                         '--param scenario: unknown choice moonwalk (have: safe_stowage, '
                         'abort_on_astronaut, help_sample_falls)'),
    'budget_zero': (['--budget', '0'], '--budget must be at least 1 simulation, got 0'),
    'no_workers': (['--workers', '0'], '--workers must be at least 1, got 0'),
    'unreachable_ray': (['--ray', '127.0.0.1:9'],
                        '--ray 127.0.0.1:9: no Ray head answers there within 10 s'),
    'not_an_address': (['--ray', 'headnode'], "--ray must be HOST:PORT (or auto), got "
                                              "'headnode'"),
}


@pytest.mark.parametrize('case', list(BAD))
def test_bad_input_is_one_line_exit_2_and_no_result(tmp_path, capsys, case):
    extra, expected = BAD[case]
    out = tmp_path / 'out'
    argv = ['falsify', '--env', 'lunar_habitat', '--budget', '3', '--out', str(out), *extra]
    started = time.monotonic()
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.count('\n') == 0 and err.startswith('hrrt falsify: error: '), err
    assert expected in err
    assert not out.exists()  # no folder, no study, no falsify.json
    assert time.monotonic() - started < 30.0


def test_the_real_command_prints_no_traceback(tmp_path):
    result = subprocess.run([sys.executable, '-m', 'hrrt.cli', 'falsify', '--budget', '2',
                             '--param', 'person_speed=2:1', '--out', str(tmp_path / 'o')],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2, result.stderr
    assert 'Traceback' not in result.stderr
    assert result.stderr.strip() == ('hrrt falsify: error: --param person_speed: low 2 is '
                                     'above high 1')
