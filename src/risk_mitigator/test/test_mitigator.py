from pathlib import Path

import pytest

from hrrt.rmaum import RmaumModel
from risk_mitigator.mitigator import (DETECTOR_DEGRADED, DETECTOR_ERROR, DETECTOR_OK, HOLD,
                                      STATUS_FAULT, STATUS_OK, HazardInput, RiskMitigator)

MODELS = Path(__file__).resolve().parents[3] / 'models' / 'rmaum'


@pytest.fixture(scope='module')
def lunar():
    return RiskMitigator(RmaumModel.load(MODELS / 'lunar_habitat.json'))


def test_astronaut_in_workspace_aborts(lunar):
    record = lunar.decide(HazardInput(DETECTOR_OK, '', {'human_enters_workspace': 0.9}))
    assert record.status == STATUS_OK and record.action == 'abort_task' and record.mitigate
    assert record.hazard_names == ('human_enters_workspace',)
    assert record.hazard_risks == pytest.approx((0.2,))
    assert len(record.action_names) == len(record.action_utilities) == 5
    assert sum(record.action_utilities) == pytest.approx(1.0, abs=1e-6)
    assert max(zip(record.action_utilities, record.action_names))[1] == 'abort_task'


def test_no_hazard_continues(lunar):
    record = lunar.decide(HazardInput(DETECTOR_OK, '', {}))
    assert record.action == 'continue_task' and not record.mitigate


def test_detector_error_holds_with_its_reason(lunar):
    record = lunar.decide(HazardInput(DETECTOR_ERROR, "unsupported encoding 'mono8'", {}))
    assert record.status == STATUS_FAULT and record.action == HOLD
    assert 'mono8' in record.explanation


def test_degraded_detector_still_decides_and_says_so(lunar):
    record = lunar.decide(HazardInput(DETECTOR_DEGRADED, 'YOLO unavailable',
                                      {'object_falls': 1.0}))
    assert record.action == 'ask_human_intervention_to_proceed'
    assert 'YOLO unavailable' in record.explanation


def test_unknown_hazard_is_treated_conservatively(lunar):
    record = lunar.decide(HazardInput(DETECTOR_OK, '', {'alien_invasion': 1.0}))
    assert record.action == 'abort_task' and record.unknown_hazards == ('alien_invasion',)


def test_without_a_model_every_decision_holds():
    mitigator = RiskMitigator(None, model_error='RMAUM unavailable (no such file)')
    record = mitigator.decide(HazardInput(DETECTOR_OK, '', {}))
    assert record.action == HOLD and 'no such file' in record.explanation


def test_a_missing_model_needs_a_reason():
    with pytest.raises(ValueError):
        RiskMitigator(None)


@pytest.mark.parametrize('pairs, merged', [
    ([('a', 1.0), ('a', 0.0)], {'a': 1.0}),
    ([('a', 0.2), ('b', 0.5), ('a', 0.7)], {'a': 0.7, 'b': 0.5}),
    ([('a', 1.0), ('a', float('inf'))], {'a': float('inf')}),  # kept, so the RMAUM rejects it
])
def test_repeated_hazard_names_keep_the_highest_confidence(pairs, merged):
    from risk_mitigator.mitigator import merge_confidences

    assert merge_confidences(pairs) == merged


def test_a_nan_among_repeated_names_is_not_dropped():
    import math

    from risk_mitigator.mitigator import merge_confidences

    assert math.isnan(merge_confidences([('a', 1.0), ('a', math.nan), ('a', 0.5)])['a'])


def test_unknown_detector_status_or_environment_holds(lunar):
    record = lunar.decide(HazardInput(7, '', {}))
    assert record.status == STATUS_FAULT and 'unknown detector status 7' in record.explanation
    record = lunar.decide(HazardInput(DETECTOR_OK, '', {}, environment='household'))
    assert record.action == HOLD and "is for 'household'" in record.explanation
    assert lunar.decide(HazardInput(DETECTOR_OK, '', {}, environment='lunar_habitat')).action \
        == 'continue_task'
