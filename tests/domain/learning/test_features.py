"""The learned model's features against plain references, and their antisymmetry."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import DecisionParams, FieldSpec
from soccermdp.domain.grid import grid_for
from soccermdp.domain.kick_kernels import kick_values
from soccermdp.domain.learning import features as ft
from soccermdp.domain.learning.samples import KickSamples, PossessionSamples
from soccermdp.domain.sim.rolling import roll_distance
from tests.domain.learning import reference as ref
from tests.domain.learning import strategies as ls

FIELD = FieldSpec(6.0, 4.0, 1.4)
BODY = ft.BodyModel()


def _features(s: PossessionSamples) -> np.ndarray:
    rest = ft.rest_point(s.ball, s.ball_vel, FIELD, BODY)
    return ft.possession_features(rest, s.own, s.opp, s.own_goalie, s.opp_goalie, FIELD, BODY)


@settings(max_examples=60, deadline=None)
@given(ls.possession_samples())
def test_possession_features_match_the_plain_reference(s: PossessionSamples) -> None:
    got = _features(s)
    rest = ft.rest_point(s.ball, s.ball_vel, FIELD, BODY)
    for k in range(s.ball.shape[0]):
        want = ref.possession(
            rest[k, 0],
            rest[k, 1],
            ls.robots_of(s.own[k], s.own_goalie[k]),
            ls.robots_of(s.opp[k], s.opp_goalie[k]),
            FIELD.half_length,
            BODY,
        )
        np.testing.assert_allclose(got[k], want, rtol=1e-9, atol=1e-9)


def _alone_on_the_goal_line() -> PossessionSamples:
    """The fresh-clone flake of session 6: our one robot at the centre, nobody else, the ball
    on the centre of the goal we attack, where the direction to the goal is atan2(0, 0)."""
    nan = [np.nan] * 3
    own = np.array([[[0.0, 0.0, 0.0], nan, nan]])
    opp = np.full((1, 3, 3), np.nan)
    no = np.zeros((1, 3), dtype=bool)
    return ls.make_poss(
        np.array([[3.0, 0.0]]), np.zeros((1, 2)), own, opp, no, no.copy(), np.array([True])
    )


@settings(max_examples=60, deadline=None)
@given(ls.possession_samples())
@example(_alone_on_the_goal_line())
def test_possession_features_change_sign_when_the_teams_swap(s: PossessionSamples) -> None:
    np.testing.assert_allclose(_features(ls.swapped(s)), -_features(s), rtol=1e-9, atol=1e-9)


@given(st.floats(0.0, 3.0), st.floats(-math.pi, math.pi))
def test_the_rest_point_is_where_the_engine_rolls_the_ball(speed: float, angle: float) -> None:
    """v^2 / 2a: the continuous limit of the engine's ticks (rolling.roll_distance), within a tick."""
    vel = np.array([[speed * math.cos(angle), speed * math.sin(angle)]])
    big = FieldSpec(100.0, 100.0, 1.0)
    rest = ft.rest_point(np.zeros((1, 2)), vel, big, BODY)
    engine = roll_distance(speed, BODY.deceleration, 0.01)
    assert math.hypot(rest[0, 0], rest[0, 1]) == pytest.approx(engine, abs=0.01 * speed + 1e-12)


def test_the_paper_feature_is_log_e_over_d() -> None:
    own = np.array([[[1.0, 0.0, 0.0], [np.nan] * 3, [np.nan] * 3]])
    opp = np.array([[[-2.0, 0.0, 0.0], [np.nan] * 3, [np.nan] * 3]])
    no = np.zeros((1, 3), dtype=bool)
    f = ft.possession_features(np.zeros((1, 2)), own, opp, no, no, FIELD, BODY)
    assert f[0, 0] == pytest.approx(math.log(2.0))
    # nobody of ours on the field: the paper's p_own = 0, here sigmoid(-LOG_CAP)
    f = ft.possession_features(np.zeros((1, 2)), np.full((1, 3, 3), np.nan), opp, no, no, FIELD, BODY)
    assert f[0, 0] == -ft.LOG_CAP
    assert f[0, 1] == pytest.approx(math.log(f_opp_time(opp) / ft.T_MAX))


def f_opp_time(opp: np.ndarray) -> float:
    x, y, theta = (float(v) for v in opp[0, 0])
    return ref.reach_time((x, y, theta, False), 0.0, 0.0, -FIELD.half_length, BODY)


@settings(max_examples=80, deadline=None)
@given(
    st.floats(-3.0, 3.0),
    st.floats(-2.0, 2.0),
    st.floats(-math.pi, math.pi),
    st.sampled_from([0.75, 1.5, 2.25, 3.0]),
)
def test_kick_geometry_decides_as_the_decision_core(bx: float, by: float, angle: float, dist: float) -> None:
    """Goal, own goal, out and in-field as kick_kernels.kick_values (the paper's kick table) decides
    them, for a ball on the field (the decision clamps it there)."""
    grid = grid_for(FIELD, DecisionParams(cell=0.5))
    v = np.zeros(grid.shape)
    xy = np.zeros((0, 2))
    _, _, _, kind = kick_values(bx, by, (np.array([angle]), np.array([dist])), grid.arrays, (v, v), xy, xy)
    g = ft.kick_geometry(np.array([[bx, by]]), np.array([angle]), np.array([dist]), FIELD)
    assert int(g.kind[0]) == int(kind[0])
    assert (g.goal[0], g.own_goal[0], g.out[0]) == (kind[0] == 1, kind[0] == -1, kind[0] == 2)
    end = g.end[0]
    assert abs(end[0]) <= 3.0
    assert abs(end[1]) <= 2.0
    if kind[0] == 0:
        np.testing.assert_allclose(end, g.target[0])
    # the end lies on the path (collinear with the kick), no further than the target
    ex, ey = end[0] - bx, end[1] - by
    assert math.hypot(ex, ey) <= dist + 1e-9
    assert abs(ex * math.sin(angle) - ey * math.cos(angle)) <= 1e-9


@settings(max_examples=60, deadline=None)
@given(ls.kick_samples())
def test_slack_matches_the_brute_force_reference(s: KickSamples) -> None:
    g = ft.kick_geometry(s.ball, s.angle, s.distance, FIELD)
    mask = np.ones(s.opp_goalie.shape, dtype=bool)
    got = ft.slack(s.opp, mask, s.ball, g.end, s.distance, BODY)
    for k in range(s.ball.shape[0]):
        robots = [(float(x), float(y)) for x, y, _ in s.opp[k] if not math.isnan(x)]
        want = ref.slack(robots, s.ball[k, 0], s.ball[k, 1], g.end[k, 0], g.end[k, 1], s.distance[k], BODY)
        assert got[k] == pytest.approx(want, abs=_roll_tolerance(float(s.distance[k])))


def _roll_tolerance(dist: float) -> float:
    """How far two correct evaluations of the ball's time may differ: at the end of the roll
    (the robot's nearest path point is where the ball stops) the time is
    (v0 - sqrt(v0^2 - 2 a s)) / a with the root's argument rounding noise of a few eps v0^2,
    and the root turns that into up to 2 v0 sqrt(eps) / a; elsewhere 1e-9."""
    a = BODY.deceleration
    v0 = math.sqrt(2.0 * a * dist)
    return 1e-9 + 4.0 * v0 * math.sqrt(np.finfo(np.float64).eps) / a


def test_slack_at_the_end_of_the_roll_agrees_within_the_roots_conditioning() -> None:
    """Regression (session 10, a fresh-clone CI run): an opponent 2 m from the ball, nearest to
    the end of a 0.75 m roll; kernel and reference differed by 2.1e-8 s, the square root of
    rounding noise at the ball's stop, against a 1e-9 tolerance."""
    ball = np.array([[0.0, 2.0]])
    g = ft.kick_geometry(ball, np.array([-1.9]), np.array([0.75]), FIELD)
    nan = math.nan
    opp = np.array([[[0.0, 0.0, 0.0], [nan, nan, nan], [nan, nan, nan]]])
    got = ft.slack(opp, np.ones((1, 3), dtype=bool), ball, g.end, np.array([0.75]), BODY)
    want = ref.slack([(0.0, 0.0)], 0.0, 2.0, float(g.end[0, 0]), float(g.end[0, 1]), 0.75, BODY)
    assert abs(float(got[0]) - want) <= _roll_tolerance(0.75)
    assert _roll_tolerance(0.75) < 2e-7  # still a tight check: the slack is -4.07 s here


def test_a_robot_on_the_path_has_time_and_one_far_away_has_none() -> None:
    ball = np.array([[0.0, 0.0]])
    end = np.array([[2.0, 0.0]])
    on = np.array([[[1.0, 0.05, 0.0]]])
    far = np.array([[[1.0, 1.9, 0.0]]])
    yes = np.ones((1, 1), dtype=bool)
    d = np.array([2.0])
    assert ft.slack(on, yes, ball, end, d, BODY)[0] > 0.0
    assert ft.slack(far, yes, ball, end, d, BODY)[0] < 0.0
    assert ft.slack(on, ~yes, ball, end, d, BODY)[0] == -ft.SLACK_CAP  # masked out: nobody


@given(st.floats(0.1, 3.0), st.floats(0.0, 1.0))
def test_travel_time_inverts_the_rolling_distance(dist: float, frac: float) -> None:
    s = dist * frac
    t = float(ft.travel_time(np.array([s]), np.array([dist]), BODY)[0])
    v0 = math.sqrt(2 * BODY.deceleration * dist)
    assert v0 * t - 0.5 * BODY.deceleration * t * t == pytest.approx(s, abs=1e-9)


def test_the_reach_time_in_numpy_is_the_reference() -> None:
    rng = np.random.default_rng(3)
    robots = rng.uniform(-2, 2, size=(5, 3, 3))
    point = rng.uniform(-2, 2, size=(5, 2))
    t, d = ft.reach_times(robots, point, 3.0, BODY)
    for k in range(5):
        for r in range(3):
            x, y, theta = (float(v) for v in robots[k, r])
            want = ref.reach_time((x, y, theta, False), point[k, 0], point[k, 1], 3.0, BODY)
            assert t[k, r] == pytest.approx(want, rel=1e-12)
            assert d[k, r] == pytest.approx(math.hypot(*(point[k] - robots[k, r, :2])))


def test_body_model_refuses_nonsense() -> None:
    from soccermdp.errors import InputError

    with pytest.raises(InputError, match=r"body\.speed"):
        ft.BodyModel(speed=0.0)
    with pytest.raises(InputError, match=r"body\.lineup"):
        ft.BodyModel(lineup=-1.0)
