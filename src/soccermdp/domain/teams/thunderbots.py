"""A Thunderbots-like team (after UBC Thunderbots' STP AI, RoboCup Small Size League).

What it is after: UBC-Thunderbots/Software, commit 4506cec9 (2026-08-08), ``src/software/ai/``:
the plays ``hl/stp/play/offense/offense_play_fsm.cpp``, ``shoot_or_pass/shoot_or_pass_play_fsm.cpp``
/ ``.h``, ``defense/defense_play_fsm.cpp`` / ``.h``, ``defense_play_base.cpp``; the tactics
``tactic/attacker/attacker_fsm.cpp`` / ``attacker_tactic.cpp``, ``crease_defender/crease_defender_fsm.cpp``,
``shadow_enemy/shadow_enemy_fsm.cpp``, ``defender/defender_fsm_base.cpp``, ``goalie/goalie_fsm.cpp``;
the evaluations ``evaluation/calc_best_shot.cpp``, ``defender_assignment.cpp``, ``enemy_threat.cpp``,
``keep_away.cpp``, ``passing/cost_function.cpp``, ``passing/receiver_position_generator.hpp``;
``sensor_fusion/possession/possession_tracker.cpp``, ``math/math_functions.cpp`` and the defaults
of ``src/proto/parameters.proto``.  One AI decides for the whole team; here every robot runs it on
its own picture and keeps the part that is its own.

* **Possession** (``PossessionTracker``, after CMDragons): how long each team's nearest robot has
  been within 0.1 m of the ball (and beyond 0.5 m); 0.1 s near for one team alone gives it the
  ball; both near: theirs if the ball or one of their field players is in our half; both far
  for 1.5 s: ours.  It starts ours.
* **Offense** (ours, ``OffensePlayFSM``): with more robots than they have, 1 defender; with 2
  or fewer, none; else 2; the rest play shoot-or-pass.  **Defense** (theirs): everyone defends.
* **Shoot or pass** (``ShootOrPassPlayFSM``): the attacker (the field player nearest the ball)
  shoots at the middle of the widest open stretch of the goal (``calcBestShotOnGoal``: every
  robot ahead of the ball a disc of the robot's radius) when it is at least 6 degrees; else it
  takes the best pass (``ratePass``, a product of six ratings) once its rating beats a threshold
  that falls from 0.85 by 1 a second to 0.05 while the ball is slow, aborting when it falls
  below 0.05; else it keeps the ball away (``findKeepAwayTargetPoint``: the point within 0.5 m
  of the ball least at risk).  The others stand at the best receiving positions: the best of
  eighteen zones (``rateReceivingPosition``), 20 degrees apart seen from the ball, the last
  best x 1.5.
* **Defense** (``DefensePlayFSM``, ``getAllDefenderAssignments``): their robots ranked as
  threats (with the ball first, then by the angle our goal shows them); goal lanes (rating 3 x
  rank, + 0.5 alone in their angle) give crease defenders on the defense area's edge in the
  shot cone (1/6, 3/6, 5/6), at most two, the first lane twice; passing lanes from the first
  threat give pass defenders at their middles.  With more of ours than of theirs behind the
  ball, one pass defender shadows the first threat (0.36 m off it: towards the ball, or, when
  it has the ball, off the ball towards our goal, and once that blocks the shot it steals the
  ball).  A defender nearest the ball, three times nearer it than the opponent nearest to it,
  within 1 m, the ball slow (0.5 m/s),
  takes it (``ballNearbyWithoutThreat``).
* **Goalie** (``GoalieFSM``): at the post when the ball is within half a defense-area depth of
  our goal line; else on the ball's line from the goal centre, 0.3 m out, in our half moving
  out to 0.7 m as the ball nears the centre line; a ball coming at the goal faster than
  0.2 m/s: to where its line crosses the goal; a slow ball in the defense area: clear it.

A ball in our defense area is the goalie's: the field player nearest it waits at the area's edge
(their field robots may not enter it; their navigation's obstacle).

Scales: SSL Division B's field (9 x 6 m) to ours by L / 9, their robot radius (0.09 m) is our
body's; speeds (m/s) and times (s) are kept (scaled by our robots' or kicks' speeds, the ball-speed
thresholds fall below the perception's velocity noise).  Possession's "near" is their 0.1 m past
the far end of our kick zone (0.24 m from the robot's centre: where our robots hold the ball).
*Simplified / ours* (see docs/teams.md): the pass generator's samples are each mate and four
normal samples round it (0.4 m, the robots standing) without the gradient steps; the receiver
generator rates a fixed 2 x 2 lattice in each zone instead of 5 + 20 random samples; robots
travel at our top speed (no acceleration model) and the pass is our kick that stops at the
receiver (the ball decelerating); a threat's "passes to get possession" is not counted; the
crease defenders' auto-chip, the goalie's chip-target search (it clears at their goal centre)
and the receiver's one-touch kick are left out; the tactic assignment is one least total distance
assignment per play (theirs: path costs, tier by tier); the attacker's keep-away is a dribble (our
shortest kick) at the best of 32 points round the ball instead of their gradient steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import (
    Annotation,
    BodySpec,
    GamePhase,
    KickCandidate,
    Perception,
    RobotCommand,
    SeenRobot,
)
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.squad import face_ball_at, on_field
from soccermdp.domain.teams.striker import ideal_target


@dataclass(frozen=True, slots=True)
class ThunderbotsParams:
    """Their constants (metres on SSL Division B's 9 x 6 m field, m/s, s, degrees), with the
    parameters.proto field or source constant each comes from."""

    field_length: float = 9.0  # Field::createSSLDivisionBField
    robot_radius: float = 0.09  # ROBOT_MAX_RADIUS_METERS
    # PossessionTrackerConfig
    near_tolerance: float = 0.1
    far_tolerance: float = 0.5
    time_near: float = 0.1
    time_far: float = 1.5
    # AttackerTacticConfig / ShootOrPassPlayConfig
    min_open_angle_for_shot: float = 6.0
    abs_min_pass_score: float = 0.05
    min_perfect_pass_score: float = 0.85
    pass_score_ramp_down: float = 2.0
    min_pass_speed: float = 2.0  # PassingConfig.min_pass_speed_m_per_s (passFound: ball slower)
    # PassingConfig (cost_function.cpp)
    samples_per_robot: int = 5
    sample_std: float = 0.4
    static_x_offset: float = 0.3
    static_y_offset: float = 0.3
    friendly_goal_weight: float = 0.3
    pass_delay: float = 0.3
    receive_slack: float = 0.1
    enemy_proximity_importance: float = 0.5
    interception_risk_importance: float = 4.0
    backwards_pass_distance: float = -1.0
    receiver_max_distance: float = 10.0
    receiver_min_distance: float = 1.5
    ideal_shot_angle: float = 10.0
    min_pass_shoot_score: float = 0.5
    # ReceiverPositionGeneratorConfig
    previous_best_multiplier: float = 1.5
    min_angle_between_receivers: float = 20.0
    zone_cols: int = 6  # EighteenZonePitchDivision: 6 along x ...
    zone_rows: int = 3  # ... x 3 across
    zone_lattice: int = 2  # ours: 2 x 2 points a zone
    # keep_away.cpp
    keep_away_radius: float = 0.5
    keep_away_field_inset: float = 0.25
    # DefensePlayConfig.DefenderAssignmentConfig
    min_distance_between_threats: float = 0.25
    min_angle_between_threats: float = 10.0
    goal_lane_threat_multiplier: float = 3.0
    goal_lane_density_threshold: float = 0.4
    goal_lane_nondense_bonus: float = 0.5
    max_crease_defenders: int = 2
    shadowing_distance: float = 0.36  # DefensePlayFSM::ROBOT_SHADOWING_DISTANCE_METERS
    obstacle_inflation: float = 1.2  # RobotNavigationObstacleConfig.robot_obstacle_inflation_factor
    crease_inflation: float = 1.2 + 0.5  # the crease defender's: the factor + 0.5
    # DefenderStealConfig
    steal_ratio: float = 0.3
    steal_radius: float = 1.0
    steal_ball_speed: float = 0.5
    # GoalieTacticConfig
    ball_speed_panic: float = 0.2
    conservative_depth: float = 0.3
    aggressive_depth: float = 0.7
    safe_distance_multiplier: float = 2.0


DEFAULT_THUNDERBOTS = ThunderbotsParams()


@njit(cache=True)
def sigmoid(v: float, offset: float, width: float) -> float:  # pragma: no cover - compiled
    """math_functions.cpp ``sigmoid``: 0.018 .. 0.982 over ``width`` about ``offset`` (a negative
    width falls)."""
    z = min(max((8.0 / width) * (offset - v), -700.0), 700.0)
    return 1.0 / (1.0 + math.exp(z))


@njit(cache=True)
def rect_sigmoid(
    x: float, y: float, x0: float, x1: float, y0: float, y1: float, w: float
) -> float:  # pragma: no cover - compiled
    """``rectangleSigmoid`` of the rectangle [x0, x1] x [y0, y1]."""
    xv = min(sigmoid(x, x1, -w), sigmoid(x, x0, w))
    yv = min(sigmoid(y, y1, -w), sigmoid(y, y0, w))
    return xv * yv


@njit(cache=True)
def _best_shot(
    ox: float, oy: float, gx: float, g_hi: float, g_lo: float, obstacles: FloatArray, radius: float
) -> tuple[float, float]:  # pragma: no cover - compiled
    """``calcBestShotOnGoal`` at the goal line x = ``gx`` (posts y = g_hi > g_lo, goal ahead,
    +x): (y aimed at, open angle in degrees); (nan, 0) with no open stretch."""
    if ox >= gx:
        return math.nan, 0.0
    top = math.atan2(g_hi - oy, gx - ox)
    bottom = math.atan2(g_lo - oy, gx - ox)
    k = obstacles.shape[0]
    lo = np.empty(k)
    hi = np.empty(k)
    m = 0
    for i in range(k):
        dx = obstacles[i, 0] - ox
        dy = obstacles[i, 1] - oy
        n = math.hypot(dx, dy)
        if n == 0.0:
            continue
        px = -dy / n * radius
        py = dx / n * radius
        a = math.atan2(dy + py, dx + px)  # one end: the perpendicular's +90 degrees side
        b = math.atan2(dy - py, dx - px)
        if b > top or a < bottom:
            continue
        lo[m] = max(b, bottom)
        hi[m] = min(a, top)
        m += 1
    for j in range(1, m):  # insertion sort by the start (a handful of robots)
        a, b = lo[j], hi[j]
        i = j - 1
        while i >= 0 and lo[i] > a:
            lo[i + 1], hi[i + 1] = lo[i], hi[i]
            i -= 1
        lo[i + 1], hi[i + 1] = a, b
    best_lo, best_hi = bottom, bottom
    cur = bottom
    for j in range(m):
        if lo[j] - cur > best_hi - best_lo:
            best_lo, best_hi = cur, lo[j]
        cur = max(cur, hi[j])
    if top - cur > best_hi - best_lo:
        best_lo, best_hi = cur, top
    delta = math.degrees(best_hi - best_lo)
    if delta <= 0.0:
        return math.nan, 0.0
    y_top = math.tan(best_hi) * (gx - ox) + oy
    y_bottom = math.tan(best_lo) * (gx - ox) + oy
    return (y_top - y_bottom) / 2.0 + y_bottom, delta


def best_shot(
    field: FieldSpec, origin: Point, obstacles: FloatArray, radius: float
) -> tuple[Point | None, float]:
    """``calcBestShotOnGoal`` at their goal: (the point to shoot at, open angle in degrees)."""
    hx, g = field.half_length, field.goal_width / 2.0
    obs = np.ascontiguousarray(obstacles, dtype=np.float64).reshape(-1, 2)
    y, angle = _best_shot(origin.x, origin.y, hx, g, -g, obs, radius)
    return (None, 0.0) if math.isnan(y) else (Point(hx, y), angle)


def shot_obstacles(origin: Point, robots: FloatArray) -> FloatArray:
    """The field version's obstacles at their goal: the robots not behind the origin."""
    r = np.asarray(robots, dtype=np.float64).reshape(-1, 2)
    out: FloatArray = r[r[:, 0] >= origin.x]
    return out


@njit(cache=True)
def kick_time(v0: float, along: float, decel: float) -> float:  # pragma: no cover - compiled
    """When a ball kicked at ``v0`` decelerating at ``decel`` is ``along`` m on (inf: never)."""
    disc = v0 * v0 - 2.0 * decel * along
    if disc < -1e-9 * v0 * v0:
        return math.inf
    return (v0 - math.sqrt(max(disc, 0.0))) / decel  # (a pass's own end: rounding, not "never")


@dataclass(frozen=True, slots=True)
class World:
    """What the ratings read, in metres of our field."""

    field: FieldSpec
    ball: Point
    ours: FloatArray  # (k, 2) every robot of ours on the field, me too
    ours_theta: FloatArray  # (k,)
    theirs: FloatArray  # (m, 2)
    speed: float  # our robots' top speed (m/s)
    turn: float  # rad/s
    decel: float  # the ball's rolling deceleration
    s: float  # their metres to ours
    radius: float


#: the kernels' constants, in order (:func:`_constants`)
_C = (
    "hx", "hy", "s", "goal", "box_depth", "box_half", "radius", "speed", "turn", "decel",
    "x_off", "y_off", "goal_weight", "delay", "slack", "prox", "risk_imp", "back", "max_d", "min_d",
    "ideal", "min_shoot",
)  # fmt: skip


def _constants(w: World, p: ThunderbotsParams) -> FloatArray:
    f, s = w.field, w.s
    area = own_penalty_area(f)
    return np.array(
        [
            f.half_length, f.half_width, s, f.goal_width / 2.0, area.front - area.goal_line,
            area.half_width, w.radius, w.speed, w.turn, w.decel,
            p.static_x_offset * s, p.static_y_offset * s, p.friendly_goal_weight, p.pass_delay,
            p.receive_slack, p.enemy_proximity_importance * s * s, p.interception_risk_importance,
            p.backwards_pass_distance * s, p.receiver_max_distance * s, p.receiver_min_distance * s,
            p.ideal_shot_angle, p.min_pass_shoot_score,
        ]
    )  # fmt: skip


@njit(cache=True)
def _static(x: float, y: float, c: FloatArray) -> float:  # pragma: no cover - compiled
    """``getStaticPositionQuality``: on the field (0.3 m in), away from our goal, out of their
    defense area (ours mirrored)."""
    hx, hy, s = c[0], c[1], c[2]
    on = rect_sigmoid(x, y, -hx + c[10], hx - c[10], -hy + c[11], hy - c[11], 0.1 * s)
    d = math.hypot(-hx - x, y) / s
    near = 1.0 - math.exp(-c[12] * 5.0 ** (-2.0 + d))
    box = 1.0 - rect_sigmoid(x, y, hx - c[4], hx, -c[5], c[5], 0.1 * s)
    return on * near * box


@njit(cache=True)
def _intercept(
    px: float, py: float, x: float, y: float, theirs: FloatArray, c: FloatArray
) -> float:  # pragma: no cover - compiled
    """``calculateInterceptRisk`` of the pass (px, py) -> (x, y), the largest over their robots:
    how much sooner than the ball each gets to the pass's nearest point, x 4, in [0, 1]."""
    sx, sy = x - px, y - py
    l2 = sx * sx + sy * sy
    v0 = math.sqrt(2.0 * c[9] * math.sqrt(l2))
    if v0 == 0.0:
        return 1.0 if theirs.shape[0] > 0 else 0.0
    worst = 0.0
    for j in range(theirs.shape[0]):
        ex, ey = theirs[j, 0], theirs[j, 1]
        t = min(max(((ex - px) * sx + (ey - py) * sy) / l2, 0.0), 1.0)
        cx, cy = px + t * sx, py + t * sy
        t_enemy = max(0.0, math.hypot(cx - ex, cy - ey) - c[6]) / c[7]
        t_ball = kick_time(v0, t * math.sqrt(l2), c[9]) + c[13]
        worst = max(worst, min(max((t_ball - t_enemy) * c[16], 0.0), 1.0))
    return worst


@njit(cache=True)
def _proximity(x: float, y: float, theirs: FloatArray, c: FloatArray) -> float:  # pragma: no cover
    """``calculateProximityRisk``: sum of exp(-d^2 / 0.5) over their robots, through sigmoid(1, 2)."""
    if theirs.shape[0] == 0:
        return 0.0
    risk = 0.0
    for j in range(theirs.shape[0]):
        d = max(0.0, math.hypot(x - theirs[j, 0], y - theirs[j, 1]) - c[6])
        risk += math.exp(-(d * d) / c[15])
    return sigmoid(risk, 1.0, 2.0)


@njit(cache=True)
def _rate(
    pts: FloatArray,
    px: float,
    py: float,
    theirs: FloatArray,
    ours: FloatArray,
    ours_theta: FloatArray,
    c: FloatArray,
    receiving: bool,
    out: FloatArray,
) -> None:  # pragma: no cover - compiled
    """``ratePass`` (``receiving`` False) or ``rateReceivingPosition`` from (px, py) to each point."""
    s = c[2]
    for i in range(pts.shape[0]):
        x, y = pts[i, 0], pts[i, 1]
        d = math.hypot(x - px, y - py)
        v = _static(x, y, c)
        v *= sigmoid(x, min(0.0, px) + c[17], 4.0 * s)  # ratePassForwardQuality
        v *= 1.0 - sigmoid(d, c[19], -2.0 * s)  # ratePassNotTooClose
        v *= 1.0 - max(_intercept(px, py, x, y, theirs, c), _proximity(x, y, theirs, c))
        if v == 0.0:  # nothing left to multiply (the shot's sweep is the dearest factor)
            out[i] = 0.0
            continue
        ang = _best_shot(x, y, c[0], c[3], -c[3], theirs, c[6])[1]
        v *= c[21] + min(max(ang, 0.0), c[20]) / c[20] * (1.0 - c[21])  # ratePassShootScore
        if receiving:
            v *= sigmoid(d, c[18], -2.0 * s)  # not too far
        else:  # ratePassFriendlyCapability: our robot nearest the point
            if ours.shape[0] == 0 or d == 0.0:
                v = 0.0
            else:
                k, best = 0, math.inf
                for j in range(ours.shape[0]):
                    dj = math.hypot(x - ours[j, 0], y - ours[j, 1])
                    if dj < best:
                        k, best = j, dj
                t_ball = kick_time(math.sqrt(2.0 * c[9] * d), d, c[9]) + c[13]
                face = math.atan2(py - ours[k, 1], px - ours[k, 0])
                turn = abs((face - ours_theta[k] + math.pi) % (2.0 * math.pi) - math.pi) / c[8]
                v *= sigmoid(t_ball, max(best / c[7], turn) + c[14], 0.4)
        out[i] = v


def rate_passes(
    w: World, passer: Point, pts: FloatArray, receiving: bool, p: ThunderbotsParams = DEFAULT_THUNDERBOTS
) -> FloatArray:
    """``ratePass`` (``receiving`` False) or ``rateReceivingPosition`` of passes from ``passer`` to each
    row of ``pts``."""
    a = np.ascontiguousarray(pts, dtype=np.float64).reshape(-1, 2)
    out = np.empty(a.shape[0])
    _rate(a, passer.x, passer.y, w.theirs, w.ours, w.ours_theta, _constants(w, p), receiving, out)
    return out


@njit(cache=True)
def _keep_away(
    pts: FloatArray,
    bx: float,
    by: float,
    rx: float,
    ry: float,
    has_pass: bool,
    rad: float,
    inset: float,
    theirs: FloatArray,
    c: FloatArray,
    out: FloatArray,
) -> None:  # pragma: no cover - compiled
    """``rateKeepAwayPosition`` of each point: 1 - max(the best pass's interception from there,
    proximity), x the 0.5 m circle round the ball, x the field 0.25 m in (sigmoids 0.1 m)."""
    hx, hy, s = c[0], c[1], c[2]
    for i in range(pts.shape[0]):
        x, y = pts[i, 0], pts[i, 1]
        inter = _intercept(x, y, rx, ry, theirs, c) if has_pass else 0.0
        v = 1.0 - max(inter, _proximity(x, y, theirs, c))
        v *= sigmoid(math.hypot(x - bx, y - by), rad, -0.1 * s)
        v *= rect_sigmoid(x, y, -hx + inset, hx - inset, -hy + inset, hy - inset, 0.1 * s)
        out[i] = v


def keep_away_ratings(
    w: World, pts: FloatArray, best: Point | None, p: ThunderbotsParams = DEFAULT_THUNDERBOTS
) -> FloatArray:
    """``rateKeepAwayPosition`` at each row of ``pts`` (``best``: the best pass's receiving point)."""
    a = np.ascontiguousarray(pts, dtype=np.float64).reshape(-1, 2)
    out = np.empty(a.shape[0])
    rx, ry = (best.x, best.y) if best is not None else (0.0, 0.0)
    rad, inset = p.keep_away_radius * w.s, p.keep_away_field_inset * w.s
    _keep_away(a, w.ball.x, w.ball.y, rx, ry, best is not None, rad, inset, w.theirs, _constants(w, p), out)
    return out


def zone_lattice(
    field: FieldSpec, p: ThunderbotsParams = DEFAULT_THUNDERBOTS
) -> tuple[FloatArray, np.ndarray]:
    """The lattice points of the eighteen zones (6 along x, 3 across) and each point's zone."""
    n = p.zone_lattice
    zl, zw = field.length / p.zone_cols, field.width / p.zone_rows
    frac = (np.arange(n) + 0.5) / n
    pts, zones = [], []
    for c in range(p.zone_cols):
        for r in range(p.zone_rows):
            for fx in frac:
                for fy in frac:
                    pts.append((-field.half_length + (c + fx) * zl, -field.half_width + (r + fy) * zw))
                    zones.append(c * p.zone_rows + r)
    return np.array(pts, dtype=np.float64), np.array(zones, dtype=np.int64)


def top_zones(
    pts: FloatArray,
    rating: FloatArray,
    count: int,
    origin: Point,
    existing: list[Point],
    min_angle_deg: float,
) -> list[int]:
    """``getTopZones``: of the zones' best points ``pts`` rated ``rating``, the best whose points are
    ``min_angle_deg`` apart seen from the origin (from each other and the existing receivers), best
    first (ties: the lower zone)."""
    out: list[int] = []
    taken = [math.atan2(q.y - origin.y, q.x - origin.x) for q in existing]
    gap = math.radians(min_angle_deg)
    angles = np.arctan2(pts[:, 1] - origin.y, pts[:, 0] - origin.x).tolist()
    for z in np.lexsort((np.arange(len(rating)), -rating)).tolist():
        if len(out) >= count:
            break
        a = angles[z]
        if all(abs((a - q + math.pi) % (2.0 * math.pi) - math.pi) >= gap for q in taken):
            out.append(z)
            taken.append(a)
    return out


def possession_update(
    state: tuple[float, float, float, float, bool],
    dt: float,
    d_ours: float,
    d_theirs: float,
    theirs_in_our_half: bool,
    ball_in_our_half: bool,
    near: float,
    far: float,
    p: ThunderbotsParams = DEFAULT_THUNDERBOTS,
) -> tuple[float, float, float, float, bool]:
    """``PossessionTracker``: (time near ours, near theirs, far ours, far theirs, ours?) after dt."""
    tn_o, tn_t, tf_o, tf_t, ours = state
    tn_o = tn_o + dt if d_ours < near else 0.0
    tn_t = tn_t + dt if d_theirs < near else 0.0
    tf_o = tf_o + dt if d_ours > far else 0.0
    tf_t = tf_t + dt if d_theirs > far else 0.0
    if tn_o > p.time_near and tn_t < p.time_near:
        ours = True
    elif tn_o < p.time_near and tn_t > p.time_near:
        ours = False
    elif tn_o > p.time_near and tn_t > p.time_near:
        ours = not (ball_in_our_half or theirs_in_our_half)
    elif tf_o > p.time_far and tf_t > p.time_far:
        ours = True
    return tn_o, tn_t, tf_o, tf_t, ours


def offense_split(field_players: int, their_robots: int) -> int:
    """``setupOffensiveStrategy``: how many defenders (the rest play shoot-or-pass)."""
    if field_players > their_robots:
        return 1
    if field_players <= 2:
        return 0
    return 2


def goal_angle(field: FieldSpec, q: Point) -> float:
    """The angle our goal's posts make seen from ``q`` (enemy_threat.cpp ``goal_angle``)."""
    g = field.goal_width / 2.0
    a = math.atan2(g - q.y, -field.half_length - q.x)
    b = math.atan2(-g - q.y, -field.half_length - q.x)
    return abs(wrap_angle(a - b))


def percent_difference(a: float, b: float) -> float:
    if a == 0.0 and b == 0.0:
        return 0.0
    return abs(a - b) / ((abs(a) + abs(b)) / 2.0)


@dataclass(frozen=True, slots=True)
class Assignment:
    """A ``DefenderAssignment``: crease (True) or pass defender, its target and rating."""

    crease: bool
    target: Point
    rating: float


def defender_assignments(
    threats: list[Point], ball: Point, field: FieldSpec, s: float, p: ThunderbotsParams = DEFAULT_THUNDERBOTS
) -> list[Assignment]:
    """``getAllDefenderAssignments``: ``threats`` their robots, most threatening first."""
    if not threats:
        return []
    relevant = [threats[0]] + [t for t in threats[1:] if t.x < field.length / 4.0]
    # filterOutSimilarThreats
    primary = relevant[0]
    filtered = [primary]
    for t in relevant:
        if t.distance_to(primary) < p.min_distance_between_threats * s:
            continue
        similar = False
        for i in range(1, len(filtered)):
            f = filtered[i]
            a1 = math.atan2(f.y - primary.y, f.x - primary.x)
            a2 = math.atan2(t.y - primary.y, t.x - primary.x)
            if abs(wrap_angle(a1 - a2)) < math.radians(p.min_angle_between_threats):
                if primary.distance_to(t) < primary.distance_to(f):
                    filtered[i] = t
                similar = True
                break
        if not similar:
            filtered.append(t)
    out: list[Assignment] = []
    area = own_penalty_area(field)
    for i in range(1, len(filtered)):
        q = filtered[i]
        mid = Point((primary.x + q.x) / 2.0, (primary.y + q.y) / 2.0)
        if not area.contains(mid):
            out.append(Assignment(False, mid, float(len(filtered) - i)))
    lanes: list[tuple[float, Point, float]] = []
    hx, hy = field.half_length, field.half_width
    for i, t in enumerate(relevant):
        o = ball if i == 0 else t
        o = Point(min(max(o.x, -hx), hx), min(max(o.y, -hy), hy))
        rating = (len(relevant) - i) * p.goal_lane_threat_multiplier
        lanes.append((math.atan2(o.y, o.x + hx), o, rating))
    lanes.sort(key=lambda lane: lane[0])
    groups: list[list[tuple[float, Point, float]]] = [[lanes[0]]]
    for lane in lanes[1:]:
        if percent_difference(lane[0], groups[-1][-1][0]) > p.goal_lane_density_threshold:
            groups.append([])
        groups[-1].append(lane)
    for group in groups:
        bonus = p.goal_lane_nondense_bonus if len(group) == 1 else 0.0
        out.extend(Assignment(True, o, r + bonus) for _, o, r in group)
    out.sort(key=lambda a: -a.rating)
    return out


def crease_spots(
    assignments: list[Assignment], count: int, ball: Point, p: ThunderbotsParams = DEFAULT_THUNDERBOTS
) -> list[tuple[Assignment, int]]:
    """``updateCreaseAndPassDefenders`` + ``setAlignment``: the ``count`` defenders' assignments,
    crease ones with their sixth of the shot cone (3 centre, 1 or 5 to the side)."""
    chosen: list[Assignment] = []
    left = p.max_crease_defenders
    i = 0
    while i < count and assignments:
        a = assignments[i] if i < len(assignments) else assignments[0]
        if a.crease and left > 0:
            chosen.append(a)
            left -= 1
            if i == 0 and count >= 2 and left > 0:
                chosen.append(a)
                i += 1
                left -= 1
        elif a.crease:
            chosen.append(Assignment(False, a.target, a.rating))
        else:
            chosen.append(a)
        i += 1
    out: list[tuple[Assignment, int]] = []
    creases = [a for a in chosen if a.crease]
    for k, a in enumerate(creases):
        same = sum(1 for b in creases[:k] if b.target == a.target)
        sixth = 3
        if same == 1:
            sixth = 1 if ball.y > 0 else 5
        elif same == 2:
            sixth = 5 if ball.y > 0 else 1
        out.append((a, sixth))
    out.extend((a, 0) for a in chosen if not a.crease)
    return out


def block_point(field: FieldSpec, origin: Point, sixth: int, inflate: float) -> Point | None:
    """``findBlockThreatPoint``: where the ray from ``origin`` at the post (+y) + sixth / 6 of the
    shot cone meets the defense area grown by ``inflate``."""
    hx, g = field.half_length, field.goal_width / 2.0
    a_pos = math.atan2(g - origin.y, -hx - origin.x)
    a_neg = math.atan2(-g - origin.y, -hx - origin.x)
    cone = abs(wrap_angle(a_neg - a_pos))
    ang = a_pos + cone / 6.0 * sixth
    dx, dy = math.cos(ang), math.sin(ang)
    area = own_penalty_area(field)
    front, half = area.front + inflate, area.half_width + inflate
    if origin.x > front and dx < 0.0:
        t = (front - origin.x) / dx
        y = origin.y + t * dy
        if abs(y) <= half:
            return Point(front, y)
    side = half if origin.y > 0 else -half
    if dy != 0.0:
        t = (side - origin.y) / dy
        if t >= 0.0:
            x = origin.x + t * dx
            if -hx <= x <= front:
                return Point(x, side)
    return None


def goalie_spot(
    field: FieldSpec, ball: Point, s: float, radius: float, p: ThunderbotsParams = DEFAULT_THUNDERBOTS
) -> Point:
    """``getGoaliePositionToBlock``."""
    hx, g = field.half_length, field.goal_width / 2.0
    area = own_penalty_area(field)
    snap_x = -hx + (area.front - area.goal_line) / 2.0
    if ball.x < snap_x:
        return Point(-hx + radius, g if ball.y > 0 else -g)
    depth = p.conservative_depth * s
    if ball.x < 0.0:
        t = (ball.x - snap_x) / (0.0 - snap_x)
        depth = (p.conservative_depth + t * (p.aggressive_depth - p.conservative_depth)) * s
    dx, dy = ball.x + hx, ball.y
    n = math.hypot(dx, dy)
    ux, uy = (dx / n, dy / n) if n > 1e-9 else (1.0, 0.0)
    return Point(-hx + depth * ux, depth * uy)


def goal_crossing(field: FieldSpec, ball: Point, velocity: Point, radius: float) -> Point | None:
    """Where the ball's line crosses our goal line within the posts (+ a radius), if it is heading there."""
    hx, g = field.half_length, field.goal_width / 2.0 + radius
    if velocity.x >= 0.0:
        return None
    t = (-hx - ball.x) / velocity.x
    y = ball.y + t * velocity.y
    return Point(-hx, y) if abs(y) <= g else None


def shot_blocked(field: FieldSpec, ball: Point, me: Point) -> bool:
    """``blockedShot``: the ray from the ball through me meets our goal mouth."""
    dx, dy = me.x - ball.x, me.y - ball.y
    if dx >= 0.0:
        return False
    t = (-field.half_length - ball.x) / dx
    return abs(ball.y + t * dy) <= field.goal_width / 2.0


def closest_on_segment(q: Point, a: Point, b: Point) -> Point:
    """The point of the segment a-b nearest ``q``."""
    dx, dy = b.x - a.x, b.y - a.y
    l2 = dx * dx + dy * dy
    t = 0.0 if l2 == 0.0 else min(max(((q.x - a.x) * dx + (q.y - a.y) * dy) / l2, 0.0), 1.0)
    return Point(a.x + t * dx, a.y + t * dy)


def outside_area(field: FieldSpec, q: Point, inflate: float) -> Point:
    """``q`` if it is outside our defense area grown by ``inflate``, else the nearest point of that
    grown area's front or side edge (field robots may not enter the area: their obstacle)."""
    area = own_penalty_area(field)
    front, half = area.front + inflate, area.half_width + inflate
    if q.x > front or abs(q.y) > half:
        return q
    to_front = front - q.x
    to_side = half - abs(q.y)
    if to_front <= to_side:
        return Point(front, q.y)
    return Point(q.x, math.copysign(half, q.y) if q.y != 0.0 else half)


@dataclass(slots=True)
class _Memory:
    possession: tuple[float, float, float, float, bool] = (0.0, 0.0, 0.0, 0.0, True)
    last_time: float | None = None
    attacker_since: float | None = None
    committed: Point | None = None
    prev_best: dict[int, Point] = field(default_factory=dict)
    goalie_state: str = "block"


class ThunderbotsBrain(TeamBrain):
    params: ThunderbotsParams = DEFAULT_THUNDERBOTS

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        p = self.params
        self.min_kick = min(preset.decision.kicks)
        self.s = self.field.length / p.field_length
        self.decel = preset.decision.ball_deceleration
        #: possession's near / far: their tolerances past their robot's radius, from our body's
        reach = body.kick_zone_x[1]
        self.near = p.near_tolerance * self.s + reach
        self.far = p.far_tolerance * self.s + reach
        self.lattice, self.zones = zone_lattice(self.field, p)
        self.mem = _Memory()

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        if perception.phase is not GamePhase.PLAYING:  # a stoppage ends the goalie's and attacker's states
            self.mem.goalie_state = "block"
            self.mem.attacker_since = None
            self.mem.committed = None
        return super().think(perception)

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p, f, m = self.params, self.field, self.mem
        b = clamp_ball(f, ball)
        me = perception.me
        ours = [r for r in (me, *perception.teammates) if not r.penalised]
        theirs = [r for r in perception.opponents if not r.penalised]
        ours_xy = np.array([(r.pose.x, r.pose.y) for r in ours], dtype=np.float64).reshape(-1, 2)
        theirs_xy = np.array([(r.pose.x, r.pose.y) for r in theirs], dtype=np.float64).reshape(-1, 2)
        # possession
        dt = 0.0 if m.last_time is None else max(0.0, perception.time - m.last_time)
        m.last_time = perception.time
        d_o = float(np.hypot(ours_xy[:, 0] - b.x, ours_xy[:, 1] - b.y).min()) if len(ours) else math.inf
        d_t = float(np.hypot(theirs_xy[:, 0] - b.x, theirs_xy[:, 1] - b.y).min()) if len(theirs) else math.inf
        in_half = any(r.pose.x < 0.0 for r in theirs if not is_goalie(r))
        m.possession = possession_update(
            m.possession, dt, d_o, d_t, in_half, b.x < 0.0, self.near, self.far, p
        )
        world = World(
            f,
            b,
            ours_xy,
            np.array([r.pose.theta for r in ours], dtype=np.float64),
            theirs_xy,
            self.body.max_forward,
            self.body.max_turn,
            self.decel,
            self.s,
            self.body.radius,
        )
        if self.goalie or is_goalie(me):
            m.attacker_since = None
            return self.goalie_play(perception, b)
        players = sorted((r.number, r.pose.point) for r in ours if not is_goalie(r))
        n = len(players)
        defenders = n if not m.possession[4] else offense_split(n, len(theirs))
        attackers = n - defenders
        free = [num for num, _ in players]
        pos = dict(players)
        if attackers > 0:
            attacker = min(free, key=lambda k: (pos[k].distance_to(b), k))
            free.remove(attacker)
            if attacker == me.number:
                inflate = self.body.radius * p.obstacle_inflation
                edge = outside_area(f, b, inflate)
                if edge != b:  # the ball in our defense area: the goalie's; wait at its edge
                    return face_ball_at(perception, self.body, edge, b), Annotation(
                        "P", positioning_target=edge, mode="leave"
                    )
                return self.attack(perception, world, attackers > 1)
            m.attacker_since = None
            spots = self.receiving_positions(world, attackers - 1)
            mine = self.assign(free, pos, spots)
            if mine is not None:
                spot = on_field(mine, f.half_length, f.half_width, 0.1)
                return face_ball_at(perception, self.body, spot, b), Annotation(
                    "P", positioning_target=spot, mode="receive"
                )
        m.attacker_since = None
        return self.defend(perception, world, free, pos, ours, theirs)

    def assign(self, free: list[int], pos: dict[int, Point], spots: list[Point]) -> Point | None:
        """Least total distance of ``free`` robots to ``spots``; assigned robots leave ``free``;
        my spot (None: not one of them)."""
        if not spots or not free:
            return None
        cost = np.array([[pos[k].distance_to(q) for q in spots] for k in free])
        rows, cols = linear_sum_assignment(cost)
        taken = {free[r]: spots[c] for r, c in zip(rows, cols, strict=True)}
        for k in taken:
            free.remove(k)
        return taken.get(self.number)

    def receiving_positions(self, w: World, count: int) -> list[Point]:
        """``getBestReceivingPositions`` from the ball: the best lattice point of each zone (the last
        best x 1.5), the top ``count`` zones 20 degrees apart."""
        if count <= 0:
            return []
        p, m = self.params, self.mem
        nz, per = p.zone_cols * p.zone_rows, p.zone_lattice * p.zone_lattice
        keys = list(m.prev_best)
        prev = np.array([(m.prev_best[k].x, m.prev_best[k].y) for k in keys]).reshape(-1, 2)
        r = rate_passes(w, w.ball, np.concatenate([self.lattice, prev]), True, p)
        grid = r[: nz * per].reshape(nz, per)
        k = np.argmax(grid, axis=1)  # the first of equals, as the lattice's order
        pts = self.lattice.reshape(nz, per, 2)[np.arange(nz), k].copy()
        rating = grid[np.arange(nz), k]
        for i, z in enumerate(keys):
            v = r[nz * per + i] * p.previous_best_multiplier
            if v >= rating[z]:
                rating[z], pts[z] = v, prev[i]
        top = top_zones(pts, rating, count, w.ball, [], p.min_angle_between_receivers)
        m.prev_best = {z: Point(float(pts[z, 0]), float(pts[z, 1])) for z in top}
        return list(m.prev_best.values())

    def attack(self, perception: Perception, w: World, may_pass: bool) -> tuple[RobotCommand, Annotation]:
        """The attacker: shoot (6 degrees open), the committed pass, or keep away."""
        p, m, b = self.params, self.mem, w.ball
        if m.attacker_since is None:
            m.attacker_since = perception.time
            m.committed = None
        others = np.array(
            [(r.pose.x, r.pose.y) for r in (*perception.teammates, *perception.opponents) if not r.penalised],
            dtype=np.float64,
        ).reshape(-1, 2)
        aim, angle = best_shot(self.field, b, shot_obstacles(b, others), self.body.radius)
        if aim is not None and angle >= p.min_open_angle_for_shot:
            return self.kick(perception, b, aim, self.max_kick, "shoot", angle / 90.0)
        ball_speed = math.hypot(perception.ball_velocity.x, perception.ball_velocity.y)
        best: Point | None = None
        rating = 0.0
        if may_pass:
            best, rating = self.best_pass(perception, w)
            if m.committed is not None:
                again = float(rate_passes(w, b, np.array([(m.committed.x, m.committed.y)]), False, p)[0])
                if again < p.abs_min_pass_score:
                    m.committed = None
                    m.attacker_since = perception.time
                else:
                    return self.kick(perception, b, m.committed, m.committed.distance_to(b), "pass", again)
            t = perception.time - m.attacker_since
            threshold = p.min_perfect_pass_score - min(
                t / p.pass_score_ramp_down, p.min_perfect_pass_score - p.abs_min_pass_score
            )
            if best is not None and ball_speed < p.min_pass_speed and rating > threshold:
                m.committed = best
                return self.kick(perception, b, best, best.distance_to(b), "pass", rating)
        target = self.keep_away(w, best)
        return self.kick(perception, b, target, self.min_kick, "keepaway", 0.0)

    def best_pass(self, perception: Perception, w: World) -> tuple[Point | None, float]:
        """``PassGenerator::getBestPass``: each mate (not the goalie, not the passer) and four normal
        samples round it (0.4 m), rated by ``ratePass``."""
        p = self.params
        mates = np.array(
            [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised and not is_goalie(r)],
            dtype=np.float64,
        ).reshape(-1, 2)
        if mates.shape[0] == 0:
            return None, 0.0
        k = p.samples_per_robot - 1
        noise = self.rng.normal(0.0, p.sample_std * self.s, size=(mates.shape[0], k, 2))
        cand = np.concatenate([mates[:, None, :], mates[:, None, :] + noise], axis=1).reshape(-1, 2)
        hx, hy = self.field.half_length, self.field.half_width
        cand[:, 0] = np.clip(cand[:, 0], -hx, hx)
        cand[:, 1] = np.clip(cand[:, 1], -hy, hy)
        r = rate_passes(w, w.ball, cand, False, p)
        i = int(np.argmax(r))
        return Point(float(cand[i, 0]), float(cand[i, 1])), float(r[i])

    def keep_away(self, w: World, best: Point | None) -> Point:
        """``findKeepAwayTargetPoint``: of points within 0.5 m of the ball, the one least at risk
        (1 - max(interception of the best pass from there, proximity)), inside the field 0.25 m in."""
        p, b = self.params, w.ball
        rad = p.keep_away_radius * self.s
        ang = np.linspace(-math.pi, math.pi, 16, endpoint=False)
        rr = np.concatenate([np.zeros(1), np.full(16, rad / 2.0), np.full(16, rad)])
        aa = np.concatenate([np.zeros(1), ang, ang])
        inset = p.keep_away_field_inset * self.s
        hx, hy = self.field.half_length - inset, self.field.half_width - inset
        x = np.clip(b.x + rr * np.cos(aa), -hx, hx)  # their projection onto the reduced field
        y = np.clip(b.y + rr * np.sin(aa), -hy, hy)
        score = keep_away_ratings(w, np.stack([x, y], axis=1), best, p)
        i = int(np.argmax(score[1:])) + 1  # the ball's own spot has no direction to dribble
        return Point(float(x[i]), float(y[i]))

    def kick(
        self, perception: Perception, ball: Point, target: Point, distance: float, mode: str, q: float
    ) -> tuple[RobotCommand, Annotation]:
        d = min(max(distance, self.min_kick), self.max_kick)
        direction = math.atan2(target.y - ball.y, target.x - ball.x)
        cmd = approach_and_kick(perception, self.body, ball, direction, d)
        chosen = KickCandidate(ideal_target(ball, direction, d), q)
        return cmd, Annotation("K", chosen_kick=chosen, positioning_target=target, mode=mode)

    def defend(
        self,
        perception: Perception,
        w: World,
        free: list[int],
        pos: dict[int, Point],
        ours: list[SeenRobot],
        theirs: list[SeenRobot],
    ) -> tuple[RobotCommand, Annotation]:
        """``DefensePlayFSM``: crease and pass defenders (a shadower when defending aggressively)."""
        p, f, b = self.params, self.field, w.ball
        me = perception.me
        # ballNearbyWithoutThreat: the nearest of ours to the ball, within 1 m, the ball slow and
        # 1 / 0.3 times nearer me than to the opponent nearest me
        nearest = min(ours, key=lambda r: (r.pose.point.distance_to(b), r.number))
        speed = math.hypot(perception.ball_velocity.x, perception.ball_velocity.y)
        mine = me.pose.point.distance_to(b)
        if nearest.number == me.number and mine <= p.steal_radius * self.s and speed <= p.steal_ball_speed:
            enemy = min(theirs, key=lambda r: r.pose.point.distance_to(me.pose.point), default=None)
            if enemy is None or mine < enemy.pose.point.distance_to(b) * p.steal_ratio:
                return self.kick(perception, b, Point(f.half_length, 0.0), self.min_kick, "steal", 0.0)
        threats = self.threats(theirs, ours, b)
        assignments = defender_assignments([t for t, _ in threats], b, f, self.s, p)
        plan = crease_spots(assignments, len(free), b, p)
        inflate = self.body.radius * p.crease_inflation
        spots: list[Point] = []
        faces: list[Point] = []
        modes: list[str] = []
        aggressive = sum(r.pose.x < b.x for r in ours) > sum(r.pose.x < b.x for r in theirs)
        for a, sixth in plan:
            if a.crease:
                q = block_point(f, a.target, sixth, inflate)
                spots.append(q if q is not None else self.crease_fallback(sixth, inflate))
                faces.append(a.target)
                modes.append("crease")
            elif aggressive and not {"shadow", "shadowball"} & set(modes) and threats:
                t, has_ball = threats[0]
                dist = p.shadowing_distance / p.robot_radius * self.body.radius
                # blockShot: off the ball towards our goal; blockPass: off the threat towards the ball
                frm, to = (b, Point(-f.half_length, 0.0)) if has_ball else (t, b)
                dx, dy = to.x - frm.x, to.y - frm.y
                n = math.hypot(dx, dy) or 1.0
                spots.append(Point(frm.x + dx / n * dist, frm.y + dy / n * dist))
                faces.append(b)
                modes.append("shadow" if not has_ball else "shadowball")
            else:
                spots.append(a.target)
                faces.append(b)
                modes.append("passdef")
        taken = self.assign_index(free, pos, spots)
        if taken is None:
            spot = goalie_spot(f, b, self.s, self.body.radius, p)
            return face_ball_at(perception, self.body, spot, b), Annotation(
                "P", positioning_target=spot, mode="idle"
            )
        if modes[taken] == "shadowball" and shot_blocked(f, b, me.pose.point):
            # goAndSteal: the shot is blocked, so take the ball (dribbling it towards their goal)
            return self.kick(perception, b, Point(f.half_length, 0.0), self.min_kick, "steal", 0.0)
        spot = on_field(spots[taken], f.half_length, f.half_width, 0.05)
        face = faces[taken]
        heading = math.atan2(face.y - spot.y, face.x - spot.x)
        cmd = go_to(perception, self.body, Pose(spot.x, spot.y, heading))
        return cmd, Annotation("P", positioning_target=spot, mode=modes[taken])

    def assign_index(self, free: list[int], pos: dict[int, Point], spots: list[Point]) -> int | None:
        """Least total distance of ``free`` robots to ``spots``: the index of my spot, if any."""
        if not spots or self.number not in free:
            return None
        cost = np.array([[pos[k].distance_to(q) for q in spots] for k in free])
        rows, cols = linear_sum_assignment(cost)
        mine = {free[r]: int(c) for r, c in zip(rows, cols, strict=True)}
        return mine.get(self.number)

    def crease_fallback(self, sixth: int, inflate: float) -> Point:
        """A threat inside the grown defense area (or no crossing): its front corner's x, a radius to
        the side (the centre one on the middle: ours; theirs stays where it is)."""
        area = own_penalty_area(self.field)
        r = self.body.radius
        y = r if sixth == 1 else (-r if sixth == 5 else 0.0)
        return Point(area.front + inflate, y)

    def threats(
        self, theirs: list[SeenRobot], ours: list[SeenRobot], ball: Point
    ) -> list[tuple[Point, bool]]:
        """Their robots, most threatening first (``sortThreatsInDecreasingOrder``): with the ball (the
        widest shot past our robots first), then by our goal's angle from them; (position, has ball)."""
        f = self.field
        g = f.goal_width / 2.0
        mirrored = np.array(
            [(-r.pose.x, -r.pose.y) for r in ours if not is_goalie(r)], dtype=np.float64
        ).reshape(-1, 2)
        rated: list[tuple[tuple[int, float, int], Point, bool]] = []
        for r in theirs:
            q = r.pose.point
            has = q.distance_to(ball) < self.near
            if has:
                _, ang = _best_shot(-q.x, -q.y, f.half_length, g, -g, mirrored, self.body.radius)
                key = (0, -ang, r.number)
            else:
                key = (1, -goal_angle(f, q), r.number)
            rated.append((key, q, has))
        rated.sort(key=lambda t: t[0])
        return [(q, h) for _, q, h in rated]

    def goalie_play(self, perception: Perception, b: Point) -> tuple[RobotCommand, Annotation]:
        """``GoalieFSM``'s states: position to block; panic (a ball at the goal faster than 0.2 m/s:
        to the point of its path nearest the goalie) until the ball no longer heads in; clear (their
        pivot chip of a slow ball in the defense area, and the dead zone's retrieval when no
        opponent is within twice the goalie's distance) until the ball leaves the grown area."""
        p, f, m = self.params, self.field, self.mem
        v = perception.ball_velocity
        speed = math.hypot(v.x, v.y)
        area = own_penalty_area(f)
        inflate = self.body.radius * p.obstacle_inflation
        inside = area.contains(b)
        grown = b.x <= area.front + inflate and abs(b.y) <= area.half_width + inflate
        slow = speed <= p.ball_speed_panic
        cross = goal_crossing(f, b, v, self.body.radius) if not slow else None
        chip = slow and inside  # shouldPivotChip
        if m.goalie_state == "block":
            evacuate = slow and grown and not inside  # shouldEvacuateCrease
            if evacuate:
                enemy = min(
                    (r.pose.point.distance_to(b) for r in perception.opponents if not r.penalised),
                    default=math.inf,
                )
                evacuate = enemy * p.safe_distance_multiplier > perception.me.pose.point.distance_to(b)
            m.goalie_state = (
                "clear" if evacuate else ("panic" if cross is not None else ("clear" if chip else "block"))
            )
        elif m.goalie_state == "panic":
            m.goalie_state = "clear" if chip else ("panic" if cross is not None else "block")
        elif not grown:  # clear: on while the ball is in the grown area
            m.goalie_state = "block"
        if m.goalie_state == "panic" and cross is not None:
            spot = closest_on_segment(perception.me.pose.point, b, cross)
            return face_ball_at(perception, self.body, spot, b), Annotation(
                "G", positioning_target=spot, mode="panic"
            )
        if m.goalie_state == "clear":
            target = Point(f.half_length, 0.0)
            d = min(max(target.distance_to(b), self.min_kick), self.max_kick)
            direction = math.atan2(target.y - b.y, target.x - b.x)
            cmd = approach_and_kick(perception, self.body, b, direction, d)
            chosen = KickCandidate(ideal_target(b, direction, d), 0.0)
            return cmd, Annotation("G", chosen_kick=chosen, positioning_target=b, mode="clear")
        m.goalie_state = "block"
        spot = goalie_spot(f, b, self.s, self.body.radius, p)
        return face_ball_at(perception, self.body, spot, b), Annotation(
            "G", positioning_target=spot, mode="block"
        )


def make_thunderbots(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> ThunderbotsBrain:
    return ThunderbotsBrain(number, preset, rng, body or BodySpec())
