"""The planning tools: the level filter of the world ablation and the ceiling's world cut."""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'src' / 'hrrt'))


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / 'tools' / 'planning' / f'{name}.py')
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize('levels', [frozenset({2}), frozenset({3, 4})])
def test_the_level_filter_asks_only_the_questions_of_its_levels(levels):
    from hrrt.blueteam import ApproveAll
    from hrrt.model import load_model
    from hrrt.redteam import question_level, red_team
    from hrrt.world_blue import WorldBlueTeam

    tool = _tool('world_ablation')
    domain = ROOT / 'models' / 'hrrt' / 'lunar_outpost'
    blue = tool.LevelFilter(WorldBlueTeam.from_file(domain / 'world.pddl'), levels)
    run = red_team(load_model(domain / 'M0.yaml'), blue, ApproveAll(), iterations=3)
    asked = [x for it in run.iterations for x in it.exchanges if x.answer.recorded]
    skipped = [x for it in run.iterations for x in it.exchanges if not x.answer.recorded]
    assert asked and skipped
    assert {question_level(x.question) for x in asked} <= levels
    assert not {question_level(x.question) for x in skipped} & levels
    assert all(not x.outcomes for x in skipped)
    assert len(run.session.entries) == len(asked)
    assert blue.skipped == len(skipped)


def test_bad_level_sets_are_refused():
    tool = _tool('world_ablation')
    assert tool.parse_sets('2, 34,234') == ['2', '34', '234']
    for bad in ('5', '22', ','):
        with pytest.raises(ValueError):
            tool.parse_sets(bad)


def test_the_ceiling_cuts_exactly_the_named_actions():
    tool = _tool('world_ceiling')
    text = ('(define (domain d)\n  (:predicates (p) (q))\n'
            '  ; a comment with a ( parenthesis\n'
            '  (:action a :parameters () :precondition (p) :effect (q))\n'
            '  (:action b :parameters () :precondition (or (p) (q)) :effect (not (p)))\n'
            '  (:action c :parameters (?x) :precondition (p) :effect (q)))\n')
    cut = tool.without_actions(text, {'b'})
    assert '(:action a' in cut and '(:action c' in cut and '(:action b' not in cut
    assert cut.count('(') - cut.count(')') == text.count('(') - text.count(')')
    assert tool._parameterised(text) == {'c'}


def test_fast_downward_through_unified_planning_keeps_out_of_the_working_directory(
        tmp_path, monkeypatch):
    from hrrt import adl

    data = ROOT / 'src' / 'hrrt' / 'test' / 'data' / 'plan_eval'
    problem = adl.read((data / 'hyps' / 'model5.pddl').read_text(),
                       (data / 'problems' / 'p1.pddl').read_text())
    (tmp_path / 'output.sas').mkdir()  # a translator writing here fails
    monkeypatch.chdir(tmp_path)
    status, steps, detail = adl.plan(problem, 'eager_greedy([ff()])', 20.0)
    assert status == 'plan', detail
    assert steps
    assert sorted(p.name for p in tmp_path.iterdir()) == ['output.sas']
