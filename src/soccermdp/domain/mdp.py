"""The ball-control MDP of MODEL.md: who controls the ball next, and its value.

States are (cell, c) with c = 0 when the own team kicks next and c = 1 when
the opponents do; the own team maximises, the opponents minimise, and scoring
ends the game with +-1.  The robots are frozen where they are now, which is
what makes the model small enough to solve every decision cycle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

from soccermdp.domain import kernels, solver
from soccermdp.domain.config import VALUE_TOLERANCE
from soccermdp.domain.fastnew import maker
from soccermdp.domain.grid import Grid


@dataclass(frozen=True, eq=False)
class BallControlValue:
    """The solved value: ``own[i, j] = V(i, j, 0)``, ``opp[i, j] = V(i, j, 1)``."""

    grid: Grid
    own: np.ndarray
    opp: np.ndarray
    #: Value-iteration sweeps (full Bellman backups) used.
    iterations: int
    #: Largest change of the last sweep (below the tolerance once converged).
    residual: float
    #: Where each cell's extremum lay in the last sweep (flat cell index ``i * ny + j``):
    #: the greedy policies, ``policy[0]`` ours (max), ``policy[1]`` theirs (min).  A warm
    #: start looks there first (see :mod:`soccermdp.domain.solver`); None: unknown.
    policy: np.ndarray | None = None
    #: Policy-evaluation passes between the sweeps.
    passes: int = 0

    def at(self, x: float, y: float, layer: int) -> float:
        """V(z, layer) by bilinear interpolation, clamped to the outermost centres."""
        v = self.own if layer == 0 else self.opp
        return float(kernels.value_at(v, self.grid.arrays, x, y))

    @property
    def layers(self) -> tuple[np.ndarray, np.ndarray]:
        """(own, opp) as the kernels take them: a packed :class:`~soccermdp.domain.kernels.ValueLayers`."""
        return (self.own, self.opp)


def control(x: float, y: float, own_xy: np.ndarray, opp_xy: np.ndarray) -> tuple[float, float]:
    """(p_own, p_opp) at (x, y): the share of the race to that point each team wins."""
    p, q = kernels.split(kernels.nearest(own_xy, x, y), kernels.nearest(opp_xy, x, y))
    return float(p), float(q)


@lru_cache(maxsize=256)
def max_sweeps(gamma: float, tol: float = VALUE_TOLERANCE, rounds: int = solver.ROUNDS) -> int:
    """An upper bound on the sweeps needed: ``rounds`` of policy iteration, then value
    iteration from wherever they left (the change shrinks by gamma per sweep)."""
    return rounds + math.ceil(math.log(tol / 2.0) / math.log(gamma)) + 10


@lru_cache(maxsize=256)
def sweeps(gamma: float, tol: float = VALUE_TOLERANCE, rounds: int = solver.ROUNDS) -> tuple[Any, ...]:
    """How the solver sweeps for these numbers: a packed :class:`~soccermdp.domain.solver.Sweeps`
    (at most :func:`max_sweeps`, ``solver.PASSES`` passes, ``solver.PASS_TOL``), built once."""
    return kernels.pack(
        solver.Sweeps(
            gamma=gamma, tol=tol, max_iter=max_sweeps(gamma, tol, rounds), rounds=rounds,
            passes=solver.PASSES, pass_tol=solver.PASS_TOL,
        )
    )


_value = maker(BallControlValue)  # BallControlValue(...), all fields positional, built faster


def solve(
    grid: Grid,
    own_xy: np.ndarray,
    opp_xy: np.ndarray,
    gamma: float,
    start: BallControlValue | None = None,
    tol: float = VALUE_TOLERANCE,
    rounds: int = solver.ROUNDS,
) -> BallControlValue:
    """Value iteration from V = 0, or from ``start`` (warm start: same fixed point).

    ``rounds``: full sweeps with policy evaluation in between (0: plain value
    iteration, MODEL.md's sweeps one after the other); see :mod:`soccermdp.domain.solver`.
    """
    return _solved(solver.solve, (own_xy, opp_xy), grid, gamma, start, tol, rounds)


def solve_control(
    grid: Grid,
    p: np.ndarray,
    q: np.ndarray,
    gamma: float,
    start: BallControlValue | None = None,
    tol: float = VALUE_TOLERANCE,
    rounds: int = solver.ROUNDS,
) -> BallControlValue:
    """:func:`solve` with a given control grid: ``p``/``q`` (nx, ny) P(own / opponents play
    the ball next from each cell), e.g. a learned model's (:mod:`soccermdp.domain.learning`)."""
    return _solved(solver.solve_control, (p, q), grid, gamma, start, tol, rounds)


def solve_shots(
    grid: Grid,
    p: np.ndarray,
    q: np.ndarray,
    shot0: np.ndarray,
    shot1: np.ndarray,
    gamma: float,
    start: BallControlValue | None = None,
    tol: float = VALUE_TOLERANCE,
    rounds: int = solver.ROUNDS,
) -> BallControlValue:
    """:func:`solve_control` with shots worth what they are expected to score
    (:func:`soccermdp.domain.solver.solve_shots`): ``shot0``/``shot1`` (nx, ny)."""
    return _solved(solver.solve_shots, (p, q, shot0, shot1), grid, gamma, start, tol, rounds)


def _solved(
    kernel: Any, inputs: tuple[np.ndarray, ...], grid: Grid, gamma: float, start: BallControlValue | None,
    tol: float, rounds: int,
) -> BallControlValue:
    """The value the solver ``kernel`` finds from ``start`` (or zeros) for ``inputs``: its
    arguments before the grid, the sweeps and the :class:`~soccermdp.domain.solver.Solution`."""
    work = start_arrays(grid, start)
    done, passes, residual = kernel(*inputs, grid.arrays, sweeps(gamma, tol, rounds), work)
    return value_of(grid, *work, done, residual, passes)


def start_arrays(grid: Grid, start: BallControlValue | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fresh (v0, v1, policy) for the solver to work on (a packed
    :class:`~soccermdp.domain.solver.Solution`): copies of ``start``'s if it is of ``grid``,
    else zeros (the policy's zeros are only hints: the solver checks them)."""
    if start is not None and start.grid is grid:
        policy = start.policy
        return (
            start.own.copy(),
            start.opp.copy(),
            np.zeros((2, *grid.shape), dtype=np.int64) if policy is None else policy.copy(),
        )
    return np.zeros(grid.shape), np.zeros(grid.shape), np.zeros((2, *grid.shape), dtype=np.int64)


def value_of(
    grid: Grid, v0: np.ndarray, v1: np.ndarray, policy: np.ndarray, done: int, residual: float, passes: int
) -> BallControlValue:
    """The solver's result as a value (its arrays made read-only); ``done``: the sweeps it took."""
    v0.setflags(write=False)
    v1.setflags(write=False)
    policy.setflags(write=False)
    return _value(grid, v0, v1, done, residual, policy, passes)
