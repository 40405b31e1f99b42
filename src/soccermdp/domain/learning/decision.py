"""MODEL.md's decision with a learned model's probabilities (the MDP and eq. 19 stay the paper's).

Three places use probabilities, and only they change:

* the solve's control grid: ``p_own(b)`` is the learned possession with every robot where
  it is now and the ball at rest at the centre of cell ``b`` (``q = 1 - p``);
* each kick's Q, from our side, for our kicks::

      Q = P(GOAL) * 1 + P(OUT) * V_out + P(KEPT) * V(end, 0) + P(LOST) * V(end, 1)

  with ``end`` where the ideal path ends on the field (the target, the goal-line crossing,
  or the exit point), ``V_out = -1`` for a path into our own goal, else ``V(end, 1)`` (the
  other team throws in); the opponents' kicks likewise from their side (mirrored: their
  frame, their kicker) and turned into ours.  MODEL.md's Q is the case of indicator outcome
  probabilities (:meth:`LearnedModel.paper`);
* eq. 19: ``p_now`` is the learned possession at the ball (rolling, as perceived), and
  ``EVm(x)`` of a target in the field takes the learned possession with the positioning
  robot moved to ``m`` (facing the ball from there).

Roles, the kick set, the lining-up price (``align_time``) and the candidates of eq. 19 are
the paper path's own code.  Everything is vectorised numpy on top of the compiled solver.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from soccermdp.domain import kernels, kick_kernels, mdp, position_kernels
from soccermdp.domain.config import FieldSpec
from soccermdp.domain.decision import Decision
from soccermdp.domain.frame import Point
from soccermdp.domain.grid import Grid, grid_for
from soccermdp.domain.kicking import KickEvaluation, aligned, clamp_ball, kick_evaluation, kick_set
from soccermdp.domain.learning import features as ft
from soccermdp.domain.learning.model import LearnedModel, sigmoid
from soccermdp.domain.learning.samples import KickOutcome
from soccermdp.domain.mdp import BallControlValue
from soccermdp.domain.outcome import Outcome
from soccermdp.domain.positioning import _LATTICE, SEGMENT_SAMPLES, TIE, PositioningChoice, reach
from soccermdp.domain.roles import assign_roles
from soccermdp.domain.situation import RobotState, Situation

GOAL, KEPT, LOST, OUT = (int(KickOutcome[k]) for k in ("GOAL", "KEPT", "LOST", "OUT"))


@lru_cache(maxsize=16)
def _centres(grid: Grid) -> np.ndarray:
    """(nx * ny, 2) the cell centres, flat index ``i * ny + j``."""
    out = np.column_stack((np.repeat(grid.xs, grid.ny), np.tile(grid.ys, grid.nx)))
    out.setflags(write=False)
    return out


def team_arrays(robots: tuple[RobotState, ...]) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """(poses (R, 3), goalie mask (R,), ids) of the robots in play."""
    on = [r for r in robots if not r.penalised]
    poses = np.array([(r.pose.x, r.pose.y, r.pose.theta) for r in on], dtype=np.float64).reshape(-1, 3)
    return poses, np.array([r.goalie for r in on], dtype=bool), [r.id for r in on]


def mirror(poses: np.ndarray) -> np.ndarray:
    """Poses seen from the other team's frame (x, y -> -x, -y; theta + pi)."""
    out = np.empty_like(poses)
    out[:, 0] = -poses[:, 0]
    out[:, 1] = -poses[:, 1]
    out[:, 2] = poses[:, 2] + math.pi
    return out


def control(
    model: LearnedModel, points: np.ndarray, own: np.ndarray, opp: np.ndarray, own_g: np.ndarray,
    opp_g: np.ndarray, field: FieldSpec,
) -> np.ndarray:
    """(n,) learned P(own plays next) with the ball at rest at each of ``points`` (n, 2)."""
    return sigmoid(_logit(model, points, own, opp, own_g, opp_g, field))


def _logit(
    model: LearnedModel, points: np.ndarray, own: np.ndarray, opp: np.ndarray, own_g: np.ndarray,
    opp_g: np.ndarray, field: FieldSpec,
) -> np.ndarray:
    """The possession logit at ``points`` with one set of robots (R, 3) for all of them."""
    zeros = np.zeros(points.shape[0], dtype=np.int64)
    return model.possession_logit(points, own[None], opp[None], own_g[None], opp_g[None], field, zeros)


def control_grid(
    model: LearnedModel, grid: Grid, own: np.ndarray, opp: np.ndarray, own_g: np.ndarray, opp_g: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(p, q) on the grid's cell centres (nx, ny): the solve's control probabilities."""
    p = control(model, _centres(grid), own, opp, own_g, opp_g, grid.field).reshape(grid.shape)
    return p, 1.0 - p


#: A shot in the MDP aims this far (m) inside the near post when the goal centre is off its line.
POST_MARGIN = 0.1


def shot_values(
    model: LearnedModel,
    field: FieldSpec,
    kicks: tuple[float, ...],
    cells: np.ndarray,
    reach: np.ndarray,
    own: np.ndarray,
    own_g: np.ndarray,
    opp: np.ndarray,
    opp_g: np.ndarray,
) -> np.ndarray:
    """(n,) the learned P(GOAL) of a shot from each of ``cells`` (n, 2) for the team ``own``
    (its frame), -inf where ``reach`` (n,) says its goal is out of a kick's reach.

    The shot aims at the cell's height clamped into the mouth (``POST_MARGIN`` inside the
    posts; at the post itself when that is out of reach), with the shortest kick of the set
    that gets there (just long enough when, by rounding, none quite does); its
    kicker is the team's nearest field player to the cell, as the roles pick it.
    """
    n = cells.shape[0]
    hl, hg = field.half_length, 0.5 * field.goal_width
    ks = np.asarray(kicks)
    inner = max(hg - POST_MARGIN, 0.0)
    aim_y = np.clip(cells[:, 1], -inner, inner)
    far = np.hypot(hl - cells[:, 0], aim_y - cells[:, 1]) + 1e-6 > ks.max()
    post = hg * (1.0 - 1e-9)  # (at the post itself, rounding could put the crossing outside)
    aim_y = np.where(far, np.clip(cells[:, 1], -post, post), aim_y)  # out of reach inside: the post
    dx, dy = hl - cells[:, 0], aim_y - cells[:, 1]
    need = np.hypot(dx, dy) + 1e-6
    longer = ks[None, :] >= need[:, None]
    # none long enough: the goal is in reach only within the grid's rounding tolerance: just enough
    dist = np.where(longer.any(axis=1), np.where(longer, ks[None, :], np.inf).min(axis=1), need)
    angle = np.arctan2(dy, dx)
    geo = ft.kick_geometry(cells, angle, dist, field)
    zeros = np.zeros(n, dtype=np.int64)
    lp = model.possession_logit(geo.end, own[None], opp[None], own_g[None], opp_g[None], field, zeros)
    if own.shape[0]:
        d = np.hypot(cells[:, None, 0] - own[None, :, 0], cells[:, None, 1] - own[None, :, 1])
        d = np.where(own_g[None, :] & (~own_g).any(), np.inf, d)
        kicker = np.argmin(d, axis=1).astype(np.int64)
    else:
        kicker = np.full(n, -1, dtype=np.int64)
    x = ft.kick_features(
        cells, angle, dist, kicker, own[None], opp[None], own_g[None], opp_g[None], lp, geo, field,
        model.body, zeros,
    )
    p_goal = model.kick_probabilities(x)[:, GOAL]
    return np.where(reach, p_goal, -np.inf)


def shot_grids(
    model: LearnedModel, grid: Grid, kicks: tuple[float, ...], own: np.ndarray, own_g: np.ndarray,
    opp: np.ndarray, opp_g: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """(shot0, shot1) for :func:`soccermdp.domain.mdp.solve_shots`: our P(GOAL) from every cell
    where our shot is in reach (-inf elsewhere), and minus theirs (their frame, +inf elsewhere)."""
    cells = _centres(grid)
    f = grid.field
    ours = shot_values(model, f, kicks, cells, grid.goal_for.reshape(-1), own, own_g, opp, opp_g)
    theirs = shot_values(
        model, f, kicks, -cells, grid.goal_against.reshape(-1), mirror(opp), opp_g, mirror(own), own_g
    )
    return ours.reshape(grid.shape), (-theirs).reshape(grid.shape)


def kicker_row(poses: np.ndarray, goalie: np.ndarray, ids: list[int], z: Point) -> int:
    """The row of the team's kicker as MODEL.md's roles pick it (nearest field player, ties
    the lowest id; the goalie when it is alone); -1 for an empty team."""
    if poses.shape[0] == 0:
        return -1
    d = np.hypot(poses[:, 0] - z.x, poses[:, 1] - z.y)
    field_rows = [k for k in range(len(ids)) if not goalie[k]] or list(range(len(ids)))
    return min(field_rows, key=lambda k: (d[k], ids[k]))


def kick_table(
    model: LearnedModel,
    field: FieldSpec,
    z: Point,
    angles: np.ndarray,
    dists: np.ndarray,
    own: np.ndarray,
    own_g: np.ndarray,
    opp: np.ndarray,
    opp_g: np.ndarray,
    kicker: int,
    value: BallControlValue,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(targets, outcome probabilities (n, 4), Q of each kick for the kicking team's side,
    the ideal outcome codes as ``kick_kernels.kick_values`` gives them) of the kick set from ``z``,
    for the team whose robots are ``own`` (its frame) with kicker row ``kicker``; ``value`` in
    that team's frame (layer 0 = this team plays next).  One compiled pass
    (:func:`~soccermdp.domain.learning.features.kick_table_kernel`)."""
    g = value.grid
    b = model.body
    body = np.array([b.speed, b.turn_rate, b.lineup, b.reach, b.t_floor, b.block, b.deceleration])
    targets, probs, q, kind = ft.kick_table_kernel(
        z.x, z.y, angles, dists, own, own_g, opp, opp_g, kicker, model.possession, model.kick_coef,
        model.kick_intercept, value.own, value.opp, g.x0, g.y0, g.dx, g.dy, field.half_length,
        field.half_width, 0.5 * field.goal_width, body,
    )
    return targets, probs, q, kind


def evaluate_kicks(
    model: LearnedModel,
    situation: Situation,
    value: BallControlValue,
    z: Point,
    own: tuple[np.ndarray, np.ndarray, list[int]],
    opp: tuple[np.ndarray, np.ndarray, list[int]],
) -> KickEvaluation:
    """Every kick's Q for us (``q_us``) and, from our side, for the opponents (``q_them``)."""
    f = situation.field
    angles, dists = kick_set(situation.params)
    (op, og, oid), (pp, pg, pid) = own, opp
    targets, _, q_us, kind = kick_table(
        model, f, z, angles, dists, op, og, pp, pg, kicker_row(op, og, oid, z), value
    )
    theirs = mirrored_value(value)
    mz = Point(-z.x, -z.y)
    _, _, q_t, _ = kick_table(
        model, f, mz, angles + math.pi, dists, mirror(pp), pg, mirror(op), og,
        kicker_row(pp, pg, pid, z), theirs,
    )
    q_them = -q_t
    best, worst = kick_kernels.extreme_kicks(q_us, q_them, dists)
    return kick_evaluation(z, angles, dists, targets, q_us, q_them, kind, int(best), int(worst))


def mirrored_value(value: BallControlValue) -> BallControlValue:
    """The value seen from the opponents: their frame (cells reversed on both axes), layers
    swapped (their layer 0 is our layer 1) and negated (zero-sum)."""
    own = np.ascontiguousarray(-value.opp[::-1, ::-1])
    opp = np.ascontiguousarray(-value.own[::-1, ::-1])
    return BallControlValue(value.grid, own, opp, value.iterations, value.residual)


def position(
    model: LearnedModel,
    field: FieldSpec,
    value: BallControlValue,
    kicks: KickEvaluation,
    own: np.ndarray,
    own_g: np.ndarray,
    opp: np.ndarray,
    opp_g: np.ndarray,
    me: int,
    rho: float,
    weight: float,
    ball: Point,
) -> PositioningChoice:
    """Eq. 19 for own row ``me`` with the learned possession at the two targets."""
    cx, cy = float(own[me, 0]), float(own[me, 1])
    t = kicks.targets
    xmax, xmin = t[kicks.best], t[kicks.worst]
    cand = position_kernels.position_candidates(
        cx, cy, rho, field.half_length, field.half_width, _LATTICE, SEGMENT_SAMPLES,
        float(xmax[0]), float(xmax[1]), float(xmin[0]), float(xmin[1]),
    )
    m = cand.shape[0]
    g = value.grid
    total = np.zeros(m)
    for k, (target, fixed_q, w) in enumerate(
        ((xmax, kicks.q_us[kicks.best], weight), (xmin, kicks.q_them[kicks.worst], 1.0 - weight))
    ):
        code = kicks.outcomes[kicks.best if k == 0 else kicks.worst]
        if code != Outcome.FIELD:
            total += w * float(fixed_q)
            continue
        lg = ft.moved_logits(
            (float(target[0]), float(target[1])), cand, me, (ball.x, ball.y), own, opp, own_g, opp_g,
            model.possession, field, model.body,
        )
        p = sigmoid(lg)
        va = kernels.interp(value.own, g.x0, g.y0, g.dx, g.dy, float(target[0]), float(target[1]))
        vb = kernels.interp(value.opp, g.x0, g.y0, g.dx, g.dy, float(target[0]), float(target[1]))
        total += w * (p * va + (1.0 - p) * vb)
    top = float(total.max())
    tied = np.flatnonzero(total >= top - TIE)
    moves = (cand[tied, 0] - cx) ** 2 + (cand[tied, 1] - cy) ** 2
    pick = int(tied[int(np.argmin(moves))])
    x, y = float(cand[pick, 0]), float(cand[pick, 1])
    d_max = math.hypot(x - xmax[0], y - xmax[1])
    d_min = math.hypot(x - xmin[0], y - xmin[1])
    return PositioningChoice(Point(x, y), float(total[pick]), "attack" if d_max < d_min else "defend", rho, m)


def decide_learned(
    situation: Situation,
    model: LearnedModel,
    start: BallControlValue | None = None,
    positioning_for: int | None = None,
    ball_velocity: Point | None = None,
    shots: bool = False,
) -> Decision:
    """:func:`soccermdp.domain.decision.decide` with ``model``'s probabilities (module docstring).

    ``ball_velocity`` (own frame, m/s): the ball's, for ``p_now``; None: at rest.  ``shots``:
    the MDP's goal transition too takes the learned P(GOAL) of a shot from each cell
    (:func:`shot_grids`, :func:`soccermdp.domain.mdp.solve_shots`) instead of MODEL.md's
    certain goal (docs/learning.md).
    """
    f, params = situation.field, situation.params
    grid = grid_for(f, params)
    z = clamp_ball(f, situation.ball)
    own = team_arrays(situation.own)
    opp = team_arrays(situation.opp)
    op, og, oid = own
    pp, pg, _ = opp
    p, q = control_grid(model, grid, op, pp, og, pg)
    if shots:
        shot0, shot1 = shot_grids(model, grid, params.kicks, op, og, pp, pg)
        value = mdp.solve_shots(grid, p, q, shot0, shot1, params.gamma, start)
    else:
        value = mdp.solve_control(grid, p, q, params.gamma, start)
    kicks = evaluate_kicks(model, situation, value, z, own, opp)
    roles = assign_roles(situation.own, z)
    vel = ball_velocity or Point(0.0, 0.0)
    rest = ft.rest_point(np.array([[z.x, z.y]]), np.array([[vel.x, vel.y]]), f, model.body)
    p_now = float(control(model, rest, op, pp, og, pg, f)[0])
    d_opp = kernels.nearest(situation.opp_xy, z.x, z.y)
    if params.align_time > 0.0 and roles.kicker is not None:
        t_opp = d_opp / situation.robot_speed
        kicks = aligned(kicks, value, roles.kicker.pose.point, t_opp, params.align_time)
    positioning: dict[int, PositioningChoice] = {}
    if roles.kicker is not None and roles.positioning:
        kicker = roles.kicker
        d_kick = kicker.pose.point.distance_to(z)
        kicker_speed = situation.speed_of(kicker)
        weight = p_now if params.opponent_term else 1.0
        for r in roles.positioning:
            if positioning_for is not None and r.id != positioning_for:
                continue
            rho = reach(d_kick, d_opp, situation.speed_of(r), kicker_speed, params.min_reach)
            positioning[r.id] = position(
                model, f, value, kicks, op, og, pp, pg, oid.index(r.id), rho, weight, z
            )
    return Decision(situation, roles, value, kicks, positioning, p_now)
