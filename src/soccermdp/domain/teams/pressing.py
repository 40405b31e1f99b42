"""A pressing team with man-marking (after TIGERs Mannheim's Sumatra defence, code release 2025).

Sumatra (github.com/TIGERs-Mannheim/Sumatra, ``moduli-ai``, ``metis/defense``)
rates every opponent as a threat (``DefenseThreatRater``: how central it stands
before our goal, how far it is from our goal, how far the keeper would have
to travel to cover it, how good a pass to it would be) and man-marks the most
dangerous ones, the opponent nearest the ball excepted
(``DefenseBotThreatDefStrategyMan2ManCalc``): the marker stands on the
protection line from the ball to the threat, at most 0.5 m from the marked
robot (``Man2ManMarkerPositionFinder``), to cut the pass to it.

Ours, in every robot's own world model:

* the field player nearest the ball goes for it (and kicks);
* the second nearest closes down the opponent nearest the ball, standing
  ``press_distance`` from it on its line to our goal centre (goal side);
* the others man-mark the other opponents (their goalie left out), most
  dangerous first, each assigned by the least total walking distance
  (``scipy.optimize.linear_sum_assignment``), standing ``mark_distance`` from
  the marked robot towards the ball;
* a field player with nobody left to mark covers half way between ball and
  own goal centre.

Kicking: a shot at the least obstructed point of the goal mouth when it is
within the longest kick and likely free (``shoot_free``), else the longest
kick forward (within 75 degrees of +x) that gains most ground past the
opponents (:mod:`soccermdp.domain.teams.aim`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.areas import own_goal_centre
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.aim import Aim, Commitment, best_shot, forward_directions, long_ball
from soccermdp.domain.teams.base import TeamBrain
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.squad import (
    by_distance,
    face_ball_at,
    field_players,
    on_field,
    opponents_xy,
)
from soccermdp.domain.teams.striker import guard, ideal_target


@dataclass(frozen=True, slots=True)
class PressingParams:
    """Distances of the pressing and marking positions, and when to shoot."""

    #: The second presser stands this far (m) from the opponent nearest the ball, goal side.
    press_distance: float = 0.4
    #: A marker stands this far (m) from the marked opponent towards the ball (Sumatra: <= 0.5 m).
    mark_distance: float = 0.45
    #: Shoot when P(path to the goal free) is at least this.
    shoot_free: float = 0.3
    #: ... and the goal is at most this far (m) beyond the longest kick (the ball rolls on).
    shoot_beyond: float = 0.5


DEFAULT_PRESSING = PressingParams()


@dataclass(frozen=True, slots=True)
class Job:
    """What one field player does: ``kind`` ball / press / mark / cover, and where."""

    kind: str
    target: Point
    #: Index (into the opponents array) of the robot pressed or marked, else -1.
    opponent: int = -1


def threat_rating(field: FieldSpec, opponents: FloatArray, ball: Point) -> FloatArray:
    """How dangerous each opponent is, in [0, 1] (after Sumatra's ``DefenseThreatRater``).

    The weighted mean of three scores: centralisation (the cosine of its angle
    off our goal's axis, seen from the goal centre) and travel angle (the
    angle between ball-to-goal and it-to-goal over pi, how far our keeper must
    turn to cover it), both times a distance factor that falls from 1 at the
    penalty area to 0.1 three quarters of the field away; and the pass
    distance score (0 under half the optimal pass, 1 at it, 0 at twice it;
    the optimal pass is L / 6, Sumatra's 2 m on its 12 m field).  Weights 1, 1, 0.5.
    """
    if opponents.shape[0] == 0:
        return np.zeros(0)
    g = own_goal_centre(field)
    dx, dy = opponents[:, 0] - g.x, opponents[:, 1] - g.y
    d = np.hypot(dx, dy)
    near, far = 0.1 * field.length, 0.75 * field.length
    dist_factor = 0.1 + 0.9 * np.clip((far - d) / (far - near), 0.0, 1.0)
    central = np.clip(dx / np.maximum(d, 1e-9), 0.0, 1.0)
    threat_angle = np.arctan2(dy, dx)
    ball_angle = math.atan2(ball.y - g.y, ball.x - g.x)
    travel = np.abs(np.angle(np.exp(1j * (threat_angle - ball_angle)))) / math.pi
    opt = field.length / 6.0
    pd = np.hypot(opponents[:, 0] - ball.x, opponents[:, 1] - ball.y)
    rise = np.clip((pd - 0.5 * opt) / (0.5 * opt), 0.0, 1.0)
    fall = np.clip(1.0 - (pd - opt) / opt, 0.0, 1.0)
    pass_score = np.where(pd < opt, rise, fall)
    out: FloatArray = (central * dist_factor + travel * dist_factor + 0.5 * pass_score) / 2.5
    return out


def _towards(a: Point, b: Point, dist: float) -> Point:
    """The point ``dist`` m from ``a`` towards ``b`` (at most half way)."""
    dx, dy = b.x - a.x, b.y - a.y
    n = math.hypot(dx, dy)
    if n < 1e-9:
        return a
    s = min(dist, 0.5 * n)
    return Point(a.x + s * dx / n, a.y + s * dy / n)


def pressing_jobs(
    field: FieldSpec,
    players: list[tuple[int, Point]],
    opponents: FloatArray,
    ball: Point,
    params: PressingParams = DEFAULT_PRESSING,
) -> dict[int, Job]:
    """Every field player's job, by robot number (see the module docstring).

    ``opponents``: their field players (the goalie is never pressed or marked).
    """
    jobs: dict[int, Job] = {}
    if not players:
        return jobs
    order = by_distance(players, ball)
    pos = dict(players)
    jobs[order[0]] = Job("ball", ball)
    rest = order[1:]
    hx, hy = field.half_length, field.half_width
    g = own_goal_centre(field)
    cover = Point(0.5 * (ball.x + g.x), 0.5 * (ball.y + g.y))
    free = list(range(opponents.shape[0]))
    if rest and free:
        near = min(free, key=lambda i: (math.hypot(opponents[i, 0] - ball.x, opponents[i, 1] - ball.y), i))
        o = Point(float(opponents[near, 0]), float(opponents[near, 1]))
        jobs[rest[0]] = Job("press", on_field(_towards(o, g, params.press_distance), hx, hy), near)
        rest = rest[1:]
        free = [i for i in free if i != near]
    if rest and free:
        rating = threat_rating(field, opponents[free], ball)
        ranked = [free[k] for k in sorted(range(len(free)), key=lambda k: (-rating[k], free[k]))]
        threats = ranked[: len(rest)]
        spots = []
        for i in threats:
            o = Point(float(opponents[i, 0]), float(opponents[i, 1]))
            spots.append(on_field(_towards(o, ball, params.mark_distance), hx, hy))
        cost = np.array([[pos[n].distance_to(s) for s in spots] for n in rest])
        rows, cols = linear_sum_assignment(cost)
        for r, c in zip(rows.tolist(), cols.tolist(), strict=True):
            jobs[rest[r]] = Job("mark", spots[c], threats[c])
        rest = [n for k, n in enumerate(rest) if k not in set(rows.tolist())]
    for n in rest:
        jobs[n] = Job("cover", cover)
    return jobs


class PressingBrain(TeamBrain):
    params: PressingParams = DEFAULT_PRESSING

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.commitment: Commitment[tuple[Aim, str]] = Commitment()

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        if self.goalie:
            return guard(perception, self.body, self.field, ball, self.max_kick)
        field_opps = opponents_xy(perception, goalie=False)
        jobs = pressing_jobs(self.field, field_players(perception), field_opps, ball, self.params)
        job = jobs.get(perception.me.number, Job("ball", ball))
        if job.kind == "ball":
            return self.kick(perception, clamp_ball(self.field, ball), opponents_xy(perception))
        cmd = face_ball_at(perception, self.body, job.target, ball)
        return cmd, Annotation("P", positioning_target=job.target, mode=job.kind)

    def kick(self, perception: Perception, ball: Point, opps: FloatArray) -> tuple[RobotCommand, Annotation]:
        hx = self.field.half_length
        shot = best_shot(self.field, ball, opps, self.max_kick)
        in_range = math.hypot(hx - ball.x, ball.y) <= self.max_kick + self.params.shoot_beyond
        if in_range and shot.p_free >= self.params.shoot_free:
            aim, mode = shot, "shoot"
        else:
            directions = forward_directions(1.3)
            aim, mode = long_ball(self.field, ball, opps, self.max_kick, directions, attack=True), "forward"
        aim, mode = self.commitment.keep(perception.me.pose.point, ball, (aim, mode), mode == "shoot")
        cmd = approach_and_kick(perception, self.body, ball, aim.direction, aim.distance)
        chosen = KickCandidate(ideal_target(ball, aim.direction, aim.distance), aim.p_free)
        return cmd, Annotation("K", chosen_kick=chosen, mode=mode)


def make_pressing(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> PressingBrain:
    return PressingBrain(number, preset, rng, body or preset.body)
