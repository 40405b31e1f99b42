"""A compact defensive team: a low block between ball and own goal (after TIGERs' penalty-area defence).

TIGERs Mannheim's Sumatra (github.com/TIGERs-Mannheim/Sumatra, code release
2025, ``moduli-ai``, ``metis/defense/DefensePenAreaTargetGroupFinderCalc``)
puts its defenders side by side on a boundary in front of its own penalty
area, centred where the ball's line to the goal centre crosses that boundary
(``targetOfCluster``: the projection of the threat towards the goal centre),
one robot width plus a small gap apart (``subTargetsAroundCenter``); the
robots left over spread over the free parts of the boundary.  Sumatra keeps
that wall while its offence plays.

Ours turns the wall into a low block that moves with the ball:

* the **back line** stands ``back_gap`` behind the ball, never further up than
  ``-L / 6`` and never deeper than ``line_margin`` in front of the penalty
  area; with four or more block players a **front line** of the rest stands
  ``front_gap`` in front of it (still behind the ball when it can);
* each line is centred on the crossing of the ball-to-goal-centre line with
  it (the wall's protection point), its robots ``spacing`` apart, and shifted
  to stay on the field;
* robots take the slots that minimise the sum of squared walking distances
  (``linear_sum_assignment``), so lines do not cross;
* the field player nearest the ball goes for it only when it is in our half
  or we reach it first; otherwise it keeps its slot in the block;
* the kicker **clears long and wide** (the longest kick, towards the flank,
  past the opponents) unless a **counter is safe**: the ball is in their half,
  or at least ``counter_x`` x L up the field with no opponent within
  ``counter_room`` of it; then it shoots when the goal mouth is likely free,
  or plays the longest kick forward.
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
from soccermdp.domain.skills.areas import own_goal_centre, own_penalty_area
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.aim import Aim, Commitment, best_shot, forward_directions, long_ball
from soccermdp.domain.teams.base import TeamBrain
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.squad import by_distance, face_ball_at, field_players, opponents_xy
from soccermdp.domain.teams.striker import guard, ideal_target, we_attack


@dataclass(frozen=True, slots=True)
class CompactParams:
    """Shape of the block and when to counter."""

    #: The back line stands this far (m) behind the ball.
    back_gap: float = 0.8
    #: The front line stands this far (m) in front of the back line.
    front_gap: float = 0.7
    #: Distance (m) of the deepest back line from the front of the penalty area.
    line_margin: float = 0.25
    #: Neighbours in a line stand this fraction of the field width apart.
    spacing: float = 0.14
    #: A counter needs the ball at least this fraction of L from our goal line ...
    counter_x: float = 0.35
    #: ... and no opponent within this (m) of it.
    counter_room: float = 0.6
    #: Weight of the flank in a clearance (:func:`~soccermdp.domain.teams.aim.long_ball`).
    wide: float = 0.5
    #: Shoot on the counter when P(path to the goal free) is at least this ...
    shoot_free: float = 0.2
    #: ... and the goal is at most this far (m) beyond the longest kick.
    shoot_beyond: float = 0.5


DEFAULT_COMPACT = CompactParams()


def line_sizes(m: int) -> tuple[int, int]:
    """(back, front) robots of a block of ``m``: one line up to three, else a back line of ~60 %."""
    if m <= 3:
        return m, 0
    back = m - m // 2 + (1 if m % 2 == 0 else 0)
    return back, m - back


def protection_y(field: FieldSpec, ball: Point, x: float) -> float:
    """Where the line from the ball to the own goal centre crosses ``x`` (the ball's y if it is behind)."""
    g = own_goal_centre(field)
    if ball.x <= x + 1e-9:
        return ball.y
    t = (x - g.x) / (ball.x - g.x)
    return g.y + t * (ball.y - g.y)


def line_slots(field: FieldSpec, x: float, centre_y: float, k: int, spacing: float) -> list[Point]:
    """``k`` points on the line at ``x``, ``spacing`` apart, centred on ``centre_y``, kept on the field."""
    if k == 0:
        return []
    hy = field.half_width - 0.15
    half = 0.5 * spacing * (k - 1)
    c = min(max(centre_y, -hy + half), hy - half) if half <= hy else 0.0
    return [Point(x, c + (i - 0.5 * (k - 1)) * spacing) for i in range(k)]


def block_slots(
    field: FieldSpec, ball: Point, m: int, params: CompactParams = DEFAULT_COMPACT
) -> list[Point]:
    """The ``m`` slots of the block for ``ball`` (back line first, each line from -y to +y)."""
    back, front = line_sizes(m)
    x_min = own_penalty_area(field).front + params.line_margin
    x_max = -field.length / 6.0
    x_back = min(max(ball.x - params.back_gap, x_min), max(x_max, x_min))
    spacing = params.spacing * field.width
    slots = line_slots(field, x_back, protection_y(field, ball, x_back), back, spacing)
    if front:
        x_front = min(max(ball.x - 0.3, x_back + 0.5 * params.front_gap), x_back + params.front_gap)
        slots += line_slots(field, x_front, protection_y(field, ball, x_front), front, spacing)
    return slots


def assign_slots(players: list[tuple[int, Point]], slots: list[Point]) -> dict[int, Point]:
    """Each player's slot: least sum of squared distances (ties broken by scipy's fixed order)."""
    if not players or not slots:
        return {}
    cost = np.array([[(p.x - s.x) ** 2 + (p.y - s.y) ** 2 for s in slots] for _, p in players])
    rows, cols = linear_sum_assignment(cost)
    return {players[r][0]: slots[c] for r, c in zip(rows.tolist(), cols.tolist(), strict=True)}


class CompactBrain(TeamBrain):
    params: CompactParams = DEFAULT_COMPACT

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.commitment: Commitment[tuple[Aim, str]] = Commitment()

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        if self.goalie:
            return guard(perception, self.body, self.field, ball, self.max_kick)
        players = field_players(perception)
        me = perception.me.number
        nearest = by_distance(players, ball)[0] if players else me
        engage = ball.x < 0.0 or we_attack(perception, ball)
        block = [(n, p) for n, p in players if not (engage and n == nearest)]
        if engage and nearest == me:
            return self.kick(perception, clamp_ball(self.field, ball), opponents_xy(perception))
        slots = assign_slots(block, block_slots(self.field, ball, len(block), self.params))
        target = slots.get(me, perception.me.pose.point)
        cmd = face_ball_at(perception, self.body, target, ball)
        return cmd, Annotation("P", positioning_target=target, mode="block")

    def counter_safe(self, ball: Point, opps: FloatArray) -> bool:
        """Whether the ball is in their half, or far enough up ours with nobody of theirs close to it."""
        if ball.x >= 0.0:
            return True
        if ball.x + self.field.half_length < self.params.counter_x * self.field.length:
            return False
        if opps.shape[0] == 0:
            return True
        d = np.hypot(opps[:, 0] - ball.x, opps[:, 1] - ball.y)
        return bool(d.min() > self.params.counter_room)

    def kick(self, perception: Perception, ball: Point, opps: FloatArray) -> tuple[RobotCommand, Annotation]:
        aim: Aim
        if self.counter_safe(ball, opps):
            shot = best_shot(self.field, ball, opps, self.max_kick)
            reach = self.max_kick + self.params.shoot_beyond
            in_range = math.hypot(self.field.half_length - ball.x, ball.y) <= reach
            if in_range and shot.p_free >= self.params.shoot_free:
                aim, mode = shot, "shoot"
            else:
                directions = forward_directions(0.9)
                aim = long_ball(self.field, ball, opps, self.max_kick, directions, attack=True)
                mode = "counter"
        else:
            directions = forward_directions(1.2)
            aim = long_ball(self.field, ball, opps, self.max_kick, directions, wide=self.params.wide)
            mode = "clear"
        aim, mode = self.commitment.keep(perception.me.pose.point, ball, (aim, mode), mode == "shoot")
        cmd = approach_and_kick(perception, self.body, ball, aim.direction, aim.distance)
        chosen = KickCandidate(ideal_target(ball, aim.direction, aim.distance), aim.p_free)
        return cmd, Annotation("K", chosen_kick=chosen, mode=mode)


def make_compact(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> CompactBrain:
    return CompactBrain(number, preset, rng, body or preset.body)
