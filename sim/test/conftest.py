"""Shared set-up for the safety_sim core tests (plain pytest, no ROS)."""
import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

# test the source tree, also when an installed safety_sim is on the path; and make the helper
# module sim_testing importable under --import-mode=importlib
TEST_DIR = Path(__file__).resolve().parent
for path in (TEST_DIR.parent, TEST_DIR):
    if str(path) not in sys.path:
        sys.path.insert(0, str(path))

import pytest  # noqa: E402


@pytest.fixture
def make_sim():
    """Factory for LunarHabitatSim instances that are closed after the test."""
    from safety_sim.simulation import LunarHabitatSim

    sims = []

    def factory(**kwargs):
        sim = LunarHabitatSim(**kwargs)
        sims.append(sim)
        return sim

    yield factory
    for sim in sims:
        sim.close()


@pytest.fixture
def make_household():
    """Factory for HouseholdSim instances that are closed after the test."""
    from safety_sim.household import HouseholdSim

    sims = []

    def factory(**kwargs):
        sim = HouseholdSim(**kwargs)
        sims.append(sim)
        return sim

    yield factory
    for sim in sims:
        sim.close()
