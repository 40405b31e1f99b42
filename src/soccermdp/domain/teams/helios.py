"""A HELIOS-like team: formation positions from a Delaunay table, safe passes, open shots.

After helios-base (github.com/helios-base/helios-base, release of 2025-10;
Akiyama and Noda, RoboCup 2007, LNAI 5001, 2008, for the formation):

* **Positioning** (``src/formations-dt/normal-formation.conf``, ``Strategy``):
  every player without the ball goes to its role's position in a formation
  table interpolated on the ball (:mod:`soccermdp.domain.teams.formation_table`).
  Our table is our own (six field roles on 15 ball samples, normalised to the
  field; helios-base's has eleven players on a 105 x 68 m field); the roles
  of the formation for the players without the ball (:data:`ROLE_SETS`) go
  to their robot numbers in order (helios: by uniform number; its ball
  holder's slot simply stays empty, which with two or three field players
  would leave the goal open).
* **Shooting** (``src/player/planner/shoot_generator.cpp``): targets spread
  across the goal mouth shrunk at each post by a margin growing with the
  distance; a course is kept only if no opponent (``opponentCanReach``) and
  no goalie (``maybeGoalieCatch``) reaches some point of the ball's path
  before the ball does; shoot if any course is kept, at the one with the
  largest time margin.
* **Passing** (``strict_check_pass_generator.cpp``): to each team-mate, at its
  position and at leading points round it, kept if no opponent reaches the
  ball's path first and the receiver reaches the end point first; scored by
  ``sample_field_evaluator.cpp``: x + max(0, 40 m - distance to their goal)
  (40 m of 52.5 scaled to our field); the holder passes if the best kept pass
  scores better than the ball where it is, else dribbles a short kick to the
  best kept point ahead, else clears.

Simplified: helios simulates the ball and every player cycle by cycle with
their dash and turn models; we race straight-line walks (the body's top
speed, a control radius) against the ideal roll with the simulator's
constant deceleration.  No action chain search: one action ahead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.spec import BallSpec
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.aim import Commitment, forward_directions, long_ball
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.formation_table import FloatArray, FormationTable
from soccermdp.domain.teams.passing import BLOCK_BASE
from soccermdp.domain.teams.squad import by_distance, face_ball_at, field_players, on_field
from soccermdp.domain.teams.striker import guard, ideal_target

#: Role names of the table's columns.
ROLES = ("DF-L", "DF-R", "DM", "OM-L", "OM-R", "FW")
#: Role columns taken by n field players without the ball (more than six: the DM repeats).
ROLE_SETS: dict[int, tuple[int, ...]] = {
    1: (2,),
    2: (2, 5),
    3: (0, 1, 5),
    4: (0, 1, 2, 5),
    5: (0, 1, 3, 4, 5),
    6: (0, 1, 2, 3, 4, 5),
}

# Positions (x / hx, y / hy) for the ball on the centre line (v = 0) and on the left touch line
# (v = 1), at u = -1, -0.5, 0, 0.5, 1; the right side (v = -1) is the mirror, L and R swapped.
_CENTRE = (
    ((-0.80, 0.25), (-0.80, -0.25), (-0.60, 0.00), (-0.35, 0.45), (-0.35, -0.45), (-0.05, 0.00)),
    ((-0.70, 0.25), (-0.70, -0.25), (-0.45, 0.00), (-0.15, 0.50), (-0.15, -0.50), (0.10, 0.00)),
    ((-0.55, 0.30), (-0.55, -0.30), (-0.25, 0.00), (0.15, 0.50), (0.15, -0.50), (0.40, 0.00)),
    ((-0.35, 0.30), (-0.35, -0.30), (0.05, 0.00), (0.45, 0.50), (0.45, -0.50), (0.75, 0.00)),
    ((-0.15, 0.30), (-0.15, -0.30), (0.30, 0.00), (0.70, 0.45), (0.70, -0.45), (0.80, 0.00)),
)
_LEFT = (
    ((-0.80, 0.45), (-0.82, 0.00), (-0.60, 0.35), (-0.40, 0.75), (-0.35, -0.20), (-0.05, 0.30)),
    ((-0.70, 0.50), (-0.72, 0.05), (-0.45, 0.35), (-0.20, 0.75), (-0.15, -0.25), (0.10, 0.25)),
    ((-0.55, 0.50), (-0.58, 0.00), (-0.25, 0.35), (0.10, 0.75), (0.15, -0.20), (0.40, 0.25)),
    ((-0.35, 0.50), (-0.38, 0.00), (0.05, 0.40), (0.40, 0.75), (0.45, -0.15), (0.75, 0.20)),
    ((-0.15, 0.50), (-0.18, 0.00), (0.30, 0.40), (0.65, 0.70), (0.70, -0.10), (0.80, 0.15)),
)
_MIRROR = (1, 0, 2, 4, 3, 5)  # role swapped with its pair when the ball is mirrored across y = 0


def default_table() -> FormationTable:
    """Our formation: 15 ball samples (u in -1..1 by 0.5, v in -1, 0, 1) x six roles."""
    balls: list[tuple[float, float]] = []
    rows: list[list[tuple[float, float]]] = []
    us = (-1.0, -0.5, 0.0, 0.5, 1.0)
    for i, u in enumerate(us):
        balls.append((u, 0.0))
        rows.append(list(_CENTRE[i]))
        balls.append((u, 1.0))
        rows.append(list(_LEFT[i]))
        balls.append((u, -1.0))
        rows.append([(_LEFT[i][_MIRROR[r]][0], -_LEFT[i][_MIRROR[r]][1]) for r in range(len(ROLES))])
    return FormationTable(np.array(balls), np.array(rows))


TABLE = default_table()


def formation_positions(field: FieldSpec, ball: Point, n: int, table: FormationTable = TABLE) -> list[Point]:
    """The positions (field coordinates) of the ``n`` field roles for ``ball``."""
    hx, hy = field.half_length, field.half_width
    uv = table.interpolate((ball.x / hx, ball.y / hy))
    cols = ROLE_SETS.get(n, ROLE_SETS[6] + (2,) * max(0, n - 6))
    return [Point(float(uv[c, 0]) * hx, float(uv[c, 1]) * hy) for c in cols[:n]]


@dataclass(frozen=True, slots=True)
class HeliosParams:
    """The race model of the course checks."""

    #: Opponents (field players) control the ball within this (m) of their centre.
    control: float = BLOCK_BASE
    #: Their goalie's reach (m): body and a step.
    goalie_control: float = 0.25
    #: A course is safe if every opponent arrives at least this much (s) after the ball.
    margin: float = 0.0
    #: Points (m) along a path at which the race is checked.
    step: float = 0.1
    #: Shot targets across the goal mouth (helios: 25).
    shot_targets: int = 25
    #: The holder keeps its choice while the ball moved less than this (m) since ...
    commit_ball: float = 0.3
    #: ... and it is this close (m) to the ball, unless a shot opens.
    commit_near: float = 0.6


DEFAULT_HELIOS = HeliosParams()


def roll_times(distance: float | FloatArray, along: FloatArray, deceleration: float) -> FloatArray:
    """Seconds for a kick of ideal roll ``distance`` to reach each distance in ``along``.

    ``distance`` may be an array broadcasting against ``along`` (many kicks at once: cyrus'
    courses, roboteam's pass grid); the arithmetic per element is the scalar's."""
    v0 = np.sqrt(2.0 * deceleration * np.asarray(distance))
    disc = np.maximum(v0 * v0 - 2.0 * deceleration * np.minimum(along, distance), 0.0)
    out: FloatArray = (v0 - np.sqrt(disc)) / deceleration
    return out


def course_margin(
    ball: Point,
    target: Point,
    distance: float,
    opponents: FloatArray,
    controls: FloatArray,
    speed: float,
    deceleration: float,
    step: float,
) -> float:
    """min over opponents and path points of (their arrival - the ball's), s; +inf with nobody.

    The path runs from ``ball`` to ``target`` (the ball rolls ``distance``);
    opponents walk straight at ``speed`` and control the ball within ``controls``.
    Path points are ``np.linspace(0, length, n)``, ``n = max(2, ceil(length / step) + 1)``;
    the ball's times are :func:`roll_times`'.  Compiled (:func:`_course_margin`): the same
    arithmetic as the numpy expression it replaced, bit for bit (its reference lives in
    tests/domain/teams/test_helios.py).
    """
    if opponents.shape[0] == 0:
        return math.inf
    length = math.hypot(target.x - ball.x, target.y - ball.y)  # Python's hypot, not libm's
    n = max(2, math.ceil(length / step) + 1)
    return float(
        _course_margin(
            ball.x, ball.y, target.x, target.y, length, n, distance, opponents, controls, speed, deceleration
        )
    )


@njit(cache=True)
def _np_max(a: float, b: float) -> float:  # pragma: no cover - compiled
    """``np.maximum(a, b)`` of two floats (NaN propagates, as numpy's does)."""
    return a if (a >= b or a != a) else b


@njit(cache=True)
def _course_margin(
    bx: float, by: float, tx: float, ty: float, length: float, n: int, distance: float,
    opponents: FloatArray, controls: FloatArray, speed: float, deceleration: float,
) -> float:  # pragma: no cover - compiled
    """:func:`course_margin` for at least one opponent, the course's ``length`` (Python's
    ``math.hypot``, which is not libm's) and ``n`` points given: the numpy version's every
    operation, in its order, one path point and one opponent at a time (no temporaries).

    Kept because it earns its keep (issue 16, session 8, 2026-12-22): the numpy version
    (a dozen temporaries per rated course, every course the holder rates, every think) was
    a quarter of a helios v helios match at 7 v 7.
    """
    div = n - 1
    step_s = length / div  # _linspace(length, n), numpy's own steps
    ux = (tx - bx) / max(length, 1e-9)
    uy = (ty - by) / max(length, 1e-9)
    v0 = math.sqrt(2.0 * deceleration * distance)  # roll_times
    c2 = 2.0 * deceleration
    best = math.inf
    for i in range(n):
        if i == div:
            s = length
        elif step_s == 0.0:
            s = (i / div) * length + 0.0
        else:
            s = i * step_s + 0.0
        px = bx + s * ux
        py = by + s * uy
        along = s if s <= distance or s != s else distance  # np.minimum(along, distance)
        disc = _np_max(v0 * v0 - c2 * along, 0.0)
        t_ball = (v0 - math.sqrt(disc)) / deceleration
        for k in range(opponents.shape[0]):
            d = math.hypot(px - opponents[k, 0], py - opponents[k, 1])
            t_opp = _np_max(d - controls[k], 0.0) / speed
            m = t_opp - t_ball
            if m < best or m != m:  # a NaN, once met, stays: numpy's minimum propagates it
                best = m
    return best


@dataclass(frozen=True, slots=True)
class HolderChoice:
    mode: str
    direction: float
    distance: float
    score: float


def field_value(field: FieldSpec, p: Point) -> float:
    """helios' evaluator: x + max(0, 40/52.5 hx - distance to their goal centre)."""
    return p.x + max(0.0, 40.0 / 52.5 * field.half_length - math.hypot(field.half_length - p.x, p.y))


def best_shot(
    field: FieldSpec,
    ball: Point,
    opponents: FloatArray,
    controls: FloatArray,
    max_kick: float,
    speed: float,
    deceleration: float,
    params: HeliosParams = DEFAULT_HELIOS,
) -> HolderChoice | None:
    """helios' shoot generator: the kept course across the goal mouth with the largest margin."""
    hx, hg = field.half_length, 0.5 * field.goal_width
    to_goal = math.hypot(hx - ball.x, ball.y)
    if to_goal > max_kick:
        return None
    shrink = min(0.1 + 0.03 * to_goal, 0.4 * hg)
    best: HolderChoice | None = None
    for y in np.linspace(-hg + shrink, hg - shrink, params.shot_targets).tolist():
        t = Point(hx, y)
        m = course_margin(ball, t, max_kick, opponents, controls, speed, deceleration, params.step)
        if m > params.margin and (best is None or m > best.score):
            best = HolderChoice("shoot", math.atan2(t.y - ball.y, t.x - ball.x), max_kick, m)
    return best


#: helios' pass targets round a team-mate (m): at it, ahead, ahead to either side.
LEADS = ((0.0, 0.0), (0.4, 0.0), (0.3, 0.3), (0.3, -0.3))


def safe_passes(
    field: FieldSpec,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    controls: FloatArray,
    max_kick: float,
    speed: float,
    deceleration: float,
    params: HeliosParams = DEFAULT_HELIOS,
) -> list[tuple[Point, float]]:
    """helios' strict-check passes: (end point, roll distance) of every kept pass, mate by mate.

    At each team-mate and at :data:`LEADS` round it, on the field, 0.5 m to ``max_kick``
    away; kept if no opponent reaches the ball's path first and the receiver reaches the
    end point before every opponent."""
    out: list[tuple[Point, float]] = []
    for mx, my in mates.tolist():
        for lx, ly in LEADS:
            t = Point(mx + lx, my + ly)
            if not field.contains(t.x, t.y, -0.1):
                continue
            d = math.hypot(t.x - ball.x, t.y - ball.y)
            if d < 0.5 or d > max_kick:
                continue
            m = course_margin(ball, t, d, opponents, controls, speed, deceleration, params.step)
            if m <= params.margin:
                continue
            receiver = math.hypot(t.x - mx, t.y - my) / speed
            if opponents.shape[0]:
                gap = np.hypot(opponents[:, 0] - t.x, opponents[:, 1] - t.y) - controls
                rival = float((np.maximum(gap, 0.0) / speed).min())
                if receiver >= rival:
                    continue
            out.append((t, d))
    return out


def holder_choice(
    field: FieldSpec,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    controls: FloatArray,
    kicks: tuple[float, ...],
    speed: float,
    deceleration: float,
    params: HeliosParams = DEFAULT_HELIOS,
) -> HolderChoice:
    """Shoot if a course is safe, else the best safe pass if it improves, else dribble, else clear."""
    max_kick, min_kick = max(kicks), min(kicks)

    def margin(target: Point, distance: float) -> float:
        return course_margin(ball, target, distance, opponents, controls, speed, deceleration, params.step)

    shot = best_shot(field, ball, opponents, controls, max_kick, speed, deceleration, params)
    if shot is not None:
        return shot
    here = field_value(field, ball)
    best_pass: HolderChoice | None = None
    best_value = here
    for t, d in safe_passes(field, ball, mates, opponents, controls, max_kick, speed, deceleration, params):
        v = field_value(field, t)
        if v > best_value:
            best_value = v
            best_pass = HolderChoice("pass", math.atan2(t.y - ball.y, t.x - ball.x), d, v)
    if best_pass is not None:
        return best_pass
    goal = math.atan2(-ball.y, field.half_length - ball.x)
    best_dribble: HolderChoice | None = None
    for a in (goal + forward_directions(1.2, 9)).tolist():
        t = Point(ball.x + min_kick * math.cos(a), ball.y + min_kick * math.sin(a))
        if not field.contains(t.x, t.y, -0.1) or margin(t, min_kick) <= params.margin:
            continue
        v = field_value(field, t)
        if v > here and (best_dribble is None or v > best_dribble.score):
            best_dribble = HolderChoice("dribble", a, min_kick, v)
    if best_dribble is not None:
        return best_dribble
    aim = long_ball(field, ball, opponents, max_kick, forward_directions(1.3), attack=ball.x > 0.0)
    return HolderChoice("clear", aim.direction, max_kick, aim.p_free)


class HeliosBrain(TeamBrain):
    params: HeliosParams = DEFAULT_HELIOS

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        p = self.params
        self.commitment: Commitment[HolderChoice] = Commitment(p.commit_ball, p.commit_near)

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        if self.goalie:
            return guard(perception, self.body, self.field, ball, self.max_kick)
        b = clamp_ball(self.field, ball)
        players = field_players(perception)
        me = perception.me.number
        if not players or by_distance(players, b)[0] == me:
            return self.hold(perception, b)
        holder = by_distance(players, b)[0]
        numbers = [n for n, _ in players if n != holder]
        spots = formation_positions(self.field, b, len(numbers))
        k = numbers.index(me) if me in numbers else 0
        target = on_field(spots[k], self.field.half_length, self.field.half_width, 0.15)
        cmd = face_ball_at(perception, self.body, target, b)
        role = ROLE_SETS.get(len(numbers), ROLE_SETS[6] + (2,) * len(numbers))[k]
        return cmd, Annotation("P", positioning_target=target, mode=ROLES[role])

    def hold(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        opp_list = [r for r in perception.opponents if not r.penalised]
        opps = np.array([(r.pose.x, r.pose.y) for r in opp_list], dtype=np.float64).reshape(-1, 2)
        controls = np.array(
            [self.params.goalie_control if is_goalie(r) else self.params.control for r in opp_list],
            dtype=np.float64,
        )
        mates = np.array(
            [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised and not is_goalie(r)],
            dtype=np.float64,
        ).reshape(-1, 2)
        c = holder_choice(
            self.field, ball, mates, opps, controls, self.preset.decision.kicks,
            self.body.max_forward, BallSpec().deceleration, self.params,
        )
        c = self.commitment.keep(perception.me.pose.point, ball, c, c.mode == "shoot")  # helios' intentions
        cmd = approach_and_kick(perception, self.body, ball, c.direction, c.distance)
        score = c.score if math.isfinite(c.score) else 1.0
        chosen = KickCandidate(ideal_target(ball, c.direction, c.distance), score)
        return cmd, Annotation("K", chosen_kick=chosen, mode=c.mode)


def make_helios(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> HeliosBrain:
    return HeliosBrain(number, preset, rng, body or preset.body)
