"""A second camera: blobs merged across their wearer's head, centre-anchored rules, and how
the second view's assessments join the main camera's."""
import numpy as np
import pytest

from hazard_detector.colour_blob import Blob, ColourSpec, find_blobs, merge_blobs
from hazard_detector.detector import (STATUS_DEGRADED, STATUS_ERROR, STATUS_OK, Assessment,
                                      DetectedHazard)
from hazard_detector.rules import HazardRule, apply_rules
from hazard_detector.views import SecondView

ORANGE = ColourSpec('shirt', (5, 150, 50), (35, 255, 255), min_area=25, merge_gap=0.15)


def blob(x, y, w, h):
    return Blob('shirt', x, y, w, h, float(w * h), (x + w / 2, y + h / 2), 1.0)


def test_blobs_closer_than_the_gap_merge_transitively_and_others_stay_apart():
    parts = [blob(10, 10, 20, 10), blob(10, 35, 20, 10), blob(10, 60, 20, 10), blob(200, 10, 20, 10)]
    merged = sorted(merge_blobs(parts, 20), key=lambda b: b.x)
    assert [(b.x, b.y, b.width, b.height, b.area) for b in merged] == [
        (10, 10, 20, 60, 600.0), (200, 10, 20, 10, 200.0)]
    assert merged[0].centroid == pytest.approx((20.0, 40.0))
    assert len(merge_blobs(parts, 10)) == 4


def test_a_shirt_split_by_a_head_is_one_blob():
    rgb = np.full((240, 320, 3), 120, np.uint8)
    rgb[100:120, 140:180] = (200, 90, 20)
    rgb[100:120, 150:170] = (30, 30, 30)  # the head
    rgb[140:160, 140:180] = (200, 90, 20)
    split = ColourSpec('shirt', (5, 150, 50), (35, 255, 255), min_area=25)
    assert len(find_blobs(rgb, [split])) == 3  # both shoulders and the back
    (one,) = find_blobs(rgb, [ORANGE])
    assert (one.y, one.height) == (100, 60)
    # the gap is a share of the image height: the same shirt at half the resolution
    (half,) = find_blobs(rgb[::2, ::2].copy(), [ORANGE])
    assert (half.y, half.height) == (50, 30)
    for bad in (-0.1, 1.0):
        with pytest.raises(ValueError, match='merge_gap'):
            ColourSpec('shirt', (0, 0, 0), (1, 1, 1), merge_gap=bad)


def test_a_centre_anchored_rule_tests_the_middle_of_the_box():
    lower_half = ((0.0, 0.5), (1.0, 0.5), (1.0, 1.0), (0.0, 1.0))
    centre = HazardRule('human_enters_workspace', 'shirt', lower_half, anchor='centre')
    bottom = HazardRule('human_enters_workspace', 'shirt', lower_half)
    straddling = blob(100, 80, 40, 60)  # rows 80-140: centre 110 (above 120), bottom 140
    assert apply_rules([bottom], [straddling], 320, 240)
    assert not apply_rules([centre], [straddling], 320, 240)
    assert apply_rules([centre], [blob(100, 100, 40, 60)], 320, 240)
    with pytest.raises(ValueError, match='anchor'):
        HazardRule('h', 'shirt', lower_half, anchor='top')


def hazard(name, confidence=0.8, source='colour_blob'):
    return DetectedHazard(name, source, confidence, 4, 5, 0.8, ('harm_human',), (1, 2, 3, 4))


def test_the_second_views_hazards_join_the_main_view():
    view = SecondView('room_camera', max_age=0.3)
    view.update(10.0, Assessment(STATUS_OK, hazards=[hazard('human_enters_workspace', 0.9),
                                                      hazard('object_falls')]))
    main = Assessment(STATUS_OK, hazards=[hazard('human_enters_workspace', 0.5, 'fused')])
    joined = view.join(10.1, main)
    assert joined.status == STATUS_OK and joined.message == ''
    assert [(h.name, h.source, h.confidence) for h in joined.hazards] == [
        ('human_enters_workspace', 'fused', 0.9), ('object_falls', 'colour_blob@room_camera', 0.8)]
    assert main.hazards[0].confidence == 0.5  # the main assessment itself is not changed


@pytest.mark.parametrize('second, stamp, words', [
    (None, 10.0, 'room_camera: no frame yet'),
    (Assessment(STATUS_OK, hazards=[hazard('object_falls')]), 10.5, 'older than this one'),
    (Assessment(STATUS_OK, hazards=[hazard('object_falls')]), 9.0, 'the clock went back'),
    (Assessment(STATUS_ERROR, 'image is dark'), 10.0, 'room_camera unusable (image is dark)'),
])
def test_a_silent_stale_or_blind_second_view_degrades_and_adds_nothing(second, stamp, words):
    view = SecondView('room_camera', max_age=0.3)
    if second is not None:
        view.update(10.0, second)
    joined = view.join(stamp, Assessment(STATUS_OK, hazards=[hazard('human_enters_workspace')]))
    assert joined.status == STATUS_DEGRADED and words in joined.message
    assert [h.name for h in joined.hazards] == ['human_enters_workspace']


def test_a_degraded_second_view_still_adds_its_hazards_and_the_main_error_stands():
    view = SecondView('room_camera', max_age=0.3)
    view.update(10.0, Assessment(STATUS_DEGRADED, 'image is very dark',
                                 hazards=[hazard('human_enters_workspace')]))
    joined = view.join(10.0, Assessment(STATUS_OK))
    assert joined.status == STATUS_DEGRADED
    assert joined.message == 'room_camera: image is very dark'
    assert [h.name for h in joined.hazards] == ['human_enters_workspace']
    error = Assessment(STATUS_ERROR, 'image is dark')
    assert view.join(10.0, error).status == STATUS_ERROR
    view.reset()
    assert view.join(10.0, error) is error
    with pytest.raises(ValueError, match='max_age'):
        SecondView('room_camera', 0.0)
