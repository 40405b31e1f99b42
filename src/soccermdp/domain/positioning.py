"""The positioning decision (eq. 19 of the paper, as MODEL.md pins it).

A robot without the ball does not know which team will reach the ball first.
With probability p_now ours does, and kicks to x_max; otherwise theirs does,
and kicks to x_min.  The robot picks, among the places it can reach in time,
the one that makes the expected value of both outcomes largest:
``Q(m) = p_now EVm(x_max) + (1 - p_now) EVm(x_min)``.  Only the robot itself
moves to m, so only its distance to the two targets changes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from soccermdp.domain import kernels
from soccermdp.domain.config import FieldSpec
from soccermdp.domain.frame import Point
from soccermdp.domain.kicking import KickEvaluation, Outcome
from soccermdp.domain.mdp import BallControlValue

#: Rings of the polar candidate lattice (ring k holds 8 k points).
RINGS = 12
#: Samples on the segment between the two targets' nearest reachable points.
SEGMENT_SAMPLES = 33
#: Candidates whose Q is within this of the best count as tied.
TIE = 1e-12


@dataclass(frozen=True, slots=True)
class PositioningChoice:
    """Where one positioning robot goes, the Q of it, and why."""

    target: Point
    q: float
    mode: str  # "attack" (nearer x_max) or "defend" (nearer x_min)
    reach: float  # rho: how far the robot can get before the next kick
    candidates: int


@lru_cache(maxsize=8)
def _unit_lattice(rings: int) -> np.ndarray:
    """The centre and ``rings`` rings of 8 k points filling the unit disk evenly."""
    pts = [np.zeros((1, 2))]
    for k in range(1, rings + 1):
        n = 8 * k
        a = (np.arange(n) + 0.5 * (k % 2)) * (2.0 * math.pi / n)
        pts.append(np.column_stack((np.cos(a), np.sin(a))) * (k / rings))
    out = np.concatenate(pts)
    out.setflags(write=False)
    return out


def _into(p: np.ndarray, centre: np.ndarray, rho: float, field: FieldSpec) -> np.ndarray:
    """A point of disk(centre, rho) on the field near p (alternating projections)."""
    hx, hy = field.half_length, field.half_width
    for _ in range(8):
        d = p - centre
        n = math.hypot(d[0], d[1])
        if n > rho:
            p = centre + d * (rho / n)
        p = np.array([min(max(p[0], -hx), hx), min(max(p[1], -hy), hy)])
    return p


def candidates(field: FieldSpec, robot: Point, rho: float, x_max: Point, x_min: Point) -> np.ndarray:
    """Candidate positions: the robot's own place first, then a polar lattice of
    the reach disk and the segment between the two targets' nearest reachable
    points, all inside the field and within ``rho``."""
    c = np.array([robot.x, robot.y])
    lattice = c + rho * _unit_lattice(RINGS)[1:]
    a = _into(np.array([x_max.x, x_max.y]), c, rho, field)
    b = _into(np.array([x_min.x, x_min.y]), c, rho, field)
    t = np.linspace(0.0, 1.0, SEGMENT_SAMPLES)[:, None]
    seg = a + t * (b - a)
    pts = np.concatenate((lattice, seg))
    ok = (
        (np.abs(pts[:, 0]) <= field.half_length)
        & (np.abs(pts[:, 1]) <= field.half_width)
        & (np.hypot(pts[:, 0] - c[0], pts[:, 1] - c[1]) <= rho * (1.0 + 1e-12))
    )
    return np.concatenate((c[None, :], pts[ok]))


def reach(
    kicker_to_ball: float,
    opponent_to_ball: float,
    own_speed: float,
    kicker_speed: float,
    min_reach: float,
) -> float:
    """rho: the time until the next kick, expressed as distance this robot covers."""
    rho = min(kicker_to_ball, opponent_to_ball) * (own_speed / kicker_speed)
    return max(rho, min_reach)


def _target_terms(
    kicks: KickEvaluation,
    value: BallControlValue,
    others_xy: np.ndarray,
    opp_xy: np.ndarray,
    index: int,
    ours: bool,
) -> tuple[bool, float, float, float, float, float]:
    """(fixed, fixed_q, V0, V1, nearest other own, nearest opponent) at one kick's target."""
    q = float(kicks.q_us[index] if ours else kicks.q_them[index])
    if int(kicks.outcomes[index]) != Outcome.FIELD:
        return True, q, 0.0, 0.0, 0.0, 0.0
    x, y = float(kicks.targets[index, 0]), float(kicks.targets[index, 1])
    return (
        False,
        q,
        value.at(x, y, 0),
        value.at(x, y, 1),
        float(kernels.nearest(others_xy, x, y)),
        float(kernels.nearest(opp_xy, x, y)),
    )


def position(
    field: FieldSpec,
    value: BallControlValue,
    kicks: KickEvaluation,
    robot: Point,
    rho: float,
    p_now: float,
    others_xy: np.ndarray,
    opp_xy: np.ndarray,
) -> PositioningChoice:
    """The best candidate by eq. 19 (ties: the one nearest the robot)."""
    best_k, worst_k = kicks.best_kick, kicks.opponent_kick
    x_max, x_min = best_k.target, worst_k.target
    cand = candidates(field, robot, rho, x_max, x_min)
    t_max = _target_terms(kicks, value, others_xy, opp_xy, kicks.best, True)
    t_min = _target_terms(kicks, value, others_xy, opp_xy, kicks.worst, False)
    q = kernels.positioning_values(
        cand,
        p_now,
        np.array([[x_max.x, x_max.y], [x_min.x, x_min.y]]),
        np.array([t_max[0], t_min[0]]),
        np.array([t_max[1], t_min[1]]),
        np.array([t_max[2], t_min[2]]),
        np.array([t_max[3], t_min[3]]),
        np.array([t_max[4], t_min[4]]),
        np.array([t_max[5], t_min[5]]),
    )
    top = q.max()
    tied = np.flatnonzero(q >= top - TIE)
    if tied.size > 1:
        moved = np.hypot(cand[tied, 0] - robot.x, cand[tied, 1] - robot.y)
        k = int(tied[np.argmin(moved)])
    else:
        k = int(tied[0])
    target = Point(float(cand[k, 0]), float(cand[k, 1]))
    mode = "attack" if target.distance_to(x_max) < target.distance_to(x_min) else "defend"
    return PositioningChoice(target, float(q[k]), mode, rho, int(cand.shape[0]))
