"""A plain, brute-force reference implementation of MODEL.md (and docs/model.md).

Written from the two documents only; it shares no code with ``soccermdp`` (and
must never import it), so that agreement between the two means something.
Speed is not a goal: reachability is a brute-force distance test between every
pair of cell centres, value iteration is a masked max/min over an N x N
reachability matrix, kicks and positions are evaluated one by one in plain
Python.

Conventions (docs/model.md): distances are compared with ``r_max + 1e-9``;
value iteration runs Jacobi sweeps from V = 0 until the largest change of a
sweep is below 1e-9; kicks are numbered angle-major, distance-minor; ties
between kicks go to the longer kick, then the smaller angle; a ball off the
field is decided for at the nearest point of the field.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

REACH_TOL = 1e-9
VALUE_TOL = 1e-9
STRAIGHT_ON = 1e-9  # rad: a kick this close to the kicker's line to the ball needs no lining up

Array = NDArray[np.float64]
XY = tuple[float, float]


# --------------------------------------------------------------------------- grid


@dataclass(frozen=True)
class Field:
    length: float
    width: float
    goal_width: float

    @property
    def hx(self) -> float:
        return self.length / 2.0

    @property
    def hy(self) -> float:
        return self.width / 2.0

    @property
    def hg(self) -> float:
        return self.goal_width / 2.0


@dataclass(frozen=True)
class Grid:
    field: Field
    nx: int
    ny: int
    xs: tuple[float, ...]
    ys: tuple[float, ...]

    @property
    def cells(self) -> list[tuple[int, int]]:
        """Every cell (i, j), in the flat order i * ny + j."""
        return [(i, j) for i in range(self.nx) for j in range(self.ny)]

    def centre(self, i: int, j: int) -> XY:
        return (self.xs[i], self.ys[j])


def make_grid(field: Field, cell: float) -> Grid:
    """nx = round(L / cell), ny = round(W / cell); centre (i, j) as in MODEL.md."""
    nx = round(field.length / cell)
    ny = round(field.width / cell)
    # -L/2 + (i + 0.5) L/nx written without cancellation: the middle centre is exactly 0
    xs = tuple((2 * i + 1 - nx) * field.length / (2 * nx) for i in range(nx))
    ys = tuple((2 * j + 1 - ny) * field.width / (2 * ny) for j in range(ny))
    return Grid(field, nx, ny, xs, ys)


def reach_set(g: Grid, r_max: float, i: int, j: int) -> set[tuple[int, int]]:
    """Cells b with 0 < |centre(b) - centre(a)| <= r_max (+ tolerance), by brute force."""
    ax, ay = g.centre(i, j)
    out: set[tuple[int, int]] = set()
    for bi, bj in g.cells:
        bx, by = g.centre(bi, bj)
        d = math.hypot(bx - ax, by - ay)
        if 0.0 < d <= r_max + REACH_TOL:
            out.add((bi, bj))
    return out


@lru_cache(maxsize=32)
def reach_matrix(g: Grid, r_max: float) -> NDArray[np.bool_]:
    """R[a, b] = cell b is reachable from cell a (flat indices i * ny + j); read-only."""
    n = g.nx * g.ny
    r = np.zeros((n, n), dtype=bool)
    for a, (i, j) in enumerate(g.cells):
        for bi, bj in reach_set(g, r_max, i, j):
            r[a, bi * g.ny + bj] = True
    r.setflags(write=False)
    return r


def distance_to_goal_mouth(x: float, y: float, goal_x: float, half_goal: float) -> float:
    """Distance from (x, y) to the segment x = goal_x, |y| <= half_goal."""
    nearest_y = min(max(y, -half_goal), half_goal)
    return math.hypot(x - goal_x, y - nearest_y)


def goal_reach(g: Grid, r_max: float) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """(GOAL_FOR reachable, GOAL_AGAINST reachable) per cell, shape (nx, ny)."""
    f = g.field
    gf = np.zeros((g.nx, g.ny), dtype=bool)
    ga = np.zeros((g.nx, g.ny), dtype=bool)
    for i, j in g.cells:
        x, y = g.centre(i, j)
        gf[i, j] = distance_to_goal_mouth(x, y, +f.hx, f.hg) <= r_max + REACH_TOL
        ga[i, j] = distance_to_goal_mouth(x, y, -f.hx, f.hg) <= r_max + REACH_TOL
    return gf, ga


# ----------------------------------------------------------------------- control


def nearest(points: Sequence[XY], x: float, y: float) -> float:
    """Distance from (x, y) to the nearest point (inf when there is none)."""
    return min((math.hypot(x - px, y - py) for px, py in points), default=math.inf)


def control(x: float, y: float, own: Sequence[XY], opp: Sequence[XY]) -> tuple[float, float]:
    """(p_own, p_opp) = (e / (d + e), d / (d + e)); 0.5 each when d + e = 0.

    A team with nobody on the field is infinitely far away: it never gets the
    ball (0 / 1), and 0.5 each when neither team has a robot (docs/model.md).
    """
    d = nearest(own, x, y)
    e = nearest(opp, x, y)
    if math.isinf(d) and math.isinf(e):
        return 0.5, 0.5
    if math.isinf(d):
        return 0.0, 1.0
    if math.isinf(e):
        return 1.0, 0.0
    if d + e == 0.0:
        return 0.5, 0.5
    return e / (d + e), d / (d + e)


# ------------------------------------------------------------------ value iteration


@dataclass(frozen=True)
class Value:
    own: Array  # V(i, j, 0), shape (nx, ny)
    opp: Array  # V(i, j, 1)
    sweeps: int
    change: float  # largest change of the last sweep


def control_at_centres(g: Grid, own: Sequence[XY], opp: Sequence[XY]) -> tuple[Array, Array]:
    p = np.empty((g.nx, g.ny))
    q = np.empty((g.nx, g.ny))
    for i, j in g.cells:
        p[i, j], q[i, j] = control(*g.centre(i, j), own, opp)
    return p, q


def value_iteration(
    g: Grid,
    r_max: float,
    gamma: float,
    own: Sequence[XY],
    opp: Sequence[XY],
    tol: float = VALUE_TOL,
    start: tuple[Array, Array] | None = None,
    max_sweeps: int = 100_000,
) -> Value:
    """Jacobi value iteration of MODEL.md's Bellman equations from V = 0 (or ``start``)."""
    n = g.nx * g.ny
    reach = reach_matrix(g, r_max)
    gf, ga = goal_reach(g, r_max)
    gf_flat = gf.reshape(n)
    ga_flat = ga.reshape(n)
    p, q = control_at_centres(g, own, opp)
    p_flat = p.reshape(n)
    q_flat = q.reshape(n)
    if start is None:
        v0 = np.zeros(n)
        v1 = np.zeros(n)
    else:
        v0 = start[0].reshape(n).copy()
        v1 = start[1].reshape(n).copy()
    sweeps = 0
    change = math.inf
    while sweeps < max_sweeps:
        sweeps += 1
        e = p_flat * v0 + q_flat * v1  # E(b) at every cell b
        # max / min of gamma E(b) over the reachable b of every a, then the goals
        best = gamma * np.where(reach, e[None, :], -np.inf).max(axis=1)
        worst = gamma * np.where(reach, e[None, :], np.inf).min(axis=1)
        new0 = np.where(gf_flat, np.maximum(best, gamma * 1.0), best)
        new1 = np.where(ga_flat, np.minimum(worst, gamma * -1.0), worst)
        change = float(max(np.max(np.abs(new0 - v0)), np.max(np.abs(new1 - v1))))
        v0, v1 = new0, new1
        if change < tol:
            break
    return Value(v0.reshape(g.nx, g.ny), v1.reshape(g.nx, g.ny), sweeps, change)


# ---------------------------------------------------------------- interpolation


def _bracket(centres: Sequence[float], c: float) -> tuple[int, float]:
    """Lower neighbour index and weight of the upper one; clamped to the outer centres."""
    n = len(centres)
    if c <= centres[0]:
        return 0, 0.0
    if c >= centres[-1]:
        return n - 2, 1.0
    k = 0
    while k + 2 < n and centres[k + 1] <= c:
        k += 1
    return k, (c - centres[k]) / (centres[k + 1] - centres[k])


def interpolate(g: Grid, layer: Array, x: float, y: float) -> float:
    """Bilinear between the four surrounding centres; clamped beyond the outermost ones."""
    i, tx = _bracket(g.xs, x)
    j, ty = _bracket(g.ys, y)
    return float(
        (1 - tx) * (1 - ty) * layer[i, j]
        + tx * (1 - ty) * layer[i + 1, j]
        + (1 - tx) * ty * layer[i, j + 1]
        + tx * ty * layer[i + 1, j + 1]
    )


def expected_value(g: Grid, v: Value, x: float, y: float, own: Sequence[XY], opp: Sequence[XY]) -> float:
    """EV(z) = p_own(z) V(z, 0) + p_opp(z) V(z, 1)."""
    po, pq = control(x, y, own, opp)
    return po * interpolate(g, v.own, x, y) + pq * interpolate(g, v.opp, x, y)


# ------------------------------------------------------------------------- kicks


@dataclass(frozen=True)
class KickRef:
    index: int
    angle_index: int
    angle: float
    distance: float
    target: XY
    outcome: str  # "goal", "own_goal", "out", "field"
    q_us: float  # Q when we kick
    q_them: float  # Q when the opponents kick
    exit: XY | None  # where the ball leaves the field ("out" only)


def clamp_to_field(f: Field, x: float, y: float) -> XY:
    return (min(max(x, -f.hx), f.hx), min(max(y, -f.hy), f.hy))


def in_field(f: Field, x: float, y: float) -> bool:
    """The closed field rectangle (on the line counts as in)."""
    return -f.hx <= x <= f.hx and -f.hy <= y <= f.hy


def exit_point(f: Field, z: XY, t: XY) -> XY:
    """Where the segment from z (on the field) to t (off it) leaves the field."""
    (zx, zy), (tx, ty) = z, t
    s = 1.0  # path parameter of the exit: the first boundary the path runs past
    if tx > f.hx:
        s = min(s, (f.hx - zx) / (tx - zx))
    if tx < -f.hx:
        s = min(s, (-f.hx - zx) / (tx - zx))
    if ty > f.hy:
        s = min(s, (f.hy - zy) / (ty - zy))
    if ty < -f.hy:
        s = min(s, (-f.hy - zy) / (ty - zy))
    return clamp_to_field(f, zx + s * (tx - zx), zy + s * (ty - zy))


def crossing_y(z: XY, t: XY, line_x: float) -> float:
    """y where the segment z -> t meets x = line_x (z and t on either side of it)."""
    (zx, zy), (tx, ty) = z, t
    if tx == zx:
        return zy
    return zy + (line_x - zx) / (tx - zx) * (ty - zy)


def evaluate_kicks(
    f: Field,
    g: Grid,
    v: Value,
    ball: XY,
    distances: Sequence[float],
    n_angles: int,
    own: Sequence[XY],
    opp: Sequence[XY],
) -> list[KickRef]:
    """Every kick's Q (MODEL.md, "The kicking decision"), from the clamped ball.

    Numbered angle-major, distance-minor with the shortest kick first (docs/model.md).
    """
    z = clamp_to_field(f, *ball)
    out: list[KickRef] = []
    for a in range(n_angles):
        theta = a * (2.0 * math.pi / n_angles)
        for dist in sorted(distances):
            t, outcome, qu, qt, ex = one_kick(f, g, v, z, theta, dist, own, opp)
            out.append(KickRef(len(out), a, theta, dist, t, outcome, qu, qt, ex))
    return out


def one_kick(
    f: Field, g: Grid, v: Value, z: XY, theta: float, dist: float, own: Sequence[XY], opp: Sequence[XY]
) -> tuple[XY, str, float, float, XY | None]:
    """(target, outcome, Q ours, Q theirs, exit point) of one ideal kick from z (on the field)."""
    t = (z[0] + dist * math.cos(theta), z[1] + dist * math.sin(theta))
    if t[0] >= f.hx and abs(crossing_y(z, t, f.hx)) <= f.hg:
        return t, "goal", 1.0, 1.0, None
    if t[0] <= -f.hx and abs(crossing_y(z, t, -f.hx)) <= f.hg:
        return t, "own_goal", -1.0, -1.0, None
    if not in_field(f, *t):
        ex = exit_point(f, z, t)
        # the opponents throw in after our kick, and we after theirs
        return t, "out", interpolate(g, v.opp, *ex), interpolate(g, v.own, *ex), ex
    q = expected_value(g, v, t[0], t[1], own, opp)
    return t, "field", q, q, None


def block_point(
    f: Field, z: XY, t: XY, blockers: Sequence[XY], radius: float, reach: float = 0.0,
    speed: float = 0.0, deceleration: float = 0.5,
) -> XY | None:
    """Where a robot of ``blockers`` first stops the ball on its way from z towards t, if any.

    The way ends at t or where it leaves the field, or ``reach`` m from z when reach > 0
    (only its first ``reach`` m can be blocked); a robot blocks when the foot of its
    perpendicular lies ahead of the ball on that way and the robot is strictly within
    ``radius`` of it (distance < radius: radius 0 blocks nothing).  The perpendicular is
    measured from the ball, (b - z) - s u: the foot's absolute coordinates z + s u carry a
    rounding of ~1e-16 m, which would decide for a radius below it.

    With ``speed`` > 0 a robot whose foot lies s m down the way has the time the ball takes
    to get there to close in: the ball starts at v0 = sqrt(2 a d) (it rolls the kick's
    distance d = |t - z| under deceleration a) and reaches s at the smaller root of
    s = v0 tau - a tau^2 / 2; the radius there is ``radius`` + ``speed`` x tau.
    """
    (zx, zy), (tx, ty) = z, t
    ux, uy = tx - zx, ty - zy
    length2 = ux * ux + uy * uy
    if length2 == 0.0:
        return None
    # The fraction of the way to where it leaves the field: the first side it crosses, in x or
    # in y (what exit_point finds, as a fraction computed per axis, the kernel's arithmetic: a
    # robot's foot at the very end must fall on the same side of it in both, with no slack).
    end = 1.0
    for p0, u, h in ((zx, ux, f.hx), (zy, uy, f.hy)):
        if p0 + u > h:
            end = min(end, (h - p0) / u)
        elif p0 + u < -h:
            end = min(end, (-h - p0) / u)
    if reach > 0.0:
        end = min(end, reach / math.sqrt(length2))
    best: tuple[float, XY] | None = None
    for bx, by in blockers:
        s = ((bx - zx) * ux + (by - zy) * uy) / length2
        if 0.0 < s <= end:
            rx, ry = bx - zx, by - zy
            r = radius
            if speed > 0.0:
                d = math.sqrt(length2)
                v0 = math.sqrt(2.0 * deceleration * d)
                along = s * d  # metres down the way
                disc = max(0.0, v0 * v0 - 2.0 * deceleration * along)
                tau = (v0 - math.sqrt(disc)) / deceleration  # the smaller root
                r = radius + speed * tau
            if math.hypot(rx - s * ux, ry - s * uy) < r and (best is None or s < best[0]):
                best = (s, (zx + s * ux, zy + s * uy))
    return None if best is None else best[1]


def blocked_kick(
    f: Field, g: Grid, v: Value, z: XY, theta: float, dist: float, own: Sequence[XY], opp: Sequence[XY],
    radius: float,
    reach: float = 0.0,
    speed: float = 0.0,
    deceleration: float = 0.5,
    own_blockers: Sequence[XY] | None = None,
    opp_blockers: Sequence[XY] | None = None,
) -> tuple[float, float]:
    """(Q ours, Q theirs) of one kick when robots of the other team can stop it (docs/model.md).

    ``own_blockers``/``opp_blockers``: the robots that can stop a kick (default: all of them).
    """
    t, _, qu, qt, _ = one_kick(f, g, v, z, theta, dist, own, opp)
    theirs = opp if opp_blockers is None else opp_blockers
    ours = own if own_blockers is None else own_blockers
    stop = block_point(f, z, t, theirs, radius, reach, speed, deceleration)  # ours, stopped: they play on
    if stop is not None:
        qu = interpolate(g, v.opp, *stop)
    stop = block_point(f, z, t, ours, radius, reach, speed, deceleration)  # theirs, stopped by one of us
    if stop is not None:
        qt = interpolate(g, v.own, *stop)
    return qu, qt


def scattered_kicks(
    f: Field,
    g: Grid,
    v: Value,
    ball: XY,
    distances: Sequence[float],
    n_angles: int,
    own: Sequence[XY],
    opp: Sequence[XY],
    angle_sd: float,
    distance_sd: float,
    block_radius: float = 0.0,
    block_reach: float = 0.0,
    intercept_speed: float = 0.0,
    ball_deceleration: float = 0.5,
    own_blockers: Sequence[XY] | None = None,
    opp_blockers: Sequence[XY] | None = None,
) -> list[tuple[float, float]]:
    """(Q ours, Q theirs) of every kick averaged over its scatter (docs/model.md).

    The scatter is a Gaussian in direction (sd ``angle_sd``) and relative distance
    (sd ``distance_sd``), integrated with the 3-point Gauss-Hermite rule per axis:
    nodes -sqrt(3), 0, sqrt(3) with weights 1/6, 2/3, 1/6; distances below 0 are 0.
    """
    nodes = ((-math.sqrt(3.0), 1.0 / 6.0), (0.0, 2.0 / 3.0), (math.sqrt(3.0), 1.0 / 6.0))
    z = clamp_to_field(f, *ball)
    out = []
    for a in range(n_angles):
        theta = a * (2.0 * math.pi / n_angles)
        for dist in sorted(distances):
            qu = qt = 0.0
            for na, wa in nodes:
                for nd, wd in nodes:
                    d = max(0.0, dist * (1.0 + distance_sd * nd))
                    u, th = blocked_kick(
                        f, g, v, z, theta + angle_sd * na, d, own, opp, block_radius, block_reach,
                        intercept_speed, ball_deceleration, own_blockers, opp_blockers,
                    )
                    qu += wa * wd * u
                    qt += wa * wd * th
            out.append((qu, qt))
    return out


def pick(kicks: Sequence[KickRef], ours: bool) -> KickRef:
    """Largest q_us (ours) or smallest q_them (theirs); ties: longer, then smaller angle."""
    qs = [k.q_us if ours else k.q_them for k in kicks]
    extreme = max(qs) if ours else min(qs)
    tied = [k for k, q in zip(kicks, qs, strict=True) if q == extreme]
    return min(tied, key=lambda k: (-k.distance, k.angle_index, k.index))


# ------------------------------------------------------------------------- roles


@dataclass(frozen=True)
class Robot:
    id: int
    x: float
    y: float
    goalie: bool = False
    penalised: bool = False
    speed: float | None = None


def on_field(robots: Sequence[Robot]) -> list[XY]:
    return [(r.x, r.y) for r in robots if not r.penalised]


def roles(own: Sequence[Robot], ball: XY) -> tuple[dict[int, str], int | None]:
    """(role by id, kicker id): goalie fixed, nearest field player kicks (ties: lowest id)."""
    out: dict[int, str] = {}
    players: list[Robot] = []
    goalie: int | None = None
    for r in own:
        if r.penalised:
            out[r.id] = "penalised"
        elif r.goalie:
            out[r.id] = "goalie"
            goalie = r.id
        else:
            players.append(r)
    if not players:
        return out, goalie
    kicker = min(players, key=lambda r: (math.hypot(r.x - ball[0], r.y - ball[1]), r.id))
    for r in players:
        out[r.id] = "kicker" if r is kicker else "positioning"
    return out, kicker.id


# ------------------------------------------------------------------- positioning


def rho(
    kicker_to_ball: float, opp_to_ball: float, own_speed: float, kicker_speed: float, min_reach: float
) -> float:
    """min(kicker, nearest opponent distance to the ball) * speed ratio, at least min_reach."""
    return max(min(kicker_to_ball, opp_to_ball) * own_speed / kicker_speed, min_reach)


def q_position(
    g: Grid,
    v: Value,
    mover: Robot,
    m: XY,
    own: Sequence[Robot],
    opp: Sequence[Robot],
    p_now: float,
    best: KickRef,
    theirs: KickRef,
) -> float:
    """Q(m) = p_now EVm(x_max) + (1 - p_now) EVm(x_min), only ``mover`` moved to m."""
    moved = [(m[0], m[1]) if r.id == mover.id else (r.x, r.y) for r in own if not r.penalised]
    opp_xy = on_field(opp)

    def ev_m(k: KickRef, ours: bool) -> float:
        if k.outcome != "field":
            return k.q_us if ours else k.q_them
        return expected_value(g, v, k.target[0], k.target[1], moved, opp_xy)

    return p_now * ev_m(best, True) + (1.0 - p_now) * ev_m(theirs, False)


# -------------------------------------------------------------------- everything


@dataclass(frozen=True)
class Decision:
    grid: Grid
    value: Value
    ball: XY  # clamped
    kicks: list[KickRef]
    best: KickRef
    theirs: KickRef
    roles: dict[int, str]
    kicker: int | None
    p_now: float
    rho: dict[int, float]  # per positioning robot


def decide(
    f: Field,
    cell: float,
    gamma: float,
    distances: Sequence[float],
    n_angles: int,
    min_reach: float,
    ball: XY,
    own: Sequence[Robot],
    opp: Sequence[Robot],
    robot_speed: float,
    value: Value | None = None,
) -> Decision:
    """Everything MODEL.md decides, except the choice among positioning candidates."""
    g = make_grid(f, cell)
    own_xy, opp_xy = on_field(own), on_field(opp)
    v = value if value is not None else value_iteration(g, max(distances), gamma, own_xy, opp_xy)
    z = clamp_to_field(f, *ball)
    kicks = evaluate_kicks(f, g, v, z, distances, n_angles, own_xy, opp_xy)
    by_id, kicker = roles(own, z)
    p_now = control(z[0], z[1], own_xy, opp_xy)[0]
    reach: dict[int, float] = {}
    if kicker is not None:
        k = next(r for r in own if r.id == kicker)
        speed_k = k.speed if k.speed is not None else robot_speed
        for r in own:
            if by_id[r.id] == "positioning":
                speed_r = r.speed if r.speed is not None else robot_speed
                reach[r.id] = rho(
                    math.hypot(k.x - z[0], k.y - z[1]), nearest(opp_xy, *z), speed_r, speed_k, min_reach
                )
    return Decision(g, v, z, kicks, pick(kicks, True), pick(kicks, False), by_id, kicker, p_now, reach)


# ------------------------------------------------------------------- lining up (beyond MODEL.md)


def aligned_q(
    q_us: float, kick_angle: float, ball: XY, kicker: XY, t_opp: float, align_time: float, v_theirs: float
) -> float:
    """docs/model.md "Lining up costs time": our kick's Q when the kicker must first walk round.

    turn = the kick direction's angle from the kicker's line to the ball, in [0, pi], and
    none below STRAIGHT_ON (a kick within 1e-9 rad of that line is straight on);
    tau = align_time * turn; we keep the ball with t_opp / (t_opp + tau) (1 when tau = 0),
    otherwise the opponents play it where it lies (V(ball, 1) = ``v_theirs``).
    """
    facing = math.atan2(ball[1] - kicker[1], ball[0] - kicker[0])
    turn = abs(math.atan2(math.sin(kick_angle - facing), math.cos(kick_angle - facing)))
    if turn < STRAIGHT_ON:
        turn = 0.0
    tau = align_time * turn
    if align_time <= 0.0 or math.isinf(t_opp) or tau == 0.0:
        return q_us
    keep = t_opp / (t_opp + tau)
    return keep * q_us + (1.0 - keep) * v_theirs
