"""The depth intrusion core on hand-made frames: a person cut into pieces by what stands in
front of them, objects beside a person, a dark suit that returns few pixels.

A synthetic camera 1.5 m above the floor looks along the world's +x axis at a wall 4 m away.
Each surface is an upright rectangle facing the camera (depth = its x), so every expected
distance follows from the rectangles alone.
"""
from dataclasses import replace

import numpy as np
import pytest

from hazard_detector.depth_intrusion import (GEOM_BOX, Box, DepthIntrusionConfig, DepthIntrusionDetector,
                                             Intrinsics, RobotGeometry)

K = Intrinsics(160, 120, 120.0, 120.0, 79.5, 59.5)
HEIGHT = 1.5
#: world from optical: optical x (right) is world -y, optical y (down) is world -z, z is +x
POSE = (np.array([0.0, 0.0, HEIGHT]), np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]))
ZONES = {"workspace": Box((-0.5, -1.5, 0.0), (3.0, 1.5, 2.5))}
SWEPT = [Box((0.0, -1.5, 0.0), (3.0, 1.5, 2.5))]
WALL = (4.0, -5.0, 5.0, -1.0, 5.0)

# (depth x, y from, y to, z from, z to), metres
PERSON = (2.0, -0.05, 0.45, 0.0, 1.75)
#: a bar at 1.2 m (the robot's forearm, part of the background) hiding the person from 0.85 m to 1.5 m
ARM = (1.2, -0.6, 0.8, HEIGHT - 0.65 * 0.6, HEIGHT)
#: a table's front at 1.4 m (background) hiding the person below 0.5 m
TABLE = (1.4, -1.0, 1.0, 0.0, 0.8)


def frame(*rects):
    """The depth image of upright rectangles (the nearest wins where they overlap)."""
    v, u = np.mgrid[0:K.height, 0:K.width].astype(float)
    out = np.full((K.height, K.width), np.inf)
    for x, y0, y1, z0, z1 in rects:
        y = -(u - K.cx) / K.fx * x
        z = HEIGHT - (v - K.cy) / K.fy * x
        hit = (y >= y0) & (y <= y1) & (z >= z0) & (z <= z1)
        out = np.where(hit, np.minimum(out, x), out)
    return out.astype(np.float32)


def box_robot(centre, half=0.1):
    return RobotGeometry(np.array([GEOM_BOX]), np.array([[half] * 3]), np.array([centre], float),
                         np.eye(3)[None], ("gripper",))


def rect_distance(rect, robot):
    """The exact distance between a rectangle's surface and the robot (sampled at 5 mm)."""
    x, y0, y1, z0, z1 = rect
    y, z = np.meshgrid(np.arange(y0, y1 + 1e-9, 0.005), np.arange(z0, z1 + 1e-9, 0.005))
    return float(robot.distances(np.stack([np.full(y.size, x), y.ravel(), z.ravel()], axis=1)).min())


@pytest.fixture
def detector():
    return DepthIntrusionDetector(ZONES, SWEPT, DepthIntrusionConfig(sigma_at_2m=0.0))


def assess(det, depth, background, robot=None, stamp=0.0):
    return det.assess(depth, "32FC1", K, *POSE, stamp, background, robot)


def test_a_person_cut_in_two_by_the_robots_arm_in_front_is_one_person(detector):
    background = frame(WALL, TABLE, ARM)
    seen = frame(WALL, TABLE, ARM, PERSON)
    a = assess(detector, seen, background)
    assert len(a.persons) == 1, a
    p = a.persons[0]
    assert p.zone == "workspace" and p.top == pytest.approx(1.75, abs=0.05)
    assert p.size[2] > 1.0  # the head and the body below the arm, together


def test_the_same_pieces_with_the_wall_seen_between_them_are_no_person(detector):
    """Two boxes one above the other, the wall visible between them: nothing hides a body there."""
    background = frame(WALL, TABLE)
    upper = (2.0, -0.05, 0.45, 1.5, 1.75)
    lower = (2.0, -0.05, 0.45, 0.5, 0.85)
    a = assess(detector, frame(WALL, TABLE, upper, lower), background)
    assert a.persons == () and len(a.objects) == 2


#: a compact part 10 cm beside the person, and a stand (background) it may rest on
PART = (1.9, -0.35, -0.15, 0.6, 0.85)
STAND = (1.9, -0.35, -0.15, 0.0, 0.6)


def test_a_container_beside_a_person_is_an_object_and_leaves_their_distance_alone(detector):
    """A container the robot moved (not in the background) stands on a stand 10 cm beside a
    person, nearer the robot: the person's distance is their own, the container is an object."""
    container = PART
    robot = box_robot((1.9, -0.8, 0.7))
    background = frame(WALL, STAND)
    a = assess(detector, frame(WALL, STAND, PERSON, container), background, robot)
    assert len(a.persons) == 1
    assert a.persons[0].min_distance_to_robot == pytest.approx(rect_distance(PERSON, robot), abs=0.03)
    assert [o.min_distance_to_robot for o in a.objects] == pytest.approx([rect_distance(container, robot)], abs=0.03)
    # without the container, the same person at the same distance
    alone = assess(detector, frame(WALL, STAND, PERSON), background, robot, stamp=1.0)
    assert alone.persons[0].min_distance_to_robot == pytest.approx(a.persons[0].min_distance_to_robot, abs=0.01)


def test_a_compact_part_resting_on_nothing_stays_the_persons(detector):
    """The same part in the air (a hand held out, its arm not seen): it stays a part of the
    person, whose distance is then the part's, the conservative one."""
    robot = box_robot((1.9, -0.8, 0.7))
    a = assess(detector, frame(WALL, PERSON, PART), frame(WALL), robot)
    assert len(a.persons) == 1 and a.objects == ()
    assert a.persons[0].min_distance_to_robot == pytest.approx(rect_distance(PART, robot), abs=0.03)


def test_a_compact_part_whose_link_to_the_person_is_hidden_stays_theirs(detector):
    """The same compact part, but a post nearer the camera hides the space between it and the
    person (a hand whose forearm is hidden): it stays a part of them, and their distance is
    the part's, the conservative one."""
    hand = PART
    post = (1.0, -0.15, -0.03, 0.0, 2.0)  # hides y -0.3..-0.06 at 2 m: the gap
    robot = box_robot((1.9, -0.8, 0.7))
    background = frame(WALL, STAND, post)
    a = assess(detector, frame(WALL, STAND, post, PERSON, hand), background, robot)
    assert len(a.persons) == 1
    assert a.persons[0].min_distance_to_robot == pytest.approx(rect_distance(hand, robot), abs=0.03)


def test_a_large_object_beside_a_person_stays_with_them(detector):
    """Only compact parts are split off: something as large as a body part stays (in doubt, the
    nearer distance)."""
    big = (1.9, -0.6, -0.1, 0.3, 0.8)  # 0.5 m wide, too low to be a person itself
    robot = box_robot((1.9, -0.95, 0.7))
    stand = (1.9, -0.6, -0.1, 0.0, 0.3)
    a = assess(detector, frame(WALL, stand, PERSON, big), frame(WALL, stand), robot)
    assert len(a.persons) == 1
    assert a.persons[0].min_distance_to_robot == pytest.approx(rect_distance(big, robot), abs=0.04)


@pytest.mark.parametrize("dropout", [0.35, 0.5])
def test_a_dark_suit_with_few_returns_is_still_a_person_at_the_right_distance(dropout):
    """A dark suit returns no depth on a share of its pixels (the simulator's sensor drops 35 %
    of a dark geom's, 51 % with a shiny visor): still one person, at their distance."""
    rng = np.random.default_rng(7)
    det = DepthIntrusionDetector(ZONES, SWEPT, DepthIntrusionConfig(sigma_at_2m=0.02))
    robot = box_robot((1.9, -0.6, 0.9))
    clean = frame(WALL, PERSON)
    person = clean < 3.0
    noisy = clean + 0.02 * (clean / 2.0) ** 2 * rng.standard_normal(clean.shape).astype(np.float32)
    noisy[person & (rng.random(clean.shape) < dropout)] = np.nan
    a = det.assess(noisy, "32FC1", K, *POSE, 0.0, frame(WALL), robot)
    assert len(a.persons) == 1
    assert a.persons[0].min_distance_to_robot == pytest.approx(rect_distance(PERSON, robot), abs=0.05)


def test_a_sliver_next_to_the_robot_is_not_the_persons_nearest_point():
    """A few pixels by the robot's gripper (its own body where the self model is off by a few
    millimetres, or what it holds) that touch a person's cluster only on the coarse grid do
    not set the person's distance; without attach_margin they would."""
    upper = (2.0, -0.05, 0.25, 1.2, 1.75)  # what shows of a person above a table and the arms
    sliver = (2.0, -0.155, -0.125, 1.2, 1.3)  # 12 px: too small to count as an object
    robot = box_robot((2.0, -0.22, 1.25), half=0.04)
    seen, background = frame(WALL, upper, sliver), frame(WALL)
    cfg = DepthIntrusionConfig(sigma_at_2m=0.0)
    a = DepthIntrusionDetector(ZONES, SWEPT, cfg).assess(seen, "32FC1", K, *POSE, 0.0, background, robot)
    assert len(a.persons) == 1
    assert a.persons[0].min_distance_to_robot == pytest.approx(rect_distance(upper, robot), abs=0.02)
    kept = DepthIntrusionDetector(ZONES, SWEPT, replace(cfg, attach_margin=0.0)).assess(
        seen, "32FC1", K, *POSE, 0.0, background, robot)
    assert kept.persons[0].min_distance_to_robot < rect_distance(upper, robot) - 0.05
