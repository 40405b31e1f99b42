"""The cyrus team: Cyrus' formations, evaluator, danger, shoot check, chain choice, block and unmark."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.spec import BallSpec
from soccermdp.domain.sim.types import GamePhase, Perception, SeenRobot
from soccermdp.domain.teams.cyrus import (
    DANGER,
    ROLE_NAMES,
    TABLES,
    Candidate,
    FieldEvaluator,
    block_point,
    can_shoot_from,
    chain_choice,
    danger,
    first_actions,
    home_positions,
    make_cyrus,
    offside_line,
    role_set,
    scale,
    situation,
    unmark_spot,
)
from soccermdp.domain.teams.helios import DEFAULT_HELIOS, course_margin
from tests.domain.skills.kinematic import perception

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]
F = PRESETS["spl2009"].field
S = scale(F)
CONTROL, GOALIE = DEFAULT_HELIOS.control, DEFAULT_HELIOS.goalie_control


def _xy(*pts: tuple[float, float]) -> np.ndarray:
    return np.array(pts, dtype=np.float64).reshape(-1, 2)


# ---------------------------------------------------------------- plain references


def shoot_reference(
    field: FieldSpec, pos: tuple[float, float], is_self: bool, opps: list[tuple[float, float, bool]]
) -> bool:
    """FieldAnalyzer::can_shoot_from, line by line (angles in degrees, the early break kept)."""
    s = field.half_length / 52.5
    hx, hg = field.half_length, field.goal_width / 2
    if math.hypot(hx - pos[0], pos[1]) > 17.0 * s:
        return False
    minus = math.degrees(math.atan2(-hg + 0.5 * s - pos[1], hx - pos[0]))
    plus = math.degrees(math.atan2(hg - 0.5 * s - pos[1], hx - pos[0]))
    cands = []
    for ox, oy, goalie in opps:
        d = math.hypot(ox - pos[0], oy - pos[1])
        if d > 20.0 * s:
            continue
        control = GOALIE if goalie else CONTROL
        angle = math.degrees(math.atan2(oy - pos[1], ox - pos[0]))
        cands.append((angle, math.degrees(math.asin(min(control / d, 1.0)))))
    thr = 20.0 if is_self else 15.0
    width = abs((plus - minus + 180.0) % 360.0 - 180.0)
    step = max(2.0, width / 10.0)
    best, a = 0.0, 0.0
    while a < width + 0.001:
        shot = minus + a
        low = 180.0
        for ang, hide in cands:
            diff = abs((ang - shot + 180.0) % 360.0 - 180.0) - (hide if is_self else hide * 0.5)
            if diff < low:
                low = diff
                if low < thr:
                    break
        best = max(best, low)
        a += step
    return best >= thr


def danger_reference(
    ball_x: float, target: tuple[float, float], field_opps: list[tuple[float, float]]
) -> float:
    base = [20, 10, 5, 3, 2, 1, 0]
    factor = 1.0 if ball_x < -20 * S else 0.5 if ball_x < 20 * S else 0.25
    d = min((math.hypot(target[0] - x, target[1] - y) for x, y in field_opps), default=100.0)
    return base[int(min(d / S, 6.0))] * factor * S


# ---------------------------------------------------------------- formation and strategy


def test_role_sets_take_distinct_cyrus_roles_for_every_team_size() -> None:
    assert role_set(1) == (6,)  # the defensive half stays when only one robot is off the ball
    assert role_set(2) == (6, 11)
    for n in range(1, 13):
        roles = role_set(n)
        assert len(roles) == n
        assert all(r in ROLE_NAMES for r in roles)
        if n <= 10:
            assert len(set(roles)) == n
        if n >= 3:
            assert {2, 3, 11} <= set(roles)  # two centre backs and the centre forward


def test_tables_are_cyrus_formations_resampled() -> None:
    # samples are reproduced exactly; ball at the centre spot (normal): backs behind, forwards ahead
    normal = TABLES["normal"]
    centre = normal.interpolate((0.0, 0.0))
    assert centre.shape == (10, 2)
    assert centre[0, 0] < centre[4, 0] < centre[9, 0]  # CB-L behind DH behind CF
    assert centre[0, 1] > 0  # the left centre back on our left (+y)
    assert centre[1, 1] < 0
    assert centre[7, 1] > 0.5  # the side forwards wide
    assert centre[8, 1] < -0.5
    # the ball in their half pulls the whole team up
    ahead = normal.interpolate((0.5, 0.0))
    assert (ahead[:, 0] > centre[:, 0] - 1e-9).all()
    for kind in ("offense", "defense"):
        assert TABLES[kind].positions.shape == normal.positions.shape


@pytest.mark.parametrize(
    ("our", "their", "kind"),
    [
        (0.3, 0.3, "normal"), (0.1, 0.1 + 2.2 * S, "offense"), (0.1 + 2.2 * S, 0.1, "defense"),
        (0.1, 0.15, "normal"),
    ],
)
def test_situation_switches_on_two_steps_of_possession(our: float, their: float, kind: str) -> None:
    assert situation(our, their, S) == kind


def test_offside_line_is_the_second_last_opponent_or_the_ball() -> None:
    opps = _xy((2.9, 0.0), (1.5, 0.3), (0.4, -1.0))
    assert offside_line(Point(0.0, 0.0), opps) == 1.5
    assert offside_line(Point(2.0, 0.0), opps) == 2.0
    assert offside_line(Point(-1.0, 0.0), _xy((-2.0, 0.0), (-2.5, 0.0))) == 0.0
    assert offside_line(Point(0.2, 0.0), _xy((1.0, 0.0))) == 1.0


def test_home_positions_stop_short_of_the_offside_line() -> None:
    ball = Point(1.0, 0.5)
    free = home_positions(F, ball, role_set(5), "offense", 10.0)
    capped = home_positions(F, ball, role_set(5), "offense", 1.2)
    for a, b in zip(free, capped, strict=True):
        assert b.x == pytest.approx(min(a.x, 1.2 - S))
        assert b.y == a.y
    uv = TABLES["offense"].interpolate((ball.x / F.half_length, ball.y / F.half_width))
    for p, r in zip(free, role_set(5), strict=True):
        assert p == Point(float(uv[r - 2, 0]) * 3.0, float(uv[r - 2, 1]) * 2.0)


# ---------------------------------------------------------------- evaluator pieces


@settings(max_examples=150, deadline=None)
@given(
    st.sampled_from(FIELDS),
    st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1)), min_size=1, max_size=6),
    st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.booleans()), max_size=6),
    st.booleans(),
)
def test_can_shoot_from_matches_the_plain_loop(
    field: FieldSpec, pos: list[tuple[float, float]], opps: list[tuple[float, float, bool]], is_self: bool
) -> None:
    hx, hy = field.half_length, field.half_width
    pts = [(0.5 * hx + 0.5 * hx * u, v * hy) for u, v in pos]  # their half: some near the goal
    ops = [(0.6 * hx + 0.4 * hx * u, v * hy, g) for u, v, g in opps]
    got = can_shoot_from(
        field, _xy(*pts), np.full(len(pts), is_self), _xy(*[(x, y) for x, y, _ in ops]),
        np.array([GOALIE if g else CONTROL for _, _, g in ops]),
    )
    assert got.tolist() == [shoot_reference(field, p, is_self, ops) for p in pts]


def test_can_shoot_from_is_blocked_by_a_keeper_in_the_mouth_for_a_mate_but_not_an_empty_goal() -> None:
    pos = _xy((2.5, 0.0))
    assert can_shoot_from(F, pos, np.array([True]), np.zeros((0, 2)), np.zeros(0)).tolist() == [True]
    wall = _xy((2.8, -0.45), (2.8, -0.15), (2.8, 0.15), (2.8, 0.45))
    assert can_shoot_from(F, pos, np.array([False]), wall, np.full(4, GOALIE)).tolist() == [False]
    far = can_shoot_from(F, _xy((0.0, 0.0)), np.array([True]), np.zeros((0, 2)), np.zeros(0))
    assert far.tolist() == [False]  # beyond 17 m


@settings(max_examples=100, deadline=None)
@given(
    st.floats(-3, 3),
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=1, max_size=5),
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), max_size=5),
)
def test_danger_matches_cyrus_table(
    ball_x: float, targets: list[tuple[float, float]], opps: list[tuple[float, float]]
) -> None:
    got = danger(F, Point(ball_x, 0.0), _xy(*targets), _xy(*opps))
    assert got.tolist() == pytest.approx([danger_reference(ball_x, t, opps) for t in targets])
    assert DANGER[0] == 20.0


def test_evaluator_without_opponents_ahead_rates_x_plus_closeness_to_their_goal() -> None:
    ball, me = Point(1.0, 0.0), Point(0.95, 0.0)
    opps = _xy((-2.0, 1.0), (-2.0, -1.0), (2.9, 1.9))  # nobody between me and the goal mouth
    goalies, controls = np.array([False, False, True]), np.array([CONTROL, CONTROL, GOALIE])
    ev = FieldEvaluator(F, ball, me, _xy((0.0, 1.0)), opps, goalies, controls)
    t = _xy((1.2, 0.3), (-1.0, 1.0), (3.5, 1.9), (3.05, 0.2))
    v = ev.values(t, np.zeros(4, dtype=bool))

    def goal(x: float, y: float) -> float:
        return x + max(0.0, 40 * S - math.hypot(3.0 - x, y))

    assert v[0] == pytest.approx(goal(1.2, 0.3))  # 1.8 m out: too far to shoot from
    assert v[1] == pytest.approx(goal(-1.0, 1.0))
    assert v[2] == -np.inf  # off the pitch
    assert v[3] == 1.0e7  # in their goal


def test_evaluator_takes_the_freest_voronoi_point_when_an_opponent_blocks_the_way() -> None:
    ball, me = Point(1.2, 0.0), Point(1.15, 0.0)  # x 21 m (rcss): the Voronoi branch
    opps = _xy((2.0, 0.1), (1.8, 1.2), (1.7, -1.3), (2.9, 0.0))
    goalies = np.array([False, False, False, True])
    mates = _xy((0.6, 0.8), (0.3, -0.9))
    ev = FieldEvaluator(F, ball, me, mates, opps, goalies, np.array([CONTROL] * 3 + [GOALIE]))
    assert ev.points.shape[0] > 0
    target = _xy((1.5, 0.2))
    best = ev.best_points(target)[0]
    # the plain rule: of the points not more than 5 (vertices) / 25 m (crossings) behind, within 34 m,
    # the one maximising (nearest opponent - nearest of us)
    ok = [
        i for i, p in enumerate(ev.points.tolist())
        if p[0] >= 1.5 - ev.point_back[i] and math.hypot(p[0] - 1.5, p[1] - 0.2) <= 34 * S
    ]
    assert ok
    i = max(ok, key=lambda i: (ev.point_score[i], -i))
    assert best.tolist() == ev.points[i].tolist()
    # the score is the rule's for that point
    p = ev.points[i]
    their = min(math.hypot(p[0] - x, p[1] - y) for x, y in opps.tolist())
    ours = min(math.hypot(p[0] - x, p[1] - y) for x, y in mates.tolist())
    mine = math.hypot(p[0] - me.x, p[1] - me.y)
    if me.x < p[0] and mine > 7 * S and mine < ours:
        ours = mine
    assert ev.point_score[i] == pytest.approx(their - ours)


# ---------------------------------------------------------------- the chain


def test_chain_passes_to_a_mate_who_can_shoot_rather_than_dribbling() -> None:
    ball, me = Point(0.5, 0.0), Point(0.4, 0.0)
    mates = _xy((2.3, 0.0))
    opps = _xy((-2.0, 1.5), (-2.0, -1.5), (2.9, 0.9))
    goalies = np.array([False, False, True])
    controls = np.array([CONTROL, CONTROL, GOALIE])
    kicks = PRESETS["spl2009"].decision.kicks
    cands = first_actions(F, ball, me, mates, opps, controls, kicks, 0.2, BallSpec().deceleration)
    assert {c.mode for c in cands} >= {"pass", "dribble"}
    ev = FieldEvaluator(F, ball, me, mates, opps, goalies, controls)
    chosen = chain_choice(ev, ball, cands)
    assert chosen is not None
    c, value = chosen
    assert c.mode == "pass"
    assert can_shoot_from(F, _xy((c.target.x, c.target.y)), np.array([False]), opps, controls)[0]
    assert value > 9.0e6  # pass, then shoot: 1e7 less the danger


def test_first_actions_are_safe_and_on_the_field() -> None:
    ball, me = Point(-0.5, 0.3), Point(-0.6, 0.3)
    opps = _xy((0.0, 0.3), (-0.3, -0.6), (2.8, 0.0))
    controls = np.array([CONTROL, CONTROL, GOALIE])
    kicks = PRESETS["spl2009"].decision.kicks
    cands = first_actions(F, ball, me, _xy((-1.5, -1.0), (0.8, 1.4)), opps, controls, kicks, 0.2, 0.3)
    for c in cands:
        assert F.contains(c.target.x, c.target.y, -0.1)
        assert course_margin(ball, c.target, c.distance, opps, controls, 0.2, 0.3, DEFAULT_HELIOS.step) > 0.0
        if c.mode == "dribble":
            assert abs(c.direction) <= math.radians(100.0) + 1e-9  # x < 16 m: not backwards
        if c.mode == "selfpass":
            assert abs(c.direction) <= math.radians(85.0) + 1e-9
            assert c.distance > min(kicks)


def test_behind_minus_27_m_the_chain_must_beat_the_ball_where_it_is() -> None:
    back = Candidate("dribble", math.pi, 0.75, Point(-2.75, 0.0), True)
    opps, goalies, controls = _xy((2.0, 0.0)), np.array([False]), np.array([CONTROL])
    deep = Point(-2.0, 0.0)  # -35 m
    ev = FieldEvaluator(F, deep, deep, np.zeros((0, 2)), opps, goalies, controls)
    assert chain_choice(ev, deep, [back]) is None
    mid = Point(-1.0, 0.0)  # -17.5 m: any chain beats doing nothing
    back2 = Candidate("dribble", math.pi, 0.75, Point(-1.75, 0.0), True)
    ev2 = FieldEvaluator(F, mid, mid, np.zeros((0, 2)), opps, goalies, controls)
    chosen = chain_choice(ev2, mid, [back2])
    assert chosen is not None
    assert chosen[0] is back2
    assert chain_choice(ev2, mid, []) is None


# ---------------------------------------------------------------- block and unmark


def block_reference(
    ball: tuple[float, float], blockers: list[tuple[int, tuple[float, float]]], reach: float
) -> tuple[int, tuple[float, float]] | None:
    hx, hy = F.half_length, F.half_width
    step = 1.05 * S
    start = math.ceil(max(reach, 0.0) / step)
    x, y = ball
    for cycle in range(start + 1, start + 41):
        best, best_dir = -1e9, -180.0
        for k in range(36):
            d = -180.0 + 10.0 * k
            tx, ty = x + 10 * S * math.cos(math.radians(d)), y + 10 * S * math.sin(math.radians(d))
            if abs(tx) > hx or abs(ty) > hy:
                continue
            sc = -tx + max(0.0, 40 * S - math.hypot(tx + 50 * S, ty))
            if sc > best:
                best, best_dir = sc, d
        x += 0.7 * S * math.cos(math.radians(best_dir))
        y += 0.7 * S * math.sin(math.radians(best_dir))
        for n, (px, py) in blockers:
            if math.ceil(math.hypot(px - x, py - y) / step) <= cycle:
                return n, (x, y)
    return None


@settings(max_examples=60, deadline=None)
@given(
    st.tuples(st.floats(-2.9, 0.0), st.floats(-1.9, 1.9)),
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2)), min_size=1, max_size=4),
    st.floats(0.0, 0.5),
)
def test_block_point_matches_the_plain_simulation(
    ball: tuple[float, float], pts: list[tuple[float, float]], reach: float
) -> None:
    blockers = [(n + 2, p) for n, p in enumerate(pts)]
    got = block_point(F, Point(*ball), [(n, Point(*p)) for n, p in blockers], reach)
    want = block_reference(ball, blockers, reach)
    if want is None:
        assert got is None
    else:
        assert got is not None
        assert got[0] == want[0]
        assert got[1].x == pytest.approx(want[1][0])
        assert got[1].y == pytest.approx(want[1][1])


def test_the_blocker_on_the_way_to_our_goal_blocks_in_front_of_it() -> None:
    got = block_point(F, Point(-1.0, 0.5), [(2, Point(1.0, 1.5)), (3, Point(-2.0, 0.2))], 0.1)
    assert got is not None
    n, p = got
    assert n == 3
    assert p.x < -1.0  # on the dribble towards our goal


def test_unmark_spot_keeps_cyrus_limits_and_its_passes_are_safe() -> None:
    home, me = Point(1.0, -0.8), Point(1.0, -0.8)
    ball = Point(-0.2, 0.3)
    mates = _xy((-0.2, 0.3), (-2.8, 0.0))
    opps = _xy((0.3, -1.6), (0.2, 0.9), (2.8, 0.0))
    controls = np.array([CONTROL, CONTROL, GOALIE])
    spot = unmark_spot(F, me.x, me.y, 0.0, 11, home, ball, mates, opps, controls, 1.5, 0.2, 0.3)
    assert spot is not None
    assert spot.x <= 1.5
    assert spot.distance_to(home) <= 7 * S + 1e-9
    assert min(math.hypot(spot.x - x, spot.y - y) for x, y in mates.tolist()) >= 8 * S - 1e-9
    assert course_margin(ball, spot, ball.distance_to(spot), opps, controls, 0.2, 0.3, 0.02) > -0.05
    # every spot covered: an opponent on top of each candidate ring
    angles = np.radians(np.arange(-180, 180, 20)).tolist()
    ring = [(me.x + r * S * math.cos(a), me.y + r * S * math.sin(a)) for r in range(2, 8) for a in angles]
    crowd = _xy(*ring)
    covered = np.full(len(ring), CONTROL)
    none = unmark_spot(F, me.x, me.y, 0.0, 11, home, ball, mates, crowd, covered, 1.5, 0.2, 0.3)
    assert none is None


# ---------------------------------------------------------------- the brain


def _team(field: str = "spl2009") -> dict[int, object]:
    p = PRESETS[field]
    return {n: make_cyrus(n, p, np.random.default_rng(3)) for n in range(1, p.robots_per_team + 1)}


def _see(
    me: int, own: dict[int, Pose], opp: dict[int, Pose], ball: Point | None, t: float = 0.0
) -> Perception:
    mates = [(n, q) for n, q in own.items() if n != me]
    return perception(own[me], ball, mates, list(opp.items()), number=me, time=t)


def test_goalie_guards_and_the_nearest_kicks_with_an_open_goal() -> None:
    own = {1: Pose(-2.8, 0.0), 2: Pose(2.2, 0.0), 3: Pose(-1.0, 1.0)}
    opp = {1: Pose(2.9, 1.8, math.pi), 2: Pose(-2.0, 1.0, math.pi), 3: Pose(-2.0, -1.0, math.pi)}
    team = _team()
    ball = Point(2.3, 0.0)
    _, a1 = team[1].think(_see(1, own, opp, ball))  # type: ignore[attr-defined]
    _, a2 = team[2].think(_see(2, own, opp, ball))  # type: ignore[attr-defined]
    assert a1.role == "G"
    assert (a2.role, a2.mode) == ("K", "shoot")


@pytest.mark.parametrize("field", ["spl2009", "spl2020", "spl2023"])
def test_with_more_robots_the_others_take_distinct_cyrus_roles(field: str) -> None:
    p = PRESETS[field]
    n = p.robots_per_team
    hx = p.field.half_length
    own = {1: Pose(-hx + 0.2, 0.0)} | {k: Pose(-0.3 * k, 0.4 * (k % 3 - 1)) for k in range(2, n + 1)}
    # their players next to the ball: possession theirs, no unmarking; the ball at x 0: no block
    opp = {1: Pose(hx - 0.2, 0.0, math.pi)}
    opp |= {k: Pose(0.05 + 0.02 * k, 0.02 * k, math.pi) for k in range(2, n + 1)}
    ball = Point(0.0, 0.0)
    team = _team(field)
    modes = {k: team[k].think(_see(k, own, opp, ball))[1] for k in own}  # type: ignore[attr-defined]
    assert modes[1].role == "G"
    kickers = [k for k, a in modes.items() if a.role == "K"]
    assert kickers == [2]  # the nearest field player
    others = sorted((k, a.mode) for k, a in modes.items() if a.role == "P")
    roles = role_set(n - 2)
    assert [m for _, m in others] == [ROLE_NAMES[r] for r in roles]
    # each stands at its home in the defense formation (they reach the ball two steps sooner)
    ours = min(math.hypot(q.x, q.y) for q in own.values())
    theirs = min(math.hypot(q.x, q.y) for q in opp.values())
    kind = situation(ours, theirs, scale(p.field))
    offside_x = offside_line(ball, np.array([(q.x, q.y) for q in opp.values()]))
    homes = home_positions(p.field, ball, roles, kind, offside_x)
    for (k, _), h in zip(others, homes, strict=True):
        t = modes[k].positioning_target
        assert t is not None
        assert t.x == pytest.approx(min(max(h.x, -hx + 0.15), hx - 0.15))


def test_deep_in_our_half_the_player_on_the_dribble_path_blocks() -> None:
    own = {1: Pose(-2.8, 0.0), 2: Pose(-1.3, 0.4), 3: Pose(-2.4, 0.1)}
    opp = {1: Pose(2.8, 0.0, math.pi), 2: Pose(-1.45, 0.0, math.pi), 3: Pose(0.5, 1.0, math.pi)}
    ball = Point(-1.5, 0.0)  # -26 m
    team = _team()
    _, a3 = team[3].think(_see(3, own, opp, ball))  # type: ignore[attr-defined]
    _, a2 = team[2].think(_see(2, own, opp, ball))  # type: ignore[attr-defined]
    assert a2.role == "K"
    assert (a3.role, a3.mode) == ("P", "block")
    assert a3.positioning_target is not None
    assert a3.positioning_target.x < ball.x


def test_deterministic_and_no_crash_on_edge_cases() -> None:
    own = {1: Pose(-2.8, 0.0), 2: Pose(0.0, 0.5), 3: Pose(-1.0, -0.5)}
    opp = {1: Pose(2.8, 0.0, math.pi), 2: Pose(0.5, 0.0, math.pi), 3: Pose(1.0, 1.0, math.pi)}
    balls = [Point(3.0, 0.0), Point(-3.0, 2.0), Point(0.0, -2.0), None, Point(2.95, 0.69), Point(-2.99, 0.0)]
    runs = []
    for _ in range(2):
        team = _team()
        out = []
        for t, b in enumerate(balls):
            for k in own:
                cmd, ann = team[k].think(_see(k, own, opp, b, 0.1 * t))  # type: ignore[attr-defined]
                assert all(math.isfinite(v) for v in (cmd.vx, cmd.vy, cmd.omega))
                out.append((cmd, ann.role, ann.mode))
        runs.append(out)
    assert runs[0] == runs[1]
    # penalised team-mates and opponents are left out; no opponents at all
    seen = Perception(
        time=0.0, phase=GamePhase.PLAYING, me=SeenRobot(3, Pose(-1.0, 0.0)),
        teammates=(SeenRobot(1, Pose(-2.8, 0.0), goalie=True), SeenRobot(2, Pose(0.0, 0.0), penalised=True)),
        opponents=(SeenRobot(2, Pose(0.0, 0.2), penalised=True),), ball=Point(0.5, 0.0),
        ball_velocity=Point(0.0, 0.0), our_kickoff=False,
    )
    _, ann = _team()[3].think(seen)  # type: ignore[attr-defined]
    assert ann.role == "K"  # the only field player left
