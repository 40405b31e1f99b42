"""The go-to skill: heads for the target, stays within the body's limits, walks round robots."""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim.types import BodySpec
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.motion import to_world
from tests.domain.skills.kinematic import Body, perception, simulate

SPEC = BodySpec()
coord = st.floats(-3.0, 3.0)
angle = st.floats(-math.pi, math.pi)


@settings(max_examples=200, deadline=None)
@given(coord, coord, angle, coord, coord, angle)
def test_command_heads_for_the_target_within_limits(
    x: float, y: float, th: float, tx: float, ty: float, tth: float
) -> None:
    me = Pose(x, y, th)
    cmd = go_to(perception(me, None), SPEC, Pose(tx, ty, tth))
    assert -SPEC.max_backward - 1e-12 <= cmd.vx <= SPEC.max_forward + 1e-12
    assert abs(cmd.vy) <= SPEC.max_sideways + 1e-12
    assert abs(cmd.omega) <= SPEC.max_turn + 1e-12
    assert cmd.kick is None
    d = math.hypot(tx - x, ty - y)
    if d > 0.05:
        wx, wy = to_world(me, cmd.vx, cmd.vy)
        # no robot around: the walk points straight at the target
        assert (wx * (tx - x) + wy * (ty - y)) / d >= 0.999 * math.hypot(wx, wy)
        assert math.hypot(wx, wy) > 0.0


def test_reaches_the_pose_from_many_starts() -> None:
    target = Pose(1.0, -0.5, 2.0)
    for start in (Pose(-2.0, 1.0, 0.0), Pose(1.0, 1.0, -3.0), Pose(2.5, -1.8, 1.0), Pose(1.1, -0.4, 2.0)):
        body = Body(SPEC, start)
        simulate(body, Point(9, 9), lambda p: go_to(p, SPEC, target), 30.0)
        assert body.pose.point.distance_to(target.point) < 0.03
        assert abs(wrap_angle(body.pose.theta - target.theta)) < 0.08


def test_walks_round_a_robot_in_the_way() -> None:
    blocker = Pose(0.0, 0.0, 0.0)
    target = Pose(1.5, 0.0, 0.0)
    body = Body(SPEC, Pose(-1.5, 0.02, 0.0))
    poses = simulate(
        body, Point(9, 9), lambda p: go_to(p, SPEC, target), 40.0, opponents=[(2, blocker)]
    )
    closest = min(q.point.distance_to(blocker.point) for q in poses)
    assert closest >= 2 * SPEC.radius  # never walked into it
    assert body.pose.point.distance_to(target.point) < 0.05  # and still got there


def test_stands_at_the_target() -> None:
    cmd = go_to(perception(Pose(0.5, 0.5, 1.0), None), SPEC, Pose(0.5, 0.5, 1.0))
    assert (cmd.vx, cmd.vy, cmd.omega) == (0.0, 0.0, 0.0)
