"""Every kick's Q, and the chosen kicks, against the reference and hand-worked cases."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest
from hypothesis import given, settings

from soccermdp.domain import mdp
from soccermdp.domain.config import DecisionParams, FieldSpec
from soccermdp.domain.decision import decide
from soccermdp.domain.frame import Point
from soccermdp.domain.grid import grid_for
from soccermdp.domain.kicking import KickEvaluation, clamp_ball, evaluate_kicks
from soccermdp.domain.mdp import BallControlValue
from soccermdp.domain.outcome import Outcome
from tests import strategies as strat
from tests.domain import reference as ref

EXACT = 1e-9
NAMES = {
    Outcome.FIELD: "field",
    Outcome.GOAL_FOR: "goal",
    Outcome.GOAL_AGAINST: "own_goal",
    Outcome.OUT: "out",
}
SPL = strat.FieldCase(6.0, 4.0, 1.4)
SPL_KICKS = (0.75, 1.5, 2.25, 3.0)


def assert_kicks_match(ev: KickEvaluation, kicks: Sequence[ref.KickRef]) -> None:
    ns = ev.distances.shape[0]
    assert ev.targets.shape[0] == len(kicks)
    for rk in kicks:
        k = rk.index
        assert float(ev.angles[k // ns]) == pytest.approx(rk.angle, abs=1e-15)
        assert float(ev.distances[k % ns]) == rk.distance
        assert float(ev.targets[k, 0]) == pytest.approx(rk.target[0], abs=1e-12)
        assert float(ev.targets[k, 1]) == pytest.approx(rk.target[1], abs=1e-12)
        assert NAMES[Outcome(int(ev.outcomes[k]))] == rk.outcome, rk
        assert float(ev.q_us[k]) == pytest.approx(rk.q_us, abs=EXACT), rk
        assert float(ev.q_them[k]) == pytest.approx(rk.q_them, abs=EXACT), rk


def assert_choice(chosen: int, ours_q: np.ndarray, kicks: Sequence[ref.KickRef], ours: bool) -> None:
    """The chosen kick is optimal; where the tie set is unambiguous it is the reference's pick.

    Unambiguous: the kicks within 1e-9 of the best are, in both implementations,
    exact ties (goals, own goals: exactly +-1) or a single kick.  Kicks that are
    only equal up to rounding may legitimately be ordered either way.
    """
    qs = [k.q_us if ours else k.q_them for k in kicks]
    best = max(qs) if ours else min(qs)
    assert qs[chosen] == pytest.approx(best, abs=EXACT)
    near = [k for k, q in enumerate(qs) if abs(q - best) <= EXACT]
    src_best = float(ours_q.max() if ours else ours_q.min())
    if all(qs[k] == best and float(ours_q[k]) == src_best for k in near):
        assert chosen == ref.pick(kicks, ours).index


def check_case(c: strat.Case) -> None:
    d = decide(strat.to_situation(c))
    r = strat.to_reference(c, strat.ref_value(d.value))
    assert_kicks_match(d.kicks, r.kicks)
    assert_choice(d.kicks.best, d.kicks.q_us, r.kicks, True)
    assert_choice(d.kicks.worst, d.kicks.q_them, r.kicks, False)
    assert d.kicks.best_kick.q == pytest.approx(r.best.q_us, abs=EXACT)
    assert d.kicks.opponent_kick.q == pytest.approx(r.theirs.q_them, abs=EXACT)


@settings(max_examples=60, deadline=None)
@given(strat.situations())
def test_every_kick_equals_reference(c: strat.Case) -> None:
    check_case(c)


FIXED = [
    (SPL, 0.5, SPL_KICKS, 24),
    (SPL, 0.37, SPL_KICKS, 24),
    (SPL, 0.37, (0.5, 1.0), 16),
    (strat.FieldCase(9.0, 6.0, 1.5), 0.75, (1.125, 2.25, 3.375, 4.5), 12),
    (strat.FieldCase(4.0, 2.5, 0.6), 0.3, (2.0, 0.7), 7),
]


@pytest.mark.parametrize(("f", "cell", "kicks", "angles"), FIXED)
def test_kicks_from_many_balls_equal_reference(
    f: strat.FieldCase, cell: float, kicks: tuple[float, ...], angles: int
) -> None:
    """One placement of the robots, balls all over the field: every outcome type occurs."""
    rng = np.random.default_rng(int(cell * 1000) + angles)
    hx, hy = f.length / 2, f.width / 2
    own = (
        strat.RobotCase(1, -hx + 0.2, 0.0, goalie=True),
        strat.RobotCase(2, -0.3, 0.4),
        strat.RobotCase(3, 1.0, -0.8),
    )
    opp = (
        strat.RobotCase(1, hx - 0.2, 0.1, goalie=True),
        strat.RobotCase(4, 0.5, 0.5),
        strat.RobotCase(7, -1.2, -0.3),
    )
    base = strat.Case(f, strat.ParamsCase(cell, 0.9, kicks, angles), (0.0, 0.0), own, opp)
    s = strat.to_situation(base)
    v = mdp.solve(grid_for(s.field, s.params), s.own_xy, s.opp_xy, 0.9)
    value = strat.ref_value(v)
    seen: set[str] = set()
    balls = [(float(rng.uniform(-hx, hx)), float(rng.uniform(-hy, hy))) for _ in range(12)]
    balls += [(hx - 0.1, 0.05), (-hx + 0.1, -0.05), (0.3, hy - 0.05)]
    for ball in balls:
        ev = evaluate_kicks(s.field, s.params, v, Point(*ball), s.own_xy, s.opp_xy)
        r = strat.to_reference(strat.Case(f, base.params, ball, own, opp), value)
        assert_kicks_match(ev, r.kicks)
        assert_choice(ev.best, ev.q_us, r.kicks, True)
        assert_choice(ev.worst, ev.q_them, r.kicks, False)
        seen |= {k.outcome for k in r.kicks}
    assert seen == {"field", "goal", "own_goal", "out"}


# ----------------------------------------------------------------- hand-worked cases


def spl_value() -> tuple[FieldSpec, DecisionParams, BallControlValue, np.ndarray, np.ndarray]:
    f, p = FieldSpec(6.0, 4.0, 1.4), DecisionParams()
    own = np.array([[-2.8, 0.0], [0.0, 0.3], [-1.0, 1.0]])
    opp = np.array([[2.8, 0.0], [1.0, -0.5], [1.5, 1.0]])
    return f, p, mdp.solve(grid_for(f, p), own, opp, p.gamma), own, opp


def kick_index(angle_deg: int, distance: float) -> int:
    return (angle_deg // 15) * len(SPL_KICKS) + SPL_KICKS.index(distance)


@pytest.mark.parametrize(
    ("ball", "angle_deg", "distance", "outcome"),
    [
        ((2.5, 0.1), 0, 0.75, Outcome.GOAL_FOR),
        ((2.25, 0.0), 0, 0.75, Outcome.GOAL_FOR),  # target exactly on the goal line
        ((2.25, 0.7), 0, 0.75, Outcome.GOAL_FOR),  # exactly at the post
        ((2.5, 0.3), 30, 1.5, Outcome.GOAL_FOR),  # crosses x = 3 at y = 0.3 + 0.5 tan 30 = 0.59
        ((2.5, 0.5), 30, 1.5, Outcome.OUT),  # ... at y = 0.79: beside the post
        ((-2.5, 0.1), 180, 0.75, Outcome.GOAL_AGAINST),
        ((-2.0, -0.2), 195, 1.5, Outcome.GOAL_AGAINST),  # crosses x = -3 at y = -0.2 - tan 15 = -0.47
        ((0.0, 1.5), 90, 0.75, Outcome.OUT),
        ((2.5, 1.5), 0, 0.75, Outcome.OUT),  # over the goal line beside the goal
        ((0.5, 1.25), 90, 0.75, Outcome.FIELD),  # target exactly on the side line
        ((2.25, 1.5), 0, 0.75, Outcome.FIELD),  # target on the goal line beside the goal
        ((0.0, 0.0), 45, 2.25, Outcome.FIELD),
    ],
)
def test_outcome_and_q_by_hand(
    ball: tuple[float, float], angle_deg: int, distance: float, outcome: Outcome
) -> None:
    f, p, v, own, opp = spl_value()
    ev = evaluate_kicks(f, p, v, Point(*ball), own, opp)
    k = kick_index(angle_deg, distance)
    assert Outcome(int(ev.outcomes[k])) == outcome
    th = math.radians(angle_deg)
    tx, ty = ball[0] + distance * math.cos(th), ball[1] + distance * math.sin(th)
    assert (ev.targets[k, 0], ev.targets[k, 1]) == pytest.approx((tx, ty), abs=1e-12)
    if outcome is Outcome.GOAL_FOR:
        assert ev.q_us[k] == ev.q_them[k] == 1.0
    elif outcome is Outcome.GOAL_AGAINST:
        assert ev.q_us[k] == ev.q_them[k] == -1.0
    elif outcome is Outcome.FIELD:
        po, pq = mdp.control(tx, ty, own, opp)
        expected = po * v.at(tx, ty, 0) + pq * v.at(tx, ty, 1)
        assert ev.q_us[k] == ev.q_them[k] == pytest.approx(expected, abs=1e-12)
    else:
        # the exit point, worked out by hand from the picture
        exits = {(0.0, 1.5): (0.0, 2.0), (2.5, 1.5): (3.0, 1.5), (2.5, 0.5): (3.0, 0.5 + 0.5 * math.tan(th))}
        qx, qy = exits[ball]
        assert ev.q_us[k] == pytest.approx(v.at(qx, qy, 1), abs=1e-12)  # they throw in
        assert ev.q_them[k] == pytest.approx(v.at(qx, qy, 0), abs=1e-12)  # we throw in


def test_ties_go_to_the_longer_kick_then_the_smaller_angle() -> None:
    """From (2.5, 0.75) the 3 m kick scores at 300, 315, 330 and 345 degrees (0 degrees passes
    0.05 m above the post); shorter kicks score too.  All are worth exactly 1: the 3 m kick
    at 300 degrees wins."""
    f, p, v, own, opp = spl_value()
    ev = evaluate_kicks(f, p, v, Point(2.5, 0.75), own, opp)
    scoring = {k for k in range(96) if ev.outcomes[k] == Outcome.GOAL_FOR}
    assert {kick_index(a, 3.0) for a in (300, 315, 330, 345)} <= scoring
    assert kick_index(0, 3.0) not in scoring
    assert kick_index(330, 0.75) in scoring  # a shorter kick that scores as well
    best = ev.best_kick
    assert (best.distance, best.q) == (3.0, 1.0)
    assert best.angle == pytest.approx(math.radians(300), abs=1e-12)
    assert ev.best == kick_index(300, 3.0)


def test_opponents_ties_go_to_the_longer_kick_then_the_smaller_angle() -> None:
    """The mirror image: from (-2.5, -0.75) their own-goal kicks of 3 m are at 120..165 degrees."""
    f, p, v, own, opp = spl_value()
    ev = evaluate_kicks(f, p, v, Point(-2.5, -0.75), own, opp)
    theirs = ev.opponent_kick
    assert (theirs.distance, theirs.q) == (3.0, -1.0)
    assert theirs.angle == pytest.approx(math.radians(120), abs=1e-12)
    assert theirs.outcome is Outcome.GOAL_AGAINST
    assert ev.worst == kick_index(120, 3.0)


def test_best_kicks_are_extreme() -> None:
    f, p, v, own, opp = spl_value()
    for ball in [(0.0, 0.0), (-1.3, 1.7), (1.9, -1.1), (-2.9, 0.0)]:
        ev = evaluate_kicks(f, p, v, Point(*ball), own, opp)
        assert ev.best_kick.q == float(ev.q_us.max())
        assert ev.opponent_kick.q == float(ev.q_them.min())


def test_ball_off_the_field_is_decided_at_the_nearest_field_point() -> None:
    f, p, v, own, opp = spl_value()
    for seen, on in [((0.5, 2.6), (0.5, 2.0)), ((-1.0, -2.9), (-1.0, -2.0)), ((3.7, 2.4), (3.0, 2.0))]:
        assert clamp_ball(f, Point(*seen)) == Point(*on)
        a = evaluate_kicks(f, p, v, Point(*seen), own, opp)
        b = evaluate_kicks(f, p, v, Point(*on), own, opp)
        assert a.ball == Point(*on)
        np.testing.assert_array_equal(a.q_us, b.q_us)
        np.testing.assert_array_equal(a.targets, b.targets)


def test_kick_order_is_angle_major_distance_minor() -> None:
    f, p, v, own, opp = spl_value()
    ev = evaluate_kicks(f, p, v, Point(0.0, 0.0), own, opp)
    for k in range(96):
        kick = ev.kick(k)
        assert kick.angle == pytest.approx((k // 4) * math.pi / 12, abs=1e-15)
        assert kick.distance == SPL_KICKS[k % 4]


def test_kick_order_is_shortest_first_for_an_unsorted_kick_set() -> None:
    """docs/model.md: distance-minor, shortest first, whatever order the kick set is given in."""
    f = FieldSpec(6.0, 4.0, 1.4)
    p = DecisionParams(kicks=(3.0, 0.75, 1.5), angles=4)
    own, opp = np.array([[0.0, 0.3]]), np.array([[1.0, -0.5]])
    v = mdp.solve(grid_for(f, p), own, opp, p.gamma)
    ev = evaluate_kicks(f, p, v, Point(0.0, 0.0), own, opp)
    assert [ev.kick(k).distance for k in range(3)] == [0.75, 1.5, 3.0]
