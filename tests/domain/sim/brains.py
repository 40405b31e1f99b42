"""Small scripted brains for engine tests (no dependency on the team registry)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from soccermdp.domain.frame import Pose, wrap_angle
from soccermdp.domain.sim.types import (
    STAND,
    Annotation,
    BodySpec,
    GamePhase,
    KickCommand,
    Perception,
    RobotCommand,
)

BODY = BodySpec()
#: Robot centre to ball centre when kicking (the middle of the usable kick zone).
STANDOFF = 0.5 * (max(BODY.kick_zone_x[0], BODY.radius + 0.0325) + BODY.kick_zone_x[1])


def walk_to(me: Pose, x: float, y: float, heading: float, gain: float = 2.0) -> RobotCommand:
    """A body-frame command that drives ``me`` to (x, y) and turns it to ``heading``."""
    dx, dy = x - me.x, y - me.y
    c, s = math.cos(me.theta), math.sin(me.theta)
    bx, by = c * dx + s * dy, -s * dx + c * dy
    turn = wrap_angle(heading - me.theta)
    return RobotCommand(gain * bx, gain * by, 2.0 * turn)


class Stander:
    """Does nothing, ever."""

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        return STAND, Annotation("P")


@dataclass
class Chaser:
    """Walks behind the ball and kicks it ``distance`` m towards +x (own frame); READY: to the ready pose."""

    distance: float = 3.0
    aim_y: float = 0.0

    def think(self, p: Perception) -> tuple[RobotCommand, Annotation]:
        me = p.me.pose
        if p.phase is GamePhase.READY and p.ready_pose is not None:
            r = p.ready_pose
            return walk_to(me, r.x, r.y, r.theta), Annotation("P")
        if p.phase is not GamePhase.PLAYING or p.ball is None:
            return STAND, Annotation("K")
        b = p.ball
        heading = math.atan2(self.aim_y - b.y, 3.0 - b.x)
        tx, ty = b.x - STANDOFF * math.cos(heading), b.y - STANDOFF * math.sin(heading)
        cmd = walk_to(me, tx, ty, heading)
        if math.hypot(me.x - tx, me.y - ty) < 0.03 and abs(wrap_angle(heading - me.theta)) < 0.1:
            return RobotCommand(kick=KickCommand(self.distance)), Annotation("K")
        return cmd, Annotation("K")


class Kicker:
    """Kicks ``distance`` straight ahead whenever asked (for calibration)."""

    def __init__(self, distance: float) -> None:
        self.distance = distance

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        return RobotCommand(kick=KickCommand(self.distance)), Annotation("K")
