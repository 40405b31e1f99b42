"""The simulator's per-tick arithmetic, compiled (numba, cached on disk).

:meth:`soccermdp.domain.sim.engine.Engine.advance` runs at the physics rate
(100 Hz), and this arithmetic, per robot per tick, costs more than the
physics step itself when run as Python.  :func:`control_tick` is that loop
(walking noise, ball friction, the walking controller), :func:`ready_status` READY's end
conditions (checked every tick of READY), :func:`seen_poses` the noisy poses
of a perception, all written against plain float64 arrays.  The kick logic,
the referee's decisions and everything that makes objects or events stay in
Python.

Bit-identity with the Python formulas is the contract (``tests/domain/sim/
test_tick_kernel.py``): every operation is the same IEEE operation in the same
order, numba's ``fastmath`` stays off (no reassociation, no fused
multiply-add), ``math.cos`` / ``math.sin`` call the same libm as CPython, and
``math.hypot`` is replaced by :func:`py_hypot`, a port of CPython's own
algorithm (numba's ``math.hypot`` calls the C library's ``hypot``, which
rounds differently in the last bit for about 0.6 % of random inputs).

Array layouts (``n`` robots):

* ``rob``: shape ``(n, NCOLS)``, one row per robot, columns ``TH`` .. ``SKIP``.
* ``bodies``: pymunk's bodies as read back after the last step, ``[x, y, vx, vy]``
  per body: the ball, then the robots (then their control bodies and the
  space's static body, unused here).
* ``vel``: what is written to pymunk before the step, ``[vx, vy]`` per body in
  the same order; the static body's entries (last) are never written.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from numba import njit

# numba's own typing of these kernels is the contract; mypy sees plain functions.

#: Columns of the robot array: heading, walking velocity (body frame), walk-noise
#: process, clipped target velocity, and 1.0 for a robot that kicks this tick.
TH, VX, VY, W, SX, SY, SW, TX, TY, TW, SKIP = range(11)
NCOLS = 11
#: Standard normals drawn per robot per tick under actuation noise: 3 walking, 2 for a kick.
NOISE_PER_ROBOT = 5

_TWO_PI = 2.0 * math.pi
_DBL_MIN = 2.2250738585072014e-308
_VELTKAMP = 134217729.0  # 2**27 + 1
#: CPython 3.11 and 3.12 differ in how hypot treats a largest coordinate below 2**-1024.
_PY311 = sys.version_info < (3, 12)


@njit(cache=True, inline="always")
def _split(x: float) -> tuple[float, float]:
    """Veltkamp-Dekker split of ``x`` into two halves of 26 bits (exact: hi + lo == x)."""
    t = x * _VELTKAMP
    hi = t - (t - x)
    return hi, x - hi


@njit(cache=True, inline="always")
def _mul(x: float, y: float) -> tuple[float, float]:
    """``x * y`` as an unevaluated sum (hi, lo), exactly (Dekker; CPython's ``dl_mul``)."""
    xh, xl = _split(x)
    yh, yl = _split(y)
    p = xh * yh
    q = xh * yl + xl * yh
    z = p + q
    return z, p - z + q + xl * yl


@njit(cache=True)
def _subnormal(a: float, b: float, m: float) -> float:
    """CPython 3.11's ``vector_norm`` when the largest coordinate is below 2**-1024 (it divides by it)."""
    csum, frac = 1.0, 0.0
    for v in (a, b):
        x = v / m
        x = x * x
        old = csum
        csum += x
        frac += (old - csum) + x
    return m * math.sqrt(csum - 1.0 + frac)


@njit(cache=True)
def _norm(a: float, b: float, e: int) -> float:
    """CPython's ``vector_norm`` of (a, b) >= 0 whose larger one has binary exponent ``e`` (frexp)."""
    scale = math.ldexp(1.0, -e)
    csum, frac1, frac2 = 1.0, 0.0, 0.0
    for v in (a, b):
        s = v * scale  # lossless
        hi, lo = _mul(s, s)  # lossless
        t = csum + hi  # lossless (fast two-sum: csum >= hi)
        frac2 += hi - (t - csum)
        csum = t
        frac1 += lo
    h = math.sqrt(csum - 1.0 + (frac1 + frac2))
    hi, lo = _mul(-h, h)
    t = csum + hi
    frac2 += hi - (t - csum)
    csum = t
    frac1 += lo
    d = csum - 1.0 + (frac1 + frac2)
    h += d / (2.0 * h)  # differential correction
    return h / scale


@njit(cache=True)
def py_hypot(x: float, y: float) -> float:
    """``math.hypot(x, y)`` exactly as CPython computes it (``vector_norm`` in mathmodule.c).

    Scaling by a power of two, exact squares, compensated summation and one
    differential correction of the square root.  The squares are exact with
    either of CPython's ``dl_mul`` variants (Dekker's or fma), so the result is
    the same whichever one the interpreter was built with.

    Not a speed trick but the bit-identity contract: with numba's ``math.hypot`` (libm) a
    seeded match log differs (checked on issue 15's spl2009 log).  It costs ~45 ns a call
    more than libm's (98 against 53 ns, measured 2026-12-20), about 0.5 % of a match.
    """
    a, b = abs(x), abs(y)
    if math.isinf(a) or math.isinf(b):
        return math.inf
    if math.isnan(a) or math.isnan(b):
        return math.nan
    m = a if a > b else b
    if m == 0.0:
        return m
    _, e = math.frexp(m)
    if e < -1023:  # ldexp(1.0, -e) would overflow
        if _PY311:
            return _subnormal(a, b, m)
        a, b, m = a / _DBL_MIN, b / _DBL_MIN, m / _DBL_MIN  # 3.12+: subnormals to normals
        _, e = math.frexp(m)
        return _DBL_MIN * _norm(a, b, e)
    return _norm(a, b, e)


@njit(cache=True)
def control_tick(
    rob: np.ndarray,
    bodies: np.ndarray,
    vel: np.ndarray,
    z: np.ndarray,
    z0: int,
    walk_noise: bool,
    moving: bool,
    k: np.ndarray,
) -> None:
    """One tick of walking noise, ball friction and the walking controller, into ``vel``.

    ``z[z0 + NOISE_PER_ROBOT * i ...]`` are robot ``i``'s standard normals of
    this tick; ``moving`` is False outside READY / PLAYING (robots brake to a
    stand).  ``k`` holds the constants: the walk-noise process's decay ``a``,
    its innovation scales for walking and turning, the ball's friction speed
    loss per tick, the walking and turning speed change limits per tick, and
    ``dt``.  Robots with ``rob[i, SKIP] != 0`` (kicking: handled by the
    engine) stand: their control velocity is zero and their state is kept.
    The ball's entry of ``vel`` gets its velocity after friction (the engine
    overwrites it on a strike).
    """
    n = rob.shape[0]
    a, cw, ct, dec, acc, tacc, dt = k[0], k[1], k[2], k[3], k[4], k[5], k[6]
    # walking noise: a Gauss-Markov process per robot and axis (kicking robots too)
    if walk_noise:
        for i in range(n):
            j = z0 + NOISE_PER_ROBOT * i
            rob[i, SX] = a * rob[i, SX] + cw * z[j]
            rob[i, SY] = a * rob[i, SY] + cw * z[j + 1]
            rob[i, SW] = a * rob[i, SW] + ct * z[j + 2]
    # rolling friction on the ball: a constant speed loss per tick
    bvx, bvy = bodies[2], bodies[3]
    if bvx != 0.0 or bvy != 0.0:
        sp = py_hypot(bvx, bvy)
        if sp <= dec:
            bvx = bvy = 0.0
        else:
            f = 1.0 - dec / sp
            bvx, bvy = bvx * f, bvy * f
    vel[0], vel[1] = bvx, bvy
    ci = 2 * n + 2  # the control bodies' entries
    for i in range(n):
        # a robot body keeps the velocity pymunk made of its walk
        vel[2 + 2 * i] = bodies[6 + 4 * i]
        vel[3 + 2 * i] = bodies[7 + 4 * i]
        vel[ci + 2 * i] = 0.0
        vel[ci + 2 * i + 1] = 0.0
        if rob[i, SKIP] != 0.0:
            continue  # a kicking robot stands
        if moving:
            tx, ty, tw = rob[i, TX], rob[i, TY], rob[i, TW]
        else:
            tx = ty = tw = 0.0
        vx, vy, w = rob[i, VX], rob[i, VY], rob[i, W]
        # accelerate towards the target velocity, at most acc per tick (as a vector)
        dx, dy = tx - vx, ty - vy
        if dx != 0.0 or dy != 0.0:
            dn = py_hypot(dx, dy)
            if dn > acc:
                dx, dy = dx * acc / dn, dy * acc / dn
            vx, vy = vx + dx, vy + dy
            rob[i, VX], rob[i, VY] = vx, vy
        dw = tw - w
        if dw != 0.0:
            w += tacc if dw > tacc else (-tacc if dw < -tacc else dw)
            rob[i, W] = w
        if vx == 0.0 and vy == 0.0 and w == 0.0:
            continue
        # the executed walk (with slip) turned into the world frame drags the control body
        ex = vx * (1.0 + rob[i, SX])
        ey = vy * (1.0 + rob[i, SY])
        ew = w + rob[i, SW]
        th = rob[i, TH]
        c, s = math.cos(th), math.sin(th)
        vel[ci + 2 * i] = c * ex - s * ey
        vel[ci + 2 * i + 1] = s * ex + c * ey
        th += ew * dt
        if th >= math.pi:
            th -= _TWO_PI
        elif th < -math.pi:
            th += _TWO_PI
        rob[i, TH] = th


@njit(cache=True)
def seen_poses(
    truth: np.ndarray, z: np.ndarray, me: int, sigma: np.ndarray, sign: float, out: np.ndarray
) -> None:
    """Every robot's pose as robot ``me`` perceives it, in its own team's frame, into ``out``.

    ``truth`` is ``(3, n)``: the delayed true x, y and heading of each robot
    (world frame); ``z[3 * i ...]`` are robot ``i``'s three standard normals;
    ``sigma`` holds the noise of the own pose (position, heading) and of the
    others'; ``sign`` is +1 when the team attacks +x in the world, else -1
    (the frame is then turned by a half turn).  ``out[3 * i ...]`` gets x, y
    and the heading wrapped to [-pi, pi) exactly as ``frame.wrap_angle`` does
    (numba's float ``%`` is Python's).
    """
    turn = 0.0 if sign > 0.0 else math.pi
    for i in range(truth.shape[1]):
        if i == me:
            sxy, sth = sigma[0], sigma[1]
        else:
            sxy, sth = sigma[2], sigma[3]
        x = truth[0, i] + sxy * z[3 * i]
        y = truth[1, i] + sxy * z[3 * i + 1]
        th = truth[2, i] + sth * z[3 * i + 2]
        out[3 * i] = sign * x
        out[3 * i + 1] = sign * y
        out[3 * i + 2] = (th + turn + math.pi) % _TWO_PI - math.pi


@njit(cache=True)
def legal_kickoff_at(x: float, y: float, kicking: bool, hl: float, hw: float, ccr: float) -> bool:
    """The SPL kick-off rule at (x, y), own frame: in the own half, on the field, and outside
    the centre circle (radius ``ccr``) unless the team kicks off.  The one test the referee
    (:func:`soccermdp.domain.sim.referee.legal_kickoff_xy`) and :func:`ready_status` apply."""
    if x > 0.0 or x < -hl or abs(y) > hw:
        return False
    return kicking or py_hypot(x, y) >= ccr


@njit(cache=True)
def ready_status(
    rob: np.ndarray, bodies: np.ndarray, place: np.ndarray, own: np.ndarray, k: np.ndarray
) -> tuple[bool, bool]:
    """READY's two end conditions: (every robot has arrived, every robot stands legally now).

    ``place[i]`` is robot ``i``'s standard kick-off position (world frame);
    ``own[i, 0]`` is +1 if its team attacks +x in the world (else -1: its own
    frame is the mirrored world frame), ``own[i, 1]`` 1.0 if its team kicks off.
    ``k`` holds: the arrival tolerance, the still speed and turn rate, the
    field's half length and width minus a robot radius (the robot inside the
    field), the field's half length and width, the centre circle's radius.

    Arrived: within the tolerance of the kick-off position.  Standing legally:
    still (``|vx| + |vy|`` and ``|omega|`` at most the limits), inside the
    field, and in a legal kick-off pose (:func:`legal_kickoff_at`).
    """
    tol, still_v, still_w, in_x, in_y, hl, hw, ccr = k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7]
    arrived = True
    legal = True
    for i in range(rob.shape[0]):
        x, y = bodies[4 + 4 * i], bodies[5 + 4 * i]
        if not py_hypot(x - place[i, 0], y - place[i, 1]) <= tol:
            arrived = False
        moving = abs(rob[i, VX]) + abs(rob[i, VY]) > still_v or abs(rob[i, W]) > still_w
        inside = abs(x) <= in_x and abs(y) <= in_y
        ox, oy = (x, y) if own[i, 0] > 0.0 else (-x, -y)  # own frame
        if moving or not inside or not legal_kickoff_at(ox, oy, own[i, 1] != 0.0, hl, hw, ccr):
            legal = False
    return arrived, legal
