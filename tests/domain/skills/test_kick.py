"""Approach and kick: ends aligned behind the ball and kicks only with the ball in the zone."""

from __future__ import annotations

import math

import pytest

from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim.types import BALL_RADIUS, BodySpec
from soccermdp.domain.skills.kick import DEFAULT_APPROACH, approach_and_kick, ball_in_zone, kick_pose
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


@pytest.mark.parametrize("start", STARTS)
@pytest.mark.parametrize("direction", DIRECTIONS)
def test_lines_up_and_kicks(start: Pose, direction: float) -> None:
    body = Body(SPEC, start)
    poses = simulate(body, BALL, lambda p: approach_and_kick(p, SPEC, BALL, direction, 2.25), 40.0)
    assert body.refused == 0  # never asked for a kick the body would refuse
    assert len(body.kicks) == 1
    _, pose, distance = body.kicks[0]
    assert distance == 2.25
    assert abs(wrap_angle(pose.theta - direction)) <= DEFAULT_APPROACH.heading_tolerance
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
