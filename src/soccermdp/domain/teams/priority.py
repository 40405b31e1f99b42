"""Prioritised kick selection (after Dodds, Vallejos and Ruiz-del-Solar, LARS 2006).

For every kick of the preset's kick set (the same 24 angles x 4 distances
the mdp team weighs) the kicker estimates from geometry how likely each
objective is to succeed, then takes the feasible objective of highest
priority, shoot > pass > self-pass > clear, and the kick most likely to
achieve it (ties: the longer kick, then the smaller angle).  The estimates
(see :mod:`soccermdp.domain.teams.passing` for the path model):

* shoot: the roll crosses the goal mouth; P = P(on target) x P(path to the
  goal line free), P(on target) = sigmoid(1.7 m / (sigma d)) where m is the
  margin to the nearer post at the crossing, d the distance to it and sigma
  the kick's direction noise: the goal mouth as visible past the goalie;
* pass: the target lies within ``pass_radius`` of a teammate field player,
  in the field and not more than ``back_pass`` behind the ball;
  P = P(path free) x P(the teammate wins the race to the target);
* self-pass: a short kick (<= ``self_pass_max``) forward (gaining at least
  half its length in x) into space; P = P(path free) x P(the kicker, walking
  the kick distance, wins the race to the target);
* clear: never into the own goal; P = P(path free) x (1 in the field, 0.5
  out) x sigmoid((gain - clear_gain) / 0.2), gain = how much further from
  the own goal centre the ball ends.  Always feasible: the last resort.

Objectives are feasible above their thresholds (``PriorityParams``).  The
other field players keep a simple ball-following formation
(:func:`formation_target`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

import numpy as np

from soccermdp.domain.config import DecisionParams, FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball, kick_set
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import FloatArray, nearest_distance, path_free, race, sigmoid
from soccermdp.domain.teams.striker import guard, nearest_field_player


class Objective(Enum):
    """The objectives of a kick, in priority order."""

    SHOOT = "shoot"
    PASS = "pass"
    SELF_PASS = "self-pass"
    CLEAR = "clear"


@dataclass(frozen=True, slots=True)
class PriorityParams:
    """Feasibility thresholds and the geometry of the estimates."""

    shoot_min: float = 0.5
    pass_min: float = 0.5
    self_pass_min: float = 0.55
    #: Direction noise of a kick (rad, one sigma).
    aim_sigma: float = 0.1
    pass_radius: float = 0.5
    back_pass: float = 0.5
    self_pass_max: float = 1.5
    clear_gain: float = 0.5


DEFAULT_PRIORITY = PriorityParams()


@dataclass(frozen=True, eq=False)
class KickChoice:
    """The chosen kick, its objective, and every kick's estimate per objective."""

    objective: Objective
    index: int
    angle: float
    distance: float
    target: Point
    probability: float
    #: (4, kicks): P of success of each objective (rows in Objective order) per kick.
    probabilities: FloatArray
    targets: FloatArray


def _pick(p: FloatArray, dist_index: np.ndarray, angle_index: np.ndarray) -> int:
    """argmax of p; ties: the longer kick, then the smaller angle."""
    top = p.max()
    tied = np.flatnonzero(p >= top - 1e-12)
    order = np.lexsort((angle_index[tied], -dist_index[tied]))
    return int(tied[order[0]])


def estimate(
    field: FieldSpec,
    decision: DecisionParams,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    params: PriorityParams = DEFAULT_PRIORITY,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """(probabilities (4, K), targets (K, 2), distances (K,), angle index (K,)) of every kick."""
    angles, dists = kick_set(decision)
    na, nd = angles.shape[0], dists.shape[0]
    a = np.repeat(angles, nd)
    dist = np.tile(dists, na)
    b = clamp_ball(field, ball)
    ux, uy = np.cos(a), np.sin(a)
    targets = np.column_stack((b.x + dist * ux, b.y + dist * uy))
    hx, hy, hg = field.half_length, field.half_width, 0.5 * field.goal_width
    in_field = (np.abs(targets[:, 0]) <= hx) & (np.abs(targets[:, 1]) <= hy)
    free = path_free(b.x, b.y, targets, opponents)

    # shoot: crossing of x = +hx within the goal mouth
    with np.errstate(divide="ignore", invalid="ignore"):
        t_for = np.where(ux > 1e-12, (hx - b.x) / ux, np.inf)
        t_against = np.where(ux < -1e-12, (-hx - b.x) / ux, np.inf)
    y_for = b.y + np.where(np.isfinite(t_for), t_for, 0.0) * uy
    y_against = b.y + np.where(np.isfinite(t_against), t_against, 0.0) * uy
    goal = (t_for <= dist + 1e-9) & (np.abs(y_for) <= hg)
    own_goal = (t_against <= dist + 1e-9) & (np.abs(y_against) <= hg)
    t_safe = np.where(goal, np.maximum(t_for, 1e-6), 1.0)
    crossing = np.column_stack((np.full_like(y_for, hx), y_for))
    on_target = sigmoid(1.7 * (hg - np.abs(y_for)) / (params.aim_sigma * t_safe))
    p_shoot = np.where(goal, on_target * path_free(b.x, b.y, crossing, opponents), 0.0)

    d_opp = nearest_distance(targets, opponents)
    # pass: to a teammate field player near the target
    d_mate = nearest_distance(targets, mates)
    passable = in_field & (d_mate <= params.pass_radius) & (targets[:, 0] >= b.x - params.back_pass)
    p_pass = np.where(passable, free * race(d_mate, d_opp), 0.0)
    # self-pass: a short forward kick into space, the kicker walks after it
    forward = (targets[:, 0] - b.x) >= 0.5 * dist
    selfish = in_field & forward & (dist <= params.self_pass_max + 1e-9)
    p_self = np.where(selfish, free * race(dist, d_opp), 0.0)
    # clear: away from the own goal, never into it
    gx = -hx
    gain = np.hypot(targets[:, 0] - gx, targets[:, 1]) - math.hypot(b.x - gx, b.y)
    p_clear = np.where(
        own_goal, 0.0, free * np.where(in_field, 1.0, 0.5) * sigmoid((gain - params.clear_gain) / 0.2)
    )
    probs = np.vstack((p_shoot, p_pass, p_self, p_clear))
    return probs, targets, dist, np.repeat(np.arange(na), nd).astype(np.float64)


def choose_kick(
    field: FieldSpec,
    decision: DecisionParams,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    params: PriorityParams = DEFAULT_PRIORITY,
) -> KickChoice:
    """The feasible objective of highest priority and its most likely kick."""
    probs, targets, dist, angle_index = estimate(field, decision, ball, mates, opponents, params)
    thresholds = (params.shoot_min, params.pass_min, params.self_pass_min, 0.0)
    for row, (objective, floor) in enumerate(zip(Objective, thresholds, strict=True)):
        p = probs[row]
        if p.max() > floor or objective is Objective.CLEAR:
            k = _pick(p, dist, angle_index)
            na = decision.angles
            angle = 2.0 * math.pi * int(angle_index[k]) / na
            return KickChoice(
                objective, k, angle, float(dist[k]),
                Point(float(targets[k, 0]), float(targets[k, 1])), float(p[k]), probs, targets,
            )
    raise AssertionError("clear is always feasible")  # pragma: no cover


def formation_target(field: FieldSpec, ball: Point, slot: int) -> Point:
    """A simple ball-following formation for the non-kicking field players.

    Slot 0 supports (ahead of the ball, on the other flank) when the ball is
    in the opponents' half and defends (half way between ball and own goal
    centre) in the own half; slot 1 takes the other job; slots 2 and 3 take
    the same jobs mirrored across the field.  From slot 4 on (7 a side and
    more: five positioning robots and up) the further slots link the two jobs:
    half way between them, a quarter field width further out per pair of
    slots, alternating flanks: repeating the two jobs again would put two
    robots on one spot.
    """
    hx, hy = field.half_length, field.half_width
    side = -1.0 if ball.y >= 0.0 else 1.0
    support = Point(min(max(ball.x + 1.2, -hx + 0.5), hx - 0.5), side * 0.5 * hy)
    defend = Point(0.5 * (ball.x - hx), 0.5 * ball.y)
    jobs = (support, defend) if ball.x >= 0.0 else (defend, support)
    layer = slot // 2
    if layer >= 2:
        out = min(0.25 * (layer - 1), 0.9) * hy
        flank = side if slot % 2 == 0 else -side
        return Point(0.5 * (support.x + defend.x), flank * out)
    p = jobs[slot % 2]
    if layer == 1:
        p = Point(p.x, -p.y if abs(p.y) > 0.2 else p.y + 0.8 * side)
    return p


def _xy(robots: list[Pose]) -> FloatArray:
    return np.array([[r.x, r.y] for r in robots], dtype=np.float64).reshape(-1, 2)


class PriorityBrain(TeamBrain):
    params: PriorityParams = DEFAULT_PRIORITY

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        if self.goalie:
            return guard(perception, self.body, self.field, ball, self.max_kick)
        me = perception.me.number
        kicker = nearest_field_player(perception, ball)
        if kicker == me:
            mates = _xy([r.pose for r in perception.teammates if not r.penalised and not is_goalie(r)])
            opps = _xy([r.pose for r in perception.opponents if not r.penalised])
            c = choose_kick(self.field, self.preset.decision, ball, mates, opps, self.params)
            row = list(Objective).index(c.objective)
            ps = c.probabilities[row].tolist()
            xs, ys = c.targets[:, 0].tolist(), c.targets[:, 1].tolist()
            kicks = tuple(KickCandidate(Point(x, y), q) for x, y, q in zip(xs, ys, ps, strict=True))
            b = clamp_ball(self.field, ball)
            cmd = approach_and_kick(perception, self.body, b, c.angle, c.distance)
            chosen = KickCandidate(c.target, c.probability)
            return cmd, Annotation("K", kicks, chosen, mode=c.objective.value)
        others = sorted(
            r.number for r in (perception.me, *perception.teammates)
            if not r.penalised and not is_goalie(r) and r.number != kicker
        )
        slot = others.index(me) if me in others else 0
        t = formation_target(self.field, ball, slot)
        heading = math.atan2(ball.y - t.y, ball.x - t.x)
        cmd = go_to(perception, self.body, Pose(t.x, t.y, heading))
        return cmd, Annotation("P", positioning_target=t, mode="formation")


def make_priority(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> PriorityBrain:
    return PriorityBrain(number, preset, rng, body or preset.body)
