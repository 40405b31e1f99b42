"""Coordinated positioning without communication (issue 14; the paper's future work).

Eq. 19 lets every positioning robot choose alone, inside its own reach disk: with five of
them nothing stops two from taking the same spot, or all from attacking.  Here every robot
computes, from its own world model, one assignment of *all* its team's positioning robots
(not the goalie, not the kicker) to targets, and takes its own slot.  Nothing is sent: with
equal beliefs every robot reaches the same assignment (the inputs are sorted by robot
number, the targets by score, and ties are broken by those orders).

The targets, from the decision's ball-control value (the paper's suggestion: "move to the
local maxima and minima of the whole ball-control state space and not only to its
reachable subspace"):

* **attack**: local maxima, over the whole field, of the expected value of the ball at a
  cell received by one of ours :data:`CoordinationParams.receive_slack` m from it,
  ``S = p V(., 0) + (1 - p) V(., 1)`` with MODEL.md's ``p = e / (e + s)`` (e: the nearest
  opponent's distance).  V(., 0) alone is a plateau of gamma wherever a shot is in range;
  the opponents' distance and their layer break it.  Cells near the ball are the kicker's.
* **defence**: places covering the opponents' best kicks from the ball: for each of their
  kicks, best first, the point ``cover_fraction`` of the way from its target (from the ball,
  for a shot) to the centre of our goal.

Targets are thinned so that two are ``separation`` m apart at least (while the field leaves
room; defence targets keep off the attack ones too).  How many of each: ``round(p_now n)``
attack targets for ``n`` robots, eq. 19's balance of the two outcomes by p_now (the
probability our team kicks next), with p_now smoothed over the cycles (``smoothing``) and
the count kept while ``p_now n`` stays within ``0.5 + count_margin`` of the count already
held.  Targets are held too: last cycle's target of each kind stays (moved to the nearest
candidate) while a candidate within ``hold_radius`` of it is within ``tolerance`` of the
best.  The robots are assigned to the targets by :func:`scipy.optimize.linear_sum_assignment`
on time to reach, minus ``hold_bonus`` seconds for the target nearest the robot's previous
one (hysteresis: each robot keeps the team's last assignment in its own brain; noise then
does not swap slots every cycle).

Pure: no files, no sockets; the caller keeps the previous :class:`Assignment`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.frame import Point
from soccermdp.domain.kernels import split
from soccermdp.domain.kicking import KickEvaluation, Outcome
from soccermdp.domain.mdp import BallControlValue
from soccermdp.errors import InputError

ATTACK = "attack"
DEFEND = "defend"


@dataclass(frozen=True, slots=True)
class CoordinationParams:
    """How the coordinated positioning chooses its targets and holds its slots."""

    #: Two targets are at least this far apart (m), while the field leaves room.
    separation: float = 1.5
    #: No attack target within this of the ball (m): that is the kicker's space.
    ball_clearance: float = 1.0
    #: An attack target is valued as a ball received by one of ours this far (m) from it.
    receive_slack: float = 0.5
    #: A defence target lies this fraction of the way from a threat to our goal's centre.
    cover_fraction: float = 0.35
    #: Targets are kept this far (m) inside the touch lines and goal lines.
    margin: float = 0.3
    #: Attack targets only within this (m) of the ball (inf: the whole field).
    attack_reach: float = math.inf
    #: A target stays while it is within this of the best target's value (attack: the map's
    #: value; defence: the Q of the kick it covers) ...
    tolerance: float = 0.35
    #: A target within this (m) of a robot's previous target continues its slot ...
    hold_radius: float = 0.75
    #: ... and costs this many seconds less (hysteresis): 2 m at a NAO's 0.2 m/s, more than a
    #: held target's move within ``hold_radius`` changes a walking time.
    hold_bonus: float = 10.0
    #: The attack count changes only when p_now n leaves the held count by 0.5 + this ...
    count_margin: float = 0.5
    #: ... with p_now smoothed over the cycles: each new p_now enters with this weight
    #: (1: no smoothing); a contested ball's p_now swings by 0.5 from one cycle to the next.
    smoothing: float = 0.2

    def __post_init__(self) -> None:
        for key in ("separation", "ball_clearance", "receive_slack", "margin", "tolerance", "hold_radius",
                    "hold_bonus", "count_margin"):
            v = getattr(self, key)
            if not math.isfinite(v) or v < 0.0:
                raise InputError(key, f"must be a finite number >= 0, got {v!r}")
        if math.isnan(self.attack_reach) or self.attack_reach <= 0.0:
            raise InputError("attack_reach", f"must be > 0 (inf: the whole field), got {self.attack_reach!r}")
        if not 0.0 < self.smoothing <= 1.0:
            raise InputError("smoothing", f"must lie in (0, 1], got {self.smoothing!r}")
        if not 0.0 <= self.cover_fraction <= 1.0:
            raise InputError("cover_fraction", f"must lie in [0, 1], got {self.cover_fraction!r}")


#: The parameters ``mdp-coord`` plays with (chosen, not tuned on results).
DEFAULT_PARAMS = CoordinationParams()


@dataclass(frozen=True, eq=False)
class Assignment:
    """Which positioning robot goes where: ``targets[k]`` (x, y) and ``kinds[k]`` for ``ids[k]``.

    ``ids`` ascending.  ``n_attack``: how many attack targets the split chose (the count the
    next cycle's hysteresis holds); ``p_now``: the smoothed p_now it was chosen by.
    """

    ids: tuple[int, ...]
    targets: np.ndarray
    kinds: tuple[str, ...]
    n_attack: int
    p_now: float = math.nan

    def slot(self, robot: int) -> tuple[Point, str] | None:
        """The target and kind of ``robot``; None when it has no slot."""
        if robot not in self.ids:
            return None
        k = self.ids.index(robot)
        return Point(float(self.targets[k, 0]), float(self.targets[k, 1])), self.kinds[k]

    def previous_of(self, robot: int) -> np.ndarray | None:
        """The (x, y) target ``robot`` held, as a length-2 array; None when it had none."""
        if robot not in self.ids:
            return None
        out: np.ndarray = self.targets[self.ids.index(robot)]
        return out


def attack_split(p_now: float, n: int, held: int | None, margin: float) -> int:
    """How many of ``n`` positioning robots attack: ``round(p_now n)``, with hysteresis.

    The count ``held`` from the previous cycle stays while ``p_now n`` is within
    ``0.5 + margin`` of it (rounding half up; then clipped to [0, n]).
    """
    want = p_now * n
    if held is not None and 0 <= held <= n and abs(want - held) <= 0.5 + margin:
        return held
    return min(max(math.floor(want + 0.5), 0), n)


@njit(cache=True)
def _thin_kernel(
    pts: np.ndarray, count: int, separation: float, keep: np.ndarray, good: np.ndarray, hold: float,
    avoid: np.ndarray,
) -> np.ndarray:  # pragma: no cover - compiled; tested through _thin
    m = pts.shape[0]
    picked = np.empty(count, dtype=np.int64)
    n = 0
    free = np.ones(m, dtype=np.bool_)
    s2 = separation * separation
    if avoid.shape[0] > 0:
        any_free = False
        for i in range(m):
            for a in range(avoid.shape[0]):
                dx, dy = pts[i, 0] - avoid[a, 0], pts[i, 1] - avoid[a, 1]
                if dx * dx + dy * dy < s2:
                    free[i] = False
                    break
            any_free = any_free or free[i]
        if not any_free:
            free[:] = True
    # hysteresis: each kept target moves to the nearest good point within hold (distinct)
    taken = np.zeros(m, dtype=np.bool_)
    h2 = hold * hold
    for r in range(min(keep.shape[0], count)):
        best, bk = math.inf, -1
        for i in range(m):
            if good[i] and not taken[i]:
                dx, dy = pts[i, 0] - keep[r, 0], pts[i, 1] - keep[r, 1]
                d = dx * dx + dy * dy
                if d < best:
                    best, bk = d, i
        if bk >= 0 and best <= h2:
            for i in range(m):  # distinct: no second pick on the same spot
                if pts[i, 0] == pts[bk, 0] and pts[i, 1] == pts[bk, 1]:
                    taken[i] = True
            picked[n] = bk
            n += 1
    for step in range(3):
        if n >= count:
            break
        sep = separation if step == 0 else (0.5 * separation if step == 1 else 0.0)
        q2 = sep * sep
        for i in range(m):
            if step == 0 and not free[i]:
                continue
            ok = True
            for k in range(n):
                dx, dy = pts[i, 0] - pts[picked[k], 0], pts[i, 1] - pts[picked[k], 1]
                d = dx * dx + dy * dy
                if (d < q2) if sep > 0.0 else (d == 0.0):
                    ok = False
                    break
            if ok:
                picked[n] = i
                n += 1
                if n >= count:
                    break
    for k in range(n, count):
        picked[k] = picked[0]
    return picked


_NONE = np.empty((0, 2))


def _thin(
    points: np.ndarray, order: np.ndarray, count: int, separation: float,
    keep: np.ndarray | None = None, good: np.ndarray | None = None, hold: float = 0.0,
    avoid: np.ndarray | None = None,
) -> np.ndarray:
    """The first ``count`` of ``points`` in ``order`` that lie ``separation`` from every earlier pick.

    Greedy (compiled: a loop over the ordered points, not one numpy call per point).  When
    fewer than ``count`` are that far apart, the rest come at half the separation, then at
    any distance > 0 (distinct points), then repeated, so every robot still gets a target.

    Hysteresis: for each row of ``keep`` first (last cycle's targets of this kind, in robot
    order), the nearest point within ``hold`` of it among the ``good`` ones (a mask over
    ``points``: still nearly as good as the best) is taken before the greedy picks, apart
    from the other held ones only by being distinct (they kept the separation when chosen).
    ``avoid``: points already taken (the other kind's targets), kept ``separation`` from
    while that leaves any point.
    """
    pts = np.ascontiguousarray(points[order], dtype=np.float64)
    if pts.shape[0] == 0 or count <= 0:
        return np.empty((0, 2))
    k = _NONE if keep is None or good is None else np.ascontiguousarray(keep, dtype=np.float64)
    g = np.zeros(pts.shape[0], dtype=np.bool_) if good is None else np.ascontiguousarray(good[order])
    a = _NONE if avoid is None else np.ascontiguousarray(avoid, dtype=np.float64)
    out: np.ndarray = pts[_thin_kernel(pts, count, separation, k, g, hold, a)]
    return out


@njit(cache=True)
def _attack_cells(
    v0: np.ndarray, v1: np.ndarray, xs: np.ndarray, ys: np.ndarray, opp_xy: np.ndarray, slack: float,
    bx: float, by: float, clearance: float, hx: float, hy: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """The map S of the module doc, its local maxima (no 8-neighbour higher; a plateau counts
    every cell) and the cells allowed (off the ball, inside), flat (cell ``i * ny + j``), in one
    compiled pass; (xy, score, maxima, ok)."""
    nx, ny = v0.shape
    m = nx * ny
    xy = np.empty((m, 2))
    score = np.empty((nx, ny))
    for i in range(nx):
        for j in range(ny):
            x, y = xs[i], ys[j]
            if opp_xy.shape[0] == 0:
                score[i, j] = v0[i, j]
            else:
                e2 = math.inf
                for k in range(opp_xy.shape[0]):
                    dx, dy = x - opp_xy[k, 0], y - opp_xy[k, 1]
                    e2 = min(e2, dx * dx + dy * dy)
                p, _ = split(slack, math.sqrt(e2))  # the receiver at ``slack``, MODEL.md's race
                score[i, j] = p * v0[i, j] + (1.0 - p) * v1[i, j]
            xy[i * ny + j, 0] = x
            xy[i * ny + j, 1] = y
    flat = np.empty(m)
    maxima = np.empty(m, dtype=np.bool_)
    ok = np.empty(m, dtype=np.bool_)
    c2 = clearance * clearance
    for i in range(nx):
        for j in range(ny):
            v = score[i, j]
            top = True
            for a in range(max(i - 1, 0), min(i + 2, nx)):
                for b in range(max(j - 1, 0), min(j + 2, ny)):
                    if score[a, b] > v:
                        top = False
            k = i * ny + j
            flat[k] = v
            maxima[k] = top
            dx, dy = xs[i] - bx, ys[j] - by
            ok[k] = dx * dx + dy * dy >= c2 and abs(xs[i]) <= hx and abs(ys[j]) <= hy
    return xy, flat, maxima, ok


def attack_targets(
    field: FieldSpec, value: BallControlValue, ball: Point, opp_xy: np.ndarray, count: int,
    params: CoordinationParams, keep: np.ndarray | None = None,
) -> np.ndarray:
    """``count`` attack targets (k, 2), best first: the local maxima of the map S (module doc)
    within ``tolerance`` of its best first, then the best other cells, ``separation`` apart,
    none within ``ball_clearance`` of the ball; ``keep``: last cycle's attack targets, held
    while a cell near them stays within ``tolerance`` of the best (:func:`_thin`)."""
    if count <= 0:
        return np.empty((0, 2))
    g = value.grid
    xy, flat, maxima, ok = _attack_cells(
        value.own, value.opp, g.xs, g.ys, np.ascontiguousarray(opp_xy, dtype=np.float64),
        params.receive_slack, ball.x, ball.y, params.ball_clearance,
        field.half_length - params.margin, field.half_width - params.margin,
    )
    if math.isfinite(params.attack_reach):
        ok &= np.hypot(xy[:, 0] - ball.x, xy[:, 1] - ball.y) <= params.attack_reach
    if not ok.any():
        ok[:] = True
    good = ok & (flat >= flat[ok].max() - params.tolerance)
    # order: the good local maxima first, then the rest, each by score descending, ties by cell index
    order = np.argsort(-flat, kind="stable")
    first = (maxima & good)[order]
    order = np.concatenate((order[first], order[~first & ok[order]]))
    out: np.ndarray = _thin(xy, order, count, params.separation, keep, good, params.hold_radius)
    return out


@njit(cache=True)
def _cover_points(
    targets: np.ndarray, outcomes: np.ndarray, bx: float, by: float, gx: float, frac: float,
    hx: float, hy: float, clearance: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """Each opponent kick's cover point (``frac`` of the way from its target, or from the ball
    for a shot, to our goal's centre (gx, 0), kept inside), whether the kick is one to cover
    (a shot or in the field), and whether its cover point is ``clearance`` off the ball."""
    n = targets.shape[0]
    cover = np.empty((n, 2))
    usable = np.empty(n, dtype=np.bool_)
    far = np.empty(n, dtype=np.bool_)
    for k in range(n):
        o = outcomes[k]
        shot = o == Outcome.GOAL_AGAINST
        tx, ty = (bx, by) if shot else (targets[k, 0], targets[k, 1])
        x = min(max(tx + frac * (gx - tx), -hx), hx)
        y = min(max(ty + frac * (0.0 - ty), -hy), hy)
        cover[k, 0], cover[k, 1] = x, y
        usable[k] = shot or o == Outcome.FIELD
        far[k] = math.hypot(x - bx, y - by) >= clearance
    return cover, usable, far


def defence_targets(
    field: FieldSpec, kicks: KickEvaluation, count: int, params: CoordinationParams,
    keep: np.ndarray | None = None, avoid: np.ndarray | None = None,
) -> np.ndarray:
    """``count`` defence targets (k, 2): cover points of the opponents' kicks, their best first,
    none within ``ball_clearance`` of the ball; ``keep``: last cycle's defence targets, held
    while a cover point near them covers a kick within ``tolerance`` of their best."""
    if count <= 0:
        return np.empty((0, 2))
    b = kicks.ball
    cover, usable, far = _cover_points(
        kicks.targets, kicks.outcomes, b.x, b.y, -field.half_length, params.cover_fraction,
        field.half_length - params.margin, field.half_width - params.margin, params.ball_clearance,
    )
    q = kicks.q_them
    first = usable & far
    if not first.any():
        first = usable if usable.any() else np.ones_like(usable)
    good = first & (q <= q[first].min() + params.tolerance)
    order = np.lexsort((np.arange(q.size), q, ~first))  # usable first, their best (lowest Q) first
    out: np.ndarray = _thin(cover, order, count, params.separation, keep, good, params.hold_radius, avoid)
    return out


@njit(cache=True)
def _cost_kernel(
    robots_xy: np.ndarray, speeds: np.ndarray, targets: np.ndarray, previous: np.ndarray,
    hold_radius: float, hold_bonus: float,
) -> np.ndarray:  # pragma: no cover - compiled; tested through assignment_cost
    n, m = robots_xy.shape[0], targets.shape[0]
    cost = np.empty((n, m))
    for i in range(n):
        for j in range(m):
            d = math.hypot(robots_xy[i, 0] - targets[j, 0], robots_xy[i, 1] - targets[j, 1])
            cost[i, j] = d / speeds[i]
        px, py = previous[i, 0], previous[i, 1]
        if m == 0 or math.isnan(px):
            continue
        best, bj = math.inf, 0
        for j in range(m):
            d = math.hypot(px - targets[j, 0], py - targets[j, 1])
            if d < best:
                best, bj = d, j
        if best <= hold_radius:
            cost[i, bj] -= hold_bonus
    return cost


def assignment_cost(
    robots_xy: np.ndarray, speeds: np.ndarray, targets: np.ndarray, previous: np.ndarray,
    params: CoordinationParams,
) -> np.ndarray:
    """Cost (n robots x m targets): seconds to walk there, minus ``hold_bonus`` for the target
    nearest the robot's previous one if within ``hold_radius`` of it (its slot continued;
    ``previous`` (n, 2), NaN: none; ties: the first target)."""
    f = np.float64
    out: np.ndarray = _cost_kernel(
        np.ascontiguousarray(robots_xy, dtype=f), np.ascontiguousarray(speeds, dtype=f),
        np.ascontiguousarray(targets, dtype=f).reshape(-1, 2), np.ascontiguousarray(previous, dtype=f),
        params.hold_radius, params.hold_bonus,
    )
    return out


def solve_assignment(cost: np.ndarray) -> np.ndarray:
    """``cols[i]``: the target of row i, minimising the total cost (rows in robot order).

    linear_sum_assignment is deterministic for a given matrix; the caller orders the rows by
    robot number and the columns by target order, so equal inputs give equal answers.
    """
    rows, cols = linear_sum_assignment(cost)
    out = np.empty(cost.shape[0], dtype=np.int64)
    out[rows] = cols
    return out


def coordinate(
    field: FieldSpec,
    value: BallControlValue,
    kicks: KickEvaluation,
    p_now: float,
    ids: tuple[int, ...] | list[int],
    robots_xy: np.ndarray,
    speeds: np.ndarray,
    opp_xy: np.ndarray,
    previous: Assignment | None = None,
    params: CoordinationParams = DEFAULT_PARAMS,
) -> Assignment:
    """The team's assignment of its positioning robots ``ids`` (at ``robots_xy``, walking at
    ``speeds``) to attack and defence targets (module doc); ``previous``: the last one."""
    n = len(ids)
    order = np.argsort(np.asarray(ids, dtype=np.int64), kind="stable")
    sorted_ids = tuple(int(ids[k]) for k in order)
    xy = np.asarray(robots_xy, dtype=np.float64)[order]
    sp = np.asarray(speeds, dtype=np.float64)[order]
    held = None if previous is None or len(previous.ids) != n else previous.n_attack
    p_smooth = p_now
    if previous is not None and math.isfinite(previous.p_now):
        p_smooth = previous.p_now + params.smoothing * (p_now - previous.p_now)
    n_att = attack_split(p_smooth, n, held, params.count_margin)
    keep_att = keep_def = None
    if previous is not None:
        kinds_prev = np.array(previous.kinds)
        keep_att = previous.targets[kinds_prev == ATTACK]
        keep_def = previous.targets[kinds_prev == DEFEND]
    att = attack_targets(field, value, kicks.ball, opp_xy, n_att, params, keep_att)
    targets = np.concatenate((att, defence_targets(field, kicks, n - n_att, params, keep_def, att)))
    kinds = (ATTACK,) * n_att + (DEFEND,) * (n - n_att)
    prev = np.full((n, 2), np.nan)
    if previous is not None:
        for k, r in enumerate(sorted_ids):
            at = previous.previous_of(r)
            if at is not None:
                prev[k] = at
    cols = solve_assignment(assignment_cost(xy, sp, targets, prev, params))
    out = targets[cols]
    out.setflags(write=False)
    return Assignment(sorted_ids, out, tuple(kinds[c] for c in cols), n_att, p_smooth)
