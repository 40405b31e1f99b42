"""The runswift team: minimax role assignment, role spots goal side, the goalie's line, dribble or kick."""

from __future__ import annotations

import itertools
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.teams.runswift import (
    DEFAULT_RUNSWIFT,
    ROLES,
    Context,
    defender_targets,
    make_runswift,
    minimax_assignment,
    roles_for,
    scale,
    supporter_targets,
    upfielder_targets,
)
from tests.domain.skills.kinematic import perception
from tests.strategies import spots

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]


@settings(max_examples=150, deadline=None)
@given(st.integers(1, 5), st.data())
def test_assignment_minimises_the_longest_time_then_the_next(n: int, data: st.DataObject) -> None:
    times = np.array(data.draw(st.lists(st.floats(0.0, 50.0), min_size=n * n, max_size=n * n))).reshape(n, n)
    got = minimax_assignment(times)
    assert sorted(got) == list(range(n))  # every role taken once
    key = sorted((times[i, got[i]] for i in range(n)), reverse=True)
    for perm in itertools.permutations(range(n)):
        other = sorted((times[i, perm[i]] for i in range(n)), reverse=True)
        assert key <= other


def test_more_anticipators_than_permutable_still_take_one_role_each() -> None:
    times = np.random.default_rng(0).random((8, 8))
    assert sorted(minimax_assignment(times)) == list(range(8))


def test_roles_come_in_priority_order() -> None:
    assert roles_for(1) == ["supporter"]
    assert roles_for(2) == ["supporter", "defender"]
    assert roles_for(3) == ["supporter", "defender", "upfielder"]
    assert roles_for(5) == list(ROLES)
    assert len(roles_for(8)) == 8


def _open_play(field: FieldSpec, ball: Point) -> bool:
    """Neither near our goal box nor in our corners: the roles' default spots."""
    s = scale(field)
    hx = field.half_length
    return abs(math.atan2(ball.y, ball.x + hx)) < math.radians(65) and ball.x > -hx + 1.3 * s


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIELDS), st.data(), spots(3.0, 2.0, 1, 4))
def test_supporter_and_defender_stand_goal_side_of_the_ball(
    field: FieldSpec, data: st.DataObject, robots: list[tuple[float, float]]
) -> None:
    hx, hy = field.half_length, field.half_width
    ball = Point(*data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy))))
    box = data.draw(st.booleans())
    c = Context(field, ball, max(PRESETS["spl2020"].decision.kicks), box)
    r = np.array(robots, dtype=np.float64)
    s = scale(field)
    d_ball = math.hypot(ball.x + hx, ball.y)
    for pts in (supporter_targets(c, r), defender_targets(c, r)):
        assert pts.shape == r.shape
        assert np.all(np.isfinite(pts))
    if not _open_play(field, ball):
        return
    sup = supporter_targets(c, r)[0]
    # the supporter: on the ball's line to our goal (up to its offset), 0.8-1.5 m (scaled) from the ball
    off = (DEFAULT_RUNSWIFT.support_offset if box else 0.2) * s
    gx, gy = -hx - ball.x, -ball.y
    n = math.hypot(gx, gy)
    along = ((sup[0] - ball.x) * gx + (sup[1] - ball.y) * gy) / n
    across = abs((sup[0] - ball.x) * gy - (sup[1] - ball.y) * gx) / n
    pushed = box and math.isclose(sup[0], own_penalty_area(field).front + 0.2 * s)
    if not pushed:  # with our goalie in its box the supporter stays out of it (MIN_X_WHEN_GOALIE_IN_BOX)
        assert 0.8 * s - 1e-9 <= along <= 1.5 * s + 1e-9
        assert math.isclose(across, off, abs_tol=1e-9)
    # the defender: between our goal and the ball, the segment clamp(d - K, 0.8, 3.2) m from the goal
    for dx, dy in defender_targets(c, r):
        dist = math.hypot(dx + hx, dy)
        assert dist <= max(d_ball, 3.2 * s) + DEFAULT_RUNSWIFT.defend_offset * s + 1e-9
        assert dist >= 0.8 * s - DEFAULT_RUNSWIFT.defend_offset * s - 1e-9
        assert dx <= max(ball.x, -hx + 3.2 * s) + 1e-9 or not box


def test_upfielder_keeps_off_the_line_to_the_far_post() -> None:
    field = PRESETS["spl2020"].field
    ball = Point(0.0, 1.0)  # on the left: the right post's line, offset to its right
    c = Context(field, ball, 4.5, True)
    ((ux, uy),) = upfielder_targets(c, np.array([[2.0, 0.0]]))
    post = (4.5, -0.75)
    cross = (post[0] - ball.x) * (uy - ball.y) - (post[1] - ball.y) * (ux - ball.x)
    dist = abs(cross) / math.dist(post, (ball.x, ball.y))
    assert math.isclose(dist, DEFAULT_RUNSWIFT.upfield_offset, abs_tol=1e-9)
    assert ux > ball.x  # ahead of the ball


def test_goalie_keeps_its_line_and_comes_out_with_hysteresis() -> None:
    preset = PRESETS["spl2020"]
    f = preset.field
    brain = make_runswift(1, preset, np.random.default_rng(0))
    me = Pose(-4.2, 0.0)
    hg = 0.75
    for by in (-2.0, -0.3, 0.0, 0.4, 2.5):
        _, ann = brain.think(perception(me, Point(1.0, by), number=1))
        t = ann.positioning_target
        assert ann.role == "G"
        assert ann.mode == "guard"
        assert t is not None
        assert math.isclose(t.x, -f.half_length + DEFAULT_RUNSWIFT.goalie_line)
        assert abs(t.y) <= hg - DEFAULT_RUNSWIFT.goalie_post_margin + 1e-9
        assert t.y * by >= 0.0  # on the ball's side: between the ball and the goal
    # within 1.5 m of the goal line it goes for the ball, and stays on it until the ball is beyond 2 m
    _, ann = brain.think(perception(me, Point(-3.2, 0.5), number=1))
    assert ann.mode == "clear"
    _, ann = brain.think(perception(me, Point(-2.7, 0.5), number=1))
    assert ann.mode == "clear"
    _, ann = brain.think(perception(me, Point(-2.3, 0.5), number=1))
    assert ann.mode == "guard"


def test_ball_player_dribbles_far_out_and_kicks_when_the_goal_is_open() -> None:
    preset = PRESETS["spl2009"]
    own = {1: Pose(-2.7, 0.0), 2: Pose(-1.6, 0.0), 3: Pose(-2.0, 1.0)}
    mates = [(n, p) for n, p in own.items() if n != 2]
    far = [(1, Pose(2.7, 0.0, math.pi)), (2, Pose(1.5, 1.5, math.pi))]
    brain = make_runswift(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(own[2], Point(-1.4, 0.0), mates, far))
    assert ann.role == "K"
    assert ann.mode == "dribble"
    assert ann.chosen_kick is not None
    assert math.isclose(ann.chosen_kick.target.distance_to(Point(-1.4, 0.0)), min(preset.decision.kicks))
    # close to their goal with the mouth free: a kick at it
    brain = make_runswift(2, preset, np.random.default_rng(0))
    me = Pose(1.4, 0.0)
    _, ann = brain.think(perception(me, Point(1.6, 0.0), mates, [(1, Pose(2.9, 0.6, math.pi))]))
    assert ann.mode == "kick"
    # pressed in our half: the long kick
    brain = make_runswift(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(own[2], Point(-1.4, 0.0), mates, [(2, Pose(-1.1, 0.1, math.pi))]))
    assert ann.mode == "kick-long"


def test_the_anticipators_take_distinct_roles() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.3, 0.0), 3: Pose(-1.5, 1.0), 4: Pose(-2.0, -1.0), 5: Pose(1.5, -1.0)}
    opp = [(1, Pose(4.2, 0.0, math.pi)), (2, Pose(1.0, 0.5, math.pi)), (3, Pose(2.0, -1.5, math.pi))]
    ball = Point(0.5, 0.2)
    modes: dict[int, str] = {}
    for n in (3, 4, 5):
        brain = make_runswift(n, preset, np.random.default_rng(0))
        mates = [(m, p) for m, p in own.items() if m != n]
        _, ann = brain.think(perception(own[n], ball, mates, opp, number=n))
        assert ann.role == "P"
        assert ann.mode is not None
        modes[n] = ann.mode
    assert sorted(modes.values()) == sorted(ROLES[:3])
