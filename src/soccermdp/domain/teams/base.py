"""What every team's brain shares: the ball memory, the phases, the goalie.

A brain remembers the last ball it saw (the perception drops the ball on a
missed detection) and decides from it; before it has ever seen the ball it
assumes the centre spot, where every kick-off places it.  Outside PLAYING,
and during the opponents' pending kick-off, it runs the shared set-play
skill; a penalised robot stands still.  Team
code only writes :meth:`TeamBrain.play`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from soccermdp.domain.config import Preset
from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import (
    GOALIE_NUMBER,
    STAND,
    Annotation,
    BodySpec,
    GamePhase,
    Perception,
    RobotCommand,
    SeenRobot,
)
from soccermdp.domain.skills.formation import kickoff_pose, set_play

CENTRE_SPOT = Point(0.0, 0.0)
#: Annotation(...) with every field given, built faster (fastnew): one a think outside PLAYING
_annotation = maker(Annotation)


def is_goalie(robot: SeenRobot) -> bool:
    """The goalie flag of the perception, or robot number 1."""
    return robot.goalie or robot.number == GOALIE_NUMBER


class TeamBrain(ABC):
    """One robot of a team; subclasses decide in PLAYING."""

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        self.number = number
        self.preset = preset
        self.field = preset.field
        self.rng = rng
        self.body = body
        self.goalie = number == GOALIE_NUMBER
        #: The longest kick of the preset: what "the strongest kick" means.
        self.max_kick = max(preset.decision.kicks)
        self._ball: Point | None = None

    @property
    def last_ball(self) -> Point:
        """The ball as last seen (the centre spot before the first sighting)."""
        return CENTRE_SPOT if self._ball is None else self._ball

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        if perception.ball is not None:
            self._ball = perception.ball
        role = "G" if self.goalie or is_goalie(perception.me) else "P"
        if perception.me.penalised:
            return STAND, Annotation("X")
        cmd = set_play(perception, self.body, self.field)
        if cmd is not None:
            waiting = perception.phase is GamePhase.PLAYING
            ours = perception.our_kickoff and not waiting
            target = kickoff_pose(perception.me.number, self.field, ours).point
            mode = "wait" if waiting else perception.phase.value
            return cmd, _annotation(role, (), None, None, target, mode, None)
        return self.play(perception, self.last_ball)

    @abstractmethod
    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        """The decision in PLAYING, from ``ball`` (seen now or remembered)."""
