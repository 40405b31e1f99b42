"""A magma-like team (after magmaOffenburg's RoboCup 3D soccer simulation agent, magmaRelease).

What it is after: magmaOffenburg's public release (github.com/magmaOffenburg/magmaRelease,
commit 98aedca3, 2023-07-22), the Java agent ``magmaagent/src/main/java/magma/agent/``: the
decision makers ``decision/decisionmaker/impl/SoccerDecisionMaker.java`` /
``GoalieDecisionMaker.java``, the behaviours they call (``decision/behavior/complex/misc/
Attack.java``, ``walk/PassivePositioning.java``, ``goalie/GoaliePositioning.java``,
``base/KeepEstimator.java``), the thought model (``model/thoughtmodel/impl/
RoboCupThoughtModel.java``, ``DistanceToBallComparator.java``, ``IFOCalculator.java``,
``KickPositionProfiler.java``, ``KickPositionProfilerGoal.java``) and the team strategy
(``model/thoughtmodel/strategy/impl/``: ``RoleManager.java``, ``strategies/
ReactToGameStateStrategy.java`` (the default), the roles in ``roles/``).  Every robot runs the
same code on its own world model:

* **Who attacks** (``isClosestToBall``, ``DistanceToBallComparator``): among the field players
  (the goalie too when the ball is in our "critical area") and me, the least of: distance to the
  ball (its position 3 s ahead when it rolls) + 2 m x a fuzzy 0..1 of the angle between "to the
  ball" and "to their goal" (30 deg .. 150 deg: the ball behind the player) - 0.1 m for me.
* **The attacker** (``Attack``): near their goal with the ball at its feet and facing between
  the posts it walks through the ball (``shouldWeRunIntoGoal``: a dribble); otherwise it kicks at
  the intended kick position (``KickPositionProfilerGoal``): at our kick-off back to (-5, -2);
  from an angle of more than 80 deg to their goal centre at 2 m in front of it; within 9 m of their
  goal through the goal centre to 3 m behind it; else at the best of the points on 36 rays
  (-90 .. 85 deg, 5 deg apart) 1 .. 15 m out, 1 m apart (the rays stop at an opponent within 0.5 m
  or where they leave the field less 2 m, unless they cross the goal mouth going forward; a point
  nearer an opponent than one of ours is skipped), rated own-player + opponent + distance + goal
  utilities (:func:`ray_utility`).
* **The others** (``RoleManager``, ``ReactToGameStateStrategy``): ten roles, each with a target and
  a priority (base + ``getExtraPriority``), sorted by priority; each role in turn goes to the
  nearest robot left (the attacker and the goalie take no role): ball acceptor (8, 6 m ahead of
  the ball), the defender (7) and the defensive midfielder (6) as man-to-man markers of the upper /
  lower half, the wing (5, 12 m ahead), left / right ball guards (4), left / right support guards
  (2), centre ball guard (1) and centre support guard (3), the guards on the line from our goal to
  the ball (see the role functions).  During our kick-off the others stand.
* **Goalie** (``GoalieDecisionMaker``, ``GoaliePositioning``): attacks (as above) when the ball is
  in the critical area and it is the nearest by the comparator; else stands on the segment from the
  goal centre towards the ball (goal half width - 0.3 m out, the x of that halved, + 0.2 m), towards
  where the ball will cross the goal line when a goal is possible (``KeepEstimator``).

Scaling: magma's field is 30 x 20 m (``RCServerMetaModelV66``; goal 2.1 m, penalty area 1.8 x
3.9 m from V63/V64).  Everything is computed in magma's coordinates (our x times 30 / L, y times
20 / W: one factor on our presets, 1/0.2 on spl2009, 1/0.3 on spl2020 / spl2023) and the targets
are turned back; the goal half width is ours in those units.  Their robots walk about 0.7-0.9
m/s on 30 m, ours 0.2 m/s on 9 m (0.67 magma m/s): times are kept.

*Simplified / ours:* the executing behaviours are the shared ones (the kick deciders,
``WalkToPosition`` with obstacle avoidance, the dives): approach-and-kick at the intended kick
position with a kick as long as its distance (within the preset's kicks), go-to facing the ball
for the role targets; the ball's future is a straight roll at our carpet's deceleration; no
ball search (the remembered ball), no pass mode / free kicks / corner kicks (our referee has none),
no lying robots, no goalie dives; the interception point of a rolling ball is the ball.  Ours, not
theirs: the attacker keeps its last ray point while the ball stays within 1 magma m and that
point's utility is within :attr:`MagmaBrain.keep_pass` of the best (under our perception noise the
best ray point jumped from think to think).  docs/teams.md has the whole account.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import (
    STAND,
    Annotation,
    BodySpec,
    KickCandidate,
    Perception,
    RobotCommand,
    SeenRobot,
)
from soccermdp.domain.skills.goalie import GOALIE_WALK
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.skills.motion import to_body
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.squad import face_ball_at, on_field
from soccermdp.domain.teams.striker import ideal_target

#: magma's field (``RCServerMetaModelV66``): half length, half width (m).
HL = 15.0
HW = 10.0
#: ``RCServerMetaModelV63``: penalty area depth (``penaltyWidth``) and ``penaltyHalfLength``
#: (V64: half its 3.9 m width + the goal half width 1.05).
PENALTY_DEPTH = 1.8
PENALTY_HALF = 3.0
MAGMA_GOAL_HALF = 1.05
BIG = float(np.finfo(np.float64).max)
#: ``MovableObject.isMoving``: speed above 0.01 m a cycle of 20 ms (m/s)
MOVING = 0.5


@dataclass(frozen=True, slots=True)
class Scale:
    """Ours to magma's: x and y factors (magma metres per our metre) and our goal half width there."""

    x: float
    y: float
    goal: float

    def to_magma(self, p: Point) -> Point:
        return Point(p.x * self.x, p.y * self.y)

    def to_ours(self, p: Point) -> Point:
        return Point(p.x / self.x, p.y / self.y)


def scale(field: FieldSpec) -> Scale:
    sx, sy = 2.0 * HL / field.length, 2.0 * HW / field.width
    return Scale(sx, sy, 0.5 * field.goal_width * sy)


# ------------------------------------------------------------------ small geometry (Geometry.java)


def fuzzy(x0: float, x1: float, ascending: bool, x: float) -> float:
    """``getLinearFuzzyValue``: 0 .. 1 linear between x0 and x1 (1 .. 0 if not ascending)."""
    lo, hi = min(x0, x1), max(x0, x1)
    t = 0.0 if x <= lo else 1.0 if x >= hi else (x - lo) / (hi - lo)
    return t if ascending else 1.0 - t


def on_line_end(start: Point, end: Point, d: float) -> Point:
    """``getPointOnLineAbsoluteEnd``: from ``end`` towards ``start`` by ``d``."""
    vx, vy = start.x - end.x, start.y - end.y
    n = math.hypot(vx, vy)
    if n < 0.001:
        return end
    return Point(end.x + vx / n * d, end.y + vy / n * d)


def on_orthogonal(start: Point, end: Point, d_end: float, d_left: float) -> Point:
    """``getPointOnOrthogonal2D``: :func:`on_line_end`, then ``d_left`` along (u.y, -u.x), u = end->start."""
    vx, vy = start.x - end.x, start.y - end.y
    n = math.hypot(vx, vy)
    if n < 0.001:
        return end
    p = on_line_end(start, end, d_end)
    ux, uy = vx / n, vy / n
    return Point(p.x + uy * d_left, p.y - ux * d_left)


def line_distance(a: Point, b: Point, p: Point) -> float:
    """``getDistanceToLine``: ``p`` from the infinite line a-b (0 for a degenerate line)."""
    length = math.hypot(b.x - a.x, b.y - a.y)
    if length < 0.0001:
        return 0.0
    return abs((b.y - a.y) * p.x - (b.x - a.x) * p.y + b.x * a.y - b.y * a.x) / length


def limit_abs(v: float, m: float) -> float:
    return min(max(v, -m), m)


def angle_deg(a: Point, b: Point) -> float:
    return math.degrees(math.atan2(b.y - a.y, b.x - a.x))


# ------------------------------------------------------------------ who attacks


def behind_ball_penalty(player: Point, ball: Point, kickoff: bool) -> float:
    """``getBallBehindPlayerPenalty``: 2 m x fuzzy(30, 150) of the angle "to ball" - "to their goal"."""
    if kickoff:
        return 0.0
    to_goal = math.atan2(-player.y, HL - player.x)
    to_ball = math.atan2(ball.y - player.y, ball.x - player.x)
    delta = abs(math.degrees(wrap_angle(to_ball - to_goal)))
    return fuzzy(30.0, 150.0, True, delta) * 2.0


def attack_distance(player: Point, ball: Point, me: bool, kickoff: bool) -> float:
    """``DistanceToBallComparator.getDistance`` (no lying robots): magma units."""
    return player.distance_to(ball) + behind_ball_penalty(player, ball, kickoff) - (0.1 if me else 0.0)


def in_critical_area(p: Point, goal_half: float) -> bool:
    """``isInCriticalArea``: x < -15 + 2 x 1.8 - 0.3, |y| < 3.0 + 2 x goal half width - 0.3."""
    return p.x < -HL + PENALTY_DEPTH * 2 - 0.3 and abs(p.y) < PENALTY_HALF + goal_half * 2 - 0.3


def closest(candidates: list[tuple[int, Point]], me: int, ball: Point, kickoff: bool) -> int:
    """``getClosestOwnPlayerAtBall``: the least :func:`attack_distance` (the first of equals, in
    the order given: team-mates by number, me last)."""
    best, who = math.inf, me
    for n, p in candidates:
        d = attack_distance(p, ball, n == me, kickoff)
        if d < best:
            best, who = d, n
    return who


# ------------------------------------------------------------------ the kick target


def ray_points(max_distance: float) -> FloatArray:
    """(36, k, 2) offsets of the ray search: angles -90 .. 85 deg, distances 1 .. < max, 1 m apart."""
    angles = np.radians(np.arange(-90, 90, 5, dtype=np.float64))
    dist = np.arange(1.0, max_distance, 1.0)
    out: FloatArray = np.stack(
        [np.cos(angles)[:, None] * dist[None, :], np.sin(angles)[:, None] * dist[None, :]], axis=2
    )
    return out


def _nearest(pts: FloatArray, robots: FloatArray) -> FloatArray:
    if robots.shape[0] == 0:
        return np.full(pts.shape[:-1], np.finfo(np.float64).max)
    d = np.hypot(pts[..., None, 0] - robots[:, 0], pts[..., None, 1] - robots[:, 1])
    out: FloatArray = d.min(axis=-1)
    return out


def nearest1(x: float, y: float, robots: FloatArray) -> float:
    """The distance from (x, y) to the nearest row of ``robots`` (float max if none): one point."""
    best = BIG
    for rx, ry in robots.tolist():
        best = min(best, math.hypot(x - rx, y - ry))
    return best


def ray_utility(pos: FloatArray, ball: Point, own_d: FloatArray, opp_d: FloatArray) -> FloatArray:
    """``KickPositionProfilerGoal.estimateUtility`` away from their goal (ball 9 m or more from it):
    own-player + opponent + distance + goal utility at each point of ``pos`` (..., 2)."""
    own = np.where(own_d > 3.0, -10.0, np.where(own_d < 1.0, 3.0, 3.0 - own_d + 1.0))
    opp = np.where(opp_d > 5.0, 0.0, -(5.0 - opp_d))
    dist = np.hypot(pos[..., 0] - ball.x, pos[..., 1] - ball.y)
    dist_u = np.where(dist < 1.0 + HL / 4.0, -5.0, dist / HL)
    tx, ty = HL, 0.0
    if ball.x < -4.0:  # in defence: towards a side, 14 m ahead
        if ball.y < -0.2:
            tx, ty = ball.x + 14.0, -(HW - 5.0)
        elif ball.y > 0.2:
            tx, ty = ball.x + 14.0, HW - 5.0
    goal_u = (HL - np.hypot(tx - pos[..., 0], ty - pos[..., 1])) * 0.8
    out: FloatArray = own + opp + dist_u + goal_u
    return out


def ray_search(
    ball: Point, own: FloatArray, opps: FloatArray, max_distance: float, goal_half: float
) -> Point | None:
    """``KickPositionProfiler.doEstimate``: the best point of the rays (the first of equals, as the
    ``TreeSet`` keeps), None if there is none.  ``own`` includes me."""
    pts = ray_points(max_distance) + np.array([ball.x, ball.y])
    if pts.shape[1] == 0:
        return None
    opp_d = _nearest(pts, opps)
    own_d = _nearest(pts, own)
    blocked = np.cumsum(opp_d < 0.5, axis=1) > 0  # the point and all further on the ray
    border = 2.0
    inside = (np.abs(pts[..., 0]) <= HL - border) & (np.abs(pts[..., 1]) <= HW - border)
    ball_inside = abs(ball.x) <= HL - border and abs(ball.y) <= HW - border
    # outside: kept if the line ball->point meets their goal line within the mouth (0.1 m in),
    # going forward; else skipped (ball outside too) or the rest of the ray dropped
    dx = pts[..., 0] - ball.x
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (HL - ball.x) / dx
        yi = ball.y + t * (pts[..., 1] - ball.y)
    mouth = (np.abs(dx) > 1e-12) & (np.abs(yi) < goal_half - 0.1) & (pts[..., 0] >= ball.x)
    leaves = ~inside & ~mouth
    if ball_inside:
        stopped = np.cumsum(leaves, axis=1) > 0
        ok = ~blocked & ~stopped
    else:
        ok = ~blocked & ~leaves
    ok &= ~(opp_d < own_d)
    if not ok.any():
        return None
    u = np.where(ok, ray_utility(pts, ball, own_d, opp_d), -np.inf)
    k = int(np.argmax(u))
    i, j = divmod(k, pts.shape[1])
    return Point(float(pts[i, j, 0]), float(pts[i, j, 1]))


def point_utility(p: Point, ball: Point, own: FloatArray, opps: FloatArray) -> float:
    """:func:`ray_utility` at one point, -inf where the ray search would not keep it (an opponent
    within 0.5 m, or nearer than our nearest)."""
    q = np.array([[p.x, p.y]])
    opp_d = _nearest(q, opps)
    own_d = _nearest(q, own)
    if opp_d[0] < 0.5 or opp_d[0] < own_d[0]:
        return -math.inf
    return float(ray_utility(q, ball, own_d, opp_d)[0])


def ray_best(
    ball: Point, own: FloatArray, opps: FloatArray, max_distance: float, goal_half: float
) -> tuple[Point, float] | None:
    """:func:`ray_search` with the best point's utility."""
    best = ray_search(ball, own, opps, max_distance, goal_half)
    if best is None:
        return None
    return best, point_utility(best, ball, own, opps)


def kick_target(
    ball: Point,
    me: Point,
    own: FloatArray,
    opps: FloatArray,
    kickoff: bool,
    goal_half: float,
    last: Point | None = None,
    keep: float = 0.0,
) -> tuple[Point, str]:
    """``KickPositionProfilerGoal.evaluatePositions``: the intended kick position and its kind."""
    goal = Point(HL, 0.0)
    a = angle_deg(ball, goal)
    if a > 80.0 or a < -80.0:
        return Point(HL - 2.0, 0.0), "cross"
    if kickoff:
        return Point(-5.0, -2.0), "kickoff"
    d = ball.distance_to(goal)
    if d < 9.0:
        return on_line_end(goal, ball, d + 3.0), "shoot"
    near = nearest1(me.x, me.y, opps)
    max_d = 16.0 / 2.0 if near < 1.5 else 16.0
    found = ray_best(ball, own, opps, max_d, goal_half)
    if found is None:
        return on_line_end(goal, ball, 1.0), "forward"
    best, u = found
    # ours: the last pass point stays while it is within ``keep`` of the best (see MagmaBrain)
    if last is not None and keep > 0.0 and point_utility(last, ball, own, opps) >= u - keep:
        return last, "pass"
    return best, "pass"


def run_into_goal(ball: Point, me: Pose, in_reach: bool, goal_half: float) -> bool:
    """``shouldWeRunIntoGoal``: the ball near their goal between the posts, at my feet, and I
    face the goal."""
    g = goal_half - 0.05
    if not (ball.x > HL - 2.0 and -g < ball.y < g and in_reach):
        return False
    view = math.degrees(me.theta)
    if ball.x > HL - 0.3:
        limit = 80.0 - abs(ball.y) / g * 80.0
        return (-limit < view < 80.0) if ball.y < 0 else (-80.0 < view < limit)
    upper = angle_deg(ball, Point(HL, g))
    lower = angle_deg(ball, Point(HL, -g))
    return upper > view > lower


# ------------------------------------------------------------------ the roles


def avoid_penalty_area(t: Point, goal_half: float) -> Point:
    """``Role.avoidPenaltyArea``: a target in front of our penalty area moves to 0.3 m before its line."""
    line_y = PENALTY_HALF + goal_half + 0.3
    line_x = -HL + PENALTY_DEPTH + 0.3
    if abs(t.y) < line_y and t.x < line_x:
        return Point(line_x, t.y)
    return t


def extra_priority(target: Point, ball: Point) -> float:
    """``Role.getExtraPriority``: 1 - |y| / half width of the target in their frame: it turns the
    target + (2 x 15, 0) by minus the angle of the ball seen from our goal (their translation is
    applied twice: the line measured from lies 15 m behind our goal)."""
    alpha = math.atan2(ball.y, ball.x + HL)
    px, py = target.x + 2.0 * HL, target.y
    y = -math.sin(alpha) * px + math.cos(alpha) * py
    return 1.0 - abs(y) / HW


def defender(ball: Point) -> Point:
    """``Defender``: y a third of the ball's (|y| <= 3.4), x 0.3 of the ball's x-distance from our goal."""
    x = min(max(-HL + 0.3 * abs(-HL - ball.x), -HL), -HL + 5.0)
    return Point(x, limit_abs(ball.y / 3.0, 3.4))


def defensive_midfielder(ball: Point) -> Point:
    """``DefensiveMidfielder``: halfway between our goal and the ball (x <= 0), 1 m right of it (|y| <= 4)."""
    x = min(max((-HL + ball.x) / 2.0, -HL), 0.0)
    return Point(x, limit_abs(ball.y - 1.0, HW - 6.0))


def wing(ball: Point) -> Point:
    """``Wing`` (x offset 12): 12 m ahead (14 in deep defence), 4 / 2 / 0 m out to the ball's side."""
    x = ball.x + 12.0
    if ball.x < -4.0:
        x += 2.0
        v = 4.0
    elif ball.x < 2.0:
        v = 2.0
    else:
        v = 0.0
    y = -v if ball.y < -0.2 else v if ball.y > 0.2 else 0.0
    return Point(min(max(x, -1.5), HL - 2.8), y)


def ball_acceptor(ball: Point, future: Point) -> Point:
    """``BallAcceptor`` (x offset 6, y limit 6, no y offset): 6 m ahead of the ball."""
    off_x = max(6.0, abs(ball.x - future.x))
    off_y = min(-0.0, abs(ball.y - future.y)) if ball.y > 0 else max(0.0, abs(ball.y - future.y))
    x = min(max(ball.x + off_x, (-HL + 1.8) / 2.0), HL - 4.0)
    y = future.y + off_y
    limit = 6.0
    if ball.x < -9.6:  # deep defence: out to a side
        nx = min(ball.x + off_x - 1.0, x)
        ny = HW - 4.2
        limit = 10.0
        if ball.y < -0.2:
            x, y = nx, -ny
        elif ball.y > 0.2:
            x, y = nx, ny
    if x > HL - 6.0:  # out of our way to their goal
        limit = 5.0
        y += 1.3 if ball.y > 0 else -1.3
    return Point(x, limit_abs(y, limit))


def ball_guard(kind: str, x_offset: float, future: Point, my_goal_distance: float) -> Point:
    """``Ballguard``: on the line from our goal to the ball ``x_offset`` from the ball (half the
    ball's goal distance if it is nearer our goal than I am), 1.3 m (2 m for back guards) to the
    side (``kind``: left -, centre, right + 0.2 m)."""
    goal = Point(-HL, 0.0)
    y_off = 2.0 if x_offset > 4.0 else 1.3
    off = x_offset
    d = future.distance_to(goal)
    if d < my_goal_distance:
        off = d / 2.0
    if kind == "left":
        p = on_orthogonal(goal, future, off, -y_off)
    elif kind == "right":
        p = on_orthogonal(goal, future, off, y_off + 0.2)
    else:
        p = on_line_end(goal, future, off)
    return Point(min(max(p.x, -HL), HL - 3.0), limit_abs(p.y, HW - 0.5))


def _area(upper: bool) -> FloatArray:
    """The grid of :func:`react_area` round x = 0: x -2 .. 2, y 0 .. 5 (upper) or -5 .. 0, 1 m apart,
    x-major as their loops."""
    xs = -2.0 + np.arange(5.0)
    ys = np.arange(0.0, HW / 2.0 + 0.5) if upper else -HW / 2.0 + np.arange(0.0, HW / 2.0 + 0.5)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    out: FloatArray = np.stack([gx.ravel(), gy.ravel()], axis=1)
    return out


_AREA_UPPER = _area(True)
_AREA_LOWER = _area(False)


def react_area(ball: Point, upper: bool, players: FloatArray) -> Point:
    """``ReactToGameState`` offensive positioning: the cell of a 1 m grid round x = (ball + 15) / 2
    (+-2 m), over the upper / lower quarter of the width, farthest from every robot seen."""
    tx = (ball.x + HL) / 2.0
    pts = (_AREA_UPPER if upper else _AREA_LOWER) + np.array([tx, 0.0])
    if players.shape[0] == 0:
        return Point(float(pts[0, 0]), float(pts[0, 1]))
    u = _nearest(pts, players)
    k = int(np.argmax(u))
    return Point(float(pts[k, 0]), float(pts[k, 1]))


def marker(
    default: Point, upper: bool, mates: FloatArray, opps: FloatArray, ball: Point, goal_half: float
) -> tuple[Point, bool]:
    """``ManToManMarker``: the opponent nearest our goal in our half-and-a-metre, upper (y >= 0) or
    lower, that no team-mate marks (within 2 m of it and nearer our goal), is covered 1.5 m from it
    on its line to our goal; (the default role's target, False) if there is none."""
    goal = Point(-HL, 0.0)
    best, who = math.inf, None
    for ox, oy in opps.tolist():
        o = Point(ox, oy)
        if not (-HL <= ox <= 1.0 and ((0.0 <= oy <= HW) if upper else (-HW <= oy <= 0.0))):
            continue
        dg = o.distance_to(goal)
        if any(
            math.hypot(mx - ox, my - oy) < 2.0 and math.hypot(mx + HL, my) < dg for mx, my in mates.tolist()
        ):
            continue
        if dg < best:
            best, who = dg, o
    if who is None:
        return default, False
    p = on_line_end(goal, who, 1.5)
    if p.distance_to(goal) < 1.0:
        p = on_line_end(who, goal, 1.0)
    if abs(p.y) < PENALTY_HALF + goal_half and p.x < -HL + PENALTY_DEPTH:  # in the penalty area
        a = abs(angle_deg(goal, ball))
        off = fuzzy(0.0, 60.0, False, a) * 0.7
        if ball.y > 0:
            off = -off
        p = on_orthogonal(ball, goal, 2.0, off)
        if abs(p.x) > HL - 0.3:
            p = Point(-(HL - 0.3), p.y)
    return p, True


def open_space(default: Point, ball: Point, opps: FloatArray) -> tuple[Point, bool]:
    """``OpenSpaceSeeker``: an opponent nearer the target than the ball within 0.5 m of the line
    target-ball moves the target 1 .. 3 m sideways, to the least "distance to their goal - nearest
    opponent"."""
    d_ball = default.distance_to(ball)
    rows = opps.tolist()
    in_way = any(
        d_ball > math.hypot(default.x - ox, default.y - oy)
        and line_distance(default, ball, Point(ox, oy)) < 0.5
        for ox, oy in rows
    )
    if not in_way:
        return default, False
    best, out = math.inf, default
    for i in range(1, 4):
        for s in (1.0, -1.0):
            q = Point(default.x, limit_abs(default.y + s * i, HW))
            near = min(math.hypot(q.x - ox, q.y - oy) for ox, oy in rows)
            u = math.hypot(q.x - HL, q.y) - near
            if u < best:
                best, out = u, q
    return out, True


@dataclass(frozen=True, slots=True)
class RoleTarget:
    name: str
    target: Point
    priority: float
    mode: str


#: ``ReactToGameStateStrategy``'s roles in its order: (name, base priority).
ROLES = (
    ("BallAcceptor", 8.0),
    ("Defender", 7.0),
    ("DefensiveMidfielder", 6.0),
    ("Wing", 5.0),
    ("LeftBallguard", 4.0),
    ("RightBallguard", 4.0),
    ("LeftSupportguard", 2.0),
    ("RightSupportguard", 2.0),
    ("CenterBallguard", 1.0),
    ("CenterSupportguard", 3.0),
)
#: the guards: (kind, x ball offset, upper half for ReactToGameState)
GUARDS = {
    "LeftBallguard": ("left", 1.5, False),
    "RightBallguard": ("right", 1.5, True),
    "LeftSupportguard": ("left", 5.0, False),
    "RightSupportguard": ("right", 5.0, True),
    "CenterBallguard": ("centre", 2.3, False),
    "CenterSupportguard": ("centre", 3.5, True),
}


@dataclass(frozen=True, slots=True)
class Scene:
    """One robot's world in magma units: the ball now and 2 s ahead, me, the others."""

    ball: Point
    future: Point
    me: Point
    mates: FloatArray  # field players of ours seen (not me, not the goalie)
    opps: FloatArray
    players: FloatArray  # every other robot seen, both teams (``getVisiblePlayers``)
    much_closer: bool  # ``areWeMuchCloserToBallThanOpponent``
    hold: bool  # 10 s after their kick-off with the ball in their half: the guards stay
    goal_half: float


def role_targets(s: Scene) -> list[RoleTarget]:
    """Every role's target (``update``: position, then ``avoidGoal``) and priority, in role order."""
    goal = Point(-HL, 0.0)
    out: list[RoleTarget] = []
    areas: dict[bool, Point] = {}  # the two react areas (they depend on the half only)
    for name, base in ROLES:
        mode = name
        if name == "BallAcceptor":
            t, moved = open_space(ball_acceptor(s.ball, s.future), s.ball, s.opps)
            t = avoid_penalty_area(t, s.goal_half)
        elif name == "Wing":
            t, moved = open_space(wing(s.ball), s.ball, s.opps)
            t = avoid_penalty_area(t, s.goal_half)
        elif name == "Defender":
            t, moved = marker(defender(s.ball), True, s.mates, s.opps, s.ball, s.goal_half)
        elif name == "DefensiveMidfielder":
            t, moved = marker(defensive_midfielder(s.ball), False, s.mates, s.opps, s.ball, s.goal_half)
        else:
            kind, off, upper = GUARDS[name]
            moved = True
            if s.hold:
                t = s.me
            elif s.much_closer:
                if upper not in areas:
                    areas[upper] = react_area(s.ball, upper, s.players)
                t = areas[upper]
            else:
                t = ball_guard(kind, off, s.future, s.me.distance_to(goal))
                moved = False
            t = avoid_penalty_area(t, s.goal_half)
        out.append(RoleTarget(name, t, base + extra_priority(t, s.ball), mode + ("*" if moved else "")))
    return out


def assign(players: list[tuple[int, Point]], roles: list[RoleTarget]) -> dict[int, RoleTarget]:
    """``RoleManager.assignRoles``: roles by priority (stable), each to the nearest player left."""
    order = sorted(roles, key=lambda r: -r.priority)
    left = list(players)
    out: dict[int, RoleTarget] = {}
    for role in order:
        if not left:
            break
        k = min(range(len(left)), key=lambda i: (left[i][1].distance_to(role.target), i))
        out[left[k][0]] = role
        del left[k]
    return out


# ------------------------------------------------------------------ the goalie


def possible_goal(ball: Point, future: Point, goal_half: float) -> bool:
    """``KeepEstimator.isPossibleGoal``: the segment ball -> future meets x = -15 + 0.3 within the
    posts + 0.4 m."""
    x0 = -HL + 0.3
    if ball.x == future.x:
        return ball.x == x0 and min(abs(ball.y), abs(future.y)) <= goal_half + 0.4
    if (ball.x - x0) * (future.x - x0) > 0.0:
        return False
    t = (x0 - ball.x) / (future.x - ball.x)
    y = ball.y + t * (future.y - ball.y)
    return abs(y) <= goal_half + 0.4


def goalie_spot(ball: Point, goal_half: float) -> Point:
    """``GoaliePositioning``: goal half width - 0.3 m from the goal centre towards the ball; its x
    distance from the line halved, + 0.2 m."""
    goal = Point(-HL, 0.0)
    d = goal_half - 0.3
    vx, vy = ball.x - goal.x, ball.y - goal.y
    n = math.hypot(vx, vy)
    p = goal if n < 0.001 else Point(goal.x + vx / n * d, goal.y + vy / n * d)
    return Point((p.x + HL) * 0.5 - HL + 0.2, p.y)


# ------------------------------------------------------------------ the brain


def roll(ball: Point, velocity: Point, t: float, decel: float) -> Point:
    """The ball ``t`` s ahead rolling straight at ``decel`` m/s^2 (our units)."""
    v = math.hypot(velocity.x, velocity.y)
    if v < 1e-9:
        return ball
    stop = v / decel
    travel = v * t - 0.5 * decel * t * t if t < stop else 0.5 * v * stop
    return Point(ball.x + velocity.x / v * travel, ball.y + velocity.y / v * travel)


def _xy(robots: list[SeenRobot], s: Scale) -> FloatArray:
    return np.array([(r.pose.x * s.x, r.pose.y * s.y) for r in robots], dtype=np.float64).reshape(-1, 2)


class MagmaBrain(TeamBrain):
    #: ``goalPredictionTime`` (the robot meta model's; ours 1 s)
    goal_prediction: float = 1.0
    #: ours: the attacker keeps its last pass point while that point's utility stays within this
    #: of the best (our perception noise, 0.1 m a robot, is half a magma metre on spl2009: the
    #: best of the rays jumps from one think to the next and the approach never ends)
    keep_pass: float = 5.0

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.min_kick = min(preset.decision.kicks)
        self.decel = preset.decision.ball_deceleration
        self.scale = scale(self.field)
        #: ``opponentKickOffTime``: when their kick-off was last pending
        self.their_kickoff_time: float | None = None
        #: ours: the last pass point (magma units) and the ball then
        self.last_pass: Point | None = None
        self.last_pass_ball: Point | None = None

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        if perception.their_kickoff:
            self.their_kickoff_time = perception.time
        return super().think(perception)

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        s, f = self.scale, self.field
        b_ours = clamp_ball(f, ball)
        b = s.to_magma(b_ours)
        vel = perception.ball_velocity
        # ``isMoving``: faster than 0.01 m a 20 ms cycle (0.5 magma m/s)
        moving = math.hypot(vel.x * s.x, vel.y * s.y) > MOVING
        b3 = s.to_magma(roll(b_ours, vel, 3.0, self.decel)) if moving else b  # getFuturePosition(150)
        me = perception.me
        my = s.to_magma(me.pose.point)
        alive = [r for r in perception.teammates if not r.penalised]
        keeper = self.goalie or is_goalie(me)
        kickoff = perception.our_kickoff
        critical = in_critical_area(b, s.goal)
        cands = [(r.number, s.to_magma(r.pose.point)) for r in alive if critical or not is_goalie(r)]
        cands.append((me.number, my))
        attacker = closest(cands, me.number, b3, kickoff)
        opps = _xy([r for r in perception.opponents if not r.penalised], s)
        if attacker == me.number and (not keeper or critical):
            return self.attack(perception, b_ours, b, my, alive, opps, kickoff)
        if keeper:
            return self.keep(perception, b_ours)
        if kickoff:
            return STAND, Annotation("P", positioning_target=me.pose.point, mode="wait")
        field_mates = [r for r in alive if not is_goalie(r) and r.number != attacker]
        mates_xy = _xy([r for r in alive if not is_goalie(r)], s)
        b2 = s.to_magma(roll(b_ours, vel, 2.0, self.decel)) if moving else b  # getFuturePosition(100)
        pos = dict(cands)
        own_min = pos[attacker].distance_to(b) if attacker in pos else my.distance_to(b)
        opp_min = nearest1(b.x, b.y, opps) if opps.shape[0] else math.inf
        held = self.their_kickoff_time is not None and perception.time - self.their_kickoff_time < 10.0
        everyone = np.concatenate([_xy(alive, s), opps]).reshape(-1, 2)
        scene = Scene(
            b,
            b2,
            my,
            mates_xy,
            opps,
            everyone,
            opps.shape[0] == 0 or opp_min - own_min > 2.0,
            held and b.x > 0.0,
            s.goal,
        )
        roles = role_targets(scene)
        players = [(r.number, s.to_magma(r.pose.point)) for r in field_mates]
        players.append((me.number, my))
        mine = assign(players, roles).get(me.number)
        if mine is None:  # more field players than roles: magma has none; stay put
            return STAND, Annotation("P", positioning_target=me.pose.point, mode="none")
        t = on_field(s.to_ours(mine.target), f.half_length, f.half_width, 0.05)
        return face_ball_at(perception, self.body, t, b_ours), Annotation(
            "P", positioning_target=t, mode=mine.mode[:16]
        )

    def attack(
        self,
        perception: Perception,
        ball_ours: Point,
        b: Point,
        my: Point,
        alive: list[SeenRobot],
        opps: FloatArray,
        kickoff: bool,
    ) -> tuple[RobotCommand, Annotation]:
        s, me = self.scale, perception.me
        role = "G" if self.goalie or is_goalie(me) else "K"
        bx, by = to_body(me.pose, ball_ours.x, ball_ours.y)
        reach = 0.0 <= bx <= self.body.kick_zone_x[1] + 0.1 and abs(by) <= self.body.kick_zone_y + 0.02
        if run_into_goal(b, Pose(my.x, my.y, me.pose.theta), reach, s.goal):
            d = me.pose.theta
            cmd = approach_and_kick(perception, self.body, ball_ours, d, self.min_kick)
            chosen = KickCandidate(ideal_target(ball_ours, d, self.min_kick), 1.0)
            return cmd, Annotation(role, chosen_kick=chosen, positioning_target=ball_ours, mode="dribble")
        own = np.concatenate([_xy(alive, s), np.array([[my.x, my.y]])])
        last = self.last_pass
        if last is not None and self.last_pass_ball is not None and self.last_pass_ball.distance_to(b) > 1.0:
            last = None  # the ball moved: a new decision
        target_m, kind = kick_target(b, my, own, opps, kickoff, s.goal, last, self.keep_pass)
        self.last_pass = target_m if kind == "pass" else None
        self.last_pass_ball = b
        target = s.to_ours(target_m)
        direction = math.atan2(target.y - ball_ours.y, target.x - ball_ours.x)
        dist = min(max(ball_ours.distance_to(target), self.min_kick), self.max_kick)
        cmd = approach_and_kick(perception, self.body, ball_ours, direction, dist)
        chosen = KickCandidate(ideal_target(ball_ours, direction, dist), 1.0)
        return cmd, Annotation(role, chosen_kick=chosen, positioning_target=target, mode=kind)

    def keep(self, perception: Perception, ball_ours: Point) -> tuple[RobotCommand, Annotation]:
        s = self.scale
        b = s.to_magma(ball_ours)
        future = s.to_magma(roll(ball_ours, perception.ball_velocity, self.goal_prediction, self.decel))
        aim = b
        if possible_goal(b, future, s.goal):
            # the first future position 0.3 .. 0.6 m in front of our goal line (20 ms steps)
            ts = np.arange(1, round(self.goal_prediction / 0.02) + 1) * 0.02
            for t in ts.tolist():
                q = s.to_magma(roll(ball_ours, perception.ball_velocity, t, self.decel))
                if -HL + 0.3 <= q.x <= -HL + 0.6:
                    aim = q
                    break
        spot = s.to_ours(goalie_spot(aim, s.goal))
        heading = math.atan2(ball_ours.y - spot.y, ball_ours.x - spot.x)
        cmd = go_to(perception, self.body, Pose(spot.x, spot.y, heading), (), GOALIE_WALK)
        return cmd, Annotation("G", positioning_target=spot, mode="guard")


def make_magma(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> MagmaBrain:
    return MagmaBrain(number, preset, rng, body or BodySpec())
