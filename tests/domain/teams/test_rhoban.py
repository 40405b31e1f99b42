"""The rhoban team: the kick value iteration, the online kick choice, the captain, the goalie."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation
from soccermdp.domain.teams.rhoban import (
    DEFAULT_RHOBAN,
    KickModel,
    KickTable,
    Target,
    align_ball_pos,
    best_online,
    bound_position,
    handler_of,
    kick_table,
    kick_template,
    make_rhoban,
    online_scores,
    outcomes,
    place,
    segment_hits_discs,
    solve_table,
    target_positions,
    walk_from,
)
from tests.domain.skills.kinematic import perception
from tests.domain.teams.scenes import team_thinks
from tests.domain.teams.test_pool_matches import finite_command

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]
#: a small field and a coarse kick model, so the plain references below run quickly
TINY = FieldSpec(2.4, 1.6, 0.8, centre_circle_radius=0.3)
TINY_KICKS = (0.6, 1.2)
COARSE = KickModel(quadrature=3)
P = DEFAULT_RHOBAN


def _ball(data: st.DataObject, field: FieldSpec) -> Point:
    hx, hy = field.half_length, field.half_width
    return Point(*data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy))))


# ---------------------------------------------------------------------------------------------
# plain references: Rhoban's loops, written out


def ref_template(
    length: float, orientation: float, acc: float, model: KickModel
) -> dict[tuple[int, int], float]:
    z, w = np.polynomial.hermite_e.hermegauss(model.quadrature)
    w = w / w.sum()
    out: dict[tuple[int, int], float] = {}
    for i in range(len(z)):
        for j in range(len(z)):
            a = orientation + model.angle_sigma * z[i]
            d = max(0.0, length * (1.0 + model.strength_sigma * z[j]))
            key = (round(d * math.cos(a) / acc), round(d * math.sin(a) / acc))
            out[key] = out.get(key, 0.0) + w[i] * w[j]
    return out


def ref_outcome(
    field: FieldSpec, acc: float, x: int, y: int, dx: int, dy: int, nx: int, ny: int
) -> str | int:
    """``generateModels`` for one cell and offset: a flat target cell, "goal" or "fail"."""
    tx, ty = x + dx, y + dy
    if 0 <= tx < nx and 0 <= ty < ny:
        return tx * ny + ty
    kx, ky, X, Y = tx * acc, ty * acc, x * acc, y * acc
    if kx > field.length + 1e-9:
        y_int = Y + (field.length - X) * (ky - Y) / (kx - X) - field.width / 2
        if abs(y_int) < field.goal_width * 0.95 / 2:
            return "goal"
    return "fail"


def ref_values(field: FieldSpec, kicks: tuple[float, ...], model: KickModel) -> np.ndarray:
    """``KickValueIteration::iterate`` in place (Gauss-Seidel), until nothing rises."""
    acc = P.accuracy
    nx, ny = 1 + round(field.length / acc), 1 + round(field.width / acc)
    classic = max(kicks)
    lengths = (classic, classic / 2.0)
    temps = [[ref_template(L, (a if a <= 36 else a - 72) * (2 * math.pi / 72), acc, model) for a in range(72)]
             for L in lengths]
    v = [[-1000.0] * ny for _ in range(nx)]
    for _ in range(400):
        changed = False
        for x in range(nx):
            for y in range(ny):
                best = -5000.0
                for kick in temps:
                    for tpl in kick:
                        s = 0.0
                        for (dx, dy), p in tpl.items():
                            o = ref_outcome(field, acc, x, y, dx, dy, nx, ny)
                            if o == "goal":
                                s += p * 0.0
                            elif o == "fail":
                                s += p * -200.0
                            else:
                                assert isinstance(o, int)
                                d = acc * math.hypot(dx, dy)
                                s += p * (-(5.0 + d / 0.15) + v[o // ny][o % ny])
                        best = max(best, s)
                if best > v[x][y] + 1e-9:
                    v[x][y] = best
                    changed = True
        if not changed:
            break
    return np.array(v)


def ref_seg_disc(a: tuple[float, float], b: tuple[float, float], c: tuple[float, float], r: float) -> bool:
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    n2 = dx * dx + dy * dy
    t = 0.0 if n2 == 0 else max(0.0, min(1.0, ((c[0] - ax) * dx + (c[1] - ay) * dy) / n2))
    return math.hypot(ax + t * dx - c[0], ay + t * dy - c[1]) <= r


# ---------------------------------------------------------------------------------------------
# the table


@settings(max_examples=25, deadline=None)
@given(st.floats(0.3, 4.5), st.floats(0.0, 2 * math.pi), st.sampled_from([0.1, 0.2]))
def test_kick_template_is_the_rounded_kick_noise(length: float, orientation: float, acc: float) -> None:
    keys, probs = kick_template(length, np.array([orientation]), acc)
    got = {(int(k[0]), int(k[1])): float(probs[0, i]) for i, k in enumerate(keys) if probs[0, i] > 0}
    want = ref_template(length, orientation, acc, KickModel())
    assert got.keys() == want.keys()
    for k, p in want.items():
        assert math.isclose(got[k], p, abs_tol=1e-12)
    assert math.isclose(sum(got.values()), 1.0, abs_tol=1e-12)


@settings(max_examples=100, deadline=None)
@given(
    st.sampled_from([*FIELDS, TINY]), st.data(), st.integers(-25, 25), st.integers(-25, 25).filter(bool)
)
def test_outcomes_are_rhobans_generate_models(
    field: FieldSpec, data: st.DataObject, dx: int, dy: int
) -> None:
    acc = 0.2
    nx, ny = 1 + round(field.length / acc), 1 + round(field.width / acc)
    x, y = data.draw(st.integers(0, nx - 1)), data.draw(st.integers(0, ny - 1))
    flat, goal, fail = outcomes(field, acc, 0.95, nx, ny, np.array([x]), np.array([y]), np.array([[dx, dy]]))
    want = ref_outcome(field, acc, x, y, dx, dy, nx, ny)
    if want == "goal":
        assert bool(goal[0, 0])
        assert not bool(fail[0, 0])
        assert flat[0, 0] == -1
    elif want == "fail":
        assert bool(fail[0, 0])
        assert not bool(goal[0, 0])
        assert flat[0, 0] == -1
    else:
        assert flat[0, 0] == want
        assert not goal[0, 0]
        assert not fail[0, 0]


def test_the_value_iteration_matches_rhobans_loops_on_a_small_field() -> None:
    table = solve_table(TINY, TINY_KICKS, P, COARSE)
    want = ref_values(TINY, TINY_KICKS, COARSE)
    assert table.values.shape == want.shape
    np.testing.assert_allclose(table.values, want, atol=1e-6)


def test_the_table_on_our_fields_leads_to_their_goal() -> None:
    for name in ("spl2009", "spl2023"):
        preset = PRESETS[name]
        f = preset.field
        table = kick_table(f, preset.decision.kicks)
        v = table.values
        # further from their goal is worth less (along the middle line)
        mid = table.ny // 2
        assert np.all(np.diff(v[:, mid])[: table.nx // 2] > 0.0)
        # in front of their goal a kick scores: the value is the walk-free 0 (or close)
        ix, iy = table.cell_of(Point(f.half_length - 0.6, 0.0))
        assert v[ix, iy] > -1.0
        # from the centre spot the offline best kick goes forwards
        act = table.table_action(Point(0.0, 0.0))
        assert math.cos(act.orientation) > 0.9
        # symmetric about the x axis
        np.testing.assert_allclose(v, v[:, ::-1], atol=1e-9)  # up to summation order


def test_the_table_is_cached_per_field_and_kick_set() -> None:
    p = PRESETS["spl2009"]
    assert kick_table(p.field, p.decision.kicks) is kick_table(p.field, p.decision.kicks)


# ---------------------------------------------------------------------------------------------
# the online choice


@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=1, max_size=6),
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=0, max_size=5),
    st.floats(0.05, 0.5),
)
def test_segment_disc_hits_match_the_scalar_distance(
    segs: list[tuple[float, float]], discs: list[tuple[float, float]], r: float
) -> None:
    a = np.array(segs)
    b = a[::-1].copy()
    c = np.array(discs, dtype=np.float64).reshape(-1, 2)
    got = segment_hits_discs(a, b, c, r)
    want = [any(ref_seg_disc(tuple(a[i]), tuple(b[i]), tuple(cc), r) for cc in c) for i in range(len(a))]
    assert got.tolist() == want


@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=1, max_size=5),
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=0, max_size=4),
    st.floats(0.5, 3.0),  # our distance to the ball + 0.5 m
)
def test_walk_from_is_the_nearest_walked_team_mate(
    targets: list[tuple[float, float]], mates: list[tuple[float, float]], walk: float
) -> None:
    start = np.array([0.1, -0.2])
    to = np.array(targets)
    got = walk_from(start, to, np.array(mates, dtype=np.float64).reshape(-1, 2), walk)
    for i, (tx, ty) in enumerate(targets):
        best = (0.1, -0.2)
        for mx, my in mates:  # MCKickController's loop
            d = math.hypot(tx - mx, ty - my)
            pos = (tx, ty) if d < walk else (mx + (tx - mx) * walk / d, my + (ty - my) * walk / d)
            if math.hypot(pos[0] - tx, pos[1] - ty) < math.hypot(best[0] - tx, best[1] - ty):
                best = pos
        assert math.isclose(got[i, 0], best[0], abs_tol=1e-9)
        assert math.isclose(got[i, 1], best[1], abs_tol=1e-9)


def ref_online(
    table: KickTable, ball: Point, me: Point, mates: np.ndarray, opps: np.ndarray, can_score: bool,
    allow_small: bool,
) -> np.ndarray:
    """MCKickController's bestAction, one possibility at a time (scores per kick and direction)."""
    f, acc = table.field, table.accuracy
    ix, iy = table.cell_of(ball)
    fx, fy = ix * acc - f.length / 2, iy * acc - f.width / 2
    walk = math.hypot(me.x - ball.x, me.y - ball.y) + 0.5
    out = np.full((2, 72), -np.inf)
    r0 = P.opponent_radius
    for k in range(2 if allow_small else 1):
        keys, probs = table.offsets[k], table.probs[k].toarray()
        for a in range(72):
            s = 0.0
            for u, (dx, dy) in enumerate(keys.tolist()):
                p = probs[a, u]
                if p == 0:
                    continue
                o = ref_outcome(f, acc, ix, iy, dx, dy, table.nx, table.ny)
                if o == "fail":
                    s += p * -200.0
                    continue
                if o == "goal":
                    th = math.atan2(dy, dx) % (2 * math.pi)
                    th = math.floor(th / math.radians(5) + 1e-12) * math.radians(5)
                    to = (fx + table.lengths[k] * math.cos(th), fy + table.lengths[k] * math.sin(th))
                else:
                    to = (fx + acc * dx, fy + acc * dy)
                pen = -60.0 if (o == "goal" and not can_score) else 0.0
                for ox, oy in opps:
                    rel = (ox - fx, oy - fy)
                    n = math.hypot(*rel)
                    if n < 2 * r0:
                        rel = (rel[0] * 2 * r0 / n, rel[1] * 2 * r0 / n)
                    if ref_seg_disc((fx, fy), to, (fx + rel[0], fy + rel[1]), r0):
                        pen = -30.0 if o == "goal" else -60.0
                        break
                frm = (fx, fy)
                for mx, my in mates:
                    d = math.hypot(to[0] - mx, to[1] - my)
                    pos = to if d < walk else (mx + (to[0] - mx) * walk / d, my + (to[1] - my) * walk / d)
                    nearer = math.hypot(pos[0] - to[0], pos[1] - to[1])
                    if nearer < math.hypot(frm[0] - to[0], frm[1] - to[1]):
                        frm = pos
                if o == "goal":
                    s += p * pen
                else:
                    assert isinstance(o, int)
                    travel = -(5.0 + math.hypot(frm[0] - to[0], frm[1] - to[1]) / 0.15)
                    s += p * (travel + pen + table.values[o // table.ny, o % table.ny])
            out[k, a] = s
    return out


@settings(max_examples=6, deadline=None)
@given(
    st.data(),
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=0, max_size=2),
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=0, max_size=3),
    st.booleans(),
    st.booleans(),
)
def test_online_scores_are_mckickcontrollers_reward(
    data: st.DataObject,
    mates: list[tuple[float, float]],
    opps: list[tuple[float, float]],
    can_score: bool,
    allow_small: bool,
) -> None:
    p = PRESETS["spl2009"]
    table = kick_table(p.field, p.decision.kicks)
    ball = _ball(data, p.field)
    me = Point(*data.draw(st.tuples(st.floats(-3, 3), st.floats(-2, 2))))
    m = np.array(mates, dtype=np.float64).reshape(-1, 2)
    o = np.array(opps, dtype=np.float64).reshape(-1, 2)
    got = online_scores(table, ball, me, m, o, can_score, allow_small)
    want = ref_online(table, ball, me, m, o, can_score, allow_small)
    np.testing.assert_allclose(got, want, atol=1e-7)


def test_an_opponent_in_the_way_turns_the_kick() -> None:
    p = PRESETS["spl2020"]
    table = kick_table(p.field, p.decision.kicks)
    ball, me = Point(0.0, 0.0), Point(-0.3, 0.0)
    free = best_online(online_scores(table, ball, me, np.zeros((0, 2)), np.zeros((0, 2)), True, False))
    assert abs(math.sin(table.orientations[free[1]])) < 0.2  # straight on
    wall = np.array([[1.0, 0.0]])
    k, a, _ = best_online(online_scores(table, ball, me, np.zeros((0, 2)), wall, True, False))
    assert (k, a) != free[:2]
    # the chosen kick passes the pushed-out opponent disc
    th = table.orientations[a]
    end = np.array([[table.lengths[k] * math.cos(th), table.lengths[k] * math.sin(th)]])
    assert not segment_hits_discs(np.zeros((1, 2)), end, wall, P.opponent_radius)[0]


def test_the_small_kick_only_beyond_three_metres_scaled() -> None:
    preset = PRESETS["spl2023"]
    f = preset.field
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.0, 0.0)}
    for bx, small_ok in ((2.0, False), (3.5, True)):
        ball = Point(bx, 0.0)
        brain = make_rhoban(2, preset, np.random.default_rng(0))
        _, ann = brain.think(perception(Pose(bx - 0.3, 0.0), ball, [(1, own[1])], number=2))
        assert ann.role == "K"
        if not small_ok:
            assert ann.mode == "classic"
    assert f.length == 9.0


# ---------------------------------------------------------------------------------------------
# the captain


def test_the_handler_is_the_least_time_with_a_three_second_change_cost() -> None:
    ball = Point(0.0, 0.0)
    pts = [Point(-1.0, 0.0), Point(0.9, 0.0)]
    assert handler_of([2, 3], pts, ball, None) == 3
    # 2 holds the ball: 3 is 0.1 m (0.5 s) nearer, not 3 s
    assert handler_of([2, 3], pts, ball, 2) == 2
    far = [Point(-1.0, 0.0), Point(0.3, 0.0)]  # 0.7 m nearer: 3.5 s
    assert handler_of([2, 3], far, ball, 2) == 3
    assert handler_of([3, 2], [Point(1.0, 0.0), Point(-1.0, 0.0)], ball, None) == 2  # ties: lower number


def test_bound_position_keeps_out_of_the_goal_areas() -> None:
    f = PRESETS["spl2023"].field  # 9 x 6: Rhoban's own field, scale 1
    assert bound_position(Point(4.0, 2.8), f) == Point(3.5, 2.5)
    assert bound_position(Point(-4.0, -0.3), f) == Point(-3.0, -0.3)
    assert bound_position(Point(1.0, 2.9), f) == Point(1.0, 2.9)


def test_target_positions_are_rhobans_on_their_field() -> None:
    f = PRESETS["spl2023"].field
    ball, tgt = Point(0.0, 0.0), Point(3.0, 0.0)
    got = target_positions(f, ball, tgt)
    # forward: ball + 0.75 kick - 0.35 along it, +- 1 m to the side
    a = 3.0 * 0.75 - 0.35
    assert [t.attack for t in got] == [1, 1, 0, 0]
    assert math.isclose(got[0].position.x, a)
    assert math.isclose(got[0].position.y, 1.0)
    assert math.isclose(got[1].position.x, a)
    assert math.isclose(got[1].position.y, -1.0)
    # defence: 2 m towards our goal centre, +- 1 m across
    assert math.isclose(got[2].position.x, -2.0)
    assert math.isclose(abs(got[2].position.y), 1.0)
    assert math.isclose(got[3].position.x, -2.0)
    assert math.isclose(got[3].position.y, -got[2].position.y)
    for t in got[:2]:
        assert math.isclose(t.orientation, math.atan2(tgt.y - t.position.y, tgt.x - t.position.x))
    # a backward kick: the first attack target is 1.15 x the kick
    back = target_positions(f, Point(1.0, 0.0), Point(-1.0, 0.0))
    assert math.isclose(back[0].position.x, 1.0 - 2.0 * 1.15)
    # targets within 1 m of the ball are dropped
    near = target_positions(f, Point(0.0, 0.0), Point(0.6, 0.0))
    assert all(t.position.distance_to(Point(0.0, 0.0)) >= 1.0 for t in near)


@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-4, 4), st.floats(-3, 3)), min_size=1, max_size=5),
    st.lists(st.tuples(st.floats(-4, 4), st.floats(-3, 3), st.integers(0, 1)), min_size=1, max_size=4),
)
def test_place_is_the_best_assignment_by_brute_force(
    robots: list[tuple[float, float]], targets: list[tuple[float, float, int]]
) -> None:
    rs = [Point(x, y) for x, y in robots]
    ts = [Target(Point(x, y), 0.0, a) for x, y, a in targets]
    got = place(rs, ts)

    def score(assign: list[int]) -> float:
        used = [(i, t) for i, t in enumerate(assign) if t >= 0]
        walk = sum(rs[i].distance_to(ts[t].position) for i, t in used)
        ratio = sum(ts[t].attack for _, t in used) / len(used)
        return float(np.float32(walk + abs(ratio - 0.6) * 1000.0))

    m = min(len(rs), len(ts))
    best = math.inf
    for robs in itertools.combinations(range(len(rs)), m):
        for tg in itertools.permutations(range(len(ts)), m):
            a = [-1] * len(rs)
            for r, t in zip(robs, tg, strict=True):
                a[r] = t
            best = min(best, score(a))
    assert sum(t >= 0 for t in got) == m
    assert len({t for t in got if t >= 0}) == m
    assert math.isclose(score(got), best, rel_tol=1e-6, abs_tol=1e-3)


def test_the_share_of_attack_targets_follows_aggressivity() -> None:
    ts = [Target(Point(2, 1), 0.0, 1), Target(Point(2, -1), 0.0, 1), Target(Point(-2, 1), 0.0, 0),
          Target(Point(-2, -1), 0.0, 0)]
    # one robot: attack (|1 - 0.6| < |0 - 0.6|), even from the defence side
    assert ts[place([Point(-2, 1)], ts)[0]].attack == 1
    # two: one of each; three: two attack
    assert sorted(ts[t].attack for t in place([Point(-2, 1), Point(-2, -1)], ts)) == [0, 1]
    assert sorted(ts[t].attack for t in place([Point(0, 0), Point(1, 0), Point(-1, 0)], ts)) == [0, 1, 1]


# ---------------------------------------------------------------------------------------------
# the goalie


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_align_ball_pos_is_on_the_line_from_behind_the_goal(field: FieldSpec, data: st.DataObject) -> None:
    ball = _ball(data, field)
    sx = field.length / 9.0
    spot = align_ball_pos(field, ball)
    home_x = -field.half_length + 0.5 * sx
    assert abs(spot.y) <= 0.5 * field.goal_width + 1e-9
    assert math.isclose(spot.x, min(ball.x, home_x), abs_tol=1e-9) or ball.x < -field.half_length
    behind = (-field.half_length - 0.6 * sx, 0.0)
    if abs(spot.y) < 0.5 * field.goal_width - 1e-9 and ball.x >= home_x:
        # on the line from the point behind the goal to the ball (mirrored to the ball's side);
        # a ball nearer the line than home keeps home's y (Rhoban evaluates the line at homeX)
        cross = (ball.x - behind[0]) * (abs(spot.y) - 0.0) - (abs(ball.y) - 0.0) * (spot.x - behind[0])
        assert abs(cross) < 1e-9
    if ball.y != 0.0 and spot.y != 0.0:
        assert math.copysign(1.0, spot.y) == math.copysign(1.0, ball.y)


def _goalie(preset_name: str, ball: Point | None, me: Pose, t: float = 0.0):  # type: ignore[no-untyped-def]
    preset = PRESETS[preset_name]
    brain = make_rhoban(1, preset, np.random.default_rng(0))
    return brain, brain.think(perception(me, ball, [(2, Pose(0.0, 0.0))], number=1, time=t))


def test_the_goalie_waits_at_home_aligns_in_the_danger_zone_and_attacks_near() -> None:
    f = PRESETS["spl2023"].field
    _, (_, ann) = _goalie("spl2023", Point(2.0, 0.0), Pose(-4.0, 0.0))
    assert ann.mode == "home"
    assert ann.positioning_target == Point(-4.0, 0.0)
    _, (_, ann) = _goalie("spl2023", Point(-1.5, 1.5), Pose(-4.0, 0.0))  # 3 m from the line: danger
    assert ann.mode == "align"
    assert ann.positioning_target == align_ball_pos(f, Point(-1.5, 1.5))
    _, (_, ann) = _goalie("spl2023", Point(-2.5, 1.0), Pose(-4.0, 0.0))  # 2 m, |y| < 2: attack zone
    assert ann.mode == "attack"
    assert ann.chosen_kick is not None
    tgt = ann.chosen_kick.target
    assert tgt.x > -2.5  # cleared forwards, within 80 degrees of straight on
    # attacking, the hysteresis keeps it up to 2.75 m
    brain, _ = _goalie("spl2023", Point(-2.5, 1.0), Pose(-4.0, 0.0))
    _, ann = brain.think(perception(Pose(-3.5, 0.5), Point(-1.9, 1.0), [(2, Pose(0.0, 0.0))], number=1))
    assert ann.mode == "attack"
    _, ann = brain.think(perception(Pose(-3.5, 0.5), Point(-1.5, 1.0), [(2, Pose(0.0, 0.0))], number=1))
    assert ann.mode == "align"


def test_the_goalie_forgets_an_unseen_ball_after_a_second() -> None:
    brain, _ = _goalie("spl2023", Point(-2.5, 1.0), Pose(-4.0, 0.0))
    _, ann = brain.think(perception(Pose(-4.0, 0.0), None, [(2, Pose(0.0, 0.0))], number=1, time=0.5))
    assert ann.mode == "attack"
    _, ann = brain.think(perception(Pose(-4.0, 0.0), None, [(2, Pose(0.0, 0.0))], number=1, time=2.0))
    assert ann.mode == "home"


# ---------------------------------------------------------------------------------------------
# scenes


def _scene(
    name: str, own: dict[int, Pose], ball: Point, opps: list[tuple[int, Pose]]
) -> dict[int, Annotation]:
    thinks = team_thinks("rhoban", name, own, ball, opps)
    assert all(finite_command(cmd) for cmd, _ in thinks.values())
    return {n: ann for n, (_, ann) in thinks.items()}


def test_with_3_5_7_robots_one_handler_the_others_on_distinct_targets() -> None:
    for name, k in (("spl2009", 3), ("spl2020", 5), ("spl2023", 7)):
        f = PRESETS[name].field
        s = f.length / 9.0
        spots = [(-4.2, 0.0), (0.3, 0.2), (-2.6, 1.0), (-0.8, 0.1), (-1.9, -1.0), (1.5, -1.4), (-0.5, 1.4)]
        own = {n: Pose(x * s, y * s) for n, (x, y) in enumerate(spots[:k], start=1)}
        ball = Point(0.6 * s, 0.3 * s)
        anns = _scene(name, own, ball, [(1, Pose(f.half_length - 0.3, 0.0, math.pi))])
        field_players = [n for n in own if n != 1]
        nearest = min(field_players, key=lambda n: (own[n].point.distance_to(ball), n))
        assert [n for n in field_players if anns[n].role == "K"] == [nearest]
        assert anns[1].role == "G"
        placed = [n for n in field_players if n != nearest]
        modes = [anns[n].mode for n in placed]
        on_targets = [n for n in placed if anns[n].mode in ("attack", "defend")]
        assert len(on_targets) == min(len(placed), 4)
        assert len({anns[n].positioning_target for n in on_targets}) == len(on_targets)
        if len(placed) > 4:
            assert modes.count("let-play") == len(placed) - 4
        for n in placed:
            t = anns[n].positioning_target
            assert (t is not None and t.distance_to(ball) >= 0.99 * s) or anns[n].mode == "let-play"


def test_the_handler_walks_behind_the_ball_in_our_half_then_kicks() -> None:
    preset = PRESETS["spl2023"]
    ball = Point(-2.0, 0.0)
    brain = make_rhoban(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(Pose(0.5, 1.0), ball, [(1, Pose(-4.2, 0.0))], number=2))
    assert ann.role == "K"
    assert ann.mode == "walk-ball"
    t = ann.positioning_target
    assert t is not None
    assert t.x < ball.x
    # within 1.2 m: the kick, chosen online
    _, ann = brain.think(perception(Pose(-2.3, 0.0), ball, [(1, Pose(-4.2, 0.0))], number=2))
    assert ann.mode in ("classic", "small")
    assert ann.chosen_kick is not None


def test_penalised_robots_are_not_handlers() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.8, 0.0), 3: Pose(-1.0, 0.5)}
    ball = Point(1.0, 0.0)
    brain = make_rhoban(3, preset, np.random.default_rng(0))
    base = perception(own[3], ball, [(1, own[1]), (2, own[2])], number=3)
    _, ann = brain.think(base)
    assert ann.role == "P"
    mates = tuple(dataclasses.replace(r, penalised=r.number == 2) for r in base.teammates)
    brain = make_rhoban(3, preset, np.random.default_rng(0))
    _, ann = brain.think(dataclasses.replace(base, teammates=mates))
    assert ann.role == "K"


