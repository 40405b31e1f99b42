"""Compiled kernels of the positioning decision (numba, cached on disk).

Eq. 19 for one robot: the candidate places in its reach disk on the field and
the one with the best Q.  :mod:`soccermdp.domain.positioning` wraps them.
Bundles and the shared primitives: :mod:`soccermdp.domain.kernels`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit

from soccermdp.domain.kernels import GridArrays, KickTable, ValueLayers, nearest, split, value_at
from soccermdp.domain.outcome import Outcome

# numba's own typing of these kernels is the contract; mypy sees plain functions.


@njit(cache=True)
def _into(
    px: float, py: float, cx: float, cy: float, rho: float, hx: float, hy: float
) -> tuple[float, float]:
    """A point of disk(c, rho) on the field near p (alternating projections)."""
    for _ in range(8):
        dx = px - cx
        dy = py - cy
        n = math.hypot(dx, dy)
        if n > rho:
            px = cx + dx * (rho / n)
            py = cy + dy * (rho / n)
        px = min(max(px, -hx), hx)
        py = min(max(py, -hy), hy)
    return px, py


@njit(cache=True)
def position_candidates(
    cx: float,
    cy: float,
    rho: float,
    hx: float,
    hy: float,
    lattice: np.ndarray,
    segment: int,
    ax: float,
    ay: float,
    bx: float,
    by: float,
) -> np.ndarray:
    """The robot's own place, then ``lattice`` (unit disk) scaled to rho, then
    ``segment`` points between the reachable points nearest a and b, then the
    corners of the reachable part of the field (where the disk's rim crosses a
    field line, and field corners within rho); only points on the field and
    within rho.

    The corners matter when the disk reaches over a field line (a robot near or
    off the edge): the lattice covers such a clipped disk only sparsely near
    its corners, and Q is often best at one.
    """
    pa = _into(ax, ay, cx, cy, rho, hx, hy)
    pb = _into(bx, by, cx, cy, rho, hx, hy)
    n_l = lattice.shape[0]
    n_c = 12  # <= 8 rim crossings and 4 field corners
    out = np.empty((1 + n_l + segment + n_c, 2))
    out[0, 0] = cx
    out[0, 1] = cy
    m = 1
    lim = (rho * (1.0 + 1e-12)) ** 2
    corners = np.empty((n_c, 2))
    for k in range(4):  # field lines x = +-hx (k = 0, 1) and y = +-hy (k = 2, 3)
        line = hx if k % 2 == 0 else -hx
        if k >= 2:
            line = hy if k % 2 == 0 else -hy
        off = (line - cx) if k < 2 else (line - cy)
        h2 = rho * rho - off * off
        h = math.sqrt(h2) if h2 > 0.0 else 0.0
        for sgn in range(2):
            t = h if sgn == 0 else -h
            if k < 2:
                corners[2 * k + sgn, 0] = line
                corners[2 * k + sgn, 1] = cy + t
            else:
                corners[2 * k + sgn, 0] = cx + t
                corners[2 * k + sgn, 1] = line
            if h2 < 0.0:  # the line is out of reach: a point that fails the test below
                corners[2 * k + sgn, 0] = math.inf
    for k in range(4):
        corners[8 + k, 0] = hx if k % 2 == 0 else -hx
        corners[8 + k, 1] = hy if k < 2 else -hy
    for k in range(n_l + segment + n_c):
        if k < n_l:
            x = cx + rho * lattice[k, 0]
            y = cy + rho * lattice[k, 1]
        elif k < n_l + segment:
            t = (k - n_l) / (segment - 1) if segment > 1 else 0.0
            x = pa[0] + t * (pb[0] - pa[0])
            y = pa[1] + t * (pb[1] - pa[1])
        else:
            x = corners[k - n_l - segment, 0]
            y = corners[k - n_l - segment, 1]
        if abs(x) <= hx and abs(y) <= hy and (x - cx) ** 2 + (y - cy) ** 2 <= lim:
            out[m, 0] = x
            out[m, 1] = y
            m += 1
    return out[:m]


@njit(cache=True)
def position_robot(
    own: np.ndarray,
    me: int,
    opp: np.ndarray,
    rho: float,
    lattice: np.ndarray,
    segment: int,
    grid: tuple[Any, ...],
    value: tuple[Any, ...],
    kicks: tuple[Any, ...],
    best: int,
    worst: int,
    p_now: float,
    tie: float,
) -> tuple[float, float, float, int]:
    """Eq. 19 for own robot ``me`` (a row of ``own``): the best candidate and its Q.

    ``kicks`` is the :class:`KickTable` of :func:`kick_values` on ``grid`` (:class:`GridArrays`)
    with ``value`` (:class:`ValueLayers`); x_max is kick ``best`` (ours), x_min kick ``worst``
    (theirs).  A target that is a goal or out is worth its
    kick's Q wherever the robot goes.  Otherwise its value is EV at the target
    with only this robot moved to the candidate m: p from
    d = min(nearest other own robot, |m - target|) and the opponents.  Among
    candidates within ``tie`` of the best, the one nearest the robot wins.
    """
    g, val, table = GridArrays(*grid), ValueLayers(*value), KickTable(*kicks)
    kick_targets, outcomes = table.targets, table.outcomes
    cx = own[me, 0]
    cy = own[me, 1]
    targets = np.empty((2, 2))
    targets[0, 0] = kick_targets[best, 0]
    targets[0, 1] = kick_targets[best, 1]
    targets[1, 0] = kick_targets[worst, 0]
    targets[1, 1] = kick_targets[worst, 1]
    fixed = np.empty(2, np.bool_)
    fixed[0] = outcomes[best] != Outcome.FIELD
    fixed[1] = outcomes[worst] != Outcome.FIELD
    fixed_q = np.empty(2)
    fixed_q[0] = table.q_us[best]
    fixed_q[1] = table.q_them[worst]
    cand = position_candidates(
        cx, cy, rho, g.half_length, g.half_width, lattice, segment,
        targets[0, 0], targets[0, 1], targets[1, 0], targets[1, 1],
    )
    va = np.empty(2)
    vb = np.empty(2)
    others = np.empty(2)
    opp_d = np.empty(2)
    for t in range(2):
        tx = targets[t, 0]
        ty = targets[t, 1]
        if fixed[t]:
            continue
        va[t] = value_at(val.own, g, tx, ty)
        vb[t] = value_at(val.opp, g, tx, ty)
        closest = math.inf
        for k in range(own.shape[0]):
            if k != me:
                ex = tx - own[k, 0]
                ey = ty - own[k, 1]
                d2 = ex * ex + ey * ey
                if d2 < closest:
                    closest = d2
        others[t] = math.sqrt(closest)
        opp_d[t] = nearest(opp, tx, ty)
    m = cand.shape[0]
    q = np.empty(m)
    top = -math.inf
    for k in range(m):
        total = 0.0
        for t in range(2):
            if fixed[t]:
                ev = fixed_q[t]
            else:
                ex = cand[k, 0] - targets[t, 0]
                ey = cand[k, 1] - targets[t, 1]
                d = math.sqrt(ex * ex + ey * ey)
                if others[t] < d:
                    d = others[t]
                po, pq = split(d, opp_d[t])
                ev = po * va[t] + pq * vb[t]
            total += (p_now if t == 0 else 1.0 - p_now) * ev
        q[k] = total
        if total > top:
            top = total
    pick = 0
    best_move = math.inf
    for k in range(m):
        if q[k] >= top - tie:
            mv = (cand[k, 0] - cx) ** 2 + (cand[k, 1] - cy) ** 2
            if mv < best_move:
                best_move = mv
                pick = k
    return cand[pick, 0], cand[pick, 1], q[pick], m
