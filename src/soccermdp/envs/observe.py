"""Every robot's observation from the true state, compiled (one call per environment step).

The layout is docs/envs.md's; :class:`~soccermdp.envs.core.MatchCore` documents the frames.
A Python version of the same arithmetic runs robot by robot for the noisy profiles
(``MatchCore._perceived``); tests/envs check that the two agree without noise.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def observe(
    bodies: np.ndarray,
    rob: np.ndarray,
    kicking: np.ndarray,
    flip: float,
    half_length: float,
    time_left: float,
    n: int,
    others: np.ndarray,
    bounds: np.ndarray,
    out: np.ndarray,
) -> None:
    """Fill ``out`` ((2n, 13 + 4n) float32) from the state's arrays (HOME's n robots first).

    ``bodies``: x, y, vx, vy (world frame) of the ball, then of every robot (entries past them
    are not read); ``rob[i, 0]``: robot i's heading (world frame; other columns are not read);
    ``kicking[i]`` > 0 while robot i kicks (``Engine.arrays`` gives all three); ``flip``: +1 in
    the first half, -1 in the second; ``others[i]``: state indices of robot i's teammates, then
    its opponents, by number.  Every entry is clipped to [``bounds[0]``, ``bounds[1]``] (the
    observation space).
    """
    n2 = 2 * n
    bx, by, bvx, bvy = bodies[0], bodies[1], bodies[2], bodies[3]
    low, high = bounds[0], bounds[1]
    width = out.shape[1]
    for i in range(n2):
        o = 4 + 4 * i
        x, y, th = bodies[o], bodies[o + 1], rob[i, 0]
        c, s = math.cos(th), math.sin(th)
        t = flip if i < n else -flip  # +1: this robot's team attacks world +x
        dx, dy = bx - x, by - y
        row = out[i]
        row[0] = c * dx + s * dy
        row[1] = -s * dx + c * dy
        row[2] = c * bvx + s * bvy
        row[3] = -s * bvx + c * bvy
        row[4] = t * x
        row[5] = t * y
        row[6] = t * c
        row[7] = t * s
        gx = t * half_length  # the opponents' goal centre, then our own
        dx, dy = gx - x, -y
        row[8] = c * dx + s * dy
        row[9] = -s * dx + c * dy
        dx = -gx - x
        row[10] = c * dx + s * dy
        row[11] = -s * dx + c * dy
        row[12] = 1.0
        row[13] = 1.0 if kicking[i] > 0 else 0.0
        row[14] = time_left
        for k in range(others.shape[1]):
            j = 4 + 4 * others[i, k]
            dx, dy = bodies[j] - x, bodies[j + 1] - y
            row[15 + 2 * k] = c * dx + s * dy
            row[16 + 2 * k] = -s * dx + c * dy
        for k in range(width):
            row[k] = min(max(row[k], low[k]), high[k])
