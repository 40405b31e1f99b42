"""Positioning by dominant regions (after Nakanishi, Murakami and Naruse, RoboCup 2007, LNAI 5001, 2008).

A robot's dominant region is the part of the field it reaches before every
other robot: a Voronoi diagram in arrival time instead of distance.
Nakanishi et al. compute it with each robot's motion model and move the
receivers to where a pass can succeed.  Here the arrival time of a robot
at pose (x, y, theta) at point z is the faster of walking there
omnidirectionally (speed on the body's speed ellipse in that direction)
and turning to face z first, then walking forward:
``t = min(d / v(alpha), |alpha| / max_turn + d / max_forward)`` with
alpha the bearing of z off the heading (the perception carries no robot
velocities, so the robot is taken at rest).  Regions are sampled on a
0.1 m grid over every robot on the field, both teams.  A non-kicking field
player then picks, inside its own region:

* attacking (our nearest robot is at least as close to the ball): the
  sample maximising ``P(pass lane free) x (0.6 closeness to the opponents'
  goal + 0.4 dominance margin)``, among points one kick can reach and at
  least ``min_pass`` from the ball; the margin (how much sooner than any
  other robot, capped at ``margin_cap`` s) stands for the size of the
  region around the point, which the paper maximises;
* defending: the sample nearest to the point half way from the ball to the
  own goal centre (our addition, so the baseline also defends).

Kicking is the chaser's (:mod:`soccermdp.domain.teams.striker`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import BodySpec, Perception
from soccermdp.domain.teams.passing import FloatArray, path_free
from soccermdp.domain.teams.samples import field_samples
from soccermdp.domain.teams.striker import PositioningBaseline


@dataclass(frozen=True, slots=True)
class DominantParams:
    """How a receiving point is scored inside the dominant region."""

    min_pass: float = 0.8
    margin_cap: float = 3.0
    goal_weight: float = 0.6


DEFAULT_DOMINANT = DominantParams()


def arrival_times(samples: FloatArray, poses: FloatArray, body: BodySpec) -> FloatArray:
    """(robots, samples) time (s) for each robot at rest to reach each sample."""
    rx = samples[:, 0][None, :] - poses[:, 0][:, None]
    ry = samples[:, 1][None, :] - poses[:, 1][:, None]
    c = np.cos(poses[:, 2])[:, None]
    s = np.sin(poses[:, 2])[:, None]
    ahead = rx * c + ry * s  # body-frame offsets: d cos(alpha), d sin(alpha)
    left = ry * c - rx * s
    # (np.hypot and np.where with scalars are several times slower than this arithmetic)
    inv_vx = 1.0 / body.max_backward + (ahead >= 0.0) * (1.0 / body.max_forward - 1.0 / body.max_backward)
    ax = ahead * inv_vx
    ay = left * (1.0 / body.max_sideways)
    omni = np.sqrt(ax * ax + ay * ay)
    turn_first = np.arctan2(np.abs(left), ahead) * (1.0 / body.max_turn) + np.sqrt(rx * rx + ry * ry) * (
        1.0 / body.max_forward
    )
    t: FloatArray = np.minimum(omni, turn_first)
    return t


def region_mask(times: FloatArray, index: int) -> np.ndarray:
    """Samples robot ``index`` reaches strictly first (ties go to the lower index)."""
    out: np.ndarray = np.argmin(times, axis=0) == index
    return out


def receiving_point(
    field: FieldSpec,
    poses: FloatArray,
    is_opponent: np.ndarray,
    index: int,
    ball: Point,
    attack: bool,
    body: BodySpec,
    reach: float,
    params: DominantParams = DEFAULT_DOMINANT,
) -> Point:
    """Where robot ``index`` of ``poses`` (x, y, theta rows) should stand, inside its region."""
    s = field_samples(field)
    times = arrival_times(s, poses, body)
    mine = region_mask(times, index)
    if not mine.any():
        return Point(float(poses[index, 0]), float(poses[index, 1]))
    z = s[mine]
    if not attack:
        dx, dy = 0.5 * (ball.x - field.half_length), 0.5 * ball.y
        k = int(np.argmin((z[:, 0] - dx) ** 2 + (z[:, 1] - dy) ** 2))
        return Point(float(z[k, 0]), float(z[k, 1]))
    others = np.delete(times[:, mine], index, axis=0)
    margin = np.minimum(others.min(axis=0) - times[index, mine], params.margin_cap) / params.margin_cap
    gx = z[:, 0] - field.half_length
    goal = 1.0 - np.sqrt(gx * gx + z[:, 1] * z[:, 1]) / field.length
    lane = path_free(ball.x, ball.y, z, poses[is_opponent, :2])
    score = lane * (params.goal_weight * goal + (1.0 - params.goal_weight) * margin)
    db = np.sqrt((z[:, 0] - ball.x) ** 2 + (z[:, 1] - ball.y) ** 2)
    ok = (db >= params.min_pass) & (db <= reach)
    if ok.any():
        score = np.where(ok, score, -np.inf)
    k = int(np.argmax(score))
    return Point(float(z[k, 0]), float(z[k, 1]))


def poses_of(perception: Perception) -> tuple[FloatArray, np.ndarray]:
    """(n, 3) poses of every robot on the field, this robot first; which rows are opponents."""
    rows = [(perception.me.pose.x, perception.me.pose.y, perception.me.pose.theta)]
    flags = [False]
    for group, opp in ((perception.teammates, False), (perception.opponents, True)):
        for r in group:
            if not r.penalised:
                rows.append((r.pose.x, r.pose.y, r.pose.theta))
                flags.append(opp)
    return np.array(rows, dtype=np.float64), np.array(flags, dtype=bool)


class DominantBrain(PositioningBaseline):
    params: DominantParams = DEFAULT_DOMINANT

    def target(self, perception: Perception, ball: Point, attack: bool) -> Point:
        poses, opp = poses_of(perception)
        return receiving_point(self.field, poses, opp, 0, ball, attack, self.body, self.max_kick, self.params)


def make_dominant(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> DominantBrain:
    return DominantBrain(number, preset, rng, body or BodySpec())
