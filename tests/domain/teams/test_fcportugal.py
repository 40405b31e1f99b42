"""The fcportugal team: the active player by the slow ball, kick at the goal or defend, the formation."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Perception, SeenRobot
from soccermdp.domain.teams.fcportugal import (
    INIT_POS,
    active_player,
    defend_spot,
    formation_spot,
    home,
    make_fcportugal,
    slow_ball,
)
from tests import strategies as strat
from tests.domain.skills.kinematic import perception
from tests.domain.teams.test_pool_matches import finite_command

STILL = Point(0.0, 0.0)
FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]


def _ball(data: st.DataObject, field: FieldSpec) -> Point:
    hx, hy = field.half_length, field.half_width
    return Point(*data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy))))


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIELDS), st.data(), st.integers(2, 11), st.booleans())
def test_formation_is_fcps_stretch_of_init_pos_on_our_field(
    field: FieldSpec, data: st.DataObject, number: int, possession: bool
) -> None:
    ball = _ball(data, field)
    # the reference: FCP's formula on their 30 x 20 m field, the result scaled to ours
    bx = ball.x * 30.0 / field.length
    x0, y0 = INIT_POS[number - 1]
    x = max(0.5, (bx + 15.0) / 15.0) * (x0 + 15.0) - 15.0
    if possession:
        x = min(x + 3.5, 13.0)
    spot = formation_spot(number, field, ball, possession)
    assert math.isclose(spot.x, x * field.length / 30.0, abs_tol=1e-9)
    assert math.isclose(spot.y, y0 * field.width / 20.0, abs_tol=1e-9)
    # the ball further up never moves a spot back
    up = Point(min(ball.x + 0.5, field.half_length), ball.y)
    assert formation_spot(number, field, up, possession).x >= spot.x - 1e-12


def test_home_spots_are_init_pos_scaled() -> None:
    f = PRESETS["spl2009"].field  # 6 x 4 m: x / 5, y / 5
    for n, want in ((1, (-14.0 / 5.0, 0.0)), (2, (-9.0 / 5.0, -1.0)), (11, (-1.0 / 5.0, 6.0 / 5.0))):
        got = home(n, f)
        assert math.isclose(got.x, want[0], abs_tol=1e-12)
        assert math.isclose(got.y, want[1], abs_tol=1e-12)
    assert home(12, f) == home(11, f)  # beyond eleven: the last spot


def test_slow_ball_is_where_the_roll_slows_to_the_threshold() -> None:
    b = Point(1.0, 0.0)
    assert slow_ball(b, Point(0.05, 0.0), 0.1, 0.5) == b  # already slow
    s = slow_ball(b, Point(0.0, 1.0), 0.1, 0.5)
    assert math.isclose(s.x, 1.0)
    assert math.isclose(s.y, (1.0 - 0.01) / 1.0)  # (v^2 - v_s^2) / (2 a)


def test_active_player_is_the_nearest_ties_to_the_lowest_number() -> None:
    assert active_player([1, 2, 3], [2.0, 1.0, 1.5]) == 2
    assert active_player([1, 2, 3], [1.0, 1.0, 1.5]) == 1
    assert active_player([2, 3], [1.0, 1.0]) == 2


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_defend_spot_is_between_ball_and_goal(field: FieldSpec, data: st.DataObject) -> None:
    ball = _ball(data, field)
    spot = defend_spot(field, ball)
    assert math.isclose(spot.distance_to(ball), 0.2, abs_tol=1e-9)
    behind = (-field.half_length - field.length / 30.0, 0.0)
    # on the segment from the ball to the point behind our goal
    cross = (behind[0] - ball.x) * (spot.y - ball.y) - (behind[1] - ball.y) * (spot.x - ball.x)
    assert abs(cross) < 1e-9
    assert spot.x <= ball.x + 1e-12


def _perc(
    me: Pose,
    number: int,
    ball: Point,
    mates: list[tuple[int, Pose]],
    opps: list[tuple[int, Pose]],
    velocity: Point = STILL,
) -> Perception:
    base = perception(me, ball, mates, opps, number=number)
    return Perception(
        time=base.time,
        phase=base.phase,
        me=base.me,
        teammates=base.teammates,
        opponents=base.opponents,
        ball=ball,
        ball_velocity=velocity,
        our_kickoff=False,
    )


def test_the_nearest_robot_kicks_at_the_goal_centre_the_others_hold_the_formation() -> None:
    preset = PRESETS["spl2020"]
    f = preset.field
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.6, 0.2), 3: Pose(-2.0, 1.0)}
    ball = Point(1.0, 0.5)
    opps = [(1, Pose(4.2, 0.0, math.pi)), (2, Pose(2.5, -1.0, math.pi))]
    anns = {}
    for n, pose in own.items():
        brain = make_fcportugal(n, preset, np.random.default_rng(0))
        mates = [(m, p) for m, p in own.items() if m != n]
        _, anns[n] = brain.think(_perc(pose, n, ball, mates, opps))
    assert anns[2].role == "K"
    assert anns[2].chosen_kick is not None
    target = anns[2].chosen_kick.target
    aim = math.atan2(target.y - ball.y, target.x - ball.x)
    goal = math.atan2(0.0 - ball.y, f.half_length + 0.05 * f.length / 30.0 - ball.x)
    assert math.isclose(aim, goal, abs_tol=1e-9)
    assert math.isclose(target.distance_to(ball), max(preset.decision.kicks), abs_tol=1e-9)
    assert anns[1].role == "G"
    assert anns[1].positioning_target == home(1, f)
    # 2 is 0.4 m from the ball, their nearest 1.6 m: possession, the formation advances
    assert anns[3].positioning_target == formation_spot(3, f, ball, True)


def test_the_active_player_defends_when_an_opponent_is_clearly_nearer() -> None:
    preset = PRESETS["spl2020"]
    f = preset.field
    ball = Point(1.0, 0.0)
    me = Pose(0.0, 0.0)
    mates = [(1, Pose(-4.2, 0.0))]
    brain = make_fcportugal(2, preset, np.random.default_rng(0))
    _, ann = brain.think(_perc(me, 2, ball, mates, [(2, Pose(1.2, 0.0, math.pi))]))
    assert ann.mode == "defend"
    assert ann.positioning_target == defend_spot(f, ball)
    # within the 0.5 m margin it goes for the ball
    brain = make_fcportugal(2, preset, np.random.default_rng(0))
    _, ann = brain.think(_perc(me, 2, ball, mates, [(2, Pose(1.0, 0.7, math.pi))]))
    assert ann.mode == "kick"


def test_the_race_is_to_the_slow_ball_not_the_ball() -> None:
    preset = PRESETS["spl2020"]
    ball = Point(0.0, 0.0)
    # the ball rolls fast towards robot 3: 3 is nearer where it slows, though 2 is nearer now
    own = {1: Pose(-4.2, 0.0), 2: Pose(-0.3, 0.0), 3: Pose(2.0, 0.0)}
    v = Point(1.5, 0.0)
    for n, expect in ((2, "formation"), (3, "kick")):
        brain = make_fcportugal(n, preset, np.random.default_rng(0))
        mates = [(m, p) for m, p in own.items() if m != n]
        _, ann = brain.think(_perc(own[n], n, ball, mates, [], v))
        assert ann.mode == expect


def test_the_goalie_is_the_active_player_when_nearest() -> None:
    preset = PRESETS["spl2009"]
    ball = Point(-2.6, 0.3)
    brain = make_fcportugal(1, preset, np.random.default_rng(0))
    me = SeenRobot(1, Pose(-2.8, 0.0), goalie=True)
    p = perception(me.pose, ball, [(2, Pose(0.0, 0.0)), (3, Pose(-1.0, 1.0))], number=1)
    _, ann = brain.think(p)
    assert ann.role == "K"



def test_with_more_robots_one_active_player_the_rest_on_distinct_formation_spots() -> None:
    for name, k in (("spl2009", 3), ("spl2020", 5), ("spl2023", 7)):
        preset = PRESETS[name]
        f = preset.field
        s = f.length / 9.0
        spots = [(-4.2, 0.0), (0.3, 0.2), (-2.6, 1.0), (-0.8, 0.1), (-1.9, -1.0), (1.5, -1.4), (-0.5, 1.4)]
        own = {n: Pose(x * s, y * s) for n, (x, y) in enumerate(spots[:k], start=1)}
        ball = Point(0.5 * s, 0.3 * s)
        opps = [(1, Pose(f.half_length - 0.3, 0.0, math.pi)), (2, Pose(2.0 * s, 0.0, math.pi))]
        anns = {}
        for n, pose in own.items():
            brain = make_fcportugal(n, preset, np.random.default_rng(0))
            mates = [(m, p) for m, p in own.items() if m != n]
            _, anns[n] = brain.think(_perc(pose, n, ball, mates, opps))
        nearest = min(own, key=lambda n: (own[n].point.distance_to(ball), n))
        assert [n for n, a in anns.items() if a.mode == "kick"] == [nearest]
        ours = min(p.point.distance_to(ball) for p in own.values())
        theirs = min(p.point.distance_to(ball) for _, p in opps)
        others = [n for n in own if n not in (1, nearest)]
        for n in others:
            assert anns[n].mode == "formation"
            assert anns[n].positioning_target == formation_spot(n, f, ball, ours < theirs)
        targets = {anns[n].positioning_target for n in others}
        assert len(targets) == len(others)  # FCP's eleven spots are distinct
        assert anns[1].mode == "init-pos"


def test_penalised_robots_are_out_of_the_race() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.8, 0.0), 3: Pose(-1.0, 0.5)}
    ball = Point(1.0, 0.0)
    brain = make_fcportugal(3, preset, np.random.default_rng(0))
    base = _perc(own[3], 3, ball, [(1, own[1]), (2, own[2])], [(2, Pose(3.0, 0.0, math.pi))])
    _, ann = brain.think(base)
    assert ann.mode == "formation"  # 2 is nearer the ball
    mates = tuple(dataclasses.replace(r, penalised=r.number == 2) for r in base.teammates)
    _, ann = brain.think(dataclasses.replace(base, teammates=mates))
    assert ann.mode == "kick"  # 2 is penalised: 3 is the active player


@settings(max_examples=60, deadline=None)
@given(strat.line_scenes(), st.tuples(st.floats(-3.0, 3.0), st.floats(-3.0, 3.0)))
def test_no_crash_on_the_lines_alone_or_with_team_mates(
    scene: strat.LineScene, vel: tuple[float, float]
) -> None:
    name, n, ball, me, mates = scene
    preset = PRESETS[name]
    hx = preset.field.half_length
    v = Point(*vel)
    brain = make_fcportugal(n, preset, np.random.default_rng(0))
    cmd, ann = brain.think(_perc(me, n, ball, mates, [(1, Pose(hx - 0.3, 0.0, math.pi))], v))
    assert finite_command(cmd)
    for p in (ann.positioning_target, ann.chosen_kick.target if ann.chosen_kick else None):
        if p is not None:
            assert math.isfinite(p.x)
            assert math.isfinite(p.y)
    cmd, _ = brain.think(perception(me, None, mates, number=n))  # the ball not seen
    assert finite_command(cmd)
