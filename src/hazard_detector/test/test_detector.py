from pathlib import Path

import numpy as np
import pytest

from hazard_detector.colour_blob import ColourSpec, find_blobs
from hazard_detector.detector import HazardDetector, load_detector_config
from hazard_detector.image_input import ImageError, to_rgb
from hazard_detector.temporal_filter import HysteresisFilter

CONFIG = Path(__file__).resolve().parents[1] / 'config' / 'colours_lunar_habitat.yaml'
ORANGE = (190, 86, 10)  # the suit at nominal exposure; 2x light clips it toward yellow


def scene(person_at=None, scale=1.0, tint=(1.0, 1.0, 1.0), size=(240, 320)):
    """A grey room with a bench, and optionally an orange-suited person (normalised x, y)."""
    h, w = size
    img = np.full((h, w, 3), 90, np.float32)
    img[int(0.45 * h):int(0.6 * h), :] = (120, 112, 96)  # bench
    if person_at is not None:
        cx, cy = int(person_at[0] * w), int(person_at[1] * h)
        img[cy - 40:cy, cx - 10:cx + 10] = ORANGE
        img[cy - 52:cy - 40, cx - 6:cx + 6] = (200, 200, 200)  # helmet
    img = img * scale * np.array(tint, np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)


@pytest.fixture
def detector():
    return HazardDetector(load_detector_config(CONFIG), window=3, k_on=2, k_off=0)


def test_shipped_configuration_loads():
    config = load_detector_config(CONFIG)
    assert config.environment == 'lunar_habitat'
    assert any(r.hazard == 'human_enters_workspace' for r in config.rules)


@pytest.mark.parametrize('scale', [0.2, 0.5, 1.0, 2.0])
@pytest.mark.parametrize('tint', [(1.0, 1.0, 1.0), (1.0, 0.9, 0.75), (0.8, 0.9, 1.1)])
def test_orange_suit_is_found_across_lighting(scale, tint):
    config = load_detector_config(CONFIG)
    blobs = find_blobs(scene((0.5, 0.8), scale, tint), config.colours)
    assert [b.colour for b in blobs] == ['astronaut_suit']


@pytest.mark.parametrize('scale', [0.2, 1.0, 2.0])
def test_empty_scene_has_no_blobs(scale):
    config = load_detector_config(CONFIG)
    assert find_blobs(scene(None, scale), config.colours) == []


def test_person_needs_two_frames_and_clears_after_three_empty(detector):
    person, empty = scene((0.5, 0.8)), scene()
    assert detector.assess(person).hazards == []
    found = detector.assess(person).hazards
    assert [h.name for h in found] == ['human_enters_workspace']
    h = found[0]
    assert (h.likelihood, h.consequence) == (1, 5) and h.risk == pytest.approx(0.2)
    assert h.region[2] > 0 and h.consequence_states == ('harm_human',)
    assert detector.assess(empty).hazards != []  # one missed frame does not clear it
    detector.assess(empty)
    assert detector.assess(empty).hazards == []


def test_rule_names_must_be_in_the_hazard_table(tmp_path):
    bad = tmp_path / 'bad.yaml'
    bad.write_text(CONFIG.read_text().replace('human_enters_workspace', 'alien_invasion'))
    with pytest.raises(ValueError, match='alien_invasion'):
        HazardDetector(load_detector_config(bad))


def test_config_errors_name_the_file(tmp_path):
    bad = tmp_path / 'bad.yaml'
    bad.write_text('environment: lunar_habitat\ncolours: {}\n')
    with pytest.raises(ValueError, match='bad.yaml.*rules'):
        load_detector_config(bad)


@pytest.mark.parametrize('encoding, width, height, step, size, fragment', [
    ('mono8', 4, 2, 4, 8, 'unsupported encoding'),
    ('rgb8', 0, 0, 0, 0, 'empty image'),
    ('rgb8', 4, 2, 12, 20, 'expected step*height = 24'),
    ('rgb8', 4, 2, 6, 12, 'smaller than width*3'),
])
def test_bad_images_are_rejected_with_a_reason(encoding, width, height, step, size, fragment):
    with pytest.raises(ImageError) as excinfo:
        to_rgb(encoding, width, height, step, bytes(size))
    assert fragment in str(excinfo.value)


def test_bgr_is_converted_and_row_padding_dropped():
    data = bytes([1, 2, 3, 9, 9]) * 2  # width 1, step 5 (2 bytes padding), height 2
    rgb = to_rgb('bgr8', 1, 2, 5, data)
    assert rgb.shape == (2, 1, 3) and tuple(rgb[0, 0]) == (3, 2, 1)


def test_filter_validates_its_window():
    with pytest.raises(ValueError):
        HysteresisFilter(window=2, k_on=3)


def test_colour_spec_validation():
    with pytest.raises(ValueError, match='hsv_low'):
        ColourSpec('x', (0, 0, 300), (10, 10, 10))
