"""A tiny kinematic body for the skill tests: integrate commands, no physics engine.

Velocities are clipped per axis to the BodySpec limits and ramped at
``max_accel``; a kick is accepted only if the ball lies in the kick zone when
it starts (what the engine promises), and the robot then stands still for
``kick_duration``.  The ball does not move unless kicked.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import (
    BodySpec,
    GamePhase,
    Perception,
    RobotCommand,
    SeenRobot,
)

PERIOD = 0.1
STEP = 0.01


def perception(
    me: Pose,
    ball: Point | None,
    teammates: Sequence[tuple[int, Pose]] = (),
    opponents: Sequence[tuple[int, Pose]] = (),
    number: int = 2,
    phase: GamePhase = GamePhase.PLAYING,
    our_kickoff: bool = False,
    time: float = 0.0,
    their_kickoff: bool = False,
) -> Perception:
    """A hand-built perception; robot number 1 of each team is its goalie."""
    return Perception(
        time=time,
        phase=phase,
        me=SeenRobot(number, me, goalie=number == 1),
        teammates=tuple(SeenRobot(n, p, goalie=n == 1) for n, p in teammates),
        opponents=tuple(SeenRobot(n, p, goalie=n == 1) for n, p in opponents),
        ball=ball,
        ball_velocity=Point(0.0, 0.0),
        our_kickoff=our_kickoff,
        their_kickoff=their_kickoff,
    )


def _clip(v: float, lo: float, hi: float) -> float:
    return min(max(v, lo), hi)


@dataclass
class Body:
    """One simulated robot: pose, current body velocity, kick log."""

    spec: BodySpec
    pose: Pose
    v: tuple[float, float, float] = (0.0, 0.0, 0.0)
    kicks: list[tuple[float, Pose, float]] = field(default_factory=list)  # (time, pose, distance)
    refused: int = 0
    busy_until: float = -1.0
    max_speed_seen: float = 0.0

    def run(self, cmd: RobotCommand, ball: Point, t: float) -> None:
        """Hold ``cmd`` for one decision period starting at time ``t``."""
        s = self.spec
        if cmd.kick is not None and t >= self.busy_until:
            if _in_zone(s, self.pose, ball):
                self.kicks.append((t, self.pose, cmd.kick.distance))
                self.busy_until = t + s.kick_duration
            else:
                self.refused += 1
        want = (
            _clip(cmd.vx, -s.max_backward, s.max_forward),
            _clip(cmd.vy, -s.max_sideways, s.max_sideways),
            _clip(cmd.omega, -s.max_turn, s.max_turn),
        )
        if t < self.busy_until:
            want = (0.0, 0.0, 0.0)
        for _ in range(round(PERIOD / STEP)):
            dv = s.max_accel * STEP
            vx = self.v[0] + _clip(want[0] - self.v[0], -dv, dv)
            vy = self.v[1] + _clip(want[1] - self.v[1], -dv, dv)
            om = want[2]
            self.v = (vx, vy, om)
            c, sn = math.cos(self.pose.theta), math.sin(self.pose.theta)
            self.pose = Pose(
                self.pose.x + (c * vx - sn * vy) * STEP,
                self.pose.y + (sn * vx + c * vy) * STEP,
                self.pose.theta + om * STEP,
            )


def _in_zone(s: BodySpec, pose: Pose, ball: Point) -> bool:
    dx, dy = ball.x - pose.x, ball.y - pose.y
    c, sn = math.cos(pose.theta), math.sin(pose.theta)
    bx, by = c * dx + sn * dy, -sn * dx + c * dy
    return s.kick_zone_x[0] <= bx <= s.kick_zone_x[1] and abs(by) <= s.kick_zone_y


def simulate(
    body: Body,
    ball: Point,
    skill: Callable[[Perception], RobotCommand],
    seconds: float,
    stop_on_kick: bool = True,
    opponents: Sequence[tuple[int, Pose]] = (),
) -> list[Pose]:
    """Run ``skill`` on the body for ``seconds``; the poses at every decision."""
    poses = [body.pose]
    t = 0.0
    for _ in range(round(seconds / PERIOD)):
        cmd = skill(perception(body.pose, ball, opponents=opponents, time=t))
        body.run(cmd, ball, t)
        poses.append(body.pose)
        t += PERIOD
        if stop_on_kick and body.kicks:
            break
    return poses
