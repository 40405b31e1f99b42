"""The naodevils team: role sets, role spots, the goal-line keeper and the heat-map kick choice."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import kick_set
from soccermdp.domain.sim.types import Perception
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.teams.naodevils import (
    DEFAULT_NAODEVILS,
    DEFENSIVE,
    OFFENSIVE,
    goals_heat,
    keeper_kick_direction,
    keeper_position,
    make_naodevils,
    role_position,
    role_selection,
    score_kicks,
    target_scores,
)
from soccermdp.domain.teams.passing import path_free
from tests.domain.skills.kinematic import perception
from tests.strategies import spots

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]


def test_role_sets_have_one_role_per_field_player_and_no_duplicates() -> None:
    for table in (OFFENSIVE, DEFENSIVE):
        for n, roles in enumerate(table, start=1):
            assert len(roles) == n
            assert len(set(roles)) == n
            assert roles[0].startswith("defender")  # every set keeps a defender
    assert role_selection(0, False) == ()
    assert len(role_selection(8, True)) == 8
    # a defensive set pulls the wing back: fewer roles ahead of the ball
    assert "backWing" in role_selection(3, True)
    assert "center" in role_selection(3, False)


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIELDS), st.data(), st.booleans())
def test_role_spots_are_on_the_field_and_the_defender_guards_the_short_angle(
    field: FieldSpec, data: st.DataObject, defensive: bool
) -> None:
    hx, hy = field.half_length, field.half_width
    ball = Point(*data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy))))
    for roles in (*OFFENSIVE, *DEFENSIVE):
        for r in roles:
            p = role_position(r, field, ball, defensive)
            assert abs(p.x) <= hx
            assert abs(p.y) <= hy
    d = role_position("defenderSingle", field, ball, defensive)
    pen = own_penalty_area(field)
    assert d.x < pen.front  # a sweeper in front of our goal
    assert abs(d.y) <= pen.half_width + 1e-9
    if ball.x > d.x + 0.3 and abs(ball.y) > 0.05:
        assert d.y * ball.y >= -1e-9  # on the ball's side of the goal
    # the wings stand ahead of the ball when attacking
    if not defensive:
        w = role_position("rightWing", field, ball, False)
        assert w.x >= min(ball.x, -pen.front) - 1e-9 or w.x == pen.front


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_keeper_stays_on_its_line_between_the_posts_on_the_ball_side(
    field: FieldSpec, data: st.DataObject
) -> None:
    hx, hy, hg = field.half_length, field.half_width, field.goal_width / 2
    ball = Point(*data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy))))
    pose = keeper_position(field, ball)
    assert abs(pose.y) < hg
    assert pose.y * ball.y >= 0.0
    assert -hx + DEFAULT_NAODEVILS.keeper_line - 1e-9 <= pose.x <= -hx + 0.3 + 1e-9
    # its clearing kick never goes into its own goal mouth
    a = keeper_kick_direction(field, ball)
    if math.cos(a) < -1e-9:
        y_at_line = ball.y + (-hx - ball.x) / math.cos(a) * math.sin(a)
        assert abs(y_at_line) >= hg - 1e-9


def test_goals_heat_rises_towards_their_goal() -> None:
    field = PRESETS["spl2020"].field
    xs = np.linspace(-4.4, 4.4, 30)
    heat = goals_heat(field, np.column_stack((xs, np.zeros_like(xs))))
    assert np.all(np.diff(heat) >= -1e-12)
    assert heat.min() >= 0.0
    assert heat.max() <= 1.0


def test_kick_choice_shoots_into_an_open_goal_and_never_into_its_own() -> None:
    preset = PRESETS["spl2009"]
    angles, dists = kick_set(preset.decision)
    a, d = np.asarray(angles, dtype=np.float64), np.asarray(dists, dtype=np.float64)
    c = score_kicks(preset.field, a, d, Point(1.6, 0.1), np.zeros((0, 2)), np.array([[2.9, 0.5]]))
    assert c.mode == "shoot"
    # the ball just in front of our goal: the best kick goes away from it, the worst kicks into it
    c = score_kicks(preset.field, a, d, Point(-2.5, 0.0), np.array([[-1.0, 1.0]]), np.array([[-1.5, 0.0]]))
    assert math.cos(c.direction) > 0.0
    worst = int(np.argmin(c.scores))
    assert c.targets[worst, 0] < -2.5


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(FIELDS), st.data(), spots(4.5, 3.0, 0, 6), spots(4.5, 3.0, 0, 7))
def test_compiled_kick_scores_match_the_numpy_reference(
    field: FieldSpec, data: st.DataObject, mates: list[tuple[float, float]], opps: list[tuple[float, float]]
) -> None:
    hx, hy = field.half_length, field.half_width
    ball = Point(*data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy))))
    m = np.array(mates, dtype=np.float64).reshape(-1, 2)
    o = np.array(opps, dtype=np.float64).reshape(-1, 2)
    angles = np.arange(60, dtype=np.float64) * (2 * math.pi / 60)
    dists = np.asarray(PRESETS["spl2020"].decision.kicks[1:], dtype=np.float64)
    got = score_kicks(field, angles, dists, ball, m, o)
    a, dist = np.repeat(angles, dists.shape[0]), np.tile(dists, 60)
    score, targets, goal = target_scores(field, a, dist, ball, m, o)
    grid = score.reshape(60, -1)
    cone = ((np.roll(grid, 1, axis=0) + 2 * grid + np.roll(grid, -1, axis=0)) / 4).ravel()
    free = path_free(ball.x, ball.y, targets, o)
    ref = free * cone + (1 - free) * (
        DEFAULT_NAODEVILS.opponents_heat + DEFAULT_NAODEVILS.opponents_to_goal_heat
    )
    # sqrt(1 - acos(cos) / pi) amplifies the last bit of a cos near -1 (a robot straight behind a
    # cell on its way to the goal): the two sums round apart by up to ~1e-6 there
    assert np.allclose(got.scores, ref, rtol=1e-6, atol=1e-5)
    assert np.allclose(got.targets, targets)
    assert got.scores[got.index] == got.scores.max()
    assert (got.mode == "shoot") == bool(goal[got.index])


def _moving(p: Perception, vx: float) -> Perception:
    from dataclasses import replace

    return replace(p, ball_velocity=Point(vx, 0.0))


def test_team_turns_defensive_when_the_ball_rolls_towards_our_half() -> None:
    preset = PRESETS["spl2023"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(1.0, 0.0), 3: Pose(-2.0, 1.0), 4: Pose(-2.0, -1.0)}
    brain = make_naodevils(3, preset, np.random.default_rng(0))
    mates = [(m, p) for m, p in own.items() if m != 3]
    p = perception(own[3], Point(0.8, 0.0), mates, [(2, Pose(2.0, 0.0, math.pi))], number=3)
    brain.think(_moving(p, 0.5))
    assert not brain.defensive
    brain.think(_moving(p, -0.5))
    assert brain.defensive
    brain.think(_moving(p, 0.0))  # a ball at rest keeps the last direction
    assert brain.defensive


def test_keeper_chases_only_in_its_penalty_area_when_nearest() -> None:
    preset = PRESETS["spl2009"]
    brain = make_naodevils(1, preset, np.random.default_rng(0))
    me = Pose(-2.8, 0.0)
    _, ann = brain.think(perception(me, Point(-2.5, 0.3), [(2, Pose(0.0, 0.0))], number=1))
    assert ann.role == "G"
    assert ann.mode == "clear"
    _, ann = brain.think(perception(me, Point(-2.5, 0.3), [(2, Pose(-2.6, 0.35))], number=1))
    assert ann.mode == "keeper"  # a team-mate is nearer
    _, ann = brain.think(perception(me, Point(-1.5, 0.3), [(2, Pose(0.0, 0.0))], number=1))
    assert ann.mode == "keeper"  # out of the area
