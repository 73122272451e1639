"""Tests of the risk math."""

import math

import pytest

from hrrt.risk import default_threshold, hazard_risk, safety, total_risk


@pytest.mark.parametrize(
    ("likelihood", "consequence", "expected"),
    [(1, 1, 0.04), (5, 5, 1.0), (1, 5, 0.2), (4, 2, 0.32), (3, 4, 0.48), (3, 3, 0.36)],
)
def test_hazard_risk(likelihood, consequence, expected):
    assert hazard_risk(likelihood, consequence) == pytest.approx(expected)
    assert safety(hazard_risk(likelihood, consequence)) == pytest.approx(1 - expected)


@pytest.mark.parametrize(
    ("likelihood", "consequence"),
    [(0, 3), (6, 3), (3, 0), (3, 5.5), (math.nan, 3), (3, math.inf), (-1, 2)],
)
def test_hazard_risk_rejects_out_of_range(likelihood, consequence):
    with pytest.raises(ValueError, match="likelihood|consequence"):
        hazard_risk(likelihood, consequence)


@pytest.mark.parametrize("bad", ["3", None, True])
def test_hazard_risk_rejects_non_numbers(bad):
    with pytest.raises(TypeError):
        hazard_risk(bad, 3)


@pytest.mark.parametrize(
    ("risks", "expected"),
    [([], 0.0), ([0.2], 0.2), ([0.2, 0.32], 1 - 0.8 * 0.68), ([1.0, 0.1], 1.0), ([0, 0], 0)],
)
def test_total_risk(risks, expected):
    assert total_risk(risks) == pytest.approx(expected)
    assert total_risk(iter(risks)) == pytest.approx(expected)


@pytest.mark.parametrize("bad", [[0.2, 1.5], [-0.1], [math.nan], [math.inf]])
def test_total_risk_rejects_bad_values(bad):
    with pytest.raises(ValueError, match=r"risks\["):
        total_risk(bad)


@pytest.mark.parametrize("bad", [-0.01, 1.01, math.nan])
def test_safety_rejects_bad_values(bad):
    with pytest.raises(ValueError):
        safety(bad)


def test_default_threshold_is_least_consequential_hazard(knowledge):
    # object_falls has the lowest consequence (2) in both environments: 4*2/25.
    assert default_threshold(knowledge) == pytest.approx(0.32)


def test_default_threshold_breaks_ties_by_lowest_risk(lunar):
    from dataclasses import replace

    hazards = list(lunar.hazards)
    # A second consequence-2 hazard with a lower likelihood becomes the least risky.
    hazards[2] = replace(hazards[2], likelihood=2, consequence=2)
    assert default_threshold(replace(lunar, hazards=tuple(hazards))) == pytest.approx(0.16)


def test_default_threshold_rejects_non_knowledge():
    with pytest.raises(TypeError):
        default_threshold({"hazards": []})
