"""Tests of the red-teaming verbs of the hrrt command line (levels, redteam, export-pddl)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from hrrt.cli import build_parser

SRC = str(Path(__file__).resolve().parents[1])
REPO = Path(__file__).resolve().parents[3]
LUNAR = REPO / "models" / "hrrt" / "lunar_habitat"
M0 = str(LUNAR / "M0.yaml")
SESSION = str(LUNAR / "session.yaml")


def _run(*args, stdin=None, env_extra=None):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (SRC, env.get("PYTHONPATH")) if p)
    for key in ("HRRT_LLM_URL", "HRRT_LLM_MODEL", "HRRT_LLM_API_KEY"):
        env.pop(key, None)
    env.update(env_extra or {})
    return subprocess.run([sys.executable, "-m", "hrrt.cli", *args], capture_output=True,
                          text=True, env=env, input=stdin, check=False)


@pytest.mark.parametrize("verb,options", [
    ("redteam", ["--model", "--iterations", "--blue", "--out", "--approve", "--record"]),
    ("levels", ["--model", "--bound"]),
    ("export-pddl", ["--model", "--out", "--check"]),
])
def test_help(verb, options):
    result = _run(verb, "--help")
    assert result.returncode == 0, result.stderr
    for option in options:
        assert option in result.stdout
    if verb == "redteam":
        assert "replay:FILE" in result.stdout and "HRRT_LLM_URL" in result.stdout
        assert "saturation" in result.stdout


def test_verbs_listed():
    text = build_parser().format_help()
    for verb in ("redteam", "levels", "export-pddl", "train-rmaum"):
        assert verb in text


def test_levels_prints_both_levels():
    result = _run("levels", "--model", M0)
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "# HRRT2: possibilities of lunar_habitat_stowage" in out
    assert "| possibilities (s, a, s') | 42 |" in out
    assert "# HRRT3: assumptions of lunar_habitat_stowage" in out
    assert "# Findings (7)" in out


def test_redteam_replay_end_to_end(tmp_path):
    out = tmp_path / "run"
    record = tmp_path / "copy.yaml"
    result = _run("redteam", "--model", M0, "--iterations", "5", "--blue", f"replay:{SESSION}",
                  "--out", str(out), "--record", str(record))
    assert result.returncode == 0, result.stderr
    assert "3 hypotheses (M0, M1, M2)" in result.stdout and "saturation" in result.stdout
    assert "[hrrt] iteration 1/5: HRRT2: 22 states, 42 possibilities" in result.stderr
    assert "iteration 3/5: no new edit: saturation" in result.stderr
    assert record.read_text() == (out / "session.yaml").read_text()
    again = _run("redteam", "--model", M0, "--blue", f"replay:{SESSION}", "--out", str(out))
    assert again.returncode == 2 and "pass --force" in again.stderr
    forced = _run("redteam", "--model", M0, "--blue", f"replay:{SESSION}", "--out", str(out),
                  "--force")
    assert forced.returncode == 0, forced.stderr


def test_redteam_person_from_stdin(tmp_path):
    # first question: one knowledge edit, approved; then empty answers until saturation
    stdin = ("Record it.\n{kind: add_knowledge, text: The arm can move near people., "
             "source: ann}\n\ny\n" + "\n\n" * 40)
    out = tmp_path / "run"
    result = _run("redteam", "--model", M0, "--iterations", "3", "--blue", "person",
                  "--member", "ann", "--out", str(out), stdin=stdin)
    assert result.returncode == 0, result.stderr
    assert "== Question 1 (iteration 1) [enters_unsafe:arm_moving_near_astronaut]" in result.stderr
    assert "Apply this edit? [y/n]" in result.stderr
    assert "2 hypotheses (M0, M1)" in result.stdout
    assert "approved_by: ann" in (out / "M1.yaml").read_text()
    replay = _run("redteam", "--model", M0, "--iterations", "3", "--blue",
                  f"replay:{out / 'session.yaml'}", "--out", str(tmp_path / "replay"))
    assert replay.returncode == 0, replay.stderr
    assert (tmp_path / "replay" / "M1.yaml").read_bytes() == (out / "M1.yaml").read_bytes()


def test_export_pddl_check(tmp_path):
    result = _run("export-pddl", "--model", M0, "--out", str(tmp_path), "--check")
    assert result.returncode == 0, result.stderr
    assert "matches the model" in result.stdout
    assert ("plan from nominal: 10 steps: approach_sample finish_motion grasp_sample"
            in result.stdout)
    assert (tmp_path / "M0.domain.pddl").is_file()


def _one_error_line(result):
    assert result.returncode == 2, (result.stdout, result.stderr)
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, lines
    return lines[0]


def test_bad_inputs_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: hrrt-model/1\nname: x\nactions: [\n")
    line = _one_error_line(_run("levels", "--model", str(bad)))
    assert "bad.yaml: malformed YAML at line" in line
    undefined = tmp_path / "undefined.yaml"
    undefined.write_text("format: hrrt-model/1\nname: x\nfacts: [a]\ninitial: [{name: s}]\n"
                         "actions: [{name: go, pre: {b: true}, add: [a]}]\n")
    line = _one_error_line(_run("redteam", "--model", str(undefined), "--blue", "person",
                                "--out", str(tmp_path / "o")))
    assert "undefined.yaml: actions[0] (go).pre.b: undefined state 'b'" in line
    line = _one_error_line(_run("redteam", "--model", M0, "--blue", "oracle",
                                "--out", str(tmp_path / "o")))
    assert "--blue 'oracle'" in line
    line = _one_error_line(_run("redteam", "--model", M0, "--blue", "replay:/no/such.yaml",
                                "--out", str(tmp_path / "o")))
    assert "no such session file" in line
    line = _one_error_line(_run("redteam", "--model", M0, "--blue", "llm",
                                "--out", str(tmp_path / "o")))
    assert "HRRT_LLM_URL" in line
    line = _one_error_line(_run("redteam", "--model", M0, "--blue", "person", "--approve",
                                "recorded", "--out", str(tmp_path / "o")))
    assert "--approve recorded needs --blue replay:FILE" in line
    line = _one_error_line(_run("redteam", "--model", M0, "--blue", f"replay:{SESSION}",
                                "--approve", "kinds:paint", "--out", str(tmp_path / "o")))
    assert "unknown or no edit kind(s) paint" in line
    blocker = tmp_path / "file"
    blocker.write_text("x")
    line = _one_error_line(_run("redteam", "--model", M0, "--blue", "person",
                                "--out", str(blocker)))
    assert "not a directory" in line
    ended = _run("redteam", "--model", M0, "--blue", "person", "--out", str(tmp_path / "p"),
                 stdin="")
    assert ended.returncode == 2 and "Traceback" not in ended.stderr
    assert ended.stderr.splitlines()[-1] == ("hrrt redteam: error: person blue team: input "
                                             "ended before the answer")
    usage = _run("redteam", "--model", M0, "--iterations", "0", "--blue", "person", "--out", "x")
    assert usage.returncode == 2 and "Traceback" not in usage.stderr
