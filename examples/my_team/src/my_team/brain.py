"""A small team of one's own, written against soccermdp's Brain API (docs/brain-api.md, version 1).

Every field player walks behind the ball on the line from the opponents' goal through the ball,
turns to face the goal and kicks as hard as it can; the goalie stays on its goal line between
the ball and the goal centre.  :class:`TeamBrain` does the rest (kick-off positions in READY,
standing still in SET and while penalised, remembering the ball when it is not seen), so only
``play`` is written here.  Everything is in the team's own frame: it always attacks +x.
"""

from __future__ import annotations

import math

import numpy as np

from soccermdp.domain.config import Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCommand, Perception, RobotCommand
from soccermdp.domain.teams.base import TeamBrain

#: How far behind the ball (m) a kicker lines up, and how well (rad) it must face the goal to kick.
BEHIND = 0.17
AIM = 0.15


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class MyBrain(TeamBrain):
    """One robot of ``my-team``."""

    def walk_to(self, perception: Perception, x: float, y: float, heading: float) -> RobotCommand:
        """A body-frame walking command towards the pose (x, y, heading) of the team frame."""
        me = perception.me.pose
        dx, dy = x - me.x, y - me.y
        c, s = math.cos(me.theta), math.sin(me.theta)
        fx, fy = c * dx + s * dy, -s * dx + c * dy  # the target in the body frame
        dist = math.hypot(fx, fy)
        gain = min(1.0, dist / 0.3)  # slow down near the target
        b = self.body
        vx = b.max_forward * gain * fx / dist if dist > 1e-9 else 0.0
        vy = b.max_sideways * gain * fy / dist if dist > 1e-9 else 0.0
        omega = max(-b.max_turn, min(b.max_turn, 2.0 * _wrap(heading - me.theta)))
        return RobotCommand(vx, vy, omega)

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        half_length = self.field.half_length
        if self.goalie:
            goal_x = -half_length + 0.25
            y = max(-0.5 * self.field.goal_width, min(0.5 * self.field.goal_width, 0.5 * ball.y))
            target = Point(goal_x, y)
            return self.walk_to(perception, goal_x, y, 0.0), Annotation("G", positioning_target=target)
        # the opponents' goal centre, and where to stand to kick the ball into it
        aim = math.atan2(0.0 - ball.y, half_length - ball.x)
        spot = Point(ball.x - BEHIND * math.cos(aim), ball.y - BEHIND * math.sin(aim))
        me = perception.me.pose
        lined_up = me.point.distance_to(spot) < 0.06 and abs(_wrap(aim - me.theta)) < AIM
        cmd = self.walk_to(perception, spot.x, spot.y, aim)
        if lined_up:
            cmd = RobotCommand(cmd.vx, cmd.vy, cmd.omega, KickCommand(self.max_kick))
        return cmd, Annotation("K", positioning_target=spot, mode="attack")


def make_team(number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None) -> MyBrain:
    """Walk behind the ball, face the goal, kick hard (an example team to copy)."""
    return MyBrain(number, preset, rng, body or preset.body)
