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
