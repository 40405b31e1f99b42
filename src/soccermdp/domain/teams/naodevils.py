"""A Nao-Devils-like team (after the Nao Devils Dortmund code release 2024, github.com/NaoDevils/CodeRelease).

What we read and took (paths under ``Src/Modules/BehaviorControl/TacticControl/``
and ``Config/``):

* **Role selection** (``RoleSelectionProvider.cpp``, ``Config/roleSelectionProvider.cfg``):
  one fixed set of roles per number of field players, a *defensive* and an
  *offensive* set; the team is defensive after the ball last moved towards our
  half and offensive after it moved towards theirs (``TacticProvider::
  decideDefensiveBehavior``, a hysteresis on the ball's direction).  Every field
  player holds a role (least total walking distance, as ``RoleDynamicProvider``'s
  best assignment); independently the field player quickest to the ball is the
  **ballchaser** and leaves its role spot (``BallChaserDecisionProvider``: the
  distance, plus a detour when the ball is behind the robot).
* **Role positions** (``RoleProvider/*Provider.cpp``, ``regularPlay``), the
  Nao Devils' millimetres on their 9 x 6 m field scaled to ours:

  - *defenderSingle* (the sweeper-like defender): on the line from a point of
    our goal line two thirds of the way from the goal centre to the ball-side
    post towards the ball (the angle limited to +-70 degrees), where it meets the
    line 0.8 m in front of our goal line, y within the penalty area; when the
    ball is deeper than the goal area it guards the pass at the goal area's
    front corner (``coverShortAngleToGoal``, ``guardPassOpportunities``);
  - *center*: 1 m behind the ball, y = 0.5 m + the ball's y (within 70 % of the
    half width), x between our penalty area + 0.5 m and theirs;
  - *leftWing* / *rightWing* (the forward supporters): 0.5 m ahead of the ball
    (2 m behind it when defensive), on their flank a third of the half width
    further in (``yOffset = W / 12``), following the ball's y;
  - *backWing*: 2.5 m behind the ball, y the ball's shifted 0.5 m to the middle;
  - *frontWing*: 2 m ahead of the ball, y the ball's - 0.5 m;
  - *backupBallchaser*: 1 m behind the ball, between it and our goal's far post;
  - *defenderLeft* / *defenderRight*: the single defender's construction
    towards the left / right post (their providers read only in outline).
* **Keeper** (``RoleProvider/KeeperProvider.cpp``, ``calcOptPlayingPosition``,
  ``updateBallchaserKeeper``): on its goal line, 0.2 m in front (more near a
  post), its y the ball's scaled by 650 / 3000 (0.65 m for a ball on the touch
  line); it becomes the ballchaser when it is the team's robot quickest to the
  ball and the ball is in our penalty area, and kicks it away: between the posts
  at 0.75 x the angle from a point 0.5 m behind the goal centre to the ball,
  outside them 45 degrees off the line from the near post.
* **Kick choice** (``RecommendedKickProvider``, ``KickManager/Functions/
  ScoreFunctions.cpp``, ``ProbabilityFunctions.h``, ``SelectFunctions_.cpp``,
  ``PositionInfoProvider/PositionInfoUtils.h``, ``Config/recommendedKickProvider.cfg``):
  every kick (60 directions x the preset's kicks but the shortest: the config's
  ``kickNames`` are three real kicks, no dribble) is scored at its target: into
  their goal +10, into ours -10, out of the field -2; inside, the "goals heat"
  (``getGoalsHeat``: 0.2 x how far from our goal, 0.6 x how far up the field,
  0.2 x the goal's opening angle) + 3 if the target's goals heat beats the ball's
  + the better of the kicker's heat (taken at the ball, where it stands to kick:
  nearness and placement to kick on to their goal) and 2 x the team-mates'
  placement - the opponents' nearness and placement to kick at our goal.  Each
  target's score is averaged with its neighbouring directions (the probability
  cone, 1-2-1), then weighed by P(success): P x score + (1 - P) x -2
  (``scoreExecutableShot``, ``getNoSuccessScore``), P the time probability
  (``getTimeProbability``: the kicker's path time to the kick pose against the
  nearest opponent's time to the ball) x P(path free) (ours).  The best kick
  wins, kept while lining up (their hysteresis).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball, kick_set
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.skills.goalie import GOALIE_WALK
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick, kick_standoff
from soccermdp.domain.teams.aim import Commitment
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import BLOCK_BASE, SOFTNESS, SPEED_RATIO, FloatArray
from soccermdp.domain.teams.squad import face_ball_at, field_players, mates_xy, on_field, opponents_xy
from soccermdp.domain.teams.striker import ideal_target

#: Config/roleSelectionProvider.cfg: the roles of n field players (n = 1..6), offensive and defensive.
OFFENSIVE: tuple[tuple[str, ...], ...] = (
    ("defenderSingle",),
    ("defenderSingle", "center"),
    ("defenderSingle", "center", "rightWing"),
    ("defenderSingle", "backupBallchaser", "leftWing", "rightWing"),
    ("defenderLeft", "defenderRight", "leftWing", "rightWing", "frontWing"),
    ("defenderLeft", "defenderRight", "backupBallchaser", "leftWing", "rightWing", "frontWing"),
)
DEFENSIVE: tuple[tuple[str, ...], ...] = (
    ("defenderSingle",),
    ("defenderSingle", "center"),
    ("defenderSingle", "backWing", "rightWing"),
    ("defenderSingle", "backWing", "leftWing", "rightWing"),
    ("defenderLeft", "defenderRight", "backupBallchaser", "leftWing", "rightWing"),
    ("defenderLeft", "defenderRight", "backWing", "leftWing", "rightWing", "frontWing"),
)


def role_selection(n: int, defensive: bool) -> tuple[str, ...]:
    """The roles of ``n`` field players (beyond six: further centers)."""
    if n <= 0:
        return ()
    table = DEFENSIVE if defensive else OFFENSIVE
    if n <= len(table):
        return table[n - 1]
    return table[-1] + ("center",) * (n - len(table))


@dataclass(frozen=True, slots=True)
class NaoDevilsParams:
    """Nao Devils' parameters (mm on their 9 m field in brackets) in metres before scaling."""

    #: The ball's speed (m/s) along x that switches defensive / offensive (the ball's direction).
    direction_speed: float = 0.15
    #: The single defender's line in front of our goal line (``defenderSinglePositionConstraints.minX``
    #: -3700 on a -4500 goal line).
    defender_line: float = 0.8
    #: Keeper: least distance from the goal line (``distanceFromGroundLine`` 200) ...
    keeper_line: float = 0.2
    #: ... and its y range for a ball on the touch line (650 of 3000).
    keeper_y: float = 0.65
    #: The ballchaser decision's detour (m) when the ball lies behind the robot.
    behind_penalty: float = 0.5
    #: Target scores (recommendedKickProvider.cfg).
    into_goal: float = 10.0
    into_own_goal: float = -10.0
    outside: float = -2.0
    goals_heat: float = 1.0
    into_direction_of_goals: float = 3.0
    self_heat: float = 1.0
    self_to_goal_heat: float = 1.0
    teammates_to_goal_heat: float = 2.0
    opponents_heat: float = -1.0
    opponents_to_goal_heat: float = -1.0
    #: Distance (m, their 4000) within which a robot is placed to kick on from a cell.
    to_goal_reach: float = 4.0
    #: An opponent this close (m) to the ball puts it in danger (the time probability counts).
    danger: float = 1.5
    #: Directions the kicker considers (the preset's 24 are too coarse for a goal mouth; the cone
    #: averages neighbours, so a step should be about a kick's direction sigma).
    directions: int = 60


DEFAULT_NAODEVILS = NaoDevilsParams()


def scales(field: FieldSpec) -> tuple[float, float]:
    """(x, y) scale from the Nao Devils' 9 x 6 m field to ours."""
    return field.length / 9.0, field.width / 6.0


def _cover_point(field: FieldSpec, ball: Point, post_y: float, params: NaoDevilsParams) -> Point:
    """``coverShortAngleToGoal`` towards the post at ``post_y``."""
    sx, _ = scales(field)
    hx = field.half_length
    pen = own_penalty_area(field)
    cover = Point(min(-hx, ball.x - 0.2), (0.0 + 2.0 * post_y) / 3.0)
    angle = math.atan2(ball.y - cover.y, ball.x - cover.x)
    angle = min(max(angle, -math.radians(70.0)), math.radians(70.0))
    x = -hx + params.defender_line * sx
    dist = x - cover.x
    y = cover.y + dist * math.tan(angle)
    return Point(x, min(max(y, -pen.half_width), pen.half_width))


def role_position(
    role: str, field: FieldSpec, ball: Point, defensive: bool, params: NaoDevilsParams = DEFAULT_NAODEVILS
) -> Point:
    """Where ``role`` stands for ``ball`` (regularPlay of its provider)."""
    sx, sy = scales(field)
    hx, hy, hg = field.half_length, field.half_width, 0.5 * field.goal_width
    pen = own_penalty_area(field)
    own_pen, opp_pen = pen.front, -pen.front
    ball_left = ball.y >= 0.0
    rel_y = min(max(ball.y / hy, -1.0), 1.0)

    def clamp(v: float, lo: float, hi: float) -> float:
        return min(max(v, lo), hi)

    if role == "defenderSingle":
        goal_area_x = -hx + 0.6 * sx
        if ball.x < goal_area_x:  # guardPassOpportunities
            half = min(1.1 * sy, hy)
            return Point(goal_area_x, (half - 0.25 * sy) if ball_left else -(half - 0.25 * sy))
        return _cover_point(field, ball, hg if ball_left else -hg, params)
    if role in ("defenderLeft", "defenderRight"):
        return _cover_point(field, ball, hg if role == "defenderLeft" else -hg, params)
    if role == "center":
        x = clamp(ball.x - 1.0 * sx, own_pen + 0.5 * sx, opp_pen)
        return Point(x, clamp(0.5 * sy + rel_y * hy, -0.7 * hy, 0.7 * hy))
    if role in ("rightWing", "leftWing"):
        sign = 1.0 if role == "rightWing" else -1.0  # leftWing: the mirror
        off = hy / 6.0
        d = 1.0 if defensive else 0.0
        x = clamp(ball.x + 0.5 * sx - 2.0 * sx * d, own_pen, opp_pen)
        dev = clamp(sign * rel_y * hy, -off, hy)
        y = -hy + 3.0 * off - off * d + dev
        return Point(x, sign * y)
    if role == "backWing":
        x = clamp(ball.x - 2.5 * sx, own_pen, opp_pen / 10.0)
        return Point(x, clamp((-0.5 * sy if ball_left else 0.5 * sy) + rel_y * hy, -0.7 * hy, 0.7 * hy))
    if role == "frontWing":
        x = clamp(ball.x + 2.0 * sx, -opp_pen / 2.0, opp_pen)
        return Point(x, clamp(-0.5 * sy + rel_y * hy, -0.7 * hy, 0.7 * hy))
    # backupBallchaser: behind the ball, between it and the far post of our goal
    x = clamp(ball.x - 1.0 * sx, own_pen, opp_pen)
    return Point(x, clamp(ball.y + (-hg if ball_left else hg), -0.7 * hy, 0.7 * hy))


def keeper_position(field: FieldSpec, ball: Point, params: NaoDevilsParams = DEFAULT_NAODEVILS) -> Pose:
    """``calcOptPlayingPosition``: on the goal line, y the ball's scaled, away from the posts."""
    _, sy = scales(field)
    hx, hy, hg = field.half_length, field.half_width, 0.5 * field.goal_width
    y = min(max(ball.y / hy, -1.0), 1.0) * min(params.keeper_y * sy, hg - 0.1)
    x = -hx + max(params.keeper_line, max(0.0, 0.3 - abs(hg - abs(y))))
    heading = 0.0 if abs(y) <= hg - 0.25 else math.atan2(ball.y - y, ball.x - x)
    return Pose(x, y, heading)


def keeper_kick_direction(field: FieldSpec, ball: Point) -> float:
    """``updateBallchaserKeeper``: away from the goal, never back across it."""
    hx, hg = field.half_length, 0.5 * field.goal_width
    if ball.y > hg + 0.05:
        return math.atan2(ball.y - hg, ball.x + hx) + 0.25 * math.pi
    if ball.y < -hg - 0.05:
        return math.atan2(ball.y + hg, ball.x + hx) - 0.25 * math.pi
    return 0.75 * math.atan2(ball.y, ball.x + hx + 0.5)


def time_to_ball(poses: FloatArray, ball: Point, field: FieldSpec, params: NaoDevilsParams) -> FloatArray:
    """The ballchaser decision's distance: to the ball, plus a detour when the ball is behind the robot."""
    d = np.hypot(poses[:, 0] - ball.x, poses[:, 1] - ball.y)
    # "ball behind me": the robot stands between the ball and their goal
    gx, gy = field.half_length - ball.x, -ball.y
    n = max(math.hypot(gx, gy), 1e-9)
    ahead = ((poses[:, 0] - ball.x) * gx + (poses[:, 1] - ball.y) * gy) / n
    out: FloatArray = d + np.where(ahead > 0.0, params.behind_penalty, 0.0)
    return out


def _abs_wrap(x: FloatArray) -> FloatArray:
    """|x| wrapped into [0, pi]."""
    out: FloatArray = np.abs(np.mod(x + math.pi, 2.0 * math.pi) - math.pi)
    return out


def goals_heat(field: FieldSpec, pts: FloatArray) -> FloatArray:
    """``PositionInfoUtils::getGoalsHeat`` for each point: in [0, 1], higher nearer their goal."""
    sx, _ = scales(field)
    hx, hg = field.half_length, 0.5 * field.goal_width
    to_own_max = 0.5 * hx
    own = 1.0 - np.minimum(np.hypot(pts[:, 0] + hx, pts[:, 1]), to_own_max) / to_own_max
    a_left = np.arctan2(hg - pts[:, 1], hx - pts[:, 0])
    a_right = np.arctan2(-hg - pts[:, 1], hx - pts[:, 0])
    opening = _abs_wrap(a_left - a_right)
    opp = np.clip(opening / math.radians(60.0), 0.0, 1.0)
    opp = np.where(pts[:, 0] < 1.0 * sx, 0.0, opp)
    border = 1.0 - np.clip((hx - pts[:, 0]) / (2.0 * hx), 0.0, 1.0)
    out: FloatArray = (0.2 - 0.2 * own) + 0.6 * border + 0.2 * opp
    return out


def robot_heat(
    field: FieldSpec, pts: FloatArray, robots: FloatArray, goal: Point, reach: float
) -> tuple[FloatArray, FloatArray]:
    """``getRobotHeatForPosition``: (nearness of the nearest robot, best placement to kick on to ``goal``)."""
    if robots.shape[0] == 0:
        half = np.full(pts.shape[0], 0.5)
        return half, half.copy()
    dx = pts[:, 0][:, None] - robots[:, 0][None, :]
    dy = pts[:, 1][:, None] - robots[:, 1][None, :]
    d = np.hypot(dx, dy)
    diag = math.hypot(field.length, field.width)
    near = (1.0 - np.minimum(d.min(axis=1), diag) / diag) ** 2
    gx, gy = goal.x - pts[:, 0], goal.y - pts[:, 1]
    g = np.maximum(np.hypot(gx, gy), 1e-9)
    # the angle between the cell's direction to the goal and the robot's approach to the cell
    cos = (gx[:, None] * dx + gy[:, None] * dy) / (g[:, None] * np.maximum(d, 1e-9))
    diff = np.arccos(np.clip(cos, -1.0, 1.0))
    angle_mult = np.sqrt(1.0 - diff / math.pi)
    dist_mult = np.maximum(0.0, 1.0 - d / reach) ** 1.55
    out: FloatArray = (angle_mult * dist_mult).max(axis=1)
    return near, out


@dataclass(frozen=True, slots=True)
class KickScores:
    """Every kick's executable score, the chosen one, and its label."""

    index: int
    direction: float
    distance: float
    score: float
    mode: str
    targets: FloatArray
    scores: FloatArray


def target_scores(
    field: FieldSpec,
    a: FloatArray,
    dist: FloatArray,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    params: NaoDevilsParams = DEFAULT_NAODEVILS,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """(target score, targets (k, 2), into their goal) of kicks in directions ``a`` over ``dist``."""
    ux, uy = np.cos(a), np.sin(a)
    t = np.column_stack((ball.x + dist * ux, ball.y + dist * uy))
    hx, hy, hg = field.half_length, field.half_width, 0.5 * field.goal_width
    sx, _ = scales(field)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_for = np.where(ux > 1e-12, (hx - ball.x) / ux, np.inf)
        t_against = np.where(ux < -1e-12, (-hx - ball.x) / ux, np.inf)
    y_for = ball.y + np.where(np.isfinite(t_for), t_for, 0.0) * uy
    y_against = ball.y + np.where(np.isfinite(t_against), t_against, 0.0) * uy
    goal = (t_for <= dist) & (np.abs(y_for) <= hg)
    own_goal = (t_against <= dist) & (np.abs(y_against) <= hg)
    inside = (np.abs(t[:, 0]) <= hx) & (np.abs(t[:, 1]) <= hy)
    heat = goals_heat(field, t)
    ball_heat = float(goals_heat(field, np.array([[ball.x, ball.y]]))[0])
    theirs, ours = Point(hx, 0.0), Point(-hx, 0.0)
    reach = params.to_goal_reach * sx
    # the kicker's heat is taken from the ball: where it stands when it kicks (getSelfPose)
    self_near, self_goal = robot_heat(field, t, np.array([[ball.x, ball.y]]), theirs, reach)
    _, team_goal = robot_heat(field, t, mates, theirs, reach)
    opp_near, opp_goal = robot_heat(field, t, opponents, ours, reach)
    self_score = params.self_heat * self_near + params.self_to_goal_heat * self_goal
    team_score = params.teammates_to_goal_heat * team_goal
    position = (
        params.goals_heat * heat
        + np.maximum(self_score, team_score)
        + params.opponents_heat * opp_near
        + params.opponents_to_goal_heat * opp_goal
        + np.where(heat >= ball_heat, params.into_direction_of_goals, 0.0)
    )
    score = np.where(
        goal,
        params.into_goal,
        np.where(own_goal, params.into_own_goal, np.where(inside, position, params.outside)),
    )
    return score, t, goal


_WEIGHT_NAMES = (
    "into_goal",
    "into_own_goal",
    "outside",
    "goals_heat",
    "into_direction_of_goals",
    "self_heat",
    "self_to_goal_heat",
    "teammates_to_goal_heat",
    "opponents_heat",
    "opponents_to_goal_heat",
)


@njit(cache=True)
def _heat_at(
    px: float, py: float, rx: np.ndarray, ry: np.ndarray, gx: float, gy: float, reach: float, diag: float
) -> tuple[float, float]:
    """:func:`robot_heat` at one point, the same arithmetic."""
    n = rx.shape[0]
    if n == 0:
        return 0.5, 0.5
    dmin = math.inf
    best = 0.0
    tx, ty = gx - px, gy - py
    tn = max(math.sqrt(tx * tx + ty * ty), 1e-9)
    for j in range(n):
        dx, dy = px - rx[j], py - ry[j]
        d = math.sqrt(dx * dx + dy * dy)
        dmin = min(dmin, d)
        cos = (tx * dx + ty * dy) / (tn * max(d, 1e-9))
        cos = min(max(cos, -1.0), 1.0)
        angle_mult = math.sqrt(1.0 - math.acos(cos) / math.pi)
        dist_mult = max(0.0, 1.0 - d / reach) ** 1.55
        best = max(best, angle_mult * dist_mult)
    near = 1.0 - min(dmin, diag) / diag
    return near * near, best


@njit(cache=True)
def _goals_heat_at(px: float, py: float, hx: float, hg: float, sx: float) -> float:
    """:func:`goals_heat` at one point, the same arithmetic."""
    to_own_max = 0.5 * hx
    own = 1.0 - min(math.sqrt((px + hx) ** 2 + py * py), to_own_max) / to_own_max
    a = math.atan2(hg - py, hx - px) - math.atan2(-hg - py, hx - px)
    opening = abs(((a + math.pi) % (2.0 * math.pi)) - math.pi)
    opp = min(max(opening / math.radians(60.0), 0.0), 1.0)
    if px < 1.0 * sx:
        opp = 0.0
    border = 1.0 - min(max((hx - px) / (2.0 * hx), 0.0), 1.0)
    return (0.2 - 0.2 * own) + 0.6 * border + 0.2 * opp


@njit(cache=True)
def _kernel(
    a: np.ndarray,
    dist: np.ndarray,
    bx: float,
    by: float,
    mates: np.ndarray,
    opps: np.ndarray,
    hx: float,
    hy: float,
    hg: float,
    sx: float,
    reach: float,
    w: np.ndarray,
    block_base: float,
    speed_ratio: float,
    softness: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(target score, P(path free), targets, into their goal) of every kick: target_scores + path_free."""
    k = a.shape[0]
    score = np.empty(k)
    free = np.ones(k)
    targets = np.empty((k, 2))
    goal = np.zeros(k, dtype=np.bool_)
    diag = math.sqrt((2.0 * hx) ** 2 + (2.0 * hy) ** 2)
    ball_heat = _goals_heat_at(bx, by, hx, hg, sx)
    selfx = np.array([bx])
    selfy = np.array([by])
    mx, my = mates[:, 0].copy(), mates[:, 1].copy()
    ox, oy = opps[:, 0].copy(), opps[:, 1].copy()
    for i in range(k):
        ux, uy = math.cos(a[i]), math.sin(a[i])
        tx, ty = bx + dist[i] * ux, by + dist[i] * uy
        targets[i, 0], targets[i, 1] = tx, ty
        into, own = False, False
        if ux > 1e-12:
            t = (hx - bx) / ux
            into = t <= dist[i] and abs(by + t * uy) <= hg
        if ux < -1e-12:
            t = (-hx - bx) / ux
            own = t <= dist[i] and abs(by + t * uy) <= hg
        goal[i] = into
        if into:
            score[i] = w[0]
        elif own:
            score[i] = w[1]
        elif abs(tx) > hx or abs(ty) > hy:
            score[i] = w[2]
        else:
            heat = _goals_heat_at(tx, ty, hx, hg, sx)
            s_near, s_goal = _heat_at(tx, ty, selfx, selfy, hx, 0.0, reach, diag)
            _, m_goal = _heat_at(tx, ty, mx, my, hx, 0.0, reach, diag)
            o_near, o_goal = _heat_at(tx, ty, ox, oy, -hx, 0.0, reach, diag)
            pos = w[3] * heat + max(w[5] * s_near + w[6] * s_goal, w[7] * m_goal)
            pos += w[8] * o_near + w[9] * o_goal
            if heat >= ball_heat:
                pos += w[4]
            score[i] = pos
        # passing.path_free for this roll
        length = dist[i]
        p = 1.0
        for j in range(ox.shape[0]):
            ex, ey = ox[j] - bx, oy[j] - by
            s = min(max(ex * ux + ey * uy, 0.0), length)
            px, py = ex - s * ux, ey - s * uy
            d = math.sqrt(px * px + py * py)
            z = min(max((d - (block_base + speed_ratio * s)) / softness, -50.0), 50.0)
            p *= 1.0 / (1.0 + math.exp(-z))
        free[i] = p
    return score, free, targets, goal


def score_kicks(
    field: FieldSpec,
    angles: FloatArray,
    dists: FloatArray,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    params: NaoDevilsParams = DEFAULT_NAODEVILS,
    time_probability: FloatArray | None = None,
) -> KickScores:
    """The recommended kick (see the module docstring); kicks are angle-major: k = i_angle * n_dist + i_dist.

    ``time_probability`` (one per direction, :func:`time_probability`; default 1): the chance the
    kicker lines the kick up before an opponent steals the ball.  Compiled (:func:`_kernel`);
    :func:`target_scores` and ``passing.path_free`` are the numpy reference it is tested against.
    """
    na, nd = angles.shape[0], dists.shape[0]
    a = np.repeat(angles, nd)
    dist = np.tile(dists, na)
    sx, _ = scales(field)
    w = np.array([getattr(params, n) for n in _WEIGHT_NAMES], dtype=np.float64)
    score, success, t, goal = _kernel(
        a,
        dist,
        ball.x,
        ball.y,
        np.ascontiguousarray(mates, dtype=np.float64).reshape(-1, 2),
        np.ascontiguousarray(opponents, dtype=np.float64).reshape(-1, 2),
        field.half_length,
        field.half_width,
        0.5 * field.goal_width,
        sx,
        params.to_goal_reach * sx,
        w,
        BLOCK_BASE,
        SPEED_RATIO,
        SOFTNESS,
    )
    # the probability cone: each kick's target score averaged with those of the neighbouring
    # directions, weights 1-2-1 (ScoreFunctions::scoreSelectableShot); with the default 60
    # directions a step is 6 degrees, about one sigma of a realistic kick
    grid = score.reshape(na, nd)
    cone = ((np.roll(grid, 1, axis=0) + 2.0 * grid + np.roll(grid, -1, axis=0)) / 4.0).ravel()
    # P(success): lined up in time (getTimeProbability) x the roll not intercepted (ours)
    if time_probability is not None:
        success = success * np.repeat(time_probability, nd)
    no_success = params.opponents_heat + params.opponents_to_goal_heat
    executable = success * cone + (1.0 - success) * no_success
    k = int(np.argmax(executable))
    mode = "shoot" if goal[k] else "kick"
    return KickScores(k, float(a[k]), float(dist[k]), float(executable[k]), mode, t, executable)


def time_probability(
    angles: FloatArray, ball: Point, me: Pose, opponents: FloatArray, body: BodySpec, params: NaoDevilsParams
) -> FloatArray:
    """``ProbabilityFunctions::getTimeProbability`` per kick direction.

    The kicker's time (``PathUtils::getPathTime`` to the kick pose: the walk, longer by up to a
    half circle round the ball when it must get round it (beyond 90 degrees), and the turn,
    plus the kick itself) against the time until the opponent nearest the ball reaches it;
    P = 0.5 +- 0.5 (1 - 2^(-2/3 |dt|)), floored at 0.2 ("there can always be something wrong with
    the opponent").  1 when no opponent is within ``danger`` of the ball.
    """
    if opponents.shape[0] == 0:
        return np.ones(angles.shape[0])
    d_opp = float(np.hypot(opponents[:, 0] - ball.x, opponents[:, 1] - ball.y).min())
    if d_opp > params.danger:
        return np.ones(angles.shape[0])
    st = kick_standoff(body)
    px, py = ball.x - st * np.cos(angles), ball.y - st * np.sin(angles)
    to_ball = math.atan2(ball.y - me.y, ball.x - me.x)
    around = np.abs(np.mod(to_ball - angles + math.pi, 2.0 * math.pi) - math.pi)  # 0: already behind it
    factor = np.clip((around - 0.5 * math.pi) / (0.5 * math.pi), 0.0, 1.0)
    walk = np.hypot(px - me.x, py - me.y) + factor * math.pi * st
    turn = np.abs(np.mod(angles - me.theta + math.pi, 2.0 * math.pi) - math.pi)
    ours = walk / body.max_forward + turn / body.max_turn + body.kick_duration
    theirs = max(d_opp - BLOCK_BASE, 0.0) / body.max_forward
    f = 1.0 - np.power(2.0, -(2.0 / 3.0) * np.abs(ours - theirs))
    p = np.where(ours > theirs, 0.5 - 0.5 * f, 0.5 + 0.5 * f)
    out: FloatArray = 0.2 + 0.8 * p
    return out


class NaoDevilsBrain(TeamBrain):
    params: NaoDevilsParams = DEFAULT_NAODEVILS

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.commitment: Commitment[KickScores] = Commitment()
        #: TacticProvider's defensiveBehavior: after the ball last moved towards our half.
        self.defensive = False
        _, dists = kick_set(preset.decision)
        n = self.params.directions
        self.angles: FloatArray = np.arange(n, dtype=np.float64) * (2.0 * math.pi / n)
        # recommendedKickProvider.cfg's kickNames are three real kicks, no dribble: the preset's
        # kicks without the shortest
        self.dists: FloatArray = (
            np.asarray(dists, dtype=np.float64)[1:] if len(dists) > 1 else np.asarray(dists)
        )

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        b = clamp_ball(self.field, ball)
        vx = perception.ball_velocity.x
        if vx < -self.params.direction_speed:
            self.defensive = True
        elif vx > self.params.direction_speed:
            self.defensive = False
        me = perception.me.number
        everyone = sorted(
            (r.number, r.pose.point) for r in (perception.me, *perception.teammates) if not r.penalised
        )
        poses = np.array([(p.x, p.y) for _, p in everyone], dtype=np.float64).reshape(-1, 2)
        times = time_to_ball(poses, b, self.field, self.params)
        chaser = everyone[int(np.argmin(times))][0] if everyone else me
        if self.goalie or is_goalie(perception.me):
            if chaser == me and own_penalty_area(self.field).contains(b):
                direction = keeper_kick_direction(self.field, b)
                cmd = approach_and_kick(perception, self.body, b, direction, self.max_kick)
                chosen = KickCandidate(ideal_target(b, direction, self.max_kick), 0.0)
                return cmd, Annotation("G", chosen_kick=chosen, positioning_target=b, mode="clear")
            pose = keeper_position(self.field, b, self.params)
            cmd = go_to(perception, self.body, pose, (), GOALIE_WALK)
            return cmd, Annotation("G", positioning_target=pose.point, mode="keeper")
        players = field_players(perception)
        if not players:
            return self.chase(perception, b)
        fp = np.array([(p.x, p.y) for _, p in players], dtype=np.float64)
        ball_chaser = players[int(np.argmin(time_to_ball(fp, b, self.field, self.params)))][0]
        if ball_chaser == me:
            return self.chase(perception, b)
        roles = role_selection(len(players), self.defensive)
        spots = [role_position(r, self.field, b, self.defensive, self.params) for r in roles]
        cost = np.hypot(
            fp[:, None, 0] - np.array([s.x for s in spots])[None, :],
            fp[:, None, 1] - np.array([s.y for s in spots])[None, :],
        )
        rows, cols = linear_sum_assignment(cost)
        mine = {players[r][0]: c for r, c in zip(rows.tolist(), cols.tolist(), strict=True)}
        k = mine.get(me, 0)
        target = on_field(spots[k], self.field.half_length, self.field.half_width, 0.1)
        cmd = face_ball_at(perception, self.body, target, b)
        return cmd, Annotation("P", positioning_target=target, mode=roles[k])

    def chase(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        opps = opponents_xy(perception)
        on_time = time_probability(self.angles, ball, perception.me.pose, opps, self.body, self.params)
        c = score_kicks(
            self.field, self.angles, self.dists, ball, mates_xy(perception), opps, self.params, on_time
        )
        c = self.commitment.keep(perception.me.pose.point, ball, c, c.mode == "shoot")
        cmd = approach_and_kick(perception, self.body, ball, c.direction, c.distance)
        chosen = KickCandidate(ideal_target(ball, c.direction, c.distance), c.score)
        return cmd, Annotation("K", chosen_kick=chosen, mode=c.mode)


def make_naodevils(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> NaoDevilsBrain:
    return NaoDevilsBrain(number, preset, rng, body or BodySpec())
