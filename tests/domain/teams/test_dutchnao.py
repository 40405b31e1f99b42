"""The dutchnao team: the nearest robot plays the ball, the others stop 0.4 m before it, the keeper dives."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim.types import BodySpec, SeenRobot
from soccermdp.domain.skills.kick import kick_standoff
from soccermdp.domain.teams.dutchnao import (
    DEFAULT_DUTCHNAO,
    DutchNaoBrain,
    DutchNaoParams,
    ball_handler,
    clear_turn,
    dive_offset,
    dive_point,
    keep_distance_pose,
    kick_angle,
    kick_direction,
    make_dutchnao,
    scale,
    seen_goal,
)
from tests.domain.skills.kinematic import perception
from tests.domain.teams.scenes import OWN7, team_thinks

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]
SPL2009 = PRESETS["spl2009"]


# ------------------------------------------------------------ plain references (their Python)


def _ref_dir(old: list[tuple[float, float]], new: list[tuple[float, float]]) -> float | None:
    """``BallFoundKeep`` as written: means of three, speed,
    ``dir = (yold - ynew) * xnew / (xold - xnew) - ynew``."""
    xold = sum(p[0] for p in old) / 3
    yold = sum(p[1] for p in old) / 3
    xnew = sum(p[0] for p in new) / 3
    ynew = sum(p[1] for p in new) / 3
    distold = math.sqrt(xold**2 + yold**2)
    distnew = math.sqrt(xnew**2 + ynew**2)
    speed = distold - distnew
    if speed > 0.23 or (distnew < 0.8 and speed > 0.05):
        return (yold - ynew) * xnew / (xold - xnew) - ynew
    return None


def _ref_sweep(
    view: Point, heading: float, f: FieldSpec, sweep: float
) -> tuple[str, tuple[float, ...]] | None:
    """A head sweep in 2000 small steps from -sweep to +sweep: posts enter the view one by one;
    the first goal whose second post enters is the goal (left post first), else the first post."""
    g = 0.5 * f.goal_width
    posts = [
        ("theirs", Point(f.half_length, -g)),
        ("theirs", Point(f.half_length, g)),
        ("ours", Point(-f.half_length, -g)),
        ("ours", Point(-f.half_length, g)),
    ]
    bearing = {
        i: wrap_angle(math.atan2(q.y - view.y, q.x - view.x) - heading) for i, (_, q) in enumerate(posts)
    }
    seen: dict[str, list[float]] = {"theirs": [], "ours": []}
    first: tuple[str, tuple[float, ...]] | None = None
    done: set[int] = set()
    steps = 2000
    for k in range(steps + 1):
        yaw = -sweep + 2 * sweep * k / steps
        for i, (name, _) in enumerate(posts):
            if i not in done and abs(bearing[i]) <= sweep and bearing[i] <= yaw:
                done.add(i)
                seen[name].append(bearing[i])
                if first is None:
                    first = (name, (bearing[i],))
                if len(seen[name]) == 2:
                    return name, (seen[name][1], seen[name][0])
    return first


# ------------------------------------------------------------ the rules


def test_scale_is_their_6_x_4_m_field() -> None:
    assert scale(FIELDS[0]) == scale(FIELDS[0]).__class__(1.0, 1.0, 1.0)
    s = scale(FIELDS[2])
    assert (s.x, s.y) == (1.5, 1.5)
    assert math.isclose(s.d, 1.5)


@settings(max_examples=200, deadline=None)
@given(
    pts=st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2), st.booleans()), min_size=1, max_size=6),
    ball=st.tuples(st.floats(-3, 3), st.floats(-2, 2)),
    blind_me=st.booleans(),
)
def test_ball_handler_is_the_nearest_that_sees_the_ball(
    pts: list[tuple[float, float, bool]], ball: tuple[float, float], blind_me: bool
) -> None:
    robots = [(n + 2, Point(x, y)) for n, (x, y, _) in enumerate(pts)]
    sees = {n + 2: s for n, (_, _, s) in enumerate(pts)}
    me = 2
    sees[me] = not blind_me
    b = Point(*ball)
    cands = [(p.distance_to(b), n) for n, p in robots if sees[n]]
    want = min(cands)[1] if cands else me
    assert ball_handler(robots, b, sees, me) == want


def test_ball_handler_ties_go_to_the_lower_number() -> None:
    robots = [(3, Point(1.0, 0.0)), (2, Point(-1.0, 0.0))]
    assert ball_handler(robots, Point(0.0, 0.0), {}, 3) == 2


@settings(max_examples=100, deadline=None)
@given(me=st.tuples(st.floats(-4, 4), st.floats(-3, 3)), ball=st.tuples(st.floats(-4, 4), st.floats(-3, 3)))
def test_keep_distance_stands_0_4_m_before_the_ball_facing_it(
    me: tuple[float, float], ball: tuple[float, float]
) -> None:
    m, b = Point(*me), Point(*ball)
    pose = keep_distance_pose(m, b, 0.4)
    assert math.isclose(pose.point.distance_to(b), 0.4, abs_tol=1e-9)
    if m.distance_to(b) > 1e-6:
        # on the robot's side of the ball, on the line through both, facing the ball
        assert math.isclose(pose.point.distance_to(m) + 0.4, m.distance_to(b), abs_tol=1e-6) or math.isclose(
            pose.point.distance_to(m), 0.4 - m.distance_to(b), abs_tol=1e-6
        )
        assert abs(wrap_angle(pose.theta - math.atan2(b.y - pose.y, b.x - pose.x))) < 1e-6


@settings(max_examples=150, deadline=None)
@given(
    f=st.sampled_from(FIELDS),
    x=st.floats(-0.95, 0.95),
    y=st.floats(-0.95, 0.95),
    heading=st.floats(-math.pi, math.pi),
)
def test_goal_sweep_is_a_head_sweep_from_right_to_left(
    f: FieldSpec, x: float, y: float, heading: float
) -> None:
    view = Point(x * f.half_length, y * f.half_width)
    got = seen_goal(view, heading, f, DEFAULT_DUTCHNAO.sweep)
    want = _ref_sweep(view, heading, f, DEFAULT_DUTCHNAO.sweep)
    if want is None:
        assert got is None
        return
    assert got is not None
    assert got[0] == want[0]
    assert len(got[1]) == len(want[1])
    for a, b in zip(got[1], want[1], strict=True):
        assert math.isclose(a, b, abs_tol=1e-9)


def test_kick_angle_is_three_quarters_the_first_post() -> None:
    assert math.isclose(kick_angle((0.4, -0.2)), (3 * 0.4 + -0.2) / 4)
    assert kick_angle((0.3,)) == 0.3


@given(first=st.floats(-2, 2), second=st.floats(-2, 2))
def test_kick_angle_lies_between_the_posts_nearer_the_first(first: float, second: float) -> None:
    a = kick_angle((first, second))
    assert min(first, second) - 1e-12 <= a <= max(first, second) + 1e-12
    assert abs(a - first) <= abs(a - second) + 1e-12


def test_shot_from_the_centre_aims_3_to_1_between_their_posts() -> None:
    f = FIELDS[0]
    ball = Point(1.0, 0.0)
    mode, d = kick_direction(ball, 0.0, False, f)
    b = math.atan2(0.7, 2.0)  # the posts at (3, +-0.7)
    assert mode == "shoot"
    assert math.isclose(d, (3 * b - b) / 4)
    # the aim is the same however the robot came to the ball (their goal still the first found)
    mode2, d2 = kick_direction(ball, 0.6, False, f)
    assert mode2 == "shoot"
    assert math.isclose(d2, d)


def test_clear_turns_1_1_rad_away_from_a_goal_to_the_side() -> None:
    assert clear_turn(0.9) == -1.1
    assert clear_turn(0.7) == -1.1
    assert clear_turn(-0.9) == 1.1
    assert clear_turn(0.1) == 1.1
    f = FIELDS[0]
    mode, d = kick_direction(Point(-1.5, 0.0), 0.0, True, f)
    assert mode == "clear"
    assert math.isclose(d, 1.1)


def test_colour_blind_and_blind_kicks() -> None:
    f = FIELDS[0]
    # facing our own goal from their half: the only goal in the sweep is ours, and it kicks at it
    mode, d = kick_direction(Point(1.0, 0.0), math.pi, False, f)
    assert mode == "own-goal"
    assert abs(wrap_angle(d - math.pi)) < 0.3
    # a narrow sweep that sees no goal: straight ahead
    p = dataclasses.replace(DEFAULT_DUTCHNAO, sweep=0.3)
    assert kick_direction(Point(0.0, 1.5), math.pi / 2, False, f, p) == ("straight", math.pi / 2)


@settings(max_examples=200, deadline=None)
@given(
    pts=st.lists(st.tuples(st.floats(0.05, 4.0), st.floats(-2.0, 2.0)), min_size=6, max_size=6),
)
def test_dive_point_is_their_dir_negated(pts: list[tuple[float, float]]) -> None:
    old, new = pts[:3], pts[3:]
    xo, xn = sum(p[0] for p in old) / 3, sum(p[0] for p in new) / 3
    want = None if xo == xn else _ref_dir(old, new)
    got = dive_point(pts)
    if want is None:
        assert got is None
    else:
        assert got is not None
        assert math.isclose(got, -want, rel_tol=1e-9, abs_tol=1e-9)


@settings(max_examples=100, deadline=None)
@given(
    start=st.tuples(st.floats(1.0, 3.0), st.floats(-1.5, 1.5)),
    cross=st.floats(-1.0, 1.0),
    step=st.floats(0.09, 0.3),
)
def test_a_ball_rolling_straight_in_crosses_where_its_line_does(
    start: tuple[float, float], cross: float, step: float
) -> None:
    sx, sy = start
    n = math.hypot(sx, sy - cross)
    ux, uy = -sx / n, (cross - sy) / n
    pts = [(sx + k * step * ux, sy + k * step * uy) for k in range(6)]
    got = dive_point(pts)
    if abs(cross) < 0.1 and abs(sy) < 0.1 * sx and step >= 0.1:
        assert got is not None  # nearly straight in: 3 steps of 0.1 m or more are > 0.23 m nearer
    if _ref_dir(pts[:3], pts[3:]) is None:
        assert got is None  # not coming nearer fast enough (a line passing well aside)
        return
    assert got is not None
    assert math.isclose(got, cross, abs_tol=1e-6)


def test_a_slow_or_outgoing_ball_is_no_dive() -> None:
    slow = [(2.0 - 0.01 * k, 0.0) for k in range(6)]
    assert dive_point(slow) is None
    out = [(1.0 + 0.2 * k, 0.0) for k in range(6)]
    assert dive_point(out) is None
    # near the keeper (within 0.8 m) 0.05 m is enough
    near = [(0.9 - 0.03 * k, 0.1) for k in range(6)]
    assert dive_point(near) is not None
    assert dive_point(near[:5]) is None


def test_dive_or_foot_by_the_half_metre() -> None:
    assert dive_offset(0.7) == ("dive", 0.5)
    assert dive_offset(-0.5) == ("dive", -0.5)
    assert dive_offset(0.3) == ("foot", 0.3)


# ------------------------------------------------------------ scenes


def _brain(number: int, preset_name: str = "spl2009") -> DutchNaoBrain:
    return make_dutchnao(number, PRESETS[preset_name], np.random.default_rng(0))


def test_the_striker_shoots_when_lined_up() -> None:
    ball = Point(1.0, 0.2)
    _, d = kick_direction(ball, 0.0, False, FIELDS[0])
    s = kick_standoff(BodySpec())
    me = Pose(ball.x - s * math.cos(d), ball.y - s * math.sin(d), d)
    brain = _brain(2)
    cmd, ann = brain.think(perception(me, ball, [(1, Pose(-2.7, 0.0)), (3, Pose(-1.0, 1.0))], number=2))
    assert ann.role == "K"
    assert ann.mode == "shoot"
    assert cmd.kick is not None
    assert cmd.kick.distance == max(SPL2009.decision.kicks)
    assert ann.chosen_kick is not None
    assert math.isclose(math.atan2(ann.chosen_kick.target.y - ball.y, ann.chosen_kick.target.x - ball.x), d)


def test_the_striker_clears_when_the_keeper_sees_the_ball() -> None:
    ball = Point(-1.2, 0.0)
    me = Pose(-1.6, 0.0, 0.0)
    brain = _brain(2)
    cmd, ann = brain.think(perception(me, ball, [(1, Pose(-2.7, 0.0)), (3, Pose(1.0, 1.0))], number=2))
    assert ann.role == "K"
    assert ann.mode == "clear"
    assert cmd.kick is None  # it turns to the clearing direction first
    assert ann.chosen_kick is not None
    t = ann.chosen_kick.target
    assert math.isclose(math.atan2(t.y - ball.y, t.x - ball.x), 1.1)
    # with the keeper off the field (penalised) it shoots instead
    keeper = SeenRobot(1, Pose(-2.7, 0.0), goalie=True, penalised=True)
    seen = perception(me, ball, [(3, Pose(1.0, 1.0))], number=2)
    seen = dataclasses.replace(seen, teammates=(keeper, *seen.teammates))
    _, ann2 = _brain(2).think(seen)
    assert ann2.mode == "shoot"


def test_far_from_the_ball_it_walks_straight_at_it() -> None:
    brain = _brain(2)
    cmd, ann = brain.think(perception(Pose(-1.0, -1.0, math.pi / 4), Point(0.5, 0.5), number=2))
    assert ann.mode == "approach"
    assert cmd.kick is None
    assert cmd.vx > 0.0
    assert abs(cmd.vy) < 0.05
    assert abs(cmd.omega) < 0.1


def test_the_goalie_stays_home_and_never_kicks() -> None:
    brain = _brain(1)
    for t in range(5):  # a ball at rest at its feet
        cmd, ann = brain.think(perception(Pose(-2.7, 0.0, 0.0), Point(-2.52, 0.0), number=1, time=0.1 * t))
        assert ann.role == "G"
        assert ann.mode == "stance"
        assert cmd.kick is None
        assert ann.positioning_target == Point(-2.7, 0.0)
    far = _brain(1)
    cmd, ann = far.think(perception(Pose(-2.7, 0.0, 0.0), Point(1.5, 1.5), number=1))
    assert ann.mode == "stance"
    assert ann.positioning_target == Point(-2.7, 0.0)


def test_the_goalie_dives_at_a_ball_rolling_in() -> None:
    brain = _brain(1)
    keeper = Pose(-2.7, 0.0, 0.0)
    # from (-0.7, 0) towards (-2.7, 0.8) at 1.5 m/s, a sighting every 0.1 s
    sx, sy, tx, ty = -0.7, 0.0, -2.7, 0.8
    n = math.hypot(tx - sx, ty - sy)
    modes = []
    for k in range(8):
        ball = Point(sx + (tx - sx) / n * 0.15 * k, sy + (ty - sy) / n * 0.15 * k)
        _, ann = brain.think(perception(keeper, ball, number=1, time=0.1 * k))
        modes.append(ann.mode)
    assert modes[:5] == ["stance"] * 5
    assert modes[5] == "dive"  # the sixth sighting: the crossing is 0.8 m to its left
    assert brain.dive_target is not None
    assert math.isclose(brain.dive_target.y, 0.5)
    assert math.isclose(brain.dive_target.x, -2.7)
    # it holds the dive for 2 s, then goes back to its stance
    _, ann = brain.think(perception(keeper, None, number=1, time=2.4))
    assert ann.mode == "dive"
    _, ann = brain.think(perception(keeper, None, number=1, time=2.6))
    assert ann.mode == "stance"


def test_a_missed_sighting_starts_the_keepers_count_again() -> None:
    brain = _brain(1)
    keeper = Pose(-2.7, 0.0, 0.0)
    for k in range(8):
        ball = None if k == 3 else Point(-0.7 - 0.15 * k, 0.0)
        _, ann = brain.think(perception(keeper, ball, number=1, time=0.1 * k))
        assert ann.mode == "stance"  # sightings 4..7 are only four


def test_roles_at_3_5_7_one_plays_the_ball_the_others_keep_distance() -> None:
    ball = Point(0.0, 0.0)
    for name, k in (("spl2009", 3), ("spl2020", 5), ("spl2023", 7)):
        own = {n: p for n, p in OWN7.items() if n <= k}
        out = team_thinks("dutchnao", name, own, ball)
        players = {n: p for n, p in own.items() if n != 1}
        nearest = min(players, key=lambda n: (players[n].point.distance_to(ball), n))
        assert out[1][1].role == "G"
        assert out[1][1].mode == "stance"
        for n in players:
            _, ann = out[n]
            if n == nearest:
                assert ann.role == "K", (name, n)
            else:
                assert ann.role == "P", (name, n)
                assert ann.mode == "keep-distance", (name, n)
                assert ann.positioning_target is not None
                d = 0.4 * scale(PRESETS[name].field).d
                assert math.isclose(ann.positioning_target.distance_to(ball), d, abs_tol=1e-9)
        assert sum(out[n][1].role == "K" for n in own) == 1


def test_a_penalised_nearer_robot_counts_for_nothing() -> None:
    ball = Point(0.0, 0.0)
    me = Pose(-1.0, 0.0)
    near = SeenRobot(3, Pose(0.2, 0.0), penalised=True)
    seen = perception(me, ball, [(1, Pose(-2.7, 0.0))], number=2)
    seen = dataclasses.replace(seen, teammates=(*seen.teammates, near))
    _, ann = _brain(2).think(seen)
    assert ann.role == "K"


def test_blind_robot_turns_on_the_spot_and_the_coach_can_be_off() -> None:
    brain = _brain(2)
    me = Pose(0.0, 0.0)
    for t in range(17):
        cmd, ann = brain.think(perception(me, None, number=2, time=0.1 * t))
    assert ann.mode == "search"
    assert cmd.vx == 0.0
    assert cmd.vy == 0.0
    assert cmd.omega > 0.0
    # the coach off (soul.py at their last commit): both field players go for the ball
    ball = Point(0.5, 0.0)
    own = {1: Pose(-2.7, 0.0), 2: Pose(-0.5, 0.0), 3: Pose(-1.5, 0.5)}
    for n in (2, 3):
        b = _brain(n)
        b.params = DutchNaoParams(coach=False)
        mates = [(m, p) for m, p in own.items() if m != n]
        _, ann = b.think(perception(own[n], ball, mates, number=n))
        assert ann.role == "K"


def test_a_think_is_cheap_at_7_v_7() -> None:
    import time

    preset = PRESETS["spl2023"]
    brains = {n: make_dutchnao(n, preset, np.random.default_rng(0)) for n in OWN7}
    opps = [(n, Pose(-p.x, -p.y, math.pi)) for n, p in OWN7.items()]
    seen = {
        n: perception(p, Point(0.4, 0.3), [(m, q) for m, q in OWN7.items() if m != n], opps, number=n)
        for n, p in OWN7.items()
    }
    for n in OWN7:
        brains[n].think(seen[n])
    t0 = time.process_time()
    reps = 200
    for _ in range(reps):
        for n in OWN7:
            brains[n].think(seen[n])
    per = (time.process_time() - t0) / (reps * len(OWN7))
    assert per < 0.3e-3
