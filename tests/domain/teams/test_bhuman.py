"""The bhuman team: goalkeeper pose and free goal angle against hand-written references."""

from __future__ import annotations

import itertools
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec, preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BALL_RADIUS
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.teams.bhuman import (
    DEFAULT_BHUMAN,
    best_forward_spot,
    bob_pose,
    goalie_pose,
    make_bhuman,
    shot_rating,
    striker_choice,
)
from soccermdp.domain.teams.passing import path_free
from soccermdp.domain.teams.sectors import POST_RADIUS, free_sectors, goal_sector, opening_angle
from tests.domain.skills.kinematic import perception

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020")]


def ref_goalie(field: FieldSpec, ball: tuple[float, float]) -> tuple[float, float, float]:
    """Goalkeeper.cpp's pose, written out with angles and a 2 x 2 solve."""
    p = DEFAULT_BHUMAN
    hx, hy, hg = field.length / 2, field.width / 2, field.goal_width / 2
    bx, by = max(ball[0], -hx + p.goal_line_margin), min(max(ball[1], -hy), hy)
    a_left = math.atan2(hg - by, -hx - bx)
    a_right = math.atan2(-hg - by, -hx - bx)
    opening = (a_right - a_left) % (2 * math.pi)  # counter-clockwise from the left post to the right
    bisector = a_left + opening / 2
    dist = p.genuflect_radius / math.sin(opening / 2)
    qx, qy = bx + dist * math.cos(bisector), by + dist * math.sin(bisector)
    heading = math.atan2(by - qy, bx - qx)
    post_y = hg if heading > 0 else -hg
    post_dir = heading + (p.position_angle if heading > 0 else -p.position_angle)
    # q + s (cos h, sin h) = post + t (cos d, sin d)
    m = np.array([[math.cos(heading), -math.cos(post_dir)], [math.sin(heading), -math.sin(post_dir)]])
    s, _ = np.linalg.solve(m, np.array([-hx - qx, post_y - qy]))
    x, y = qx + s * math.cos(heading), qy + s * math.sin(heading)
    max_x = own_penalty_area(field).front - p.base_line
    if x > max_x:
        s = (max_x - qx) / math.cos(heading)
        x, y = max_x, qy + s * math.sin(heading)
    return max(x, -hx + p.goal_line_margin), min(max(y, -hy), hy), heading


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_goalie_pose_matches_the_written_out_bisector_construction(
    field: FieldSpec, data: st.DataObject
) -> None:
    hx, hy = field.half_length, field.half_width
    ball = data.draw(st.tuples(st.floats(-hx + 0.25, hx), st.floats(-hy, hy)))
    x, y, heading = ref_goalie(field, ball)
    got = goalie_pose(field, Point(*ball))
    assert math.isclose(got.x, x, abs_tol=1e-7)
    assert math.isclose(got.y, y, abs_tol=1e-7)
    assert math.isclose(math.cos(got.theta - heading), 1.0, abs_tol=1e-9)
    # the bob pose covers the posts' angle with the reach: the chord of 2 r at its distance
    bob = bob_pose(field, Point(*ball))
    d = math.hypot(bob.x - ball[0], bob.y - ball[1])
    hg = field.goal_width / 2
    a = abs(math.atan2(-hg - ball[1], -hx - ball[0]) - math.atan2(hg - ball[1], -hx - ball[0]))
    a = min(a, 2 * math.pi - a)
    assert math.isclose(2 * d * math.sin(a / 2), 2 * DEFAULT_BHUMAN.genuflect_radius, rel_tol=1e-9)
    # it guards in front of its goal, inside the base line
    assert -hx + DEFAULT_BHUMAN.goal_line_margin - 1e-9 <= got.x <= own_penalty_area(field).front
    assert abs(got.y) <= hy


def test_goalie_stands_on_the_goal_axis_for_a_central_ball() -> None:
    field = PRESETS["spl2009"].field
    got = goalie_pose(field, Point(0.0, 0.0))
    # the near-post line at 120 degrees meets the axis 0.7 tan(30 deg) in front of the goal line ...
    expected = -3.0 + 0.7 * math.tan(math.radians(30))
    # ... unless the base line cuts it first
    expected = min(expected, own_penalty_area(field).front - DEFAULT_BHUMAN.base_line)
    assert math.isclose(got.x, expected, abs_tol=1e-9)
    assert abs(got.y) < 1e-9


def ref_free_widest(field: FieldSpec, ball: tuple[float, float], robots: list[tuple[float, float]]) -> float:
    """The widest free run of 20001 sampled directions (a brute-force sector wheel)."""
    sector = goal_sector(field, Point(*ball))
    if sector is None:
        return 0.0
    width = DEFAULT_BHUMAN.robot_width + 4 * BALL_RADIUS
    angles = np.linspace(sector.lo, sector.hi, 20001)
    free = np.ones_like(angles, dtype=bool)
    for ox, oy in robots:
        if ox > field.length / 2:
            continue
        d = math.sqrt(max(math.dist((ox, oy), ball) ** 2 - (width / 2) ** 2, 1e-6))
        half = math.atan(width / (2 * d))
        direction = math.atan2(oy - ball[1], ox - ball[0])
        free &= ~((angles >= direction - half) & (angles <= direction + half))
    best = run = 0
    for f in free:
        run = run + 1 if f else 0
        best = max(best, run)
    return max(0, best - 1) * (sector.hi - sector.lo) / 20000


@settings(max_examples=150, deadline=None)
@given(st.data(), st.lists(st.tuples(st.floats(-3.0, 3.0), st.floats(-2.0, 2.0)), max_size=5))
def test_free_goal_angle_matches_a_brute_force_sweep(
    data: st.DataObject, robots: list[tuple[float, float]]
) -> None:
    field = PRESETS["spl2009"].field
    ball = data.draw(st.tuples(st.floats(-2.5, 2.8), st.floats(-1.8, 1.8)))
    got = opening_angle(field, Point(*ball), np.array(robots).reshape(-1, 2), DEFAULT_BHUMAN.robot_width)
    step = 4.0 / 20000
    assert abs(got - ref_free_widest(field, ball, robots)) <= 2 * step
    # every free sector lies inside the goal sector, and they do not overlap
    sectors = free_sectors(field, Point(*ball), np.array(robots).reshape(-1, 2), DEFAULT_BHUMAN.robot_width)
    goal = goal_sector(field, Point(*ball))
    for a, b in itertools.pairwise(sectors):
        assert a.hi <= b.lo
    if goal is not None:
        assert all(goal.lo <= s.lo and s.hi <= goal.hi for s in sectors)


def test_goal_sector_narrows_each_post_by_post_and_ball_radius() -> None:
    field = PRESETS["spl2009"].field
    s = goal_sector(field, Point(1.0, 0.0))
    assert s is not None
    d = math.hypot(2.0, 0.7)
    assert math.isclose(s.hi, math.atan2(0.7, 2.0) - math.asin((POST_RADIUS + BALL_RADIUS) / d))
    assert math.isclose(s.lo, -s.hi)


KICKS = PRESETS["spl2009"].decision.kicks


def test_shoots_only_when_the_goal_is_open_past_the_goalie() -> None:
    field = PRESETS["spl2009"].field
    ball = Point(1.8, 0.0)
    keeper_centre = np.array([[2.75, 0.0]])
    mates = np.zeros((0, 2))
    # the goalie in the middle of the goal leaves two sectors; close in, one is wide enough
    open_rating = shot_rating(field, ball, keeper_centre, max(KICKS))
    c = striker_choice(field, ball, 0.0, mates, keeper_centre, KICKS)
    assert open_rating > DEFAULT_BHUMAN.shoot_threshold
    assert c.mode == "shoot"
    # the shot goes into a free sector, past the goalie (not at the goal centre)
    sectors = free_sectors(field, ball, keeper_centre, DEFAULT_BHUMAN.robot_width)
    assert any(s.lo <= c.direction <= s.hi for s in sectors)
    assert abs(math.tan(c.direction) * (3.0 - ball.x)) > 0.15
    # a wall of robots on the goal line: no free angle, so no shot; it dribbles instead
    wall = np.array([[2.9, y] for y in (-0.6, -0.3, 0.0, 0.3, 0.6)])
    assert opening_angle(field, ball, wall, DEFAULT_BHUMAN.robot_width) == 0.0
    c = striker_choice(field, ball, 0.0, mates, wall, KICKS)
    assert c.mode != "shoot"
    # far from the goal the distance term keeps it from shooting even into an empty goal
    c = striker_choice(field, Point(-2.0, 0.0), 0.0, mates, np.zeros((0, 2)), KICKS)
    assert c.mode in ("dribble", "clear")


def test_passes_to_a_teammate_with_an_open_goal_instead_of_a_blocked_shot() -> None:
    field = PRESETS["spl2009"].field
    ball = Point(1.0, -1.2)
    mate = np.array([[1.9, 0.3]])
    opps = np.array([[2.75, -0.35], [2.1, -0.75], [1.6, -1.0]])
    c = striker_choice(field, ball, 0.0, mate, opps, KICKS)
    assert c.mode == "pass"
    assert math.isclose(c.direction, math.atan2(0.3 + 1.2, 1.9 - 1.0))


def test_goalie_brain_walks_to_its_guard_pose() -> None:
    preset = PRESETS["spl2009"]
    brain = make_bhuman(1, preset, np.random.default_rng(0))
    ball = Point(0.5, 1.0)
    _, ann = brain.think(perception(Pose(-2.7, 0.0), ball, [(2, Pose(0.0, 0.0))], number=1))
    assert ann.role == "G"
    assert ann.positioning_target == goalie_pose(preset.field, ball).point


def _reference_spot(
    field: FieldSpec, ball: Point, base: Point, opponents: np.ndarray, max_kick: float
) -> Point:
    """best_forward_spot as it was before issue 16's speed changes (meshgrid and linspace; numpy
    throughout, compiled since session 8): the reference the compiled spot is checked against."""
    offsets = np.linspace(-0.75, 0.75, 7)
    gx, gy = np.meshgrid(base.x + offsets, base.y + offsets, indexing="ij")
    pts = np.column_stack((gx.ravel(), gy.ravel()))
    hx, hy, hg = field.half_length, field.half_width, 0.5 * field.goal_width
    pts[:, 0] = np.clip(pts[:, 0], -hx + 0.3, hx - 0.3)
    pts[:, 1] = np.clip(pts[:, 1], -hy + 0.3, hy - 0.3)
    near = np.exp(-0.5 * ((pts[:, 0] - base.x) ** 2 + (pts[:, 1] - base.y) ** 2) / 0.5**2)
    arrive = path_free(ball.x, ball.y, pts, opponents)
    angle = np.arctan2(hg - pts[:, 1], hx - pts[:, 0]) - np.arctan2(-hg - pts[:, 1], hx - pts[:, 0])
    d = np.hypot(hx - pts[:, 0], pts[:, 1])
    reach = np.clip((1.1 * max_kick - d) / (0.5 * max_kick), 0.1, 1.0)
    goal = np.clip(angle / math.radians(40.0), 0.0, 1.0) * reach
    k = int(np.argmax(near * arrive * (0.2 + goal)))
    return Point(float(pts[k, 0]), float(pts[k, 1]))


def test_the_forward_spot_is_the_reference_one_bit_for_bit() -> None:
    field = preset("spl2023").field
    rng = np.random.default_rng(16)
    for _ in range(4000):
        opponents = rng.uniform(-5.0, 5.0, (int(rng.integers(0, 8)), 2))
        ball, base = Point(*rng.uniform(-5.0, 5.0, 2)), Point(*rng.uniform(-5.5, 5.5, 2))
        kick = float(rng.choice([2.0, 4.5, 6.0]))
        got = best_forward_spot(field, ball, base, opponents, kick)
        want = _reference_spot(field, ball, base, opponents, kick)
        assert (got.x, got.y) == (want.x, want.y)


def test_the_forward_spot_is_the_reference_one_on_degenerate_courses() -> None:
    """The ball on a spot (a course of length 0), opponents on the ball and on spots."""
    field = preset("spl2023").field
    for base in (Point(0.0, 0.0), Point(1.25, -0.5), Point(4.4, 2.9), Point(-4.5, -3.0)):
        for ball in (base, Point(base.x + 0.25, base.y - 0.5), Point(0.0, 0.0)):
            for opponents in (
                np.zeros((0, 2)),
                np.array([[ball.x, ball.y]]),
                np.array([[base.x, base.y], [ball.x, ball.y]]),
            ):
                for kick in (2.0, 4.5):
                    got = best_forward_spot(field, ball, base, opponents, kick)
                    want = _reference_spot(field, ball, base, opponents, kick)
                    assert (got.x, got.y) == (want.x, want.y)
