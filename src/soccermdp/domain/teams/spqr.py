"""An SPQR-like team (after SPQR Team's code release 2024, github.com/SPQRTeam/spqr2024).

SPQR (Sapienza University of Rome) play on a B-Human code base; their own behaviour is a
set of libraries (``Src/Modules/BehaviorControl/Libraries/Lib*Provider.cpp``), role cards
(``Cards/CodeRelease/*Card.cpp``) and the role coordinator
(``Src/Modules/spqr_modules/ContextCoordinator/newCoordinator.cpp``), read at commit
e2e482a (2024-12-01).  What we took (their names in brackets; docs/teams-pool5b.md has the
whole account):

* **Roles** (``NewCoordinator``): every field player computes a utility matrix, one row per
  field player (the goalie, robot 1, is always goalie) and one column per role in the
  priority order striker, defender one, jolly, defender two, libero, supporter
  (``PLAYER_ROLES``): ``1 / distance to the role's position`` (``distance_weight`` 1000 per
  mm) ``+ 0.01 / turn needed to face it`` (``angle_weight``) ``+ persistence`` on its own
  row for the role it holds (``persistence_weight`` 0.5, times 0.9 each second since the
  role last changed).  The auction gives each role in priority order to the row of the
  highest utility and removes that row; a robot takes the role it wins.  Penalised robots
  have no row.  So 2 field players are striker and defender one, 4 add jolly and defender
  two, 6 add libero and supporter.  No communication: each robot fills the matrix from its
  own world model and only its own row carries persistence, as in SPQR.
* **Positions**: striker: the ball; defender one / two (``LibDefenderProvider``): with the
  ball in our half, on the line from the ball to the left / right post (0.1 m inside) where
  it meets a circle round the point 0.2 m in front of our goal centre, radius 0.8 .. 0.9 m /
  1.9 .. 2.1 m growing with the ball's distance to our penalty area
  (``targetOnSemiCircle``); with the ball in their half, fixed spots (-3.6, 0.55) and
  (-2.2, -0.35).  Supporter (``LibSupporterProvider``): 1.5 m behind the ball, x in
  [-1.2, 0], 0.5 m inside the touch lines.  Jolly / libero (``LibJollyProvider``,
  ``LibLiberoProvider``): a node of a position graph in their half (left / right; the
  central graph when the ball is in the jolly's zone), moving from the node nearest the robot
  to the neighbour of best ``getInversePassUtility`` (a pass from the ball there: Gaussian
  in its length round 3 m, times the nearest opponent's distance to the pass line up to
  0.3 m; 0 unless 0.7 m nearer their goal than the ball) by a 0.1 margin, at most every 10 s.
* **Striker** (``BasicStrikerCard``, ``LibStrikerProvider::shouldKick`` / ``goalTarget`` /
  ``getStrikerDribblePoint``, ``LibPassProvider::getBestPassage``): kick at the goal when
  ``shouldKick``; else pass when a team-mate's "killer" spot (0.4 m past it towards their
  goal) has pass utility above 0.5; else dribble 1 m towards the dribble point (the goal-area
  direction bent away from opponents within 2 m).
* **Defenders** kick the ball away (a long walk kick ahead, or straight up the field) when it
  is within 0.4 m; the **goalkeeper** (``GoalieCoreCard``, ``GoalieStrikeCard``) stands
  0.22 m in front of the goal line at the ball's y (0.2 m inside the posts), at the goal
  centre with the ball beyond x = 0.75 m, and shoots at their goal when the ball is in its
  goal rectangle.

SPQR's constants are for the 9 x 6 m field: field positions are mapped onto ours (x by
L / 9, y by W / 6: our field is theirs rescaled), sizes of robots and ball are not.  What SPQR
inherits from B-Human unchanged (the walk, the kick engine, the world model) is the shared
skills here, as in :mod:`soccermdp.domain.teams.bhuman` (the go-to, approach-and-kick, the
free goal sectors).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose, unit, wrap_angle
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import STAND, Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.goalie import GOALIE_WALK
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import DEFAULT_APPROACH, ApproachParams, approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.sectors import free_sectors
from soccermdp.domain.teams.squad import face_ball_at, opponents_xy
from soccermdp.domain.teams.striker import ideal_target

#: SPQR's field (``Config/Locations/Default/fieldDimensions.cfg``): half length and width (m).
SPQR_HALF_LENGTH = 4.5
SPQR_HALF_WIDTH = 3.0
#: ``xPosOpponentGoal`` (the goal's back, 5055 mm): what the pass utilities measure to.
SPQR_GOAL_BACK = 5.055
#: ``xPosOpponentPenaltyArea`` 2850, ``yPosLeftPenaltyArea`` 2000 mm.
SPQR_PENALTY_X = 2.85
SPQR_PENALTY_Y = 2.0
#: ``xPosOpponentGoalArea`` 3900 mm: the dribble aims at its centre.
SPQR_GOAL_AREA_X = 3.9
#: ``xPosOpponentPenaltyMark`` 3200 and ``yPosLeftGoalArea`` 1100 mm: the goalie's "goal
#: rectangle" (``FieldBallProvider::checkIfBallIsInsideGoalRectangle``) reaches from the goal
#: line to the penalty mark, as wide as the goal area.
SPQR_PENALTY_MARK_X = 3.2
SPQR_GOAL_AREA_Y = 1.1

#: ``PLAYER_ROLES`` (newCoordinator.h): the auction's priority order.
ROLES: tuple[str, ...] = ("striker", "defenderone", "jolly", "defendertwo", "libero", "supporter")

#: The position graphs (``Config/Graphs/positionGraph{Jolly,Central,Libero}.txt``, mm -> m):
#: nodes (x, y) by id, then the edges in the file's order (it sets the neighbours' order).
Graph = tuple[tuple[tuple[float, float], ...], tuple[tuple[int, int], ...]]
_SIDE_EDGES = ((0, 1), (1, 2), (2, 3), (3, 4), (0, 5), (1, 5), (2, 5), (3, 5), (4, 5), (4, 2))
JOLLY_GRAPH: Graph = (
    ((3.15, 1.15), (2.85, 2.0), (1.95, 2.2), (0.75, 2.2), (0.75, 1.25), (1.95, 1.25)),
    _SIDE_EDGES,
)
LIBERO_GRAPH: Graph = (
    ((3.15, -1.15), (2.85, -2.0), (1.95, -2.2), (0.75, -2.2), (0.75, -1.25), (1.95, -1.25)),
    _SIDE_EDGES,
)
CENTRAL_GRAPH: Graph = (
    ((3.15, -0.35), (3.15, 0.35), (1.95, -0.65), (1.95, 0.65), (0.75, -0.35), (0.75, 0.35)),
    ((0, 2), (2, 4), (4, 5), (5, 3), (3, 1), (1, 0), (2, 3)),
)


@dataclass(frozen=True, slots=True)
class SpqrParams:
    """SPQR's constants (their names in brackets); metres on their 9 x 6 m field unless said."""

    #: Utility matrix (``Config/newCoordinator.cfg``): ``distance_weight`` 1000 (per mm: 1 per m),
    distance_weight: float = 1.0
    #: ``angle_weight`` (per rad),
    angle_weight: float = 0.01
    #: ``persistence_weight``, ``persistence_discount_factor``, ``discounting_time`` (s).
    persistence_weight: float = 0.5
    persistence_discount: float = 0.9
    discounting_time: float = 1.0
    #: LibPass (``libPassProvider.cfg``): ``bestPassageDistance``, ``passageVariance`` 3000 mm,
    best_pass: float = 3.0
    pass_sigma: float = 3.0
    #: ``closestInterceptorThreshold`` 300 mm (a robot's reach: not scaled),
    interceptor: float = 0.3
    #: ``minDistanceGain`` 700 mm, the killer pass 400 mm past the mate (``getBestPassage``).
    min_gain: float = 0.7
    killer: float = 0.4
    #: BasicStrikerCard ``shouldPassThreshold``.
    pass_threshold: float = 0.5
    #: ``kickIntervalThreshold`` 80 mm: the free strip of the goal line that makes a shot (a
    #: ball-size margin: not scaled).
    kick_interval: float = 0.08
    #: shouldKick: opponents "in front" (body x > -150 mm) within 2000 mm,
    front_back: float = 0.15
    front_radius: float = 2.0
    #: the corner strips beside their posts (120 mm deep, 100 mm outside the post) where no shot is taken,
    corner_depth: float = 0.12
    corner_post: float = 0.1
    #: "near their goal" is past the penalty area less 800 mm while kicking; "far enough" 800 mm
    #: past the half-way line to shoot (0 while kicking); a clearance behind half our half (+400 mm).
    kick_back: float = 0.8
    shoot_x: float = 0.8
    clear_back: float = 0.4
    #: BasicStrikerCard: a new kick target when the robot is 300 mm from the ball, or the ball
    #: moved 500 mm, or the kick state is younger than 200 ms; ASAP when an opponent is within
    #: 750 mm (robot and ball sizes: not scaled).
    retarget_near: float = 0.3
    retarget_move: float = 0.5
    retarget_time: float = 0.2
    asap_opponent: float = 0.75
    #: goalTarget: aim 1000 mm behind the goal line from x >= 3500, |y| < 500 mm.
    deep_aim: float = 1.0
    deep_x: float = 3.5
    deep_y: float = 0.5
    #: getStrikerDribblePoint: ``steplen`` 1000 mm; an opponent within 200 mm of the line
    #: to goal sends the dribble right.
    steplen: float = 1.0
    on_line: float = 0.2
    #: Jolly / libero: ``hysteresis_utility`` 0.1, ``hysteresis_time`` 10 s.
    graph_margin: float = 0.1
    graph_time: float = 10.0
    #: LibSupporterProvider: 1500 mm behind the ball, x in [-1200, 0], 500 mm off the touch lines.
    support_back: float = 1.5
    support_lo: float = -1.2
    support_hi: float = 0.0
    support_side: float = 0.5
    #: LibDefenderProvider: semicircle radii (mm 800 / 900, 1900 / 2100), post offset 100 mm,
    #: circle centre 200 mm in front of our goal line, the ball clipped to x >= -3500.
    d1_radii: tuple[float, float] = (0.8, 0.9)
    d2_radii: tuple[float, float] = (1.9, 2.1)
    post_in: float = 0.1
    circle_front: float = 0.2
    ball_back: float = 3.5
    #: the defenders' spots with the ball in their half.
    d1_spot: tuple[float, float] = (-3.6, 0.55)
    d2_spot: tuple[float, float] = (-2.2, -0.35)
    #: DefenderoneCard / DefendertwoCard: kick the ball within 400 mm (a reach: not scaled)
    #: ahead if facing within 60 degrees of +x, else straight up the field; a long walk kick
    #: at the bottom of its range (``walkForwardsLong`` 2500 mm).
    spazz_reach: float = 0.4
    spazz_cone: float = math.radians(60.0)
    spazz_kick: float = 2.5
    #: GoalieCoreCard: ``goalieLine`` 220 mm, 200 mm inside the posts; walk when more than
    #: 200 mm (y) / 150 mm (x) off; beyond ball x 750 mm wait 250 mm in front of the goal centre.
    goalie_line: float = 0.22
    goalie_post: float = 0.2
    goalie_tol_y: float = 0.2
    goalie_tol_x: float = 0.15
    goalie_far_ball: float = 0.75
    goalie_wait: float = 0.25
    #: ``BallModel::seenPercentage`` > 40 to shoot (not while kicking): ours over 2 s of thinks.
    seen_percent: float = 40.0
    seen_window: int = 20
    #: Width (m) of a robot as an obstacle to a shot (as :mod:`bhuman`'s: a NAO's shoulders).
    robot_width: float = 0.24
    #: alignPrecisely = !doItASAP: our approach's heading tolerance when not precise (rad).
    loose_heading: float = 0.2


DEFAULT_SPQR = SpqrParams()
#: GoToBallAndKick with ``alignPrecisely`` false.
LOOSE_APPROACH = ApproachParams(heading_tolerance=DEFAULT_SPQR.loose_heading)


@dataclass(frozen=True, slots=True)
class Scale:
    """Our field onto SPQR's: their x = ours / sx, y = ours / sy."""

    sx: float
    sy: float

    @staticmethod
    def of(field: FieldSpec) -> Scale:
        return Scale(field.half_length / SPQR_HALF_LENGTH, field.half_width / SPQR_HALF_WIDTH)

    def to_spqr(self, p: Point) -> Point:
        return Point(p.x / self.sx, p.y / self.sy)

    def to_ours(self, p: Point) -> Point:
        return Point(p.x * self.sx, p.y * self.sy)

    def post(self, field: FieldSpec) -> float:
        """Our post's y (post centre) on SPQR's field (``yPosLeftGoal``)."""
        return 0.5 * field.goal_width / self.sy


# ----------------------------------------------------------------- geometry (SPQR's frame)


def segment_distance(a: Point, b: Point, robots: FloatArray) -> FloatArray:
    """``Geometry::getDistanceToEdge``: each robot's distance to the segment a-b."""
    dx, dy = b.x - a.x, b.y - a.y
    rx, ry = robots[:, 0] - a.x, robots[:, 1] - a.y
    dd = dx * dx + dy * dy
    if dd == 0.0:
        out: FloatArray = np.hypot(rx, ry)
        return out
    t = np.clip((rx * dx + ry * dy) / dd, 0.0, 1.0)
    res: FloatArray = np.hypot(rx - t * dx, ry - t * dy)
    return res


def pass_utility(
    frm: Point, target: Point, ball: Point, opponents: FloatArray, p: SpqrParams = DEFAULT_SPQR
) -> float:
    """``LibPassProvider::getPassUtility`` (``getInversePassUtility`` with ``frm`` the ball).

    0 unless ``target`` is ``min_gain`` nearer the goal's back than ``frm``; else a Gaussian
    of the distance frm-target (mean and sd 3 m, 1 at its top) times the nearest opponent's
    distance to the segment ball-target, up to ``interceptor``, over ``interceptor``.  In
    SPQR's frame (opponents too); the team-message age factor is 1 (no messages here).
    """
    gx = SPQR_GOAL_BACK
    if math.hypot(gx - target.x, target.y) + p.min_gain > math.hypot(gx - frm.x, frm.y):
        return 0.0
    d = math.hypot(target.x - frm.x, target.y - frm.y)
    distance = math.exp(-0.5 * ((d - p.best_pass) / p.pass_sigma) ** 2)
    if opponents.shape[0] == 0:
        return distance
    near = float(np.min(segment_distance(ball, target, opponents)))
    return min(near, p.interceptor) / p.interceptor * distance


def best_passage(
    me: Point, ball: Point, mates: FloatArray, opponents: FloatArray, p: SpqrParams = DEFAULT_SPQR
) -> tuple[Point, float]:
    """``getBestPassage``: the killer spot (``killer`` past a mate towards the goal centre on
    the goal line) of the best pass utility; (goal centre, 0) if none is above 0."""
    best, best_u = Point(SPQR_HALF_LENGTH, 0.0), 0.0
    for mx, my in mates.tolist():
        ux, uy = unit(SPQR_HALF_LENGTH - mx, -my)
        spot = Point(mx + p.killer * ux, my + p.killer * uy)
        u = pass_utility(me, spot, ball, opponents, p)
        if u > best_u:
            best, best_u = spot, u
    return best, best_u


def target_on_semicircle(
    ball: Point, post: Point, r_min: float, r_max: float, p: SpqrParams = DEFAULT_SPQR
) -> Point:
    """``LibDefenderProvider::targetOnSemiCircle``: where the line ball -> post meets the
    circle round (-4.5 + 0.2, 0) whose radius grows from r_min to r_max with the ball's
    distance to our penalty area (over 2.85 m, capped); the exit nearer the ball if the
    far one lies behind the goal line; (-3, 0) if they do not meet; x >= -4."""
    start = Point(max(ball.x, -p.ball_back), ball.y)
    dx, dy = post.x - start.x, post.y - start.y
    alpha = min(1.0, penalty_area_distance(ball) / SPQR_PENALTY_X)
    radius = r_min + alpha * (r_max - r_min)
    cx = -SPQR_HALF_LENGTH + p.circle_front
    qx, qy = start.x - cx, start.y
    a = dx * dx + dy * dy
    b = 2.0 * (dx * qx + dy * qy)
    c = qx * qx + qy * qy - radius * radius
    delta = b * b - 4.0 * a * c
    if a == 0.0 or delta < 0.0:
        return Point(-3.0, 0.0)
    first = (-b + math.sqrt(delta)) / (2.0 * a)
    second = (-b - math.sqrt(delta)) / (2.0 * a)
    t = first if start.x + first * dx > -SPQR_HALF_LENGTH else second
    return Point(max(start.x + t * dx, -4.0), start.y + t * dy)


def penalty_area_distance(ball: Point) -> float:
    """``FieldBall::distanceToOwnPenaltyArea`` (0 inside) on SPQR's field."""
    dx = max(0.0, ball.x + SPQR_PENALTY_X)
    dy = max(0.0, abs(ball.y) - SPQR_PENALTY_Y)
    return math.hypot(dx, dy)


def _inside_spqr(q: Point) -> bool:
    return abs(q.x) <= SPQR_HALF_LENGTH and abs(q.y) <= SPQR_HALF_WIDTH


def defender_positions(ball: Point, post_y: float, p: SpqrParams = DEFAULT_SPQR) -> tuple[Point, Point]:
    """Defender one's and two's targets (``getDefenderonePosition`` / ``...twoPosition``)."""
    if ball.x > 0.0:
        return Point(*p.d1_spot), Point(*p.d2_spot)
    left = Point(-SPQR_HALF_LENGTH, post_y - p.post_in)
    right = Point(-SPQR_HALF_LENGTH, -post_y + p.post_in)
    one = target_on_semicircle(ball, left, *p.d1_radii, p=p)
    two = target_on_semicircle(ball, right, *p.d2_radii, p=p)
    one = one if _inside_spqr(one) else Point(-3.0, -1.0)
    two = two if _inside_spqr(two) else Point(-3.0, 1.0)
    return one, two


def supporter_position(ball: Point, p: SpqrParams = DEFAULT_SPQR) -> Point:
    """``getSupporterPosition``: ``support_back`` behind the ball, clipped."""
    x = min(max(ball.x - p.support_back, p.support_lo), p.support_hi)
    side = SPQR_HALF_WIDTH - p.support_side
    return Point(x, min(max(ball.y, -side), side))


def _in_rectangle(graph: Graph, q: Point) -> bool:
    """``checkPointInsideGraphRectangle``: the nodes' bounding box, a y of +-2.2 m widened to +-3.1."""
    xs = [n[0] for n in graph[0]]
    ys = [n[1] for n in graph[0]]
    hi_y = 3.1 if max(ys) == 2.2 else max(ys)
    lo_y = -3.1 if min(ys) == -2.2 else min(ys)
    return min(xs) <= q.x <= max(xs) and lo_y <= q.y <= hi_y


def neighbours(graph: Graph, node: int) -> list[int]:
    """The node's neighbours in the order ``UndirectedGraph::loadFromFile`` links them."""
    out: list[int] = []
    for a, b in graph[1]:
        if a == node:
            out.append(b)
        elif b == node:
            out.append(a)
    return out


def graph_step(
    graph: Graph, me: Point, ball: Point, opponents: FloatArray, p: SpqrParams = DEFAULT_SPQR
) -> Point:
    """``getJollyPositionGraph``'s node choice (before the time hysteresis): from the node
    nearest ``me`` (first on ties), the first neighbour whose inverse pass utility beats the
    best so far (the node's own plus ``graph_margin`` for the first, plus 0 after)."""
    nodes = graph[0]
    d = [math.hypot(x - me.x, y - me.y) for x, y in nodes]
    current = min(range(len(nodes)), key=lambda i: (d[i], i))
    best = current
    best_u = pass_utility(ball, Point(*nodes[current]), ball, opponents, p)
    margin = p.graph_margin
    for n in neighbours(graph, current):
        u = pass_utility(ball, Point(*nodes[n]), ball, opponents, p)
        if u > best_u + margin:
            best, best_u, margin = n, u, 0.0
    return Point(*nodes[best])


def choose_graph(side: Graph, ball: Point) -> Graph:
    """The side graph, or the central one when the ball is in the side graph's rectangle."""
    return CENTRAL_GRAPH if _in_rectangle(side, ball) and not _in_rectangle(CENTRAL_GRAPH, ball) else side


class GraphTarget:
    """A jolly's / libero's target: :func:`graph_step` at most every ``graph_time`` seconds."""

    def __init__(self, side: Graph, p: SpqrParams = DEFAULT_SPQR) -> None:
        self.side = side
        self.p = p
        self.target: Point | None = None
        self.since = -math.inf

    def update(self, time: float, me: Point, ball: Point, opponents: FloatArray) -> Point:
        if self.target is None or time - self.since > self.p.graph_time:
            self.target = graph_step(choose_graph(self.side, ball), me, ball, opponents, self.p)
            self.since = time
        return self.target


# ----------------------------------------------------------------- the role auction


def utility_matrix(
    poses: list[Pose], targets: list[Point], p: SpqrParams = DEFAULT_SPQR
) -> FloatArray:
    """``computeMatrix`` without persistence: rows robots, columns roles (SPQR's frame)."""
    xy = np.array([(q.x, q.y) for q in poses], dtype=np.float64).reshape(-1, 2)
    th = np.array([q.theta for q in poses], dtype=np.float64)
    t = np.array([(q.x, q.y) for q in targets], dtype=np.float64).reshape(-1, 2)
    dx = t[None, :, 0] - xy[:, None, 0]
    dy = t[None, :, 1] - xy[:, None, 1]
    dist = np.hypot(dx, dy)
    err = np.abs(np.arctan2(dy, dx) - th[:, None])
    err = np.minimum(err, 2.0 * math.pi - err)
    out: FloatArray = p.distance_weight / (dist + 1e-10) + p.angle_weight / (err + 1e-10)
    return out


def auction(matrix: FloatArray, me: int) -> int:
    """``getBestRole``: each column in order goes to its best row (first on ties), whose row
    is then removed; the column row ``me`` wins (the first, striker, if none)."""
    m = matrix.copy()
    for col in range(m.shape[1]):
        best = int(np.argmax(m[:, col]))
        if best == me:
            return col
        m[best, :] = -1.0
    return 0


# ----------------------------------------------------------------- the striker's geometry


def goal_areas(field: FieldSpec, ball: Point, robots: FloatArray, width: float) -> list[tuple[float, float]]:
    """The free areas of their goal line seen from the ball, (y right, y left), right to left:
    the free goal sectors (:func:`~soccermdp.domain.teams.sectors.free_sectors`) met with the line."""
    hx, hg = field.half_length, 0.5 * field.goal_width
    dx = max(hx - ball.x, 1e-3)
    out = []
    for s in free_sectors(field, ball, robots, width):
        lo = min(max(ball.y + dx * math.tan(max(s.lo, -1.55)), -hg), hg)
        hi = min(max(ball.y + dx * math.tan(min(s.hi, 1.55)), -hg), hg)
        if hi > lo:
            out.append((lo, hi))
    return out


def goal_target(
    field: FieldSpec, scale: Scale, me: Point, ball: Point, robots: FloatArray, p: SpqrParams = DEFAULT_SPQR
) -> tuple[Point, float]:
    """``goalTargetWithArea(_, forceHeuristic=true)``: the middle of the best free area and its
    width (``interval``; -1 m and the goal centre when there is none).  The best area: ours is
    the widest (SPQR's ``areaValueHeuristic`` weighs the obstacles' and posts' distances).
    Aimed ``deep_aim`` behind the line from close in front of the goal."""
    areas = goal_areas(field, ball, robots, p.robot_width)
    hx = field.half_length
    if not areas:
        return Point(hx, 0.0), -1.0
    lo, hi = max(areas, key=lambda a: (a[1] - a[0], -abs(a[0] + a[1])))
    mine = scale.to_spqr(me)
    deep = mine.x >= p.deep_x and abs(mine.y) < p.deep_y
    x = hx + p.deep_aim * scale.sx if deep else hx
    return Point(x, 0.5 * (lo + hi)), hi - lo


def should_kick(
    field: FieldSpec,
    scale: Scale,
    me: Pose,
    ball: Point,
    opponents: FloatArray,
    interval: float,
    seen_percent: float,
    kicking: bool,
    p: SpqrParams = DEFAULT_SPQR,
) -> bool:
    """``LibStrikerProvider::shouldKick`` (``kicking``: already in the kick state)."""
    b = scale.to_spqr(ball)
    post = scale.post(field)
    if b.x > SPQR_HALF_LENGTH - p.corner_depth and abs(b.y) > post + p.corner_post:
        return False
    mine = scale.to_spqr(me.point)
    c, s = math.cos(me.theta), math.sin(me.theta)
    front = 0
    ours_half = 0
    for ox, oy in opponents.tolist():
        rx, ry = ox - me.x, oy - me.y
        if c * rx + s * ry > -p.front_back and math.hypot(rx, ry) < p.front_radius * scale.sx:
            front += 1
        if ox < 0.0:
            ours_half += 1
    if mine.x > SPQR_PENALTY_X - (p.kick_back if kicking else 0.0) and front > (2 if kicking else 3):
        return True
    if (
        interval > (-1e-3 if kicking else p.kick_interval)
        and mine.x > (0.0 if kicking else p.shoot_x)
        and seen_percent > (0.0 if kicking else p.seen_percent)
    ):
        return True
    return mine.x < -0.5 * SPQR_HALF_LENGTH + (p.clear_back if kicking else 0.0) and ours_half > 1


def _circles(c0: Point, r0: float, c1: Point, r1: float) -> list[Point]:
    """``Geometry::getIntersectionOfCircles``: 0, 1 or 2 points."""
    dx, dy = c1.x - c0.x, c1.y - c0.y
    d = math.hypot(dx, dy)
    if d == 0.0 or d > r0 + r1 or d < abs(r0 - r1):
        return []
    a = (r0 * r0 - r1 * r1 + d * d) / (2.0 * d)
    h2 = r0 * r0 - a * a
    mx, my = c0.x + a * dx / d, c0.y + a * dy / d
    if h2 <= 0.0:
        return [Point(mx, my)]
    h = math.sqrt(h2)
    return [Point(mx + h * dy / d, my - h * dx / d), Point(mx - h * dy / d, my + h * dx / d)]


def _angle_between(c: Point, a: Point, b: Point) -> float:
    """``angleBetweenGlobalVectors``: the unsigned angle at c between c->a and c->b."""
    return abs(wrap_angle(math.atan2(b.y - c.y, b.x - c.x) - math.atan2(a.y - c.y, a.x - c.x)))


def dribble_point(ball: Point, opponents: FloatArray, p: SpqrParams = DEFAULT_SPQR) -> Point:
    """``getStrikerDribblePoint`` (SPQR's frame): ``steplen`` from the ball towards their goal
    area's centre, bent away from the opponents within 2 steplen: each one whose circle
    (radius steplen, growing past 0.5 steplen) holds that point adds the crossing of its circle
    with the step circle (the right one if it stands on the line to goal, else the one nearer the
    goal direction) weighted 1 / its distance, against the goal point's 1 / distance to the goal;
    the mean is put back on the step circle; turned back, the step goes square (the larger x).
    The field-border terms are left out (the point is kept on the field instead)."""
    step = p.steplen
    goal = Point(SPQR_GOAL_AREA_X, 0.0)
    ux, uy = unit(goal.x - ball.x, goal.y - ball.y)
    ahead = Point(ball.x + step * ux, ball.y + step * uy)
    goal_w = 1.0 / max(math.hypot(goal.x - ball.x, goal.y - ball.y), 1e-6)
    sx, sy, sw = goal_w * ahead.x, goal_w * ahead.y, goal_w
    for ox, oy in opponents.tolist():
        opp = Point(ox, oy)
        d = math.hypot(ox - ball.x, oy - ball.y)
        if d >= 2.0 * step or d == 0.0:
            continue
        r = step + step * (d - 0.5 * step) / (1.5 * step) if d > 0.5 * step else step
        if math.hypot(ahead.x - ox, ahead.y - oy) > r:
            continue
        pts = _circles(ball, step, opp, r)
        if not pts:
            continue
        if len(pts) == 2:
            line = abs((ox - ball.x) * uy - (oy - ball.y) * ux)
            if line < p.on_line:
                q = pts[0] if pts[0].y < pts[1].y else pts[1]
            else:
                a0, a1 = _angle_between(ball, ahead, pts[0]), _angle_between(ball, ahead, pts[1])
                q = pts[0] if a0 < a1 else pts[1]
        else:
            q = pts[0]
        w = 1.0 / d
        sx, sy, sw = sx + w * q.x, sy + w * q.y, sw + w
    tx, ty = sx / sw, sy / sw
    vx, vy = unit(tx - ball.x, ty - ball.y)
    if vx * ux + vy * uy < 0.0:  # cos(angle to the goal direction) < 0: square, the larger x
        a, b = Point(ball.x - step * uy, ball.y + step * ux), Point(ball.x + step * uy, ball.y - step * ux)
        return a if a.x > b.x else b
    return Point(ball.x + step * vx, ball.y + step * vy)


def mirror_angle(ball: Point, me: Point, goal: Point) -> float:
    """``getMirrorAngle``: the heading halfway between me->ball and me->goal."""
    ax, ay = unit(ball.x - me.x, ball.y - me.y)
    cx, cy = unit(goal.x - me.x, goal.y - me.y)
    if abs(ax + cx) < 1e-9 and abs(ay + cy) < 1e-9:
        return math.atan2(ay, ax)
    return math.atan2(ay + cy, ax + cx)


def goalie_target(ball: Point, post_y: float, p: SpqrParams = DEFAULT_SPQR) -> Point:
    """GoalieCoreCard's spot (SPQR's frame): on its line at the ball's y inside the posts, or
    waiting in front of the goal centre with the ball past ``goalie_far_ball``."""
    if ball.x > p.goalie_far_ball:
        return Point(-SPQR_HALF_LENGTH + p.goalie_wait, 0.0)
    lim = max(post_y - p.goalie_post, 0.0)
    return Point(-SPQR_HALF_LENGTH + p.goalie_line, min(max(ball.y, -lim), lim))


#: The shortest kick asked for (m): a kick distance must be positive.
MIN_KICK = 0.1


def kick_length(kicks: tuple[float, ...], distance: float) -> float:
    """A kick that rolls ``distance`` m (KickCommand takes any distance), at most the longest."""
    return min(max(distance, MIN_KICK), max(kicks))


def nearest(robots: FloatArray, p: Point) -> float:
    """The distance from ``p`` to the nearest of ``robots`` (inf if none)."""
    return float(np.min(np.hypot(robots[:, 0] - p.x, robots[:, 1] - p.y))) if robots.shape[0] else math.inf


# ----------------------------------------------------------------- the brain


class SpqrBrain(TeamBrain):
    params: SpqrParams = DEFAULT_SPQR

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        p = self.params
        self.scale = Scale.of(self.field)
        self.role: str | None = None
        self.persistence = p.persistence_weight
        self.discount_start = 0.0
        self.jolly = GraphTarget(JOLLY_GRAPH, p)
        self.libero = GraphTarget(LIBERO_GRAPH, p)
        self.seen: deque[bool] = deque(maxlen=p.seen_window)
        self.targets: list[Point] = []
        # BasicStrikerCard's state: dribble / kick / pass, since when, and its kept choices
        self.state = "dribble"
        self.state_since = 0.0
        self.pass_target = Point(0.0, 0.0)
        self.kick_target: Point | None = None
        self.kick_ball = Point(0.0, 0.0)
        self.asap = False

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        self.seen.append(perception.ball is not None)
        b = clamp_ball(self.field, ball)
        opps = opponents_xy(perception)
        if self.goalie or is_goalie(perception.me):
            return self.keep(perception, b, opps)
        role = self.assign(perception, b, opps)
        if role == "striker":
            return self.strike(perception, b, opps)
        self.state = "dribble"  # the striker card starts afresh next time
        self.kick_target = None
        me = perception.me.pose
        if role in ("defenderone", "defendertwo") and me.point.distance_to(b) <= self.params.spazz_reach:
            return self.spazz(perception, b, role)
        target = self.scale.to_ours(self.targets[ROLES.index(role)])
        if role in ("jolly", "libero"):
            goal = Point(self.field.half_length, 0.0)
            heading = mirror_angle(b, target, goal)
            cmd = go_to(perception, self.body, Pose(target.x, target.y, heading))
        else:
            cmd = face_ball_at(perception, self.body, target, b)
        return cmd, Annotation("P", positioning_target=target, mode=role)

    # -- roles

    def role_targets(self, time: float, me: Point, ball: Point, opps: FloatArray) -> list[Point]:
        """Each role's position (SPQR's frame), in ROLES' order; the graphs step as they do
        every cycle on every robot (LibJolly/LibLibero run whatever the role)."""
        p = self.params
        one, two = defender_positions(ball, self.scale.post(self.field), p)
        jolly = self.jolly.update(time, me, ball, opps)
        libero = self.libero.update(time, me, ball, opps)
        return [ball, one, jolly, two, libero, supporter_position(ball, p)]

    def assign(self, perception: Perception, ball: Point, opps: FloatArray) -> str:
        """``NewCoordinator::updatePlayingRole`` for this robot."""
        p = self.params
        sc = self.scale
        robots = [
            r for r in (perception.me, *perception.teammates) if not r.penalised and not is_goalie(r)
        ]
        robots.sort(key=lambda r: r.number)
        poses = [Pose(r.pose.x / sc.sx, r.pose.y / sc.sy, r.pose.theta) for r in robots]
        me_row = next(i for i, r in enumerate(robots) if r.number == perception.me.number)
        spqr_ball = sc.to_spqr(ball)
        spqr_opps = opps / np.array([sc.sx, sc.sy]) if opps.shape[0] else opps
        self.targets = self.role_targets(perception.time, poses[me_row].point, spqr_ball, spqr_opps)
        matrix = utility_matrix(poses, self.targets, p)
        if perception.time - self.discount_start >= p.discounting_time:
            self.persistence *= p.persistence_discount
            self.discount_start = perception.time
        if self.role is not None:
            matrix[me_row, ROLES.index(self.role)] += self.persistence
        role = ROLES[auction(matrix, me_row)]
        if role != self.role:
            self.persistence = p.persistence_weight
            self.discount_start = perception.time
        self.role = role
        return role

    # -- the striker

    def seen_percent(self) -> float:
        return 100.0 * sum(self.seen) / len(self.seen) if self.seen else 0.0

    def strike(
        self, perception: Perception, ball: Point, opps: FloatArray
    ) -> tuple[RobotCommand, Annotation]:
        """BasicStrikerCard: dribble -> kick / pass, kick -> dribble, pass -> kick / dribble."""
        p = self.params
        sc = self.scale
        me = perception.me.pose
        robots = np.array(
            [(r.pose.x, r.pose.y) for r in (*perception.teammates, *perception.opponents) if not r.penalised
             and r.pose.x > me.x],
            dtype=np.float64,
        ).reshape(-1, 2)
        _, interval = goal_target(self.field, sc, me.point, ball, robots, p)
        seen = self.seen_percent()
        spqr_me, spqr_ball = sc.to_spqr(me.point), sc.to_spqr(ball)
        spqr_opps = opps / np.array([sc.sx, sc.sy]) if opps.shape[0] else opps
        mates = np.array(
            [(r.pose.x / sc.sx, r.pose.y / sc.sy) for r in perception.teammates if not r.penalised],
            dtype=np.float64,
        ).reshape(-1, 2)
        now = perception.time
        state = self.state
        if state == "kick":
            if not should_kick(self.field, sc, me, ball, opps, interval, seen, True, p):
                state = "dribble"
        elif should_kick(self.field, sc, me, ball, opps, interval, seen, False, p):
            state = "kick"
        elif state == "pass":
            if pass_utility(spqr_me, self.pass_target, spqr_ball, spqr_opps, p) <= p.pass_threshold:
                state = "dribble"
        else:
            target, u = best_passage(spqr_me, spqr_ball, mates, spqr_opps, p)
            if u > p.pass_threshold:
                state = "pass"
                self.pass_target = target
        if state != self.state:
            self.state, self.state_since = state, now
        kicks = self.preset.decision.kicks
        if state == "kick":
            if (
                self.kick_target is None
                or now - self.state_since < p.retarget_time
                or me.point.distance_to(ball) > p.retarget_near
                or ball.distance_to(self.kick_ball) > p.retarget_move
            ):
                self.asap = nearest(opps, me.point) < p.asap_opponent
                self.kick_target, _ = goal_target(self.field, sc, me.point, ball, robots, p)
                self.kick_ball = ball
            aim, distance, q = self.kick_target, self.max_kick, interval
            params = LOOSE_APPROACH if self.asap else DEFAULT_APPROACH
        else:
            self.kick_target = None
            if state == "pass":
                aim = sc.to_ours(self.pass_target)
                distance = kick_length(kicks, ball.distance_to(aim))
                q = pass_utility(spqr_me, self.pass_target, spqr_ball, spqr_opps, p)
            else:
                aim = sc.to_ours(dribble_point(spqr_ball, spqr_opps, p))
                distance = kick_length(kicks, ball.distance_to(aim))
                q = 0.0
            params = DEFAULT_APPROACH
        direction = math.atan2(aim.y - ball.y, aim.x - ball.x)
        cmd = approach_and_kick(perception, self.body, ball, direction, distance, params)
        chosen = KickCandidate(ideal_target(ball, direction, distance), q)
        return cmd, Annotation("K", chosen_kick=chosen, positioning_target=aim, mode=f"striker:{state}")

    # -- the defenders' clearance and the goalie

    def spazz(self, perception: Perception, ball: Point, role: str) -> tuple[RobotCommand, Annotation]:
        """goToBallAndSpazz: a long walk kick ahead if facing within 60 degrees of +x, else up the field."""
        p = self.params
        me = perception.me.pose
        direction = me.theta if abs(wrap_angle(me.theta)) < p.spazz_cone else 0.0
        distance = kick_length(self.preset.decision.kicks, p.spazz_kick * self.scale.sx)
        cmd = approach_and_kick(perception, self.body, ball, direction, distance)
        chosen = KickCandidate(ideal_target(ball, direction, distance), 0.0)
        return cmd, Annotation("K", chosen_kick=chosen, mode="defender:clear")

    def keep(self, perception: Perception, ball: Point, opps: FloatArray) -> tuple[RobotCommand, Annotation]:
        p = self.params
        sc = self.scale
        me = perception.me.pose
        b = sc.to_spqr(ball)
        if b.x < -SPQR_PENALTY_MARK_X and abs(b.y) < SPQR_GOAL_AREA_Y:  # GoalieStrikeCard
            robots = np.array(
                [(r.pose.x, r.pose.y) for r in (*perception.teammates, *perception.opponents)
                 if not r.penalised and r.pose.x > me.x],
                dtype=np.float64,
            ).reshape(-1, 2)
            aim, interval = goal_target(self.field, sc, me.point, ball, robots, p)
            params = LOOSE_APPROACH if nearest(opps, me.point) < p.asap_opponent else DEFAULT_APPROACH
            direction = math.atan2(aim.y - ball.y, aim.x - ball.x)
            cmd = approach_and_kick(perception, self.body, ball, direction, self.max_kick, params)
            chosen = KickCandidate(ideal_target(ball, direction, self.max_kick), interval)
            return cmd, Annotation("G", chosen_kick=chosen, positioning_target=ball, mode="clear")
        spot = goalie_target(b, sc.post(self.field), p)
        target = sc.to_ours(spot)
        mine = sc.to_spqr(me.point)
        heading = math.atan2(ball.y - target.y, ball.x - target.x)
        near = abs(mine.y - spot.y) <= p.goalie_tol_y and abs(mine.x - spot.x) <= p.goalie_tol_x
        if b.x <= p.goalie_far_ball and near:
            # close enough: stand (SPQR) -- ours turns on the spot to face the ball
            heading = math.atan2(ball.y - me.y, ball.x - me.x)
            if abs(wrap_angle(heading - me.theta)) < GOALIE_WALK.heading_tolerance:
                return STAND, Annotation("G", positioning_target=target, mode="guard")
            target = me.point
        cmd = go_to(perception, self.body, Pose(target.x, target.y, heading), (), GOALIE_WALK)
        return cmd, Annotation("G", positioning_target=target, mode="guard")


def make_spqr(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> SpqrBrain:
    """SPQR Team's 2024 code release: utility-matrix roles (striker, defenders, jolly, libero, supporter)."""
    return SpqrBrain(number, preset, rng, body or preset.body)
