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
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.frame import Point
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
    #: A target stays while it is within this of the best target's value (attack: the map's
    #: value; defence: the Q of the kick it covers) ...
    tolerance: float = 0.35
    #: A target within this (m) of a robot's previous target continues its slot ...
    hold_radius: float = 0.75
    #: ... and costs this many seconds less (hysteresis).
    hold_bonus: float = 3.0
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


def _far(pts: np.ndarray, k: int, sep: float) -> np.ndarray:
    """Which of ``pts`` lie at least ``sep`` from ``pts[k]`` (``sep`` 0: anywhere but on it)."""
    d = pts - pts[k]
    d2 = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1]
    out: np.ndarray = d2 >= sep * sep if sep > 0.0 else d2 > 0.0
    return out


def _thin(
    points: np.ndarray, order: np.ndarray, count: int, separation: float,
    keep: np.ndarray | None = None, good: np.ndarray | None = None, hold: float = 0.0,
    avoid: np.ndarray | None = None,
) -> np.ndarray:
    """The first ``count`` of ``points`` in ``order`` that lie ``separation`` from every earlier pick.

    Greedy: one vectorised suppression per pick (``count`` steps, not one per point).  When
    fewer than ``count`` are that far apart, the rest come at half the separation, then at
    any distance > 0 (distinct points), then repeated, so every robot still gets a target.

    Hysteresis: for each row of ``keep`` first (last cycle's targets of this kind, in robot
    order), the nearest point within ``hold`` of it among the ``good`` ones (a mask over
    ``points``: still nearly as good as the best) is taken before the greedy picks, apart
    from the other held ones only by being distinct (they kept the separation when chosen).
    ``avoid``: points already taken (the other kind's targets), kept ``separation`` from
    while that leaves any point.
    """
    pts = points[order]
    if pts.shape[0] == 0:
        return np.empty((0, 2))
    free = np.ones(pts.shape[0], dtype=bool)
    if avoid is not None:
        for row in avoid:
            free &= np.hypot(pts[:, 0] - row[0], pts[:, 1] - row[1]) >= separation
        if not free.any():
            free[:] = True
    picked: list[int] = []
    if keep is not None and keep.shape[0] and good is not None:
        # last cycle's targets obeyed the separation then: held, they need only be distinct
        ok = good[order].copy()
        for row in keep[:count]:
            d = np.hypot(pts[:, 0] - row[0], pts[:, 1] - row[1])
            d[~ok] = np.inf
            k = int(np.argmin(d))
            if d[k] <= hold:
                picked.append(k)
                ok &= _far(pts, k, 0.0)
    for sep in (separation, 0.5 * separation, 0.0):
        if len(picked) >= count:
            break
        alive = free.copy() if sep == separation else np.ones(pts.shape[0], dtype=bool)
        for k in picked:
            alive &= _far(pts, k, sep)
        while len(picked) < count:
            left = np.flatnonzero(alive)
            if left.size == 0:
                break
            k = int(left[0])
            picked.append(k)
            alive &= _far(pts, k, sep)
    while len(picked) < count:
        picked.append(picked[0])
    out: np.ndarray = pts[np.array(picked, dtype=np.int64)]
    return out


def attack_map(value: BallControlValue, opp_xy: np.ndarray, slack: float) -> np.ndarray:
    """S(i, j): the ball at cell (i, j) received by one of ours ``slack`` m away (module doc)."""
    g = value.grid
    if opp_xy.shape[0] == 0:
        return np.asarray(value.own, dtype=np.float64)
    dx = g.xs[:, None, None] - opp_xy[None, None, :, 0]
    dy = g.ys[None, :, None] - opp_xy[None, None, :, 1]
    e = np.sqrt((dx * dx + dy * dy).min(axis=2))
    s = e + slack
    p = np.divide(e, s, out=np.full_like(e, 0.5), where=s > 0.0)
    out: np.ndarray = p * value.own + (1.0 - p) * value.opp
    return out


def local_maxima(s: np.ndarray) -> np.ndarray:
    """Cells whose value no 8-neighbour exceeds (a plateau counts every cell), as a mask."""
    pad = np.pad(s, 1, mode="constant", constant_values=-np.inf)
    win = np.lib.stride_tricks.sliding_window_view(pad, (3, 3))
    out: np.ndarray = s >= win.max(axis=(2, 3))
    return out


def attack_targets(
    field: FieldSpec, value: BallControlValue, ball: Point, opp_xy: np.ndarray, count: int,
    params: CoordinationParams, keep: np.ndarray | None = None,
) -> np.ndarray:
    """``count`` attack targets (k, 2), best first: the local maxima of :func:`attack_map`
    within ``tolerance`` of its best first, then the best other cells, ``separation`` apart,
    none within ``ball_clearance`` of the ball; ``keep``: last cycle's attack targets, held
    while a cell near them stays within ``tolerance`` of the best (:func:`_thin`)."""
    if count <= 0:
        return np.empty((0, 2))
    g = value.grid
    s = attack_map(value, opp_xy, params.receive_slack)
    xy = np.stack(np.broadcast_arrays(g.xs[:, None], g.ys[None, :]), axis=-1).reshape(-1, 2)
    flat = s.reshape(-1)
    maxima = local_maxima(s).reshape(-1)
    far = np.hypot(xy[:, 0] - ball.x, xy[:, 1] - ball.y) >= params.ball_clearance
    hx, hy = field.half_length - params.margin, field.half_width - params.margin
    inside = (np.abs(xy[:, 0]) <= hx) & (np.abs(xy[:, 1]) <= hy)
    ok = far & inside
    if not ok.any():
        ok = np.ones_like(ok)
    good = ok & (flat >= flat[ok].max() - params.tolerance)
    # order: the good local maxima first, then the rest, each by score descending, ties by cell index
    order = np.lexsort((np.arange(flat.size), -flat, ~(maxima & good)))
    order = order[ok[order]]
    out: np.ndarray = _thin(xy, order, count, params.separation, keep, good, params.hold_radius)
    return out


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
    o = kicks.outcomes
    threat = kicks.targets.copy()
    shot = o == Outcome.GOAL_AGAINST.value
    threat[shot] = (b.x, b.y)  # a shot is covered between the ball and the goal
    usable = shot | (o == Outcome.FIELD.value)
    goal = np.array([-field.half_length, 0.0])
    cover = threat + params.cover_fraction * (goal - threat)
    hx, hy = field.half_length - params.margin, field.half_width - params.margin
    cover[:, 0] = np.clip(cover[:, 0], -hx, hx)
    cover[:, 1] = np.clip(cover[:, 1], -hy, hy)
    far = np.hypot(cover[:, 0] - b.x, cover[:, 1] - b.y) >= params.ball_clearance
    q = kicks.q_them
    first = usable & far
    if not first.any():
        first = usable if usable.any() else np.ones_like(usable)
    good = first & (q <= q[first].min() + params.tolerance)
    order = np.lexsort((np.arange(q.size), q, ~first))  # usable first, their best (lowest Q) first
    out: np.ndarray = _thin(cover, order, count, params.separation, keep, good, params.hold_radius, avoid)
    return out


def assignment_cost(
    robots_xy: np.ndarray, speeds: np.ndarray, targets: np.ndarray, previous: np.ndarray,
    params: CoordinationParams,
) -> np.ndarray:
    """Cost (n robots x m targets): seconds to walk there, minus ``hold_bonus`` for the target
    nearest the robot's previous one if within ``hold_radius`` of it (its slot continued;
    ``previous`` (n, 2), NaN: none; ties: the first target)."""
    d = np.hypot(robots_xy[:, None, 0] - targets[None, :, 0], robots_xy[:, None, 1] - targets[None, :, 1])
    cost: np.ndarray = d / speeds[:, None]
    if targets.shape[0] == 0:
        return cost
    held = np.hypot(previous[:, None, 0] - targets[None, :, 0], previous[:, None, 1] - targets[None, :, 1])
    rows = np.flatnonzero(~np.isnan(previous[:, 0]))
    if rows.size:
        j = np.argmin(held[rows], axis=1)
        close = held[rows, j] <= params.hold_radius
        cost[rows[close], j[close]] -= params.hold_bonus
    return cost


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
