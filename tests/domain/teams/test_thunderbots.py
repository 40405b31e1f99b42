"""The thunderbots team: possession picks offense or defense; shoot or pass; crease defenders; goalie."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, RobotCommand
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.teams.thunderbots import (
    DEFAULT_THUNDERBOTS,
    World,
    best_shot,
    block_point,
    closest_on_segment,
    crease_spots,
    defender_assignments,
    goalie_spot,
    keep_away_ratings,
    kick_time,
    make_thunderbots,
    offense_split,
    outside_area,
    possession_update,
    rate_passes,
    top_zones,
    zone_lattice,
)
from tests import strategies as strat
from tests.domain.skills.kinematic import perception
from tests.domain.teams.scenes import OWN7, team_thinks

P = DEFAULT_THUNDERBOTS
FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]
R = 0.12  # our robots' radius


# ------------------------------------------------------------ plain references (the C++ formulas)


def _sig(v: float, offset: float, width: float) -> float:
    """math_functions.cpp: 1 / (1 + exp(8 / width * (offset - v)))."""
    z = 8.0 / width * (offset - v)
    return 0.0 if z > 700 else 1.0 / (1.0 + math.exp(z))


def _rect(x: float, y: float, x0: float, x1: float, y0: float, y1: float, w: float) -> float:
    return min(_sig(x, x1, -w), _sig(x, x0, w)) * min(_sig(y, y1, -w), _sig(y, y0, w))


def _ref_shot(
    o: tuple[float, float], f: FieldSpec, obstacles: list[tuple[float, float]], r: float, n: int = 20001
) -> tuple[float, float, float]:
    """A dense sweep of the goal: each direction blocked if it lies between the angles of an
    obstacle's two ends (its centre +- r across the line of sight); the longest open run's
    (y on the goal line of its middle between the ends' crossings, width in degrees, the next
    longest run's width)."""
    hx, g = f.half_length, f.goal_width / 2.0
    top = math.atan2(g - o[1], hx - o[0])
    bottom = math.atan2(-g - o[1], hx - o[0])
    spans = []
    for ex, ey in obstacles:
        dx, dy = ex - o[0], ey - o[1]
        d = math.hypot(dx, dy)
        px, py = -dy / d * r, dx / d * r
        spans.append((math.atan2(dy - py, dx - px), math.atan2(dy + py, dx + px)))
    angles = [bottom + (top - bottom) * i / (n - 1) for i in range(n)]
    runs: list[tuple[float, float]] = []
    start: int | None = None
    for i, a in enumerate([*angles, math.inf]):
        blocked = a == math.inf or any(lo <= a <= hi for lo, hi in spans)
        if not blocked and start is None:
            start = i
        elif blocked and start is not None:
            runs.append((angles[start], angles[i - 1]))
            start = None
    runs.sort(key=lambda ab: ab[1] - ab[0], reverse=True)
    if not runs:
        return math.nan, 0.0, 0.0
    lo, hi = runs[0]
    second = math.degrees(runs[1][1] - runs[1][0]) if len(runs) > 1 else 0.0
    y_hi = math.tan(hi) * (hx - o[0]) + o[1]
    y_lo = math.tan(lo) * (hx - o[0]) + o[1]
    return (y_hi + y_lo) / 2.0, math.degrees(hi - lo), second


def _ref_kick_time(v0: float, x: float, a: float, dt: float = 1e-4) -> float:
    """Roll the ball: when it has gone ``x`` m (inf if it stops first)."""
    t, pos, v = 0.0, 0.0, v0
    while pos < x:
        if v <= 0.0:
            return math.inf
        pos += v * dt
        v -= a * dt
        t += dt
    return t


def _bisect_time(v0: float, x: float, a: float) -> float:
    """The first t with v0 t - a t^2 / 2 = x, by bisection on [0, v0 / a] (inf past the stop)."""
    stop = v0 / a
    if v0 * stop - a * stop * stop / 2.0 < x * (1.0 - 1e-12):  # (its own stop, up to rounding)
        return math.inf
    lo, hi = 0.0, stop
    for _ in range(100):
        mid = (lo + hi) / 2.0
        lo, hi = (mid, hi) if v0 * mid - a * mid * mid / 2.0 < x else (lo, mid)
    return hi


def _ref_rate(w: World, passer: tuple[float, float], q: tuple[float, float], receiving: bool) -> float:
    """``ratePass`` / ``rateReceivingPosition`` of one pass, written out factor by factor."""
    f, s = w.field, w.s
    hx, hy = f.half_length, f.half_width
    px, py = passer
    x, y = q
    area = own_penalty_area(f)
    depth = area.front - area.goal_line
    # getStaticPositionQuality
    on = _rect(x, y, -hx + 0.3 * s, hx - 0.3 * s, -hy + 0.3 * s, hy - 0.3 * s, 0.1 * s)
    near = 1.0 - math.exp(-0.3 * 5.0 ** (-2.0 + math.hypot(-hx - x, y) / s))
    box = 1.0 - _rect(x, y, hx - depth, hx, -area.half_width, area.half_width, 0.1 * s)
    v = on * near * box
    d = math.hypot(x - px, y - py)
    v *= _sig(x, min(0.0, px) - 1.0 * s, 4.0 * s)  # forward
    v *= 1.0 - _sig(d, 1.5 * s, -2.0 * s)  # not too close
    # enemy risk: interception, proximity
    v0 = math.sqrt(2.0 * w.decel * d)
    inter = 0.0 if len(w.theirs) == 0 else (1.0 if v0 == 0.0 else 0.0)
    prox = 0.0
    for ex, ey in w.theirs:
        if v0 > 0.0:
            t = min(max(((ex - px) * (x - px) + (ey - py) * (y - py)) / (d * d), 0.0), 1.0)
            cx, cy = px + t * (x - px), py + t * (y - py)
            t_enemy = max(0.0, math.hypot(cx - ex, cy - ey) - w.radius) / w.speed
            t_ball = _bisect_time(v0, t * d, w.decel) + 0.3
            inter = max(inter, min(max((t_ball - t_enemy) * 4.0, 0.0), 1.0))
        dd = max(0.0, math.hypot(x - ex, y - ey) - w.radius)
        prox += math.exp(-dd * dd / (0.5 * s * s))
    prox = _sig(prox, 1.0, 2.0) if len(w.theirs) else 0.0
    v *= 1.0 - max(inter, prox)
    if v == 0.0:
        return 0.0
    _, ang = best_shot(f, Point(x, y), w.theirs, w.radius)
    v *= 0.5 + 0.5 * min(ang, 10.0) / 10.0
    if receiving:
        return v * _sig(d, 10.0 * s, -2.0 * s)
    if d == 0.0:
        return 0.0
    k = min(range(len(w.ours)), key=lambda j: math.hypot(x - w.ours[j][0], y - w.ours[j][1]))
    rx, ry = w.ours[k]
    t_ball = _bisect_time(v0, d, w.decel) + 0.3
    t_move = math.hypot(x - rx, y - ry) / w.speed
    turn = abs(math.remainder(math.atan2(py - ry, px - rx) - w.ours_theta[k], 2.0 * math.pi)) / w.turn
    return v * _sig(t_ball, max(t_move, turn) + 0.1, 0.4)


def _world(
    f: FieldSpec, ball: Point, ours: list[tuple[float, float]], theirs: list[tuple[float, float]]
) -> World:
    return World(
        f, ball, np.array(ours, dtype=np.float64).reshape(-1, 2), np.zeros(len(ours)),
        np.array(theirs, dtype=np.float64).reshape(-1, 2), 0.2, 1.0, 0.5, f.length / 9.0, R,
    )  # fmt: skip


# ------------------------------------------------------------ the ratings against the references


@settings(max_examples=60, deadline=None)
@given(
    f=st.sampled_from(FIELDS),
    o=strat.spot(3.0, 2.0, 0.3),
    obs=st.lists(strat.spot(4.5, 3.0, 0.0), max_size=6),
)
def test_best_shot_is_the_middle_of_the_widest_open_stretch(
    f: FieldSpec, o: tuple[float, float], obs: list[tuple[float, float]]
) -> None:
    obs = [q for q in obs if math.hypot(q[0] - o[0], q[1] - o[1]) > R + 0.01]
    aim, angle = best_shot(f, Point(*o), np.array(obs).reshape(-1, 2), R)
    y_ref, a_ref, second = _ref_shot(o, f, obs, R)
    assert angle == pytest.approx(a_ref, abs=0.02)
    if a_ref > 0.05:
        assert aim is not None
        assert aim.x == f.half_length
        assert abs(aim.y) <= f.goal_width / 2.0 + 1e-9
        if a_ref - second > 0.05:  # (two stretches of one width: either is right)
            assert aim.y == pytest.approx(y_ref, abs=0.01)
    else:
        assert aim is None or angle < 0.05


@given(f=st.sampled_from(FIELDS), o=strat.spot(3.0, 2.0, 0.3))
def test_an_empty_goal_is_aimed_at_its_centre_over_its_whole_angle(
    f: FieldSpec, o: tuple[float, float]
) -> None:
    aim, angle = best_shot(f, Point(*o), np.zeros((0, 2)), R)
    g = f.goal_width / 2.0
    whole = math.degrees(
        math.atan2(g - o[1], f.half_length - o[0]) - math.atan2(-g - o[1], f.half_length - o[0])
    )
    assert aim is not None
    assert aim.y == pytest.approx(0.0, abs=1e-9)
    assert angle == pytest.approx(whole)


def test_a_robot_on_the_line_of_the_goal_centre_splits_the_goal() -> None:
    f = PRESETS["spl2020"].field
    aim, angle = best_shot(f, Point(2.0, 0.0), np.array([[3.0, 0.0]]), R)
    assert aim is not None
    assert abs(aim.y) > 0.2  # one half of the goal, not its (blocked) centre
    _, whole = best_shot(f, Point(2.0, 0.0), np.zeros((0, 2)), R)
    assert angle < whole / 2.0


@given(v0=st.floats(0.1, 2.5), frac=st.floats(0.0, 1.2))
def test_kick_time_is_the_rolling_balls_time(v0: float, frac: float) -> None:
    a = 0.5
    x = frac * v0 * v0 / (2 * a)  # frac of the way to where it stops
    ref = _ref_kick_time(v0, x, a)
    got = kick_time(v0, x, a)
    if frac > 1.0:
        assert got == math.inf
        assert ref == math.inf
    else:
        assert got == pytest.approx(ref, abs=2e-3 + 0.02 * ref if frac > 0.999 else 2e-3)


@settings(max_examples=40, deadline=None)
@given(
    f=st.sampled_from(FIELDS),
    scene=strat.squad_scenes(2.8, 1.8, 3, 3),
    receiving=st.booleans(),
    target=strat.spot(2.8, 1.8, 0.0),
)
def test_pass_ratings_are_their_products_of_factors(
    f: FieldSpec,
    scene: tuple[tuple[float, float], list[tuple[float, float]], list[tuple[float, float]]],
    receiving: bool,
    target: tuple[float, float],
) -> None:
    ball, ours, theirs = scene
    w = _world(f, Point(*ball), ours, theirs)
    got = rate_passes(w, Point(*ball), np.array([target]), receiving)[0]
    ref = _ref_rate(w, ball, target, receiving)
    assert 0.0 <= got <= 1.0
    assert got == pytest.approx(ref, abs=2e-3)


def test_a_pass_into_a_crowd_rates_below_an_open_one() -> None:
    f = PRESETS["spl2020"].field
    w = _world(
        f, Point(0.0, 0.0), [(0.0, 0.0), (2.0, 1.5), (2.0, -1.5)], [(2.0, 1.3), (2.2, 1.6), (4.4, 0.0)]
    )
    r = rate_passes(w, Point(0.0, 0.0), np.array([[2.0, 1.5], [2.0, -1.5]]), False)
    assert r[1] > 2 * r[0]


def test_keep_away_prefers_the_side_away_from_the_opponent() -> None:
    f = PRESETS["spl2020"].field
    w = _world(f, Point(0.0, 0.0), [(0.0, 0.0)], [(0.4, 0.0)])
    r = keep_away_ratings(w, np.array([[-0.4, 0.0], [0.3, 0.0]]), None)
    assert r[0] > r[1]
    far = keep_away_ratings(w, np.array([[-2.0, 0.0]]), None)  # outside the 0.5 m circle
    assert far[0] < 0.01


def test_top_zones_are_best_first_and_apart_seen_from_the_ball() -> None:
    pts = np.array([[2.0, 0.0], [2.0, 0.1], [0.0, 2.0], [-1.0, -1.0]])
    rating = np.array([0.9, 0.8, 0.5, 0.7])
    got = top_zones(pts, rating, 3, Point(0.0, 0.0), [], 20.0)
    assert got == [0, 3, 2]  # zone 1 is 3 degrees from zone 0
    assert top_zones(pts, rating, 1, Point(0.0, 0.0), [Point(3.0, 0.0)], 20.0) == [3]


def test_the_lattice_covers_eighteen_zones_evenly() -> None:
    f = PRESETS["spl2023"].field
    pts, zones = zone_lattice(f)
    assert sorted(set(zones.tolist())) == list(range(18))
    assert np.all(np.bincount(zones) == P.zone_lattice**2)
    assert np.all(np.abs(pts[:, 0]) < f.half_length)
    assert np.all(np.abs(pts[:, 1]) < f.half_width)


# ------------------------------------------------------------ possession, plays, defense geometry


def test_possession_goes_to_the_team_alone_near_the_ball_and_to_theirs_when_both_in_our_half() -> None:
    s = (0.0, 0.0, 0.0, 0.0, True)
    s = possession_update(s, 0.1, 2.0, 0.1, False, False, 0.3, 0.7)
    s = possession_update(s, 0.1, 2.0, 0.1, False, False, 0.3, 0.7)
    assert s[4] is False  # theirs: near for 0.2 s, ours not
    both = possession_update(
        possession_update(s, 0.1, 0.1, 0.1, False, False, 0.3, 0.7), 0.1, 0.1, 0.1, False, False, 0.3, 0.7
    )
    assert both[4] is True  # both near, the ball and their robots in their half
    mixed = possession_update(both, 0.1, 0.1, 0.1, False, True, 0.3, 0.7)
    assert mixed[4] is False  # ... but in ours: theirs
    t = mixed
    for _ in range(16):
        t = possession_update(t, 0.1, 1.0, 1.0, False, True, 0.3, 0.7)
    assert t[4] is True  # both far for 1.5 s: ours


@pytest.mark.parametrize(
    ("players", "theirs", "defenders"),
    [(2, 3, 0), (2, 2, 0), (4, 5, 2), (4, 3, 1), (6, 7, 2), (6, 6, 2), (3, 2, 1)],
)
def test_offense_keeps_two_defenders_one_when_they_are_short_none_with_two(
    players: int, theirs: int, defenders: int
) -> None:
    assert offense_split(players, theirs) == defenders


@settings(max_examples=60, deadline=None)
@given(f=st.sampled_from(FIELDS), o=strat.spot(3.0, 2.0, 0.1), sixth=st.sampled_from([1, 3, 5]))
def test_crease_block_points_lie_on_the_grown_area_in_the_shot_cone(
    f: FieldSpec, o: tuple[float, float], sixth: int
) -> None:
    inflate = R * P.crease_inflation
    area = own_penalty_area(f)
    front, half = area.front + inflate, area.half_width + inflate
    origin = Point(*o)
    q = block_point(f, origin, sixth, inflate)
    if origin.x <= front and abs(origin.y) <= half:
        return  # inside the grown area: the fallback's case
    if q is None:
        return
    on_front = abs(q.x - front) < 1e-9 and abs(q.y) <= half + 1e-9
    on_side = abs(abs(q.y) - half) < 1e-9 and -f.half_length <= q.x <= front + 1e-9
    assert on_front or on_side
    g = f.goal_width / 2.0
    a_pos = math.atan2(g - origin.y, -f.half_length - origin.x)
    a_neg = math.atan2(-g - origin.y, -f.half_length - origin.x)
    a_q = math.atan2(q.y - origin.y, q.x - origin.x)
    cone = abs(math.remainder(a_neg - a_pos, 2 * math.pi))
    assert abs(math.remainder(a_q - a_pos, 2 * math.pi)) == pytest.approx(cone * sixth / 6.0, abs=1e-6)


def test_the_centre_block_point_in_front_halves_the_cone() -> None:
    f = PRESETS["spl2020"].field
    q = block_point(f, Point(0.0, 0.0), 3, 0.2)
    assert q is not None
    assert q.y == pytest.approx(0.0, abs=1e-9)
    left, right = block_point(f, Point(0.0, 0.0), 1, 0.2), block_point(f, Point(0.0, 0.0), 5, 0.2)
    assert left is not None
    assert right is not None
    assert left.y > 0 > right.y


def test_assignments_put_two_crease_defenders_on_the_ball_first() -> None:
    f = PRESETS["spl2020"].field
    ball = Point(-1.0, 0.5)
    threats = [Point(-1.2, 0.5), Point(-2.0, -2.0), Point(3.5, 0.0)]
    a = defender_assignments(threats, ball, f, 1.0)
    assert a[0].crease
    assert a[0].target == ball
    assert all(t.target != Point(3.5, 0.0) for t in a)  # beyond L / 4: not a threat
    ratings = [t.rating for t in a]
    assert ratings == sorted(ratings, reverse=True)
    plan = crease_spots(a, 3, ball)
    creases = [(t.target, sixth) for t, sixth in plan if t.crease]
    assert creases[:2] == [(ball, 3), (ball, 1)]  # the ball at +y: the second to the +y post's side
    assert len(plan) == 3


@settings(max_examples=60, deadline=None)
@given(f=st.sampled_from(FIELDS), b=strat.spot(4.5, 3.0, 0.0))
def test_goalie_spot_is_on_the_balls_line_at_their_depths_or_at_a_post(
    f: FieldSpec, b: tuple[float, float]
) -> None:
    ball = Point(min(b[0], f.half_length), max(min(b[1], f.half_width), -f.half_width))
    s = f.length / 9.0
    q = goalie_spot(f, ball, s, R)
    area = own_penalty_area(f)
    snap = -f.half_length + (area.front - area.goal_line) / 2.0
    if ball.x < snap:
        assert q == Point(
            -f.half_length + R,
            math.copysign(f.goal_width / 2.0, ball.y) if ball.y > 0 else -f.goal_width / 2.0,
        )
        return
    depth = math.hypot(q.x + f.half_length, q.y)
    ref = 0.3 * s if ball.x >= 0 else (0.3 + (ball.x - snap) / (0.0 - snap) * 0.4) * s
    assert depth == pytest.approx(ref)
    cross = (q.x + f.half_length) * ball.y - q.y * (ball.x + f.half_length)
    assert cross == pytest.approx(0.0, abs=1e-9)


@given(q=strat.spot(4.5, 3.0, 0.0), a=strat.spot(4.5, 3.0, 0.0), b=strat.spot(4.5, 3.0, 0.0))
def test_closest_on_segment_beats_every_sampled_point(
    q: tuple[float, float], a: tuple[float, float], b: tuple[float, float]
) -> None:
    c = closest_on_segment(Point(*q), Point(*a), Point(*b))
    d = Point(*q).distance_to(c)
    for i in range(101):
        t = i / 100
        p = Point(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        assert d <= Point(*q).distance_to(p) + 1e-9


def test_outside_area_moves_a_point_in_our_area_to_its_nearer_edge() -> None:
    f = PRESETS["spl2020"].field
    area = own_penalty_area(f)
    assert outside_area(f, Point(0.0, 0.0), 0.1) == Point(0.0, 0.0)
    q = outside_area(f, Point(area.front - 0.05, 0.2), 0.1)
    assert q == Point(area.front + 0.1, 0.2)
    side = outside_area(f, Point(-4.3, area.half_width - 0.02), 0.1)
    assert side == Point(-4.3, area.half_width + 0.1)


# ------------------------------------------------------------ scenes


def _opps(n: int) -> list[tuple[int, Pose]]:
    spots = [(4.2, 0.0), (2.5, 2.2), (1.0, -2.3), (3.0, -1.8), (0.5, 2.6), (2.0, 0.9), (-1.0, -2.6)]
    return [(k + 1, Pose(x, y, math.pi)) for k, (x, y) in enumerate(spots[:n])]


def _by_role(out: dict[int, tuple[RobotCommand, Annotation]]) -> dict[str, list[int]]:
    roles: dict[str, list[int]] = {}
    for n, (_, a) in out.items():
        roles.setdefault(a.role, []).append(n)
    return roles


@pytest.mark.parametrize(("preset", "k"), [("spl2009", 3), ("spl2020", 5), ("spl2023", 7)])
def test_one_attacker_one_goalie_the_rest_placed_at_3_5_7(preset: str, k: int) -> None:
    own = {n: p for n, p in OWN7.items() if n <= k}
    f = PRESETS[preset].field
    s = f.length / 9.0
    own = {n: Pose(p.x * s, p.y * s, p.theta) for n, p in own.items()}
    out = team_thinks(
        "thunderbots",
        preset,
        own,
        Point(0.5 * s, 0.2 * s),
        [(n, Pose(x * s, y * s, t)) for n, (x, y, t) in [(a, (p.x, p.y, p.theta)) for a, p in _opps(k)]],
    )
    roles = _by_role(out)
    assert roles["G"] == [1]
    assert len(roles["K"]) == 1  # the one attacker: the field player nearest the ball
    assert roles["K"] == [2]
    others = [out[n][1] for n in roles.get("P", [])]
    assert len(others) == k - 2
    spots = [a.positioning_target for a in others]
    assert all(t is not None for t in spots)
    assert len({(round(t.x, 3), round(t.y, 3)) for t in spots if t is not None}) == len(spots)  # distinct


def test_an_open_striker_shoots_into_the_goal() -> None:
    own = {1: Pose(-4.2, 0.0), 2: Pose(2.0, 0.1), 3: Pose(-1.0, 1.0)}
    out = team_thinks("thunderbots", "spl2020", own, Point(2.3, 0.1), [(1, Pose(4.3, 0.5, math.pi))])
    cmd, ann = out[2]
    assert ann.role == "K"
    assert ann.mode == "shoot"
    assert ann.chosen_kick is not None
    assert cmd.kick is None or cmd.kick.distance == pytest.approx(4.5)
    t = ann.positioning_target
    assert t is not None
    assert t.x == pytest.approx(4.5)
    assert abs(t.y) <= 0.75
    assert t.y < 0.0  # their goalie stands at +0.5: the wider stretch is the -y side


def test_a_walled_striker_does_not_shoot() -> None:
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.7, 0.0), 3: Pose(-1.0, 1.5), 4: Pose(-1.0, -1.5)}
    wall = [(1, Pose(4.3, 0.0, math.pi)), (2, Pose(1.6, -0.15, math.pi)), (3, Pose(1.6, 0.15, math.pi))]
    out = team_thinks("thunderbots", "spl2020", own, Point(1.0, 0.0), wall)
    _, ann = out[2]
    assert ann.role == "K"
    assert ann.mode in {"pass", "keepaway"}


@pytest.mark.parametrize(
    "ball", [Point(3.0, 1.0), Point(-2.0, -1.5), Point(0.0, 2.5), Point(-3.0, 0.5), Point(-4.3, 2.0)]
)
def test_the_goalie_stays_home(ball: Point) -> None:
    out = team_thinks("thunderbots", "spl2023", OWN7, ball, _opps(7))
    _, ann = out[1]
    f = PRESETS["spl2023"].field
    assert ann.role == "G"
    t = ann.positioning_target
    assert t is not None
    assert own_penalty_area(f).contains(t)


def _twice(
    preset: str, own: dict[int, Pose], ball: Point, opps: list[tuple[int, Pose]]
) -> dict[int, Annotation]:
    """Each robot thinks at t = 0 and t = 0.3 s (possession needs time); the second annotation."""
    out = {}
    for n, pose in own.items():
        mates = [(m, p) for m, p in own.items() if m != n]
        brain = make_thunderbots(n, PRESETS[preset], np.random.default_rng(0))
        for t in (0.0, 0.1, 0.2, 0.3):
            _, ann = brain.think(perception(pose, ball, mates, opps, number=n, time=t))
        out[n] = ann
    return out


def test_with_their_robot_on_the_ball_everyone_defends_in_front_of_our_goal() -> None:
    f = PRESETS["spl2023"].field
    ball = Point(-1.5, 0.5)
    opps = [(1, Pose(4.2, 0.0, math.pi)), (2, Pose(-1.3, 0.5, math.pi)), (3, Pose(-0.5, -1.5, math.pi)),
            (4, Pose(0.5, 1.5, math.pi)), (5, Pose(2.0, 0.0, math.pi))]  # fmt: skip
    own = {n: p for n, p in OWN7.items() if n <= 5}
    out = _twice("spl2023", own, ball, opps)
    modes = {n: a.mode for n, a in out.items() if n != 1}
    assert all(m in {"crease", "passdef", "shadow", "shadowball", "steal"} for m in modes.values()), modes
    assert sum(m == "crease" for m in modes.values()) == 2
    creases = [a.positioning_target for n, a in out.items() if a.mode == "crease"]
    area = own_penalty_area(f)
    assert all(t is not None and t.x <= area.front + 0.3 for t in creases)


def test_the_attacker_leaves_a_ball_in_our_area_to_the_goalie() -> None:
    own = {1: Pose(-4.2, 0.0), 2: Pose(-3.0, 0.3), 3: Pose(0.0, 1.0)}
    out = team_thinks("thunderbots", "spl2020", own, Point(-4.0, 0.3), [(1, Pose(4.2, 0.0, math.pi))])
    assert out[2][1].mode == "leave"
    assert out[1][1].mode == "clear"


def test_same_seed_same_thinks() -> None:
    preset = PRESETS["spl2023"]
    runs = []
    for _ in range(2):
        brains = {n: make_thunderbots(n, preset, np.random.default_rng(5)) for n in OWN7}
        seq = []
        for t in range(6):
            ball = Point(-1.0 + 0.3 * t, 0.2)
            for n, b in brains.items():
                mates = [(m, p) for m, p in OWN7.items() if m != n]
                cmd, ann = b.think(perception(OWN7[n], ball, mates, _opps(7), number=n, time=0.1 * t))
                seq.append((cmd, ann.mode, ann.positioning_target))
        runs.append(seq)
    assert runs[0] == runs[1]


def test_the_goalie_keeps_clearing_while_the_ball_stays_in_the_grown_area() -> None:
    preset = PRESETS["spl2020"]
    goalie = make_thunderbots(1, preset, np.random.default_rng(0))
    me, mates, opps = Pose(-4.3, 0.0), [(2, Pose(0.0, 1.0))], [(1, Pose(4.2, 0.0, math.pi))]
    ball = Point(-4.0, 0.3)
    _, a = goalie.think(perception(me, ball, mates, opps, number=1, time=0.0))
    assert a.mode == "clear"  # slow, in our area: their pivot chip
    moving = dataclasses.replace(
        perception(me, ball, mates, opps, number=1, time=0.1), ball_velocity=Point(-0.4, 0.0)
    )
    _, a = goalie.think(moving)
    assert a.mode == "clear"  # the chip state holds: no panic while the ball is in the area
    fresh = make_thunderbots(1, preset, np.random.default_rng(0))
    shot = dataclasses.replace(
        perception(me, Point(-2.0, 0.2), mates, opps, number=1, time=0.0), ball_velocity=Point(-1.0, -0.05)
    )
    _, a = fresh.think(shot)
    assert a.mode == "panic"
    t = a.positioning_target
    assert t is not None
    assert t == closest_on_segment(Point(me.x, me.y), Point(-2.0, 0.2), Point(-4.5, 0.2 - 0.05 * 2.5))
