"""The goalie guards from the segment between ball and goal centre, and comes out to clear."""

from __future__ import annotations

import math
from collections.abc import Callable

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BodySpec, Perception, RobotCommand
from soccermdp.domain.skills.areas import own_goal_centre
from soccermdp.domain.skills.goalie import keep_goal
from tests.domain.skills.kinematic import Body, perception, simulate

SPEC = BodySpec()
FIELD = PRESETS["spl2009"].field


def _segment_distance(p: Point, a: Point, b: Point) -> float:
    vx, vy = b.x - a.x, b.y - a.y
    t = max(0.0, min(1.0, ((p.x - a.x) * vx + (p.y - a.y) * vy) / (vx * vx + vy * vy)))
    return math.hypot(p.x - a.x - t * vx, p.y - a.y - t * vy)


def _keeper(ball: Point) -> Callable[[Perception], RobotCommand]:
    return lambda p: keep_goal(p, SPEC, FIELD, ball).command


def test_stays_between_ball_and_goal() -> None:
    goal = own_goal_centre(FIELD)
    for ball in (Point(0.0, 0.0), Point(-1.0, 1.5), Point(-1.5, -1.8), Point(2.0, 1.0)):
        body = Body(SPEC, Pose(-2.7, 0.0, 0.0))
        simulate(body, ball, _keeper(ball), 15.0, stop_on_kick=False)
        assert not body.kicks
        assert _segment_distance(body.pose.point, goal, ball) < 0.03
        assert body.pose.point.distance_to(goal) < 0.4  # guarding, not wandering out
        # facing the ball
        bearing = math.atan2(ball.y - body.pose.y, ball.x - body.pose.x)
        assert abs(math.remainder(bearing - body.pose.theta, 2 * math.pi)) < 0.1


def test_comes_out_to_clear_a_close_ball_in_the_penalty_area() -> None:
    ball = Point(-2.5, 0.6)
    body = Body(SPEC, Pose(-2.65, 0.0, 0.0))
    simulate(body, ball, lambda p: keep_goal(p, SPEC, FIELD, ball).command, 20.0)
    assert len(body.kicks) == 1
    _, pose, distance = body.kicks[0]
    assert distance == 3.0
    assert math.cos(pose.theta) > 0.4  # away from the own goal


def test_does_not_come_out_for_a_ball_outside_the_penalty_area() -> None:
    act = keep_goal(perception(Pose(-2.65, 0.0, 0.0), None), SPEC, FIELD, Point(-1.9, 0.0))
    assert not act.clearing
    act = keep_goal(perception(Pose(-2.65, 0.0, 0.0), None), SPEC, FIELD, Point(-2.5, 0.3))
    assert act.clearing
