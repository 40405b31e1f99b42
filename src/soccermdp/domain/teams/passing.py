"""Geometric success estimates for a rolling ball, shared by the baselines.

A kicked ball rolls straight from the ball to its target.  An opponent at
distance ``d`` from that path, at ``s`` m along it, intercepts if it can
step into the path before the ball passes; the ball rolls about
``1 / SPEED_RATIO`` times faster than a robot walks, so the robot's reach
grows by ``SPEED_RATIO * s`` on top of the contact distance ``BLOCK_BASE``.
Each opponent lets the ball through with probability
``sigmoid((d - reach) / SOFTNESS)``, independently:
P(path free) is the product.  Races to a point compare walking distances
the same way.  All shapes are (kicks,) or (points,) numpy arrays.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt
from numba import njit

FloatArray = npt.NDArray[np.float64]

#: Contact distance robot centre to ball centre (m): a robot radius and a ball.
BLOCK_BASE = 0.16
#: Walking speed / mean rolling speed of the ball.
SPEED_RATIO = 0.2
#: Width (m) of the logistic step from "blocks" to "does not".
SOFTNESS = 0.05
#: Width (m) of the logistic step of a race to a point.
RACE_SOFTNESS = 0.15


def sigmoid(x: FloatArray) -> FloatArray:
    out: FloatArray = 1.0 / (1.0 + np.exp(-np.clip(x, -50.0, 50.0)))
    return out


def path_free(
    bx: float, by: float, ends: FloatArray, opponents: FloatArray
) -> FloatArray:
    """P(no opponent intercepts) for straight rolls from (bx, by) to each row of ``ends``.

    Compiled (:func:`_path_free`): the numpy expression it replaced, bit for bit (that
    version is the reference of tests/domain/teams/test_passing_kernel.py).
    """
    if opponents.shape[0] == 0:
        return np.ones(ends.shape[0])
    out = np.empty(ends.shape[0])
    _path_free(
        bx, by, np.ascontiguousarray(ends, dtype=np.float64),
        np.ascontiguousarray(opponents, dtype=np.float64), out,
    )
    return out


@njit(cache=True)
def np_clip(a: float, lo: float, hi: float) -> float:  # pragma: no cover - compiled
    """``np.clip`` of one float, as numpy's loop computes it: ``min(max(a, lo), hi)`` where max
    is ``a > lo ? a : lo`` and min ``r < hi ? r : hi``, a NaN kept."""
    r = a if (a != a or a > lo) else lo
    return r if (r != r or r < hi) else hi


@njit(cache=True, inline="always")
def roll_free(bx: float, by: float, x: float, y: float, opponents: FloatArray) -> float:  # pragma: no cover
    """:func:`path_free` of one roll from (bx, by) to (x, y): the numpy version's every operation
    in its order, one opponent at a time (the product over the opponents in their order, as
    numpy's reduction takes it); 1.0 with no opponent."""
    vx = x - bx
    vy = y - by
    length = math.sqrt(vx * vx + vy * vy)
    safe = length if length > 0.0 else 1.0
    ux = vx / safe
    uy = vy / safe
    free = 1.0
    for k in range(opponents.shape[0]):
        ox = opponents[k, 0] - bx
        oy = opponents[k, 1] - by
        s = np_clip(ox * ux + oy * uy, 0.0, length)
        ex = ox - s * ux
        ey = oy - s * uy
        d = math.sqrt(ex * ex + ey * ey)
        z = (d - (BLOCK_BASE + SPEED_RATIO * s)) / SOFTNESS
        p = 1.0 / (1.0 + math.exp(-np_clip(z, -50.0, 50.0)))
        free = p if k == 0 else free * p
    return free


@njit(cache=True)
def _path_free(
    bx: float, by: float, ends: FloatArray, opponents: FloatArray, out: FloatArray
) -> None:  # pragma: no cover - compiled
    """:func:`path_free` into ``out``, one :func:`roll_free` per end.

    Kept because it earns its keep (issue 16, session 8, 2026-12-22): a numpy call with a
    dozen (ends, opponents) temporaries cost ~40 us even for one end (the bhuman striker's
    pass ratings, every think of its striker).
    """
    for i in range(ends.shape[0]):
        out[i] = roll_free(bx, by, ends[i, 0], ends[i, 1], opponents)


def nearest_distance(points: FloatArray, robots: FloatArray) -> FloatArray:
    """Distance from each point to the nearest robot (inf when there is none)."""
    if robots.shape[0] == 0:
        return np.full(points.shape[0], np.inf)
    dx = points[:, 0][:, None] - robots[:, 0][None, :]
    dy = points[:, 1][:, None] - robots[:, 1][None, :]
    d = np.sqrt(dx * dx + dy * dy)
    out: FloatArray = d.min(axis=1)
    return out


def race(ours: FloatArray, theirs: FloatArray) -> FloatArray:
    """P(we get there first) from the two walking distances."""
    return sigmoid((theirs - ours) / RACE_SOFTNESS)
