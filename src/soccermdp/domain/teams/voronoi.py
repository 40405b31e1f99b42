"""Positioning by Voronoi cells (after Dashti et al., RoboCup 2005, LNAI 4020, 2006).

DPVC spreads the positioning players over the field by Voronoi cells, and
pulls them towards the important places by attraction to the ball and the
goals, which depend on attack or defence.  Our reading, as one rule: the
cells are those of every robot on the field (both teams, goalies included;
sampled on a 0.1 m grid), and each non-kicking field player walks to the
centroid of its own cell weighted by an attraction density
``exp(-|z - ball|^2 / (2 sigma^2)) * (1 + goal_weight * f(x))``, where f
rises linearly towards the opponents' goal when we attack (our nearest
robot is at least as close to the ball as theirs) and towards our own goal
when we defend.  Moving every robot to its weighted centroid is a Lloyd
step: repeated, it spreads the team over the field, dense near the ball.
A weighted centroid of a convex cell lies in the cell, so the target is
always a place this robot reaches before any other robot.  Kicking is the
chaser's (:mod:`soccermdp.domain.teams.striker`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import BodySpec, Perception
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.samples import field_samples
from soccermdp.domain.teams.striker import PositioningBaseline


@dataclass(frozen=True, slots=True)
class VoronoiParams:
    """The attraction density of the weighted centroids."""

    #: Spread (m) of the attraction to the ball.
    ball_sigma: float = 1.5
    #: Extra weight at the goal end the team is drawn to (attack: theirs, defence: ours).
    goal_weight: float = 1.0


DEFAULT_VORONOI = VoronoiParams()


@njit(cache=True)
def cell_mask(samples: FloatArray, generators: FloatArray, index: int) -> np.ndarray:
    """Which samples lie in the Voronoi cell of ``generators[index]`` (ties: lower index).

    Compiled, without the (samples, generators) distance table: a sample is dropped as soon
    as one generator is nearer, trying first the one that took the previous (neighbouring)
    sample; the squared distances are the numpy expression's, so the cell is the same.
    """
    n = generators.shape[0]
    gx, gy = generators[index, 0], generators[index, 1]
    out = np.zeros(samples.shape[0], dtype=np.bool_)
    last = -1
    for k in range(samples.shape[0]):
        zx, zy = samples[k, 0], samples[k, 1]
        mine_d2 = (zx - gx) ** 2 + (zy - gy) ** 2
        if last >= 0:
            d2 = (zx - generators[last, 0]) ** 2 + (zy - generators[last, 1]) ** 2
            if d2 < mine_d2 or (d2 == mine_d2 and last < index):
                continue
        mine = True
        for j in range(n):
            if j == index or j == last:  # noqa: SIM109  (numba compiles plain comparisons)
                continue
            d2 = (zx - generators[j, 0]) ** 2 + (zy - generators[j, 1]) ** 2
            if d2 < mine_d2 or (d2 == mine_d2 and j < index):
                mine = False
                last = j
                break
        out[k] = mine
    return out


def attraction_point(
    field: FieldSpec,
    generators: FloatArray,
    index: int,
    ball: Point,
    attack: bool,
    params: VoronoiParams = DEFAULT_VORONOI,
) -> Point:
    """The density-weighted centroid of the cell of ``generators[index]``."""
    s = field_samples(field)
    mine = cell_mask(s, generators, index)
    if not mine.any():
        return Point(float(generators[index, 0]), float(generators[index, 1]))
    z = s[mine]
    w = np.exp(-((z[:, 0] - ball.x) ** 2 + (z[:, 1] - ball.y) ** 2) / (2.0 * params.ball_sigma**2))
    f = (z[:, 0] + field.half_length) / field.length
    w = w * (1.0 + params.goal_weight * (f if attack else 1.0 - f))
    c = (w[:, None] * z).sum(axis=0) / w.sum()
    return Point(float(c[0]), float(c[1]))


def all_robots(perception: Perception) -> FloatArray:
    """(n, 2) positions of every robot on the field, this robot first."""
    rows = [(perception.me.pose.x, perception.me.pose.y)]
    for group in (perception.teammates, perception.opponents):
        rows.extend((r.pose.x, r.pose.y) for r in group if not r.penalised)
    return np.array(rows, dtype=np.float64)


class VoronoiBrain(PositioningBaseline):
    params: VoronoiParams = DEFAULT_VORONOI

    def target(self, perception: Perception, ball: Point, attack: bool) -> Point:
        return attraction_point(self.field, all_robots(perception), 0, ball, attack, self.params)


def make_voronoi(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> VoronoiBrain:
    return VoronoiBrain(number, preset, rng, body or preset.body)
