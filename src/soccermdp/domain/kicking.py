"""The kicking decision: every kick of the kick set, its Q, the best ones.

Q is always from the own team's side (+1 good for us).  A kick that scores
is worth +1, an own goal -1; one that leaves the field is worth the value of
the exit point for the team that did not kick; otherwise the expected value
of the ideal target (MODEL.md, "The kicking decision").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from soccermdp.domain import kick_kernels
from soccermdp.domain.config import DecisionParams, FieldSpec
from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.mdp import BallControlValue
from soccermdp.domain.outcome import Outcome as Outcome  # re-exported: positioning reads it here
from soccermdp.domain.skills.areas import own_penalty_area

_OUTCOMES = {o.value: o for o in Outcome}  # a dict lookup: Outcome(v) is ten times slower


@dataclass(frozen=True, slots=True)
class Kick:
    """One kick action: direction and ideal distance, its target and value."""

    angle: float
    distance: float
    target: Point
    q: float
    outcome: Outcome


@dataclass(frozen=True, eq=False)
class KickEvaluation:
    """All kicks from one ball position, in the order angle-major, distance-minor.

    ``q_us[k]`` is Q when we kick, ``q_them[k]`` when the opponents do (they
    differ only for kicks that go out).
    """

    ball: Point
    angles: np.ndarray
    distances: np.ndarray
    targets: np.ndarray
    q_us: np.ndarray
    q_them: np.ndarray
    outcomes: np.ndarray
    best: int
    worst: int

    def kick(self, k: int, ours: bool = True) -> Kick:
        """Kick ``k`` (angle-major order), with our Q or, ``ours=False``, theirs."""
        na = self.angles.shape[0]
        ns = self.distances.shape[0]
        assert 0 <= k < na * ns
        a, si = divmod(k, ns)  # kernels.kick_index's order
        return Kick(
            angle=float(self.angles[a]),
            distance=float(self.distances[si]),
            target=Point(float(self.targets[k, 0]), float(self.targets[k, 1])),
            q=float(self.q_us[k] if ours else self.q_them[k]),
            outcome=_OUTCOMES[int(self.outcomes[k])],
        )

    @property
    def table(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(targets, q_us, q_them, outcomes): a packed :class:`~soccermdp.domain.kernels.KickTable`."""
        return (self.targets, self.q_us, self.q_them, self.outcomes)

    @property
    def best_kick(self) -> Kick:
        """Our best kick: largest Q (ties: the longer kick, then the smaller angle)."""
        return self.kick(self.best, ours=True)

    @property
    def opponent_kick(self) -> Kick:
        """The opponents' best kick: smallest Q (ties as for ours)."""
        return self.kick(self.worst, ours=False)


_new_evaluation = maker(KickEvaluation)  # KickEvaluation(...), all fields positional, built faster


def kick_evaluation(
    z: Point, angles: np.ndarray, dists: np.ndarray, targets: np.ndarray, q_us: np.ndarray,
    q_them: np.ndarray, outcomes: np.ndarray, best: int, worst: int,
) -> KickEvaluation:
    """A KickEvaluation of fresh arrays, made read-only (shared, never copied, by its readers)."""
    for a in (targets, q_us, q_them, outcomes):
        a.setflags(write=False)
    return _new_evaluation(z, angles, dists, targets, q_us, q_them, outcomes, best, worst)


@lru_cache(maxsize=64)
def kick_set(params: DecisionParams) -> tuple[np.ndarray, np.ndarray]:
    """(angles, distances) of the kick set: ``angles`` directions from 0, the given distances
    (a packed :class:`~soccermdp.domain.kernels.KickSet`, as the kernels take it)."""
    angles = np.arange(params.angles, dtype=np.float64) * (2.0 * math.pi / params.angles)
    dists = np.asarray(params.kicks, dtype=np.float64)
    angles.setflags(write=False)
    dists.setflags(write=False)
    return angles, dists


def aligned(
    ev: KickEvaluation, value: BallControlValue, kicker: Point, t_opp: float, align_time: float
) -> KickEvaluation:
    """``ev`` with our kicks priced for the time the kicker needs to line them up.

    The kicker at ``kicker`` faces the ball along phi; a kick at angle theta needs it to walk
    round the ball by |theta - phi| (wrapped), which takes tau = ``align_time`` * |theta - phi|
    seconds, while the nearest opponent reaches the ball in ``t_opp`` s. As in MODEL.md's
    control probability, the race is shared in proportion to time: we still kick with
    p = t_opp / (t_opp + tau), else they play the ball where it lies. So
    Q'(theta, k) = p Q(theta, k) + (1 - p) V(ball, 1); a kick straight on (tau = 0) keeps its Q.
    The opponents' kicks (q_them) are unchanged.
    """
    z = ev.ball
    if align_time <= 0.0 or not math.isfinite(t_opp):  # no cost, or nobody to race
        return ev
    return aligned_at(ev, value.at(z.x, z.y, 1), kicker, t_opp, align_time)


def aligned_at(
    ev: KickEvaluation, theirs: float, kicker: Point | Pose, t_opp: float, align_time: float
) -> KickEvaluation:
    """:func:`aligned` with the opponents' value at the ball, ``theirs`` = V(ball, 1), given
    (the decision's compiled solve returns it), for ``align_time > 0`` and a finite ``t_opp``."""
    z = ev.ball
    phi = math.atan2(z.y - kicker.y, z.x - kicker.x)
    q_us, best = kick_kernels.aligned_q(
        ev.q_us, ev.q_them, (ev.angles, ev.distances), phi, t_opp, align_time, theirs
    )
    q_us.setflags(write=False)
    return _new_evaluation(
        z, ev.angles, ev.distances, ev.targets, q_us, ev.q_them, ev.outcomes, best, ev.worst
    )


def realigned(
    ev: KickEvaluation, value: BallControlValue, own_xy: np.ndarray, opp_xy: np.ndarray,
    receivers: np.ndarray, align_time: float, robot_speed: float,
) -> KickEvaluation:
    """``ev`` with our field kicks priced for lining up at their target (docs/model.md, "Lining
    up at the target"; :func:`~soccermdp.domain.kick_kernels.realigned_q`).

    MODEL.md values a kick to t as ours next with p_own(t), and then as V(t, 0): our next kick
    from t, free.  But the robot that takes it there (the nearest of ``receivers``: our field players, as the
    roles give the ball to them, with the kicker at the ball it follows) arrives facing along its path;
    to kick on towards the opponents' goal it walks round the ball, ``align_time`` s a radian,
    while the nearest opponent walks up.  A weak kick back towards our own goal leaves the
    kicker facing the wrong way with an opponent behind it: MODEL.md prices it as a free
    possession.  The opponents' kicks (q_them) are unchanged.
    """
    if align_time <= 0.0:
        return ev
    z = ev.ball
    q_us = kick_kernels.realigned_q(
        ev.q_us, ev.targets, ev.outcomes, value.grid.arrays, value.layers, own_xy, opp_xy,
        receivers, align_time, robot_speed,
    )
    best = kick_kernels.extreme_kicks(q_us, ev.q_them, ev.distances)[0]
    q_us.setflags(write=False)
    return _new_evaluation(
        z, ev.angles, ev.distances, ev.targets, q_us, ev.q_them, ev.outcomes, best, ev.worst
    )


def own_box_theirs(ev: KickEvaluation, value: BallControlValue, field: FieldSpec) -> KickEvaluation:
    """``ev`` with our kicks into our own penalty area worth V(target, 1): they play it next.

    The penalty area is the one the goalie skill clears from (0.1 L deep, goal width + 1.6 m
    wide, :func:`~soccermdp.domain.skills.areas.own_penalty_area`).  MODEL.md gives a kick
    there to whoever is nearest, usually our goalie; but the goalie only guards, and comes out
    to clear a ball within 1.2 m after lining it up, so a pass to it is a ball the nearest
    opponent can reach first (docs/model.md, "Passes into our own penalty area").  Only kicks
    that stay in the field change; the opponents' kicks (q_them) are unchanged.
    """
    box = own_penalty_area(field)
    t = ev.targets
    in_box = (t[:, 0] <= box.front) & (np.abs(t[:, 1]) <= box.half_width)
    inside = (ev.outcomes == int(Outcome.FIELD)) & in_box
    if not inside.any():
        return ev
    q_us = ev.q_us.copy()
    for k in np.flatnonzero(inside).tolist():  # a few kicks of the 96, not cells
        q_us[k] = value.at(t.item(k, 0), t.item(k, 1), 1)
    best = kick_kernels.extreme_kicks(q_us, ev.q_them, ev.distances)[0]
    q_us.setflags(write=False)
    return _new_evaluation(
        ev.ball, ev.angles, ev.distances, ev.targets, q_us, ev.q_them, ev.outcomes, best, ev.worst
    )


def clamp_ball(field: FieldSpec, ball: Point) -> Point:
    """A ball seen off the field is decided for at the nearest point on the field."""
    hx, hy = 0.5 * field.length, 0.5 * field.width
    if -hx <= ball.x <= hx and -hy <= ball.y <= hy:
        return ball
    return Point(
        min(max(ball.x, -field.half_length), field.half_length),
        min(max(ball.y, -field.half_width), field.half_width),
    )


#: Gauss-Hermite rule for a standard normal: nodes and weights, exact for polynomials of degree <= 5.
_GH_NODES = np.array([-math.sqrt(3.0), 0.0, math.sqrt(3.0)])
_GH_WEIGHTS = np.array([1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0])


@lru_cache(maxsize=64)
def scatter_set(params: DecisionParams) -> tuple[np.ndarray, np.ndarray]:
    """(angles, distances) of the perturbed kicks: every kick's 3 directions and 3 distances
    (a packed :class:`~soccermdp.domain.kernels.KickSet`).

    Angle ``a * 3 + i`` is ``angles[a] + kick_angle_sd * node[i]``; distance ``s * 3 + j``
    is ``dists[s] * (1 + kick_distance_sd * node[j])``, at least 0 (as the engine clips).
    """
    angles, dists = kick_set(params)
    a = (angles[:, None] + params.kick_angle_sd * _GH_NODES[None, :]).reshape(-1)
    d = np.maximum(0.0, dists[:, None] * (1.0 + params.kick_distance_sd * _GH_NODES[None, :])).reshape(-1)
    a.setflags(write=False)
    d.setflags(write=False)
    return a, d


def _expected(q: np.ndarray, na: int, ns: int) -> np.ndarray:
    """Weighted mean over each kick's 3 x 3 perturbations (kick order: angle-major)."""
    w = _GH_WEIGHTS
    out: np.ndarray = np.einsum("aisj,i,j->as", q.reshape(na, 3, ns, 3), w, w).reshape(-1)
    return out


def evaluate_kicks(
    field: FieldSpec,
    params: DecisionParams,
    value: BallControlValue,
    ball: Point,
    own_xy: np.ndarray,
    opp_xy: np.ndarray,
    own_blockers: np.ndarray | None = None,
    opp_blockers: np.ndarray | None = None,
) -> KickEvaluation:
    """Q of every kick from ``ball`` with every robot where it is now.

    With a kick scatter in ``params``, ``q_us``/``q_them`` are each kick's expected Q
    over the scatter (3 x 3 Gauss-Hermite points); with a block radius, a kick whose path
    passes a robot of the other team is worth the value where it stops (docs/model.md).
    Targets and outcomes stay the ideal, unblocked ones.  ``own_blockers``/``opp_blockers``:
    the robots that can block (default: every robot on the field of that team).
    """
    z = clamp_ball(field, ball)
    angles, dists = kick_set(params)
    grid, layers = value.grid.arrays, value.layers
    block, reach = params.block_radius, params.block_reach
    speed, decel = params.intercept_speed, params.ball_deceleration
    ob = own_xy if own_blockers is None else own_blockers
    tb = opp_xy if opp_blockers is None else opp_blockers

    def values(kicks: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        t, qu, qt, o = kick_kernels.kick_values(z.x, z.y, kicks, grid, layers, own_xy, opp_xy)
        if params.blocking:  # our kick stopped by an opponent: they play it (layer 1)
            kick_kernels.block_kicks(z.x, z.y, t, qu, tb, block, grid, value.opp, reach, speed, decel)
            if not params.block_ours_only:  # their kick stopped by one of ours: we play it
                kick_kernels.block_kicks(z.x, z.y, t, qt, ob, block, grid, value.own, reach, speed, decel)
        return t, qu, qt, o

    targets, q_us, q_them, outcomes = values((angles, dists))
    if params.scatter:
        _, pu, pt, _ = values(scatter_set(params))
        q_us = _expected(pu, angles.shape[0], dists.shape[0])
        q_them = _expected(pt, angles.shape[0], dists.shape[0])
    best, worst = kick_kernels.extreme_kicks(q_us, q_them, dists)
    return kick_evaluation(z, angles, dists, targets, q_us, q_them, outcomes, best, worst)
