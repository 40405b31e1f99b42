"""A B-Human-like team (after B-Human's code release 2025, github.com/bhuman/BHumanCodeRelease).

What we read and took (paths in that repository):

* **Goalkeeper** (``StrategyBehaviorControl/PositionRoles/Goalkeeper.cpp``,
  ``calcGlobalBobPose`` / ``calcGlobalPoseOnBobLine`` / ``...AndCut``): the
  "bob pose" stands on the bisector of the angle the two posts subtend at the
  ball, at the distance at which a reach of ``2 x genuflectRadius`` (0.2 m)
  spans that angle, dist = r / sin(angle / 2); the goalie then stands where
  that bisector meets the line through the near post at 120 degrees
  (``positionAngle``) from its heading, cut at a base line (B-Human: 0.15 m
  behind the goal area; ours: behind the front of our penalty area, which
  stands for the goal area) and at least 0.2 m in front of the goal line.
  It clears with the shared goalie rule (penalty area, 1.2 m).
* **Striker** (``ActiveRoles/PlayBall.cpp``, ``smashOrPass``): shoot when the
  shot rating at the ball is above ``shootThreshold`` (0.8); else pass to the
  team-mate with the best rating P(pass arrives) x shot rating there, if that
  beats shooting; else dribble, or clear when deep in our half.  The shot
  rating is ``ExpectedGoalsProvider::getRating``: the free goal angle
  (:mod:`soccermdp.domain.teams.sectors`) mapped from 0-20 degrees onto
  0-1, times a distance term.  The shot itself (``Skills/Ball/KickAtGoal.cpp``)
  aims into the widest free sector, narrowed by ``kickInaccuracy`` (5 degrees)
  each side, at the direction in it nearest to the one the robot already
  faces (B-Human picks the kick pose that is quickest to reach).
* **Defender** (``PositionRoles/Defender.cpp``): marks the opponent most
  likely to score, on its line to our goal (``distToMarkedRobot``), else
  blocks the ball's line to the goal.  **Forward** (``Forward.cpp``): the
  point near its base position with the best pass-and-shot rating.
  **Midfielder**: between the two.

Simplified: B-Human's xG term is a small neural net fitted to their games; we
use a linear fall-off with the distance to the goal over the longest kick.
Their pass rating (``PassEvaluation``) becomes P(path free) of the shared
roll model (:mod:`soccermdp.domain.teams.passing`).  Their role and base pose
tables become one role list per team size (see :func:`roles_for`).  No
communication: every robot assigns the roles from its own world model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.areas import own_goal_centre, own_penalty_area
from soccermdp.domain.skills.goalie import GOALIE_WALK, clear_direction, guard_point, should_clear
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.aim import Commitment, forward_directions, long_ball
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import FloatArray, np_clip, path_free, roll_free
from soccermdp.domain.teams.sectors import Sector, free_sectors
from soccermdp.domain.teams.squad import by_distance, face_ball_at, field_players, on_field, opponents_xy
from soccermdp.domain.teams.striker import ideal_target


@dataclass(frozen=True, slots=True)
class BHumanParams:
    """B-Human's parameters (their names in brackets), metres and radians."""

    #: Half the goalie's reach (``genuflectRadius`` 200 mm).
    genuflect_radius: float = 0.2
    #: Angle of the near-post line (``positionAngle`` 120 deg).
    position_angle: float = math.radians(120.0)
    #: Least distance from the goal line (``distanceToGoalLineForMinimumXValue`` 200 mm).
    goal_line_margin: float = 0.2
    #: How far behind the front of the penalty area the goalie's base line is (``goalieBaseLine``).
    base_line: float = 0.15
    #: Shoot above this rating (``shootThreshold`` 0.8 on B-Human's xG; ours: 0.5, see docs/teams.md).
    shoot_threshold: float = 0.5
    #: The free angle mapped onto rating 1 (``maxOpeningAngle`` 20 deg).
    max_opening: float = math.radians(20.0)
    #: Aim this far inside the free sector's edges (``kickInaccuracy`` 5 deg).
    kick_inaccuracy: float = math.radians(5.0)
    #: Shortest pass (m) considered, as a fraction of the longest kick.
    min_pass: float = 0.25
    #: A defender marks this far (m) goal side of the marked robot (``distToMarkedRobot``).
    mark_distance: float = 0.4
    #: A dribble is the longest kick that stops at least this far (m) short of the goal centre.
    dribble_short: float = 1.0
    #: The striker keeps its choice while the ball moved less than this (m) since ...
    commit_ball: float = 0.3
    #: ... and it is this close (m) to the ball, unless a shot opens (decision hysteresis).
    commit_near: float = 0.6
    #: Width (m) of a robot as an obstacle to a shot (a NAO's shoulders).
    robot_width: float = 0.24


DEFAULT_BHUMAN = BHumanParams()


def _intersect(p: Point, a: float, q: Point, b: float) -> Point | None:
    """Where the line through p with direction a meets the line through q with direction b."""
    ux, uy, vx, vy = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    det = ux * (-vy) - uy * (-vx)
    if abs(det) < 1e-9:
        return None
    rx, ry = q.x - p.x, q.y - p.y
    t = (rx * (-vy) - ry * (-vx)) / det
    return Point(p.x + t * ux, p.y + t * uy)


def bob_pose(field: FieldSpec, ball: Point, params: BHumanParams = DEFAULT_BHUMAN) -> Pose:
    """B-Human's bob pose: on the bisector of the posts' angle at the ball, covering it with the reach."""
    hx, hy, hg = field.half_length, field.half_width, 0.5 * field.goal_width
    b = Point(max(ball.x, -hx + params.goal_line_margin), min(max(ball.y, -hy), hy))
    lx, ly = -hx - b.x, hg - b.y
    rx, ry = -hx - b.x, -hg - b.y
    nl, nr = math.hypot(lx, ly), math.hypot(rx, ry)
    cos_a = (lx * rx + ly * ry) / (nl * nr)
    opening = math.acos(min(1.0, max(-1.0, cos_a)))
    dist = params.genuflect_radius / max(math.sin(0.5 * opening), 1e-6)
    bx, by = lx / nl + rx / nr, ly / nl + ry / nr
    nb = math.hypot(bx, by)
    direction = math.atan2(by, bx) if nb > 1e-12 else math.pi
    pos = Point(b.x + dist * math.cos(direction), b.y + dist * math.sin(direction))
    return Pose(pos.x, pos.y, math.atan2(b.y - pos.y, b.x - pos.x))


def goalie_pose(field: FieldSpec, ball: Point, params: BHumanParams = DEFAULT_BHUMAN) -> Pose:
    """Where B-Human's goalkeeper stands: the bob line met by the near-post line, cut at the base line."""
    bob = bob_pose(field, ball, params)
    hx, hg = field.half_length, 0.5 * field.goal_width
    post = Point(-hx, hg if bob.theta > 0.0 else -hg)
    turn = params.position_angle if bob.theta > 0.0 else -params.position_angle
    on_line = _intersect(bob.point, bob.theta, post, bob.theta + turn)
    if on_line is None:  # parallel lines: the shared guard point
        return guard_point(field, ball)
    max_x = own_penalty_area(field).front - params.base_line
    if on_line.x > max_x:
        cut = _intersect(bob.point, bob.theta, Point(max_x, 0.0), 0.5 * math.pi)
        on_line = cut if cut is not None else on_line
    x = max(on_line.x, -hx + params.goal_line_margin)
    y = min(max(on_line.y, -field.half_width), field.half_width)
    return Pose(x, y, bob.theta)


def shot_rating(
    field: FieldSpec, p: Point, robots: FloatArray, max_kick: float, params: BHumanParams = DEFAULT_BHUMAN
) -> float:
    """ExpectedGoals' rating at ``p``: free angle / max_opening (capped at 1) x a distance term."""
    sectors = free_sectors(field, p, robots, params.robot_width)
    opening = max((s.width for s in sectors), default=0.0)
    return min(1.0, opening / params.max_opening) * distance_term(field, p, max_kick)


def distance_term(field: FieldSpec, p: Point, max_kick: float) -> float:
    """1 up to 80 % of the longest kick from the goal centre, falling to 0 at 120 %."""
    d = math.hypot(field.half_length - p.x, p.y)
    return min(1.0, max(0.0, (1.2 * max_kick - d) / (0.4 * max_kick)))


def shot_direction(sector: Sector, facing: float, inaccuracy: float) -> float:
    """The direction in ``sector`` narrowed by ``inaccuracy`` each side nearest to ``facing``."""
    lo, hi = sector.lo + inaccuracy, sector.hi - inaccuracy
    if lo > hi:
        return sector.centre
    return min(max(facing, lo), hi)


@dataclass(frozen=True, slots=True)
class StrikerChoice:
    """The striker's action: ``mode`` shoot / pass / dribble / clear, the kick and its rating."""

    mode: str
    direction: float
    distance: float
    rating: float


def striker_choice(
    field: FieldSpec,
    ball: Point,
    facing: float,
    mates: FloatArray,
    opponents: FloatArray,
    kicks: tuple[float, ...],
    params: BHumanParams = DEFAULT_BHUMAN,
) -> StrikerChoice:
    """PlayBall's smash-or-pass for the ball at ``ball`` (``facing``: the robot's approach direction)."""
    max_kick, min_kick = max(kicks), min(kicks)
    robots = np.vstack((opponents, mates)) if mates.shape[0] else opponents
    here = shot_rating(field, ball, robots, max_kick, params)
    if here > params.shoot_threshold:
        sectors = free_sectors(field, ball, robots, params.robot_width)
        widest = max(sectors, key=lambda s: (s.width, -abs(s.centre)))
        return StrikerChoice("shoot", shot_direction(widest, facing, params.kick_inaccuracy), max_kick, here)
    best_rating = here
    best: StrikerChoice | None = None
    for mx, my in mates.tolist():
        d = math.hypot(mx - ball.x, my - ball.y)
        if d < params.min_pass * max_kick or d > max_kick:
            continue
        arrive = float(path_free(ball.x, ball.y, np.array([[mx, my]]), opponents)[0])
        rating = arrive * shot_rating(field, Point(mx, my), opponents, max_kick, params)
        if rating > best_rating:
            length = min((k for k in kicks if k >= d), default=max_kick)
            best_rating = rating
            best = StrikerChoice("pass", math.atan2(my - ball.y, mx - ball.x), length, rating)
    if best is not None:
        return best
    if ball.x < -field.length / 6.0:
        aim = long_ball(field, ball, opponents, max_kick, forward_directions(1.2), wide=0.5)
        return StrikerChoice("clear", aim.direction, max_kick, aim.p_free)
    goal = math.atan2(-ball.y, field.half_length - ball.x)
    directions = goal + forward_directions(1.0)
    to_goal = math.hypot(field.half_length - ball.x, ball.y)
    length = max((k for k in kicks if k <= to_goal - params.dribble_short), default=min_kick)
    aim = long_ball(field, ball, opponents, length, directions, attack=True)
    return StrikerChoice("dribble", aim.direction, length, aim.p_free)


def roles_for(others: int) -> list[str]:
    """The supporting roles of a team whose striker has ``others`` field team-mates."""
    table = {
        0: [],
        1: ["defender"],
        2: ["defender", "forward"],
        3: ["defender", "forward", "midfielder"],
        4: ["defender", "defender", "forward", "midfielder"],
        5: ["defender", "defender", "forward", "forward", "midfielder"],
    }
    if others in table:
        return table[others]
    extra = others - 5
    return table[5] + ["midfielder"] * extra


def role_targets(
    field: FieldSpec, ball: Point, roles: list[str], opponents: FloatArray, max_kick: float,
    params: BHumanParams = DEFAULT_BHUMAN,
) -> list[Point]:
    """One target per role (same order)."""
    hx, hy = field.half_length, field.half_width
    g = own_goal_centre(field)
    out: list[Point] = []
    # defenders mark the opponents in our half most likely to score (closest to our goal), goal side
    threats = sorted(
        ((math.hypot(ox - g.x, oy - g.y), ox, oy) for ox, oy in opponents.tolist() if ox < 0.0)
    )
    defender, forward, mid = 0, 0, 0
    side = -1.0 if ball.y >= 0.0 else 1.0
    for role in roles:
        if role == "defender":
            if defender < len(threats) and threats[defender][1] < ball.x + 0.5:
                _, ox, oy = threats[defender]
                dx, dy = g.x - ox, g.y - oy
                n = max(math.hypot(dx, dy), 1e-9)
                t = Point(ox + params.mark_distance * dx / n, oy + params.mark_distance * dy / n)
            else:
                f = 0.35 + 0.15 * defender
                t = Point(g.x + f * (ball.x - g.x) + 0.3, g.y + f * (ball.y - g.y) + (0.4 * defender))
            defender += 1
        elif role == "forward":
            base_x = min(max(ball.x + 0.2 * field.length, -field.length / 6.0), hx - 0.2 * field.length)
            sign = side if forward % 2 == 0 else -side
            t = best_forward_spot(field, ball, Point(base_x, sign * 0.3 * field.width), opponents, max_kick)
            forward += 1
        else:
            t = Point(0.5 * (ball.x + g.x) + 0.2 * field.length, (0.3 - 0.6 * (mid % 2)) * ball.y)
            mid += 1
        out.append(on_field(t, hx, hy, 0.3))
    return out


#: The offsets (m) of best_forward_spot's 7 x 7 grid round its base: 0.25 m apart
#: (``np.linspace(-0.75, 0.75, 7)``).
_SPOTS = np.linspace(-0.75, 0.75, 7)
_SPOTS.setflags(write=False)


def best_forward_spot(
    field: FieldSpec, ball: Point, base: Point, opponents: FloatArray, max_kick: float
) -> Point:
    """Forward.cpp's rating, on a 7 x 7 grid (0.25 m) round the base: near base x pass x goal angle.

    Spot ``i * 7 + j`` is (base.x + offsets[i], base.y + offsets[j]), clipped 0.3 m inside
    the field; its rating is ``near * arrive * (0.2 + goal)`` with ``near`` a Gaussian of the
    distance to the base (sd 0.5 m), ``arrive`` :func:`~soccermdp.domain.teams.passing.path_free`
    from the ball, ``goal`` the goal's opening angle over 40 degrees (at most 1) times the
    shot's reach; the first best spot wins.  Compiled (:func:`_forward_spot`): the numpy
    version's arithmetic, bit for bit (its reference is in tests/domain/teams/test_bhuman.py).
    """
    hx, hy, hg = field.half_length, field.half_width, 0.5 * field.goal_width
    x, y = _forward_spot(
        ball.x, ball.y, base.x, base.y, _SPOTS, np.ascontiguousarray(opponents, dtype=np.float64),
        -hx + 0.3, hx - 0.3, -hy + 0.3, hy - 0.3, hx, hg, 1.1 * max_kick, 0.5 * max_kick, math.radians(40.0),
    )
    return Point(x, y)


@njit(cache=True)
def _forward_spot(
    bx: float, by: float, base_x: float, base_y: float, offsets: FloatArray, opponents: FloatArray,
    lo_x: float, hi_x: float, lo_y: float, hi_y: float, hx: float, hg: float, reach_top: float,
    reach_span: float, full_angle: float,
) -> tuple[float, float]:  # pragma: no cover - compiled
    """:func:`best_forward_spot`'s spot: every numpy operation of the version it replaced, in
    its order, one spot at a time (``path_free``'s product over the opponents in their order,
    argmax's first maximum; a NaN rating would win as numpy's argmax has it).

    Kept because it earns its keep (issue 16, session 8, 2026-12-22): the numpy version
    (path_free's (49, n) temporaries, four clips through numpy's Python wrapper) was a
    quarter of a bhuman v bhuman match at 7 v 7.
    """
    m = offsets.shape[0]
    best_k = -1
    best = 0.0
    best_x = 0.0
    best_y = 0.0
    for i in range(m):
        for j in range(m):
            x = np_clip(base_x + offsets[i], lo_x, hi_x)
            y = np_clip(base_y + offsets[j], lo_y, hi_y)
            dx = x - base_x
            dy = y - base_y
            near = math.exp(-0.5 * (dx * dx + dy * dy) / 0.25)
            arrive = roll_free(bx, by, x, y, opponents)  # passing.path_free from the ball to (x, y)
            angle = math.atan2(hg - y, hx - x) - math.atan2(-hg - y, hx - x)
            reach = np_clip((reach_top - math.hypot(hx - x, y)) / reach_span, 0.1, 1.0)
            goal = np_clip(angle / full_angle, 0.0, 1.0) * reach
            score = near * arrive * (0.2 + goal)
            if best_k < 0 or score > best or (score != score and best == best):
                best_k, best, best_x, best_y = i * m + j, score, x, y
    return best_x, best_y


class BHumanBrain(TeamBrain):
    params: BHumanParams = DEFAULT_BHUMAN

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        p = self.params
        self.commitment: Commitment[StrikerChoice] = Commitment(p.commit_ball, p.commit_near)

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
        others = [(n, p) for n, p in players if n != order[0]]
        roles = roles_for(len(others))
        targets = role_targets(self.field, b, roles, opps, self.max_kick, self.params)
        cost = np.array([[p.distance_to(t) for t in targets] for _, p in others])
        rows, cols = linear_sum_assignment(cost)
        mine = {others[r][0]: c for r, c in zip(rows.tolist(), cols.tolist(), strict=True)}
        k = mine.get(me, 0)
        target = targets[k] if targets else perception.me.pose.point
        cmd = face_ball_at(perception, self.body, target, b)
        return cmd, Annotation("P", positioning_target=target, mode=roles[k] if roles else "support")

    def keep(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        me = perception.me.pose
        if should_clear(self.field, me.point, ball):
            direction = clear_direction(self.field, ball)
            cmd = approach_and_kick(perception, self.body, ball, direction, self.max_kick)
            chosen = KickCandidate(ideal_target(ball, direction, self.max_kick), 0.0)
            return cmd, Annotation("G", chosen_kick=chosen, positioning_target=ball, mode="clear")
        pose = goalie_pose(self.field, ball, self.params)
        cmd = go_to(perception, self.body, pose, (), GOALIE_WALK)
        return cmd, Annotation("G", positioning_target=pose.point, mode="guard")

    def strike(
        self, perception: Perception, ball: Point, opps: FloatArray
    ) -> tuple[RobotCommand, Annotation]:
        me = perception.me.pose
        mates = np.array(
            [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised and not is_goalie(r)],
            dtype=np.float64,
        ).reshape(-1, 2)
        facing = math.atan2(ball.y - me.y, ball.x - me.x)
        c = striker_choice(self.field, ball, facing, mates, opps, self.preset.decision.kicks, self.params)
        c = self.commitment.keep(me.point, ball, c, c.mode == "shoot")  # B-Human's decision hysteresis
        cmd = approach_and_kick(perception, self.body, ball, c.direction, c.distance)
        chosen = KickCandidate(ideal_target(ball, c.direction, c.distance), c.rating)
        return cmd, Annotation("K", chosen_kick=chosen, mode=c.mode)


def make_bhuman(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> BHumanBrain:
    return BHumanBrain(number, preset, rng, body or preset.body)
