"""Compiled kernels of the kicking decision (numba, cached on disk).

The kick table: every kick's ideal target, Q for either team and outcome
(MODEL.md's kick rules), kicks stopped by a robot on their path, the best kick
of each team and our kicks priced for the time the kicker takes to line up.
:mod:`soccermdp.domain.kicking` wraps them; the solver's fused solve-and-kick
compiles :func:`kick_values` and :func:`extreme_kicks` in.  Bundles and the
shared primitives: :mod:`soccermdp.domain.kernels`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit

from soccermdp.domain.kernels import (
    GridArrays,
    KickSet,
    ValueLayers,
    kick_index,
    nearest,
    split,
    value_at,
)
from soccermdp.domain.outcome import Outcome

# numba's own typing of these kernels is the contract; mypy sees plain functions.

#: A kick within this (rad) of the kicker's line to the ball is straight on (no lining up):
#: the kick angles and that line are rounded (~1e-16 rad), and with an opponent on the ball
#: (t_opp = 0) the rounding alone decided between Q and V(ball, 1) (docs/model.md).
STRAIGHT_ON = 1e-9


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


@njit(cache=True)
def realigned_q(
    q_us: np.ndarray,
    targets: np.ndarray,
    outcomes: np.ndarray,
    grid: tuple[Any, ...],
    value: tuple[Any, ...],
    own: np.ndarray,
    opp: np.ndarray,
    receivers: np.ndarray,
    align_time: float,
    robot_speed: float,
) -> np.ndarray:
    """Our field kicks priced for lining up at the target (``kicking.realigned``).

    For kick k that stays in the field (outcome FIELD), Q = p_own V(t, 0) + p_opp V(t, 1) at its
    target t (p_own from ``own``, every robot of ours on the field, as MODEL.md).  The robot of
    ours that takes the ball there is the row of ``receivers`` nearest t (first on ties: our
    field players, the kicker at the ball it follows); it arrives along its path, heading phi,
    and must turn to psi, the direction from t to the opponents' goal centre, which takes
    tau = ``align_time`` |psi - phi| (wrapped; none below ``STRAIGHT_ON``).  It arrives from d m,
    the nearest opponent from e m; it keeps the ball for the next kick with r = t_rem /
    (t_rem + tau), t_rem = max(e - d, 0) / ``robot_speed`` (1 when tau = 0 or nobody races),
    else they play it there: V(t, 0) becomes r V(t, 0) + (1 - r) V(t, 1), so
    Q' = Q - p_own (1 - r) (V(t, 0) - V(t, 1)).  Other kicks keep their Q.
    """
    g, val = GridArrays(*grid), ValueLayers(*value)
    v0, v1 = val.own, val.opp
    half_length = g.half_length
    out = q_us.copy()
    if receivers.shape[0] == 0:
        return out  # nobody of ours to take it on
    for k in range(targets.shape[0]):
        if outcomes[k] != Outcome.FIELD:
            continue
        tx = targets[k, 0]
        ty = targets[k, 1]
        e = nearest(opp, tx, ty)
        if math.isinf(e):
            continue  # nobody races: the ball stays ours however long we take
        d = math.inf
        rx = ry = 0.0
        for i in range(receivers.shape[0]):
            di = math.hypot(tx - receivers[i, 0], ty - receivers[i, 1])
            if di < d:
                d = di
                rx = receivers[i, 0]
                ry = receivers[i, 1]
        phi = math.atan2(ty - ry, tx - rx)
        psi = math.atan2(-ty, half_length - tx)
        turn = abs((psi - phi + math.pi) % (2.0 * math.pi) - math.pi)
        if turn < STRAIGHT_ON:
            continue
        tau = align_time * turn
        t_rem = max(e - d, 0.0) / robot_speed
        r = t_rem / (t_rem + tau)
        po, _ = split(nearest(own, tx, ty), e)
        out[k] = q_us[k] - po * (1.0 - r) * (value_at(v0, g, tx, ty) - value_at(v1, g, tx, ty))
    return out
