"""Go to a pose, walking around the other robots (a potential field).

The attraction is a saturated proportional pull towards the target; every
robot (either team) closer than ``influence`` beyond body contact pushes back
and deflects sideways, so two robots meeting head-on slide past each other
instead of stalling in the field's local minimum.  Far from the target the
robot faces where it walks (a NAO walks fastest forward); near it, it turns
to the wanted heading.  No state: the same perception gives the same command.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim.types import STAND, BodySpec, Perception, RobotCommand
from soccermdp.domain.skills.motion import heading_error, limited, to_body


@dataclass(frozen=True, slots=True)
class Obstacle:
    """A disc to keep clear of, besides the robots (e.g. the ball while walking round it)."""

    centre: Point
    radius: float
    #: Gap (m) below which it pushes; None: the go-to's ``influence``.
    influence: float | None = None


@dataclass(frozen=True, slots=True)
class GoToParams:
    """Gains and distances of the go-to skill."""

    #: Speed = gain x distance (1/s) until the body's limit: smooth arrival, no overshoot.
    gain: float = 2.0
    #: Turn rate = turn_gain x heading error (1/s), clipped to the body's limit.
    turn_gain: float = 2.5
    #: Beyond this distance (m) the robot faces its direction of travel.
    face_distance: float = 0.5
    #: Close enough (m, rad) to stop: avoids dithering about the target.
    position_tolerance: float = 0.02
    heading_tolerance: float = 0.05
    #: Obstacles whose gap to our body is below this (m) push us.
    influence: float = 0.35
    #: Push at zero gap, as a multiple of our top speed (away / sideways).
    repulsion: float = 1.5
    deflection: float = 1.0


DEFAULT_GOTO = GoToParams()


def _blend_heading(travel: float, final: float, w: float) -> float:
    """The heading a fraction ``w`` of the way from ``final`` to ``travel``."""
    return wrap_angle(final + w * wrap_angle(travel - final))


def go_to(
    perception: Perception,
    body: BodySpec,
    target: Pose,
    obstacles: tuple[Obstacle, ...] = (),
    params: GoToParams = DEFAULT_GOTO,
) -> RobotCommand:
    """Walk towards ``target`` (field frame), avoiding robots and ``obstacles``."""
    me = perception.me.pose
    dx, dy = target.x - me.x, target.y - me.y
    dist = math.hypot(dx, dy)
    if dist <= params.position_tolerance and abs(heading_error(me, target.theta)) <= params.heading_tolerance:
        return STAND
    vmax = body.max_forward
    if dist > 0.0:
        speed = min(vmax, params.gain * dist)
        wx, wy = dx / dist * speed, dy / dist * speed
        ux, uy = dx / dist, dy / dist
    else:
        wx = wy = ux = uy = 0.0
    # The robots, then the obstacles; a far one (most of them) costs one hypot, the push is
    # _push's. The same arithmetic in the same order as collecting every disc as a tuple
    # first (tests/domain/skills/test_goto_reference.py). Kept because it earns its keep
    # (issue 16, measured 2026-12-21 on the shared 2-core VM, CPU time): 16.6 -> 9.4 us a call
    # at 7 v 7 and 6.0 -> 4.5 us at 3 v 3 (perceptions recorded from mdp-aligned matches),
    # 1.06x on the mdp-aligned PLAYING think at 3 v 3, 1.03x at 7 v 7 (paired runs).
    mx, my = me.x, me.y
    radius, influence, hypot = body.radius, params.influence, math.hypot
    for group in (perception.teammates, perception.opponents):
        for rob in group:
            if rob.penalised:
                continue
            q = rob.pose
            ox, oy = mx - q.x, my - q.y
            d = hypot(ox, oy)
            gap = d - radius - radius
            if gap >= influence or d == 0.0:
                continue
            wx, wy = _push(wx, wy, ox, oy, d, gap, influence, ux, uy, dist, radius, vmax, params)
    for o in obstacles:
        reach = influence if o.influence is None else o.influence
        c = o.centre
        ox, oy = mx - c.x, my - c.y
        d = hypot(ox, oy)
        gap = d - radius - o.radius
        if gap >= reach or d == 0.0:
            continue
        wx, wy = _push(wx, wy, ox, oy, d, gap, reach, ux, uy, dist, o.radius, vmax, params)
    n = math.hypot(wx, wy)
    if n > vmax:
        wx, wy = wx / n * vmax, wy / n * vmax
    w = min(max((dist - params.face_distance) / params.face_distance, 0.0), 1.0)
    heading = _blend_heading(math.atan2(dy, dx), target.theta, w) if dist > 0.0 else target.theta
    omega = params.turn_gain * heading_error(me, heading)
    # limited() scales onto the body's speed ellipse, keeping the direction
    bx, by = to_body(me, wx, wy)
    return limited(body, bx, by, omega)


def _push(
    wx: float, wy: float, ox: float, oy: float, d: float, gap: float, reach: float, ux: float,
    uy: float, dist: float, r: float, vmax: float, params: GoToParams,
) -> tuple[float, float]:
    """The wanted velocity (wx, wy) with the push of a disc of radius ``r`` at offset (ox, oy)
    (``d`` its length, ``gap`` to our body, pushing below ``reach``) added."""
    ox, oy = ox / d, oy / d
    ahead = -(ox * ux + oy * uy)  # > 0 when the obstacle lies in our way
    if gap > 0.02 and (ahead <= -0.2 or dist < d - r):
        return wx, wy  # behind us, or beyond the target: no reason to swerve
    s = ((reach - max(gap, 0.0)) / reach) ** 2 * vmax
    wx += params.repulsion * s * ox
    wy += params.repulsion * s * oy
    # slide past on the side the target lies on (left of the obstacle by default)
    tx, ty = -oy, ox
    if tx * ux + ty * uy < 0.0:
        tx, ty = -tx, -ty
    k = params.deflection * s * max(ahead, 0.0)
    return wx + k * tx, wy + k * ty
