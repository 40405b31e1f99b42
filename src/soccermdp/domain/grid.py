"""The ball-control grid: cell centres, reach spans and goal reachability.

Everything here depends only on the field and the kick set, so it is built
once per configuration (and cached) and reused by every solve.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from functools import lru_cache
from typing import Any

import numpy as np

from soccermdp.domain.config import MAX_CELLS, REACH_TOLERANCE, DecisionParams, FieldSpec
from soccermdp.domain.kernels import GridArrays, pack
from soccermdp.errors import InputError


@dataclass(frozen=True, eq=False)
class Grid:
    """Cells of the ball-control MDP and, per cell, what one kick can reach.

    ``span_di`` / ``span_w``: the reach disk as vertical spans, one per column
    offset ``di`` with half height ``span_w`` (cells ``(i + di, j + dj)`` with
    ``|dj| <= w(di)``, the cell itself excluded), sorted by ``w``.
    """

    field: FieldSpec
    cell: float
    r_max: float
    nx: int
    ny: int
    dx: float
    dy: float
    xs: np.ndarray
    ys: np.ndarray
    span_di: np.ndarray
    span_w: np.ndarray
    goal_for: np.ndarray
    goal_against: np.ndarray
    #: Columns >= this all reach the opponents' goal (own layer fixed at +gamma).
    imax_hi: int
    #: Columns < this all reach the own goal (opponents' layer fixed at -gamma).
    imin_lo: int
    #: The first cell centre, ``xs[0]`` and ``ys[0]``, as floats (the interpolation origin).
    x0: float = dataclass_field(init=False, repr=False)
    y0: float = dataclass_field(init=False, repr=False)
    #: All of the above as the kernels take it: a packed :class:`~soccermdp.domain.kernels.GridArrays`.
    arrays: tuple[Any, ...] = dataclass_field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "x0", float(self.xs[0]))
        object.__setattr__(self, "y0", float(self.ys[0]))
        f = self.field
        bundle = GridArrays(
            xs=self.xs, ys=self.ys, x0=self.x0, y0=self.y0, dx=self.dx, dy=self.dy,
            goal_for=self.goal_for, goal_against=self.goal_against,
            span_di=self.span_di, span_w=self.span_w, imax_hi=self.imax_hi, imin_lo=self.imin_lo,
            half_length=f.half_length, half_width=f.half_width, half_goal=0.5 * f.goal_width,
        )
        object.__setattr__(self, "arrays", pack(bundle))

    @property
    def shape(self) -> tuple[int, int]:
        return (self.nx, self.ny)


def centres(length: float, n: int) -> np.ndarray:
    """The n cell centres of an axis of ``length`` centred on 0: MODEL.md's -L/2 + (i + 0.5) L/n.

    Computed as (2i + 1 - n) L / (2n), which is the same number without the cancellation
    of -L/2 + ...: the middle centre of an odd count is exactly 0 and the centres are
    exactly symmetric.  (The cancellation left the middle centre ~1e-16 off 0, and a
    robot standing on it then lost a share of the race to it: p_own 1 - 1e-9 instead of
    1 beside an opponent 1e-7 m away, 1.5e-9 in V; tests/domain/test_mdp_exact.py.)
    """
    k = 2.0 * np.arange(n) + (1 - n)  # odd integers, exact
    out: np.ndarray = k * length / (2 * n)
    return out


def _goal_distance(xs: np.ndarray, ys: np.ndarray, gx: float, half_goal: float) -> np.ndarray:
    """Distance from every cell centre to the goal mouth segment x = gx, |y| <= G/2."""
    cy = np.clip(ys, -half_goal, half_goal)
    out: np.ndarray = np.hypot(xs[:, None] - gx, ys[None, :] - cy[None, :])
    return out


def _spans(nx: int, ny: int, dx: float, dy: float, r: float) -> tuple[np.ndarray, np.ndarray]:
    """The reach disk as vertical spans: one per column offset di, half height w(di)."""
    di_list: list[int] = []
    w_list: list[int] = []
    reach = r + REACH_TOLERANCE
    for di in range(-(nx - 1), nx):
        ax = abs(di) * dx
        if ax > reach:
            continue
        w = math.floor(math.sqrt(max(reach * reach - ax * ax, 0.0)) / dy)
        # correct the floor against rounding, by the exact test on centres
        while w + 1 <= ny - 1 and math.hypot(ax, (w + 1) * dy) <= reach:
            w += 1
        while w > 0 and math.hypot(ax, w * dy) > reach:
            w -= 1
        w = min(w, ny - 1)
        if di == 0 and w == 0:
            continue  # the cell itself is not a move
        di_list.append(di)
        w_list.append(w)
    order = sorted(range(len(di_list)), key=lambda k: (w_list[k], di_list[k]))
    return (
        np.array([di_list[k] for k in order], dtype=np.int64),
        np.array([w_list[k] for k in order], dtype=np.int64),
    )


@lru_cache(maxsize=64)
def _build(field: FieldSpec, cell: float, r_max: float) -> Grid:
    fx, fy = field.length / cell, field.width / cell
    if not (fx * fy <= MAX_CELLS):  # also catches an infinite count (a denormal cell)
        raise InputError(
            "cell",
            f"{cell:g} m on the {field.length:g} x {field.width:g} m field gives {fx * fy:.3g} cells, "
            f"more than the limit of {MAX_CELLS}",
        )
    nx = round(fx)
    ny = round(fy)
    if nx < 2 or ny < 2:
        raise InputError("cell", f"{cell:g} m gives a {nx} x {ny} grid; at least 2 x 2 cells are needed")
    if nx * ny > MAX_CELLS:
        raise InputError(
            "cell", f"{cell:g} m gives {nx} x {ny} = {nx * ny} cells, more than the limit of {MAX_CELLS}"
        )
    dx = field.length / nx
    dy = field.width / ny
    if r_max + REACH_TOLERANCE < min(dx, dy):
        raise InputError(
            "kicks",
            f"the longest kick ({r_max} m) does not reach the next cell ({min(dx, dy):.4g} m away)",
        )
    xs = centres(field.length, nx)
    ys = centres(field.width, ny)
    hg = 0.5 * field.goal_width
    reach = r_max + REACH_TOLERANCE
    goal_for = _goal_distance(xs, ys, field.half_length, hg) <= reach
    goal_against = _goal_distance(xs, ys, -field.half_length, hg) <= reach
    # a kick longer than the field's diagonal reaches everything: cap it so squares stay finite
    span_di, span_w = _spans(nx, ny, dx, dy, min(r_max, 2.0 * math.hypot(field.length, field.width)))
    free_for = np.nonzero(~goal_for.all(axis=1))[0]
    free_against = np.nonzero(~goal_against.all(axis=1))[0]
    imax_hi = int(free_for.max()) + 1 if free_for.size else 0
    imin_lo = int(free_against.min()) if free_against.size else nx
    for a in (xs, ys, span_di, span_w, goal_for, goal_against):
        a.setflags(write=False)
    return Grid(
        field, cell, r_max, nx, ny, dx, dy, xs, ys, span_di, span_w,
        goal_for, goal_against, imax_hi, imin_lo,
    )


def grid_for(field: FieldSpec, params: DecisionParams) -> Grid:
    """The (cached) grid of ``field`` for the cell size and kick range of ``params``."""
    return _build(field, params.cell, params.r_max)
