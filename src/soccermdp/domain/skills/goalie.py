"""Goal keeping: guard the goal from the segment between ball and goal centre.

The goalie stands on the segment from the own goal centre to the ball, at
``guard_radius`` from the goal centre (an arc in front of the goal), facing
the ball: wherever the ball is, the goalie covers the direct line to the
goal centre.  When the ball is in the own penalty area and within
``clear_radius`` of the goalie, it comes out and kicks the ball away, by
default straight away from the goal centre (at most ``max_clear_angle`` off
+x) with the longest kick; a team may pass its own clearing kick.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BodySpec, Perception, RobotCommand
from soccermdp.domain.skills.areas import own_goal_centre, own_penalty_area
from soccermdp.domain.skills.goto import GoToParams, go_to
from soccermdp.domain.skills.kick import approach_and_kick

#: The goalie turns to face the ball early: it guards facing it.
GOALIE_WALK = GoToParams(face_distance=0.3)


@dataclass(frozen=True, slots=True)
class GoalieParams:
    """Where the goalie guards and when it comes out."""

    #: Distance (m) from the goal centre of the guarding arc.
    guard_radius: float = 0.35
    #: Come out when the ball is in the penalty area and this close (m) to the goalie.
    clear_radius: float = 1.2
    #: Largest angle (rad) off +x of the default clearing kick.
    max_clear_angle: float = 1.0
    walk: GoToParams = GOALIE_WALK


DEFAULT_GOALIE = GoalieParams()


@dataclass(frozen=True, slots=True)
class GoalieAction:
    """The goalie's command, and whether it is clearing (for the annotation)."""

    command: RobotCommand
    clearing: bool
    target: Point


def guard_point(field: FieldSpec, ball: Point | None, params: GoalieParams = DEFAULT_GOALIE) -> Pose:
    """The guarding pose: on the goal-centre-to-ball segment, facing the ball."""
    g = own_goal_centre(field)
    if ball is None:
        return Pose(g.x + params.guard_radius, g.y, 0.0)
    dx, dy = ball.x - g.x, ball.y - g.y
    d = math.hypot(dx, dy)
    if d < 1e-9:
        return Pose(g.x + params.guard_radius, g.y, 0.0)
    r = min(params.guard_radius, d)
    heading = math.atan2(dy, dx)
    return Pose(g.x + r * dx / d, g.y + r * dy / d, heading)


def should_clear(
    field: FieldSpec, me: Point, ball: Point | None, params: GoalieParams = DEFAULT_GOALIE
) -> bool:
    """Whether the ball is in the own penalty area and close enough to come out for."""
    if ball is None:
        return False
    return own_penalty_area(field).contains(ball) and me.distance_to(ball) <= params.clear_radius


def clear_direction(field: FieldSpec, ball: Point, params: GoalieParams = DEFAULT_GOALIE) -> float:
    """Straight away from the own goal centre, at most ``max_clear_angle`` off +x."""
    g = own_goal_centre(field)
    a = math.atan2(ball.y - g.y, ball.x - g.x)
    return min(max(a, -params.max_clear_angle), params.max_clear_angle)


def keep_goal(
    perception: Perception,
    body: BodySpec,
    field: FieldSpec,
    ball: Point | None,
    clear_kick: tuple[float, float] | None = None,
    kick_distance: float = 3.0,
    params: GoalieParams = DEFAULT_GOALIE,
    guard: Pose | None = None,
) -> GoalieAction:
    """Guard, or clear with ``clear_kick`` = (direction, distance) if given, else the default.

    ``guard``: the team's own guarding pose (None: :func:`guard_point`'s arc).
    """
    me = perception.me.pose
    if ball is not None and should_clear(field, me.point, ball, params):
        direction, distance = clear_kick if clear_kick is not None else (
            clear_direction(field, ball, params), kick_distance
        )
        return GoalieAction(approach_and_kick(perception, body, ball, direction, distance), True, ball)
    pose = guard_point(field, ball, params) if guard is None else guard
    return GoalieAction(go_to(perception, body, pose, (), params.walk), False, pose.point)
