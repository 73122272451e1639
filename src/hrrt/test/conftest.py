"""Shared fixtures of the hrrt tests; make ``hrrt`` importable from the source tree."""

import importlib.util
import sys
from pathlib import Path

import pytest

if importlib.util.find_spec("hrrt") is None:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hrrt.knowledge import load_environment  # noqa: E402
from hrrt.rmaum import train  # noqa: E402

ENVIRONMENTS = ("lunar_habitat", "household")


@pytest.fixture(scope="session", params=ENVIRONMENTS)
def env_name(request):
    """Yield each shipped environment name."""
    return request.param


@pytest.fixture(scope="session")
def knowledge(env_name):
    """Return the shipped knowledge of the environment."""
    return load_environment(env_name)


@pytest.fixture(scope="session")
def lunar():
    """Return the lunar habitat knowledge."""
    return load_environment("lunar_habitat")


@pytest.fixture(scope="session")
def household():
    """Return the household knowledge."""
    return load_environment("household")


@pytest.fixture(scope="session")
def _trained():
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = train(load_environment(name), seed=0)
        return cache[name]

    return get


@pytest.fixture(scope="session")
def trained(env_name, _trained):
    """Return (model, metrics) of the full seed-0 training of the environment."""
    return _trained(env_name)


@pytest.fixture(scope="session")
def lunar_model(_trained):
    """Return the full seed-0 lunar habitat model."""
    return _trained("lunar_habitat")[0]


@pytest.fixture(scope="session")
def household_model(_trained):
    """Return the full seed-0 household model."""
    return _trained("household")[0]
