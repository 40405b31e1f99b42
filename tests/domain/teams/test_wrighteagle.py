"""The wrighteagle team: the interception race picks who goes, the holder's behaviours by the
evaluation net, the 4-3-3 formation, block / mark / formation without the ball, the goalie."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, BodySpec, Perception
from soccermdp.domain.teams.wrighteagle import (
    NET_HIDDEN,
    NET_OUTPUT,
    Formation,
    Role,
    ball_path,
    evaluate_positions,
    goal_area_exit,
    intercept_times,
    line_up,
    make_wrighteagle,
    open_passes,
    pass_roll,
    role_of,
    shoot_angle,
    time_to_points,
)
from tests.domain.skills.kinematic import perception
from tests.domain.teams.scenes import team_thinks

STILL = Point(0.0, 0.0)
FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]
BODY = BodySpec()


def _pt(data: st.DataObject, field: FieldSpec) -> tuple[float, float]:
    hx, hy = field.half_length, field.half_width
    return data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy)))


# ----------------------------------------------------------------------------- the net


def _net(x: float, y: float) -> float:
    """Net::FeedForward in plain Python: 2 inputs, 6 sigmoid units, 1 sigmoid output."""
    hidden = []
    for j in range(6):
        w = NET_HIDDEN[j]
        hidden.append(1.0 / (1.0 + math.exp(-(w[2] + x * w[0] + y * w[1]))))
    z = NET_OUTPUT[6] + sum(h * float(NET_OUTPUT[j]) for j, h in enumerate(hidden))
    return 1.0 / (1.0 + math.exp(-z))


@settings(max_examples=50, deadline=None)
@given(st.sampled_from(FIELDS), st.data(), st.booleans())
def test_evaluation_is_the_sensitivity_net_on_normalised_positions(
    field: FieldSpec, data: st.DataObject, ourside: bool
) -> None:
    pts = data.draw(st.lists(st.tuples(st.floats(-5.0, 5.0), st.floats(-3.0, 3.0)), min_size=1, max_size=6))
    got = evaluate_positions(field, np.array(pts), ourside)
    for (x, y), v in zip(pts, got, strict=True):
        nx = x / field.half_length * (1.0 if ourside else -1.0)
        ny = abs(y) / field.half_width * 2.0 - 1.0
        assert math.isclose(float(v), _net(nx, ny), rel_tol=1e-12, abs_tol=1e-12)


def test_the_net_rates_their_end_and_the_middle_higher() -> None:
    f = PRESETS["spl2020"].field
    ev = evaluate_positions(f, np.array([[-4.0, 0.0], [0.0, 0.0], [3.5, 0.0], [3.5, 2.9]]), True)
    assert ev[0] < ev[1] < ev[2]
    assert ev[3] < ev[2]  # the touch line is worth less than the middle
    assert np.all((ev > 0.0) & (ev < 1.0))  # below the clear / hold's 1 + eps, always


# ----------------------------------------------------------------------------- interception


@settings(max_examples=50, deadline=None)
@given(st.data())
def test_ball_path_rolls_with_constant_deceleration_until_it_stops(data: st.DataObject) -> None:
    bx, by = data.draw(st.floats(-3, 3)), data.draw(st.floats(-2, 2))
    vx, vy = data.draw(st.floats(-2, 2)), data.draw(st.floats(-2, 2))
    times, pts = ball_path(Point(bx, by), Point(vx, vy), 0.5, 0.1)
    v = math.hypot(vx, vy)
    stop = v / 0.5
    assert times[0] == 0.0
    assert math.isclose(float(times[-1]), stop, abs_tol=1e-9)
    for t, (x, y) in zip(times, pts, strict=True):
        s = v * t - 0.25 * t * t
        assert math.isclose(math.hypot(x - bx, y - by), s, abs_tol=1e-9)
    assert np.all(np.diff(times) <= 0.1 + 1e-12)


def _need(pose: tuple[float, float, float], p: tuple[float, float], control: float) -> float:
    """CycleNeedToPoint in seconds, plainly: turn then walk; backwards if more than 90 degrees
    off and quicker."""
    dx, dy = p[0] - pose[0], p[1] - pose[1]
    d = max(math.hypot(dx, dy) - control, 0.0)
    if d == 0.0:
        return 0.0
    off = abs(math.remainder(math.atan2(dy, dx) - pose[2], 2 * math.pi))
    ahead = off / BODY.max_turn + d / BODY.max_forward
    if off < math.pi / 2:
        return ahead
    return min(ahead, (math.pi - off) / BODY.max_turn + d / BODY.max_backward)


@settings(max_examples=50, deadline=None)
@given(st.data())
def test_interception_is_the_first_sample_the_player_reaches_in_time(data: st.DataObject) -> None:
    ball = Point(data.draw(st.floats(-3, 3)), data.draw(st.floats(-2, 2)))
    vel = Point(data.draw(st.floats(-1.5, 1.5)), data.draw(st.floats(-1.5, 1.5)))
    poses = data.draw(
        st.lists(st.tuples(st.floats(-3, 3), st.floats(-2, 2), st.floats(-3.1, 3.1)), min_size=1, max_size=5)
    )
    times, pts = ball_path(ball, vel, 0.5, 0.1)
    need = time_to_points(np.array(poses), pts, BODY, 0.2)
    got, idx = intercept_times(times, need)
    for i, pose in enumerate(poses):
        ref = [_need(pose, (float(x), float(y)), 0.2) for x, y in pts]
        assert np.allclose(need[i], ref, atol=1e-9)
        first = next((k for k, t in enumerate(times) if ref[k] <= t), None)
        if first is None:  # the ball at rest: its need there
            assert math.isclose(float(got[i]), max(ref[-1], float(times[-1])), abs_tol=1e-9)
            assert idx[i] == len(times) - 1
        else:
            assert math.isclose(float(got[i]), float(times[first]), abs_tol=1e-12)
            assert idx[i] == first


def test_a_robot_facing_away_walks_backwards_when_that_is_quicker() -> None:
    pts = np.array([[-0.5, 0.0]])
    back = time_to_points(np.array([[0.0, 0.0, 0.0]]), pts, BODY, 0.0)[0, 0]
    assert math.isclose(back, 0.5 / BODY.max_backward)  # 5 s backwards against pi + 2.5 s
    ahead = time_to_points(np.array([[0.0, 0.0, math.pi]]), pts, BODY, 0.0)[0, 0]
    assert math.isclose(ahead, 0.5 / BODY.max_forward)


# ----------------------------------------------------------------------------- kicks


def _shoot_reference(field: FieldSpec, me: Point, players: list[tuple[float, float]]) -> tuple[float, float]:
    """GetShootAngle in plain Python (degrees)."""
    hx, g = field.half_length, field.goal_width / 2.0
    left = math.degrees(math.atan2(-g - me.y, hx - me.x))
    right = math.degrees(math.atan2(g - me.y, hx - me.x))
    a, b = math.degrees(0.1), math.degrees(0.25)
    angles = sorted(
        ang
        for ang in (math.degrees(math.atan2(y - me.y, x - me.x)) for x, y in players)
        if left < ang < right
    )
    if not angles:
        return (left + right) / 2.0, right - left
    gaps = (
        [angles[0] - left] + [angles[i] - angles[i - 1] for i in range(1, len(angles))] + [right - angles[-1]]
    )
    k = max(range(len(gaps)), key=lambda i: (gaps[i], -i))
    gap = gaps[k]
    if k == 0:
        interval, d = gap - a - b, gap / 2.0 + left - a - b
    elif k == len(angles):
        interval, d = gap - a - b, right - gap / 2.0 + a + b
    else:
        interval, d = gap - 2 * a - b, angles[k - 1] + gap / 2.0
    return min(max(d, left + 1.0), right - 1.0), interval


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_shoot_angle_is_getshootangle(field: FieldSpec, data: st.DataObject) -> None:
    me = Point(data.draw(st.floats(0.0, field.half_length - 0.3)), data.draw(st.floats(-1.5, 1.5)))
    players = data.draw(
        st.lists(st.tuples(st.floats(0.0, field.half_length), st.floats(-1.0, 1.0)), max_size=4)
    )
    got = shoot_angle(field, me, np.array(players).reshape(-1, 2))
    want = _shoot_reference(field, me, players)
    assert math.isclose(got[0], want[0], abs_tol=1e-9)
    assert math.isclose(got[1], want[1], abs_tol=1e-9)


def test_an_empty_goal_is_shot_at_its_middle_a_keeper_halves_the_interval() -> None:
    f = PRESETS["spl2009"].field
    me = Point(1.5, 0.0)
    d, interval = shoot_angle(f, me, np.zeros((0, 2)))
    assert math.isclose(d, 0.0, abs_tol=1e-12)
    assert math.isclose(interval, 2 * math.degrees(math.atan2(0.7, 1.5)))
    # a keeper on the goal centre: two gaps of half the span, less 20 degrees of margins
    d, interval = shoot_angle(f, me, np.array([[2.9, 0.0]]))
    assert math.isclose(interval, math.degrees(math.atan2(0.7, 1.5)) - math.degrees(0.35))


def test_passes_are_blocked_within_10_degrees_unless_the_opponent_is_beyond_3_m_more() -> None:
    s = 6.0 / 105.0
    ball = Point(0.0, 0.0)
    mates = np.array([[1.0, 0.0], [0.0, 1.0]])
    # an opponent on the line to the first receiver at 0.5 m, 5 degrees off
    opp = np.array([[0.5 * math.cos(math.radians(5)), 0.5 * math.sin(math.radians(5))]])
    assert open_passes(ball, mates, opp, s).tolist() == [False, True]
    # 12 degrees off: open
    opp = np.array([[0.5 * math.cos(math.radians(12)), 0.5 * math.sin(math.radians(12))]])
    assert open_passes(ball, mates, opp, s).tolist() == [True, True]
    # on the line but further than the receiver + 3 m (scaled: 0.17 m)
    assert open_passes(ball, mates, np.array([[1.0 + 3 * s + 0.01, 0.0]]), s).tolist() == [True, True]
    assert open_passes(ball, mates, np.array([[1.0 + 3 * s - 0.01, 0.0]]), s).tolist() == [False, True]


def test_pass_speed_is_five_cycles_clipped_to_2_and_3_m_per_cycle() -> None:
    # GetBallSpeed(5, d) = d (1 - 0.94) / (1 - 0.94^5); its roll speed / (1 - 0.94)
    for d in (1.0, 20.0, 40.0, 80.0):
        v = d * 0.06 / (1 - 0.94**5)
        assert math.isclose(pass_roll(d), min(max(v, 2.0), 3.0) / 0.06)


# ----------------------------------------------------------------------------- formation


def test_line_ups_keep_the_4_3_3_and_count_the_field_players() -> None:
    assert line_up(10) == (4, 3, 3)
    for m in range(1, 13):
        assert sum(line_up(m)) == m
    roles = [role_of(n, 11) for n in range(2, 12)]
    assert [r.line for r in roles] == [1, 1, 1, 1, 2, 2, 2, 3, 3, 3]
    assert [r.index for r in roles] == [1, 2, 3, 4, 1, 2, 3, 1, 2, 3]
    assert [role_of(n, 3).line for n in (2, 3)] == [1, 3]


@settings(max_examples=50, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_formation_point_is_the_433_files_ball_factors_and_offsets(
    field: FieldSpec, data: st.DataObject
) -> None:
    robots = 11
    form = Formation(field, robots, (13.5, 10.5), (9.0, 13.0, 16.0))
    # 433_Attack: H factor (50 - 12) / 52.5, V factor (25 - 32 / 2) / 34 (widest: 2 x 16)
    assert math.isclose(form.h_factor, 38.0 / 52.5)
    assert math.isclose(form.v_factor, 9.0 / 34.0)
    bx, by = _pt(data, field)
    sx, sy = field.length / 105.0, field.width / 68.0
    for n in range(2, 12):
        r = role_of(n, robots)
        dx = {1: -13.5, 2: 0.0, 3: 10.5}[r.line]
        vy = {1: 9.0, 2: 13.0, 3: 16.0}[r.line]
        size = {1: 4, 2: 3, 3: 3}[r.line]
        p = form.point(r, Point(bx, by))
        assert math.isclose(p.x, bx * 38.0 / 52.5 + dx * sx, abs_tol=1e-9)
        # rcss index 1 is its top (-y): our left (+y)
        assert math.isclose(p.y, by * 9.0 / 34.0 - (r.index - (size + 1) / 2.0) * vy * sy, abs_tol=1e-9)


def test_focus_point_keeps_the_shape_round_the_controller() -> None:
    f = PRESETS["spl2023"].field
    form = Formation(f, 7, (13.5, 10.5), (9.0, 13.0, 16.0))
    fw, mid = Role(3, 1, 2), Role(2, 1, 2)
    ball = Point(1.0, 0.5)
    # the focus at the ball (inside its active field): the others keep their offsets from it
    p = form.focus_point(mid, fw, ball)
    a, b = form.offset(mid), form.offset(fw)
    assert math.isclose(p.x, ball.x + a.x - b.x)
    assert math.isclose(p.y, ball.y + a.y - b.y)
    assert form.focus_point(fw, fw, ball) == ball
    # a forward's active field starts 24 m (scaled) up from -50 m: the focus point is kept in it
    deep = Point(-4.0, 0.0)
    x0 = (-50.0 + 24.0) * f.length / 105.0
    assert math.isclose(form.focus_point(fw, fw, deep).x, x0)


def test_goal_area_exit_is_on_the_ray_from_the_goal_centre() -> None:
    hx, depth, half = 3.0, 0.3, 0.5
    assert goal_area_exit(hx, depth, half, Point(0.0, 0.0)) == Point(-hx + depth, 0.0)
    p = goal_area_exit(hx, depth, half, Point(-2.0, 1.0))  # 45 degrees: leaves by the front
    assert math.isclose(p.x, -hx + depth)
    assert math.isclose(p.y, depth)
    p = goal_area_exit(hx, depth, half, Point(-2.9, 1.0))  # steep: leaves by the side
    assert math.isclose(p.y, half)
    assert math.isclose((p.x + hx) / p.y, 0.1 / 1.0)


# ----------------------------------------------------------------------------- scenes


def _think(
    preset_name: str,
    own: dict[int, Pose],
    ball: Point,
    opps: list[tuple[int, Pose]],
    velocity: Point = STILL,
) -> dict[int, Annotation]:
    thinks = team_thinks("wrighteagle", preset_name, own, ball, opps, velocity)
    return {n: ann for n, (_, ann) in thinks.items()}


OWN7 = {
    1: Pose(-4.2, 0.0),
    2: Pose(-2.5, 1.0),
    3: Pose(-2.5, -1.3),
    4: Pose(-0.8, 1.2),
    5: Pose(0.0, 0.0),
    6: Pose(1.5, 1.5),
    7: Pose(1.5, -1.5),
}


def test_with_3_5_7_robots_the_fastest_goes_the_others_take_their_formation() -> None:
    for name, k in (("spl2009", 3), ("spl2020", 5), ("spl2023", 7)):
        own = {n: p for n, p in OWN7.items() if n <= k}
        ball = Point(-1.5, 0.0)
        anns = _think(name, own, ball, [(2, Pose(2.5, 0.0, math.pi))])
        # the plain rules: the field player first at the (still) ball and the one nearest it go
        # (BehaviorIntercept's first and fourth rules); the ball is ours to control, so the rest go
        # to their strategic positions; the goalie stands in its area
        field = [n for n in own if n != 1]
        control = 0.5 * (max(BODY.kick_zone_x[0], BODY.radius + 0.0325) + BODY.kick_zone_x[1])
        fastest = min(
            field, key=lambda n: _need((own[n].x, own[n].y, own[n].theta), (ball.x, ball.y), control)
        )
        nearest = min(field, key=lambda n: own[n].point.distance_to(ball))
        assert anns[1].role == "G"
        assert anns[1].mode == "goalie-position"
        for n in field:
            if n in (fastest, nearest):
                assert anns[n].role == "K", (name, n)
                assert anns[n].mode == "intercept", (name, n)
            else:
                assert anns[n].mode == "position", (name, n, anns[n].mode)
                t = anns[n].positioning_target
                assert t is not None
                assert abs(t.x) < PRESETS[name].field.half_length
        # the goalie on the goal-area line from our goal centre towards the ball
        t = anns[1].positioning_target
        assert t is not None
        hx = PRESETS[name].field.half_length
        assert math.isclose(math.atan2(t.y, t.x + hx), math.atan2(ball.y, ball.x + hx), abs_tol=1e-9)


def test_the_interceptor_is_who_reaches_the_rolling_ball_first_not_the_nearest() -> None:
    # the ball rolls towards robot 3 (further, facing it) and away from robot 2 (nearer, behind it)
    own = {1: Pose(-4.2, 0.0), 2: Pose(-0.6, 0.0, math.pi), 3: Pose(1.6, 0.0, math.pi), 4: Pose(-2.5, 1.5)}
    anns = _think("spl2020", own, Point(0.0, 0.0), [(2, Pose(0.0, 2.5, -math.pi / 2))], Point(1.0, 0.0))
    assert anns[3].mode == "intercept"
    # 2 is the team-mate nearest the ball: BehaviorIntercept's fourth rule sends it too
    assert anns[2].mode == "intercept"
    assert anns[4].mode == "position"


def test_our_second_nearest_doubles_up_when_the_nearest_two_are_level() -> None:
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.3, 0.0), 3: Pose(-0.6, 1.0), 4: Pose(-2.5, -1.0)}
    s = 9.0 / 105.0  # one rcss metre on the 9 m field
    # our nearest (2, on the ball) and theirs 0.45 m apart: more than 1 rcss m, 3 does not go
    anns = _think("spl2020", own, Point(0.5, 0.0), [(2, Pose(0.75, 0.0, math.pi))])
    assert anns[3].mode != "intercept"
    # 0.8 rcss m apart: the second nearest (3) goes too (BehaviorIntercept's second rule)
    opp = [(2, Pose(0.3 + 0.8 * s, 0.0, math.pi))]
    anns = _think("spl2020", own, Point(0.3 + 0.4 * s + 0.35, 0.0), opp)
    assert anns[3].mode == "intercept"
    assert anns[4].mode != "intercept"


def test_when_they_control_the_ball_the_others_block_mark_or_keep_formation() -> None:
    f = PRESETS["spl2023"].field
    ball = Point(-1.0, 0.0)
    opps = [(2, Pose(-0.85, 0.0, math.pi)), (3, Pose(-2.0, 1.8, math.pi)), (4, Pose(1.0, -2.0, math.pi))]
    anns = _think("spl2023", OWN7, ball, opps)
    modes = {n: a.mode for n, a in anns.items()}
    assert modes[1] == "goalie-position"
    assert set(modes.values()) <= {"goalie-position", "intercept", "block", "mark", "formation"}
    # robot 4 and 5 are nearest the ball (robot 5 at 1 m, robot 4 at 0.34 m from the line)
    assert "position" not in modes.values()  # opponents control: no attacking positions
    # the opponent at (-2, 1.8) is nearest robot 2, and robot 2 is nearest to it: mark or formation
    assert modes[2] in ("mark", "formation")
    t = anns[2].positioning_target
    assert t is not None
    assert abs(t.x) <= f.half_length


def test_the_holder_shoots_into_an_open_goal_when_near_enough() -> None:
    preset = PRESETS["spl2009"]
    f = preset.field
    ball = Point(2.0, 0.2)
    me = Pose(1.75, 0.2)
    brain = make_wrighteagle(2, preset, np.random.default_rng(0))
    _, ann = brain.think(
        perception(me, ball, [(1, Pose(-2.8, 0.0))], [(1, Pose(2.9, -0.6, math.pi))], number=2)
    )
    assert ann.mode == "shoot"
    assert ann.chosen_kick is not None
    assert math.isclose(ann.chosen_kick.target.distance_to(ball), max(preset.decision.kicks))
    # out of range (more than 32.5 m scaled from their goal line): no shot
    far = Point(f.half_length - 32.5 * f.length / 105.0 - 0.3, 0.0)
    brain = make_wrighteagle(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(Pose(far.x - 0.25, 0.0), far, [(1, Pose(-2.8, 0.0))], number=2))
    assert ann.mode != "shoot"


def test_the_holder_passes_to_an_open_team_mate_further_up_and_clears_when_pressed() -> None:
    preset = PRESETS["spl2020"]
    ball = Point(-1.0, 1.0)
    me = Pose(-1.25, 1.0)
    mates = [(1, Pose(-4.2, 0.0)), (3, Pose(1.5, 0.0))]
    # an opponent right in front of the ball blocks every dribble ahead; 3 is open
    opps = [(2, Pose(-0.3, 1.0, math.pi)), (3, Pose(-0.3, 2.4, math.pi)), (4, Pose(-0.3, -0.4, math.pi))]
    brain = make_wrighteagle(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(me, ball, mates, opps, number=2))
    assert ann.mode == "pass"
    assert ann.chosen_kick is not None
    aim = math.atan2(ann.chosen_kick.target.y - ball.y, ann.chosen_kick.target.x - ball.x)
    assert math.isclose(aim, math.atan2(0.0 - ball.y, 1.5 - ball.x), abs_tol=1e-9)
    # their fastest on the ball (within our reach): clear at full power to the open team-mate
    opps2 = [(2, Pose(-0.7, 1.0, math.pi)), *opps[1:]]
    brain = make_wrighteagle(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(me, ball, mates, opps2, number=2))
    assert ann.mode == "clear"
    assert ann.chosen_kick is not None
    assert math.isclose(ann.chosen_kick.target.distance_to(ball), max(preset.decision.kicks))


def test_alone_in_open_space_the_holder_dribbles_forward() -> None:
    preset = PRESETS["spl2020"]
    ball = Point(-1.0, 0.0)
    brain = make_wrighteagle(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(Pose(-1.25, 0.0), ball, [(1, Pose(-4.2, 0.0))], number=2))
    assert ann.mode in ("dribble", "dribble-fast")
    assert ann.chosen_kick is not None
    assert ann.chosen_kick.target.x > ball.x  # towards the higher-valued end


def test_the_goalie_intercepts_a_ball_into_its_area_and_passes_it_out() -> None:
    preset = PRESETS["spl2020"]
    hx = preset.field.half_length
    own = {1: Pose(-hx + 0.3, 0.0), 2: Pose(-1.0, 1.5), 3: Pose(-1.0, -1.5)}
    ball = Point(-hx + 1.2, 0.2)
    anns = _think("spl2020", own, ball, [(2, Pose(1.0, 0.0, math.pi))])
    assert anns[1].role == "G"
    assert anns[1].mode == "intercept"
    # with the ball at its feet, a pass to an open field player (the goalie neither dribbles nor holds)
    brain = make_wrighteagle(1, preset, np.random.default_rng(0))
    _, ann = brain.think(
        perception(Pose(-hx + 0.3, 0.0), Point(-hx + 0.55, 0.0), [(2, own[2]), (3, own[3])], number=1)
    )
    assert ann.role == "G"
    assert ann.mode in ("pass", "clear")


def _with_penalised(p: Perception, numbers: set[int]) -> Perception:
    mates = tuple(dataclasses.replace(r, penalised=r.number in numbers) for r in p.teammates)
    return dataclasses.replace(p, teammates=mates)


def test_penalised_team_mates_are_out_of_the_race() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.4, 0.0), 3: Pose(-0.8, 0.5), 4: Pose(-2.5, -1.0)}
    ball = Point(0.6, 0.0)
    mates = [(m, p) for m, p in own.items() if m != 3]
    base = perception(own[3], ball, mates, [(2, Pose(2.5, 0.0, math.pi))], number=3)
    _, ann = make_wrighteagle(3, preset, np.random.default_rng(0)).think(base)
    assert ann.mode == "position"  # 2 is nearer and faster
    _, ann = make_wrighteagle(3, preset, np.random.default_rng(0)).think(_with_penalised(base, {2}))
    assert ann.mode == "intercept"
    # a penalised robot stands
    me = dataclasses.replace(base.me, penalised=True)
    cmd, ann = make_wrighteagle(3, preset, np.random.default_rng(0)).think(dataclasses.replace(base, me=me))
    assert ann.role == "X"
    assert cmd.vx == 0.0
    assert cmd.kick is None


