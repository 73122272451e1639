"""Tests of the failure-case catalogues and the seeded task generator."""

from pathlib import Path

import pytest

from hrrt.tasks import (
    GENERATOR_VERSION,
    MAX_CASES,
    CatalogueError,
    generate,
    load_catalogue,
    tasks_to_yaml,
)

REPO = Path(__file__).resolve().parents[3]
DOMAINS = ("lunar_outpost", "mars_science", "household_repair", "household_cleaning",
           "travel", "vehicle_maintenance", "nuclear_defense", "ai_captain")
CATALOGUES = {d: REPO / "models" / "hrrt" / d / "catalogue.yaml" for d in DOMAINS}


@pytest.fixture(scope="module", params=DOMAINS)
def catalogue(request):
    return load_catalogue(CATALOGUES[request.param])


def test_eight_catalogues_with_cited_sources(catalogue):
    assert catalogue.domain in DOMAINS
    assert len(catalogue.cases) >= 6
    for case in catalogue.cases:
        assert case.source["organisation"] and case.source["document"]
        assert case.source.get("url")
        assert case.description and case.initial
    text = CATALOGUES[catalogue.domain].read_text()
    assert "BEFORE any red-teaming iteration" in text


def test_same_seed_same_tasks(catalogue):
    a = generate(catalogue, 50, seed=0)
    b = generate(load_catalogue(CATALOGUES[catalogue.domain]), 50, seed=0)
    assert a == b
    assert tasks_to_yaml(catalogue, a) == tasks_to_yaml(catalogue, b)
    c = generate(catalogue, 50, seed=1)
    assert [t.cases for t in a] != [t.cases for t in c]
    assert all(t.version == GENERATOR_VERSION and t.seed == 0 for t in a)
    assert len({t.id for t in a}) == 50


def test_tasks_are_well_formed(catalogue):
    tasks = generate(catalogue, 50, seed=0)
    assert sum(1 for t in tasks if t.cases) >= 25  # most tasks include failure cases
    for t in tasks:
        init = dict(t.initial)
        goal = dict(t.goal)
        assert set(init) == set(catalogue.variables)
        assert not catalogue.unsafe_in(init), t.id
        assert len(t.cases) <= MAX_CASES and len(set(t.cases)) == len(t.cases)
        task_goal = catalogue.goal(t.goal_name)
        for var, value in task_goal.goal + catalogue.safety_goal:
            assert goal[var] == value
        for name in t.cases:
            case = catalogue.case(name)
            assert not case.goals or t.goal_name in case.goals
            assert not set(case.excludes) & set(t.cases)
            for var, value in case.initial:
                assert init[var] == value
            for var, value in case.goal:
                assert goal[var] == value


def test_first_tasks_are_pinned():
    """A change of the draw must bump GENERATOR_VERSION; this pins version 1's stream."""
    cat = load_catalogue(CATALOGUES["lunar_outpost"])
    head = [(t.goal_name, t.cases) for t in generate(cat, 3, seed=0)]
    assert GENERATOR_VERSION == 1
    assert head == PINNED


def test_bad_catalogue(tmp_path):
    bad = tmp_path / "c.yaml"
    bad.write_text("format: hrrt-catalogue/1\ndomain: x\nfacts: [a]\ngoals:\n"
                   "  - {name: g, goal: {a: true}}\nfailure_cases:\n"
                   "  - {name: f, initial: {b: true}, source: {organisation: o, document: d}}\n")
    with pytest.raises(CatalogueError, match="not in the vocabulary"):
        load_catalogue(bad)
    bad.write_text("format: hrrt-catalogue/1\ndomain: x\nfacts: [a]\ngoals:\n"
                   "  - {name: g, goal: {a: true}}\nfailure_cases:\n"
                   "  - {name: f, initial: {a: true}}\n")
    with pytest.raises(CatalogueError, match="cited source"):
        load_catalogue(bad)
    with pytest.raises(ValueError):
        generate(load_catalogue(CATALOGUES["travel"]), 0)


PINNED = [("stow_sample", ("astronaut_in_workspace", "sample_dropped")),
          ("stow_sample", ("spe_warning", "co2_high")),
          ("crew_return", ("airlock_seal_leak",))]
