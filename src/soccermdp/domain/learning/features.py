"""Features of the learned ball-control model: what the robots need to get to the ball.

Everything is in the frame of the team the prediction is for ("own", attacking +x),
vectorised over a batch of ``n`` instants; robots come as ``(n, R, 3)`` arrays of
``x, y, theta`` with NaN rows for robots not in play, goalies as ``(n, R)`` masks.

**Reach time** of a robot to a point ``b`` (seconds, :func:`reach_times`): walk to within
kicking reach at walking speed, turn towards the ball at the turn rate, and walk round
the ball to face the goal it attacks (the line-up, ``lineup`` s per radian: the kick zone's
centre distance ``0.17 m`` on a circle walked sideways at ``0.12 m/s`` is 1.42 s/rad, what
``mdp-aligned``'s 1.5 s/rad measured in logs).  A ball that rolls is raced to where it
stops (the engine's constant deceleration), so its speed enters through the rest point.

**Possession** features (:func:`possession_features`) are all *antisymmetric*: seen from
the other team (the same instant mirrored, teams swapped) every one changes sign, so a
logistic model without intercept gives exactly ``1 - p`` to the other side.  The first
is the paper's ``log(e / d)``: ``sigmoid(log(e / d)) = e / (d + e)``, so the paper's
control probability is the model with coefficients ``(1, 0, ..., 0)``.

**Kick** features (:func:`kick_features`): the ideal path's geometry (goal, own goal, out,
as MODEL.md decides them), the possession logit where the ball ends, and how much time
the goalie, the nearest other opponent and the nearest teammate have to get in the ball's
way (the ball's travel time to the point of the path nearest the robot minus the robot's
time to get there: positive means it can be there first).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.kernels import interp, kick_index
from soccermdp.domain.outcome import Outcome

#: Log-ratio features are clipped to +-this (p = sigmoid(30) = 1 - 1e-13 at the paper's d = 0).
LOG_CAP = 30.0
#: A team with no robot of a kind takes this long (s) to reach anything.
T_MAX = 60.0
#: Time differences and interception slacks are clipped to +-this (s).
SLACK_CAP = 10.0
#: A robot this close (m) to the point has no direction to it: it faces the way it already does.
SAME_POINT = 1e-9

POSSESSION_FEATURES: tuple[str, ...] = (
    "log_dist_ratio",  # log(e / d), the paper's race by distance (robots and goalies in play)
    "log_time_ratio",  # log(T_opp / T_own), fastest field players' reach times
    "time_diff",  # T_opp - T_own (s), same robots, clipped
    "log_goalie_ratio",  # log(G_opp / G_own), the goalies' reach times
    "log_second_ratio",  # log(T2_opp / T2_own), second-fastest field players
    "rest_x",  # where the ball stops along the attack axis, x / (L / 2)
)

KICK_FEATURES: tuple[str, ...] = (
    "goal",  # the ideal path crosses the opponents' goal mouth
    "own_goal",  # ... the own goal mouth
    "out",  # the ideal target lies off the field (and it is neither)
    "possession_logit",  # learned possession logit where the ball ends, robots as they are
    "goalie_slack",  # opponents' goalie: ball's travel time - its time to get in the way (s)
    "opponent_slack",  # the best other opponent, likewise
    "teammate_slack",  # the best teammate other than the kicker, likewise
    "distance",  # ideal kick distance (m)
    "goal_x_goalie",  # goal * goalie_slack: a shot the goalie can reach
    "goal_x_opponent",  # goal * opponent_slack
    "ball_x",  # where the kick is taken along the attack axis, x / (L / 2)
)


@dataclass(frozen=True, slots=True)
class BodyModel:
    """What the features assume about the robots and the ball (the default is BodySpec's NAO)."""

    #: Walking speed (m/s): BodySpec.max_forward.
    speed: float = 0.2
    #: Turn rate (rad/s): BodySpec.max_turn.
    turn_rate: float = 1.0
    #: Seconds per radian of walking round the ball to face the kick (see the module docstring).
    lineup: float = 1.42
    #: The ball is in kicking reach at this distance (m): the kick zone's centre.
    reach: float = 0.17
    #: A robot within this of the ball's path stops it (m): robot radius + ball radius.
    block: float = 0.1525
    #: The ball's rolling deceleration (m/s^2): BallSpec.deceleration.
    deceleration: float = 0.5
    #: Added to every reach time (s): nothing reaches the ball in no time.
    t_floor: float = 0.1

    def __post_init__(self) -> None:
        from soccermdp.errors import InputError

        for key in ("speed", "turn_rate", "deceleration", "t_floor"):
            v = getattr(self, key)
            if not math.isfinite(v) or v <= 0.0:
                raise InputError(f"body.{key}", f"must be a finite number > 0, got {v!r}")
        for key in ("lineup", "reach", "block"):
            v = getattr(self, key)
            if not math.isfinite(v) or v < 0.0:
                raise InputError(f"body.{key}", f"must be a finite number >= 0, got {v!r}")


def _wrap(a: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-pi, pi)."""
    out: np.ndarray = (a + math.pi) % (2.0 * math.pi) - math.pi
    return out


def rest_point(ball: np.ndarray, vel: np.ndarray, field: FieldSpec, body: BodyModel) -> np.ndarray:
    """(n, 2) where a ball at ``ball`` rolling with ``vel`` stops (v^2 / 2a on), clamped to the field."""
    speed = np.hypot(vel[:, 0], vel[:, 1])
    rest: np.ndarray = ball + vel * (speed / (2.0 * body.deceleration))[:, None]
    rest[:, 0] = np.clip(rest[:, 0], -field.half_length, field.half_length)
    rest[:, 1] = np.clip(rest[:, 1], -field.half_width, field.half_width)
    return rest


def reach_times(
    robots: np.ndarray, point: np.ndarray, attack_x: float, body: BodyModel
) -> tuple[np.ndarray, np.ndarray]:
    """(times, distances), each (n, R): every robot's reach time to ``point`` (n, 2) and its
    distance; NaN for robots not in play.  ``attack_x``: the x of the goal the robot's team
    attacks (the line-up faces its centre)."""
    dx = point[:, None, 0] - robots[:, :, 0]
    dy = point[:, None, 1] - robots[:, :, 1]
    dist = np.hypot(dx, dy)
    phi = np.where(dist < SAME_POINT, robots[:, :, 2], np.arctan2(dy, dx))
    turn = np.abs(_wrap(phi - robots[:, :, 2]))
    gx = attack_x - point[:, 0]
    gy = -point[:, 1]
    psi = np.arctan2(gy, gx)  # ball -> centre of the attacked goal
    # on the goal's centre: the way the team attacks (atan2(0, 0) = 0 for both teams would break
    # the symmetry between them)
    psi = np.where(np.hypot(gx, gy) < SAME_POINT, 0.0 if attack_x > 0 else math.pi, psi)
    line = np.abs(_wrap(phi - psi[:, None]))
    walk = np.maximum(dist - body.reach, 0.0) / body.speed
    t: np.ndarray = walk + turn / body.turn_rate + line * body.lineup + body.t_floor
    return t, dist


@njit(cache=True, inline="always")
def _wrap1(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@njit(cache=True, inline="always")
def _log_ratio1(num: float, den: float) -> float:
    """log(num / den) clipped to +-LOG_CAP; 0 when both are 0 or both infinite."""
    if (num == 0.0 and den == 0.0) or (math.isinf(num) and math.isinf(den)):
        return 0.0
    if den == 0.0 or math.isinf(num):
        return LOG_CAP
    if num == 0.0 or math.isinf(den):
        return -LOG_CAP
    return min(max(math.log(num) - math.log(den), -LOG_CAP), LOG_CAP)


@njit(cache=True, inline="always")
def _goal_bearing(px: float, py: float, attack_x: float) -> float:
    """Direction from (px, py) to the centre of the goal at x = ``attack_x``; on that centre,
    the way the team attacks (atan2(0, 0) = 0 for both teams would make the race depend on
    which team is called own)."""
    gx = attack_x - px
    gy = -py
    if math.hypot(gx, gy) < SAME_POINT:
        return 0.0 if attack_x > 0.0 else math.pi
    return math.atan2(gy, gx)


@njit(cache=True, inline="always")
def _race(
    px: float, py: float, robots: np.ndarray, goalie: np.ndarray, attack_x: float, speed: float,
    turn_rate: float, lineup: float, reach: float, t_floor: float,
) -> tuple[float, float, float, float]:
    """(nearest distance, fastest field player, second-fastest field player, fastest goalie)
    of one team (R, 3) to the point; inf / T_MAX where there is none."""
    d_min = math.inf
    t1 = math.inf
    t2 = math.inf
    tg = math.inf
    psi = _goal_bearing(px, py, attack_x)
    for r in range(robots.shape[0]):
        x = robots[r, 0]
        if math.isnan(x):
            continue
        dx = px - x
        dy = py - robots[r, 1]
        d = math.hypot(dx, dy)
        if d < d_min:
            d_min = d
        phi = math.atan2(dy, dx) if d >= SAME_POINT else robots[r, 2]
        t = (
            max(d - reach, 0.0) / speed
            + abs(_wrap1(phi - robots[r, 2])) / turn_rate
            + abs(_wrap1(phi - psi)) * lineup
            + t_floor
        )
        if goalie[r]:
            if t < tg:
                tg = t
        elif t < t1:
            t2 = t1
            t1 = t
        elif t < t2:
            t2 = t
    return d_min, min(t1, T_MAX), min(t2, T_MAX), min(tg, T_MAX)


@njit(cache=True, inline="always")
def _features_of(
    px: float, py: float, d: float, f_own: float, s_own: float, g_own: float, e: float, f_opp: float,
    s_opp: float, g_opp: float, hl: float, out: np.ndarray,
) -> None:
    out[0] = _log_ratio1(e, d)
    out[1] = _log_ratio1(f_opp, f_own)
    out[2] = min(max(f_opp - f_own, -SLACK_CAP), SLACK_CAP)
    out[3] = _log_ratio1(g_opp, g_own)
    out[4] = _log_ratio1(s_opp, s_own)
    out[5] = px / hl


@njit(cache=True)
def _possession_kernel(
    point: np.ndarray, own: np.ndarray, opp: np.ndarray, own_g: np.ndarray, opp_g: np.ndarray,
    which: np.ndarray, hl: float, speed: float, turn_rate: float, lineup: float, reach: float,
    t_floor: float,
) -> np.ndarray:
    """Features at ``point[k]`` with the robots of row ``which[k]`` of own/opp (m, R, 3)."""
    n = point.shape[0]
    out = np.empty((n, 6))
    for k in range(n):
        px = point[k, 0]
        py = point[k, 1]
        w = which[k]
        d, f_own, s_own, g_own = _race(
            px, py, own[w], own_g[w], hl, speed, turn_rate, lineup, reach, t_floor
        )
        e, f_opp, s_opp, g_opp = _race(
            px, py, opp[w], opp_g[w], -hl, speed, turn_rate, lineup, reach, t_floor
        )
        _features_of(px, py, d, f_own, s_own, g_own, e, f_opp, s_opp, g_opp, hl, out[k])
    return out


@njit(cache=True)
def _moved_kernel(
    px: float, py: float, cand: np.ndarray, me: int, bx: float, by: float, own: np.ndarray,
    opp: np.ndarray, own_g: np.ndarray, opp_g: np.ndarray, coef: np.ndarray, hl: float, speed: float,
    turn_rate: float, lineup: float, reach: float, t_floor: float,
) -> np.ndarray:
    """Possession logits at (px, py) with own robot ``me`` moved to each candidate (M, 2),
    facing the ball (bx, by) from there; the other robots' race is computed once."""
    mask = own_g.copy()
    rest = own.copy()
    rest[me, 0] = math.nan  # the others, without the moved robot
    d0, f0, s0, g0 = _race(px, py, rest, mask, hl, speed, turn_rate, lineup, reach, t_floor)
    e, f_opp, s_opp, g_opp = _race(px, py, opp, opp_g, -hl, speed, turn_rate, lineup, reach, t_floor)
    goalie = own_g[me]
    psi = _goal_bearing(px, py, hl)
    m = cand.shape[0]
    out = np.empty(m)
    f = np.empty(6)
    for k in range(m):
        cx = cand[k, 0]
        cy = cand[k, 1]
        dx = px - cx
        dy = py - cy
        dist = math.hypot(dx, dy)
        theta = math.atan2(by - cy, bx - cx)
        phi = math.atan2(dy, dx) if dist >= SAME_POINT else theta
        t = (
            max(dist - reach, 0.0) / speed
            + abs(_wrap1(phi - theta)) / turn_rate
            + abs(_wrap1(phi - psi)) * lineup
            + t_floor
        )
        d = min(d0, dist)
        f1, s1, g1 = f0, s0, g0
        if goalie:
            g1 = min(g0, t)
        elif t < f0:
            s1 = f0
            f1 = t
        elif t < s0:
            s1 = t
        _features_of(px, py, d, f1, s1, g1, e, f_opp, s_opp, g_opp, hl, f)
        z = 0.0
        for j in range(6):
            z += f[j] * coef[j]
        out[k] = z
    return out


def moved_logits(
    point: tuple[float, float], cand: np.ndarray, me: int, ball: tuple[float, float], own: np.ndarray,
    opp: np.ndarray, own_goalie: np.ndarray, opp_goalie: np.ndarray, coef: np.ndarray,
    field: FieldSpec, body: BodyModel,
) -> np.ndarray:
    """(M,) possession logits (coefficients ``coef``) at ``point`` with own robot ``me`` (a row of
    ``own`` (R, 3)) moved to each of ``cand`` (M, 2), facing ``ball`` from there (eq. 19's EVm)."""
    b = body
    out: np.ndarray = _moved_kernel(
        point[0], point[1], cand, me, ball[0], ball[1], own, opp, own_goalie, opp_goalie, coef,
        field.half_length, b.speed, b.turn_rate, b.lineup, b.reach, b.t_floor,
    )
    return out


def possession_features(
    point: np.ndarray,
    own: np.ndarray,
    opp: np.ndarray,
    own_goalie: np.ndarray,
    opp_goalie: np.ndarray,
    field: FieldSpec,
    body: BodyModel,
    which: np.ndarray | None = None,
) -> np.ndarray:
    """(n, len(POSSESSION_FEATURES)): the race to the ball resting at ``point`` (n, 2).

    The robots are (n, R, 3), or (m, R, 3) with ``which`` (n,) naming each point's row (a
    decision: m = 1, every point the same robots).  One compiled pass; :func:`reach_times`
    is the same arithmetic in numpy, for readers and tests.
    """
    b = body
    if which is None:
        which = np.arange(point.shape[0])
    out: np.ndarray = _possession_kernel(
        np.ascontiguousarray(point, dtype=np.float64), own, opp, own_goalie, opp_goalie, which,
        field.half_length, b.speed, b.turn_rate, b.lineup, b.reach, b.t_floor,
    )
    return out


@dataclass(frozen=True, eq=False)
class KickGeometry:
    """The ideal paths of ``n`` kicks (MODEL.md's rules, as ``kick_kernels.kick_values`` applies them).

    ``end``: where the path ends on the field: the target, the goal-line crossing of a
    goal or own goal, or the exit point of a kick that goes out.
    """

    target: np.ndarray  # (n, 2)
    end: np.ndarray  # (n, 2)
    goal: np.ndarray  # (n,) bool
    own_goal: np.ndarray  # (n,) bool
    out: np.ndarray  # (n,) bool
    kind: np.ndarray  # (n,) int64: the Outcome codes (as kick_kernels.kick_values gives them)


@njit(cache=True, inline="always")
def _geometry1(
    bx: float, by: float, angle: float, dist: float, hl: float, hw: float, hg: float
) -> tuple[float, float, float, float, int]:
    """(target x, y, end x, y, kind) of one ideal kick; kind an :class:`Outcome` code."""
    ux = math.cos(angle) * dist
    uy = math.sin(angle) * dist
    tx = bx + ux
    ty = by + uy
    kind = Outcome.FIELD
    t = 1.0
    if tx >= hl:
        th = (hl - bx) / ux if ux != 0.0 else 0.0
        if abs(by + th * uy) <= hg:
            kind = Outcome.GOAL_FOR
            t = th
    if kind == Outcome.FIELD and tx <= -hl:
        tl = (-hl - bx) / ux if ux != 0.0 else 0.0
        if abs(by + tl * uy) <= hg:
            kind = Outcome.GOAL_AGAINST
            t = tl
    if kind == Outcome.FIELD and (abs(tx) > hl or abs(ty) > hw):
        kind = Outcome.OUT
        # (a ball already off the field, moving along the line: t = 0, the end is the ball)
        if tx > hl:
            t = min(t, (hl - bx) / ux if ux != 0.0 else 0.0)
        elif tx < -hl:
            t = min(t, (-hl - bx) / ux if ux != 0.0 else 0.0)
        if ty > hw:
            t = min(t, (hw - by) / uy if uy != 0.0 else 0.0)
        elif ty < -hw:
            t = min(t, (-hw - by) / uy if uy != 0.0 else 0.0)
    t = min(max(t, 0.0), 1.0)
    return tx, ty, min(max(bx + t * ux, -hl), hl), min(max(by + t * uy, -hw), hw), kind


@njit(cache=True)
def _geometry_kernel(
    ball: np.ndarray, angle: np.ndarray, distance: np.ndarray, hl: float, hw: float, hg: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    n = ball.shape[0]
    target = np.empty((n, 2))
    end = np.empty((n, 2))
    kind = np.zeros(n, np.int64)
    for k in range(n):
        tx, ty, ex, ey, c = _geometry1(ball[k, 0], ball[k, 1], angle[k], distance[k], hl, hw, hg)
        target[k, 0] = tx
        target[k, 1] = ty
        end[k, 0] = ex
        end[k, 1] = ey
        kind[k] = c
    return target, end, kind


def kick_geometry(
    ball: np.ndarray, angle: np.ndarray, distance: np.ndarray, field: FieldSpec
) -> KickGeometry:
    """Where each ideal kick from ``ball`` (n, 2) at ``angle`` over ``distance`` goes."""
    target, end, kind = _geometry_kernel(
        np.ascontiguousarray(ball, dtype=np.float64), np.ascontiguousarray(angle, dtype=np.float64),
        np.ascontiguousarray(distance, dtype=np.float64), field.half_length, field.half_width,
        0.5 * field.goal_width,
    )
    return KickGeometry(
        target, end, kind == Outcome.GOAL_FOR, kind == Outcome.GOAL_AGAINST, kind == Outcome.OUT, kind
    )


def travel_time(s: np.ndarray, distance: np.ndarray, body: BodyModel) -> np.ndarray:
    """Seconds a ball kicked to roll ``distance`` m needs to cover ``s`` m of its path
    (constant deceleration; beyond its rest point: when it stops)."""
    a = body.deceleration
    v0 = np.sqrt(2.0 * a * distance)
    left = np.maximum(v0 * v0 - 2.0 * a * np.minimum(s, distance), 0.0)
    out: np.ndarray = (v0 - np.sqrt(left)) / a
    return out


@njit(cache=True, inline="always")
def _slack1(
    robots: np.ndarray, mask: np.ndarray, bx: float, by: float, ex: float, ey: float, dist: float,
    block: float, speed: float, deceleration: float,
) -> float:
    """The best slack of the masked robots (R, 3) for the path (bx, by) -> (ex, ey)."""
    px = ex - bx
    py = ey - by
    length = math.hypot(px, py)
    ux = px / length if length > 0.0 else 0.0
    uy = py / length if length > 0.0 else 0.0
    v0 = math.sqrt(2.0 * deceleration * dist)
    best = -math.inf
    for r in range(robots.shape[0]):
        x = robots[r, 0]
        if not mask[r] or math.isnan(x):
            continue
        rx = x - bx
        ry = robots[r, 1] - by
        s = min(max(rx * ux + ry * uy, 0.0), length)
        h = math.hypot(rx - s * ux, ry - s * uy)
        t_robot = max(h - block, 0.0) / speed
        left = max(v0 * v0 - 2.0 * deceleration * min(s, dist), 0.0)
        t_ball = (v0 - math.sqrt(left)) / deceleration
        if t_ball - t_robot > best:
            best = t_ball - t_robot
    return -SLACK_CAP if math.isinf(best) else min(max(best, -SLACK_CAP), SLACK_CAP)


@njit(cache=True)
def _slack_kernel(
    robots: np.ndarray, mask: np.ndarray, ball: np.ndarray, end: np.ndarray, distance: np.ndarray,
    which: np.ndarray, block: float, speed: float, deceleration: float,
) -> np.ndarray:
    n = ball.shape[0]
    out = np.empty(n)
    for k in range(n):
        out[k] = _slack1(
            robots[which[k]], mask[k], ball[k, 0], ball[k, 1], end[k, 0], end[k, 1], distance[k], block,
            speed, deceleration,
        )
    return out


def slack(
    robots: np.ndarray, mask: np.ndarray, ball: np.ndarray, end: np.ndarray, distance: np.ndarray,
    body: BodyModel, which: np.ndarray | None = None,
) -> np.ndarray:
    """Best slack (n,) of the masked robots for the path ball -> end: the ball's time to the
    path point nearest the robot (:func:`travel_time`) minus the robot's time to step into
    the path (within ``block`` of it); -SLACK_CAP when there is no such robot.  ``mask``
    (n, R); ``robots`` (n, R, 3), or (m, R, 3) with ``which`` (n,) naming each kick's row."""
    if which is None:
        which = np.arange(ball.shape[0])
    out: np.ndarray = _slack_kernel(
        robots, mask, np.ascontiguousarray(ball, dtype=np.float64), end,
        np.ascontiguousarray(distance, dtype=np.float64), which, body.block, body.speed, body.deceleration,
    )
    return out


def kick_features(
    ball: np.ndarray,
    angle: np.ndarray,
    distance: np.ndarray,
    kicker: np.ndarray,
    own: np.ndarray,
    opp: np.ndarray,
    own_goalie: np.ndarray,
    opp_goalie: np.ndarray,
    possession_logit: np.ndarray,
    geometry: KickGeometry,
    field: FieldSpec,
    body: BodyModel,
    which: np.ndarray | None = None,
) -> np.ndarray:
    """(n, len(KICK_FEATURES)) of kicks taken by the own team.

    ``kicker``: (n,) the kicker's row in ``own`` (left out of the teammates' slack; -1: none);
    ``possession_logit``: (n,) the possession model's logit where each ball ends
    (``geometry.end``, the ball at rest there).  Robots and goalie masks (n, R, ...), or
    (m, R, ...) with ``which`` as in :func:`possession_features`.
    """
    g = geometry
    n = ball.shape[0]
    if which is None:
        which = np.arange(n)
    og, pg = own_goalie[which], opp_goalie[which]
    mates = np.arange(own.shape[1])[None, :] != kicker[:, None]
    gs = slack(opp, pg, ball, g.end, distance, body, which)
    os_ = slack(opp, ~pg, ball, g.end, distance, body, which)
    ts = slack(own, mates, ball, g.end, distance, body, which)
    del og
    goal = g.goal.astype(np.float64)
    out = np.empty((n, len(KICK_FEATURES)))
    out[:, 0] = goal
    out[:, 1] = g.own_goal
    out[:, 2] = g.out
    out[:, 3] = np.clip(possession_logit, -LOG_CAP, LOG_CAP)
    out[:, 4] = gs
    out[:, 5] = os_
    out[:, 6] = ts
    out[:, 7] = distance
    out[:, 8] = goal * gs
    out[:, 9] = goal * os_
    out[:, 10] = ball[:, 0] / field.half_length
    return out


@njit(cache=True)
def kick_table_kernel(
    bx: float,
    by: float,
    angles: np.ndarray,
    dists: np.ndarray,
    own: np.ndarray,
    own_g: np.ndarray,
    opp: np.ndarray,
    opp_g: np.ndarray,
    kicker: int,
    wp: np.ndarray,
    wk: np.ndarray,
    bk: np.ndarray,
    v0: np.ndarray,
    v1: np.ndarray,
    x0: float,
    y0: float,
    dx: float,
    dy: float,
    hl: float,
    hw: float,
    hg: float,
    body: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every kick of the set from (bx, by) for the team ``own`` (its frame), in one pass:
    (targets (n, 2), outcome probabilities (n, 4), Q for the kicking team, kind (n,)).

    The same arithmetic as :func:`kick_geometry`, :func:`possession_features`,
    :func:`kick_features` and the model's softmax, one kick at a time (kick ``a * ns + s``);
    Q = P(GOAL) + P(OUT) V_out + P(KEPT) V(end, 0) + P(LOST) V(end, 1), V_out = -1 into
    the own goal, else V(end, 1).  ``body``: speed, turn rate, line-up, reach, t_floor,
    block, deceleration.
    """
    speed, turn_rate, lineup, reach, t_floor, block, decel = (
        body[0], body[1], body[2], body[3], body[4], body[5], body[6]
    )
    na = angles.shape[0]
    ns = dists.shape[0]
    n = na * ns
    nr = own.shape[0]
    mates = np.ones(nr, np.bool_)
    if 0 <= kicker < nr:
        mates[kicker] = False
    not_pg = ~opp_g
    targets = np.empty((n, 2))
    probs = np.empty((n, 4))
    q = np.empty(n)
    kind = np.empty(n, np.int64)
    fp = np.empty(6)
    x = np.empty(11)
    z = np.empty(4)
    for a in range(na):
        for si in range(ns):
            k = kick_index(a, si, ns)
            dist = dists[si]
            tx, ty, ex, ey, c = _geometry1(bx, by, angles[a], dist, hl, hw, hg)
            targets[k, 0] = tx
            targets[k, 1] = ty
            kind[k] = c
            d, f_own, s_own, g_own = _race(ex, ey, own, own_g, hl, speed, turn_rate, lineup, reach, t_floor)
            e, f_opp, s_opp, g_opp = _race(ex, ey, opp, opp_g, -hl, speed, turn_rate, lineup, reach, t_floor)
            _features_of(ex, ey, d, f_own, s_own, g_own, e, f_opp, s_opp, g_opp, hl, fp)
            lp = 0.0
            for j in range(6):
                lp += fp[j] * wp[j]
            gs = _slack1(opp, opp_g, bx, by, ex, ey, dist, block, speed, decel)
            os_ = _slack1(opp, not_pg, bx, by, ex, ey, dist, block, speed, decel)
            ts = _slack1(own, mates, bx, by, ex, ey, dist, block, speed, decel)
            goal = 1.0 if c == Outcome.GOAL_FOR else 0.0
            x[0] = goal
            x[1] = 1.0 if c == Outcome.GOAL_AGAINST else 0.0
            x[2] = 1.0 if c == Outcome.OUT else 0.0
            x[3] = min(max(lp, -LOG_CAP), LOG_CAP)
            x[4] = gs
            x[5] = os_
            x[6] = ts
            x[7] = dist
            x[8] = goal * gs
            x[9] = goal * os_
            x[10] = bx / hl
            top = -math.inf
            for o in range(4):
                acc = 0.0
                for j in range(11):
                    acc += x[j] * wk[o, j]
                z[o] = acc + bk[o]
                if z[o] > top:
                    top = z[o]
            total = 0.0
            for o in range(4):
                z[o] = math.exp(z[o] - top)
                total += z[o]
            for o in range(4):
                probs[k, o] = z[o] / total
            va = interp(v0, x0, y0, dx, dy, ex, ey)
            vb = interp(v1, x0, y0, dx, dy, ex, ey)
            v_out = -1.0 if c == -1 else vb
            q[k] = probs[k, 0] + probs[k, 3] * v_out + probs[k, 1] * va + probs[k, 2] * vb
    return targets, probs, q, kind
