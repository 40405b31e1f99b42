"""From a wanted world-frame velocity to a legal body-frame walk command.

Teams and skills think in the field frame; the body walks in its own frame
with asymmetric limits.  Keeping the conversion and the clipping in one place
means no skill can ask for a speed the body does not have.
"""

from __future__ import annotations

import math

from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Pose, wrap_angle
from soccermdp.domain.sim.types import BodySpec, RobotCommand

#: RobotCommand(vx, vy, omega, kick), built faster (fastnew): every walking skill's command
_command = maker(RobotCommand)


def to_body(pose: Pose, wx: float, wy: float) -> tuple[float, float]:
    """A field-frame vector expressed in the body frame of ``pose`` (x forward, y left)."""
    c, s = math.cos(pose.theta), math.sin(pose.theta)
    return c * wx + s * wy, -s * wx + c * wy


def to_world(pose: Pose, bx: float, by: float) -> tuple[float, float]:
    """A body-frame vector of ``pose`` expressed in the field frame."""
    c, s = math.cos(pose.theta), math.sin(pose.theta)
    return c * bx - s * by, s * bx + c * by


def walk_scale(body: BodySpec, vx: float, vy: float) -> float:
    """How far (vx, vy) lies out on the body's speed ellipse (1 = on its rim).

    The ellipse has semi-axes max_forward / max_backward along x and
    max_sideways along y: a walk engine cannot give full forward and full
    sideways speed at once, and scaling onto it keeps the direction.
    """
    ax = body.max_forward if vx >= 0.0 else body.max_backward
    return math.hypot(vx / ax, vy / body.max_sideways)


def limited(body: BodySpec, vx: float, vy: float, omega: float) -> RobotCommand:
    """A walk command within the body's limits, same direction as asked."""
    k = walk_scale(body, vx, vy)
    if k > 1.0:
        vx, vy = vx / k, vy / k
    omega = min(max(omega, -body.max_turn), body.max_turn)
    return _command(vx, vy, omega, None)


def heading_error(pose: Pose, heading: float) -> float:
    """Signed turn (rad, in [-pi, pi)) from the robot's heading to ``heading``."""
    return wrap_angle(heading - pose.theta)
