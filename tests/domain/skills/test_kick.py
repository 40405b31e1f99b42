"""Approach and kick: ends aligned behind the ball and kicks only with the ball in the zone."""

from __future__ import annotations

import math
from functools import partial

import pytest
from hypothesis import given
from hypothesis import strategies as st

from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim.types import BALL_RADIUS, BodySpec, Perception, RobotCommand
from soccermdp.domain.skills.kick import (
    DEFAULT_APPROACH,
    SWIFT_APPROACH,
    ApproachParams,
    approach_and_kick,
    ball_in_zone,
    kick_pose,
    kick_standoff,
)
from soccermdp.domain.skills.motion import to_body
from tests.domain.skills.kinematic import Body, perception, simulate

SPEC = BodySpec()
BALL = Point(0.5, 0.3)
STARTS = (
    Pose(-1.0, 0.0, 0.0),  # behind, facing the ball
    Pose(1.5, 0.3, math.pi),  # in front, facing back at it
    Pose(0.5, 0.7, -1.0),  # beside
    Pose(2.0, 2.0, 1.0),  # far away, facing off
    Pose(0.5, -0.05, 1.57),  # right next to it
)
DIRECTIONS = (0.0, math.pi / 2, math.pi, -2.5)


@pytest.mark.parametrize("params", [DEFAULT_APPROACH, SWIFT_APPROACH], ids=["default", "swift"])
@pytest.mark.parametrize("start", STARTS)
@pytest.mark.parametrize("direction", DIRECTIONS)
def test_lines_up_and_kicks(start: Pose, direction: float, params: ApproachParams) -> None:
    body = Body(SPEC, start)
    poses = simulate(body, BALL, lambda p: approach_and_kick(p, SPEC, BALL, direction, 2.25, params), 40.0)
    assert body.refused == 0  # never asked for a kick the body would refuse
    assert len(body.kicks) == 1
    _, pose, distance = body.kicks[0]
    assert distance == 2.25
    assert abs(wrap_angle(pose.theta - direction)) <= params.heading_tolerance
    assert ball_in_zone(SPEC, pose, BALL)
    # behind the ball: the ball lies ahead along the kick direction
    assert (BALL.x - pose.x) * math.cos(direction) + (BALL.y - pose.y) * math.sin(direction) > 0.1
    # and it never pushed the ball on the way (the start may already touch it)
    touching = SPEC.radius + BALL_RADIUS
    assert all(q.point.distance_to(BALL) >= touching - 1e-3 for q in poses[3:])


def test_kicks_only_in_the_zone() -> None:
    aligned = kick_pose(SPEC, BALL, 0.7)
    cmd = approach_and_kick(perception(aligned, BALL), SPEC, BALL, 0.7, 1.5)
    assert cmd.kick is not None
    assert cmd.kick.distance == 1.5
    # too far behind the ball: walk, do not kick
    back = Pose(aligned.x - 0.1 * math.cos(0.7), aligned.y - 0.1 * math.sin(0.7), 0.7)
    assert approach_and_kick(perception(back, BALL), SPEC, BALL, 0.7, 1.5).kick is None
    # ball in the zone but heading off by 0.3 rad: turn, do not kick
    turned = Pose(aligned.x, aligned.y, 1.0)
    cmd = approach_and_kick(perception(turned, BALL), SPEC, BALL, 0.7, 1.5)
    assert cmd.kick is None
    assert cmd.omega < 0.0  # turning back towards 0.7
    # sideways out of the zone
    side = Pose(aligned.x - 0.1 * math.sin(0.7), aligned.y + 0.1 * math.cos(0.7), 0.7)
    assert approach_and_kick(perception(side, BALL), SPEC, BALL, 0.7, 1.5).kick is None


PIVOT = ApproachParams(pivot_reach=0.35)


@given(
    bx=st.floats(0.16, 0.3),
    by=st.floats(-0.06, 0.06),
    theta=st.floats(-math.pi, math.pi),
    turn=st.floats(0.2, 3.1) | st.floats(-3.1, -0.2),
)
def test_pivot_turns_about_the_ball(bx: float, by: float, theta: float, turn: float) -> None:
    """Reference: a frame turning at w and walking at (vx, vy) sees a fixed point move at
    (-vx + w y, -vy - w x); the pivot's command makes that the pull back to the kick spot
    (slowed as a whole where the walk would leave the speed ellipse)."""
    me = Pose(0.0, 0.0, theta)
    c, s = math.cos(theta), math.sin(theta)
    ball = Point(c * bx - s * by, s * bx + c * by)
    cmd = approach_and_kick(perception(me, ball), SPEC, ball, theta + turn, 1.0, PIVOT)
    assert cmd.kick is None
    assert math.copysign(1.0, cmd.omega) == math.copysign(1.0, turn)  # turns the right way
    assert abs(cmd.omega) * bx <= SPEC.max_sideways * PIVOT.pivot_share + 1e-12
    # the ball's motion in the body frame, by finite differences of the commanded motion
    dt = 1e-6
    moved = Pose(
        me.x + (c * cmd.vx - s * cmd.vy) * dt, me.y + (s * cmd.vx + c * cmd.vy) * dt, theta + cmd.omega * dt
    )
    nx, ny = to_body(moved, ball.x - moved.x, ball.y - moved.y)
    k, stand = PIVOT.pivot_gain, kick_standoff(SPEC)
    w_max = SPEC.max_sideways * PIVOT.pivot_share / max(bx, stand)
    w = min(max(PIVOT.pivot_turn_gain * wrap_angle(turn), -w_max), w_max)
    slow = cmd.omega / w  # the share of the unclipped pivot the ellipse allows
    assert 0.0 < slow <= 1.0 + 1e-12
    assert (nx - bx) / dt == pytest.approx(slow * k * (stand - bx), abs=1e-4)
    assert (ny - by) / dt == pytest.approx(slow * -k * by, abs=1e-4)


def _kick_back(p: Perception, params: ApproachParams) -> RobotCommand:
    return approach_and_kick(p, SPEC, BALL, math.pi, 1.0, params)


def test_pivot_keeps_the_ball_in_front_through_a_half_turn() -> None:
    """Kick pose for 0, asked to kick the other way: the ball stays ahead, and it is quicker
    than walking round (the kinematic body: deterministic)."""
    start = kick_pose(SPEC, BALL, 0.0)
    times = {}
    for name, params in (("pivot", PIVOT), ("default", DEFAULT_APPROACH)):
        body = Body(SPEC, start)
        poses = simulate(body, BALL, partial(_kick_back, params=params), 40.0)
        assert len(body.kicks) == 1
        assert body.refused == 0
        times[name] = body.kicks[0][0]
        if name == "pivot":
            for q in poses:
                bx, by = to_body(q, BALL.x - q.x, BALL.y - q.y)
                assert SPEC.radius + BALL_RADIUS < bx < 0.3
                assert abs(by) < 0.1
    assert times["pivot"] < times["default"]


def test_pivot_off_by_default_and_only_with_the_ball_close_in_front() -> None:
    """Outside its reach, bearing or minimum turn the pivot gives way to the walk round."""
    aligned = kick_pose(SPEC, BALL, 0.0)
    far = Pose(aligned.x - 0.3, aligned.y, 0.0)
    beside = Pose(BALL.x, BALL.y - 0.2, 0.0)  # ball 90 degrees to the left
    for me in (far, beside):
        for params in (PIVOT, DEFAULT_APPROACH):
            assert approach_and_kick(perception(me, BALL), SPEC, BALL, 2.0, 1.0, params) == approach_and_kick(
                perception(me, BALL), SPEC, BALL, 2.0, 1.0, DEFAULT_APPROACH
            )
    late = ApproachParams(pivot_reach=0.35, pivot_min_turn=2.5)
    assert approach_and_kick(perception(aligned, BALL), SPEC, BALL, 2.0, 1.0, late) == approach_and_kick(
        perception(aligned, BALL), SPEC, BALL, 2.0, 1.0, DEFAULT_APPROACH
    )
    assert approach_and_kick(perception(aligned, BALL), SPEC, BALL, 2.0, 1.0, PIVOT) != approach_and_kick(
        perception(aligned, BALL), SPEC, BALL, 2.0, 1.0, DEFAULT_APPROACH
    )
