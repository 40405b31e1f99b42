"""The robojackets team: shot windows, the wall, goal-side marking, the striker, the goalie's block."""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BALL_RADIUS
from soccermdp.domain.teams.robojackets import (
    DEFAULT_ROBOJACKETS,
    SHOT_POINTS,
    best_shot_point,
    goalie_block_point,
    make_robojackets,
    mark_targets,
    shot_windows,
    split_defence,
    striker_choice,
    wall_slots,
)
from tests.domain.skills.kinematic import perception
from tests.strategies import spots

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]
R = 0.12


def ref_window(
    ball: tuple[float, float], point: tuple[float, float], robots: list[tuple[float, float]]
) -> float:
    """``distance_from_their_robots`` written out robot by robot."""
    vx, vy = point[0] - ball[0], point[1] - ball[1]
    best = -0.5
    for ox, oy in robots:
        ex, ey = ox - ball[0], oy - ball[1]
        dot = ex * vx + ey * vy
        if dot < 0:
            continue
        proj = dot / (vx * vx + vy * vy)
        d = math.hypot(ex - proj * vx, ey - proj * vy)
        if d < R + BALL_RADIUS:
            return -1.0
        a = d / proj if proj > 0 else math.inf
        if best < 0 or a < best:
            best = a
    return best


@settings(max_examples=150, deadline=None)
@given(st.data(), spots(3.0, 2.0, 0, 5))
def test_shot_windows_match_the_robot_by_robot_reference(
    data: st.DataObject, robots: list[tuple[float, float]]
) -> None:
    field = PRESETS["spl2009"].field
    ball = data.draw(st.tuples(st.floats(-2.5, 2.5), st.floats(-1.8, 1.8)))
    pts, window = shot_windows(field, Point(*ball), np.array(robots).reshape(-1, 2), R)
    assert pts.shape == (SHOT_POINTS, 2)
    assert np.all(np.abs(pts[:, 1]) < field.goal_width / 2)
    for (px, py), w in zip(pts.tolist(), window.tolist(), strict=True):
        ref = ref_window(ball, (px, py), robots)
        assert math.isclose(w, ref, rel_tol=1e-9, abs_tol=1e-9) or (ref > 1e6 and w > 1e6)


def test_best_shot_goes_past_the_goalie() -> None:
    field = PRESETS["spl2009"].field
    keeper = np.array([[2.8, 0.2]])
    p = best_shot_point(field, Point(1.5, 0.0), keeper, R)
    assert p.y < 0.0  # the far side from the keeper
    assert abs(p.y) < field.goal_width / 2


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIELDS), st.integers(1, 3), st.data())
def test_wall_stands_goal_side_on_an_arc_centred_on_the_ball(
    field: FieldSpec, n: int, data: st.DataObject
) -> None:
    hx, hy = field.half_length, field.half_width
    ball = Point(*data.draw(st.tuples(st.floats(-hx + 1.0, hx), st.floats(-hy + 0.5, hy - 0.5))))
    slots = wall_slots(field, ball, n, R)
    assert len(slots) == n
    d_ball = math.hypot(ball.x + hx, ball.y)
    spacing = DEFAULT_ROBOJACKETS.wall_spacing * 2 * R + BALL_RADIUS
    for a, b in itertools.pairwise(slots):
        if all(abs(p.x) < hx - 0.1 and abs(p.y) < hy - 0.1 for p in (a, b)):
            assert math.isclose(a.distance_to(b), spacing, abs_tol=1e-9)
    mid = Point(sum(p.x for p in slots) / n, sum(p.y for p in slots) / n)
    if all(abs(p.x) < hx - 0.1 and abs(p.y) < hy - 0.1 for p in slots):
        # the wall's middle lies on the segment from our goal centre to the ball, nearer the goal
        cross = (mid.x + hx) * ball.y - mid.y * (ball.x + hx)
        assert abs(cross) < 1e-9
        assert math.hypot(mid.x + hx, mid.y) <= max(0.6 * d_ball, 0.1 * field.length + R) + 1e-9


@settings(max_examples=200, deadline=None)
@given(st.data(), spots(3.0, 2.0, 1, 6), st.integers(0, 5))
def test_markers_stand_goal_side_of_distinct_opponents(
    data: st.DataObject, opps: list[tuple[float, float]], k: int
) -> None:
    field = PRESETS["spl2009"].field
    ball = Point(*data.draw(st.tuples(st.floats(-2.8, 2.8), st.floats(-1.8, 1.8))))
    o = np.array(opps)
    got = mark_targets(field, ball, o, k, 5 * R)
    assert len(got) == min(k, len(opps) - 1)
    on_ball = min(range(len(opps)), key=lambda i: (math.dist(opps[i], (ball.x, ball.y)), i))
    rest = sorted(
        (i for i in range(len(opps)) if i != on_ball), key=lambda i: (math.dist(opps[i], (-3.0, 0.0)), i)
    )
    for i, p in zip(rest, got, strict=False):
        ox, oy = opps[i]
        assert math.hypot(p.x + 3.0, p.y) <= math.hypot(ox + 3.0, oy) + 1e-9  # nearer our goal than it
        if abs(p.x) < 2.9 and abs(p.y) < 1.9:  # not pushed back onto the field
            cross = (p.x - ox) * (0.0 - oy) - (p.y - oy) * (-3.0 - ox)
            assert abs(cross) < 1e-9  # on its line to our goal centre


def test_defence_splits_into_wallers_and_markers() -> None:
    assert split_defence(0) == (0, 0)
    assert split_defence(1) == (1, 0)
    assert split_defence(2) == (1, 1)
    assert split_defence(5) == (2, 3)
    assert split_defence(9)[0] == DEFAULT_ROBOJACKETS.max_wallers


def test_striker_shoots_when_open_else_passes_to_an_open_mate() -> None:
    field = PRESETS["spl2009"].field
    kicks = PRESETS["spl2009"].decision.kicks
    keeper = np.array([[2.8, 0.0]])
    c = striker_choice(field, Point(1.0, 0.0), np.zeros((0, 2)), keeper, kicks)
    assert c.mode == "shoot"  # their goalie does not close a shot
    wall = np.array([[2.8, 0.0], [1.6, 0.0], [1.6, 0.3], [1.6, -0.3]])
    c = striker_choice(field, Point(1.0, 0.0), np.array([[1.5, 1.5]]), wall, kicks)
    assert c.mode == "pass"
    assert math.isclose(c.direction, math.atan2(1.5, 0.5))
    assert c.distance >= math.hypot(0.5, 1.5)
    # nobody open: a shot through the best window anyway
    c = striker_choice(field, Point(1.0, 0.0), np.array([[1.5, 1.5]]), np.vstack((wall, [[1.6, 1.5]])), kicks)
    assert c.mode == "shoot-window"


def test_goalie_blocks_a_shot_on_its_path_and_idles_otherwise() -> None:
    field = PRESETS["spl2009"].field
    me = Point(-2.6, 0.0)
    p = goalie_block_point(field, Point(-1.0, 0.5), Point(-2.0, -0.3), me, 0.5)
    assert p is not None
    # on the ball's path
    cross = (p.x + 1.0) * (-0.3) - (p.y - 0.5) * (-2.0)
    assert abs(cross) < 1e-9
    assert goalie_block_point(field, Point(-1.0, 0.5), Point(-2.0, 2.0), me, 0.5) is None  # wide
    assert goalie_block_point(field, Point(-1.0, 0.5), Point(0.1, 0.0), me, 0.5) is None  # away
    brain = make_robojackets(1, PRESETS["spl2009"], np.random.default_rng(0))
    seen = perception(Pose(-2.6, 0.0), Point(-1.0, 0.5), [(2, Pose(0.0, 0.0))], number=1)
    _, ann = brain.think(seen)
    assert ann.mode == "idle"
    t = ann.positioning_target
    assert t is not None
    assert math.isclose(math.hypot(t.x + 3.0, t.y), DEFAULT_ROBOJACKETS.goalie_dist * 6.0 / 9.0, abs_tol=1e-9)
    _, ann = brain.think(replace(seen, ball_velocity=Point(-2.0, -0.3)))
    assert ann.mode == "block"


def test_field_players_take_distinct_jobs() -> None:
    preset = PRESETS["spl2023"]
    own = {
        1: Pose(-4.2, 0.0),
        2: Pose(-0.5, 0.0),
        3: Pose(-2.0, 1.0),
        4: Pose(-2.0, -1.0),
        5: Pose(-1.0, 2.0),
        6: Pose(-1.0, -2.0),
        7: Pose(-3.0, 0.0),
    }
    opp = [
        (1, Pose(4.2, 0.0, math.pi)),
        (2, Pose(0.0, 0.3, math.pi)),
        (3, Pose(-1.0, 1.5, math.pi)),
        (4, Pose(-1.5, -1.5, math.pi)),
        (5, Pose(0.5, 2.0, math.pi)),
        (6, Pose(1.0, -2.0, math.pi)),
    ]
    ball = Point(-0.3, 0.1)
    targets: dict[int, tuple[str, Point]] = {}
    for n in range(3, 8):
        brain = make_robojackets(n, preset, np.random.default_rng(0))
        mates = [(m, p) for m, p in own.items() if m != n]
        _, ann = brain.think(perception(own[n], ball, mates, opp, number=n))
        assert ann.role == "P"
        assert ann.positioning_target is not None
        assert ann.mode is not None
        targets[n] = (ann.mode, ann.positioning_target)
    assert sorted(m for m, _ in targets.values()) == ["mark", "mark", "mark", "wall", "wall"]
    pts = [p for _, p in targets.values()]
    assert len({(round(p.x, 6), round(p.y, 6)) for p in pts}) == len(pts)  # no two on one spot
