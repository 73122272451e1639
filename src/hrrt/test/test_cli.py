"""Tests of the hrrt command line."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from hrrt.cli import build_parser, main
from hrrt.rmaum import RmaumModel

SRC = str(Path(__file__).resolve().parents[1])


def _run(*args):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (SRC, env.get("PYTHONPATH")) if p)
    return subprocess.run([sys.executable, "-m", "hrrt.cli", *args], capture_output=True,
                          text=True, env=env, check=False)


@pytest.mark.parametrize("args", [["--help"], ["train-rmaum", "--help"]])
def test_help(args):
    result = _run(*args)
    assert result.returncode == 0, result.stderr
    assert "train-rmaum" in result.stdout
    if "train-rmaum" in args:
        assert "--env" in result.stdout and "lunar_habitat" in result.stdout
        assert "--out" in result.stdout and "--seed" in result.stdout


def test_end_to_end_training(tmp_path):
    out = tmp_path / "models"
    result = _run("train-rmaum", "--env", "lunar_habitat", "--out", str(out), "--seed", "0",
                  "--perturbations", "3")
    assert result.returncode == 0, result.stderr
    assert "held-out accuracy" in result.stdout
    assert "lunar_habitat" in result.stderr  # progress lines
    model = RmaumModel.load(out / "lunar_habitat.json")
    assert model.environment == "lunar_habitat"
    assert (out / "lunar_habitat_confusion.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    card = (out / "lunar_habitat.md").read_text()
    assert "lunar_habitat_confusion.png" in card
    assert "--perturbations 3" in card


def test_main_all_environments(tmp_path, capsys):
    assert main(["train-rmaum", "--env", "all", "--out", str(tmp_path),
                 "--perturbations", "1"]) == 0
    printed = capsys.readouterr().out
    for env in ("lunar_habitat", "household"):
        assert env in printed
        assert json.loads((tmp_path / f"{env}.json").read_text())["environment"] == env


@pytest.mark.parametrize(
    "args",
    [
        ["train-rmaum", "--env", "mars", "--out", "x"],
        ["train-rmaum", "--env", "household"],
        ["train-rmaum", "--env", "household", "--out", "x", "--seed", "-3"],
        ["no-such-verb"],
        [],
    ],
)
def test_usage_errors_exit_2(args):
    result = _run(*args)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert "error" in result.stderr


def test_out_is_a_file(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    result = _run("train-rmaum", "--env", "household", "--out", str(blocker))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert "not a directory" in result.stderr


def test_parser_lists_verbs():
    assert "train-rmaum" in build_parser().format_help()
