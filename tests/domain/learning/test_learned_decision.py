"""MODEL.md's decision with a learned model: the paper's model reproduces it, and every piece
(control grid, kick Q, eq. 19) is checked against a plain computation from the model itself."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import example, given, settings

from soccermdp.domain import kick_kernels
from soccermdp.domain.decision import DecisionMaker, decide
from soccermdp.domain.frame import Point
from soccermdp.domain.grid import grid_for
from soccermdp.domain.learning import decision as ld
from soccermdp.domain.learning.model import LearnedModel
from soccermdp.domain.learning.samples import KickOutcome, KickSamples, PossessionSamples
from soccermdp.domain.positioning import position_in_team
from soccermdp.domain.situation import Situation
from tests import strategies as strat
from tests.domain.learning.strategies import make_kicks, make_poss, mirror

#: The learned path with the paper's coefficients is MODEL.md's decision to within this (values,
#: Q): the control probabilities agree to rounding (sigmoid(log(e / d)) = e / (d + e)), the solve
#: then stops within its own tolerance (1e-9 per sweep) by a route of other roundings.
PAPER_TOL = 1e-7

RNG = np.random.default_rng(2026)
#: A model far from the paper's (fixed random coefficients), for the plain-computation checks.
RANDOM = LearnedModel(RNG.normal(size=6), RNG.normal(size=(4, 11)), RNG.normal(size=4))


def _as_samples(s: Situation, z: Point, rows: slice | None = None) -> tuple[np.ndarray, ...]:
    op, og, _ = ld.team_arrays(s.own)
    pp, pg, _ = ld.team_arrays(s.opp)
    return op, og, pp, pg


def _poss(
    point: tuple[float, float],
    op: np.ndarray,
    og: np.ndarray,
    pp: np.ndarray,
    pg: np.ndarray,
    vel: tuple[float, float] = (0.0, 0.0),
) -> PossessionSamples:
    return make_poss(
        np.array([point]), np.array([vel]), op[None], pp[None], og[None], pg[None], np.ones(1, bool)
    )


#: Regression (a local Hypothesis draw): every robot on one spot, so the opponents' kicks at
#: angles 2 and 3 tie exactly; the learned path broke the tie the other way (its Q agree to
#: 1e-17), and eq. 19 weighed another x_min: positioning Q 0.3798 against 0.3940.  A tie broken
#: otherwise is not a disagreement: the positioning is then compared for the same two kicks.
TIED_KICKS = strat.Case(
    strat.FieldCase(6.25, 4.0, 2.0),
    strat.ParamsCase(1.0, 0.9, (1.953125, 3.90625), 5, 0.0),
    (0.0, 0.0),
    (strat.RobotCase(0, 0.0, 0.5), strat.RobotCase(1, 0.0, 0.5)),
    (strat.RobotCase(0, 0.0, 0.5),),
)


@settings(max_examples=60, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8))
@example(TIED_KICKS)
def test_the_paper_model_reproduces_the_papers_decision(c: strat.Case) -> None:
    s = strat.to_situation(c)
    paper = decide(s)
    learned = decide(s, model=LearnedModel.paper(field=s.field))
    assert learned.roles == paper.roles
    assert learned.p_now == pytest.approx(paper.p_now, abs=1e-12)
    np.testing.assert_allclose(learned.value.own, paper.value.own, atol=PAPER_TOL)
    np.testing.assert_allclose(learned.value.opp, paper.value.opp, atol=PAPER_TOL)
    ev, pv = learned.kicks, paper.kicks
    np.testing.assert_allclose(ev.q_us, pv.q_us, atol=PAPER_TOL)
    np.testing.assert_allclose(ev.q_them, pv.q_them, atol=PAPER_TOL)
    assert np.array_equal(ev.outcomes, pv.outcomes)
    np.testing.assert_allclose(ev.targets, pv.targets)
    # the chosen kicks are the paper's best (or tied with it within the tolerance)
    assert pv.q_us[ev.best] >= pv.q_us[pv.best] - 2 * PAPER_TOL
    assert pv.q_them[ev.worst] <= pv.q_them[pv.worst] + 2 * PAPER_TOL
    assert learned.positioning.keys() == paper.positioning.keys()
    same_kicks = (ev.best, ev.worst) == (pv.best, pv.worst)
    on_field = [r.id for r in s.own if not r.penalised]
    weight = paper.p_now if s.params.opponent_term else 1.0
    for rid, choice in learned.positioning.items():
        want = paper.positioning[rid]
        assert choice.reach == want.reach
        if not same_kicks:  # a tie broken the other way: the paper's eq. 19 for the same two kicks
            tied = replace(pv, best=ev.best, worst=ev.worst)
            want = position_in_team(
                s.field, paper.value, tied, s.own_xy, on_field.index(rid), want.reach, weight, s.opp_xy,
                s.params.support_when_flat,
            )
        assert choice.q == pytest.approx(want.q, abs=4 * PAPER_TOL)


@settings(max_examples=40, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8))
def test_with_learned_shots_the_paper_model_still_reproduces_the_papers_values(c: strat.Case) -> None:
    """The paper's model scores every shot in reach for certain (P(GOAL) = 1 where MODEL.md's
    goal is reachable), so the shots' MDP is MODEL.md's; other cells have no shot."""
    s = strat.to_situation(c)
    paper = decide(s)
    learned = ld.decide_learned(s, LearnedModel.paper(field=s.field), shots=True)
    np.testing.assert_allclose(learned.value.own, paper.value.own, atol=PAPER_TOL)
    np.testing.assert_allclose(learned.value.opp, paper.value.opp, atol=PAPER_TOL)
    np.testing.assert_allclose(learned.kicks.q_us, paper.kicks.q_us, atol=PAPER_TOL)


def test_learned_shots_value_cells_by_what_their_shots_score() -> None:
    """A model whose shots never score gives cells near the goal far less than MODEL.md's gamma."""
    c = strat.Case(
        strat.FieldCase(6.0, 4.0, 1.4),
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24),
        (2.0, 0.0),
        (strat.RobotCase(1, -2.8, 0.0, goalie=True), strat.RobotCase(2, 1.8, 0.0)),
        (strat.RobotCase(1, 2.9, 0.0, 3.1, goalie=True), strat.RobotCase(2, -1.0, 0.5, 3.1)),
    )
    s = strat.to_situation(c)
    paper = LearnedModel.paper(field=s.field)
    no_goals = LearnedModel(paper.possession, paper.kick_coef * 0.0, np.array([-50.0, 0.0, 0.0, -50.0]))
    g = grid_for(s.field, s.params)
    op, og, pp, pg = _as_samples(s, s.ball)
    shot0, shot1 = ld.shot_grids(no_goals, g, s.params.kicks, op, og, pp, pg)
    assert np.all(shot0[g.goal_for] < 1e-20)
    assert np.all(np.isneginf(shot0[~g.goal_for]))
    assert np.all(np.isposinf(shot1[~g.goal_against]))
    d = ld.decide_learned(s, no_goals, shots=True)
    assert d.value.own.max() < 0.5 * s.params.gamma


@settings(max_examples=30, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8))
def test_the_control_grid_is_the_models_possession_at_every_cell_centre(c: strat.Case) -> None:
    s = strat.to_situation(c)
    op, og, pp, pg = _as_samples(s, s.ball)
    grid = grid_for(s.field, s.params)
    m = LearnedModel(RANDOM.possession, RANDOM.kick_coef, RANDOM.kick_intercept, field=s.field)
    p, q = ld.control_grid(m, grid, op, pp, og, pg)
    for i in range(grid.nx):
        for j in range(grid.ny):
            want = float(m.p_own(_poss((grid.xs[i], grid.ys[j]), op, og, pp, pg))[0])
            assert p[i, j] == pytest.approx(want, abs=1e-12)
    np.testing.assert_allclose(p + q, 1.0)


def _kick(
    z: Point,
    angle: float,
    dist: float,
    slot: int,
    op: np.ndarray,
    og: np.ndarray,
    pp: np.ndarray,
    pg: np.ndarray,
) -> KickSamples:
    return make_kicks(
        np.array([[z.x, z.y]]),
        op[slot][None],
        np.array([dist]),
        np.array([angle]),
        op[None],
        pp[None],
        og[None],
        pg[None],
        np.zeros(1, np.int8),
        np.array([slot]),
    )


@settings(max_examples=25, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8, min_own=1))
def test_each_kicks_q_is_the_expected_value_of_its_outcomes(c: strat.Case) -> None:
    """Q = P(GOAL) + P(OUT) V_out + P(KEPT) V(end, 0) + P(LOST) V(end, 1), kick by kick, from
    the model's own kick_outcomes on the kick as a sample (ours, and theirs mirrored)."""
    s = strat.to_situation(c)
    m = LearnedModel(RANDOM.possession, RANDOM.kick_coef, RANDOM.kick_intercept, field=s.field)
    d = decide(s, model=m)
    ev, v = d.kicks, d.value
    z = ev.ball
    op, og, pp, pg = _as_samples(s, z)
    _, _, oid = ld.team_arrays(s.own)
    _, _, pid = ld.team_arrays(s.opp)
    ko, kp = ld.kicker_row(op, og, oid, z), ld.kicker_row(pp, pg, pid, z)
    ns = ev.distances.shape[0]
    from soccermdp.domain.learning import features as ft

    for k in range(ev.q_us.shape[0]):
        angle, dist = float(ev.angles[k // ns]), float(ev.distances[k % ns])
        g = ft.kick_geometry(np.array([[z.x, z.y]]), np.array([angle]), np.array([dist]), s.field)
        ex, ey = float(g.end[0, 0]), float(g.end[0, 1])
        if ko >= 0:
            pr = m.kick_outcomes(_kick(z, angle, dist, ko, op, og, pp, pg))[0]
            v_out = -1.0 if g.own_goal[0] else v.at(ex, ey, 1)
            want = (
                pr[KickOutcome.GOAL]
                + pr[KickOutcome.OUT] * v_out
                + pr[KickOutcome.KEPT] * v.at(ex, ey, 0)
                + pr[KickOutcome.LOST] * v.at(ex, ey, 1)
            )
            assert ev.q_us[k] == pytest.approx(want, abs=1e-12)
        if kp >= 0:  # the opponents' kick, in their frame, back to our side
            mz = Point(-z.x, -z.y)
            mp, mo = mirror(pp), mirror(op)
            pr = m.kick_outcomes(_kick(mz, angle + math.pi, dist, kp, mp, pg, mo, og))[0]
            v_out = 1.0 if g.goal[0] else v.at(ex, ey, 0)
            want = (
                -pr[KickOutcome.GOAL]
                + pr[KickOutcome.OUT] * v_out
                + pr[KickOutcome.KEPT] * v.at(ex, ey, 1)
                + pr[KickOutcome.LOST] * v.at(ex, ey, 0)
            )
            assert ev.q_them[k] == pytest.approx(want, abs=1e-9)
    best, worst = kick_kernels.extreme_kicks(ev.q_us, ev.q_them, ev.distances)
    if s.params.align_time == 0.0:
        assert (ev.best, ev.worst) == (best, worst)


@settings(max_examples=25, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8, min_own=2))
def test_eq19_takes_the_learned_possession_with_the_robot_moved(c: strat.Case) -> None:
    """The chosen place's Q is p_now EVm(x_max) + (1 - p_now) EVm(x_min), with EVm from the
    model's possession at the target, the robot moved there facing the ball; no candidate of
    its reach disk's rim or centre does better."""
    s = strat.to_situation(c)
    m = LearnedModel(RANDOM.possession, RANDOM.kick_coef, RANDOM.kick_intercept, field=s.field)
    d = decide(s, model=m)
    ev, v = d.kicks, d.value
    op, og, pp, pg = _as_samples(s, ev.ball)
    _, _, oid = ld.team_arrays(s.own)

    def q_at(me: int, x: float, y: float) -> float:
        total = 0.0
        for k, w, q_fixed in (
            (ev.best, d.p_now, ev.q_us[ev.best]),
            (ev.worst, 1 - d.p_now, ev.q_them[ev.worst]),
        ):
            if ev.outcomes[k] != 0:
                total += w * q_fixed
                continue
            tx, ty = float(ev.targets[k, 0]), float(ev.targets[k, 1])
            moved = op.copy()
            moved[me] = (x, y, math.atan2(ev.ball.y - y, ev.ball.x - x))
            p = float(m.p_own(_poss((tx, ty), moved, og, pp, pg))[0])
            total += w * (p * v.at(tx, ty, 0) + (1 - p) * v.at(tx, ty, 1))
        return total

    for rid, choice in d.positioning.items():
        me = oid.index(rid)
        assert choice.q == pytest.approx(q_at(me, choice.target.x, choice.target.y), abs=1e-9)
        cx, cy = float(op[me, 0]), float(op[me, 1])
        if s.field.contains(cx, cy):
            assert choice.q >= q_at(me, cx, cy) - 1e-9


def test_the_maker_decides_with_its_model_and_warm_starts() -> None:
    c = strat.Case(
        strat.FieldCase(6.0, 4.0, 1.4),
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24),
        (0.3, -0.2),
        (
            strat.RobotCase(1, -2.8, 0.0, goalie=True),
            strat.RobotCase(2, 0.0, 0.0),
            strat.RobotCase(3, -1.0, 1.0),
        ),
        (strat.RobotCase(1, 2.8, 0.0, 3.1, goalie=True), strat.RobotCase(2, 1.0, -0.5, 3.1)),
    )
    s = strat.to_situation(c)
    maker = DecisionMaker(model=RANDOM)
    first = maker.decide(s)
    again = maker.decide(s, ball_velocity=Point(0.0, 0.0))
    cold = decide(s, model=RANDOM)
    np.testing.assert_allclose(again.value.own, cold.value.own, atol=1e-8)
    assert again.value.iterations <= first.value.iterations
    assert np.array_equal(first.kicks.q_us, cold.kicks.q_us)
    rolling = maker.decide(s, ball_velocity=Point(-1.0, 0.0))  # rolling towards our goal
    assert rolling.p_now != again.p_now
