"""The ball-control MDP of MODEL.md: who controls the ball next, and its value.

States are (cell, c) with c = 0 when the own team kicks next and c = 1 when
the opponents do; the own team maximises, the opponents minimise, and scoring
ends the game with +-1.  The robots are frozen where they are now, which is
what makes the model small enough to solve every decision cycle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccermdp.domain import kernels
from soccermdp.domain.config import VALUE_TOLERANCE
from soccermdp.domain.grid import Grid


@dataclass(frozen=True, eq=False)
class BallControlValue:
    """The solved value: ``own[i, j] = V(i, j, 0)``, ``opp[i, j] = V(i, j, 1)``."""

    grid: Grid
    own: np.ndarray
    opp: np.ndarray
    #: Value-iteration sweeps used.
    iterations: int
    #: Largest change of the last sweep (below the tolerance once converged).
    residual: float

    def at(self, x: float, y: float, layer: int) -> float:
        """V(z, layer) by bilinear interpolation, clamped to the outermost centres."""
        g = self.grid
        v = self.own if layer == 0 else self.opp
        return float(kernels.interp(v, g.xs[0], g.ys[0], g.dx, g.dy, x, y))


def control(x: float, y: float, own_xy: np.ndarray, opp_xy: np.ndarray) -> tuple[float, float]:
    """(p_own, p_opp) at (x, y): the share of the race to that point each team wins."""
    p, q = kernels.split(kernels.nearest(own_xy, x, y), kernels.nearest(opp_xy, x, y))
    return float(p), float(q)


def max_sweeps(gamma: float, tol: float = VALUE_TOLERANCE) -> int:
    """An upper bound on the sweeps value iteration needs (the change shrinks by gamma)."""
    return math.ceil(math.log(tol / 2.0) / math.log(gamma)) + 10


def solve(
    grid: Grid,
    own_xy: np.ndarray,
    opp_xy: np.ndarray,
    gamma: float,
    start: BallControlValue | None = None,
    tol: float = VALUE_TOLERANCE,
) -> BallControlValue:
    """Value iteration from V = 0, or from ``start`` (warm start: same fixed point)."""
    p, q = kernels.control_grid(grid.xs, grid.ys, own_xy, opp_xy)
    if start is not None and start.grid is grid:
        v0 = start.own.copy()
        v1 = start.opp.copy()
    else:
        v0 = np.zeros(grid.shape)
        v1 = np.zeros(grid.shape)
    sweeps, residual = kernels.solve(
        p, q, grid.goal_for, grid.goal_against, grid.span_di, grid.span_w,
        grid.imax_hi, grid.imin_lo, gamma, tol, max_sweeps(gamma, tol), v0, v1,
    )
    v0.setflags(write=False)
    v1.setflags(write=False)
    return BallControlValue(grid, v0, v1, int(sweeps), float(residual))
