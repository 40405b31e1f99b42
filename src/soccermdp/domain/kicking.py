"""The kicking decision: every kick of the kick set, its Q, the best ones.

Q is always from the own team's side (+1 good for us).  A kick that scores
is worth +1, an own goal -1; one that leaves the field is worth the value of
the exit point for the team that did not kick; otherwise the expected value
of the ideal target (MODEL.md, "The kicking decision").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import IntEnum
from functools import lru_cache

import numpy as np

from soccermdp.domain import kernels
from soccermdp.domain.config import DecisionParams, FieldSpec
from soccermdp.domain.frame import Point
from soccermdp.domain.mdp import BallControlValue


class Outcome(IntEnum):
    """Where the ideal kick ends."""

    FIELD = 0
    GOAL_FOR = 1
    GOAL_AGAINST = -1
    OUT = 2


@dataclass(frozen=True, slots=True)
class Kick:
    """One kick action: direction and ideal distance, its target and value."""

    angle: float
    distance: float
    target: Point
    q: float
    outcome: Outcome


@dataclass(frozen=True, eq=False)
class KickEvaluation:
    """All kicks from one ball position, in the order angle-major, distance-minor.

    ``q_us[k]`` is Q when we kick, ``q_them[k]`` when the opponents do (they
    differ only for kicks that go out).
    """

    ball: Point
    angles: np.ndarray
    distances: np.ndarray
    targets: np.ndarray
    q_us: np.ndarray
    q_them: np.ndarray
    outcomes: np.ndarray
    best: int
    worst: int

    def kick(self, k: int, ours: bool = True) -> Kick:
        na = self.angles.shape[0]
        ns = self.distances.shape[0]
        assert 0 <= k < na * ns
        return Kick(
            angle=float(self.angles[k // ns]),
            distance=float(self.distances[k % ns]),
            target=Point(float(self.targets[k, 0]), float(self.targets[k, 1])),
            q=float(self.q_us[k] if ours else self.q_them[k]),
            outcome=Outcome(int(self.outcomes[k])),
        )

    @property
    def best_kick(self) -> Kick:
        """Our best kick: largest Q (ties: the longer kick, then the smaller angle)."""
        return self.kick(self.best, ours=True)

    @property
    def opponent_kick(self) -> Kick:
        """The opponents' best kick: smallest Q (ties as for ours)."""
        return self.kick(self.worst, ours=False)


@lru_cache(maxsize=64)
def kick_set(params: DecisionParams) -> tuple[np.ndarray, np.ndarray]:
    """(angles, distances) of the kick set: ``angles`` directions from 0, the given distances."""
    angles = np.arange(params.angles, dtype=np.float64) * (2.0 * math.pi / params.angles)
    dists = np.asarray(params.kicks, dtype=np.float64)
    angles.setflags(write=False)
    dists.setflags(write=False)
    return angles, dists


def clamp_ball(field: FieldSpec, ball: Point) -> Point:
    """A ball seen off the field is decided for at the nearest point on the field."""
    return Point(
        min(max(ball.x, -field.half_length), field.half_length),
        min(max(ball.y, -field.half_width), field.half_width),
    )


def evaluate_kicks(
    field: FieldSpec,
    params: DecisionParams,
    value: BallControlValue,
    ball: Point,
    own_xy: np.ndarray,
    opp_xy: np.ndarray,
) -> KickEvaluation:
    """Q of every kick from ``ball`` with every robot where it is now."""
    z = clamp_ball(field, ball)
    angles, dists = kick_set(params)
    g = value.grid
    targets, q_us, q_them, outcomes = kernels.kick_values(
        z.x, z.y, dists, angles, field.half_length, field.half_width, 0.5 * field.goal_width,
        value.own, value.opp, g.xs[0], g.ys[0], g.dx, g.dy, own_xy, opp_xy,
    )
    best, worst = kernels.extreme_kicks(q_us, q_them, dists.shape[0], dists)
    return KickEvaluation(z, angles, dists, targets, q_us, q_them, outcomes, int(best), int(worst))
