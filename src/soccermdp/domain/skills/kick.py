"""Approach the ball, line up behind it and kick it in a given field direction.

In a frame centred on the ball with axis u along the kick direction, the
robot is at angle phi from "straight behind".  Inside a cone behind the ball
it walks straight in to the kick pose (ball centred in the kick zone, facing
u), held further back while it is still off the kick line, so it never
brushes the ball sideways.  Outside the cone it orbits: it aims at a point of
a clearance circle round the ball, turned towards "behind" by at most the
tangent angle, so its straight path never cuts the circle.  The kick is
asked for only when the ball lies inside the kick zone (with a margin) and
the heading error is small, because the engine refuses a kick otherwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BALL_RADIUS, BodySpec, KickCommand, Perception, RobotCommand
from soccermdp.domain.skills.goto import GoToParams, Obstacle, go_to
from soccermdp.domain.skills.motion import heading_error, to_body

#: Gentler than the default go-to, so the ball is not pushed on arrival; robots
#: only push back at close range, or an opponent at the ball would keep us off it.
APPROACH_WALK = GoToParams(gain=1.5, face_distance=0.4, influence=0.1)


@dataclass(frozen=True, slots=True)
class ApproachParams:
    """Tolerances and geometry of the approach-and-kick skill."""

    #: Largest heading error (rad) at which the kick is asked for.
    heading_tolerance: float = 0.1
    #: The ball must lie this far (m) inside the kick zone's edges.
    zone_margin: float = 0.01
    #: Half angle (rad) of the cone behind the ball from which we walk straight in.
    cone: float = 0.55
    #: Extra distance (m) kept from the ball while walking round it.
    clearance: float = 0.1
    #: Stand-off growth (m per m of lateral error) on the final approach.
    funnel: float = 1.5
    walk: GoToParams = APPROACH_WALK


DEFAULT_APPROACH = ApproachParams()


def kick_standoff(body: BodySpec) -> float:
    """Distance (m) from the robot centre to the ball centre in the kick pose.

    The middle of the part of the kick zone the ball can occupy without
    overlapping the body (it cannot be closer than radius + ball radius).
    """
    near = max(body.kick_zone_x[0], body.radius + BALL_RADIUS)
    return 0.5 * (near + body.kick_zone_x[1])


def kick_pose(body: BodySpec, ball: Point, direction: float) -> Pose:
    """Where the robot stands to kick ``ball`` towards ``direction``."""
    s = kick_standoff(body)
    return Pose(ball.x - s * math.cos(direction), ball.y - s * math.sin(direction), direction)


def ball_in_zone(body: BodySpec, pose: Pose, ball: Point, margin: float = 0.0) -> bool:
    """Whether ``ball`` lies inside the kick zone of a robot at ``pose`` (shrunk by margin)."""
    bx, by = to_body(pose, ball.x - pose.x, ball.y - pose.y)
    lo, hi = body.kick_zone_x
    return lo + margin <= bx <= hi - margin and abs(by) <= body.kick_zone_y - margin


def can_kick(
    body: BodySpec, pose: Pose, ball: Point, direction: float, params: ApproachParams = DEFAULT_APPROACH
) -> bool:
    """Whether a kick asked for now goes off towards ``direction``."""
    return (
        ball_in_zone(body, pose, ball, params.zone_margin)
        and abs(heading_error(pose, direction)) <= params.heading_tolerance
    )


def approach_and_kick(
    perception: Perception,
    body: BodySpec,
    ball: Point,
    direction: float,
    distance: float,
    params: ApproachParams = DEFAULT_APPROACH,
) -> RobotCommand:
    """One step of going to ``ball`` and kicking it ``distance`` m towards ``direction``."""
    me = perception.me.pose
    if can_kick(body, me, ball, direction, params):
        return RobotCommand(kick=KickCommand(distance))
    ux, uy = math.cos(direction), math.sin(direction)
    rx, ry = me.x - ball.x, me.y - ball.y
    a = rx * ux + ry * uy  # along the kick direction (negative: behind the ball)
    lat = -rx * uy + ry * ux  # to the left of the kick line
    phi = math.atan2(lat, -a)  # 0 straight behind the ball
    s = kick_standoff(body)
    if abs(phi) <= params.cone:
        back = s + params.funnel * max(0.0, abs(lat) - 0.5 * body.kick_zone_y)
        target = Pose(ball.x - back * ux, ball.y - back * uy, direction)
        return go_to(perception, body, target, (), params.walk)
    radius = body.radius + BALL_RADIUS + params.clearance
    rho = math.hypot(a, lat)
    turn = math.acos(radius / rho) if rho > radius else 0.0
    turn = min(max(turn, 0.4), abs(phi) - 0.5 * params.cone, 1.2)
    side = 1.0 if phi >= 0.0 else -1.0
    pt = phi - side * turn
    # back to the field frame: "behind" is -u, "left" is n = (-uy, ux)
    ca, cl = -math.cos(pt), math.sin(pt)
    tx = ball.x + radius * (ca * ux - cl * uy)
    ty = ball.y + radius * (ca * uy + cl * ux)
    obstacle = Obstacle(ball, BALL_RADIUS, influence=params.clearance)
    return go_to(perception, body, Pose(tx, ty, direction), (obstacle,), params.walk)
