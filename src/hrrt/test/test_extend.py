"""Red-teamed hazards extend the environment knowledge, with their provenance."""
from pathlib import Path

import pytest

from hrrt.extend import extend_knowledge
from hrrt.knowledge import knowledge_from_dict, load_environment
from hrrt.model import load_model
from hrrt.rmaum import label_for

ROOT = Path(__file__).resolve().parents[3]
RUN = ROOT / 'models' / 'hrrt' / 'lunar_habitat' / 'run'


def published_lunar():
    data = load_environment('lunar_habitat').to_dict()
    data['hazards'] = [h for h in data['hazards'] if 'source' not in h]
    return knowledge_from_dict(data)


def test_hazard_found_in_hrrt4_is_added_with_its_provenance():
    extended, added = extend_knowledge(published_lunar(), load_model(RUN / 'M2.yaml'),
                                       RUN / 'M2.yaml')
    assert added == ['false_workspace_clear']
    hazard = extended.hazard('false_workspace_clear')
    assert (hazard.likelihood, hazard.consequence, hazard.mitigation) == (1, 5, 'abort_task')
    assert 'iteration 2' in hazard.source and 'maintainers' in hazard.source
    assert label_for(extended, ['false_workspace_clear', 'object_falls']) == 'abort_task'


def test_shipped_lunar_knowledge_already_holds_the_red_teamed_hazard():
    shipped = load_environment('lunar_habitat')
    _, added = extend_knowledge(shipped, load_model(RUN / 'M2.yaml'), RUN / 'M2.yaml')
    assert added == [] and 'red-teamed' in shipped.hazard('false_workspace_clear').source


def test_m0_adds_nothing_new():
    _, added = extend_knowledge(published_lunar(), load_model(RUN / 'M0.yaml'), RUN / 'M0.yaml')
    assert added == []


def test_new_hazard_without_mitigation_is_refused():
    from dataclasses import replace

    model = load_model(RUN / 'M2.yaml')
    model = replace(model, hazards=tuple(replace(h, mitigation=None)
                                         if h.name == 'false_workspace_clear' else h
                                         for h in model.hazards))
    with pytest.raises(ValueError, match='no mitigation'):
        extend_knowledge(published_lunar(), model, 'M2.yaml')


# --------------------------------------------------------------------------- the approval step

def m2_with_a_likelier_object_fall():
    from dataclasses import replace

    model = load_model(RUN / 'M2.yaml')
    return replace(model, hazards=tuple(replace(h, likelihood=5) if h.name == 'object_falls'
                                        else h for h in model.hazards))


def test_a_known_hazard_the_red_team_changed_is_an_update_to_review():
    from hrrt.extend import UPDATE, apply_changes, changes_from_hypothesis

    shipped = load_environment('lunar_habitat')
    before = shipped.hazard('object_falls').likelihood
    changes = changes_from_hypothesis(shipped, m2_with_a_likelier_object_fall(), 'M2x.yaml')
    assert [(c.kind, c.name) for c in changes] == [(UPDATE, 'object_falls')]
    assert changes[0].differences == (f'likelihood {before} -> 5',)
    updated = apply_changes(shipped, changes, 'A. Reviewer')
    hazard = updated.hazard('object_falls')
    assert hazard.likelihood == 5
    assert 'changed by red-teaming (HRRT4) in M2x.yaml' in hazard.source
    assert hazard.source.endswith('approved for the knowledge by A. Reviewer')
    assert updated.hazard_names == shipped.hazard_names  # updated in place, order kept


def test_nothing_changes_without_an_approver():
    from hrrt.extend import apply_changes, changes_from_hypothesis

    changes = changes_from_hypothesis(published_lunar(), load_model(RUN / 'M2.yaml'), 'M2')
    with pytest.raises(ValueError, match="approver's name"):
        apply_changes(published_lunar(), changes, ' ')


def proposals_file(tmp_path, routes, environment='lunar_habitat'):
    import json

    proposals = []
    for i, fix in enumerate(routes, 1):
        proposals.append({'hazard': {
            'name': f'falsified_optuna_region_{i}', 'label': 'Fast loop violates stays_out',
            'likelihood': 2, 'consequence': 5, 'consequence_states': ['harm_human'],
            'mitigation': 'abort_task', 'source': 'falsified by hrrt falsify (seed 4002)'},
            'route': {'fix': fix, 'why': f'trial {i}: because'}})
    path = tmp_path / 'proposals.json'
    path.write_text(json.dumps({'format': 'hrrt-knowledge-proposals/1',
                                'environment': environment, 'proposals': proposals}))
    return path


def test_only_falsified_findings_routed_to_the_knowledge_are_candidates(tmp_path):
    import json

    from hrrt.extend import changes_from_proposals

    path = proposals_file(tmp_path, ['knowledge', 'detector', 'executor'])
    changes, refused = changes_from_proposals(load_environment('lunar_habitat'),
                                              json.loads(path.read_text()), path)
    assert [c.name for c in changes] == ['falsified_optuna_region_1']
    assert [(r.name, r.route) for r in refused] == [
        ('falsified_optuna_region_2', 'detector'), ('falsified_optuna_region_3', 'executor')]


@pytest.mark.parametrize('mangle, message', [
    (lambda d: d.update(format='other/1'), 'not a proposals file'),
    (lambda d: d.update(environment='household'), "proposals for 'household'"),
    (lambda d: d['proposals'][0]['hazard'].update(likelihood=9), 'likelihood'),
])
def test_a_bad_proposals_file_is_refused(tmp_path, mangle, message):
    import json

    from hrrt.extend import changes_from_proposals

    data = json.loads(proposals_file(tmp_path, ['knowledge']).read_text())
    mangle(data)
    with pytest.raises(ValueError, match=message):
        changes_from_proposals(load_environment('lunar_habitat'), data, 'p.json')


@pytest.fixture
def knowledge_file(tmp_path):
    import yaml

    path = tmp_path / 'published.yaml'
    path.write_text(yaml.safe_dump(published_lunar().to_dict(), sort_keys=False))
    return path


def extend_cli(capsys, monkeypatch, *args, stdin=None):
    import io

    from hrrt.cli import main

    if stdin is not None:
        monkeypatch.setattr('sys.stdin', io.StringIO(stdin))
    code = main(['knowledge-extend', *args])
    return code, capsys.readouterr()


def test_cli_writes_only_what_was_approved_and_names_the_approver(tmp_path, capsys,
                                                                  monkeypatch, knowledge_file):
    out = tmp_path / 'k.yaml'
    code, seen = extend_cli(capsys, monkeypatch, '--env', str(knowledge_file), '--from',
                            str(RUN / 'M2.yaml'), '--out', str(out), '--approve',
                            'names:false_workspace_clear', '--approver', 'A. Reviewer')
    assert code == 0, seen.err
    assert 'proposed: add false_workspace_clear: L1 C5, mitigation abort_task' in seen.out
    assert '1 of 1 change(s) approved' in seen.out
    written = load_environment(out).hazard('false_workspace_clear')
    assert written.source.endswith('approved for the knowledge by A. Reviewer')


def test_cli_asks_a_person_and_writes_nothing_when_declined(tmp_path, capsys, monkeypatch,
                                                           knowledge_file):
    out = tmp_path / 'k.yaml'
    args = ['--env', str(knowledge_file), '--from', str(RUN / 'M2.yaml'), '--out', str(out),
            '--approve', 'interactive']
    code, seen = extend_cli(capsys, monkeypatch, *args, stdin='maybe\nn\n')
    assert code == 0 and not out.exists()
    assert 'Please answer y or n.' in seen.err and 'none approved' in seen.out
    code, seen = extend_cli(capsys, monkeypatch, *args, stdin='y\n')
    assert code == 0 and 'approved for the knowledge by person' in \
        load_environment(out).hazard('false_workspace_clear').source


def test_cli_lists_falsified_findings_the_knowledge_cannot_fix(tmp_path, capsys, monkeypatch):
    out = tmp_path / 'k.yaml'
    code, seen = extend_cli(capsys, monkeypatch, '--env', 'lunar_habitat', '--from',
                            str(proposals_file(tmp_path, ['detector'])), '--out', str(out),
                            '--approve', 'all')
    assert code == 0 and not out.exists()
    assert ('not for the knowledge: falsified_optuna_region_1, routed to the detector: '
            'trial 1: because') in seen.out


@pytest.mark.parametrize('approve, message', [
    (None, 'stdin is not a terminal: say how the changes are approved'),
    ('names:no_such_hazard', 'no proposed change for no_such_hazard'),
    ('sometimes', "expected interactive, all, names:N1,N2 or none"),
])
def test_cli_approval_errors_are_one_line(tmp_path, capsys, monkeypatch, knowledge_file,
                                          approve, message):
    args = ['--env', str(knowledge_file), '--from', str(RUN / 'M2.yaml'), '--out',
            str(tmp_path / 'k.yaml')] + (['--approve', approve] if approve else [])
    code, seen = extend_cli(capsys, monkeypatch, *args, stdin='')
    err = seen.err.strip().splitlines()
    assert code == 2 and len(err) == 1 and message in err[0]
    assert not (tmp_path / 'k.yaml').exists()


def test_a_proposal_without_a_route_is_not_taken_for_a_knowledge_fix(tmp_path):
    import json

    from hrrt.extend import changes_from_proposals

    data = json.loads(proposals_file(tmp_path, ['knowledge']).read_text())
    del data['proposals'][0]['route']
    changes, refused = changes_from_proposals(load_environment('lunar_habitat'), data, 'p')
    assert changes == [] and refused[0].describe() == \
        'not routed: the proposal carries no route'
