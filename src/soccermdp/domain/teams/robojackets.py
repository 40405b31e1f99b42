"""A RoboJackets-like team (after Georgia Tech's SSL software, github.com/RoboJackets/robocup-software).

What we read and took (``soccer/src/soccer/strategy/agent/position/`` unless said):

* **Striker** (``offense.cpp``: ``calculate_best_shot``, ``has_open_shot``,
  ``distance_from_their_robots``, ``check_if_open``; ``solo_offense.cpp``):
  the shot aims at the best of 19 points across the goal mouth, the one whose
  *window* is widest: for each point, the smallest angle (perpendicular distance
  over distance along the shot) at which an opponent ahead of the ball sits off
  the shot line, -1 if one touches it.  The shot is *open* if no opponent outside
  their penalty area (their goalie does not count) stands within
  ``kEnemyTooCloseRadius`` (0.5 m, scaled) of the shot line ahead of the ball:
  then it shoots with the longest kick.  Else it passes to a team-mate that is
  *open* (no opponent within ``max_receive_distance`` of it or of the pass
  line), the one nearest their goal, with the kick that reaches it; with no open
  team-mate it shoots through the best window anyway (the possession time-out
  of ``Offense``).  The robot on the ball is our field player nearest to it.
* **Defence** (``defense.cpp``, ``waller.cpp``, ``marker.cpp``,
  ``rj_gameplay/play/defense.py``): the other field players split into
  *wallers* and *markers* (``defense.py``: wallers first, the rest mark).
  Wallers stand side by side on an arc round our goal centre, just outside the
  penalty area (``min_wall_rad`` = 4 robot radii + the area's corner distance),
  centred on the ball's direction, one robot diameter x 1.5 + a ball apart
  along the arc's tangent (``Waller::get_task``).  Markers each take one
  opponent, the most dangerous (nearest our goal, the one on the ball left to
  the striker), and stand *goal side* of it, five robot radii from it on its
  line to our goal centre (``SoloOffense``'s marking; ``Marker`` marks ball
  side, 0.55 m from the marked robot towards the ball).  Markers pick distinct
  opponents (least total walk), which the released ``Marker::choose_target``
  leaves as a to-do.
* **Goalie** (``goalie.cpp``, ``planning/planner/goalie_idle_path_planner.cpp``):
  idles 0.5 m from the goal centre towards the ball, facing it; when a shot is
  coming (the ball rolling towards our goal mouth) it goes to block it on the
  ball's path; when the ball is slow in our penalty area it clears it.

Simplified: the SSL robots dribble, pivot and chip; ours walk up and kick.
Their agents negotiate passes and the wall by messages; every robot here
assigns the roles from its own world model.  The seekers (``seeker.cpp``) that
get open for passes are one robot at most: the marker of the least dangerous
opponent becomes a seeker while we hold the ball in their half, at the point
of a grid ahead of the ball furthest from the opponents with a free pass line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import (
    BALL_RADIUS,
    Annotation,
    BodySpec,
    KickCandidate,
    Perception,
    RobotCommand,
)
from soccermdp.domain.skills.areas import own_goal_centre, own_penalty_area
from soccermdp.domain.skills.goalie import GOALIE_WALK, clear_direction
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.aim import Commitment
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import FloatArray, path_free
from soccermdp.domain.teams.squad import by_distance, face_ball_at, field_players, on_field, opponents_xy
from soccermdp.domain.teams.striker import ideal_target, we_attack

BoolArray = npt.NDArray[np.bool_]

#: Shot points across the goal mouth (``calculate_best_shot``: 19, 5 cm apart on a 1 m goal).
SHOT_POINTS = 19


@dataclass(frozen=True, slots=True)
class RoboJacketsParams:
    """RoboJackets' constants (SSL, a 9 x 6 m field with a 1 m goal) in metres before scaling."""

    #: An opponent this close (m) to the shot line blocks it (``kEnemyTooCloseRadius``).
    enemy_too_close: float = 0.5
    #: A team-mate is open with no opponent this close (m) to it or to the pass (``max_receive_distance``).
    receive_distance: float = 0.5
    #: The goalie idles this far (m) from the goal centre (``goalie_dist``) ...
    goalie_dist: float = 0.5
    #: ... and blocks a ball rolling at least this fast (m/s) towards the goal mouth.
    shot_speed: float = 0.5
    #: Markers stand this many robot radii goal side of their opponent (``kRobotRadius * 5``).
    mark_radii: float = 5.0
    #: Wallers: spacing in robot diameters (``robot_diameter_multiplier_``) ...
    wall_spacing: float = 1.5
    #: ... at most this many (``defense.py``: ``min(3, ...)``).
    max_wallers: int = 3
    #: Shortest pass (m).
    min_pass: float = 0.5


DEFAULT_ROBOJACKETS = RoboJacketsParams()


def scale(field: FieldSpec) -> float:
    """Their 9 m field to ours."""
    return field.length / 9.0


def shot_windows(
    field: FieldSpec, ball: Point, opponents: FloatArray, robot_radius: float
) -> tuple[FloatArray, FloatArray]:
    """(points (19, 2) across their goal mouth, each one's window: ``distance_from_their_robots``).

    The window of a point is the smallest (distance off the line / distance along
    it) over the opponents ahead of the ball, -1 if one is within a robot and a
    ball radius of the line, and -0.5 (``min_angle``'s start) with nobody ahead.
    """
    hx, hg = field.half_length, 0.5 * field.goal_width
    step = field.goal_width / (SHOT_POINTS + 1)
    ys = -hg + step * np.arange(1, SHOT_POINTS + 1)
    pts = np.column_stack((np.full(SHOT_POINTS, hx), ys))
    if opponents.shape[0] == 0:
        return pts, np.full(SHOT_POINTS, -0.5)
    vx, vy = pts[:, 0] - ball.x, pts[:, 1] - ball.y
    vv = np.maximum(vx * vx + vy * vy, 1e-12)
    ex, ey = opponents[:, 0] - ball.x, opponents[:, 1] - ball.y
    dot = ex[None, :] * vx[:, None] + ey[None, :] * vy[:, None]
    proj = dot / vv[:, None]
    px, py = ex[None, :] - proj * vx[:, None], ey[None, :] - proj * vy[:, None]
    dist = np.hypot(px, py)
    ahead = dot >= 0.0
    angle = np.where(ahead, dist / np.maximum(proj, 1e-9), np.inf)
    touching = (ahead & (dist < robot_radius + BALL_RADIUS)).any(axis=1)
    best = angle.min(axis=1)
    window = np.where(touching, -1.0, np.where(np.isfinite(best), best, -0.5))
    return pts, window


def best_shot_point(field: FieldSpec, ball: Point, opponents: FloatArray, robot_radius: float) -> Point:
    """The first point with the widest window (``calculate_best_shot``, the goal centre if none beats -1)."""
    pts, window = shot_windows(field, ball, opponents, robot_radius)
    # calculate_best_shot keeps the first strictly better point, starting from best_distance = -1
    if np.all(window <= -1.0):
        return Point(field.half_length, 0.0)
    k = int(np.argmax(window))
    return Point(float(pts[k, 0]), float(pts[k, 1]))


def open_shot(field: FieldSpec, ball: Point, target: Point, opponents: FloatArray, radius: float) -> bool:
    """``has_open_shot``: no opponent outside their penalty area within ``radius`` of the shot line ahead."""
    if opponents.shape[0] == 0:
        return True
    pen = own_penalty_area(field)
    theirs = (opponents[:, 0] >= -pen.front) & (np.abs(opponents[:, 1]) <= pen.half_width)
    vx, vy = target.x - ball.x, target.y - ball.y
    vv = max(vx * vx + vy * vy, 1e-12)
    ex, ey = opponents[:, 0] - ball.x, opponents[:, 1] - ball.y
    dot = ex * vx + ey * vy
    proj = dot / vv
    d = np.hypot(ex - proj * vx, ey - proj * vy)
    blocking = (~theirs) & (dot >= 0.0) & (d <= radius)
    return not bool(blocking.any())


def open_mates(ball: Point, mates: FloatArray, opponents: FloatArray, radius: float) -> BoolArray:
    """``check_if_open`` for each team-mate: no opponent within ``radius`` of it or of the pass segment."""
    if mates.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    if opponents.shape[0] == 0:
        return np.ones(mates.shape[0], dtype=bool)
    near = np.hypot(
        mates[:, 0][:, None] - opponents[:, 0][None, :], mates[:, 1][:, None] - opponents[:, 1][None, :]
    ).min(axis=1)
    vx, vy = mates[:, 0] - ball.x, mates[:, 1] - ball.y
    vv = np.maximum(vx * vx + vy * vy, 1e-12)
    ex, ey = opponents[:, 0][None, :] - ball.x, opponents[:, 1][None, :] - ball.y
    t = np.clip((ex * vx[:, None] + ey * vy[:, None]) / vv[:, None], 0.0, 1.0)
    seg = np.hypot(ex - t * vx[:, None], ey - t * vy[:, None]).min(axis=1)
    out: BoolArray = (near > radius) & (seg > radius)
    return out


@dataclass(frozen=True, slots=True)
class StrikerChoice:
    mode: str
    direction: float
    distance: float
    target: Point


def striker_choice(
    field: FieldSpec,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    kicks: tuple[float, ...],
    params: RoboJacketsParams = DEFAULT_ROBOJACKETS,
    robot_radius: float = 0.12,
) -> StrikerChoice:
    """Shoot if open, else pass to the open team-mate nearest their goal, else through the best window."""
    s = scale(field)
    max_kick = max(kicks)
    target = best_shot_point(field, ball, opponents, robot_radius)
    shot = StrikerChoice("shoot", math.atan2(target.y - ball.y, target.x - ball.x), max_kick, target)
    if open_shot(field, ball, target, opponents, params.enemy_too_close * s):
        return shot
    if mates.shape[0]:
        ok = open_mates(ball, mates, opponents, params.receive_distance * s)
        d = np.hypot(mates[:, 0] - ball.x, mates[:, 1] - ball.y)
        ok &= (d >= params.min_pass) & (d <= max_kick) & (mates[:, 0] >= ball.x - 0.5)
        if ok.any():
            to_goal = np.hypot(field.half_length - mates[:, 0], mates[:, 1])
            k = int(np.argmin(np.where(ok, to_goal, np.inf)))
            length = min((kk for kk in kicks if kk >= d[k]), default=max_kick)
            m = Point(float(mates[k, 0]), float(mates[k, 1]))
            return StrikerChoice("pass", math.atan2(m.y - ball.y, m.x - ball.x), length, m)
    return StrikerChoice("shoot-window", shot.direction, shot.distance, target)


def wall_slots(
    field: FieldSpec,
    ball: Point,
    n: int,
    robot_radius: float,
    params: RoboJacketsParams = DEFAULT_ROBOJACKETS,
) -> list[Point]:
    """``Waller::get_task`` for wallers 0..n-1: an arc round our goal centre, centred on the ball's line.

    The arc's radius is 4 robot radii + the penalty area's corner distance,
    but never more than 0.6 of the ball's distance (goal side of the ball).
    """
    if n <= 0:
        return []
    g = own_goal_centre(field)
    pen = own_penalty_area(field)
    bx, by = ball.x - g.x, ball.y - g.y
    d = math.hypot(bx, by)
    ux, uy = (bx / d, by / d) if d > 1e-9 else (1.0, 0.0)
    radius = 4.0 * robot_radius + math.hypot(pen.half_width, pen.front - pen.goal_line)
    radius = min(radius, max(0.6 * d, pen.front - pen.goal_line + robot_radius))
    mid = Point(g.x + radius * ux, g.y + radius * uy)
    spacing = params.wall_spacing * 2.0 * robot_radius + BALL_RADIUS
    tx, ty = -uy, ux  # along the tangent
    out = []
    for k in range(n):
        off = (k - 0.5 * (n - 1)) * spacing
        out.append(
            on_field(Point(mid.x + off * tx, mid.y + off * ty), field.half_length, field.half_width, 0.1)
        )
    return out


def split_defence(m: int, params: RoboJacketsParams = DEFAULT_ROBOJACKETS) -> tuple[int, int]:
    """(wallers, markers) of ``m`` defenders: wallers first, at least one, about half, at most three."""
    if m <= 0:
        return 0, 0
    wallers = min(max(1, m // 2), params.max_wallers)
    return wallers, m - wallers


def mark_targets(field: FieldSpec, ball: Point, opponents: FloatArray, k: int, radius: float) -> list[Point]:
    """Goal-side spots marking the ``k`` most dangerous opponents (nearest our goal, bar the ball's)."""
    if k <= 0 or opponents.shape[0] == 0:
        return []
    g = own_goal_centre(field)
    on_ball = int(np.argmin(np.hypot(opponents[:, 0] - ball.x, opponents[:, 1] - ball.y)))
    d_goal = np.hypot(opponents[:, 0] - g.x, opponents[:, 1] - g.y)
    order = [int(i) for i in np.lexsort((np.arange(opponents.shape[0]), d_goal)) if int(i) != on_ball]
    out = []
    for i in order[:k]:
        ox, oy = float(opponents[i, 0]), float(opponents[i, 1])
        dx, dy = g.x - ox, g.y - oy
        n = math.hypot(dx, dy)
        step = min(radius, 0.5 * n)
        p = Point(ox + step * dx / max(n, 1e-9), oy + step * dy / max(n, 1e-9))
        out.append(on_field(p, field.half_length, field.half_width, 0.1))
    return out


def seek_point(field: FieldSpec, ball: Point, opponents: FloatArray) -> Point:
    """A point ahead of the ball far from the opponents with a free pass line (a 7 x 7 grid)."""
    hx, hy = field.half_length, field.half_width
    xs = np.linspace(min(ball.x + 0.5, hx - 0.5), min(ball.x + 2.5, hx - 0.3), 7)
    ys = np.linspace(-hy + 0.3, hy - 0.3, 7)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    pts = np.column_stack((gx.ravel(), gy.ravel()))
    if opponents.shape[0] == 0:
        k = int(np.argmin(np.abs(pts[:, 1])))
        return Point(float(pts[k, 0]), float(pts[k, 1]))
    near = np.hypot(
        pts[:, 0][:, None] - opponents[:, 0][None, :], pts[:, 1][:, None] - opponents[:, 1][None, :]
    ).min(axis=1)
    score = np.minimum(near, 1.5) * path_free(ball.x, ball.y, pts, opponents) - 0.05 * np.abs(pts[:, 1])
    k = int(np.argmax(score))
    return Point(float(pts[k, 0]), float(pts[k, 1]))


def goalie_block_point(
    field: FieldSpec, ball: Point, velocity: Point, me: Point, min_speed: float
) -> Point | None:
    """Where to stand to block a ball rolling towards our goal mouth (None if no shot is coming)."""
    hx, hg = field.half_length, 0.5 * field.goal_width
    speed = math.hypot(velocity.x, velocity.y)
    if speed < min_speed or velocity.x >= -1e-6:
        return None
    t = (-hx - ball.x) / velocity.x
    y = ball.y + t * velocity.y
    if abs(y) > hg + 0.2:
        return None
    ux, uy = velocity.x / speed, velocity.y / speed
    s = (me.x - ball.x) * ux + (me.y - ball.y) * uy
    s = max(s, 0.0)
    p = Point(ball.x + s * ux, ball.y + s * uy)
    return Point(max(p.x, -hx + 0.1), p.y)


class RoboJacketsBrain(TeamBrain):
    params: RoboJacketsParams = DEFAULT_ROBOJACKETS

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.commitment: Commitment[StrikerChoice] = Commitment()

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        b = clamp_ball(self.field, ball)
        if self.goalie or is_goalie(perception.me):
            return self.keep(perception, b)
        players = field_players(perception)
        me = perception.me.number
        order = by_distance(players, b)
        opps = opponents_xy(perception)
        if not order or order[0] == me:
            return self.strike(perception, b, opps)
        rest = [(n, p) for n, p in players if n != order[0]]
        field_opps = opponents_xy(perception, goalie=False)
        wallers, markers = split_defence(len(rest), self.params)
        r = self.body.radius
        spots = wall_slots(self.field, b, wallers, r, self.params)
        marks = mark_targets(self.field, b, field_opps, markers, self.params.mark_radii * r)
        modes = ["wall"] * len(spots) + ["mark"] * len(marks)
        spots += marks
        seeking = markers > 0 and b.x > 0.0 and we_attack(perception, b)
        if seeking and len(marks) == markers:
            spots[-1], modes[-1] = seek_point(self.field, b, field_opps), "seek"
        while len(spots) < len(rest):  # nobody left to mark: wall
            spots.append(wall_slots(self.field, b, len(spots) + 1, r, self.params)[-1])
            modes.append("wall")
        cost = np.array([[p.distance_to(s) for s in spots] for _, p in rest])
        rows, cols = linear_sum_assignment(cost)
        mine = {rest[i][0]: c for i, c in zip(rows.tolist(), cols.tolist(), strict=True)}
        k = mine.get(me, 0)
        target = spots[k]
        cmd = face_ball_at(perception, self.body, target, b)
        return cmd, Annotation("P", positioning_target=target, mode=modes[k])

    def keep(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        f, p = self.field, self.params
        me = perception.me.pose
        block = goalie_block_point(f, ball, perception.ball_velocity, me.point, p.shot_speed)
        if block is not None:
            heading = math.atan2(ball.y - block.y, ball.x - block.x)
            cmd = go_to(perception, self.body, Pose(block.x, block.y, heading), (), GOALIE_WALK)
            return cmd, Annotation("G", positioning_target=block, mode="block")
        slow = math.hypot(perception.ball_velocity.x, perception.ball_velocity.y) < p.shot_speed
        if slow and own_penalty_area(f).contains(ball):
            direction = clear_direction(f, ball)
            cmd = approach_and_kick(perception, self.body, ball, direction, self.max_kick)
            chosen = KickCandidate(ideal_target(ball, direction, self.max_kick), 0.0)
            return cmd, Annotation("G", chosen_kick=chosen, positioning_target=ball, mode="clear")
        g = own_goal_centre(f)
        dx, dy = ball.x - g.x, ball.y - g.y
        d = math.hypot(dx, dy)
        r = min(p.goalie_dist * scale(f), d)
        spot = Point(g.x + r * dx / d, g.y + r * dy / d) if d > 1e-9 else Point(g.x + r, g.y)
        heading = math.atan2(dy, dx) if d > 1e-9 else 0.0
        cmd = go_to(perception, self.body, Pose(spot.x, spot.y, heading), (), GOALIE_WALK)
        return cmd, Annotation("G", positioning_target=spot, mode="idle")

    def strike(
        self, perception: Perception, ball: Point, opps: FloatArray
    ) -> tuple[RobotCommand, Annotation]:
        mates = np.array(
            [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised and not is_goalie(r)],
            dtype=np.float64,
        ).reshape(-1, 2)
        c = striker_choice(
            self.field, ball, mates, opps, self.preset.decision.kicks, self.params, self.body.radius
        )
        c = self.commitment.keep(perception.me.pose.point, ball, c, c.mode == "shoot")
        cmd = approach_and_kick(perception, self.body, ball, c.direction, c.distance)
        chosen = KickCandidate(ideal_target(ball, c.direction, c.distance), 1.0 if c.mode == "shoot" else 0.5)
        return cmd, Annotation("K", chosen_kick=chosen, mode=c.mode)


def make_robojackets(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> RoboJacketsBrain:
    return RoboJacketsBrain(number, preset, rng, body or BodySpec())
