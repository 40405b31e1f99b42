"""Compiled numeric kernels of the decision core (numba, cached on disk).

Arrays, scalars and the bundles below cross this boundary; the typed objects
live in the modules that call these.  Arrays of the ball-control value have shape
``(nx, ny)``: index ``[i, j]`` is the cell whose centre is ``(xs[i], ys[j])``.

**Bundles.**  What belongs to one concept travels as one argument, read by
name: :class:`GridArrays` (the cells of the grid and its field, built once
per :class:`~soccermdp.domain.grid.Grid`), :class:`ValueLayers` (the two
layers of one solved value), :class:`KickSet` (the kick directions and
distances, once per parameter set) and :class:`KickTable` (every kick's
target, Q and outcome); the solver's are :class:`~soccermdp.domain.solver.Sweeps`
and :class:`~soccermdp.domain.solver.Solution`.  They are ``typing.NamedTuple`` classes, but a caller
hands a kernel the plain tuple of their fields (:func:`pack`, in the class's
field order) and the kernel names it again on entry (``GridArrays(*grid)``,
free once compiled): numba types a named tuple on every call by its class and
field names, ~2 us plus ~0.3 us a field per argument (measured with numba
0.68: a 15-field grid cost ~7 us a call, a structref ~2 us, a plain tuple of
the same fields as much as the loose arguments, ~0.05 us a field), and a
decision is tens of microseconds.  Fields are only ever written in one place,
by keyword, where a bundle is built.

Here: what every decision shares, the race to a point (``nearest``, ``split``,
``control_grid``) and bilinear interpolation on the grid.  Each decision owns its
own kernels: the kick table (every kick's target, Q and outcome, the best ones,
blocked and lined-up kicks) is :mod:`soccermdp.domain.kick_kernels`, the
positioning candidates with their Q :mod:`soccermdp.domain.position_kernels`, the
solver of the MDP :mod:`soccermdp.domain.solver`.  (The kicking kernels cannot
live in :mod:`~soccermdp.domain.kicking` itself: the solver compiles them into its
fused solve-and-kick, and kicking imports the solved value from
:mod:`~soccermdp.domain.mdp`, which imports the solver.)
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np
from numba import njit

# numba's own typing of these kernels is the contract; mypy sees plain functions.

_SNAP = 1e-9  # a point this close (in cells) to a centre uses that centre exactly
_TINY = 1e-280  # below this a squared distance has lost precision to underflow


class GridArrays(NamedTuple):
    """The ball-control grid as the kernels read it (:class:`~soccermdp.domain.grid.Grid`'s
    arrays and numbers, and the half sizes of its field)."""

    #: Cell centres along x and y; ``x0``/``y0`` the first of them, ``dx``/``dy`` the cell size.
    xs: np.ndarray
    ys: np.ndarray
    x0: float
    y0: float
    dx: float
    dy: float
    #: (nx, ny) bool: the cell reaches the opponents' goal / the own goal with one kick.
    goal_for: np.ndarray
    goal_against: np.ndarray
    #: The reach disk as vertical spans (``Grid.span_di`` / ``Grid.span_w``).
    span_di: np.ndarray
    span_w: np.ndarray
    #: Columns >= ``imax_hi`` all reach the opponents' goal, columns < ``imin_lo`` the own.
    imax_hi: int
    imin_lo: int
    #: The field: half length, half width, half goal width (m).
    half_length: float
    half_width: float
    half_goal: float


class ValueLayers(NamedTuple):
    """One solved value: ``own[i, j] = V(i, j, 0)``, ``opp[i, j] = V(i, j, 1)``."""

    own: np.ndarray
    opp: np.ndarray


class KickSet(NamedTuple):
    """The kick set: ``angles`` (rad) x ``distances`` (m); kick ``k = kick_index(a, s, ns)``."""

    angles: np.ndarray
    distances: np.ndarray


class KickTable(NamedTuple):
    """Every kick of a kick set from one ball position (:func:`kick_values`)."""

    targets: np.ndarray
    q_us: np.ndarray
    q_them: np.ndarray
    outcomes: np.ndarray


def pack(bundle: NamedTuple) -> tuple[Any, ...]:
    """The plain tuple of ``bundle``'s fields, as a kernel takes it (module docstring)."""
    return tuple(bundle)


@njit(cache=True, inline="always")
def kick_index(a: int, s: int, ns: int) -> int:
    """Kick k of the kick set: angle ``a``, distance ``s`` of ``ns`` (angle-major; the one place
    the order is written, read back by ``KickEvaluation.kick`` with ``divmod(k, ns)``)."""
    return a * ns + s


@njit(cache=True, inline="always")
def _axis(f: float, n: int) -> tuple[int, float]:
    """Lower neighbour index and weight of fractional cell coordinate ``f``."""
    r = round(f)
    if abs(f - r) < _SNAP:
        f = r
    if f <= 0.0:
        return 0, 0.0
    if f >= n - 1:
        return n - 2, 1.0
    i0 = int(f)
    return i0, f - i0


@njit(cache=True, inline="always")
def interp(v: np.ndarray, x0: float, y0: float, dx: float, dy: float, x: float, y: float) -> float:
    """Bilinear value of layer ``v`` at (x, y), clamped to the outermost centres."""
    nx, ny = v.shape
    i0, tx = _axis((x - x0) / dx, nx)
    j0, ty = _axis((y - y0) / dy, ny)
    a = v[i0, j0] + ty * (v[i0, j0 + 1] - v[i0, j0])
    b = v[i0 + 1, j0] + ty * (v[i0 + 1, j0 + 1] - v[i0 + 1, j0])
    if tx == 0.0:
        return float(a)
    if tx == 1.0:
        return float(b)
    return float(a + tx * (b - a))


@njit(cache=True, inline="always")
def value_at(layer: np.ndarray, grid: tuple[Any, ...], x: float, y: float) -> float:
    """:func:`interp` of ``layer`` on the cells of ``grid`` (a :class:`GridArrays`)."""
    g = GridArrays(*grid)
    return interp(layer, g.x0, g.y0, g.dx, g.dy, x, y)


@njit(cache=True, inline="always")
def nearest(xy: np.ndarray, x: float, y: float) -> float:
    """Distance from (x, y) to the nearest row of ``xy`` (inf when empty)."""
    best = math.inf
    for k in range(xy.shape[0]):
        dx = x - xy[k, 0]
        dy = y - xy[k, 1]
        d = dx * dx + dy * dy
        if d < best:
            best = d
    if best < _TINY:  # squares of sub-1e-150 m distances underflow: measure again, exactly
        best = math.inf
        for k in range(xy.shape[0]):
            d = math.hypot(x - xy[k, 0], y - xy[k, 1])
            if d < best:
                best = d
        return best
    return math.sqrt(best)


@njit(cache=True, inline="always")
def split(d: float, e: float) -> tuple[float, float]:
    """(p_own, p_opp) from the nearest own distance d and opponent distance e."""
    if math.isinf(d) and math.isinf(e):
        return 0.5, 0.5
    if math.isinf(d):
        return 0.0, 1.0
    if math.isinf(e):
        return 1.0, 0.0
    s = d + e
    if s == 0.0:
        return 0.5, 0.5
    return e / s, d / s


@njit(cache=True)
def control_grid(
    xs: np.ndarray, ys: np.ndarray, own: np.ndarray, opp: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """p_own and p_opp at every cell centre."""
    nx, ny = xs.shape[0], ys.shape[0]
    p = np.empty((nx, ny))
    q = np.empty((nx, ny))
    for i in range(nx):
        for j in range(ny):
            pi, qi = split(nearest(own, xs[i], ys[j]), nearest(opp, xs[i], ys[j]))
            p[i, j] = pi
            q[i, j] = qi
    return p, q


