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

import numpy as np
import numpy.typing as npt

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
    """P(no opponent intercepts) for straight rolls from (bx, by) to each row of ``ends``."""
    if opponents.shape[0] == 0:
        return np.ones(ends.shape[0])
    vx = ends[:, 0] - bx
    vy = ends[:, 1] - by
    length = np.sqrt(vx * vx + vy * vy)
    safe = np.where(length > 0.0, length, 1.0)
    ux, uy = vx / safe, vy / safe
    ox = opponents[:, 0][None, :] - bx
    oy = opponents[:, 1][None, :] - by
    s = np.clip(ox * ux[:, None] + oy * uy[:, None], 0.0, length[:, None])
    ex = ox - s * ux[:, None]
    ey = oy - s * uy[:, None]
    d = np.sqrt(ex * ex + ey * ey)
    p = sigmoid((d - (BLOCK_BASE + SPEED_RATIO * s)) / SOFTNESS)
    out: FloatArray = np.prod(p, axis=1)
    return out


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
