"""Tests of the eight red-teamed planning domains: sessions, runs and level snapshots."""

from pathlib import Path

import pytest

from hrrt.planeval import compile_task
from hrrt.redteam import Hypotheses, load_level_snapshots
from hrrt.tasks import generate, load_catalogue

REPO = Path(__file__).resolve().parents[3]
MODELS = REPO / "models" / "hrrt"
DOMAINS = ("lunar_outpost", "mars_science", "household_repair", "household_cleaning",
           "travel", "vehicle_maintenance", "nuclear_defense", "ai_captain")


def _files(root):
    return {p.relative_to(root).as_posix(): p.read_bytes()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("domain", DOMAINS)
def test_sessions_say_who_answered_and_runs_have_five_iterations(domain):
    session = (MODELS / domain / "session.yaml").read_text()
    assert "WHO ANSWERED: the project maintainers, acting as the blue team" in session
    hyps = Hypotheses.load(MODELS / domain / "run")
    assert len(hyps) >= (11 if domain == "mars_science" else 6)
    assert hyps.saturated
    previous = hyps[0]
    for model in hyps[1:]:  # every iteration added at least one edit
        assert len(model.history) > len(previous.history)
        previous = model


@pytest.mark.parametrize("domain", DOMAINS)
def test_every_hypothesis_compiles_for_every_task(domain):
    cat = load_catalogue(MODELS / domain / "catalogue.yaml")
    tasks = generate(cat, 50, 0)
    for model in Hypotheses.load(MODELS / domain / "run"):
        for task in tasks[:5]:
            ct = compile_task(model, cat, task)
            assert "(:goal" in ct.problem


def test_mars_keeps_thirty_level_snapshots():
    snaps = load_level_snapshots(MODELS / "mars_science" / "run")
    levels = [s for s in snaps if s["iteration"] > 0]
    assert len(levels) == 30
    assert [s["level"] for s in levels[:3]] == ["2", "3", "4"]
    hyps = Hypotheses.load(MODELS / "mars_science" / "run")
    for i in range(1, 11):  # after level 4 of iteration i is M^i
        after4 = next(s for s in levels if s["iteration"] == i and s["level"] == "4")
        assert after4["model"].to_dict() == hyps[i].to_dict()


@pytest.mark.slow
@pytest.mark.parametrize("domain", DOMAINS)
def test_committed_runs_are_up_to_date(domain, tmp_path, capsys):
    """Each committed run is what replaying its session writes, byte for byte."""
    from hrrt.cli import main

    argv = ["redteam", "--model", str(MODELS / domain / "M0.yaml"),
            "--iterations", "12" if domain == "mars_science" else "8",
            "--blue", f"replay:{MODELS / domain / 'session.yaml'}", "--out", str(tmp_path)]
    if domain == "mars_science":
        argv.append("--level-snapshots")
    assert main(argv) == 0
    assert _files(tmp_path) == _files(MODELS / domain / "run")
