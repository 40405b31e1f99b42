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

With ``pivot_reach`` > 0, a robot that already has the ball close in front but
faces the wrong way turns *about the ball* instead: it turns towards the kick
direction while stepping sideways by the ball's distance times its turn rate,
the ball staying in front of it.  Walking round on the clearance circle costs
about 2.4 s a radian in the engine (docs/model.md); the pivot is bounded by the
sideways walk (0.12 m/s at ~0.2 m: about 1.6 s a radian).  Off by default, so
every team that does not ask for it plays as before.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BALL_RADIUS, BodySpec, KickCommand, Perception, RobotCommand
from soccermdp.domain.skills.goto import GoToParams, Obstacle, go_to
from soccermdp.domain.skills.motion import heading_error, limited, to_body, walk_scale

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
    #: Pivot about the ball when it lies within this distance (m) of the robot's centre and
    #: within ``pivot_bearing`` (rad) of straight ahead; 0 switches the pivot off.
    pivot_reach: float = 0.0
    pivot_bearing: float = 0.6
    #: ... and only for a turn larger than this (rad): a smaller one is quicker stepping out.
    pivot_min_turn: float = 0.0
    #: Share of the sideways speed limit the pivot's orbit may use (the rest corrects drift).
    pivot_share: float = 0.85
    #: Gain (1/s) pulling the ball back to the kick pose's spot in the body frame.
    pivot_gain: float = 1.0
    #: Turn gain (1/s) of the pivot, clipped to what the sideways walk allows.
    pivot_turn_gain: float = 2.5
    #: Walk round the ball facing the way we walk (a NAO walks fastest forwards) instead of
    #: facing the kick direction while farther than this (m) from the ball; the turn to the
    #: kick direction comes nearer.  Infinite: always face the kick direction.
    orbit_forward: float = math.inf
    #: Smallest carrot angle (rad) ahead on the clearance circle while walking round.
    orbit_lead: float = 0.4


DEFAULT_APPROACH = ApproachParams()
#: The quicker line-up of ``mdp-swift`` (session 12): pivot for turns past 2 rad at the ball,
#: walk forwards round it beyond 0.4 m, a longer carrot.  Chosen on the engine's line-up timing
#: (docs/results/session11/scripts/lineup.py --swift, 2 seeds), not on match results; with 6
#: seeds 1.71 s a radian against 2.36 for DEFAULT_APPROACH over the same starts (docs/model.md).
SWIFT_APPROACH = ApproachParams(pivot_reach=0.35, pivot_min_turn=2.0, orbit_forward=0.4, orbit_lead=0.7)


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
    if params.pivot_reach > 0.0:
        cmd = _pivot(body, me, ball, direction, params)
        if cmd is not None:
            return cmd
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
    turn = min(max(turn, params.orbit_lead), abs(phi) - 0.5 * params.cone, 1.2)
    side = 1.0 if phi >= 0.0 else -1.0
    pt = phi - side * turn
    # back to the field frame: "behind" is -u, "left" is n = (-uy, ux)
    ca, cl = -math.cos(pt), math.sin(pt)
    tx = ball.x + radius * (ca * ux - cl * uy)
    ty = ball.y + radius * (ca * uy + cl * ux)
    obstacle = Obstacle(ball, BALL_RADIUS, influence=params.clearance)
    heading = math.atan2(ty - me.y, tx - me.x) if rho > params.orbit_forward else direction
    return go_to(perception, body, Pose(tx, ty, heading), (obstacle,), params.walk)


def _pivot(
    body: BodySpec, me: Pose, ball: Point, direction: float, params: ApproachParams
) -> RobotCommand | None:
    """Turn about a ball close in front towards ``direction``; None when the ball is not there.

    Turning at rate w about the ball at (bx, by) in the body frame (x ahead, y to the left)
    keeps it still when the body walks at (w by, -w bx); the proportional terms hold the ball
    at the kick pose's spot (s ahead, centred) against the walk's lag and the perception's
    noise.  A walk beyond the speed ellipse is slowed as a whole, turn included.
    """
    bx, by = to_body(me, ball.x - me.x, ball.y - me.y)
    if bx <= 0.0 or math.hypot(bx, by) > params.pivot_reach or abs(math.atan2(by, bx)) > params.pivot_bearing:
        return None
    e = heading_error(me, direction)
    if abs(e) <= max(params.heading_tolerance, params.pivot_min_turn):
        return None
    s = kick_standoff(body)
    w_max = params.pivot_share * body.max_sideways / max(bx, s)
    w = min(max(params.pivot_turn_gain * e, -w_max), w_max)
    k = params.pivot_gain
    vx, vy = w * by + k * (bx - s), k * by - w * bx
    # beyond the speed ellipse slow the whole motion, turn included, so it stays a pivot
    scale = walk_scale(body, vx, vy)
    if scale > 1.0:
        vx, vy, w = vx / scale, vy / scale, w / scale
    return limited(body, vx, vy, w)
