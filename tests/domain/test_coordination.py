"""Coordinated positioning (issue 14): the assignment against brute force, agreement
without communication, permutation invariance, hysteresis, and eq. 19 with one robot."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS
from soccermdp.domain.coordination import (
    ATTACK,
    DEFEND,
    Assignment,
    CoordinationParams,
    assignment_cost,
    attack_split,
    attack_targets,
    coordinate,
    defence_targets,
    solve_assignment,
)
from soccermdp.domain.decision import Decision, decide
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.mdp import BallControlValue
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.domain.teams.mdp import MdpBrain
from soccermdp.domain.teams.registry import get_team
from soccermdp.errors import InputError
from tests.domain.skills.kinematic import perception
from tests.strategies import cost_matrices, squad_scenes

# The plain numpy references of the compiled attack map (coordination._attack_cells).


def attack_map(value: BallControlValue, opp_xy: np.ndarray, slack: float) -> np.ndarray:
    """S(i, j): the ball at cell (i, j) received by one of ours ``slack`` m away (module doc)."""
    g = value.grid
    if opp_xy.shape[0] == 0:
        return np.asarray(value.own, dtype=np.float64)
    dx = g.xs[:, None, None] - opp_xy[None, None, :, 0]
    dy = g.ys[None, :, None] - opp_xy[None, None, :, 1]
    e = np.sqrt((dx * dx + dy * dy).min(axis=2))
    s = e + slack
    p = np.divide(e, s, out=np.full_like(e, 0.5), where=s > 0.0)
    out: np.ndarray = p * value.own + (1.0 - p) * value.opp
    return out


def local_maxima(s: np.ndarray) -> np.ndarray:
    """Cells whose value no 8-neighbour exceeds (a plateau counts every cell), as a mask."""
    nx, ny = s.shape
    pad = np.full((nx + 2, ny + 2), -np.inf)
    pad[1:-1, 1:-1] = s
    out = np.ones(s.shape, dtype=bool)
    for di in (0, 1, 2):  # the eight shifted copies: eight array operations, no loop over cells
        for dj in (0, 1, 2):
            if di != 1 or dj != 1:
                out &= s >= pad[di : di + nx, dj : dj + ny]
    return out


SPL = PRESETS["spl2023"]
PAPER = PRESETS["spl2009"]
PARAMS = CoordinationParams()
HX, HY = 0.5 * SPL.field.length, 0.5 * SPL.field.width


def brute_force(cost: np.ndarray) -> tuple[float, tuple[int, ...]]:
    """The least total cost over every permutation, and the first permutation reaching it."""
    n = cost.shape[0]
    best = (math.inf, tuple(range(n)))
    for perm in itertools.permutations(range(n)):
        total = sum(float(cost[i, perm[i]]) for i in range(n))
        if total < best[0]:
            best = (total, perm)
    return best


@given(cost_matrices())
def test_the_assignment_is_the_brute_force_optimum(cost: np.ndarray) -> None:
    cols = solve_assignment(cost)
    assert sorted(cols.tolist()) == list(range(cost.shape[0]))  # a permutation
    total = float(cost[np.arange(cost.shape[0]), cols].sum())
    best, perm = brute_force(cost)
    assert total == pytest.approx(best, abs=1e-9)
    if sum(1 for p in itertools.permutations(range(cost.shape[0]))
           if abs(sum(cost[i, p[i]] for i in range(len(p))) - best) <= 1e-9) == 1:
        assert tuple(cols.tolist()) == perm  # a unique optimum is found exactly


def _plain_cost(xy: list[tuple[float, float]], speed: float, targets: np.ndarray,
                prev: list[tuple[float, float] | None]) -> np.ndarray:
    """The cost written out element by element, independently of the vectorised one."""
    out = np.empty((len(xy), targets.shape[0]))
    for i, (x, y) in enumerate(xy):
        for j, (tx, ty) in enumerate(targets.tolist()):
            out[i, j] = math.hypot(x - tx, y - ty) / speed
        p = prev[i]
        if p is not None:
            near = [math.hypot(p[0] - tx, p[1] - ty) for tx, ty in targets.tolist()]
            j = near.index(min(near))
            if near[j] <= PARAMS.hold_radius:
                out[i, j] -= PARAMS.hold_bonus
    return out


def _situation(ball: tuple[float, float], own: list[tuple[float, float]],
               opp: list[tuple[float, float]]) -> Situation:
    return Situation(
        SPL.field, SPL.decision, Point(*ball),
        (RobotState(1, Pose(-HX + 0.3, 0.0, 0.0), goalie=True),
         *(RobotState(k + 2, Pose(x, y, 0.0)) for k, (x, y) in enumerate(own))),
        (RobotState(1, Pose(HX - 0.3, 0.0, math.pi), goalie=True),
         *(RobotState(k + 2, Pose(x, y, math.pi)) for k, (x, y) in enumerate(opp))),
        SPL.robot_speed,
    )


def _coordinate(d: Decision, previous: Assignment | None = None,
                order: list[int] | None = None) -> Assignment:
    team = list(d.roles.positioning)
    if order is not None:
        team = [team[k] for k in order]
    return coordinate(
        d.situation.field, d.value, d.kicks, d.p_now, [r.id for r in team],
        np.array([(r.pose.x, r.pose.y) for r in team]), np.full(len(team), SPL.robot_speed),
        d.situation.opp_xy, previous, PARAMS,
    )


scenes = squad_scenes(HX, HY, 6, 6)


@settings(max_examples=30, deadline=None)
@given(scenes)
def test_the_team_assignment_is_the_brute_force_optimum_of_time_to_reach(scene) -> None:  # type: ignore[no-untyped-def]
    d = decide(_situation(*scene))
    a = _coordinate(d)
    team = sorted(d.roles.positioning, key=lambda r: r.id)
    assert a.ids == tuple(r.id for r in team)
    assert a.kinds.count(ATTACK) == a.n_attack == attack_split(d.p_now, len(team), None, PARAMS.count_margin)
    att = attack_targets(SPL.field, d.value, d.kicks.ball, d.situation.opp_xy, a.n_attack, PARAMS)
    dfn = defence_targets(SPL.field, d.kicks, len(team) - a.n_attack, PARAMS, None, att)
    targets = np.concatenate((att, dfn))
    cost = _plain_cost([(r.pose.x, r.pose.y) for r in team], SPL.robot_speed, targets, [None] * len(team))
    best, _ = brute_force(cost)
    got = sum(cost[i, j] for i, j in enumerate(
        int(np.flatnonzero((targets == a.targets[i]).all(axis=1))[0]) for i in range(len(team))
    ))
    assert got == pytest.approx(best, abs=1e-9)


@settings(max_examples=30, deadline=None)
@given(scenes, st.permutations(range(5)))
def test_the_order_robots_are_listed_in_does_not_change_who_goes_where(scene, order) -> None:  # type: ignore[no-untyped-def]
    d = decide(_situation(*scene))
    a, b = _coordinate(d), _coordinate(d, order=order)
    assert a.ids == b.ids
    np.testing.assert_array_equal(a.targets, b.targets)
    assert a.kinds == b.kinds


def _views(scene, number: int):  # type: ignore[no-untyped-def]
    ball, own, opp = scene
    mates = [(1, Pose(-HX + 0.3, 0.0, 0.0))]
    mates += [(k + 2, Pose(x, y, 0.0)) for k, (x, y) in enumerate(own)]
    opps = [(1, Pose(HX - 0.3, 0.0, math.pi))]
    opps += [(k + 2, Pose(x, y, math.pi)) for k, (x, y) in enumerate(opp)]
    me = next(p for n, p in mates if n == number)
    return perception(me, Point(*ball), [(n, p) for n, p in mates if n != number], opps, number=number)


@settings(max_examples=15, deadline=None)
@given(scenes)
def test_every_robot_computes_the_same_assignment_from_its_own_world_model(scene) -> None:  # type: ignore[no-untyped-def]
    make = get_team("mdp-coord").make
    seen: list[Assignment] = []
    targets: dict[int, Point] = {}
    for n in range(2, 8):
        brain = make(n, SPL, np.random.default_rng(n))
        assert isinstance(brain, MdpBrain)
        _, ann = brain.think(_views(scene, n))
        if ann.role == "P":
            assert brain.assignment is not None
            seen.append(brain.assignment)
            assert ann.positioning_target is not None
            targets[n] = ann.positioning_target
            assert ann.mode in (ATTACK, DEFEND)
    assert len(seen) == 5
    for a in seen[1:]:
        assert a.ids == seen[0].ids
        np.testing.assert_array_equal(a.targets, seen[0].targets)
        assert a.kinds == seen[0].kinds
    # each takes its own slot: five robots, five different targets
    for n, t in targets.items():
        slot = seen[0].slot(n)
        assert slot is not None
        assert slot[0] == t
    assert len({(t.x, t.y) for t in targets.values()}) == 5


@settings(max_examples=30, deadline=None)
@given(scenes, st.lists(st.tuples(st.floats(-0.05, 0.05), st.floats(-0.05, 0.05)), min_size=10, max_size=10))
def test_small_noise_keeps_every_slot(scene, noise) -> None:  # type: ignore[no-untyped-def]
    d = decide(_situation(*scene))
    first = _coordinate(d)
    n = len(first.ids)
    assume(min(math.dist(a, b) for a, b in itertools.combinations(first.targets.tolist(), 2)) > 0.2)
    xy = np.array([[r.pose.x, r.pose.y] for r in sorted(d.roles.positioning, key=lambda r: r.id)])
    jitter = np.array(noise[:n]) + xy
    moved_targets = first.targets[::-1] + np.array(noise[n : 2 * n])[::-1]  # shuffled and jittered
    speeds = np.full(n, SPL.robot_speed)
    cols = solve_assignment(assignment_cost(jitter, speeds, moved_targets, first.targets, PARAMS))
    again = moved_targets[cols]
    assert np.hypot(*(again - first.targets).T).max() <= 0.1  # every robot keeps its target


def test_without_hysteresis_noise_can_swap_two_robots() -> None:
    """The bonus is what holds the slot: two robots equally far from two targets swap under
    noise without it, and keep their slots with it."""
    targets = np.array([[0.0, 1.0], [0.0, -1.0]])
    before = np.array([[0.0, 0.01], [0.0, -0.01]])  # robot 0 nearer the top target
    after = np.array([[0.0, -0.01], [0.0, 0.01]])   # noise: now nearer the bottom one
    speeds = np.full(2, 0.2)
    none = np.full((2, 2), np.nan)
    assert solve_assignment(assignment_cost(before, speeds, targets, none, PARAMS)).tolist() == [0, 1]
    assert solve_assignment(assignment_cost(after, speeds, targets, none, PARAMS)).tolist() == [1, 0]
    held = assignment_cost(after, speeds, targets, targets, PARAMS)
    assert solve_assignment(held).tolist() == [0, 1]


@given(st.floats(0.0, 1.0), st.integers(1, 6), st.one_of(st.none(), st.integers(0, 6)))
def test_the_attack_count_is_p_now_n_rounded_held_within_the_margin(
    p: float, n: int, held: int | None
) -> None:
    k = attack_split(p, n, held, 0.25)
    assert 0 <= k <= n
    if held is not None and held <= n and abs(p * n - held) <= 0.75:
        assert k == held
    else:
        assert abs(k - p * n) <= 0.5 + 1e-12


@settings(max_examples=30, deadline=None)
@given(scenes, st.integers(1, 5))
def test_targets_are_apart_in_the_field_and_attack_ones_are_local_maxima_first(scene, k) -> None:  # type: ignore[no-untyped-def]
    d = decide(_situation(*scene))
    att = attack_targets(SPL.field, d.value, d.kicks.ball, d.situation.opp_xy, k, PARAMS)
    dfn = defence_targets(SPL.field, d.kicks, k, PARAMS)
    for t in (att, dfn):
        assert t.shape == (k, 2)
        assert (np.abs(t[:, 0]) <= HX - PARAMS.margin + 1e-12).all()
        assert (np.abs(t[:, 1]) <= HY - PARAMS.margin + 1e-12).all()
    gaps = [math.dist(a, b) for a, b in itertools.combinations(att.tolist(), 2)]
    assert all(g >= PARAMS.separation - 1e-12 for g in gaps)
    b = d.kicks.ball
    assert (np.hypot(att[:, 0] - b.x, att[:, 1] - b.y) >= PARAMS.ball_clearance - 1e-12).all()
    # the first attack target is the best local maximum of the map away from the ball, when
    # one is within the tolerance of the best cell there
    g = d.value.grid
    s = attack_map(d.value, d.situation.opp_xy, PARAMS.receive_slack)
    cx, cy = np.meshgrid(g.xs, g.ys, indexing="ij")
    inside = (np.abs(cx) <= HX - PARAMS.margin) & (np.abs(cy) <= HY - PARAMS.margin)
    ok = (np.hypot(cx - b.x, cy - b.y) >= PARAMS.ball_clearance) & inside
    if ok.any():
        good = local_maxima(s) & ok & (s >= s[ok].max() - PARAMS.tolerance)
        if good.any():
            i, j = (int(v) for v in np.argwhere(good & (s == s[good].max()))[0])
            assert (att[0, 0], att[0, 1]) == (g.xs[i], g.ys[j])


def test_local_maxima_brute_force() -> None:
    rng = np.random.default_rng(7)
    s = rng.integers(0, 4, size=(7, 5)).astype(float)
    mask = local_maxima(s)
    for i in range(7):
        for j in range(5):
            rows, cols = range(max(i - 1, 0), min(i + 2, 7)), range(max(j - 1, 0), min(j + 2, 5))
            nb = [s[a, b] for a in rows for b in cols]
            assert mask[i, j] == (s[i, j] >= max(nb))


def test_defence_covers_the_opponents_best_kick_towards_our_goal() -> None:
    own = [(-1.0, 1.0), (-2.0, -1.0), (0.0, -2.0), (1.0, 2.0), (2.0, 0.0), (-0.4, 0.4)]
    opp = [(0.9, 0.4), (-1.5, 1.5), (-2.5, -2.0), (1.5, -1.0), (3.0, 2.0), (2.0, -2.5)]
    d = decide(_situation((0.5, 0.3), own, opp))
    t = defence_targets(SPL.field, d.kicks, 1, PARAMS)[0]
    k = d.kicks.opponent_kick
    shot = k.outcome.value == -1
    threat = np.array([d.kicks.ball.x, d.kicks.ball.y]) if shot else np.array([k.target.x, k.target.y])
    want = threat + PARAMS.cover_fraction * (np.array([-HX, 0.0]) - threat)
    np.testing.assert_allclose(t, np.clip(want, [-HX + 0.3, -HY + 0.3], [HX - 0.3, HY - 0.3]))


@pytest.mark.parametrize("key", ["separation", "hold_bonus", "hold_radius", "count_margin"])
def test_bad_parameters_are_refused_by_name(key: str) -> None:
    with pytest.raises(InputError, match=key):
        CoordinationParams(**{key: -1.0})


# ------------------------------------------------------------------ one positioning robot: eq. 19


@settings(max_examples=25, deadline=None)
@given(squad_scenes(3.0, 2.0, 2, 2))
def test_with_one_positioning_robot_the_team_decides_as_mdp_aligned(scene) -> None:  # type: ignore[no-untyped-def]
    ball, own, opp = scene
    mates = [(1, Pose(-2.7, 0.0, 0.0))] + [(k + 2, Pose(x, y, 0.3)) for k, (x, y) in enumerate(own)]
    opps = [(1, Pose(2.7, 0.0, math.pi))] + [(k + 2, Pose(x, y, -3.0)) for k, (x, y) in enumerate(opp)]
    coord, aligned = get_team("mdp-coord").make, get_team("mdp-aligned").make
    for n, me in mates:
        a, b = coord(n, PAPER, np.random.default_rng(0)), aligned(n, PAPER, np.random.default_rng(0))
        for step in range(3):  # a few cycles: the brains keep state (commitment, assignment)
            at = Point(ball[0] + 0.01 * step, ball[1])
            view = perception(me, at, [m for m in mates if m[0] != n], opps, number=n, time=0.1 * step)
            (ca, aa), (cb, ab) = a.think(view), b.think(view)
            assert ca == cb
            assert (aa.role, aa.positioning_target, aa.mode, aa.chosen_kick, aa.opponent_kick) == (
                ab.role, ab.positioning_target, ab.mode, ab.chosen_kick, ab.opponent_kick)


@settings(max_examples=50, deadline=None)
@given(scenes, st.lists(st.tuples(st.floats(-0.01, 0.01), st.floats(-0.01, 0.01)), min_size=6, max_size=6))
def test_a_cycle_later_under_small_noise_every_robot_keeps_its_slot(scene, noise) -> None:  # type: ignore[no-untyped-def]
    """The whole pipeline (targets held while nearly as good, the bonus, the smoothed count)
    with our robots' positions jittered by 1 cm: when the targets persist (each within the hold
    radius of one before), every robot keeps its own.  (A target may rightly go: a threat that
    vanishes, a value crossing the tolerance; the match measurements count how often.)"""
    ball, own, opp = scene
    d1 = decide(_situation(ball, own, opp))
    moved = [(x + dx, y + dy) for (x, y), (dx, dy) in zip(own, noise, strict=True)]
    d2 = decide(_situation(ball, moved, opp))
    assume({r.id for r in d1.roles.positioning} == {r.id for r in d2.roles.positioning})
    first = _coordinate(d1)
    second = _coordinate(d2, previous=first)
    assert second.n_attack == first.n_attack
    near = np.hypot(first.targets[:, None, 0] - second.targets[None, :, 0],
                    first.targets[:, None, 1] - second.targets[None, :, 1]).min(axis=1)
    assume((near <= PARAMS.hold_radius).all())
    assert second.kinds == first.kinds
    assert np.hypot(*(second.targets - first.targets).T).max() <= PARAMS.hold_radius


@settings(max_examples=30, deadline=None)
@given(scenes)
def test_the_compiled_attack_cells_are_the_numpy_map_and_maxima(scene) -> None:  # type: ignore[no-untyped-def]
    from soccermdp.domain.coordination import _attack_cells

    d = decide(_situation(*scene))
    g, b = d.value.grid, d.kicks.ball
    xy, flat, maxima, ok = _attack_cells(d.value.own, d.value.opp, g.xs, g.ys, d.situation.opp_xy, 0.5,
                                         b.x, b.y, 1.0, HX - 0.3, HY - 0.3)
    s = attack_map(d.value, d.situation.opp_xy, 0.5)
    np.testing.assert_allclose(flat, s.reshape(-1), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(maxima, local_maxima(flat.reshape(s.shape)).reshape(-1))
    cx, cy = np.meshgrid(g.xs, g.ys, indexing="ij")
    np.testing.assert_array_equal(xy, np.column_stack((cx.reshape(-1), cy.reshape(-1))))
    want = (np.hypot(cx - b.x, cy - b.y) >= 1.0) & (np.abs(cx) <= HX - 0.3) & (np.abs(cy) <= HY - 0.3)
    np.testing.assert_array_equal(ok, want.reshape(-1))


@settings(max_examples=30, deadline=None)
@given(scenes)
def test_the_compiled_cover_points_are_the_numpy_ones(scene) -> None:  # type: ignore[no-untyped-def]
    from soccermdp.domain.coordination import _cover_points
    from soccermdp.domain.kicking import Outcome

    d = decide(_situation(*scene))
    k, b = d.kicks, d.kicks.ball
    cover, usable, far = _cover_points(k.targets, k.outcomes, b.x, b.y, -HX, 0.35, HX - 0.3, HY - 0.3, 1.0)
    shot = k.outcomes == Outcome.GOAL_AGAINST.value
    threat = k.targets.copy()
    threat[shot] = (b.x, b.y)
    want = threat + 0.35 * (np.array([-HX, 0.0]) - threat)
    want = np.column_stack((np.clip(want[:, 0], -HX + 0.3, HX - 0.3),
                            np.clip(want[:, 1], -HY + 0.3, HY - 0.3)))
    np.testing.assert_array_equal(cover, want)
    np.testing.assert_array_equal(usable, shot | (k.outcomes == Outcome.FIELD.value))
    np.testing.assert_array_equal(far, np.hypot(want[:, 0] - b.x, want[:, 1] - b.y) >= 1.0)


@settings(max_examples=50, deadline=None)
@given(st.integers(1, 5), st.integers(1, 6), st.data())
def test_the_cost_is_the_plain_one(n: int, m: int, data: st.DataObject) -> None:
    pt = st.tuples(st.floats(-4.0, 4.0), st.floats(-3.0, 3.0))
    xy = data.draw(st.lists(pt, min_size=n, max_size=n))
    targets = np.array(data.draw(st.lists(pt, min_size=m, max_size=m)))
    prev = data.draw(st.lists(st.one_of(st.none(), pt), min_size=n, max_size=n))
    previous = np.array([(math.nan, math.nan) if p is None else p for p in prev])
    got = assignment_cost(np.array(xy), np.full(n, SPL.robot_speed), targets, previous, PARAMS)
    np.testing.assert_allclose(got, _plain_cost(xy, SPL.robot_speed, targets, prev), rtol=0, atol=1e-12)


@settings(max_examples=20, deadline=None)
@given(scenes)
def test_attack_reach_keeps_attack_targets_near_the_ball(scene) -> None:  # type: ignore[no-untyped-def]
    d = decide(_situation(*scene))
    near = CoordinationParams(attack_reach=3.0, separation=0.5)
    att = attack_targets(SPL.field, d.value, d.kicks.ball, d.situation.opp_xy, 3, near)
    b = d.kicks.ball
    assert (np.hypot(att[:, 0] - b.x, att[:, 1] - b.y) <= 3.0 + 1e-12).all()
    with pytest.raises(InputError, match="attack_reach"):
        CoordinationParams(attack_reach=0.0)
