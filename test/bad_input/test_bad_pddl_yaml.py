"""Malformed PDDL and YAML models through hrrt's loaders and CLI.

The CLI answers every malformed file with one line, `hrrt VERB: error: FILE: what is wrong`,
and exit code 2, never a traceback. The PDDL readers (hrrt.strips for the validator,
pyperplan through hrrt.pddl.parse) raise StripsError / PddlError, both ValueError, never
anything else. In `hrrt plan-eval`, a malformed problem or domain file is counted and listed as a
parse error of each of its pairs, with the reader's line (the scoring goes on, exit 0); a
domain file that does not exist is an error (exit 2).
"""
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from hrrt.cli import main
from hrrt.pddl import PddlError, parse
from hrrt.strips import StripsError, parse_domain, parse_problem

ROOT = Path(__file__).resolve().parents[2]
MODEL = ROOT / 'models' / 'hrrt' / 'lunar_habitat' / 'M0.yaml'
CATALOGUE = ROOT / 'models' / 'hrrt' / 'travel' / 'catalogue.yaml'

DOMAIN = """(define (domain door) (:requirements :strips)
  (:predicates (open) (closed))
  (:action push :parameters () :precondition (closed) :effect (and (open) (not (closed)))))"""
PROBLEM = "(define (problem p) (:domain door) (:init (closed)) (:goal (open)))"


def _edited_model(change):
    data = yaml.safe_load(MODEL.read_text())
    change(data)
    return yaml.safe_dump(data)


BAD_MODELS = {  # name: (file content, what the error line says)
    'truncated': (lambda: MODEL.read_text()[:1500], 'top level: missing key(s) initial, actions'),
    'unclosed_bracket': (lambda: 'format: hrrt-model/1\nname: x\nfacts: [\n',
                         'malformed YAML at line 4'),
    'duplicate_key': (lambda: 'format: hrrt-model/1\nname: x\nname: y\n',
                      "duplicate key 'name'"),
    'not_a_mapping': (lambda: '- a\n- list\n', 'top level: expected a mapping, got list'),
    'empty': (lambda: '', 'top level: expected a mapping, got NoneType'),
    'binary': (lambda: b'\x00\x01\xff\xfe binary', "cannot read the file: 'utf-8' codec"),
    'python_object_tag': (lambda: 'format: !!python/object/apply:os.system ["true"]\n',
                          'malformed YAML'),
    'unknown_format': (lambda: MODEL.read_text().replace('hrrt-model/1', 'hrrt-model/9'),
                       "format: expected 'hrrt-model/1', got 'hrrt-model/9'"),
    'undeclared_state': (lambda: _edited_model(
        lambda d: d['actions'][0]['pre'].update(no_such_fact=True)),
        "undefined state 'no_such_fact'"),
    'wrong_field_type': (lambda: _edited_model(lambda d: d.update(facts='not a list')),
                         "facts: expected a list, got 'not a list'"),
}


def write(tmp_path, name, content):
    path = tmp_path / name
    (path.write_bytes if isinstance(content, bytes) else path.write_text)(content)
    return path


@pytest.mark.parametrize('verb', ['levels', 'export-pddl'])
@pytest.mark.parametrize('case', list(BAD_MODELS))
def test_malformed_yaml_model_is_one_error_line_and_exit_2(tmp_path, capsys, verb, case):
    content, fragment = BAD_MODELS[case]
    path = write(tmp_path, f'{case}.yaml', content())
    extra = ['--out', str(tmp_path / 'out')] if verb == 'export-pddl' else []
    assert main([verb, '--model', str(path), *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f'hrrt {verb}: error: {path}')
    assert fragment in err[0]


@pytest.mark.parametrize('verb, args', [
    ('plan-tasks', ['--catalogue', '{bad}', '--out', '{out}']),
    ('plan-tasks', ['--catalogue', str(CATALOGUE), '--model', '{bad}', '--out', '{out}']),
    ('knowledge-extend', ['--env', '{bad}', '--from', str(MODEL), '--out', '{out}/k.yaml']),
    ('knowledge-extend', ['--env', 'lunar_habitat', '--from', '{bad}', '--out', '{out}/k.yaml']),
    ('redteam', ['--model', '{bad}', '--blue', 'replay:{bad}', '--out', '{out}']),
])
def test_every_yaml_input_of_the_cli_reports_a_malformed_file(tmp_path, capsys, verb, args):
    bad = write(tmp_path, 'bad.yaml', 'a: [\n')
    argv = [a.format(bad=bad, out=tmp_path / 'out') for a in args]
    assert main([verb, *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f'{bad}: malformed YAML at line 2' in err[0]


def test_model_for_another_domain_than_the_catalogue_is_refused(tmp_path, capsys):
    assert main(['plan-tasks', '--catalogue', str(CATALOGUE), '--model', str(MODEL),
                 '--out', str(tmp_path)]) == 2
    assert 'a lunar_habitat model cannot be planned on the travel catalogue' in \
        capsys.readouterr().err


def test_the_real_command_prints_no_traceback(tmp_path):
    bad = write(tmp_path, 'bad.yaml', 'facts: [\n')
    result = subprocess.run([sys.executable, '-m', 'hrrt.cli', 'levels', '--model', str(bad)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and 'Traceback' not in result.stderr
    assert result.stderr.strip() == (f'hrrt levels: error: {bad}: malformed YAML at line 2, '
                                     "column 1: expected the node content, but found "
                                     "'<stream end>'")


BAD_DOMAINS = {
    'empty': ('', 'empty PDDL text', 'the domain is empty'),
    'unbalanced_open': (DOMAIN[:-1], "unbalanced '('", 'missing closing parenthesis'),
    'unbalanced_close': (DOMAIN + ')', "unbalanced ')'", 'Unexpected token'),
    'not_pddl': ('hello world', 'expected one (define ...) form', "Expected '('"),
    'nested_too_deep': ('(' * 100_000 + ')' * 100_000, 'expected (define (domain NAME)',
                        'parentheses nested too deeply'),
    'not_strips': (DOMAIN.replace('(closed) :effect', '(or (closed) (open)) :effect'),
                   "'or' is not STRIPS", 'not in CNF'),
    'undeclared_predicate': (DOMAIN.replace('(and (open)', '(and (ajar)'),
                             'undeclared predicate ajar', 'unknown predicate ajar'),
}


@pytest.mark.parametrize('case', list(BAD_DOMAINS))
def test_malformed_pddl_domain_raises_a_clear_error_in_both_readers(case):
    text, ours, pyperplans = BAD_DOMAINS[case]
    with pytest.raises(StripsError) as error:
        parse_domain(text)
    assert ours in str(error.value)
    with pytest.raises(PddlError) as error:
        parse(text, PROBLEM)
    assert pyperplans in str(error.value)


@pytest.mark.parametrize('text, ours, pyperplan_rejects', [
    (PROBLEM[:-1], "unbalanced '('", True),
    (PROBLEM.replace('(:goal (open))', ''), 'missing (:goal ...)', True),
    (PROBLEM.replace('(:domain door)', '(:domain other)'), 'for domain other, not door', True),
    # pyperplan does not check the initial state's atoms; the validator does, so plan-eval
    # counts such a problem as a parse error of the validator
    (PROBLEM.replace('(:init (closed))', '(:init (jammed))'), 'undeclared predicate jammed',
     False),
])
def test_malformed_pddl_problem_raises_a_clear_error(text, ours, pyperplan_rejects):
    with pytest.raises(StripsError) as error:
        parse_problem(text, parse_domain(DOMAIN))
    assert ours in str(error.value)
    if pyperplan_rejects:
        with pytest.raises(PddlError, match='pyperplan cannot parse the PDDL: .+'):
            parse(DOMAIN, text)
    else:
        parse(DOMAIN, text)


def test_plan_eval_scores_a_malformed_problem_or_domain_per_pair(tmp_path, capsys):
    (tmp_path / 'door.pddl').write_text(DOMAIN)
    (tmp_path / 'broken_domain.pddl').write_text(DOMAIN[:-1])
    problems = tmp_path / 'problems'
    problems.mkdir()
    (problems / 'ok.pddl').write_text(PROBLEM)
    (problems / 'cut.pddl').write_text(PROBLEM[:-2])
    args = ['--tasks', str(problems), '--out', str(tmp_path / 'out'), '--jobs', '1']
    assert main(['plan-eval', '--domain', str(tmp_path / 'door.pddl'), *args]) == 0
    assert 'success 1' in capsys.readouterr().out
    summary = (tmp_path / 'out' / 'summary.md').read_text()
    assert f'`: problem {problems / "cut.pddl"}: line 1, col ' in summary
    assert main(['plan-eval', '--domain', str(tmp_path / 'broken_domain.pddl'), *args]) == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    assert last.startswith('Total: 2 problem(s) on the 1 domain file(s) their (:domain NAME) '
                           'names = 2 pairs: success 0,') and 'parse_error 2' in last
    summary = (tmp_path / 'out' / 'summary.md').read_text()
    assert f'domain {tmp_path / "broken_domain.pddl"}: line 3, col ' in summary
    assert main(['plan-eval', '--domain', str(tmp_path / 'missing.pddl'), *args]) == 2
    assert 'cannot read it' in capsys.readouterr().err
