"""Fusion of blobs and YOLO boxes, class rules, YOLO post-processing, and image health."""
from pathlib import Path

import numpy as np
import pytest

from hazard_detector.colour_blob import Blob
from hazard_detector.detector import (STATUS_DEGRADED, STATUS_ERROR, STATUS_OK, HazardDetector,
                                      image_health, load_detector_config)
from hazard_detector.fusion import SOURCE_BLOB, SOURCE_FUSED, SOURCE_YOLO, fuse, noisy_or
from hazard_detector.rules import HazardRule, apply_rules
from hazard_detector.yolo import Letterbox, YoloBox, decode, letterbox

CONFIG = Path(__file__).resolve().parents[1] / 'config' / 'colours_lunar_habitat.yaml'
PAIRS = {'astronaut_suit': 'person'}
NAMES = ('person', 'sample', 'container', 'tool', 'table_object')


def blob(x, y, w, h, conf=0.8, colour='astronaut_suit'):
    return Blob(colour, x, y, w, h, float(w * h), (x + w / 2, y + h / 2), conf)


def box(x0, y0, x1, y1, conf=0.9, name='person'):
    return YoloBox(NAMES.index(name) if name in NAMES else 0, name, conf, x0, y0, x1, y1)


def scene(person=True, scale=1.0, size=(240, 320), colour=(190, 86, 10), rows=(150, 200)):
    """Grey room; optionally a suit of `colour` standing in the workspace (lower half)."""
    h, w = size
    img = np.full((h, w, 3), 90, np.float32)
    if person:
        img[rows[0]:rows[1], 150:170] = colour
    return np.clip(img * scale, 0, 255).astype(np.uint8)


class FakeYolo:
    """Stands in for yolo.YoloDetector: returns the boxes it was given."""

    names = NAMES

    def __init__(self, boxes=(), error=None):
        self.boxes, self.error, self.calls = list(boxes), error, 0

    def detect(self, rgb):
        self.calls += 1
        if self.error:
            raise self.error
        return list(self.boxes)


# ------------------------------------------------------------------ fusion
def test_blob_inside_a_person_box_fuses_with_higher_confidence():
    obs = fuse([blob(150, 150, 20, 50, 0.6)], [box(140, 120, 180, 205, 0.7)], PAIRS)
    assert len(obs) == 1
    o = obs[0]
    assert o.source == SOURCE_FUSED and o.colour == 'astronaut_suit' and o.yolo_class == 'person'
    assert o.confidence == pytest.approx(noisy_or(0.6, 0.7)) == pytest.approx(0.88)
    assert o.confidence > max(0.6, 0.7)
    assert o.region == (140, 120, 40, 85)  # the union of the box and the blob


def test_either_alone_keeps_its_own_confidence():
    obs = fuse([blob(10, 10, 10, 10, 0.5)], [box(200, 100, 240, 200, 0.7)], PAIRS)
    by_source = {o.source: o for o in obs}
    assert set(by_source) == {SOURCE_YOLO, SOURCE_BLOB}
    assert by_source[SOURCE_YOLO].confidence == pytest.approx(0.7)
    assert by_source[SOURCE_BLOB].confidence == pytest.approx(0.5)


def test_a_box_gathers_the_pieces_of_a_split_suit_and_other_classes_do_not_fuse():
    pieces = [blob(150, 130, 20, 20, 0.4), blob(150, 170, 20, 25, 0.7)]
    obs = fuse(pieces, [box(140, 120, 180, 205, 0.6), box(150, 130, 170, 195, 0.95, 'container')],
               PAIRS)
    fused = [o for o in obs if o.source == SOURCE_FUSED]
    assert len(fused) == 1 and fused[0].blob.confidence == 0.7
    assert [o.yolo_class for o in obs if o.source == SOURCE_YOLO] == ['container']


def test_fusing_never_loses_the_evidence_of_a_less_confident_piece():
    # a shirt split by the table edge: the big, confident piece ends above the region, the
    # small piece below reaches into it. Alone, the small blob raises the hazard; fused with
    # the person box, it must too (the fused observation once kept only the confident piece)
    region = ((0.0, 0.6), (1.0, 0.6), (1.0, 1.0), (0.0, 1.0))  # rows >= 144 px of 240
    rule = HazardRule('human_enters_workspace', 'astronaut_suit', region)
    upper, lower = blob(150, 80, 20, 50, 0.9), blob(152, 140, 16, 10, 0.3)  # bottoms 130, 150
    assert 'human_enters_workspace' in apply_rules([rule], [upper, lower], 320, 240)
    fused = fuse([upper, lower], [box(140, 70, 180, 145, 0.8)], PAIRS)
    assert [o.source for o in fused] == [SOURCE_FUSED] and fused[0].blob is upper
    found = apply_rules([rule], fused, 320, 240)
    assert found['human_enters_workspace'].source == SOURCE_FUSED


def test_a_blob_mostly_outside_the_box_stays_apart():
    obs = fuse([blob(170, 150, 40, 40)], [box(140, 120, 180, 205)], PAIRS, min_overlap=0.5)
    assert sorted(o.source for o in obs) == [SOURCE_BLOB, SOURCE_YOLO]
    with pytest.raises(ValueError):
        fuse([], [], PAIRS, min_overlap=0.0)


# ------------------------------------------------------------------ rules and configuration
def test_a_rule_matches_by_colour_or_by_class():
    workspace = ((0.0, 0.3), (1.0, 0.3), (1.0, 1.0), (0.0, 1.0))
    rule = HazardRule('human_enters_workspace', 'astronaut_suit', workspace, yolo_class='person')
    yolo_only = fuse([], [box(140, 120, 180, 205, 0.7)], PAIRS)
    found = apply_rules([rule], yolo_only, 320, 240)
    assert found['human_enters_workspace'].source == SOURCE_YOLO
    assert found['human_enters_workspace'].blob is None
    assert found['human_enters_workspace'].region == (140, 120, 40, 85)
    assert apply_rules([rule], [blob(150, 150, 20, 50)], 320, 240)['human_enters_workspace'].source \
        == SOURCE_BLOB
    assert apply_rules([rule], fuse([], [box(140, 0, 180, 50)], PAIRS), 320, 240) == {}  # feet above
    class_only = HazardRule('human_enters_workspace', None, workspace, yolo_class='person')
    assert apply_rules([class_only], [blob(150, 150, 20, 50)], 320, 240) == {}
    with pytest.raises(ValueError, match='colour, a class'):
        HazardRule('human_enters_workspace', None, workspace)


def test_each_kind_of_evidence_is_tested_at_its_own_point():
    # a shirt blob ends at the hem, a person box at the feet: rules may use different regions
    hem = HazardRule('human_enters_workspace', 'astronaut_suit', ((0, 0.4), (1, 0.4), (1, 0.6), (0, 0.6)))
    feet = HazardRule('human_enters_workspace', None, ((0, 0.8), (1, 0.8), (1, 1), (0, 1)),
                      yolo_class='person')
    # the blob ends at y = 120 (0.5: in the hem band), the box at y = 228 (0.95: the feet band)
    fused = fuse([blob(150, 90, 20, 30, 0.5)], [box(140, 60, 180, 228, 0.7)], PAIRS)
    assert [o.source for o in fused] == [SOURCE_FUSED]
    assert hem.matches(fused[0], 320, 240) and feet.matches(fused[0], 320, 240)
    high_feet = fuse([blob(150, 90, 20, 30, 0.5)], [box(140, 60, 180, 170, 0.7)], PAIRS)
    assert hem.matches(high_feet[0], 320, 240) and not feet.matches(high_feet[0], 320, 240)


def test_a_box_alone_needs_the_rules_confidence_and_a_box_with_its_blob_does_not():
    workspace = ((0.0, 0.3), (1.0, 0.3), (1.0, 1.0), (0.0, 1.0))
    rule = HazardRule('human_enters_workspace', 'astronaut_suit', workspace, yolo_class='person',
                      yolo_alone_min_confidence=0.65)
    assert apply_rules([rule], fuse([], [box(140, 120, 180, 205, 0.6)], PAIRS), 320, 240) == {}
    assert apply_rules([rule], fuse([], [box(140, 120, 180, 205, 0.7)], PAIRS), 320, 240)
    # the same weak box with a suit blob in it: the box's feet count (the blob ends above the
    # region, so only the box can place the person inside)
    weak_fused = fuse([blob(150, 20, 20, 30, 0.5)], [box(140, 15, 180, 205, 0.4)], PAIRS)
    assert [o.source for o in weak_fused] == [SOURCE_FUSED]
    assert apply_rules([rule], weak_fused, 320, 240)['human_enters_workspace'].source == SOURCE_FUSED
    assert apply_rules([rule], [blob(150, 20, 20, 30, 0.5)], 320, 240) == {}
    with pytest.raises(ValueError, match='yolo_alone_min_confidence'):
        HazardRule('human_enters_workspace', 'astronaut_suit', workspace, yolo_class='person',
                   yolo_alone_min_confidence=1.5)


def test_shipped_configuration_pairs_the_suit_with_person():
    config = load_detector_config(CONFIG)
    assert dict(config.fusion_pairs) == PAIRS
    assert config.rules[0].colour == 'astronaut_suit' and config.rules[0].yolo_class == 'person'
    assert config.yolo_classes == {'person'}
    assert config.rules[0].yolo_alone_min_confidence == pytest.approx(0.65)


def test_configuration_errors_for_classes_and_fusion(tmp_path):
    bad = tmp_path / 'bad.yaml'
    text = CONFIG.read_text()
    bad.write_text(text.replace('    colour: astronaut_suit\n    class: person\n', ''))
    with pytest.raises(ValueError, match='needs a colour, a class'):
        load_detector_config(bad)
    bad.write_text(text.replace('astronaut_suit: person', 'lab_coat: person'))
    with pytest.raises(ValueError, match='fusion pair names unknown colour'):
        load_detector_config(bad)
    bad.write_text(text.replace('min_overlap: 0.5', 'min_overlap: 1.5'))
    with pytest.raises(ValueError, match='min_overlap'):
        load_detector_config(bad)
    bad.write_text(text.replace('yolo_alone_min_confidence: 0.65', 'yolo_alone_min_confidence: 65'))
    with pytest.raises(ValueError, match=r'bad.yaml: .*yolo_alone_min_confidence must be in 0..1'):
        load_detector_config(bad)


# ------------------------------------------------------------------ the detector with YOLO
def test_yolo_carries_the_detection_when_the_blob_fails_in_the_dark():
    # the suit's colour is lost (a dim, colourless silhouette): the blob detector sees nothing
    dark = scene(person=True, scale=0.3, colour=(70, 64, 60))
    yolo = FakeYolo([box(148, 145, 172, 202, 0.8)])
    blob_only = HazardDetector(load_detector_config(CONFIG))
    fused = HazardDetector(load_detector_config(CONFIG), yolo=yolo)
    for _ in range(2):
        assert blob_only.assess(dark).hazards == []
        a = fused.assess(dark)
    assert a.status in (STATUS_OK, STATUS_DEGRADED)
    assert [(h.name, h.source) for h in a.hazards] == [('human_enters_workspace', 'yolo')]
    assert a.hazards[0].confidence == pytest.approx(0.8)
    assert a.hazards[0].region == (148, 145, 24, 57)


def test_both_agreeing_is_fused_and_surer_than_the_blob():
    frame = scene(person=True, rows=(192, 200))  # a small suit blob: confidence below 1
    blob_only = HazardDetector(load_detector_config(CONFIG))
    fused = HazardDetector(load_detector_config(CONFIG), yolo=FakeYolo([box(145, 140, 175, 205, 0.6)]))
    for _ in range(2):
        b, f = blob_only.assess(frame), fused.assess(frame)
    assert b.hazards[0].source == 'colour_blob' and f.hazards[0].source == 'fused'
    assert 0 < b.hazards[0].confidence < 1
    assert f.hazards[0].confidence > max(b.hazards[0].confidence, 0.6)
    assert f.status == STATUS_OK and f.message == ''


def test_hysteresis_still_confirms_yolo_evidence():
    yolo = FakeYolo([box(148, 145, 172, 202, 0.8)])
    detector = HazardDetector(load_detector_config(CONFIG), yolo=yolo)
    empty = scene(person=False)
    assert detector.assess(empty).hazards == []  # one frame is not enough
    assert detector.assess(empty).hazards != []
    yolo.boxes = []
    assert detector.assess(empty).hazards != []  # one miss does not clear it
    detector.assess(empty)
    assert detector.assess(empty).hazards == []


def test_unusable_yolo_degrades_to_blobs_with_the_reason():
    detector = HazardDetector(load_detector_config(CONFIG), yolo_error='model.onnx not found')
    for _ in range(2):
        a = detector.assess(scene(person=True))
    assert a.status == STATUS_DEGRADED and 'model.onnx not found' in a.message
    assert 'colour blobs only' in a.message
    assert [h.source for h in a.hazards] == ['colour_blob']


def test_yolo_failing_on_a_frame_degrades_that_frame_only():
    import cv2

    yolo = FakeYolo(error=cv2.error('forward failed'))
    detector = HazardDetector(load_detector_config(CONFIG), yolo=yolo)
    a = detector.assess(scene(person=True))
    assert a.status == STATUS_DEGRADED and 'YOLO failed on this frame' in a.message
    yolo.error = None
    assert detector.assess(scene(person=True)).status == STATUS_OK


def test_a_model_without_the_rule_classes_is_refused():
    class NoPerson(FakeYolo):
        names = ('cat', 'dog')

    detector = HazardDetector(load_detector_config(CONFIG), yolo=NoPerson())
    assert detector.yolo is None and 'lacks the classes' in detector.yolo_error
    assert detector.assess(scene()).status == STATUS_DEGRADED


# ------------------------------------------------------------------ bad images
@pytest.mark.parametrize('image, status, fragment', [
    (np.zeros((240, 320, 3), np.uint8), STATUS_ERROR, 'image is dark (mean V 0.0'),
    (np.full((240, 320, 3), 255, np.uint8), STATUS_ERROR, 'image is saturated (100%'),
    (np.zeros((0, 320, 3), np.uint8), STATUS_ERROR, 'empty image (320x0)'),
    (np.zeros((240, 320), np.uint8), STATUS_ERROR, 'HxWx3'),
    (np.zeros((240, 320, 3), np.float32), STATUS_ERROR, 'uint8'),
    (np.full((240, 320, 3), 12, np.uint8), STATUS_DEGRADED, 'very dark (mean V 12.0)'),
    (np.dstack([np.full((240, 320), 255, np.uint8)] * 2 + [np.zeros((240, 320), np.uint8)])
     * (np.arange(320) < 290)[None, :, None].astype(np.uint8), STATUS_DEGRADED, 'mostly saturated'),
    (np.full((240, 320, 3), 90, np.uint8), STATUS_OK, ''),
])
def test_bad_images_get_a_clear_health_status(image, status, fragment):
    assert image_health(image)[0] == status
    assert fragment in image_health(image)[1]
    a = HazardDetector(load_detector_config(CONFIG), yolo=FakeYolo()).assess(image)
    assert a.status == status and fragment in a.message
    if status == STATUS_ERROR:
        assert a.hazards == []


def test_an_error_frame_resets_the_confirmation():
    detector = HazardDetector(load_detector_config(CONFIG))
    person = scene(person=True)
    detector.assess(person)
    assert detector.assess(person).hazards
    assert detector.assess(np.zeros((240, 320, 3), np.uint8)).status == STATUS_ERROR
    assert detector.assess(person).hazards == []  # needs k_on fresh frames again


def test_lowest_evaluated_lighting_is_not_flagged():
    # the darkest scene the evaluation uses (0.2x every light term) has a mean V above 20
    assert image_health(np.full((240, 320, 3), 22, np.uint8)) == (STATUS_OK, '')


# ------------------------------------------------------------------ YOLO post-processing
def test_letterbox_geometry_matches_ultralytics_rounding():
    img, lb = letterbox(np.zeros((240, 320, 3), np.uint8), 320)
    assert img.shape == (320, 320, 3) and lb == Letterbox(1.0, 0, 40, 320, 240)
    assert img[0, 0, 0] == 114 and img[40, 0, 0] == 0 and img[279, 0, 0] == 0 and img[280, 0, 0] == 114
    img, lb = letterbox(np.zeros((120, 160, 3), np.uint8), 320)
    assert lb == Letterbox(2.0, 0, 40, 320, 240)
    img, lb = letterbox(np.zeros((100, 333, 3), np.uint8), 320)
    assert img.shape == (320, 320, 3) and lb.new_w == 320 and lb.new_h == 96 and lb.pad_y == 112


def raw_output(rows, nc=5, n=50):
    """A fake (1, 4 + nc, N) network output: rows of (cx, cy, w, h, cls, score)."""
    out = np.zeros((1, 4 + nc, n), np.float32)
    for i, (cx, cy, w, h, c, s) in enumerate(rows):
        out[0, :4, i] = (cx, cy, w, h)
        out[0, 4 + c, i] = s
    return out


def test_decode_thresholds_suppresses_per_class_and_undoes_the_letterbox():
    rows = [(160, 160, 40, 80, 0, 0.9),   # person
            (162, 161, 40, 80, 0, 0.8),   # duplicate person: suppressed
            (161, 160, 40, 80, 2, 0.7),   # a container at the same place: another class, kept
            (50, 100, 10, 10, 1, 0.2)]    # below the threshold
    boxes = decode(raw_output(rows), Letterbox(1.0, 0, 40, 320, 240), (240, 320), NAMES,
                   conf_threshold=0.25, iou_threshold=0.45)
    assert [(b.name, round(b.confidence, 2)) for b in boxes] == [('person', 0.9), ('container', 0.7)]
    p = boxes[0]
    assert (p.x0, p.y0, p.x1, p.y1) == pytest.approx((140, 80, 180, 160))  # y minus the 40 px pad
    assert p.xywh == (140, 80, 40, 80) and p.bottom_centre == (160, 160)
    # a 160x120 image (gain 2): coordinates halve; boxes clip to the image
    small = decode(raw_output([(310, 300, 40, 80, 0, 0.9)]), Letterbox(2.0, 0, 40, 320, 240),
                   (120, 160), NAMES)
    assert (small[0].x0, small[0].y0, small[0].x1, small[0].y1) == pytest.approx((145, 110, 160, 120))
    assert decode(raw_output([]), Letterbox(1.0, 0, 40, 320, 240), (240, 320), NAMES) == []
    with pytest.raises(ValueError, match='5 classes but 2'):
        decode(raw_output(rows), Letterbox(1.0, 0, 40, 320, 240), (240, 320), ('a', 'b'))
