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

Here: the race to a point (``nearest``, ``split``, ``control_grid``), bilinear
interpolation, the kick table (every kick's target, Q and outcome, the best
ones, blocked and lined-up kicks) and the positioning candidates with their Q.
The solver of the MDP itself is :mod:`soccermdp.domain.solver`.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np
from numba import njit

from soccermdp.domain.outcome import Outcome

# numba's own typing of these kernels is the contract; mypy sees plain functions.

_SNAP = 1e-9  # a point this close (in cells) to a centre uses that centre exactly
_TINY = 1e-280  # below this a squared distance has lost precision to underflow
#: A kick within this (rad) of the kicker's line to the ball is straight on (no lining up):
#: the kick angles and that line are rounded (~1e-16 rad), and with an opponent on the ball
#: (t_opp = 0) the rounding alone decided between Q and V(ball, 1) (docs/model.md).
STRAIGHT_ON = 1e-9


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


@njit(cache=True)
def kick_values(
    bx: float,
    by: float,
    kicks: tuple[Any, ...],
    grid: tuple[Any, ...],
    value: tuple[Any, ...],
    own: np.ndarray,
    opp: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The :class:`KickTable` of every kick of ``kicks`` (a :class:`KickSet`) from (bx, by):
    targets, Q of our kick, Q of the opponents' kick, and the outcome code, on ``grid``
    (:class:`GridArrays`) with ``value`` (:class:`ValueLayers`).

    Kick ``k = kick_index(a, s, ns)`` has angle ``angles[a]`` and distance
    ``distances[s]``; the outcome is an :class:`~soccermdp.domain.outcome.Outcome` code.
    """
    ks, g, val = KickSet(*kicks), GridArrays(*grid), ValueLayers(*value)
    thetas, dists, v0, v1 = ks.angles, ks.distances, val.own, val.opp
    half_length, half_width, half_goal = g.half_length, g.half_width, g.half_goal
    na, ns = thetas.shape[0], dists.shape[0]
    n = na * ns
    tgt = np.empty((n, 2))
    q_us = np.empty(n)
    q_them = np.empty(n)
    kind = np.empty(n, np.int64)
    for a in range(na):
        c = math.cos(thetas[a])
        s = math.sin(thetas[a])
        for si in range(ns):
            k = kick_index(a, si, ns)
            tx = bx + dists[si] * c
            ty = by + dists[si] * s
            tgt[k, 0] = tx
            tgt[k, 1] = ty
            ddx = tx - bx
            ddy = ty - by
            if tx >= half_length:
                t = (half_length - bx) / ddx if ddx != 0.0 else 0.0
                if abs(by + t * ddy) <= half_goal:
                    q_us[k] = 1.0
                    q_them[k] = 1.0
                    kind[k] = Outcome.GOAL_FOR
                    continue
            if tx <= -half_length:
                t = (-half_length - bx) / ddx if ddx != 0.0 else 0.0
                if abs(by + t * ddy) <= half_goal:
                    q_us[k] = -1.0
                    q_them[k] = -1.0
                    kind[k] = Outcome.GOAL_AGAINST
                    continue
            if abs(tx) > half_length or abs(ty) > half_width:
                t = 1.0
                if tx > half_length:
                    t = min(t, (half_length - bx) / ddx)
                elif tx < -half_length:
                    t = min(t, (-half_length - bx) / ddx)
                if ty > half_width:
                    t = min(t, (half_width - by) / ddy)
                elif ty < -half_width:
                    t = min(t, (-half_width - by) / ddy)
                qx = min(max(bx + t * ddx, -half_length), half_length)
                qy = min(max(by + t * ddy, -half_width), half_width)
                q_us[k] = value_at(v1, g, qx, qy)
                q_them[k] = value_at(v0, g, qx, qy)
                kind[k] = Outcome.OUT
                continue
            po, pq = split(nearest(own, tx, ty), nearest(opp, tx, ty))
            ev = po * value_at(v0, g, tx, ty) + pq * value_at(v1, g, tx, ty)
            q_us[k] = ev
            q_them[k] = ev
            kind[k] = Outcome.FIELD
    return tgt, q_us, q_them, kind


@njit(cache=True)
def block_kicks(
    bx: float,
    by: float,
    targets: np.ndarray,
    q: np.ndarray,
    blockers: np.ndarray,
    radius: float,
    grid: tuple[Any, ...],
    v: np.ndarray,
    reach: float = 0.0,
    speed: float = 0.0,
    deceleration: float = 0.5,
) -> int:
    """Kicks whose path passes a blocker stop there: Q becomes ``v`` at the blocking point.

    The path of kick k is the segment from the ball (bx, by, on the field) towards
    ``targets[k]``, up to the target or to where it leaves the field (goal line, touch
    line) if sooner.  A robot of ``blockers`` blocks it when its centre projects onto the
    path ahead of the ball (0 < t <= t_end) strictly within ``radius`` of it (distance <
    radius, so radius 0 blocks nothing); the first such robot along the path wins, and the
    ball stops at its projection.  The distance is compared unsquared (``hypot``): the
    square of a radius below ~1e-154 m underflows to 0, which blocked nothing.
    ``v`` is the value layer of the team that then plays the ball (the blocker's), on the
    cells of ``grid`` (:class:`GridArrays`, whose field it is).  ``q``
    is changed in place; returns how many kicks were blocked.  ``reach`` > 0 limits the
    blocking part of the path to its first ``reach`` m (t <= reach / |path|).
    ``speed`` > 0 lets a robot close in while the ball rolls: at the point s m down the path
    the radius grows by ``speed`` x tau(s), the time the ball (struck to roll the kick's ideal
    distance |path| and slowed by ``deceleration``) takes to get there,
    tau(s) = (v0 - sqrt(v0^2 - 2 a s)) / a with v0 = sqrt(2 a |path|).
    """
    g = GridArrays(*grid)
    half_length, half_width = g.half_length, g.half_width
    blocked = 0
    for k in range(targets.shape[0]):
        ux = targets[k, 0] - bx
        uy = targets[k, 1] - by
        ll = ux * ux + uy * uy
        if ll <= 0.0:
            continue
        t_end = 1.0
        if bx + ux > half_length:
            t_end = min(t_end, (half_length - bx) / ux)
        elif bx + ux < -half_length:
            t_end = min(t_end, (-half_length - bx) / ux)
        if by + uy > half_width:
            t_end = min(t_end, (half_width - by) / uy)
        elif by + uy < -half_width:
            t_end = min(t_end, (-half_width - by) / uy)
        length = math.sqrt(ll)
        if reach > 0.0:
            t_end = min(t_end, reach / length)
        v0 = math.sqrt(2.0 * deceleration * length)
        first = math.inf
        px = py = 0.0
        for m in range(blockers.shape[0]):
            rx = blockers[m, 0] - bx
            ry = blockers[m, 1] - by
            t = (rx * ux + ry * uy) / ll
            if t <= 0.0 or t > t_end or t >= first:
                continue
            ex = rx - t * ux
            ey = ry - t * uy
            r = radius
            if speed > 0.0:
                left = max(0.0, v0 * v0 - 2.0 * deceleration * t * length)
                r += speed * (v0 - math.sqrt(left)) / deceleration
            if math.hypot(ex, ey) < r:
                first = t
                px = bx + t * ux
                py = by + t * uy
        if first < math.inf:
            q[k] = value_at(v, g, px, py)
            blocked += 1
    return blocked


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


@njit(cache=True)
def extreme_kicks(q_us: np.ndarray, q_them: np.ndarray, dists: np.ndarray) -> tuple[int, int]:
    """(best, worst): largest q_us and smallest q_them; ties to the longer kick (of ``dists``, the
    kick set's distances), then the smaller angle."""
    n_dist = dists.shape[0]
    best = 0
    worst = 0
    for k in range(1, q_us.shape[0]):
        a = q_us[k]
        b = q_us[best]
        if a > b or (a == b and dists[k % n_dist] > dists[best % n_dist]):
            best = k
        a = q_them[k]
        b = q_them[worst]
        if a < b or (a == b and dists[k % n_dist] > dists[worst % n_dist]):
            worst = k
    return best, worst


@njit(cache=True)
def aligned_q(
    q_us: np.ndarray,
    q_them: np.ndarray,
    kicks: tuple[Any, ...],
    phi: float,
    t_opp: float,
    align_time: float,
    theirs: float,
) -> tuple[np.ndarray, int]:
    """Our kicks priced for lining up (``kicking.aligned``), and the best of them.

    Kick ``k = kick_index(a, s, ns)`` of ``kicks`` (:class:`KickSet`) turns the kicker by
    ``|angles[a] - phi|`` (wrapped to
    [0, pi]), which takes ``tau = align_time * turn``; it keeps its Q with probability
    ``t_opp / (t_opp + tau)`` (1 when tau = 0), else the value is ``theirs``.  A turn
    below ``STRAIGHT_ON`` is none (tau = 0).
    """
    ks = KickSet(*kicks)
    thetas, dists = ks.angles, ks.distances
    ns = dists.shape[0]
    out = np.empty(q_us.shape[0])
    for a in range(thetas.shape[0]):
        turn = abs((thetas[a] - phi + math.pi) % (2.0 * math.pi) - math.pi)
        tau = align_time * turn if turn >= STRAIGHT_ON else 0.0
        keep = t_opp / (t_opp + tau) if tau > 0.0 else 1.0
        for s in range(ns):
            k = kick_index(a, s, ns)
            out[k] = keep * q_us[k] + (1.0 - keep) * theirs
    best, _ = extreme_kicks(out, q_them, dists)
    return out, best
