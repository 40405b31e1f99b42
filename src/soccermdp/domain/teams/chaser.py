"""The chaser: every field player goes for the ball and shoots at the goal centre.

The simplest team there is (kids' football): no roles beyond the goalie, no
positioning, always the strongest kick straight at the goal centre.  It is
the floor every decision-making team must beat.
"""

from __future__ import annotations

import numpy as np

from soccermdp.domain.config import Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import Annotation, BodySpec, Perception, RobotCommand
from soccermdp.domain.teams.base import TeamBrain
from soccermdp.domain.teams.striker import guard, shoot


class ChaserBrain(TeamBrain):
    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        if self.goalie:
            return guard(perception, self.body, self.field, ball, self.max_kick)
        return shoot(perception, self.body, self.field, ball, self.max_kick)


def make_chaser(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> ChaserBrain:
    return ChaserBrain(number, preset, rng, body or preset.body)
