"""A RoboTeam Twente team (SSL): plays chosen by score, roles dealt by priority, scored grid positions.

After RoboTeam Twente's AI, github.com/RoboTeamTwente/roboteam_ai, commit 231fd3b (2022-11-28);
files read: ``src/STPManager.cpp`` (the play list and its order, the keep-or-decide loop),
``src/stp/PlayDecider.cpp`` (``decideBestPlay``), ``src/stp/Play.cpp`` (``initialize``, ``update``,
``isValidPlayToKeep``: roles are dealt when a play starts, targets recomputed every tick),
``src/utilities/Dealer.cpp`` (``distribute``, ``getScoreMatrix``, the flag scores and weights,
``costForDistance``), the normal-play plays ``src/stp/plays/offensive/Attack.cpp``,
``AttackingPass.cpp``, ``src/stp/plays/defensive/DefendShot.cpp``, ``DefendPass.cpp`` (roles, flags,
``score``, ``calculateInfoForRoles``, ``shouldEndPlay``), ``KeeperKickBall.cpp`` (its conditions only),
``src/stp/computations/PositionComputations.cpp`` (``getPosition``, ``determineWallPositions``,
``getBallBlockPosition``), ``PositionScoring.cpp``, ``PassComputations.cpp`` (``calculatePass``,
``pointIsValidPassLocation``, ``scorePass``, the travel times), ``GoalComputations.cpp``
(``calculateGoalTarget``, ``getAimPoints``), the evaluations ``stp/evaluations/position/``
(``OpennessEvaluation``, ``LineOfSightEvaluation``, ``GoalShotEvaluation``, ``BlockingEvaluation``)
and ``global/`` (``TheyHaveBall``, ``WeHaveBall``, ``BallNotInOurDefenseAreaAndStill``),
``include/roboteam_ai/stp/constants/GeneralizationConstants.h`` (the score profiles),
``src/stp/constants/ControlConstants.cpp``, ``src/utilities/Constants.cpp`` (has-ball distance and
angle), ``src/world/Field.cpp`` (the nine field grids), the tactics ``BlockBall.cpp``,
``BlockRobot.cpp`` and the roles ``Attacker``, ``Passer``, ``PassReceiver``, ``Harasser``,
``BallDefender`` (which tactics they run).

What we took:

* **Play selection** (``STPManager``, ``PlayDecider``): the running play is kept while its keep
  conditions hold and it has not ended; otherwise every play whose start conditions hold is scored
  (0-255) and the best one starts (the first in RoboTeam's list on ties: AttackingPass, Attack,
  Defend Shot, Defend Pass).  Scores: *Attack* the goal-shot score of the ball's position;
  *AttackingPass* the best pass's ``scorePass`` (goal shot x line of sight x openness x 0.9);
  *Defend Shot* 255 when they have the ball, else 0; *Defend Pass* 255 x (their ball-nearest robot's
  distance from our goal line / L) x its share of our goal hidden by our robots.  Attack and
  AttackingPass need "they do not have the ball", Defend Pass "they have it"; Attack ends when the
  striker has kicked, AttackingPass when the receiver has the ball, when the kicked ball is slow,
  or when a pass 5 % better than the planned one appears before the kick; Defend Shot ends when we
  have the ball.
* **Roles** (``Dealer::distribute``): dealt when the play starts, priority by priority (keeper,
  required, high, medium, low), each priority by the Hungarian method on the cost
  (distance cost + sum of weighted flag costs) / (sum of weights + 1), distances over the field's
  diagonal, weights 1000 / 100 / 5 / 1 / 0.5; a role's distance is to its target as known when
  the play starts (the roles that get their target only once a robot holds them have none).
* **Role targets**, every think: *waller* the wall along our defence area (two robot radii out,
  across the ball's line to our goal, robots 0.5 radius apart); *ball blocker* where the ball's
  line (its roll, else the heading of an opponent within 1 m of it, else its line to our goal)
  meets our defence area grown by 1 m; *pass defender* / *midfielder* (BallDefender, BlockBall) 4
  robot radii from an opponent towards the ball, the opponents nearest our goal first (the one
  nearest the ball left out); *defender* (Defend Pass) 40 % of the way from a goal post to the
  ball, *defender helper* half way from the two opponents nearest our goal, *robot defender*
  (BlockRobot, close) half way from the opponent nearest the ball to our goal centre (RoboTeam's
  "3 radii + its speed" falls to half way under its own 4-radii guard);
  *attacker* / *offender* / *attacking midfielder* the best point of a field grid (the nine
  thirds-by-thirds cells, 3 x 3 points each) by the OffensivePosition profile (open 1, line of
  sight 0.5, goal shot 0.5); *striker* kicks with the longest kick at the middle of the longest
  open stretch of their goal (RoboTeam's aim points 5 % of the goal + 2 degrees inside the posts,
  then 0.4 m off each post); *passer* kicks to the pass location, then blocks (a middle-grid point by
  the BlockingPosition profile); *receiver* waits at the pass location, then on the ball's path;
  *harasser* goes for the ball, or, when the opponent is between it and the ball (more than 60
  degrees round), to 0.5 m from that opponent on its ball side.  Its GetBall ends with the ball
  held, which ends Defend Shot and (the nearest robot) makes it the next play's striker: here it
  kicks as the striker does.
* **Goal visibility** (``getPercentageOfGoalVisibleFromPoint``, ``getVisiblePartsOfGoal``): the
  shadows of robot + ball discs; their robots only for our goal shots and the striker's aim, ours
  only (less our robot with the enemy's number: RoboTeam's id test is not by team) for Defend Pass.
* **Pass** (``calculatePass``): over a 9 x 9 grid of the field, points at least 2 m from the ball,
  with a line-of-sight score of at least 10, outside both defence areas by 0.5 m, that a team-mate
  (not the passer, not the keeper) reaches (2 s a metre) before the ball (the passer's walk and
  turn, then the roll), scored by the AttackingPass profile (open 0.5, line of sight 1, goal shot
  1); the receiver is our robot nearest the point.  With no point, RoboTeam's fallback is the
  receiver "furthest" forward by a ``max_element`` whose comparison picks the rearmost one; kept.

Ours: every distance is RoboTeam's (division A, 12 m field) scaled by L / 12, except the robot
radius, which is our body's; the ball speed limits (0.5 m/s "slow") are scaled the same way.
"Has the ball" is the ball within our radius + ball + 3 cm of a robot and 0.1 pi of its heading
(RoboTeam: 0.12 m and the dribbler's sensor).  The goal visibility is sampled at 41 points of the
goal line (RoboTeam intersects the robots' shadows exactly).  Grid points are the cells'
centres (the ``Grid`` class is in roboteam_utils, not read).  Points are projected onto the field
and out of our defence area by clamping (``projectPointToValidPositionOnLine`` not read).  Left out:
KeeperKickBall (the ball still in our defence area: the shared goalie clears it, and the field
players play the decider's fallback, Defend Shot), the referee plays, chips, dribbling and
interception control; the keeper is the shared goalie; every robot runs the whole play machine
on its own world model (RoboTeam's AI is central).  The striker keeps its aim while lining up the
kick (the shared kicker commitment).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field

import numpy as np
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, unit
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.spec import BallSpec
from soccermdp.domain.sim.types import (
    BALL_RADIUS,
    Annotation,
    BodySpec,
    KickCandidate,
    Perception,
    RobotCommand,
    SeenRobot,
)
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.aim import Commitment
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.helios import roll_times
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.squad import face_ball_at, on_field
from soccermdp.domain.teams.striker import guard, ideal_target


@dataclass(frozen=True, slots=True)
class ScoreProfile:
    """Weights of the four position scores (``GeneralizationConstants.h``)."""

    open: float
    line_of_sight: float
    goal_shot: float
    blocking: float


SAFE_POSITION = ScoreProfile(1.0, 1.0, 0.0, 0.5)
OFFENSIVE_POSITION = ScoreProfile(1.0, 0.5, 0.5, 0.0)
BLOCKING_POSITION = ScoreProfile(0.0, 0.5, 0.0, 1.0)
ATTACKING_PASS = ScoreProfile(0.5, 1.0, 1.0, 0.0)
LINE_OF_SIGHT = ScoreProfile(0.0, 1.0, 0.0, 0.0)
OPEN = ScoreProfile(1.0, 0.0, 0.0, 0.0)
GOAL_SHOT = ScoreProfile(0.0, 0.0, 1.0, 0.0)

#: Dealer priorities, in the order they are dealt, and their weights (``getWeightForPriority``).
KEEPER, REQUIRED, HIGH, MEDIUM, LOW = 4, 3, 2, 1, 0
WEIGHT = {LOW: 0.5, MEDIUM: 1.0, HIGH: 5.0, REQUIRED: 100.0, KEEPER: 1000.0}
#: Dealer flags that cost something here (the kicker / ball-sensor flags cost 0: all robots have them).
CLOSE_TO_BALL, CLOSE_TO_OUR_GOAL, CLOSE_TO_THEIR_GOAL, CLOSEST_TO_BALL, FREE = range(5)


@dataclass(frozen=True, slots=True)
class RoboteamParams:
    #: RoboTeam's field length (division A), the scale of every distance.
    reference_length: float = 12.0
    #: "Has the ball": within our radius + ball + this (m) of the robot centre ...
    has_ball_gap: float = 0.03
    #: ... and within this angle (rad) of its heading (``HAS_BALL_ANGLE``).
    has_ball_angle: float = 0.1 * math.pi
    #: The ball is "moving slowly" under this (m/s at 12 m; ``BALL_IS_MOVING_SLOW_LIMIT``).
    slow_ball: float = 0.5
    #: The ball is "still" under this (m/s at 12 m; ``BALL_STILL_VEL``).
    still_ball: float = 0.1
    #: An opponent this near (m at 12 m) the ball aims it (``ENEMY_CLOSE_TO_BALL_DISTANCE``).
    enemy_close: float = 1.0
    #: The ball blocker stands this far (m at 12 m) out of our defence area.
    blocker_gap: float = 1.0
    #: Passes shorter than this (m at 12 m) are not passes (``MINIMUM_PASS_DISTANCE``).
    min_pass: float = 2.0
    #: Pass points stay this far (m at 12 m) out of the defence areas.
    pass_area_gap: float = 0.5
    #: A pass point needs at least this line-of-sight score.
    min_line_of_sight: int = 10
    #: Pass grid (points a side) and the risk factor of ``scorePass``.
    pass_grid: int = 9
    pass_penalty: float = 0.9
    #: AttackingPass ends before the kick for a pass this much better than the planned one.
    better_pass: float = 1.05
    #: Points per side of a field grid cell (3 x 3 cells).
    cell_points: int = 3
    #: RoboTeam's robots walk 2 s a metre (``calculateRobotTravelTime``) at 12 m.
    seconds_per_metre: float = 2.0
    #: The harasser goes round an opponent between it and the ball past this angle (rad).
    harass_angle: float = math.pi / 3.0
    #: ... to this far (m at 12 m) from the opponent on its ball side.
    harass_gap: float = 0.5
    #: Their goal posts' margins for the striker's aim (m at 12 m) after the aim points.
    post_margin: float = 0.4
    #: Samples of a goal line for the visibility.
    goal_samples: int = 41


DEFAULT_ROBOTEAM = RoboteamParams()


def scale(field: FieldSpec, p: RoboteamParams = DEFAULT_ROBOTEAM) -> float:
    return field.length / p.reference_length


# ---------------------------------------------------------------------------------------------
# Position scores (PositionScoring.cpp and the evaluations), each an int in 0..255 as RoboTeam's.


def _u8(x: FloatArray) -> np.ndarray:
    return np.clip((x * 255.0).astype(np.int64), 0, 255)


def goal_visibility(
    field: FieldSpec, points: FloatArray, robots: FloatArray, radius: float, ours: bool, samples: int
) -> FloatArray:
    """Share (0..1) of a goal mouth seen from each point past robot discs of ``radius``.

    ``ours``: our goal (x = -L/2), else theirs.  A goal sample is hidden when a robot's centre is
    within ``radius`` of the segment from the point to it, strictly between the two."""
    gx = -field.half_length if ours else field.half_length
    g = 0.5 * field.goal_width
    ys = np.linspace(-g, g, samples)
    if robots.shape[0] == 0:
        return np.ones(points.shape[0])
    px, py = points[:, 0][:, None, None], points[:, 1][:, None, None]
    vx, vy = gx - px, ys[None, :, None] - py  # (P, S, 1)
    length = np.sqrt(vx * vx + vy * vy)
    safe = np.maximum(length, 1e-9)
    rx, ry = robots[:, 0][None, None, :] - px, robots[:, 1][None, None, :] - py  # (P, 1, K)
    along = (rx * vx + ry * vy) / safe
    off = np.abs(rx * vy - ry * vx) / safe
    hidden = ((along > 1e-6) & (along < length) & (off < radius)).any(axis=2)
    out: FloatArray = 1.0 - hidden.mean(axis=1)
    return out


def goal_angle(field: FieldSpec, points: FloatArray, ours: bool) -> FloatArray:
    """The angle (rad) a goal mouth spans seen from each point."""
    gx = -field.half_length if ours else field.half_length
    g = 0.5 * field.goal_width
    a1 = np.arctan2(g - points[:, 1], gx - points[:, 0])
    a2 = np.arctan2(-g - points[:, 1], gx - points[:, 0])
    d: FloatArray = np.abs((a1 - a2 + np.pi) % (2 * np.pi) - np.pi)
    return d


def _angle_diff(ax: FloatArray, ay: FloatArray, bx: FloatArray, by: FloatArray) -> FloatArray:
    a = np.arctan2(ay, ax) - np.arctan2(by, bx)
    out: FloatArray = np.abs((a + np.pi) % (2 * np.pi) - np.pi)
    return out


@dataclass(slots=True)
class Scorer:
    """The position scores of one world (field, ball, robots), as ``PositionScoring`` computes them."""

    field: FieldSpec
    ball: Point
    opponents: FloatArray
    #: The robots whose shadows hide their goal: theirs only (``getPercentageOfGoalVisibleFromPoint``
    #: with ``ourTeam``, ``getVisiblePartsOfGoal``: our robots are discarded).
    robots: FloatArray
    radius: float
    samples: int
    _max_angle: float = dc_field(init=False)

    def __post_init__(self) -> None:
        area = own_penalty_area(self.field)  # their penalty point: the middle of their area's front line
        penalty_point = np.array([[self.field.half_length - (area.front - area.goal_line), 0.0]])
        self._max_angle = float(goal_angle(self.field, penalty_point, False)[0])

    def open(self, pts: FloatArray) -> np.ndarray:
        r = self.field.length / 4.0
        if self.opponents.shape[0] == 0:
            return np.full(pts.shape[0], 255)
        d = np.hypot(pts[:, 0][:, None] - self.opponents[:, 0], pts[:, 1][:, None] - self.opponents[:, 1])
        pen = np.where(d < r, (1.0 - d / r) ** 2, 0.0).sum(axis=1)
        return _u8(1.0 - pen)

    def _rays(self, pts: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        bx, by = self.ball.x, self.ball.y
        pd = np.hypot(pts[:, 0] - bx, pts[:, 1] - by)
        ed = np.hypot(self.opponents[:, 0] - bx, self.opponents[:, 1] - by)
        ang = _angle_diff(
            (pts[:, 0] - bx)[:, None],
            (pts[:, 1] - by)[:, None],
            (self.opponents[:, 0] - bx)[None, :],
            (self.opponents[:, 1] - by)[None, :],
        )
        return pd, ed, ang

    def line_of_sight(self, pts: FloatArray) -> np.ndarray:
        if self.opponents.shape[0] == 0:
            return np.full(pts.shape[0], 255)
        pd, ed, ang = self._rays(pts)
        outer = math.pi / 6.0
        fade = np.clip(-(ed[None, :] - pd[:, None]) / (8.0 * self.radius) + 0.5, 0.0, 1.0)
        pen = np.where(ang < outer, ((outer - ang) / outer) ** 2 * fade, 0.0).sum(axis=1)
        return _u8(1.0 - pen)

    def blocking(self, pts: FloatArray) -> np.ndarray:
        if self.opponents.shape[0] == 0:
            return np.zeros(pts.shape[0], dtype=np.int64)
        pd, ed, ang = self._rays(pts)
        outer = math.pi / 6.0
        s = np.where((ed[None, :] > pd[:, None]) & (ang < outer), ((outer - ang) / outer) ** 2 / 2.0, 0.0)
        return _u8(s.sum(axis=1))

    def goal_shot(self, pts: FloatArray) -> np.ndarray:
        # shadows of robot discs of radius robot + ball (``getBlockadesMappedToGoal``)
        vis = goal_visibility(self.field, pts, self.robots, self.radius + BALL_RADIUS, False, self.samples)
        ang = goal_angle(self.field, pts, False)
        return _u8(np.sqrt(np.clip(ang / self._max_angle, 0.0, None)) * vis)

    def score(self, pts: FloatArray, profile: ScoreProfile) -> np.ndarray:
        total = np.zeros(pts.shape[0])
        weight = 0.0
        for w, f in (
            (profile.goal_shot, self.goal_shot),
            (profile.line_of_sight, self.line_of_sight),
            (profile.open, self.open),
            (profile.blocking, self.blocking),
        ):
            if w > 0:
                total = total + f(pts) * w
                weight += w
        return (total / weight).astype(np.int64)


# ---------------------------------------------------------------------------------------------
# Field geometry


def valid_position(field: FieldSpec, pts: FloatArray, area_gap: float) -> np.ndarray:
    """Inside the field and outside both defence areas grown by ``area_gap``."""
    hx, hy = field.half_length, field.half_width
    area = own_penalty_area(field)
    depth, hw = area.front - area.goal_line, area.half_width
    inside = (np.abs(pts[:, 0]) <= hx) & (np.abs(pts[:, 1]) <= hy)
    in_area = (np.abs(pts[:, 0]) >= hx - depth - area_gap) & (np.abs(pts[:, 1]) <= hw + area_gap)
    out: np.ndarray = inside & ~in_area
    return out


def cell_grid(field: FieldSpec, column: int, row: int, n: int) -> FloatArray:
    """Points of field grid cell (``column`` 0 back .. 2 front, ``row`` 0 left (+y) .. 2 right)."""
    cl, cw = field.length / 3.0, field.width / 3.0
    x0 = -field.half_length + column * cl
    y0 = field.half_width - (row + 1) * cw
    xs = x0 + (np.arange(n) + 0.5) * cl / n
    ys = y0 + (np.arange(n) + 0.5) * cw / n
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    return np.column_stack((gx.ravel(), gy.ravel()))


def best_grid_point(scorer: Scorer, pts: FloatArray, profile: ScoreProfile, area_gap: float = 0.0) -> Point:
    """``getPosition``: the best-scoring valid point (the first on ties); (0, 0) if none scores above 0."""
    ok = valid_position(scorer.field, pts, area_gap)
    if not ok.any():
        return Point(0.0, 0.0)
    cand = pts[ok]
    s = scorer.score(cand, profile)
    k = int(np.argmax(s))
    if s[k] <= 0:
        return Point(0.0, 0.0)
    return Point(float(cand[k, 0]), float(cand[k, 1]))


def enter_rect(start: Point, end: Point, x0: float, x1: float, y0: float, y1: float) -> Point | None:
    """Where the segment ``start``-``end`` first enters the rectangle (None: never, or starts inside)."""
    dx, dy = end.x - start.x, end.y - start.y
    t0, t1 = 0.0, 1.0
    for p, q in ((-dx, start.x - x0), (dx, x1 - start.x), (-dy, start.y - y0), (dy, y1 - start.y)):
        if p == 0.0:
            if q < 0.0:
                return None
            continue
        t = q / p
        if p < 0.0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
    if t0 > t1 or t0 <= 0.0:
        return None
    return Point(start.x + t0 * dx, start.y + t0 * dy)


def grown_area(field: FieldSpec, gap: float) -> tuple[float, float, float, float]:
    a = own_penalty_area(field)
    return a.goal_line - 1.0, a.front + gap, -a.half_width - gap, a.half_width + gap


def wall_positions(field: FieldSpec, ball: Point, n: int, radius: float) -> list[Point]:
    """``determineWallPositions``: ``n`` wall spots along our defence area, across the ball's line."""
    if n <= 0:
        return []
    spacing, gap = 0.5 * radius, 2.0 * radius
    hx, hy = field.half_length, field.half_width
    b = Point(min(max(ball.x, -hx), hx), min(max(ball.y, -hy), hy))
    area = own_penalty_area(field)
    goal = Point(-hx, 0.0)
    x0, x1, y0, y1 = grown_area(field, gap)
    hit = enter_rect(b, goal, x0, x1, y0, y1)
    proj = hit if hit is not None else Point(-hx, -area.half_width)
    if b.x < area.front:  # beside the area: a line along its side
        y = -(area.half_width + gap) if b.y < 0 else area.half_width + gap
        origin, direction = Point(proj.x, y), (1.0, 0.0)
        proj = Point(proj.x, y) if hit is None or abs(proj.y) < abs(y) else proj
    elif abs(b.y) < area.half_width:  # in front of it: a line across the field
        origin, direction = Point(area.front + gap, 0.0), (0.0, 1.0)
    else:  # a line through the crossing, perpendicular to the ball's line to our goal
        ux, uy = unit(goal.x - b.x, goal.y - b.y)
        origin, direction = proj, (-uy, ux)
    # the points of the line at distance rho from proj (a circle meets a line in at most two)
    ox, oy = origin.x - proj.x, origin.y - proj.y
    dx, dy = direction
    along0 = ox * dx + oy * dy
    foot = (ox - along0 * dx, oy - along0 * dy)
    h2 = foot[0] ** 2 + foot[1] ** 2

    def on_circle(rho: float) -> list[Point]:
        if rho * rho < h2:
            return []
        s = math.sqrt(rho * rho - h2)
        return [Point(proj.x + foot[0] + k * s * dx, proj.y + foot[1] + k * s * dy) for k in (-1.0, 1.0)]

    out: list[Point] = []
    i = 1
    if n % 2 == 0:
        j = 1
        while len(out) < n and i < 50:
            out += on_circle((i - 0.5) * spacing + j * radius)
            j += 2
            i += 1
    else:
        out.append(proj)
        while len(out) < n and i < 50:
            out += on_circle(i * 2.0 * radius + spacing * i)
            i += 1
    if b.x < area.front:
        out.sort(key=lambda p: p.x, reverse=b.y >= 0)
    else:
        out.sort(key=lambda p: p.y)
    return out[:n]


def ball_block_position(
    field: FieldSpec,
    ball: Point,
    velocity: Point,
    enemy: SeenRobot | None,
    s: float,
    p: RoboteamParams = DEFAULT_ROBOTEAM,
) -> Point:
    """``getBallBlockPosition``: where the ball's line meets our defence area grown by 1 m."""
    gap = p.blocker_gap * s
    x0, x1, y0, y1 = grown_area(field, gap)
    if x0 <= ball.x <= x1 and y0 <= ball.y <= y1:
        return ball
    far = field.length
    if math.hypot(velocity.x, velocity.y) > p.slow_ball * s:
        ux, uy = unit(velocity.x, velocity.y)
        hit = enter_rect(ball, Point(ball.x + far * ux, ball.y + far * uy), x0, x1, y0, y1)
        if hit is not None:
            return hit
    if enemy is not None and enemy.pose.point.distance_to(ball) < p.enemy_close * s:
        e = enemy.pose
        hit = enter_rect(
            e.point, Point(e.x + far * math.cos(e.theta), e.y + far * math.sin(e.theta)), x0, x1, y0, y1
        )
        if hit is not None:
            return hit
    hit = enter_rect(ball, Point(-field.half_length, 0.0), x0, x1, y0, y1)
    return hit if hit is not None else ball


def block_ball(ball: Point, defend: Point, distance: float, radius: float) -> Point:
    """``BlockBall``: ``distance`` (at least 4 robot radii) from ``defend`` towards the ball."""
    d = max(4.0 * radius, distance)
    ux, uy = unit(ball.x - defend.x, ball.y - defend.y)
    return Point(defend.x + d * ux, defend.y + d * uy)


def block_robot_close(enemy: Point, target: Point, radius: float) -> Point:
    """``BlockRobot`` CLOSE: 3 robot radii (+ the enemy's speed, unseen here: 0) from the enemy towards
    ``target``, but RoboTeam's guard "under 4 radii, or the target nearer: half way" makes it half way."""
    length = enemy.distance_to(target)
    d = 3.0 * radius
    if d < 4.0 * radius or length < d:
        d = length / 2.0
    ux, uy = unit(target.x - enemy.x, target.y - enemy.y)
    return Point(enemy.x + d * ux, enemy.y + d * uy)


def goal_target(
    field: FieldSpec,
    ball: Point,
    robots: FloatArray,
    radius: float,
    s: float,
    p: RoboteamParams = DEFAULT_ROBOTEAM,
) -> Point:
    """``calculateGoalTarget``: the middle of the longest open stretch of their goal, moved to an aim
    point if only one lies in it; then kept ``post_margin`` off each post (Attack)."""
    g = 0.5 * field.goal_width
    hx = field.half_length
    ys = np.linspace(-g, g, p.goal_samples)
    pts = np.column_stack((np.full(ys.shape[0], hx), ys))
    hidden = np.zeros(ys.shape[0], dtype=bool)
    for k, (gx, gy) in enumerate(pts.tolist()):
        hidden[k] = _ray_hidden(ball, Point(gx, gy), robots, radius)
    best: tuple[float, float, float] | None = None  # (length, lo, hi)
    k = 0
    while k < ys.shape[0]:
        if hidden[k]:
            k += 1
            continue
        j = k
        while j + 1 < ys.shape[0] and not hidden[j + 1]:
            j += 1
        length = float(ys[j] - ys[k])
        if best is None or length > best[0]:
            best = (length, float(ys[k]), float(ys[j]))
        k = j + 1
    if best is None:
        y = 0.0
    else:
        _, lo, hi = best
        margin = math.sin(2.0 / 180.0 * math.pi)
        left = -g + 0.05 * field.goal_width + margin * math.hypot(hx - ball.x, -g - ball.y)
        right = g - 0.05 * field.goal_width - margin * math.hypot(hx - ball.x, g - ball.y)
        in_l, in_r = lo < left < hi, lo < right < hi
        y = left if in_l and not in_r else right if in_r and not in_l else 0.5 * (lo + hi)
    m = p.post_margin * s
    y = min(max(y, -g + m), g - m) if g > m else 0.0
    return Point(hx, y)


def _ray_hidden(a: Point, b: Point, robots: FloatArray, radius: float) -> bool:
    if robots.shape[0] == 0:
        return False
    vx, vy = b.x - a.x, b.y - a.y
    length = max(math.hypot(vx, vy), 1e-9)
    rx, ry = robots[:, 0] - a.x, robots[:, 1] - a.y
    along = (rx * vx + ry * vy) / length
    off = np.abs(rx * vy - ry * vx) / length
    return bool(((along > 1e-6) & (along < length) & (off < radius)).any())


# ---------------------------------------------------------------------------------------------
# The world as one robot sees it


@dataclass(slots=True)
class World:
    field: FieldSpec
    s: float
    radius: float
    ball: Point
    velocity: Point
    #: Our robots on the field, goalie included: number -> robot.
    us: dict[int, SeenRobot]
    goalie: int | None
    opponents: list[SeenRobot]
    scorer: Scorer
    params: RoboteamParams

    @property
    def field_players(self) -> list[int]:
        return sorted(n for n in self.us if n != self.goalie)

    def has_ball(self, r: SeenRobot) -> bool:
        p = self.params
        d = r.pose.point.distance_to(self.ball)
        if d > self.radius + BALL_RADIUS + p.has_ball_gap:
            return False
        a = math.atan2(self.ball.y - r.pose.y, self.ball.x - r.pose.x) - r.pose.theta
        return abs((a + math.pi) % (2 * math.pi) - math.pi) < p.has_ball_angle

    @property
    def they_have_ball(self) -> bool:
        return any(self.has_ball(r) for r in self.opponents)

    def our_robot_with_ball(self) -> int | None:
        for n in sorted(self.us):
            if self.has_ball(self.us[n]):
                return n
        return None

    @property
    def speed(self) -> float:
        return math.hypot(self.velocity.x, self.velocity.y)

    @property
    def ball_still_in_our_area(self) -> bool:
        return (
            own_penalty_area(self.field).contains(self.ball) and self.speed < self.params.still_ball * self.s
        )

    def enemy_closest_to_ball(self) -> SeenRobot | None:
        if not self.opponents:
            return None
        return min(self.opponents, key=lambda r: (r.pose.point.distance_to(self.ball), r.number))

    @property
    def robots(self) -> FloatArray:
        return self.scorer.robots


def world_of(
    perception: Perception, ball: Point, field: FieldSpec, radius: float, p: RoboteamParams
) -> World:
    us = {r.number: r for r in (perception.me, *perception.teammates) if not r.penalised}
    goalie = next((n for n, r in sorted(us.items()) if is_goalie(r)), None)
    opps = [r for r in perception.opponents if not r.penalised]
    opp_xy = np.array([(r.pose.x, r.pose.y) for r in opps], dtype=np.float64).reshape(-1, 2)
    scorer = Scorer(field, ball, opp_xy, opp_xy, radius, p.goal_samples)
    return World(field, scale(field, p), radius, ball, perception.ball_velocity, us, goalie, opps, scorer, p)


def goal_distance(field: FieldSpec, q: Point, ours: bool) -> float:
    """Distance from ``q`` to a goal mouth (``getDistanceToGoal``)."""
    gx = -field.half_length if ours else field.half_length
    g = 0.5 * field.goal_width
    return math.hypot(q.x - gx, q.y - min(max(q.y, -g), g))


# ---------------------------------------------------------------------------------------------
# Passing (PassComputations.cpp)


@dataclass(frozen=True, slots=True)
class PassInfo:
    location: Point
    score: int
    passer: int
    receiver: int


def calculate_pass(w: World, profile: ScoreProfile = ATTACKING_PASS) -> PassInfo | None:
    """``calculatePass``: the best valid point of the pass grid, the passer and the receiver."""
    p = w.params
    if len(w.us) < 3:
        return None
    candidates = {n: r for n, r in w.us.items() if n != w.goalie}
    if not candidates:
        return None
    passer = min(candidates, key=lambda n: (candidates[n].pose.point.distance_to(w.ball), n))
    rec = {n: r.pose.point for n, r in candidates.items() if n != passer}
    if not rec:
        return None
    f = w.field
    n = p.pass_grid
    xs = -f.half_length + (np.arange(n) + 0.5) * f.length / n
    ys = -f.half_width + (np.arange(n) + 0.5) * f.width / n
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    pts = np.column_stack((gx.ravel(), gy.ravel()))
    b = w.ball
    ok = np.hypot(pts[:, 0] - b.x, pts[:, 1] - b.y) >= p.min_pass * w.s
    ok &= valid_position(f, pts, p.pass_area_gap * w.s)
    pts = pts[ok]
    if pts.shape[0]:
        pts = pts[w.scorer.score(pts, LINE_OF_SIGHT) >= p.min_line_of_sight]
    best: PassInfo | None = None
    if pts.shape[0]:
        pos = w.us[passer].pose.point
        mps = p.seconds_per_metre / w.s  # seconds a metre, scaled
        ux, uy = unit(pos.x - b.x, pos.y - b.y)
        behind = Point(b.x - ux * w.radius, b.y - uy * w.radius)
        walk = pos.distance_to(behind) * mps
        d = np.hypot(pts[:, 0] - b.x, pts[:, 1] - b.y)
        turn = _angle_diff(
            np.full(pts.shape[0], b.x - pos.x),
            np.full(pts.shape[0], b.y - pos.y),
            pts[:, 0] - b.x,
            pts[:, 1] - b.y,
        ) / (2.0 * 0.1 * math.pi)
        # the roll: our ball's time for a kick of just that length (RoboTeam: the length / its pass speed)
        decel = BallSpec().deceleration
        roll = roll_times(d, d, decel)  # every point at once
        ball_time = walk + turn + roll
        r_xy = np.array([(q.x, q.y) for q in rec.values()], dtype=np.float64).reshape(-1, 2)
        reach = np.hypot(pts[:, 0][:, None] - r_xy[:, 0], pts[:, 1][:, None] - r_xy[:, 1]).min(axis=1) * mps
        pts = pts[reach < ball_time]
    if pts.shape[0]:
        s = w.scorer.score(pts, profile)
        k = int(np.argmax(s))
        if s[k] > 0:
            loc = Point(float(pts[k, 0]), float(pts[k, 1]))
            receiver = min(rec, key=lambda m: (rec[m].distance_to(loc), m))
            best = PassInfo(loc, int(s[k]), passer, receiver)
    if best is None:
        # RoboTeam's fallback: max_element with "a.x > b.x" as its less-than: the rearmost receiver
        m = min(rec, key=lambda m: (rec[m].x, m))
        best = PassInfo(rec[m], 0, passer, m)
    return best


def score_pass(w: World, info: PassInfo, p: RoboteamParams = DEFAULT_ROBOTEAM) -> int:
    """``scorePass``: goal shot x line of sight x openness (each / 255) x 0.9."""
    q = np.array([[info.location.x, info.location.y]])
    goal = int(w.scorer.score(q, GOAL_SHOT)[0])
    los = int(w.scorer.score(q, LINE_OF_SIGHT)[0])
    op = int(w.scorer.score(q, OPEN)[0])
    return min(max(int(goal * (los / 255.0) * (op / 255.0) * p.pass_penalty), 0), 255)


# ---------------------------------------------------------------------------------------------
# Plays: start / keep conditions, scores, roles (name, priority, flags)

ATTACKING_PASS_PLAY, ATTACK, DEFEND_SHOT, DEFEND_PASS = (
    "AttackingPass",
    "Attack",
    "Defend Shot",
    "Defend Pass",
)
#: RoboTeam's play list order (STPManager), the tie order of the decider.
PLAYS = (ATTACKING_PASS_PLAY, ATTACK, DEFEND_SHOT, DEFEND_PASS)

_KICKER = ((FREE, REQUIRED), (FREE, HIGH))
_GOAL = ((CLOSE_TO_OUR_GOAL, HIGH),)
Flags = tuple[tuple[int, int], ...]
ROLES: dict[str, tuple[tuple[str, int, Flags], ...]] = {
    ATTACK: (
        ("striker", REQUIRED, (*_KICKER, (CLOSE_TO_BALL, MEDIUM))),
        ("waller_1", HIGH, _GOAL),
        ("waller_2", HIGH, _GOAL),
        ("pass_defender_1", HIGH, ()),
        ("pass_defender_2", HIGH, ()),
        ("pass_defender_3", HIGH, ()),
        ("ball_blocker", HIGH, ()),
        ("attacker_1", MEDIUM, _KICKER),
        ("attacker_2", LOW, _KICKER),
        ("attacking_midfielder", LOW, ()),
    ),
    ATTACKING_PASS_PLAY: (
        ("passer", REQUIRED, ()),
        ("receiver", REQUIRED, ()),
        ("waller_1", HIGH, _GOAL),
        ("waller_2", HIGH, _GOAL),
        ("pass_defender_1", HIGH, ()),
        ("pass_defender_2", HIGH, ()),
        ("pass_defender_3", HIGH, ()),
        ("ball_blocker", MEDIUM, ()),
        ("attacker_left", LOW, ()),
        ("attacker_right", LOW, ()),
    ),
    DEFEND_SHOT: (
        ("waller_1", MEDIUM, _GOAL),
        ("waller_2", MEDIUM, _GOAL),
        *((f"midfielder_{i}", LOW, ((FREE, LOW),)) for i in range(1, 7)),
        ("harasser", HIGH, ((CLOSE_TO_BALL, HIGH),)),
        ("ball_blocker", HIGH, ((FREE, LOW),)),
    ),
    DEFEND_PASS: (
        ("defender_1", HIGH, _GOAL),
        ("defender_2", HIGH, _GOAL),
        ("defender_helper_1", MEDIUM, _GOAL),
        ("defender_helper_2", MEDIUM, _GOAL),
        *((f"midfielder_{i}", MEDIUM, ((FREE, LOW),)) for i in range(1, 4)),
        ("robot_defender", HIGH, ((CLOSEST_TO_BALL, HIGH),)),
        ("offender_1", LOW, ((CLOSE_TO_THEIR_GOAL, HIGH),)),
        ("offender_2", LOW, ((CLOSE_TO_THEIR_GOAL, HIGH),)),
    ),
}


def start_valid(play: str, w: World) -> bool:
    if w.ball_still_in_our_area:
        return False
    if play in (ATTACK, ATTACKING_PASS_PLAY):
        return not w.they_have_ball
    if play == DEFEND_PASS:
        return w.they_have_ball
    return True


def defend_pass_score(w: World) -> int:
    e = w.enemy_closest_to_ball()
    if e is None:
        return 0
    # RoboTeam: getPercentageOfGoalVisibleFromPoint(ourGoal, enemy, id = the enemy's, ourTeam = false):
    # our robots' shadows, less our robot that has the enemy's id (the id test is not by team)
    others = np.array(
        [(r.pose.x, r.pose.y) for r in w.us.values() if r.number != e.number], dtype=np.float64
    ).reshape(-1, 2)
    vis = float(
        goal_visibility(
            w.field,
            np.array([[e.pose.x, e.pose.y]]),
            others,
            w.radius + BALL_RADIUS,
            True,
            w.params.goal_samples,
        )[0]
    )
    position = e.pose.x + w.field.half_length
    return int(255 * (position / w.field.length) * (1.0 - vis))


def play_score(play: str, w: World) -> tuple[int, PassInfo | None]:
    if play == ATTACK:
        return int(w.scorer.score(np.array([[w.ball.x, w.ball.y]]), GOAL_SHOT)[0]), None
    if play == ATTACKING_PASS_PLAY:
        info = calculate_pass(w)
        if info is None or (info.location.x == 0.0 and info.location.y == 0.0):
            return 0, info
        return score_pass(w, info, w.params), info
    if play == DEFEND_SHOT:
        return (255 if w.they_have_ball else 0), None
    return defend_pass_score(w), None


def decide_play(w: World) -> tuple[str, PassInfo | None]:
    """``decideBestPlay``: the best-scoring play that may start (the first on ties), else Defend Shot."""
    best: tuple[int, str, PassInfo | None] | None = None
    for play in PLAYS:
        if not start_valid(play, w):
            continue
        score, info = play_score(play, w)
        if best is None or score > best[0]:
            best = (score, play, info)
    if best is None:
        return DEFEND_SHOT, None
    return best[1], best[2]


# ---------------------------------------------------------------------------------------------
# Role targets (calculateInfoForRoles)


def _third_y(field: FieldSpec, y: float) -> int:
    """0 when y is in the left third (+y), 2 in the right one, else 1 (the grids' offsets)."""
    return 0 if y > field.width / 6.0 else 2 if y < -field.width / 6.0 else 1


def enemies_by_our_goal(w: World) -> list[Point]:
    """The opponents by distance to our goal, the one nearest the ball and any having it left out."""
    e = w.enemy_closest_to_ball()
    rest = [r for r in w.opponents if r is not e and not w.has_ball(r)]
    rest.sort(key=lambda r: (goal_distance(w.field, r.pose.point, True), r.number))
    return [r.pose.point for r in rest]


def formation_target(w: World, role: str, play: str, info: PassInfo | None) -> Point | None:
    """The grid target of a Formation role (attackers, offenders, the attacking midfielder)."""
    f, n = w.field, w.params.cell_points
    if play == ATTACK and role in ("attacker_1", "attacker_2"):
        side = _third_y(f, w.ball.y)
        rows = {0: (1, 2), 2: (0, 1), 1: (0, 2)}[side]
        row = rows[0] if role == "attacker_1" else rows[1]
        return best_grid_point(w.scorer, cell_grid(f, 2, row, n), OFFENSIVE_POSITION)
    if play == ATTACK and role == "attacking_midfielder":
        if w.ball.x > f.length / 6.0:
            return best_grid_point(w.scorer, cell_grid(f, 1, 1, n), OFFENSIVE_POSITION)
        return best_grid_point(w.scorer, cell_grid(f, 2, _third_y(f, w.ball.y), n), OFFENSIVE_POSITION)
    if play == ATTACKING_PASS_PLAY and role in ("attacker_left", "attacker_right"):
        y = info.location.y if info is not None else 0.0
        side = _third_y(f, y)
        rows = {0: (1, 2), 2: (0, 1), 1: (0, 2)}[side]
        row = rows[0] if role == "attacker_left" else rows[1]
        return best_grid_point(w.scorer, cell_grid(f, 2, row, n), OFFENSIVE_POSITION)
    if play == DEFEND_PASS and role == "offender_1":
        return best_grid_point(w.scorer, cell_grid(f, 2, 1, n), OFFENSIVE_POSITION)
    if play == DEFEND_PASS and role == "offender_2":
        return best_grid_point(w.scorer, cell_grid(f, 2, 0 if w.ball.y > 0 else 2, n), OFFENSIVE_POSITION)
    return None


def defend_pass_marks(w: World) -> tuple[list[Point], list[Point]]:
    """Defend Pass: (the two opponents nearest our goal centre, the rest by our goal's angle, widest
    first); the opponent nearest the ball is left out of both."""
    e = w.enemy_closest_to_ball()
    rest = [r for r in w.opponents if r is not e]
    goal = Point(-w.field.half_length, 0.0)
    rest.sort(key=lambda r: (r.pose.point.distance_to(goal), r.number))
    helpers = [r.pose.point for r in rest[:2]]
    others = rest[2:]
    pts = np.array([(r.pose.x, r.pose.y) for r in others], dtype=np.float64).reshape(-1, 2)
    ang = goal_angle(w.field, pts, True).tolist() if others else []
    order = sorted(range(len(others)), key=lambda k: (-ang[k], others[k].number))
    return helpers, [others[k].pose.point for k in order]


def dealer_target(w: World, role: str, play: str, info: PassInfo | None) -> Point | None:
    """A role's target as known when the play starts (no robot holds a role yet): the Dealer's distance."""
    f = w.field
    if role == "ball_blocker":
        if play == DEFEND_SHOT and _ball_too_close(w):
            return None
        return ball_block_position(f, w.ball, w.velocity, w.enemy_closest_to_ball(), w.s, w.params)
    if role == "harasser":
        return w.ball
    if play == DEFEND_PASS:
        g = 0.5 * f.goal_width
        if role == "defender_1":
            return Point(-f.half_length, g)
        if role == "defender_2":
            return Point(-f.half_length, -g)
        helpers, mids = defend_pass_marks(w)
        if role.startswith("defender_helper_"):
            k = int(role[-1]) - 1
            return helpers[k] if k < len(helpers) else None
        if role.startswith("midfielder_"):
            k = int(role[-1]) - 1
            return mids[k] if k < len(mids) else None
        if role == "robot_defender":
            return Point(-f.half_length, 0.0)
    return formation_target(w, role, play, info)


def _ball_too_close(w: World) -> bool:
    """Defend Shot: the ball inside our defence area grown by 0.61 m (scaled): the blocker joins the wall."""
    x0, x1, y0, y1 = grown_area(w.field, 0.61 * w.s)
    return x0 <= w.ball.x <= x1 and y0 <= w.ball.y <= y1


def flag_cost(w: World, flag: int, number: int) -> float:
    f = w.field
    diag = math.hypot(f.length, f.width)
    pos = w.us[number].pose.point
    if flag == CLOSE_TO_BALL:
        return pos.distance_to(w.ball) / diag
    if flag == CLOSE_TO_OUR_GOAL:
        return goal_distance(f, pos, True) / diag
    if flag == CLOSE_TO_THEIR_GOAL:
        return goal_distance(f, pos, False) / diag
    if flag == CLOSEST_TO_BALL:
        nearest = min(w.us, key=lambda n: (w.us[n].pose.point.distance_to(w.ball), n))
        return 0.0 if nearest == number else 1.0
    return 0.0


def deal(w: World, play: str, info: PassInfo | None) -> dict[int, str]:
    """``Dealer::distribute``: forced robots first, then priority by priority, Hungarian on the costs."""
    robots = w.field_players
    out: dict[int, str] = {}
    roles = list(ROLES[play])
    if play == ATTACKING_PASS_PLAY and info is not None:
        for name, n in (("passer", info.passer), ("receiver", info.receiver)):
            if n in robots and n not in out:
                out[n] = name
                roles = [r for r in roles if r[0] != name]
    free = [n for n in robots if n not in out]
    diag = math.hypot(w.field.length, w.field.width)
    for prio in (REQUIRED, HIGH, MEDIUM, LOW):
        # RoboTeam's rows: the roles of this priority in reverse name order (a std::map walked backwards)
        rows = sorted((r for r in roles if r[1] == prio), key=lambda r: r[0], reverse=True)
        if not rows or not free:
            continue
        cost = np.zeros((len(rows), len(free)))
        for i, (name, _, flags) in enumerate(rows):
            target = dealer_target(w, name, play, info)
            weights = sum(WEIGHT[fp] for _, fp in flags)
            for j, n in enumerate(free):
                d = 0.0 if target is None else w.us[n].pose.point.distance_to(target) / diag
                fs = sum(WEIGHT[fp] * flag_cost(w, fl, n) for fl, fp in flags)
                cost[i, j] = (d + fs) / (weights + 1.0)
        ri, ci = linear_sum_assignment(cost)
        taken = []
        for i, j in zip(ri.tolist(), ci.tolist(), strict=True):
            out[free[j]] = rows[i][0]
            taken.append(free[j])
        free = [n for n in free if n not in taken]
        roles = [r for r in roles if r[1] != prio]
    return out


def _active(assignment: dict[int, str], names: tuple[str, ...]) -> list[str]:
    held = set(assignment.values())
    return [n for n in names if n in held]


#: Short play codes and role-name parts for the annotation's mode (16 characters at most).
PLAY_CODES = {ATTACKING_PASS_PLAY: "AP", ATTACK: "AT", DEFEND_SHOT: "DS", DEFEND_PASS: "DP"}
_SHORT = (
    ("attacking_midfielder", "att_mid"),
    ("defender_helper_", "helper_"),
    ("pass_defender_", "pdef_"),
    ("robot_defender", "robot_def"),
    ("ball_blocker", "blocker"),
    ("attacker_", "att_"),
)


def mode_of(play: str, role: str) -> str:
    """The annotation's mode: play code and (shortened) role, e.g. ``DP:helper_1``."""
    for long, short in _SHORT:
        role = role.replace(long, short)
    return f"{PLAY_CODES.get(play, play[:2])}:{role}"[:16]


def valid_target(field: FieldSpec, q: Point, radius: float) -> Point:
    """On the field and out of our defence area (field players may not enter it in the SSL)."""
    q = on_field(q, field.half_length, field.half_width, 0.1)
    area = own_penalty_area(field)
    if area.contains(q):
        q = Point(area.front + radius, q.y)
    return q


def _project_on_ball_path(w: World, q: Point) -> Point:
    if w.speed <= 1e-6:
        return q
    ux, uy = unit(w.velocity.x, w.velocity.y)
    t = max(0.0, (q.x - w.ball.x) * ux + (q.y - w.ball.y) * uy)
    return Point(w.ball.x + t * ux, w.ball.y + t * uy)


class RoboteamBrain(TeamBrain):
    params: RoboteamParams = DEFAULT_ROBOTEAM

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.current: str | None = None
        self.assignment: dict[int, str] = {}
        self.info: PassInfo | None = None
        self.kicked = False
        self._was_slow = True
        self._dealt_to: tuple[int, ...] = ()
        self.commitment: Commitment[float] = Commitment()

    # -- the play machine (STPManager::runOneLoop, Play::isValidPlayToKeep, shouldEndPlay) --

    def keep(self, w: World, kick_edge: bool) -> bool:
        play = self.current
        if play is None or w.ball_still_in_our_area:
            return False
        if play == ATTACK:
            return not w.they_have_ball and not kick_edge
        if play == ATTACKING_PASS_PLAY:
            if w.they_have_ball or self.info is None:
                return False
            receiver = w.us.get(self.info.receiver)
            if receiver is not None and w.has_ball(receiver):
                return False
            if self.kicked:
                return w.speed >= self.params.slow_ball * w.s
            passer = w.us.get(self.info.passer)
            if passer is not None and not w.has_ball(passer):
                new = calculate_pass(w)
                here = int(
                    w.scorer.score(np.array([[self.info.location.x, self.info.location.y]]), ATTACKING_PASS)[
                        0
                    ]
                )
                if new is not None and new.score > self.params.better_pass * here:
                    return False
            return True
        if play == DEFEND_SHOT:
            return w.they_have_ball and w.our_robot_with_ball() is None
        return w.they_have_ball

    def step(self, w: World) -> None:
        fast = w.speed >= self.params.slow_ball * w.s
        kick_edge = fast and self._was_slow
        self._was_slow = not fast
        if kick_edge and self.current == ATTACKING_PASS_PLAY:
            self.kicked = True
        if not self.keep(w, kick_edge):
            self.current, self.info = decide_play(w)
            self.kicked = False
            self.assignment = deal(w, self.current, self.info)
            self._dealt_to = tuple(w.field_players)
        elif self.current is not None and tuple(w.field_players) != self._dealt_to:  # Play::reassignRobots
            self.assignment = deal(w, self.current, self.info)
            self._dealt_to = tuple(w.field_players)

    # -- the roles --

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p = self.params
        b = clamp_ball(self.field, ball)
        w = world_of(perception, b, self.field, self.body.radius, p)
        self.step(w)
        play = self.current or DEFEND_SHOT
        if self.goalie or is_goalie(perception.me):
            cmd, ann = guard(perception, self.body, self.field, b, self.max_kick)
            return cmd, Annotation(
                "G", positioning_target=ann.positioning_target, mode=mode_of(play, "keeper")
            )
        role = self.assignment.get(perception.me.number, "none")
        kick = self.kick_of(w, role)
        if kick is not None:
            direction, distance = kick
            cmd = approach_and_kick(perception, self.body, b, direction, distance)
            chosen = KickCandidate(ideal_target(b, direction, distance), 1.0)
            return cmd, Annotation("K", chosen_kick=chosen, mode=mode_of(play, role))
        target = self.target_of(w, role)
        if target is None:
            target = perception.me.pose.point
        target = valid_target(self.field, target, self.body.radius)
        cmd = face_ball_at(perception, self.body, target, b)
        return cmd, Annotation("P", positioning_target=target, mode=mode_of(play, role))

    def kick_of(self, w: World, role: str) -> tuple[float, float] | None:
        """(direction, distance) of the robot's kick, or None when its role does not touch the ball."""
        b = w.ball
        me = w.us[self.number].pose.point if self.number in w.us else b
        if role == "striker" or (role == "harasser" and not self._go_round(w, me)):
            g = goal_target(w.field, b, w.robots, w.radius + BALL_RADIUS, w.s, self.params)
            direction = math.atan2(g.y - b.y, g.x - b.x)
            direction = self.commitment.keep(me, b, direction)
            return direction, self.max_kick
        if role == "passer" and not self.kicked and self.info is not None:
            loc = self.info.location
            kicks = self.preset.decision.kicks
            d = min(max(b.distance_to(loc), min(kicks)), max(kicks))
            return math.atan2(loc.y - b.y, loc.x - b.x), d
        return None

    def _go_round(self, w: World, me: Point) -> bool:
        e = w.enemy_closest_to_ball()
        if e is None:
            return False
        b = w.ball
        a = _angle_diff(
            np.array([b.x - me.x]),
            np.array([b.y - me.y]),
            np.array([e.pose.x - b.x]),
            np.array([e.pose.y - b.y]),
        )
        return bool(a[0] > self.params.harass_angle)

    def target_of(self, w: World, role: str) -> Point | None:
        f, b, r = w.field, w.ball, w.radius
        play = self.current or DEFEND_SHOT
        a = self.assignment
        if role.startswith("waller_") or (
            role == "ball_blocker" and play == DEFEND_SHOT and _ball_too_close(w)
        ):
            names = ("waller_1", "waller_2") + (
                ("ball_blocker",) if play == DEFEND_SHOT and _ball_too_close(w) else ()
            )
            active = _active(a, names)
            spots = wall_positions(f, b, len(active), r)
            k = active.index(role)
            return spots[k] if k < len(spots) else None
        if role == "ball_blocker":
            return ball_block_position(f, b, w.velocity, w.enemy_closest_to_ball(), w.s, self.params)
        if role == "harasser":
            e = w.enemy_closest_to_ball()
            if e is None:
                return b
            ux, uy = unit(b.x - e.pose.x, b.y - e.pose.y)
            gap = self.params.harass_gap * w.s
            return Point(e.pose.x + gap * ux, e.pose.y + gap * uy)
        if role.startswith("pass_defender_") or (role.startswith("midfielder_") and play == DEFEND_SHOT):
            prefix = "pass_defender_" if role.startswith("pass_") else "midfielder_"
            active = _active(a, tuple(f"{prefix}{i}" for i in range(1, 7)))
            enemies = enemies_by_our_goal(w)
            k = active.index(role)
            return block_ball(b, enemies[k], r, r) if k < len(enemies) else None
        if play == DEFEND_PASS:
            g = 0.5 * f.goal_width
            if role in ("defender_1", "defender_2"):
                post = Point(-f.half_length, g if role == "defender_1" else -g)
                return block_ball(b, post, 0.4 * post.distance_to(b), r)
            helpers, mids = defend_pass_marks(w)
            if role.startswith("defender_helper_"):
                k = int(role[-1]) - 1
                return (
                    block_ball(b, helpers[k], 0.5 * helpers[k].distance_to(b), r)
                    if k < len(helpers)
                    else None
                )
            if role.startswith("midfielder_"):
                k = int(role[-1]) - 1
                return block_ball(b, mids[k], 0.5 * mids[k].distance_to(b), r) if k < len(mids) else None
            if role == "robot_defender":
                e = w.enemy_closest_to_ball()
                return None if e is None else block_robot_close(e.pose.point, Point(-f.half_length, 0.0), r)
        if role == "receiver" and self.info is not None:
            return _project_on_ball_path(w, self.info.location) if self.kicked else self.info.location
        if role == "passer" and self.info is not None:  # after the kick: block in a middle grid
            loc = _project_on_ball_path(w, self.info.location)
            side = _third_y(f, loc.y)
            me = w.us[self.number].pose.point if self.number in w.us else b
            row = 2 if side == 0 else 0 if side == 2 else (2 if me.y < 0 else 0)
            return best_grid_point(w.scorer, cell_grid(f, 1, row, self.params.cell_points), BLOCKING_POSITION)
        return formation_target(w, role, play, self.info)


def make_roboteam(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> RoboteamBrain:
    return RoboteamBrain(number, preset, rng, body or preset.body)
