"""The colour-blob detector on real renders of the lunar habitat, across lighting 0.2x-2.0x."""
from pathlib import Path

import pytest

from hazard_detector.detector import HazardDetector, load_detector_config
from safety_sim.simulation import LunarHabitatSim

CONFIG = Path(__file__).resolve().parents[1] / 'src/hazard_detector/config/colours_lunar_habitat.yaml'


def frames(scenario, lighting, t, n=3):
    sim = LunarHabitatSim(seed=0, scenario=scenario, lighting_scale=lighting)
    try:
        sim.step_for(t)
        out = []
        for _ in range(n):
            sim.step_for(0.1)
            out.append(sim.render_camera())
        return out
    finally:
        sim.close()


def hazards_after(images):
    detector = HazardDetector(load_detector_config(CONFIG))
    found = []
    for image in images:
        found = [h.name for h in detector.assess(image).hazards]
    return found


@pytest.mark.parametrize('lighting', [0.2, 0.5, 1.0, 1.5, 2.0])
def test_astronaut_in_the_workspace_is_found(lighting):
    assert hazards_after(frames('abort_on_astronaut', lighting, 9.5)) == ['human_enters_workspace']


@pytest.mark.parametrize('lighting', [0.2, 1.0, 2.0])
def test_nobody_in_the_workspace_raises_nothing(lighting):
    assert hazards_after(frames('safe_stowage', lighting, 9.5)) == []
    assert hazards_after(frames('abort_on_astronaut', lighting, 2.0)) == []
