"""The positioning decision (eq. 19) against the reference's Q(m).

* Exact: the chosen target is a candidate of ``candidates(...)`` and no candidate
  has a larger reference Q (to 1e-9); the reported q is the reference Q there.
* Near-optimal: against a dense brute-force search of the reach disk (a square
  lattice of spacing rho / 20 plus 720 points on the rim, all inside the field).
  The candidate set is a discretisation (12 rings, 96 points on the rim, 33 on a
  segment), so it may miss a little of what moving can gain, and how much scales
  with that gain: the tolerance is 5 % of the dense search's gain over staying
  put (plus 1e-9).  In 400 random situations the largest loss was 1.7 % of the
  gain (1.5e-4 absolute), while the median gain is ~1e-3 and the 90th
  percentile ~0.1, so the test still sees a candidate set that misses the rim,
  the segment or the targets.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import example, given, settings

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.decision import Decision, decide
from soccermdp.domain.frame import Point
from soccermdp.domain.positioning import SEGMENT_SAMPLES, candidates, support_kicks
from tests import strategies as strat
from tests.domain import reference as ref

EXACT = 1e-9
DENSE_SHARE = 0.05
SPL = strat.FieldCase(6.0, 4.0, 1.4)


def reference_q(c: strat.Case, d: Decision, r: ref.Decision, rid: int, m: tuple[float, float]) -> float:
    """The reference's Q(m) for the kicks soccermdp chose (the choice itself is tested elsewhere)."""
    own = strat.ref_robots(c.own)
    mover = next(x for x in own if x.id == rid)
    best, theirs = r.kicks[d.kicks.best], r.kicks[d.kicks.worst]
    return ref.q_position(r.grid, r.value, mover, m, own, strat.ref_robots(c.opp), r.p_now, best, theirs)


def decided(c: strat.Case) -> tuple[Decision, ref.Decision]:
    d = decide(strat.to_situation(c))
    r = strat.to_reference(c, ref.Value(np.array(d.value.own), np.array(d.value.opp), 0, 0.0))
    return d, r


def robot(c: strat.Case, rid: int) -> strat.RobotCase:
    return next(x for x in c.own if x.id == rid)


def dense_disk(
    f: strat.FieldCase, centre: tuple[float, float], rho: float, n: int = 20
) -> list[tuple[float, float]]:
    pts = [
        (centre[0] + a * rho / n, centre[1] + b * rho / n)
        for a in range(-n, n + 1)
        for b in range(-n, n + 1)
        if a * a + b * b <= n * n
    ]
    pts += [
        (centre[0] + rho * math.cos(t), centre[1] + rho * math.sin(t))
        for t in np.linspace(0, 2 * math.pi, 720)
    ]
    return [p for p in pts if abs(p[0]) <= f.length / 2 and abs(p[1]) <= f.width / 2]


def check_exact(c: strat.Case) -> None:
    d, r = decided(c)
    f = strat.field_spec(c.field)
    assert d.p_now == pytest.approx(r.p_now, abs=1e-15)
    for rid, choice in d.positioning.items():
        me = robot(c, rid)
        cand = candidates(
            f, Point(me.x, me.y), choice.reach, d.kicks.best_kick.target, d.kicks.opponent_kick.target
        )
        qs = [reference_q(c, d, r, rid, (float(x), float(y))) for x, y in cand]
        t = (choice.target.x, choice.target.y)
        assert np.any(np.all(cand == np.array(t), axis=1)), "the target is not a candidate"
        q_t = reference_q(c, d, r, rid, t)
        assert choice.q == pytest.approx(q_t, abs=EXACT)
        assert q_t >= max(qs) - EXACT
        bx, by = d.kicks.best_kick.target.x, d.kicks.best_kick.target.y
        ox, oy = d.kicks.opponent_kick.target.x, d.kicks.opponent_kick.target.y
        nearer_max = math.hypot(t[0] - bx, t[1] - by) < math.hypot(t[0] - ox, t[1] - oy)
        assert choice.mode == ("attack" if nearer_max else "defend")


@settings(max_examples=50, deadline=None)
@given(strat.situations(min_own=3))
def test_choice_is_optimal_among_the_candidates(c: strat.Case) -> None:
    check_exact(c)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize(("f", "cell"), [(SPL, 0.5), (SPL, 0.37), (strat.FieldCase(9.0, 6.0, 1.5), 0.75)])
def test_choice_is_optimal_among_the_candidates_on_fixed_fields(
    f: strat.FieldCase, cell: float, seed: int
) -> None:
    rng = np.random.default_rng(seed)
    hx, hy = f.length / 2, f.width / 2

    def place(rid: int, goalie: bool = False) -> strat.RobotCase:
        return strat.RobotCase(rid, float(rng.uniform(-hx, hx)), float(rng.uniform(-hy, hy)), goalie=goalie)

    own = (place(1, True), place(2), place(3), place(4))
    opp = (place(1, True), place(2), place(3))
    ball = (float(rng.uniform(-hx, hx)), float(rng.uniform(-hy, hy)))
    params = strat.ParamsCase(cell, 0.9, (0.75, 1.5, 2.25, 3.0), 24, float(rng.choice([0.0, 0.5])))
    check_exact(strat.Case(f, params, ball, own, opp))


@settings(max_examples=20, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8, min_own=3, max_own=3))
def test_choice_is_near_optimal_over_the_whole_reach_disk(c: strat.Case) -> None:
    d, r = decided(c)
    for rid, choice in d.positioning.items():
        me = robot(c, rid)
        pts = dense_disk(c.field, (me.x, me.y), choice.reach)
        if not pts:
            continue
        best = max(reference_q(c, d, r, rid, p) for p in pts)
        stay = reference_q(c, d, r, rid, (me.x, me.y))
        assert choice.q >= stay - EXACT  # staying put is always a candidate
        assert choice.q >= best - DENSE_SHARE * max(best - stay, 0.0) - EXACT


def test_dense_search_has_teeth() -> None:
    """In this situation moving gains a lot, so a choice that stayed put would fail the dense test."""
    own = (
        strat.RobotCase(1, -2.8, 0.0, goalie=True),
        strat.RobotCase(2, 0.3, -0.4),
        strat.RobotCase(3, -0.5, 1.2),
    )
    opp = (
        strat.RobotCase(1, 2.8, 0.0, goalie=True),
        strat.RobotCase(2, 0.4, 0.5),
        strat.RobotCase(3, 1.5, 1.0),
    )
    c = strat.Case(SPL, strat.ParamsCase(0.5, 0.9, (0.75, 1.5), 24), (0.0, 0.0), own, opp)
    d, r = decided(c)
    choice = d.positioning[3]
    stay = reference_q(c, d, r, 3, (-0.5, 1.2))
    best = max(reference_q(c, d, r, 3, p) for p in dense_disk(SPL, (-0.5, 1.2), choice.reach))
    assert best - stay > 1e-2
    assert choice.q >= best - DENSE_SHARE * (best - stay) - EXACT


@settings(max_examples=30, deadline=None)
@given(strat.situations(max_nx=8, max_ny=6, min_own=3))
def test_q_of_staying_put_is_the_p_now_mixture_of_the_two_kicks(c: strat.Case) -> None:
    """With m the current position nothing moved: Q = p_now Q_max + (1 - p_now) Q_min <= the choice."""
    d = decide(strat.to_situation(c))
    stay = d.p_now * d.kicks.best_kick.q + (1 - d.p_now) * d.kicks.opponent_kick.q
    for choice in d.positioning.values():
        assert choice.q >= stay - EXACT


@settings(max_examples=30, deadline=None)
@given(strat.situations(max_nx=8, max_ny=6, min_own=3))
def test_candidates_lie_in_the_reach_disk_and_on_the_field(c: strat.Case) -> None:
    d = decide(strat.to_situation(c))
    f = strat.field_spec(c.field)
    for rid, choice in d.positioning.items():
        me = robot(c, rid)
        cand = candidates(
            f, Point(me.x, me.y), choice.reach, d.kicks.best_kick.target, d.kicks.opponent_kick.target
        )
        assert (cand[0, 0], cand[0, 1]) == (me.x, me.y)  # the current position, even off the field
        rest = cand[1:]
        assert np.all(np.abs(rest[:, 0]) <= f.half_length)
        assert np.all(np.abs(rest[:, 1]) <= f.half_width)
        assert np.all(np.hypot(rest[:, 0] - me.x, rest[:, 1] - me.y) <= choice.reach * (1 + 1e-9))
        assert choice.candidates == cand.shape[0]
        t = choice.target
        assert (t.x, t.y) == (me.x, me.y) or (
            f.contains(t.x, t.y) and math.hypot(t.x - me.x, t.y - me.y) <= choice.reach * (1 + 1e-9)
        )


def test_candidates_fill_the_disk_inside_the_field() -> None:
    f = FieldSpec(6.0, 4.0, 1.4)
    cand = candidates(f, Point(0.0, 0.0), 1.0, Point(2.0, 0.0), Point(-2.0, 0.5))
    assert cand.shape[0] == 1 + 8 * (12 * 13 // 2) + SEGMENT_SAMPLES  # nothing cut off
    rim = np.hypot(cand[:, 0], cand[:, 1])
    assert np.sum(np.isclose(rim, 1.0)) >= 96
    assert [2.0 - 1.0, 0.0] in cand[:, :].round(12).tolist()  # the disk's point nearest x_max
    near = candidates(f, Point(2.9, 1.9), 1.0, Point(2.0, 0.0), Point(-2.0, 0.5))
    assert np.all(np.abs(near[:, 0]) <= 3.0)
    assert np.all(np.abs(near[:, 1]) <= 2.0)
    assert near.shape[0] < cand.shape[0]


def test_robot_with_nothing_to_gain_stays_put() -> None:
    """Both kicks score (x_max a goal, x_min an own goal): Q(m) is the same everywhere."""
    own = (
        strat.RobotCase(1, -2.8, 0.0, goalie=True),
        strat.RobotCase(2, 0.0, 0.0),
        strat.RobotCase(3, -1.7, 1.3),
    )
    opp = (strat.RobotCase(1, 2.8, 0.0, goalie=True), strat.RobotCase(2, 0.1, 0.1))
    c = strat.Case(SPL, strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24, 0.4), (0.0, 0.0), own, opp)
    d, r = decided(c)
    assert (r.best.outcome, r.theirs.outcome) == ("goal", "own_goal")
    choice = d.positioning[3]
    assert choice.reach == pytest.approx(0.4)
    assert (choice.target.x, choice.target.y) == (-1.7, 1.3)
    assert choice.q == pytest.approx(r.p_now * 1.0 + (1 - r.p_now) * -1.0, abs=1e-12)


def test_robot_stands_on_x_max_when_x_min_is_fixed_and_x_max_in_reach() -> None:
    """x_min is an own goal (Q = -1 whatever m), x_max lies in the field within reach: on x_max,
    p_own there is 1, and any other m gives less (V0 > V1 there), so the robot goes to x_max."""
    own = (
        strat.RobotCase(1, -2.9, 1.5, goalie=True),
        strat.RobotCase(2, -2.4, 0.0),
        strat.RobotCase(3, -1.5, 0.8),
    )
    opp = (strat.RobotCase(1, 2.8, 0.0, goalie=True), strat.RobotCase(2, -2.0, 0.3))
    c = strat.Case(SPL, strat.ParamsCase(0.5, 0.9, (0.75,), 8, 2.0), (-2.5, 0.0), own, opp)
    d, r = decided(c)
    x_max, x_min = r.kicks[d.kicks.best], r.kicks[d.kicks.worst]
    assert (x_max.outcome, x_min.outcome) == ("field", "own_goal")
    choice = d.positioning[3]
    assert math.hypot(x_max.target[0] + 1.5, x_max.target[1] - 0.8) <= choice.reach
    assert r.value.own[r.grid.nx // 4, r.grid.ny // 2] > r.value.opp[r.grid.nx // 4, r.grid.ny // 2]
    assert (choice.target.x, choice.target.y) == pytest.approx(x_max.target, abs=1e-12)
    assert choice.mode == "attack"


def test_a_robot_off_the_edge_finds_the_corner_of_its_clipped_disk() -> None:
    """Regression: off the field (y > W/2) the reachable part of the disk is clipped by the
    side line; the lattice covered its corners sparsely and missed the best place, found
    by the dense search at the end of the chord (Hypothesis found this case)."""
    f = strat.FieldCase(4.640625, 3.375, 1.6875)
    params = strat.ParamsCase(0.5625, 0.9, (1.16015625, 1.740234375, 2.3203125), 5, 0.0)
    own = (
        strat.RobotCase(0, 0.0, 0.0, penalised=True),
        strat.RobotCase(1, 2.0, 1.9375),
        strat.RobotCase(2, -0.5, 0.75),
    )
    c = strat.Case(f, params, (-0.375, 0.0), own, (strat.RobotCase(0, 1.0, 0.0),))
    d, r = decided(c)
    choice = d.positioning[1]
    pts = dense_disk(c.field, (2.0, 1.9375), choice.reach)
    best = max(reference_q(c, d, r, 1, p) for p in pts)
    stay = reference_q(c, d, r, 1, (2.0, 1.9375))
    assert best - stay > 1e-4  # moving pays, a little
    assert choice.q >= best - DENSE_SHARE * (best - stay) - EXACT
    assert choice.target.y == f.width / 2  # on the side line, where the disk's rim crosses it


def _support_refs(r: ref.Decision) -> tuple[ref.KickRef, ref.KickRef] | None:
    """Plainly: when neither extreme kick lands in the field, the best in-field kick of each side."""
    if r.best.outcome == "field" or r.theirs.outcome == "field":
        return None
    inside = [k for k in r.kicks if k.outcome == "field"]
    if not inside:
        return None
    return ref.pick(inside, ours=True), ref.pick(inside, ours=False)


def check_support(c: strat.Case) -> bool:
    """With support_when_flat, the choice is eq. 19's optimum for the support kicks; True if used."""
    s = strat.to_situation(c)
    d = decide(replace(s, params=replace(s.params, support_when_flat=True)))
    plain = decide(s)
    r = strat.to_reference(c, ref.Value(np.array(d.value.own), np.array(d.value.opp), 0, 0.0))
    kicks = _support_refs(r)
    if kicks is None:
        assert d.positioning == plain.positioning  # nothing flat: MODEL.md's choice
        return False
    # The decision's support kicks are the reference's up to a tie within rounding: mirror kicks
    # (ball on the x axis, every robot on it) tie exactly in exact arithmetic, and the reference's
    # interpolation may round one of them 1 ulp lower, which flips an exact-equality tie-break.
    chosen = support_kicks(d.kicks)
    assert chosen is not None
    best, theirs = r.kicks[chosen[0]], r.kicks[chosen[1]]
    assert best.outcome == "field"
    assert best.q_us >= kicks[0].q_us - EXACT
    assert theirs.outcome == "field"
    assert theirs.q_them <= kicks[1].q_them + EXACT
    f = strat.field_spec(c.field)
    own, opp = strat.ref_robots(c.own), strat.ref_robots(c.opp)
    for rid, choice in d.positioning.items():
        me = robot(c, rid)
        mover = next(x for x in own if x.id == rid)
        cand = candidates(f, Point(me.x, me.y), choice.reach, Point(*best.target), Point(*theirs.target))
        qs = [ref.q_position(r.grid, r.value, mover, (float(x), float(y)), own, opp, r.p_now, best, theirs)
              for x, y in cand]
        t = (choice.target.x, choice.target.y)
        q_t = ref.q_position(r.grid, r.value, mover, t, own, opp, r.p_now, best, theirs)
        assert choice.q == pytest.approx(q_t, abs=EXACT)
        assert q_t >= max(qs) - EXACT
    return True


def _stacked(ball: tuple[float, float], field: strat.FieldCase, params: strat.ParamsCase) -> strat.Case:
    """The session-7 flakes (``--hypothesis-seed=20261221``): robots 0 and 1 penalised, 2 and 3
    and the one opponent all on the centre spot."""
    on = strat.RobotCase
    own = (on(0, 0.0, 0.0, penalised=True), on(1, 0.0, 0.0, penalised=True), on(2, 0.0, 0.0), on(3, 0.0, 0.0))
    return strat.Case(field, params, ball, own, (on(0, 0.0, 0.0),))


@settings(max_examples=60, deadline=None)
@given(strat.situations(min_own=3))
@example(_stacked((0.5, 0.0), strat.FieldCase(5.0, 4.2, 2.1), strat.ParamsCase(1.0, 0.9, (3.15,), 12, 0.0)))
@example(_stacked((0.0, 0.25), strat.FieldCase(5.0, 4.0, 2.0), strat.ParamsCase(1.0, 0.9, (1.5, 3.0), 8, 0)))
def test_support_positioning_is_eq19_for_the_best_in_field_kicks(c: strat.Case) -> None:
    check_support(c)


def test_a_robot_with_nothing_to_gain_supports_the_best_in_field_kick() -> None:
    """As in test_robot_with_nothing_to_gain_stays_put both best kicks score (a goal, an own
    goal), but the race to the ball is open (p_now = 0.5) and robot 3 can reach the in-field
    targets before the kicker: with support it moves to cover them."""
    own = (
        strat.RobotCase(1, -2.8, 0.0, goalie=True),
        strat.RobotCase(2, -0.3, 0.0),
        strat.RobotCase(3, -0.6, 1.0),
    )
    opp = (strat.RobotCase(1, 2.8, 0.0, goalie=True), strat.RobotCase(2, 0.3, 0.0))
    c = strat.Case(SPL, strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24, 1.0), (0.0, 0.0), own, opp)
    assert check_support(c)
    s = strat.to_situation(c)
    stays = decide(s).positioning[3]
    assert (stays.target.x, stays.target.y) == (-0.6, 1.0)
    moved = decide(replace(s, params=replace(s.params, support_when_flat=True))).positioning[3]
    assert (moved.target.x, moved.target.y) != (-0.6, 1.0)
