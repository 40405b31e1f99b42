"""The magma team: the nearest (behind-ball penalty) kicks at the best ray point, the rest take roles."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation
from soccermdp.domain.teams.magma import (
    HL,
    HW,
    ROLES,
    RoleTarget,
    assign,
    attack_distance,
    avoid_penalty_area,
    ball_acceptor,
    ball_guard,
    defender,
    defensive_midfielder,
    extra_priority,
    fuzzy,
    goalie_spot,
    kick_target,
    make_magma,
    on_line_end,
    on_orthogonal,
    possible_goal,
    ray_search,
    ray_utility,
    roll,
    scale,
    wing,
)
from tests.domain.skills.kinematic import perception
from tests.domain.teams.scenes import OWN7, team_thinks

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]
GH = 2.5  # our 1.5 m goal's half width in magma units on spl2020

xs = st.floats(-HL, HL, allow_nan=False)
ys = st.floats(-HW, HW, allow_nan=False)
pts = st.tuples(xs, ys).map(lambda p: Point(*p))
robots = st.lists(st.tuples(xs, ys), min_size=0, max_size=7)


# ------------------------------------------------------------ plain references (the Java loops)


def _dist(a: Point | tuple[float, float], b: Point | tuple[float, float]) -> float:
    ax, ay = (a.x, a.y) if isinstance(a, Point) else a
    bx, by = (b.x, b.y) if isinstance(b, Point) else b
    return math.hypot(ax - bx, ay - by)


def _ref_fuzzy_up(x0: float, x1: float, x: float) -> float:
    if x <= x0:
        return 0.0
    if x >= x1:
        return 1.0
    return (x - x0) / (x1 - x0)


def _ref_attack_distance(p: Point, ball: Point, me: bool) -> float:
    a_goal = math.degrees(math.atan2(0.0 - p.y, HL - p.x))
    a_ball = math.degrees(math.atan2(ball.y - p.y, ball.x - p.x))
    delta = abs((a_ball - a_goal + 180.0) % 360.0 - 180.0)
    return _dist(p, ball) + 2.0 * _ref_fuzzy_up(30.0, 150.0, delta) - (0.1 if me else 0.0)


def _ref_near(x: float, y: float, rs: list[tuple[float, float]]) -> float:
    return min((math.hypot(x - a, y - b) for a, b in rs), default=float(np.finfo(np.float64).max))


def _ref_utility(x: float, y: float, ball: Point, own_d: float, opp_d: float) -> float:
    own = -10.0 if own_d > 3 else 3.0 if own_d < 1 else 3.0 - own_d + 1.0
    opp = 0.0 if opp_d > 5 else -(5.0 - opp_d)
    d = math.hypot(x - ball.x, y - ball.y)
    dist = -5.0 if d < 1 + HL / 4 else d / HL
    tx, ty = HL, 0.0
    if ball.x < -4:
        if ball.y < -0.2:
            tx, ty = ball.x + 14, -(HW - 5)
        elif ball.y > 0.2:
            tx, ty = ball.x + 14, HW - 5
    goal = (HL - math.hypot(tx - x, ty - y)) * 0.8
    return own + opp + dist + goal


def _ref_ray_search(
    ball: Point, own: list[tuple[float, float]], opps: list[tuple[float, float]], max_d: float, gh: float
) -> Point | None:
    """``KickPositionProfiler.doEstimate`` as written: loops, break, continue; the TreeSet keeps
    the first point of the highest utility."""
    best_u, best = -math.inf, None
    ball_in = abs(ball.x) <= HL - 2 and abs(ball.y) <= HW - 2
    for angle in range(-90, 90, 5):
        c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
        dist = 1.0
        while dist < max_d:
            x, y = ball.x + c * dist, ball.y + s * dist
            dist += 1.0
            opp_d = _ref_near(x, y, opps)
            if opp_d < 0.5:
                break
            own_d = _ref_near(x, y, own)
            if opp_d < own_d:
                continue
            if not (abs(x) <= HL - 2 and abs(y) <= HW - 2):
                hit = None
                if abs(x - ball.x) > 1e-12:
                    yi = ball.y + (HL - ball.x) / (x - ball.x) * (y - ball.y)
                    if abs(yi) < gh - 0.1:
                        hit = yi
                if hit is None or ball.x > x:
                    if not ball_in:
                        continue
                    break
            u = _ref_utility(x, y, ball, own_d, opp_d)
            if u > best_u:
                best_u, best = u, Point(x, y)
    return best


def _ref_extra_priority(t: Point, ball: Point) -> float:
    """Their transform: the target + (15, 0), then the inverse of the pose (-15, 0, angle)."""
    a = math.atan2(ball.y, ball.x + HL)
    px, py = t.x + HL - (-HL), t.y - 0.0
    return 1.0 - abs(-math.sin(a) * px + math.cos(a) * py) / HW


# ------------------------------------------------------------ the rules against the references


@given(st.floats(-10, 200), st.floats(0, 100), st.floats(1, 100))
def test_fuzzy_is_the_linear_ramp(x: float, x0: float, w: float) -> None:
    assert math.isclose(fuzzy(x0, x0 + w, True, x), _ref_fuzzy_up(x0, x0 + w, x), abs_tol=1e-12)
    assert math.isclose(fuzzy(x0 + w, x0, False, x), 1.0 - _ref_fuzzy_up(x0, x0 + w, x), abs_tol=1e-12)


@given(pts, pts, st.floats(0, 20), st.floats(-5, 5))
def test_line_points_lie_where_geometry_java_puts_them(a: Point, b: Point, d: float, left: float) -> None:
    if _dist(a, b) < 0.01:
        return
    p = on_line_end(a, b, d)
    assert math.isclose(_dist(p, b), d, abs_tol=1e-9)
    # on the line, on a's side of b
    ux, uy = (a.x - b.x) / _dist(a, b), (a.y - b.y) / _dist(a, b)
    assert math.isclose((p.x - b.x) * ux + (p.y - b.y) * uy, d, abs_tol=1e-9)
    q = on_orthogonal(a, b, d, left)
    # (u.y, -u.x) from p: left of the way a -> b seen from b ... by their sign convention
    assert math.isclose(q.x - p.x, uy * left, abs_tol=1e-9)
    assert math.isclose(q.y - p.y, -ux * left, abs_tol=1e-9)


@given(pts, pts, st.booleans())
def test_attack_distance_is_the_comparator(p: Point, ball: Point, me: bool) -> None:
    if _dist(p, ball) < 1e-6 or _dist(p, Point(HL, 0.0)) < 1e-6:
        return
    assert math.isclose(attack_distance(p, ball, me, False), _ref_attack_distance(p, ball, me), abs_tol=1e-9)
    # at our kick-off no behind-ball penalty
    assert math.isclose(attack_distance(p, ball, me, True), _dist(p, ball) - (0.1 if me else 0.0))


def test_behind_the_ball_costs_two_metres() -> None:
    ball = Point(0.0, 0.0)
    assert math.isclose(attack_distance(Point(-1.0, 0.0), ball, False, False), 1.0)  # behind: 0
    assert math.isclose(attack_distance(Point(1.0, 0.0), ball, False, False), 3.0)  # in front: 180 deg
    assert math.isclose(
        attack_distance(Point(0.0, 1.0), ball, False, False),
        1.0 + 2.0 * (90 - math.degrees(math.atan2(1.0, HL)) - 30) / 120,
        abs_tol=1e-9,
    )


@settings(max_examples=60, deadline=None)
@given(pts, robots, robots, st.sampled_from([8.0, 16.0]))
def test_ray_search_is_their_loops(
    ball: Point, own: list[tuple[float, float]], opps: list[tuple[float, float]], max_d: float
) -> None:
    own = [*own, (ball.x - 0.3, ball.y)]  # me at the ball
    got = ray_search(ball, np.array(own).reshape(-1, 2), np.array(opps).reshape(-1, 2), max_d, GH)
    want = _ref_ray_search(ball, own, opps, max_d, GH)
    if want is None:
        assert got is None
        return
    assert got is not None
    assert math.isclose(got.x, want.x, abs_tol=1e-9)
    assert math.isclose(got.y, want.y, abs_tol=1e-9)


@given(pts, st.floats(0, 10), st.floats(0, 10), xs, ys)
def test_ray_utility_is_the_sum(ball: Point, own_d: float, opp_d: float, x: float, y: float) -> None:
    got = ray_utility(np.array([[x, y]]), ball, np.array([own_d]), np.array([opp_d]))[0]
    assert math.isclose(got, _ref_utility(x, y, ball, own_d, opp_d), abs_tol=1e-9)


def test_kick_target_cases() -> None:
    own = np.array([[0.0, 0.0]])
    none = np.zeros((0, 2))
    # more than 80 deg off their goal centre: 2 m in front of it
    t, kind = kick_target(Point(14.0, 8.0), Point(13.5, 8.0), own, none, False, GH)
    assert kind == "cross"
    assert t == Point(13.0, 0.0)
    # our kick-off: back to (-5, -2)
    t, kind = kick_target(Point(0.0, 0.0), Point(-0.3, 0.0), own, none, True, GH)
    assert (t, kind) == (Point(-5.0, -2.0), "kickoff")
    # within 9 m: through the goal centre to 3 m behind it
    ball = Point(9.0, 3.0)
    t, kind = kick_target(ball, Point(8.7, 3.0), own, none, False, GH)
    assert kind == "shoot"
    d = _dist(ball, (HL, 0.0))
    assert math.isclose(_dist(t, ball), d + 3.0)
    assert math.isclose(math.atan2(t.y - ball.y, t.x - ball.x), math.atan2(-ball.y, HL - ball.x))
    # farther: the ray search
    t, kind = kick_target(
        Point(-5.0, 0.0), Point(-5.3, 0.0), np.array([[-5.3, 0.0], [1.0, 0.0]]), none, False, GH
    )
    assert kind == "pass"
    want = _ref_ray_search(Point(-5.0, 0.0), [(-5.3, 0.0), (1.0, 0.0)], [], 16.0, GH)
    assert t == want


@given(pts, pts)
def test_extra_priority_is_their_transform(t: Point, ball: Point) -> None:
    assert math.isclose(extra_priority(t, ball), _ref_extra_priority(t, ball), abs_tol=1e-9)


@given(pts)
def test_role_spots_follow_their_formulas(ball: Point) -> None:
    d = defender(ball)
    assert math.isclose(d.y, max(-3.4, min(3.4, ball.y / 3)))
    assert math.isclose(d.x, min(-HL + 5, -HL + 0.3 * abs(ball.x + HL)))
    m = defensive_midfielder(ball)
    assert math.isclose(m.x, min(0.0, (ball.x - HL) / 2))
    assert math.isclose(m.y, max(-4.0, min(4.0, ball.y - 1)))
    w = wing(ball)
    assert -1.5 <= w.x <= HL - 2.8
    assert abs(w.y) in (0.0, 2.0, 4.0)
    if ball.y > 0.2:
        assert w.y >= 0
    a = ball_acceptor(ball, ball)
    assert min((-HL + 1.8) / 2, ball.x + 5.0) <= a.x <= HL - 4.0  # deep defence: not clamped (theirs)
    assert abs(a.y) <= 10.0
    if ball.x >= -9.6 and ball.x + 6.0 <= HL - 6.0:
        assert a == Point(max((-HL + 1.8) / 2, ball.x + 6.0), max(-6.0, min(6.0, ball.y)))


@given(pts, st.floats(0.1, 40))
def test_guards_stand_on_and_beside_the_goal_ball_line(ball: Point, my_goal: float) -> None:
    goal = Point(-HL, 0.0)
    if _dist(ball, goal) < 0.01:
        return
    c = ball_guard("centre", 2.3, ball, my_goal)
    off = 2.3 if _dist(ball, goal) >= my_goal else _dist(ball, goal) / 2
    want = on_line_end(goal, ball, off)
    want = Point(max(-HL, min(HL - 3, want.x)), max(-HW + 0.5, min(HW - 0.5, want.y)))
    assert math.isclose(c.x, want.x, abs_tol=1e-9)
    assert math.isclose(c.y, want.y, abs_tol=1e-9)
    left, right = ball_guard("left", 1.5, ball, 0.0), ball_guard("right", 1.5, ball, 0.0)
    base = on_line_end(goal, ball, 1.5)
    for g, side in ((left, -1.3), (right, 1.5)):
        free = on_orthogonal(goal, ball, 1.5, side)
        if abs(free.y) <= HW - 0.5 and -HL <= free.x <= HL - 3:
            assert math.isclose(_dist(g, base), abs(side), abs_tol=1e-9)


@given(pts)
def test_no_role_target_in_front_of_our_goal(t: Point) -> None:
    a = avoid_penalty_area(t, GH)
    assert not (abs(a.y) < 3.0 + GH + 0.3 and a.x < -HL + 1.8 + 0.3)
    if not (abs(t.y) < 3.0 + GH + 0.3 and t.x < -HL + 2.1):
        assert a == t


def _ref_assign(players: list[tuple[int, Point]], roles: list[RoleTarget]) -> dict[int, str]:
    order = sorted(range(len(roles)), key=lambda i: (-roles[i].priority, i))
    left = list(players)
    out = {}
    for i in order:
        if not left:
            break
        best = None
        for n, p in left:
            if best is None or _dist(p, roles[i].target) < best[1]:
                best = (n, _dist(p, roles[i].target))
        assert best is not None
        out[best[0]] = roles[i].name
        left = [q for q in left if q[0] != best[0]]
    return out


@given(
    st.lists(st.tuples(xs, ys), min_size=1, max_size=9),
    st.lists(st.tuples(xs, ys, st.floats(0, 10)), min_size=10, max_size=10),
)
def test_assign_is_the_greedy_by_priority(
    players: list[tuple[float, float]], roles: list[tuple[float, float, float]]
) -> None:
    ps = [(k + 2, Point(x, y)) for k, (x, y) in enumerate(players)]
    rs = [RoleTarget(ROLES[i][0], Point(x, y), pr, "m") for i, (x, y, pr) in enumerate(roles)]
    got = assign(ps, rs)
    assert {n: r.name for n, r in got.items()} == _ref_assign(ps, rs)
    assert len({r.name for r in got.values()}) == len(got) == min(len(ps), len(rs))


@given(pts)
def test_goalie_spot_stays_at_the_goal(ball: Point) -> None:
    g = goalie_spot(ball, GH)
    r = GH - 0.3
    assert -HL + 0.2 - 1e-9 <= g.x <= -HL + 0.2 + r / 2 + 1e-9
    assert abs(g.y) <= r + 1e-9
    d = _dist(ball, (-HL, 0.0))
    if d > 0.01:
        assert math.isclose(g.y, ball.y / d * r, abs_tol=1e-9)
        assert math.isclose(g.x, -HL + 0.2 + 0.5 * (ball.x + HL) / d * r, abs_tol=1e-9)


def test_possible_goal_is_the_crossing_of_the_goal_line() -> None:
    assert possible_goal(Point(-10.0, 0.0), Point(-16.0, 1.0), GH)
    assert not possible_goal(Point(-10.0, 0.0), Point(-16.0, 8.0), GH)
    assert not possible_goal(Point(-10.0, 0.0), Point(-12.0, 0.0), GH)  # stops short


@given(st.floats(0, 3), st.floats(-3, 3), st.floats(-3, 3), st.floats(0.1, 2))
def test_roll_stops_where_the_carpet_stops_it(t: float, vx: float, vy: float, a: float) -> None:
    p = roll(Point(0.0, 0.0), Point(vx, vy), t, a)
    v = math.hypot(vx, vy)
    want = v * t - 0.5 * a * t * t if t < v / a else v * v / (2 * a)
    assert math.isclose(math.hypot(p.x, p.y), want, abs_tol=1e-9)


def test_scale_maps_our_fields_onto_thirty_by_twenty() -> None:
    for f in FIELDS:
        s = scale(f)
        corner = s.to_magma(Point(f.half_length, f.half_width))
        assert math.isclose(corner.x, HL)
        assert math.isclose(corner.y, HW)
        assert math.isclose(s.goal, 0.5 * f.goal_width * 20.0 / f.width)


# ------------------------------------------------------------------------------ whole scenes


def _think(
    preset_name: str, own: dict[int, Pose], ball: Point, opps: list[tuple[int, Pose]] | None = None
) -> dict[int, Annotation]:
    return {n: ann for n, (_, ann) in team_thinks("magma", preset_name, own, ball, opps or ()).items()}


def test_at_3_5_7_one_attacks_the_goalie_keeps_the_others_take_distinct_roles() -> None:
    for preset_name, k in (("spl2009", 3), ("spl2020", 5), ("spl2023", 7)):
        f = PRESETS[preset_name].field
        s = f.length / 9.0
        own = {n: Pose(p.x * s, p.y * s) for n, p in OWN7.items() if n <= k}
        ball = Point(0.8 * s, 0.3 * s)
        anns = _think(preset_name, own, ball)
        sc = scale(f)
        b = sc.to_magma(ball)
        dist = {n: attack_distance(sc.to_magma(own[n].point), b, False, False) for n in own if n != 1}
        attacker = min(dist, key=lambda n: (dist[n], n))
        assert anns[attacker].role == "K"
        assert anns[1].role == "G"
        assert anns[1].mode == "guard"
        others = [n for n in own if n not in (1, attacker)]
        modes = [anns[n].mode for n in others]
        assert all(anns[n].role == "P" for n in others)
        assert len(set(modes)) == len(modes) == k - 2
        # the top roles by base priority: the ball acceptor always, then the markers, the wing
        assert any(m is not None and m.startswith("BallAcceptor") for m in modes)
        if k >= 5:
            assert any(m is not None and m.startswith("Defender") for m in modes)
            assert any(m is not None and m.startswith("DefensiveMidfiel") for m in modes)
        if k >= 7:
            assert any(m is not None and m.startswith("Wing") for m in modes)


def test_the_attacker_shoots_near_their_goal() -> None:
    preset = PRESETS["spl2020"]
    f = preset.field
    own = {1: Pose(-4.2, 0.0), 2: Pose(2.7, 0.4, 0.0), 3: Pose(-1.0, 0.0)}
    ball = Point(3.0, 0.4)
    ann = _think("spl2020", own, ball)[2]
    assert ann.role == "K"
    assert ann.mode == "shoot"
    assert ann.positioning_target is not None
    aim = ann.positioning_target
    # through the goal centre
    assert math.isclose(
        math.atan2(aim.y - ball.y, aim.x - ball.x), math.atan2(-ball.y, f.half_length - ball.x), abs_tol=1e-9
    )
    assert ann.chosen_kick is not None
    assert math.isclose(_dist(ann.chosen_kick.target, ball), min(max(_dist(aim, ball), 1.125), 4.5))
    # far from it: the ray search (pass), and every kick goes forwards of the 90 deg rays
    ann = _think("spl2020", {1: Pose(-4.2, 0.0), 2: Pose(-2.3, 0.0), 3: Pose(0.0, 1.0)}, Point(-2.0, 0.0))[2]
    assert ann.mode == "pass"
    assert ann.positioning_target is not None
    assert ann.positioning_target.x >= -2.0 - 1e-9


def test_the_goalie_stays_home_and_comes_out_only_in_the_critical_area() -> None:
    f = PRESETS["spl2020"].field
    hx = f.half_length
    own = {1: Pose(-hx + 0.3, 0.0), 2: Pose(1.0, 0.0), 3: Pose(0.0, 1.0)}
    anns = _think("spl2020", own, Point(0.5, 1.0))
    assert anns[1].role == "G"
    t = anns[1].positioning_target
    assert t is not None
    assert -hx <= t.x <= -hx + 0.5
    assert abs(t.y) <= 0.75
    # ball in the critical area (x < -11.7 magma = -3.51 m), goalie nearest: it attacks
    anns = _think(
        "spl2020", {1: Pose(-hx + 0.3, 0.0), 2: Pose(0.0, 0.0), 3: Pose(1.0, 1.0)}, Point(-3.9, 0.2)
    )
    assert anns[1].role == "G"
    assert anns[1].mode in ("pass", "forward", "cross")
    assert anns[1].chosen_kick is not None
    assert anns[2].role == "P"  # the goalie is nearer: nobody else attacks


def test_during_our_kickoff_the_others_wait_and_the_kicker_plays_back() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(-0.3, 0.0), 3: Pose(-1.5, 1.0)}
    out = {}
    for n, pose in own.items():
        mates = [(m, p) for m, p in own.items() if m != n]
        p = perception(pose, Point(0.0, 0.0), mates, number=n, our_kickoff=True, time=20.0)
        out[n] = make_magma(n, preset, np.random.default_rng(0)).think(p)
    assert out[2][1].mode == "kickoff"
    sc = scale(preset.field)
    assert out[2][1].positioning_target == sc.to_ours(Point(-5.0, -2.0))
    assert out[3][1].mode == "wait"
    assert (out[3][0].vx, out[3][0].vy, out[3][0].omega) == (0.0, 0.0, 0.0)


def test_a_marker_covers_the_free_opponent_nearest_our_goal() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.5, 0.0), 3: Pose(-2.0, 1.0), 4: Pose(-2.0, -1.0), 5: Pose(1.0, -1.0)}
    opp = [(2, Pose(-2.5, 1.2)), (3, Pose(2.0, 0.0))]
    anns = _think("spl2020", own, Point(0.8, 0.0), opp)
    marking = [a for a in anns.values() if a.mode == "Defender*"]
    assert len(marking) == 1
    t = marking[0].positioning_target
    assert t is not None
    sc = scale(preset.field)
    want = sc.to_ours(on_line_end(Point(-HL, 0.0), sc.to_magma(Point(-2.5, 1.2)), 1.5))
    assert math.isclose(t.x, want.x, abs_tol=1e-9)
    assert math.isclose(t.y, want.y, abs_tol=1e-9)


def test_penalised_robots_count_for_nothing_and_a_penalised_me_stands() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.4, 0.0), 3: Pose(-1.0, 0.5)}
    ball = Point(0.5, 0.0)
    brain = make_magma(3, preset, np.random.default_rng(0))
    base = perception(own[3], ball, [(1, own[1]), (2, own[2])], number=3, time=9.0)
    pen = dataclasses.replace(
        base, teammates=tuple(dataclasses.replace(r, penalised=r.number == 2) for r in base.teammates)
    )
    assert brain.think(pen)[1].role == "K"
    p = perception(own[2], ball, [(1, own[1]), (3, own[3])], number=2)
    cmd, ann = make_magma(2, preset, np.random.default_rng(0)).think(
        dataclasses.replace(p, me=dataclasses.replace(p.me, penalised=True))
    )
    assert ann.role == "X"
    assert (cmd.vx, cmd.vy, cmd.omega, cmd.kick) == (0.0, 0.0, 0.0, None)
