"""A Rhoban-like team (after Rhoban Football Club's KidSize code release, github.com/Rhoban/kid_size_public).

What it is after (commit 1ad2c2f, 2019-09-12, the snapshot head; docs/teams-pool5a.md):

* **The kick strategy** (``Motion/strategy/KickValueIteration.cpp``): a value iteration over
  0.2 m field cells.  An action is a kick (``classic`` or ``small``) and a direction (every 5
  degrees); its outcome distribution is the kick model's noise rounded to cells.  A kick that
  stays on the field costs ``-(5 + d / 0.15)`` (seconds: 5 s to kick, then walking the kick's
  length d at 0.15 m/s); one that leaves the field through their goal mouth (95 % of it) ends
  with reward 0; any other exit ends with -200.  The values start at -1000 and only rise, until
  nothing changes.  We compute this table once per field and kick set (cached), vectorised.
* **The kicker's choice** (``Motion/moves/MCKickController.cpp``, the default kick controller):
  at the ball's cell, every allowed action is scored online with the table's values and a
  reward that (a) penalises a kick whose path meets an opponent (a 0.3 m disc, pushed to 0.6 m
  from the ball): -30 for a goal, -60 otherwise, (b) penalises a goal that cannot count (-60),
  and (c) measures the walk to the ball's next spot from the team-mate that gets there first
  (each may walk our distance to the ball + 0.5 m meanwhile).  Only ``classic`` is allowed
  unless the ball is beyond x = 3 m (or a goal cannot count).
* **The captain** (``Motion/services/CaptainService.cpp`` ``computePlayingPositions``,
  ``getTargetPositions``; ``Motion/strategy/PlacementOptimizer.cpp``): the handler is the
  field player with the least ``distance / 0.2 m/s`` plus 3 s unless it is the current handler;
  the others take four targets (two "attack" targets along the handler's kick, two "defence"
  targets between the ball and our goal), those within 1 m of the ball dropped, by the
  assignment of least walking plus 1000 x |share of attack targets - 0.6|.
* **The handler** (``Motion/moves/Playing.cpp`` ``walkBallStep``): beyond 1.2 m of the ball it
  walks to a point on the ball's line to our goal (the "defend inflection", at most 1.02 m
  behind the ball, only in our half), then approaches and kicks.
* **The goalie** (``Motion/moves/GoalKeeper.cpp``): home 0.5 m in front of the goal; with the
  ball in the danger zone (3.5 m from the goal line) it stands on the line from behind the goal
  centre to the ball; it attacks (clearing kick forward within 80 degrees,
  ``ClearingKickController``) when the ball is within 0.5 m or in the attack zone (2.25 m from
  the line, |y| < 2 m; hysteresis 2.75 m / 2.5 m).

Lengths on Rhoban's 9 x 6 m KidSize field are scaled to ours (x by L / 9, y by W / 6); times,
speeds and body sizes are not (their robots walk 0.2 m/s as ours).  Simplified: each robot runs
the captain on its own perception (no election, no common ball); the goalie's lateral kick and
the grass model are left out; the kick noise is the simulator's realistic kick scatter
integrated by quadrature instead of 10,000 Monte Carlo draws.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import numpy.typing as npt
from scipy import sparse

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose, unit
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.noise import REALISTIC
from soccermdp.domain.sim.types import (
    Annotation,
    BodySpec,
    KickCandidate,
    Perception,
    RobotCommand,
)
from soccermdp.domain.skills.goalie import GOALIE_WALK
from soccermdp.domain.skills.goto import Obstacle, go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.squad import on_field

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True, slots=True)
class KickModel:
    """The kick noise the table integrates: Gaussian direction (rad) and relative length errors."""

    angle_sigma: float = REALISTIC.actuation.kick_angle
    strength_sigma: float = REALISTIC.actuation.kick_strength
    #: Gauss-Hermite points per noise dimension (ours: replaces ``SAMPLES 10000`` Monte Carlo)
    quadrature: int = 11


@dataclass(frozen=True, slots=True)
class RhobanParams:
    """Rhoban's constants (metres on their 9 x 6 m field unless said otherwise)."""

    field_length: float = 9.0
    field_width: float = 6.0
    #: KidSize 2019 goal area (robocup_referee ``Constants::field``; not in the release): 1 x 5 m
    goal_area_length: float = 1.0
    goal_area_width: float = 5.0
    # --- KickValueIteration (constructor defaults, main.cpp's -a / -d) ---
    #: cell size (m, not scaled: a resolution)
    accuracy: float = 0.2
    #: direction step (degrees)
    angle_accuracy: float = 5.0
    #: ``travelRewardDefault``: 5 s per kick plus walking at 0.15 m/s (not scaled)
    kick_time: float = 5.0
    walk_speed: float = 0.15
    #: ``rewardFor``: leaving the field elsewhere than through their goal
    fail_reward: float = -200.0
    #: ``generateModels``: a goal is a crossing within 95 % of the goal mouth
    goal_fraction: float = 0.95
    #: ``generateStates``: the values start here
    initial_score: float = -1000.0
    #: our stop rule for the value iteration (Rhoban: "until nothing changes")
    converged: float = 1e-9
    max_iterations: int = 400
    # --- MCKickController::execute ---
    no_score_penalty: float = -60.0
    blocked_goal_penalty: float = -30.0
    blocked_penalty: float = -60.0
    #: LocalisationService ``opponentsRadius`` (m, not scaled: a body size)
    opponent_radius: float = 0.3
    #: "allies will be able to walk 0.5m more than us before we kick the ball"
    ally_extra_walk: float = 0.5
    #: ``ball.x > 3``: the small kick is allowed beyond this x (scaled)
    small_kick_x: float = 3.0
    # --- CaptainService ---
    robot_speed: float = 0.2
    handler_change_cost: float = 3.0
    pass_placing_ratio: float = 0.75
    pass_placing_offset: float = 0.35
    perpendicular_ball_distance: float = 1.0
    placing_ball_distance: float = 2.0
    avoid_radius: float = 1.0
    aggressivity: float = 0.6
    aggressivity_weight: float = 1000.0
    #: ``backward = ballTarget.x - 0.1 <= ball.x``; the backward attack target goes 1.15 x the kick
    backward_margin: float = 0.1
    backward_stretch: float = 1.15
    # --- PlayingMove ---
    walk_ball_distance: float = 1.2
    inflection_cap: float = 0.85
    approach_hysteresis: float = 1.1
    #: TeamPlayService ``kickOffClearanceDist``: the let-play radius (a robot with no target)
    let_play_radius: float = 1.0
    # --- GoalKeeper ---
    home_x: float = -4.0
    x_attack: float = 2.25
    y_attack: float = 2.0
    distance_attack: float = 0.5
    x_attack_hys: float = 2.75
    y_attack_hys: float = 2.5
    x_ignore_ball: float = 3.5
    #: ``Constants::field.goal_depth`` (0.6 m, KidSize), ``alignBallPos``'s point behind the goal
    goal_depth: float = 0.6
    #: ClearingKickController: kick_dir 0 with tolerance 80 degrees
    clearing_tolerance: float = 80.0
    #: ours: the goalie's "ball quality good" (a filtered ball) is a ball seen within this (s)
    ball_memory: float = 1.0


DEFAULT_RHOBAN = RhobanParams()
DEFAULT_KICK_MODEL = KickModel()


def scales(field: FieldSpec, params: RhobanParams = DEFAULT_RHOBAN) -> tuple[float, float]:
    """Rhoban's field to ours: (x scale, y scale)."""
    return field.length / params.field_length, field.width / params.field_width


# ----------------------------------------------------------------------------------------------
# the kick value table (KickValueIteration)


def kick_lengths(kicks: tuple[float, ...]) -> tuple[float, float]:
    """(classic, small): our longest kick and half of it (the preset's kicks hold both)."""
    classic = max(kicks)
    return classic, classic / 2.0


def directions(n: int) -> FloatArray:
    """The ``n`` kick directions, index a at a x 360 / n degrees, as angles in (-pi, pi]: the
    lower half is the upper one negated exactly, so the table is bit-symmetric about y = 0."""
    a = np.arange(n, dtype=np.float64)
    out: FloatArray = np.where(a <= n // 2, a, a - n) * (2.0 * math.pi / n)
    return out


def kick_template(
    length: float, orientations: FloatArray, accuracy: float, model: KickModel = DEFAULT_KICK_MODEL
) -> tuple[IntArray, sparse.csr_matrix]:
    """``generateTemplate`` for one kick in every direction: the unique cell offsets (u, 2) a
    kick lands on, and the (directions, u) probabilities (rows summing to 1), by Gauss-Hermite
    quadrature of the kick noise."""
    z, w = np.polynomial.hermite_e.hermegauss(model.quadrature)
    w = w / w.sum()
    za, zs = (g.ravel() for g in np.meshgrid(z, z, indexing="ij"))
    p = np.outer(w, w).ravel()
    ang = orientations[:, None] + model.angle_sigma * za[None, :]
    dist = np.maximum(0.0, length * (1.0 + model.strength_sigma * zs))[None, :]
    # rint rounds half to even, Rhoban's round() away from zero: the same except at .5 exactly
    dx = np.rint(dist * np.cos(ang) / accuracy).astype(np.int64).ravel()
    dy = np.rint(dist * np.sin(ang) / accuracy).astype(np.int64).ravel()
    keys, inverse = np.unique(np.stack([dx, dy], axis=1), axis=0, return_inverse=True)
    rows = np.repeat(np.arange(len(orientations)), len(p))
    probs = sparse.csr_matrix(
        (np.tile(p, len(orientations)), (rows, inverse.ravel())), shape=(len(orientations), len(keys))
    )
    probs.sum_duplicates()
    return keys.astype(np.int64), probs


@dataclass(frozen=True, slots=True)
class KickAction:
    """One kick of the table: which kick (0 classic, 1 small), its direction and length."""

    kick: int
    orientation: float
    length: float


@dataclass(frozen=True)
class KickTable:
    """The solved value iteration on one field: values per cell and the per-kick models."""

    field: FieldSpec
    accuracy: float
    nx: int
    ny: int
    #: (nx, ny) cell values (expected reward to a goal, roughly minus seconds)
    values: FloatArray
    #: per kick: the unique cell offsets (u, 2) of any direction, and the (a, u) probabilities
    offsets: tuple[IntArray, ...]
    probs: tuple[sparse.csr_matrix, ...]
    lengths: tuple[float, ...]
    orientations: FloatArray
    #: (nx, ny) best offline action per cell: kick index and direction index
    best_kick: IntArray
    best_dir: IntArray
    iterations: int

    def cell_of(self, p: Point) -> tuple[int, int]:
        """``stateForFieldPos``: the cell of a field point (clamped onto the field)."""
        x = min(max(p.x + 0.5 * self.field.length, 0.0), self.field.length)
        y = min(max(p.y + 0.5 * self.field.width, 0.0), self.field.width)
        ix = min(math.floor(x / self.accuracy + 0.5), self.nx - 1)
        iy = min(math.floor(y / self.accuracy + 0.5), self.ny - 1)
        return ix, iy

    def cell_point(self, ix: int, iy: int) -> Point:
        f, a = self.field, self.accuracy
        return Point(ix * a - 0.5 * f.length, iy * a - 0.5 * f.width)

    def table_action(self, p: Point) -> KickAction:
        """``KickStrategy::actionFor``: the offline best action at the cell of ``p``."""
        ix, iy = self.cell_of(p)
        k = int(self.best_kick[ix, iy])
        return KickAction(k, float(self.orientations[int(self.best_dir[ix, iy])]), self.lengths[k])


def outcomes(
    field: FieldSpec, accuracy: float, goal_fraction: float, nx: int, ny: int,
    ix: IntArray, iy: IntArray, offsets: IntArray,
) -> tuple[IntArray, npt.NDArray[np.bool_], npt.NDArray[np.bool_]]:
    """For cells (c,) and offsets (u, 2): the flat target cell (u, c) (-1 when off the field),
    whether it is a goal and whether it is a failure (``generateModels``)."""
    tx = ix[None, :] + offsets[:, 0:1]
    ty = iy[None, :] + offsets[:, 1:2]
    inside = (tx >= 0) & (tx < nx) & (ty >= 0) & (ty < ny)
    flat = np.where(inside, tx * ny + ty, -1)
    goal = np.zeros(tx.shape, dtype=bool)
    # beyond their goal line (kickX > field_length): a goal if the kick crosses it in the mouth
    iu, ic = np.nonzero(~inside & (tx * accuracy > field.length + 1e-9))
    if len(iu):
        fx = ix[ic] * accuracy
        # Rhoban's fieldY - width / 2, written so that mirrored cells give exactly opposite values
        fy = 0.5 * (2 * iy[ic] - (ny - 1)) * accuracy + 0.5 * ((ny - 1) * accuracy - field.width)
        slope = offsets[iu, 1] / offsets[iu, 0]
        y_cross = fy + (field.length - fx) * slope
        goal[iu, ic] = np.abs(y_cross) < 0.5 * goal_fraction * field.goal_width
    fail = ~inside & ~goal
    return flat, goal, fail


def solve_table(
    field: FieldSpec, kicks: tuple[float, ...], params: RhobanParams = DEFAULT_RHOBAN,
    model: KickModel = DEFAULT_KICK_MODEL,
) -> KickTable:
    """``KickValueIteration::generate`` on our field with our kicks (vectorised)."""
    acc = params.accuracy
    nx = 1 + math.floor(field.length / acc + 1e-9)
    ny = 1 + math.floor(field.width / acc + 1e-9)
    n_dir = round(360.0 / params.angle_accuracy)
    orientations = directions(n_dir)
    lengths = kick_lengths(kicks)
    cells = np.arange(nx * ny)
    ix, iy = cells // ny, cells % ny
    offsets: list[IntArray] = []
    probs: list[sparse.csr_matrix] = []
    gathers: list[IntArray] = []
    rewards: list[FloatArray] = []
    for length in lengths:
        uniq, pm = kick_template(length, orientations, acc, model)
        flat, goal, _fail = outcomes(field, acc, params.goal_fraction, nx, ny, ix, iy, uniq)
        travel = -(params.kick_time + acc * np.hypot(uniq[:, 0], uniq[:, 1]) / params.walk_speed)
        r = np.where(flat >= 0, travel[:, None], np.where(goal, 0.0, params.fail_reward))
        offsets.append(uniq)
        probs.append(pm)
        gathers.append(np.where(flat >= 0, flat, nx * ny))  # nx * ny: the terminal's value 0
        rewards.append(r)
    v = np.full(nx * ny + 1, params.initial_score)
    v[-1] = 0.0
    iterations = 0
    q_all: list[FloatArray] = []
    for iterations in range(1, params.max_iterations + 1):  # noqa: B007 - the count is kept
        q_all = [np.asarray(pm @ (r + v[g])) for pm, r, g in zip(probs, rewards, gathers, strict=True)]
        best = np.max(np.stack([q.max(axis=0) for q in q_all]), axis=0)
        rise = best - v[:-1]
        if not np.any(rise > params.converged):
            break
        v[:-1] = np.maximum(v[:-1], best)
    q = np.stack(q_all)  # (kicks, dirs, cells)
    flat_best = np.argmax(q.reshape(-1, nx * ny), axis=0)  # ties: classic first, lower direction
    values = v[:-1].reshape(nx, ny).copy()
    bk = (flat_best // n_dir).reshape(nx, ny).astype(np.int64)
    bd = (flat_best % n_dir).reshape(nx, ny).astype(np.int64)
    for a in (values, bk, bd, orientations, *offsets):
        a.setflags(write=False)
    return KickTable(
        field, acc, nx, ny, values, tuple(offsets), tuple(probs), lengths, orientations, bk, bd, iterations
    )


@lru_cache(maxsize=8)
def kick_table(
    field: FieldSpec, kicks: tuple[float, ...], params: RhobanParams = DEFAULT_RHOBAN
) -> KickTable:
    """:func:`solve_table`, once per field and kick set (a pure function of its arguments)."""
    return solve_table(field, kicks, params)


# ----------------------------------------------------------------------------------------------
# the kicker's online choice (MCKickController)


def segment_hits_discs(
    a: FloatArray, b: FloatArray, centres: FloatArray, radius: float
) -> npt.NDArray[np.bool_]:
    """Whether each segment a[i] -> b[i] (n, 2) meets any disc (m, 2) of ``radius``."""
    if len(centres) == 0:
        return np.zeros(len(a), dtype=bool)
    d = b - a
    l2 = np.einsum("ij,ij->i", d, d)
    rel = centres[None, :, :] - a[:, None, :]
    t = np.einsum("imj,ij->im", rel, d) / np.where(l2 > 0.0, l2, 1.0)[:, None]
    t = np.clip(t, 0.0, 1.0)
    near = a[:, None, :] + t[:, :, None] * d[:, None, :]
    dist = np.hypot(near[..., 0] - centres[None, :, 0], near[..., 1] - centres[None, :, 1])
    hit: npt.NDArray[np.bool_] = np.any(dist <= radius, axis=1)
    return hit


def blocking_discs(ball: Point, opponents: FloatArray, radius: float) -> FloatArray:
    """The opponents' discs as MCKickController draws them: pushed to 2 radii from the ball."""
    if len(opponents) == 0:
        return opponents
    rel = opponents - np.array([ball.x, ball.y])
    n = np.hypot(rel[:, 0], rel[:, 1])
    scale = np.where(n < 2.0 * radius, 2.0 * radius / np.where(n > 0.0, n, 1.0), 1.0)
    rel = np.where((n > 0.0)[:, None], rel * scale[:, None], np.array([2.0 * radius, 0.0]))
    out: FloatArray = np.array([ball.x, ball.y]) + rel
    return out


def walk_from(from_pos: FloatArray, to_pos: FloatArray, mates: FloatArray, walk: float) -> FloatArray:
    """The rewardFunc's ``fromPos``: per target, the nearest of the kick spot and every team-mate
    after it walked ``walk`` m towards the target (earlier wins ties)."""
    best = np.broadcast_to(from_pos, to_pos.shape).copy()
    for m in mates:
        rel = to_pos - m
        d = np.hypot(rel[:, 0], rel[:, 1])
        moved = np.where((d < walk)[:, None], to_pos, m + rel * (walk / np.where(d > 0, d, 1.0))[:, None])
        closer = np.hypot(*(moved - to_pos).T) < np.hypot(*(best - to_pos).T)
        best = np.where(closer[:, None], moved, best)
    return best


def online_scores(
    table: KickTable,
    ball: Point,
    me: Point,
    mates: FloatArray,
    opponents: FloatArray,
    can_score: bool,
    allow_small: bool,
    params: RhobanParams = DEFAULT_RHOBAN,
) -> FloatArray:
    """``bestAction`` with MCKickController's reward at the ball's cell: (kicks, dirs) scores,
    -inf for kicks not allowed."""
    f, acc = table.field, table.accuracy
    ix, iy = table.cell_of(ball)
    start = table.cell_point(ix, iy)
    s = np.array([start.x, start.y])
    walk = me.distance_to(ball) + params.ally_extra_walk
    discs = blocking_discs(start, opponents, params.opponent_radius)
    out = np.full((len(table.lengths), len(table.orientations)), -np.inf)
    step = math.radians(params.angle_accuracy)
    for k, (uniq, pm) in enumerate(zip(table.offsets, table.probs, strict=True)):
        if k == 1 and not allow_small:
            continue
        flat, goal, fail = outcomes(
            f, acc, params.goal_fraction, table.nx, table.ny,
            np.array([ix]), np.array([iy]), uniq,
        )
        flat, goal, fail = flat[:, 0], goal[:, 0], fail[:, 0]
        inside = flat >= 0
        to = s + acc * uniq.astype(np.float64)
        # a goal's arrival: the kick's length along its 5-degree bin (floor) from the kick spot
        theta = np.mod(np.arctan2(uniq[:, 1], uniq[:, 0]), 2.0 * math.pi)
        theta = np.floor(theta / step + 1e-12) * step
        length = table.lengths[k]
        to = np.where(goal[:, None], s + length * np.stack([np.cos(theta), np.sin(theta)], axis=1), to)
        blocked = segment_hits_discs(np.broadcast_to(s, to.shape), to, discs, params.opponent_radius)
        # Rhoban: the blocked penalty replaces the "cannot score" one when both apply
        unscored = np.where(goal & (not can_score), params.no_score_penalty, 0.0)
        hit = np.where(goal, params.blocked_goal_penalty, params.blocked_penalty)
        penalty = np.where(blocked, hit, unscored)
        origin = walk_from(s, to, mates, walk)
        travel = -(params.kick_time + np.hypot(*(origin - to).T) / params.walk_speed)
        value = np.where(inside, table.values.ravel()[np.where(inside, flat, 0)], 0.0)
        r = np.where(fail, params.fail_reward, np.where(goal, penalty, travel + penalty) + value)
        out[k] = np.asarray(pm @ r)
    return out


def best_online(scores: FloatArray, params: RhobanParams = DEFAULT_RHOBAN) -> tuple[int, int, float]:
    """(kick, direction, score) of the best score (ties: classic first, then the lower
    direction index: std::map's order).  Rhoban's ``bestScore`` starts at -1000, which no
    action falls below (the worst is -200 for leaving the field, less a 60 penalty)."""
    flat = int(np.argmax(scores))
    k, a = divmod(flat, scores.shape[1])
    return k, a, float(scores[k, a])


# ----------------------------------------------------------------------------------------------
# the captain (CaptainService, PlacementOptimizer)


def handler_of(
    numbers: list[int], points: list[Point], ball: Point, current: int | None,
    params: RhobanParams = DEFAULT_RHOBAN,
) -> int:
    """``computePlayingPositions``: least distance / 0.2 m/s, +3 s for a change (ties: lower number)."""
    best, best_cost = numbers[0], math.inf
    for n, p in sorted(zip(numbers, points, strict=True), key=lambda t: t[0]):
        change = 0.0 if n == current else params.handler_change_cost
        cost = p.distance_to(ball) / params.robot_speed + change
        if cost < best_cost:
            best, best_cost = n, cost
    return best


@dataclass(frozen=True, slots=True)
class Target:
    """A placement target: where, facing where, attack (1) or defence (0)."""

    position: Point
    orientation: float
    attack: int


def bound_position(p: Point, field: FieldSpec, params: RhobanParams = DEFAULT_RHOBAN) -> Point:
    """``boundPosition``: out of the goal areas' depth (and 0.5 m more at ours)."""
    sx, sy = scales(field, params)
    hx = field.half_length
    x_min = -hx + (params.goal_area_length + 0.5) * sx
    x_max = hx - params.goal_area_length * sx
    y_max = 0.5 * params.goal_area_width * sy
    x, y = p.x, p.y
    if x > x_max or x < x_min:
        x = x_max if x > x_max else x_min
        y = min(max(y, -y_max), y_max)
    return Point(x, y)


def _angle_mean(a: float, b: float) -> float:
    """``Angle::weightedAverage`` with weights 0.5, 0.5 (the mean direction)."""
    return math.atan2(math.sin(a) + math.sin(b), math.cos(a) + math.cos(b))


def target_positions(
    field: FieldSpec, ball: Point, ball_target: Point, params: RhobanParams = DEFAULT_RHOBAN
) -> list[Target]:
    """``getTargetPositions``: two attack and two defence targets, those too near the ball dropped."""
    sx, sy = scales(field, params)
    s = 0.5 * (sx + sy)
    kx, ky = ball_target.x - ball.x, ball_target.y - ball.y
    ux, uy = unit(kx, ky)
    vx = kx * params.pass_placing_ratio - ux * params.pass_placing_offset * s
    vy = ky * params.pass_placing_ratio - uy * params.pass_placing_offset * s
    nx_, ny_ = unit(-vy, vx)
    pd = params.perpendicular_ball_distance * s
    backward = ball_target.x - params.backward_margin * sx <= ball.x
    a1 = (
        Point(ball.x + kx * params.backward_stretch, ball.y + ky * params.backward_stretch)
        if backward
        else Point(ball.x + vx + nx_ * pd, ball.y + vy + ny_ * pd)
    )
    # backward: Rhoban's tmp1 and tmp2 are the same point (ball + vect + nVect)
    a2 = (
        Point(ball.x + vx + nx_ * pd, ball.y + vy + ny_ * pd)
        if backward
        else Point(ball.x + vx - nx_ * pd, ball.y + vy - ny_ * pd)
    )
    gx, gy = unit(-field.half_length - ball.x, -ball.y)
    qx, qy = -gy, gx
    dist = params.placing_ball_distance * s
    d1 = Point(ball.x + gx * dist + qx * pd, ball.y + gy * dist + qy * pd)
    d2 = Point(ball.x + gx * dist - qx * pd, ball.y + gy * dist - qy * pd)
    out = []
    for pos, attack in ((a1, 1), (a2, 1), (d1, 0), (d2, 0)):
        # orientations from the raw position (Rhoban bounds afterwards)
        if attack:
            theta = math.atan2(ball_target.y - pos.y, ball_target.x - pos.x)
        else:  # halfway between the ball and "oppositeCorner", which is (0, 0) in the code
            theta = _angle_mean(math.atan2(ball.y - pos.y, ball.x - pos.x), math.atan2(-pos.y, -pos.x))
        b = bound_position(pos, field, params)
        if b.distance_to(ball) < params.avoid_radius * s:
            continue
        out.append(Target(b, theta, attack))
    return out


@lru_cache(maxsize=64)
def _assignments(n_robots: int, n_targets: int) -> IntArray:
    """Every injective assignment: rows of target index per robot (-1: none), as
    ``collectSolutions`` enumerates them (robots in order, targets in order)."""
    m = min(n_robots, n_targets)
    rows = []
    for robots in itertools.combinations(range(n_robots), m):
        for targets in itertools.permutations(range(n_targets), m):
            row = [-1] * n_robots
            for r, t in zip(robots, targets, strict=True):
                row[r] = t
            rows.append(row)
    out = np.array(rows, dtype=np.int64).reshape(-1, n_robots)
    out.setflags(write=False)
    return out


def place(
    robots: list[Point], targets: list[Target], params: RhobanParams = DEFAULT_RHOBAN
) -> list[int]:
    """``PlacementOptimizer::optimize`` with the captain's score: per robot, its target index
    (-1: none).  Least walking + 1000 x |share of attack targets - 0.6|; the first best wins."""
    n, m = len(robots), len(targets)
    if n == 0 or m == 0:
        return [-1] * n
    sol = _assignments(n, m)
    walk = np.array([[r.distance_to(t.position) for t in targets] for r in robots])
    attack = np.array([t.attack for t in targets], dtype=np.float64)
    assigned = sol >= 0
    idx = np.where(assigned, sol, 0)
    w = np.where(assigned, walk[np.arange(n)[None, :], idx], 0.0).sum(axis=1)
    ratio = np.where(assigned, attack[idx], 0.0).sum(axis=1) / assigned.sum(axis=1)
    score = (w + np.abs(ratio - params.aggressivity) * params.aggressivity_weight).astype(np.float32)
    return [int(v) for v in sol[int(np.argmin(score))]]


# ----------------------------------------------------------------------------------------------
# the goalie (GoalKeeper)


def align_ball_pos(field: FieldSpec, ball: Point, params: RhobanParams = DEFAULT_RHOBAN) -> Point:
    """``alignBallPos``: on the line from behind our goal centre to the ball, at home x."""
    sx, _ = scales(field, params)
    goal_x = -field.half_length
    home_x = goal_x + (params.home_x + 0.5 * params.field_length) * sx
    x_goal = goal_x - params.goal_depth * sx
    sign = -1.0 if ball.y < 0.0 else 1.0
    if abs(x_goal - ball.x) < 1e-9:
        y = 0.5 * field.goal_width
    else:
        a = -abs(ball.y) / (x_goal - ball.x)
        y = min(home_x * a - a * x_goal, 0.5 * field.goal_width)
    if ball.x < goal_x:
        return Point(goal_x + 0.3 * sx, sign * y)  # Rhoban: goal_x - 0.3 (behind the line), ours in front
    return Point(ball.x if ball.x < home_x else home_x, sign * y)


# ----------------------------------------------------------------------------------------------
# the brain


def kick_target(ball: Point, direction: float, length: float) -> Point:
    """The kick's nominal arrival (``KickModel::applyKick`` without noise)."""
    return Point(ball.x + length * math.cos(direction), ball.y + length * math.sin(direction))


class RhobanBrain(TeamBrain):
    params: RhobanParams = DEFAULT_RHOBAN

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.table = kick_table(preset.field, preset.decision.kicks, self.params)
        self._handler: int | None = None
        self._approaching = False
        self._attacking = False
        self._seen_at = -math.inf

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        b = clamp_ball(self.field, ball)
        if perception.ball is not None:
            self._seen_at = perception.time
        if self.goalie or is_goalie(perception.me):
            return self._goalie(perception, b)
        players = sorted(
            (r.number, r.pose.point)
            for r in (perception.me, *perception.teammates)
            if not r.penalised and not is_goalie(r)
        )
        numbers = [n for n, _ in players]
        points = [p for _, p in players]
        handler = handler_of(numbers, points, b, self._handler, self.params)
        self._handler = handler
        if handler == perception.me.number:
            return self._kicker(perception, b)
        self._approaching = False
        return self._placed(perception, b, handler, numbers, points)

    # the ball handler --------------------------------------------------------------------
    def _kicker(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p, f = self.params, self.field
        sx, _ = scales(f, p)
        me = perception.me.pose
        dist = me.point.distance_to(ball)
        limit = p.walk_ball_distance * (p.approach_hysteresis if self._approaching else 1.0)
        self._approaching = dist < limit
        if not self._approaching:  # walkBall: the defend inflection
            c = min(max(0.0, -ball.x * 2.0 / f.length) * dist, p.walk_ball_distance * p.inflection_cap)
            ux, uy = unit(-f.half_length - ball.x, -ball.y)
            spot = on_field(Point(ball.x + ux * c, ball.y + uy * c), f.half_length, f.half_width, 0.05)
            heading = math.atan2(ball.y - me.y, ball.x - me.x)
            cmd = go_to(perception, self.body, Pose(spot.x, spot.y, heading))
            return cmd, Annotation("K", positioning_target=spot, mode="walk-ball")
        mates = np.array(
            [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised], dtype=np.float64
        ).reshape(-1, 2)
        opps = np.array(
            [(r.pose.x, r.pose.y) for r in perception.opponents if not r.penalised], dtype=np.float64
        ).reshape(-1, 2)
        can_score = not perception.our_kickoff
        allow_small = (not can_score) or ball.x > p.small_kick_x * sx
        scores = online_scores(self.table, ball, me.point, mates, opps, can_score, allow_small, p)
        k, a, score = best_online(scores, p)
        direction = float(self.table.orientations[a])
        length = self.table.lengths[k]
        cmd = approach_and_kick(perception, self.body, ball, direction, length)
        target = kick_target(ball, direction, length)
        chosen = KickCandidate(target, score)
        mode = "classic" if k == 0 else "small"
        return cmd, Annotation("K", chosen_kick=chosen, positioning_target=target, mode=mode)

    # the others, placed by the captain -----------------------------------------------------
    def _placed(
        self, perception: Perception, ball: Point, handler: int, numbers: list[int], points: list[Point]
    ) -> tuple[RobotCommand, Annotation]:
        p, f = self.params, self.field
        act = self.table.table_action(ball)
        ball_target = clamp_ball(f, kick_target(ball, act.orientation, act.length))
        targets = target_positions(f, ball, ball_target, p)
        others = [(n, pt) for n, pt in zip(numbers, points, strict=True) if n != handler]
        assignment = place([pt for _, pt in others], targets, p)
        mine = next(t for (n, _), t in zip(others, assignment, strict=True) if n == perception.me.number)
        hpos = points[numbers.index(handler)]
        s = 0.5 * sum(scales(f, p))
        obstacles = (
            Obstacle(ball, max(p.avoid_radius * s - self.body.radius, 0.0), influence=0.1),
            Obstacle(hpos, max(p.avoid_radius * s - self.body.radius, 0.0), influence=0.1),
        )
        if mine < 0:  # letPlay, case 1: between the ball and our goal, facing away from it
            gx, gy = unit(-f.half_length - ball.x, -ball.y)
            r = p.let_play_radius * s
            spot = on_field(Point(ball.x + gx * r, ball.y + gy * r), f.half_length, f.half_width, 0.05)
            heading = math.atan2(-gy, -gx)
            cmd = go_to(perception, self.body, Pose(spot.x, spot.y, heading), obstacles[:1])
            return cmd, Annotation("P", positioning_target=spot, mode="let-play")
        t = targets[mine]
        spot = on_field(t.position, f.half_length, f.half_width, 0.05)
        cmd = go_to(perception, self.body, Pose(spot.x, spot.y, t.orientation), obstacles)
        return cmd, Annotation("P", positioning_target=spot, mode="attack" if t.attack else "defend")

    # the goalie ------------------------------------------------------------------------------
    def _goalie(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p, f = self.params, self.field
        sx, sy = scales(f, p)
        me = perception.me.pose
        goal_x = -f.half_length
        seen = perception.time - self._seen_at <= p.ball_memory

        def zone(xd: float, yd: float) -> bool:
            return seen and ball.x < goal_x + xd * sx and abs(ball.y) < yd * sy

        near = me.point.distance_to(ball) < p.distance_attack
        if near and seen:
            self._attacking = True
        elif self._attacking and not zone(p.x_attack_hys, p.y_attack_hys):
            self._attacking = False
        elif not self._attacking and zone(p.x_attack, p.y_attack):
            self._attacking = True
        if self._attacking:
            bearing = math.atan2(ball.y - me.y, ball.x - me.x)
            tol = math.radians(p.clearing_tolerance)
            direction = min(max(bearing, -tol), tol)
            cmd = approach_and_kick(perception, self.body, ball, direction, self.max_kick)
            target = kick_target(ball, direction, self.max_kick)
            return cmd, Annotation("G", chosen_kick=KickCandidate(target, 0.0), mode="attack")
        danger = seen and ball.x < goal_x + p.x_ignore_ball * sx
        if danger:
            spot = align_ball_pos(f, ball, p)
            heading = math.atan2(ball.y - spot.y, ball.x - spot.x)
            mode = "align"
        else:
            spot = Point(goal_x + (p.home_x + 0.5 * p.field_length) * sx, 0.0)
            heading, mode = 0.0, "home"
        cmd = go_to(perception, self.body, Pose(spot.x, spot.y, heading), (), GOALIE_WALK)
        return cmd, Annotation("G", positioning_target=spot, mode=mode)


def make_rhoban(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> RhobanBrain:
    return RhobanBrain(number, preset, rng, body or BodySpec())
