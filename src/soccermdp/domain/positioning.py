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

from soccermdp.domain import kick_kernels, position_kernels
from soccermdp.domain.config import FieldSpec
from soccermdp.domain.fastnew import maker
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


_choice = maker(PositioningChoice)  # built faster (fastnew), all fields positional
_point = maker(Point)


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


#: The lattice's rings without its centre (the robot's own place is added first).
_LATTICE = _unit_lattice(RINGS)[1:]


def candidates(field: FieldSpec, robot: Point, rho: float, x_max: Point, x_min: Point) -> np.ndarray:
    """Candidate positions: the robot's own place first, then a polar lattice of
    the reach disk and the segment between the two targets' nearest reachable
    points, all inside the field and within ``rho``."""
    out: np.ndarray = position_kernels.position_candidates(
        robot.x, robot.y, rho, field.half_length, field.half_width,
        _LATTICE, SEGMENT_SAMPLES, x_max.x, x_max.y, x_min.x, x_min.y,
    )
    return out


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


def support_kicks(kicks: KickEvaluation) -> tuple[int, int] | None:
    """The best in-field kick of each side, when neither side's best kick lands in the field.

    Then eq. 19's Q is the same everywhere (a goal or a ball out is worth its Q wherever the
    robot stands), so it would keep the robot where it is.  A robot-soccer team instead
    supports the best kick whose outcome does depend on where its robots stand: those two
    take x_max's and x_min's places.  None when eq. 19 has something to weigh, or no kick
    lands in the field.
    """
    field = Outcome.FIELD.value
    o = kicks.outcomes
    if o[kicks.best] == field or o[kicks.worst] == field:
        return None
    inside = o == field
    if not inside.any():
        return None
    q_us = np.where(inside, kicks.q_us, -np.inf)
    q_them = np.where(inside, kicks.q_them, np.inf)
    best, worst = kick_kernels.extreme_kicks(q_us, q_them, kicks.distances)
    return int(best), int(worst)


def position_in_team(
    field: FieldSpec,
    value: BallControlValue,
    kicks: KickEvaluation,
    own_xy: np.ndarray,
    me: int,
    rho: float,
    p_now: float,
    opp_xy: np.ndarray,
    support: bool = False,
) -> PositioningChoice:
    """Eq. 19 for the robot in row ``me`` of ``own_xy`` (the own robots on the field).

    ``support``: when neither best kick lands in the field, weigh the best in-field ones
    instead (:func:`support_kicks`; off: MODEL.md).
    """
    best, worst = kicks.best, kicks.worst
    if support:
        instead = support_kicks(kicks)
        if instead is not None:
            best, worst = instead
    x, y, q, n = position_kernels.position_robot(
        own_xy, me, opp_xy, rho, _LATTICE, SEGMENT_SAMPLES, value.grid.arrays, value.layers,
        kicks.table, best, worst, p_now, TIE,
    )
    t = kicks.targets
    d_max = math.hypot(x - t[best, 0], y - t[best, 1])
    d_min = math.hypot(x - t[worst, 0], y - t[worst, 1])
    mode = "attack" if d_max < d_min else "defend"
    return _choice(_point(x, y), q, mode, rho, n)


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
    """The best of :func:`candidates` by eq. 19 (ties: the one nearest the robot).

    ``others_xy``: the other own robots on the field (kicker and goalie included).
    """
    own = np.empty((others_xy.shape[0] + 1, 2))
    own[0] = (robot.x, robot.y)
    own[1:] = others_xy
    return position_in_team(field, value, kicks, own, 0, rho, p_now, opp_xy)
