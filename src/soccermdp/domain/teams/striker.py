"""The baselines' ball handling: who goes for the ball, and the plain shot.

The kicker of a baseline is the own field player nearest to the ball by the
robot's own world model (ties: lowest number), the rule of
:func:`soccermdp.domain.roles.assign_roles`, so only the decisions differ
from the mdp team.  The shot is the chaser's: at the opponents' goal centre
with the strongest kick.
"""

from __future__ import annotations

import math
from abc import abstractmethod

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.areas import opponent_goal_centre
from soccermdp.domain.skills.goalie import keep_goal
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie


def nearest_field_player(perception: Perception, ball: Point) -> int:
    """Number of the own field player nearest to ``ball`` (ties: the lowest number)."""
    best: tuple[float, int] | None = None
    for r in (perception.me, *perception.teammates):
        if r.penalised or is_goalie(r):
            continue
        key = (r.pose.point.distance_to(ball), r.number)
        if best is None or key < best:
            best = key
    return perception.me.number if best is None else best[1]


def ideal_target(ball: Point, direction: float, distance: float) -> Point:
    return Point(ball.x + distance * math.cos(direction), ball.y + distance * math.sin(direction))


def kick_to(
    perception: Perception, body: BodySpec, ball: Point, direction: float, distance: float, q: float
) -> tuple[RobotCommand, Annotation]:
    """Approach and kick, annotated as the kicker's chosen kick (``q``: the team's own score)."""
    chosen = KickCandidate(ideal_target(ball, direction, distance), q)
    return approach_and_kick(perception, body, ball, direction, distance), Annotation("K", chosen_kick=chosen)


def shoot(
    perception: Perception, body: BodySpec, field: FieldSpec, ball: Point, distance: float
) -> tuple[RobotCommand, Annotation]:
    """Kick at the opponents' goal centre with ``distance`` (q is 0: the chaser scores nothing)."""
    g = opponent_goal_centre(field)
    return kick_to(perception, body, ball, math.atan2(g.y - ball.y, g.x - ball.x), distance, 0.0)


def guard(
    perception: Perception, body: BodySpec, field: FieldSpec, ball: Point, distance: float
) -> tuple[RobotCommand, Annotation]:
    """The shared goalie behaviour with its default clearing kick."""
    act = keep_goal(perception, body, field, ball, None, distance)
    mode = "clear" if act.clearing else "guard"
    return act.command, Annotation("G", positioning_target=act.target, mode=mode)


def we_attack(perception: Perception, ball: Point) -> bool:
    """Whether our nearest robot is at least as close to the ball as theirs."""
    ours = min(
        (r.pose.point.distance_to(ball) for r in (perception.me, *perception.teammates) if not r.penalised),
        default=math.inf,
    )
    theirs = min(
        (r.pose.point.distance_to(ball) for r in perception.opponents if not r.penalised), default=math.inf
    )
    return ours <= theirs


class PositioningBaseline(TeamBrain):
    """A baseline from the related work: chaser kicking, its own positioning rule.

    The goalie guards, the field player nearest the ball shoots at the goal
    centre with the longest kick, every other field player walks to
    :meth:`target` facing the ball; the baselines differ only in that target.
    """

    @abstractmethod
    def target(self, perception: Perception, ball: Point, attack: bool) -> Point: ...

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        if self.goalie:
            return guard(perception, self.body, self.field, ball, self.max_kick)
        if nearest_field_player(perception, ball) == perception.me.number:
            return shoot(perception, self.body, self.field, ball, self.max_kick)
        attack = we_attack(perception, ball)
        t = self.target(perception, ball, attack)
        heading = math.atan2(ball.y - t.y, ball.x - t.x)
        cmd = go_to(perception, self.body, Pose(t.x, t.y, heading))
        return cmd, Annotation("P", positioning_target=t, mode="attack" if attack else "defend")
