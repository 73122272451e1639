"""The decision's hot path must compute exactly what the documented encoder computes."""
import random
from pathlib import Path

import numpy as np
import pytest

from hrrt.rmaum import RmaumModel, encode_state

MODELS = Path(__file__).resolve().parents[3] / 'models' / 'rmaum'


@pytest.mark.parametrize('env', ['lunar_habitat', 'household'])
def test_fast_features_and_utilities_match_the_reference_path(env):
    model = RmaumModel.load(MODELS / f'{env}.json')
    rng = random.Random(1)
    names = model.knowledge.hazard_names
    for _ in range(300):
        state = {n: rng.choice([1.0, rng.uniform(0.01, 1.0)]) for n in names
                 if rng.random() < 0.5}
        x = encode_state(model.knowledge, state)
        np.testing.assert_allclose(model._fast_features(state), x, rtol=0, atol=1e-12)
        reference = model.predict_proba(x)
        fast = [model.utilities(state)[c] for c in model.classes]
        np.testing.assert_allclose(fast, reference, rtol=0, atol=1e-12)
