"""The compiled solver of the ball-control MDP (numba, cached on disk).

MODEL.md: value iteration, from V = 0 or a warm start, until a sweep's largest
change is below the tolerance.  Two things make it fast; neither changes what
the answer means.

**One sweep** (a full Bellman backup, :func:`_backup`) takes the max and the
min of ``E = p V0 + q V1`` over every reach disk.  The disk is cut into one
vertical span per column offset ``di`` (half height ``w(di)``).  Running
extrema over each column are grown one row at a time (``w -> w + 1`` costs two
comparisons per cell), and once they reach a span's height that span is folded
in for all target columns at once, one long contiguous loop over the flattened
grid: ``O(nx * ny * (w_max + n_di))`` per sweep instead of the
``O(nx * ny * disk area)`` of a footprint filter.  The max is skipped in columns
where every cell reaches the opponents' goal (value fixed at +gamma), the min
where every cell reaches the own goal.  Max and min are exact: the sweep's values
are bit for bit those of a brute-force backup.

**Fewer sweeps** (modified policy iteration, Puterman & Shin 1978): after a
sweep that has not converged, the greedy policies of that sweep are evaluated
by cheap passes (``V0(a) <- gamma E(pi0(a))``, a gather per cell, about a tenth
of a sweep) before the next sweep.  Each round is value iteration warm-started
from a better point, which MODEL.md allows (the fixed point is unique); the
first step is always a full sweep and the stopping rule is unchanged: the
answer is the result of a full sweep whose largest change is below the
tolerance, so it lies within ``gamma / (1 - gamma)`` of that change of the
fixed point, as plain value iteration's does, and a start that is already
converged is recognised in one sweep.  The greedy policies (where each cell's
extremum lies) are read off after the sweep (:func:`_repair`), looking first
where the previous policies point.  Policy evaluation of a max-min game is not guaranteed to
converge on its own, so after ``rounds`` sweeps the solver falls back to plain
value iteration, which does.  Warm-started in play, a solve takes 3-4 sweeps
and ~15 passes where plain value iteration takes ~20 sweeps
(``benchmarks/bench_decide.py``).
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np
from numba import njit, types
from numba.extending import overload

from soccermdp.domain.kernels import GridArrays, KickSet, control_grid, nearest, split, value_at
from soccermdp.domain.kick_kernels import extreme_kicks, kick_values

# numba's own typing of these kernels is the contract; mypy sees plain functions.

#: Full sweeps with policy evaluation in between; after that, plain value iteration.
ROUNDS = 12
#: At most this many evaluation passes between two sweeps ...
PASSES = 8
#: ... and fewer once a pass changes the values by less than this fraction of the tolerance.
PASS_TOL = 0.1


class Solution(NamedTuple):
    """What a solve works on in place: the two value layers (``v0[i, j] = V(i, j, 0)``,
    ``v1`` the opponents' layer; the start on entry) and ``policy`` (2, nx, ny), where to
    look first for each cell's extremum (a warm start's greedy policies; any int64 values
    will do: they are checked), the greedy policies of the last round on return.  Passed
    packed (:func:`soccermdp.domain.mdp.start_arrays` builds it)."""

    v0: np.ndarray
    v1: np.ndarray
    policy: np.ndarray


class Sweeps(NamedTuple):
    """How a solve sweeps: discount ``gamma``, stopping tolerance ``tol``, at most ``max_iter``
    sweeps, ``rounds`` of them with up to ``passes`` policy-evaluation passes after each (fewer
    once a pass changes the values by less than ``pass_tol`` x ``tol``).  Passed packed
    (:func:`soccermdp.domain.kernels.pack`; :func:`soccermdp.domain.mdp.sweeps` builds it)."""

    gamma: float
    tol: float
    max_iter: int
    rounds: int
    passes: int
    pass_tol: float


@njit(cache=True, fastmath={"nnan"})
def _backup(
    e: np.ndarray,
    span_di: np.ndarray,
    span_w: np.ndarray,
    imax_hi: int,
    imin_lo: int,
    hi: np.ndarray,
    lo: np.ndarray,
    hh: np.ndarray,
    hl: np.ndarray,
    fh: np.ndarray,
    fl: np.ndarray,
) -> None:
    """hi/lo <- max/min of ``e`` over every cell's reach disk (centre excluded).

    All arrays are ``(nx, ny)``.  The spans come sorted by half height ``w``;
    ``hh``/``hl`` hold, for every cell, the extremum of its own column within
    ``1 <= |dj| <= w`` (grown one ``w`` at a time), ``fh``/``fl`` the same with
    the cell itself.  A span ``di`` then folds whole columns at once: target
    columns ``i`` take the extremum with source columns ``i + di``, one long
    contiguous loop over the flattened block.  The max is only wanted in
    columns ``i < imax_hi`` and the min in columns ``i >= imin_lo`` (elsewhere
    a goal is in reach and the value is fixed).  Loops run over slices indexed
    from 0, so that numba drops its wrap-around checks and LLVM vectorises them;
    the values are never NaN, hence ``fastmath={"nnan"}``: exact max/min
    instructions, nothing reassociated.
    """
    nx, ny = e.shape
    n = nx * ny
    ef = e.reshape(n)
    hif = hi.reshape(n)
    lof = lo.reshape(n)
    hhf = hh.reshape(n)
    hlf = hl.reshape(n)
    fhf = fh.reshape(n)
    flf = fl.reshape(n)
    hif[: imax_hi * ny] = -math.inf
    lof[imin_lo * ny :] = math.inf
    hhf[:] = -math.inf
    hlf[:] = math.inf
    w = 0
    full_at = -1  # the width at which fh/fl are valid
    for k in range(span_di.shape[0]):
        d = span_di[k]
        a = max(0, -d)
        b = min(nx, nx - d)
        ha, hb = a, min(b, imax_hi)
        la, lb = max(a, imin_lo), b
        if ha >= hb and la >= lb:
            continue
        while w < span_w[k]:
            w += 1
            m = ny - w
            for i in range(nx):
                col = e[i]
                up_h = hh[i, w:]
                up_l = hl[i, w:]
                dn_h = hh[i, :m]
                dn_l = hl[i, :m]
                below = col[:m]
                above = col[w:]
                for j in range(m):
                    up_h[j] = np.maximum(up_h[j], below[j])
                    up_l[j] = np.minimum(up_l[j], below[j])
                for j in range(m):
                    dn_h[j] = np.maximum(dn_h[j], above[j])
                    dn_l[j] = np.minimum(dn_l[j], above[j])
        if d == 0:
            sh = hhf
            sl = hlf
        else:
            if full_at != w:
                for t in range(n):
                    fhf[t] = np.maximum(hhf[t], ef[t])
                    flf[t] = np.minimum(hlf[t], ef[t])
                full_at = w
            sh = fhf
            sl = flf
        if ha < hb:
            out = hif[ha * ny : hb * ny]
            inp = sh[(ha + d) * ny : (hb + d) * ny]
            for t in range(out.shape[0]):
                out[t] = np.maximum(out[t], inp[t])
        if la < lb:
            out = lof[la * ny : lb * ny]
            inp = sl[(la + d) * ny : (lb + d) * ny]
            for t in range(out.shape[0]):
                out[t] = np.minimum(out[t], inp[t])


@njit(cache=True, inline="always")
def _in_disk(a: int, b: int, ny: int, half: np.ndarray, r: int) -> bool:
    """Whether flat cell ``b`` lies in the reach disk of flat cell ``a`` (not the centre)."""
    di = b // ny - a // ny
    dj = abs(b % ny - a % ny)
    if di < -r or di > r:
        return False
    w = half[di + r]
    return dj <= w and (di != 0 or dj != 0)


@njit(cache=True)
def _half_widths(span_di: np.ndarray, span_w: np.ndarray) -> np.ndarray:
    """The span half height ``w(di)`` of the reach disk by column offset, indexed ``di + r`` (-1: no span)."""
    r = 0
    for k in range(span_di.shape[0]):
        r = max(r, abs(span_di[k]))
    half = np.full(2 * r + 1, -1, dtype=np.int64)
    for k in range(span_di.shape[0]):
        half[span_di[k] + r] = span_w[k]
    return half


@njit(cache=True)
def _repair(
    e: np.ndarray,
    best: np.ndarray,
    pol: np.ndarray,
    fixed: np.ndarray,
    span_di: np.ndarray,
    span_w: np.ndarray,
    half: np.ndarray,
) -> None:
    """Make ``pol`` greedy: every free cell ``a`` gets a ``b`` of its reach disk with ``E(b) = best(a)``.

    ``best`` is the extremum :func:`_backup` found (the max for our layer, the min for
    theirs), so some cell of the disk holds exactly that value.  Tried first: the cell
    ``a`` pointed at before, then the cell found for the previous ``a`` (neighbouring
    disks overlap and mostly share their extremum); only if neither holds it, the disk
    is searched.  ``half[di + r]``: the span half height at column offset ``di``, -1 off
    the disk (``r`` the largest offset).
    """
    nx, ny = e.shape
    n = nx * ny
    r = (half.shape[0] - 1) // 2
    ef = e.reshape(n)
    polf = pol.reshape(n)
    last = -1
    for i in range(nx):
        for j in range(ny):
            if fixed[i, j]:
                continue
            a = i * ny + j
            target = best[i, j]
            b = polf[a]
            if 0 <= b < n and ef[b] == target and _in_disk(a, b, ny, half, r):
                last = b
                continue
            if last >= 0 and ef[last] == target and _in_disk(a, last, ny, half, r):
                polf[a] = last
                continue
            found = -1
            for k in range(span_di.shape[0]):
                c = i + span_di[k]
                if c < 0 or c >= nx:
                    continue
                w = span_w[k]
                for row in range(max(0, j - w), min(ny, j + w + 1)):
                    if c == i and row == j:
                        continue
                    if ef[c * ny + row] == target:
                        found = c * ny + row
                        break
                if found >= 0:
                    break
            polf[a] = found
            last = found


@njit(cache=True)
def _evaluate(
    p: np.ndarray,
    q: np.ndarray,
    fixed0: np.ndarray,
    fixed1: np.ndarray,
    pol0: np.ndarray,
    pol1: np.ndarray,
    v0: np.ndarray,
    v1: np.ndarray,
    gamma: float,
) -> float:
    """One Gauss-Seidel evaluation pass of the policies (pol0, pol1) in place (flat arrays).

    ``V0(a) <- gamma E(pol0(a))`` and ``V1(a) <- gamma E(pol1(a))``, every cell in turn,
    each from the values as they are by then (in place: information travels further
    per pass than in a Jacobi pass, and this is only an evaluation: the sweeps decide).
    Cells with ``fixed`` set keep their values.  Returns the largest change.
    """
    change = 0.0
    for t in range(p.shape[0]):
        if not fixed0[t]:
            b = pol0[t]
            n0 = gamma * (p[b] * v0[b] + q[b] * v1[b])
            d = abs(n0 - v0[t])
            if d > change:
                change = d
            v0[t] = n0
        if not fixed1[t]:
            b = pol1[t]
            n1 = gamma * (p[b] * v0[b] + q[b] * v1[b])
            d = abs(n1 - v1[t])
            if d > change:
                change = d
            v1[t] = n1
    return change


@njit(cache=True)
def solve(
    own: np.ndarray, opp: np.ndarray, grid: tuple[Any, ...], sweeps: tuple[Any, ...],
    solution: tuple[Any, ...],
) -> tuple[int, int, float]:
    """Solve in place on ``solution`` (a :class:`Solution`); returns (sweeps, passes, last change).

    ``own``/``opp``: (n, 2) robot positions, whose races to every cell centre of ``grid`` (a
    :class:`~soccermdp.domain.kernels.GridArrays`) give p_own and p_opp; ``sweeps``: a
    :class:`Sweeps` (``rounds = 0``: plain value iteration; see the module docstring).
    """
    g = GridArrays(*grid)
    p, q = control_grid(g.xs, g.ys, own, opp)
    return solve_control(p, q, g, sweeps, solution)


@njit(cache=True)
def solve_control(
    p: np.ndarray, q: np.ndarray, grid: tuple[Any, ...], sweeps: tuple[Any, ...], solution: tuple[Any, ...]
) -> tuple[int, int, float]:
    """:func:`solve` on a given control grid: ``p``/``q`` (nx, ny) the probabilities that
    the own team / the opponents play the ball next from each cell (MODEL.md's race by
    distance in :func:`solve`; a learned model's in :mod:`soccermdp.domain.learning`)."""
    return _iterate(p, q, grid, sweeps, solution, None)


def _rules(g: GridArrays, shots: Any, nx: int, ny: int) -> tuple[np.ndarray, np.ndarray, int, int]:
    """(fixed0, fixed1, imax_hi, imin_lo) of a solve: which cells keep their value in the
    evaluation passes, and the columns whose max / min :func:`_backup` computes.  Compiled
    by its overload, one version per kind of ``shots``."""
    raise NotImplementedError  # pragma: no cover - only its compiled overload runs


@overload(_rules)
def _rules_compiled(g: Any, shots: Any, nx: Any, ny: Any) -> Any:
    if isinstance(shots, types.NoneType):  # MODEL.md: a cell that reaches a goal is fixed at +-gamma

        def goals(g: Any, shots: Any, nx: Any, ny: Any) -> Any:
            return g.goal_for, g.goal_against, g.imax_hi, g.imin_lo

        return goals

    def shot(g: Any, shots: Any, nx: Any, ny: Any) -> Any:  # nothing fixed in advance (see _cell)
        return np.zeros((nx, ny), np.bool_), np.zeros((nx, ny), np.bool_), nx, 0

    return shot


def _cell(
    gamma: float, hi: np.ndarray, lo: np.ndarray, fixed0: np.ndarray, fixed1: np.ndarray, shots: Any,
    i: int, j: int,
) -> tuple[float, float]:
    """Cell (i, j)'s new (V0, V1) from the disk extrema ``hi``/``lo`` of this sweep.  Compiled
    by its overload (inlined), one version per kind of ``shots``."""
    raise NotImplementedError  # pragma: no cover - only its compiled overload runs


@overload(_cell, inline="always")
def _cell_compiled(
    gamma: Any, hi: Any, lo: Any, fixed0: Any, fixed1: Any, shots: Any, i: Any, j: Any
) -> Any:
    if isinstance(shots, types.NoneType):  # a cell that reaches a goal is worth +-gamma

        def goals(
            gamma: Any, hi: Any, lo: Any, fixed0: Any, fixed1: Any, shots: Any, i: Any, j: Any
        ) -> Any:
            n0 = gamma if fixed0[i, j] else gamma * hi[i, j]
            n1 = -gamma if fixed1[i, j] else gamma * lo[i, j]
            return n0, n1

        return goals

    def shot(gamma: Any, hi: Any, lo: Any, fixed0: Any, fixed1: Any, shots: Any, i: Any, j: Any) -> Any:
        shot0, shot1 = shots  # the better of the shot and the best kick; a cell is fixed while its shot is
        m0 = gamma * hi[i, j]
        m1 = gamma * lo[i, j]
        g0 = gamma * shot0[i, j]
        g1 = gamma * shot1[i, j]
        fixed0[i, j] = g0 >= m0
        fixed1[i, j] = g1 <= m1
        n0 = g0 if fixed0[i, j] else m0
        n1 = g1 if fixed1[i, j] else m1
        return n0, n1

    return shot


@njit(cache=True)
def _iterate(
    p: np.ndarray,
    q: np.ndarray,
    grid: tuple[Any, ...],
    sweeps: tuple[Any, ...],
    solution: tuple[Any, ...],
    shots: tuple[np.ndarray, np.ndarray] | None,
) -> tuple[int, int, float]:
    """The sweeps and evaluation passes of :func:`solve_control` (``shots`` None) and of
    :func:`solve_shots` (``shots`` = (shot0, shot1)); :func:`_rules` and :func:`_cell` are
    where the two differ."""
    g, sw, sol = GridArrays(*grid), Sweeps(*sweeps), Solution(*solution)
    span_di, span_w = g.span_di, g.span_w
    gamma, tol, rounds, passes, pass_tol = sw.gamma, sw.tol, sw.rounds, sw.passes, sw.pass_tol
    v0, v1, pol0, pol1 = sol.v0, sol.v1, sol.policy[0], sol.policy[1]
    nx, ny = p.shape
    e = np.empty((nx, ny))
    hi = np.empty((nx, ny))
    lo = np.empty((nx, ny))
    hh = np.empty((nx, ny))
    hl = np.empty((nx, ny))
    fh = np.empty((nx, ny))
    fl = np.empty((nx, ny))
    fixed0, fixed1, imax_hi, imin_lo = _rules(g, shots, nx, ny)
    half = _half_widths(span_di, span_w)
    n = nx * ny
    pf, qf, f0f, f1f = p.reshape(n), q.reshape(n), fixed0.reshape(n), fixed1.reshape(n)
    p0f, p1f, v0f, v1f = pol0.reshape(n), pol1.reshape(n), v0.reshape(n), v1.reshape(n)
    change = math.inf
    done = 0
    evaluations = 0
    while done < sw.max_iter:
        done += 1
        for i in range(nx):
            for j in range(ny):
                e[i, j] = p[i, j] * v0[i, j] + q[i, j] * v1[i, j]
        _backup(e, span_di, span_w, imax_hi, imin_lo, hi, lo, hh, hl, fh, fl)
        change = 0.0
        for i in range(nx):
            for j in range(ny):
                n0, n1 = _cell(gamma, hi, lo, fixed0, fixed1, shots, i, j)
                d0 = abs(n0 - v0[i, j])
                d1 = abs(n1 - v1[i, j])
                if d0 > change:
                    change = d0
                if d1 > change:
                    change = d1
                v0[i, j] = n0
                v1[i, j] = n1
        if change < tol:
            break
        if done < rounds:  # the greedy policies of this sweep's E, evaluated before the next
            _repair(e, hi, pol0, fixed0, span_di, span_w, half)
            _repair(e, lo, pol1, fixed1, span_di, span_w, half)
            for _ in range(passes):
                evaluations += 1
                if _evaluate(pf, qf, f0f, f1f, p0f, p1f, v0f, v1f, gamma) < pass_tol * tol:
                    break
    return done, evaluations, change


@njit(cache=True)
def solve_and_kick(
    own: np.ndarray,
    opp: np.ndarray,
    grid: tuple[Any, ...],
    sweeps: tuple[Any, ...],
    solution: tuple[Any, ...],
    bx: float,
    by: float,
    kicks: tuple[Any, ...],
) -> tuple[
    int, int, float, np.ndarray, np.ndarray, np.ndarray, np.ndarray, int, int, float, float, float, float
]:
    """:func:`solve`, then the kick table of ``kicks`` (a :class:`~soccermdp.domain.kernels.KickSet`)
    from (bx, by) on its value, then both teams' distances to the ball: what every decision
    needs first, in one call.

    Returns (sweeps, passes, change) of the solve, then the kick table of
    :func:`~soccermdp.domain.kick_kernels.kick_values` with its best and worst kick
    (:func:`~soccermdp.domain.kick_kernels.extreme_kicks`), then the nearest own and opponent
    distances to the ball, then p_own at the ball (:func:`~soccermdp.domain.kernels.split` of
    those distances) and the opponents' value there (:func:`~soccermdp.domain.kernels.value_at`
    of ``v1``: what the lining-up price needs).  The numbers are those of the separate calls
    (the same compiled code, in the same order).
    """
    done, evaluations, change = solve(own, opp, grid, sweeps, solution)
    sol = Solution(*solution)
    tgt, q_us, q_them, kind = kick_values(bx, by, kicks, grid, (sol.v0, sol.v1), own, opp)
    dists = KickSet(*kicks).distances
    best, worst = extreme_kicks(q_us, q_them, dists)
    d_own = nearest(own, bx, by)
    d_opp = nearest(opp, bx, by)
    p_now, _ = split(d_own, d_opp)
    theirs = value_at(sol.v1, grid, bx, by)
    return done, evaluations, change, tgt, q_us, q_them, kind, best, worst, d_own, d_opp, p_now, theirs


@njit(cache=True)
def solve_shots(
    p: np.ndarray,
    q: np.ndarray,
    shot0: np.ndarray,
    shot1: np.ndarray,
    grid: tuple[Any, ...],
    sweeps: tuple[Any, ...],
    solution: tuple[Any, ...],
) -> tuple[int, int, float]:
    """:func:`solve_control` where a shot at goal is worth what it is expected to score:
    ``V(a, 0) = max(gamma shot0(a), max over reachable b of gamma E(b))`` and
    ``V(a, 1) = min(gamma shot1(a), min ... gamma E(b))``; ``shot0`` is -inf where our goal
    is out of reach (+inf for ``shot1``).  ``shot0 = 1`` wherever the goal is in reach is
    MODEL.md's equations (the extremum over the disk never exceeds 1).  Same sweeps, policy
    evaluation and stopping rule as :func:`solve_control`; a cell whose greedy choice is the
    shot keeps its value in the evaluation passes.
    """
    return _iterate(p, q, grid, sweeps, solution, (shot0, shot1))
