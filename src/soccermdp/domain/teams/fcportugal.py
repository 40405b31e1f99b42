"""An FC Portugal-like team (after FC Portugal's 3D simulation code base, github.com/m-abr/FCPCodebase).

What it is after: the decision loop of FCP's published base agent (Abreu, Reis, Lau),
``agent/Agent.py`` ``Agent.think_and_send`` at commit 325e3ca (2024-10-16, the snapshot head),
with ``agent/Base_Agent.py``, ``behaviors/custom/Basic_Kick/Basic_Kick.py``,
``world/World.py`` (``get_predicted_ball_pos``) and ``world/commons/Path_Manager.py``
(``get_path_to_ball``, read for what ``move`` / ``kick`` do) read alongside.  One rule decides
every robot, the goalkeeper included:

* **The active player** is the team-mate (me and the goalkeeper included) nearest to the *slow
  ball*: the ball's predicted position where its speed has dropped to 0.5 m/s
  (``get_predicted_ball_pos(0.5)``); ties go to the lowest number (``list.index`` of the minimum).
* **The active player** kicks the ball at the centre of their goal (``goal_dir`` towards
  (15.05, 0), their goal line 0.05 m behind), with the agent's one kick, ``Basic_Kick``, which has
  no distance control (ours: the preset's longest kick).  If the nearest opponent is more than
  0.5 m nearer the slow ball than our nearest robot, it **defends** instead: it walks to 0.2 m in
  front of the slow ball on the line to a point 1 m behind our goal centre ((-16, 0)), between
  the ball and our goal.
* **Everyone else** stands at its formation spot moved with the ball: robot ``k`` has the
  ``init_pos[k-1]`` of FCP's eleven (goalkeeper (-14, 0); (-9, -5), (-9, 0), (-9, 5);
  (-5, -5), (-5, 0), (-5, 5); (-1, -6), (-1, -2.5), (-1, 2.5), (-1, 6) on a 30 x 20 m field), its
  y kept, its x stretched with the ball: ``x = max(0.5, (ball_x + 15) / 15) * (x0 + 15) - 15``, and
  3.5 m further up (at most to x = 13) when our nearest robot is nearer the slow ball than
  their nearest ("team has possession").  It faces the ball.  The goalkeeper, when it is not
  the active player, stands on its ``init_pos``, facing the ball.

Distances on FCP's 30 x 20 m field are scaled to ours (x by L / 30, y by W / 20, the 0.5 m/s
ball speed by L / 30); the 0.5 m defend margin and the 0.2 m defend offset are body sizes and are
not scaled.  Simplified / ours: the shared approach-and-kick replaces ``Basic_Kick``'s slot
motion and the walk engine; the shared go-to (with its robot avoidance) replaces the A* path
manager; teammates are "fresh" when not penalised (FCP: heard within 360 ms and not fallen);
FCP's kick-off, corner and beam play modes are the shared set plays; the ball is predicted
with our simulator's rolling deceleration (FCP: its ball predictor), and a ball not seen now is
the remembered one, not extrapolated (as every team's).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose, unit
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import (
    Annotation,
    BodySpec,
    KickCandidate,
    Perception,
    RobotCommand,
)
from soccermdp.domain.skills.goalie import GOALIE_WALK
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.squad import face_ball_at, on_field
from soccermdp.domain.teams.striker import ideal_target

#: ``Agent.init_pos``: FCP's eleven formation spots (m, their 30 x 20 m field), robot k takes k-1.
INIT_POS: tuple[tuple[float, float], ...] = (
    (-14.0, 0.0),
    (-9.0, -5.0), (-9.0, 0.0), (-9.0, 5.0),
    (-5.0, -5.0), (-5.0, 0.0), (-5.0, 5.0),
    (-1.0, -6.0), (-1.0, -2.5), (-1.0, 2.5), (-1.0, 6.0),
)


@dataclass(frozen=True, slots=True)
class FcpParams:
    """The constants of ``Agent.think_and_send`` (metres and m/s on FCP's 30 x 20 m field)."""

    field_length: float = 30.0
    field_width: float = 20.0
    #: ``get_predicted_ball_pos(0.5)``: the slow ball's speed (m/s, scaled with the field)
    slow_ball_speed: float = 0.5
    #: the formation's x stretch never goes below half (``max(0.5, ...)``)
    min_stretch: float = 0.5
    #: "advance if team has possession": this much further up ...
    possession_advance: float = 3.5
    #: ... but not beyond x = 13 (2 m before their goal line)
    max_x: float = 13.0
    #: ``goal_dir`` aims 0.05 m behind their goal line (15.05, 0)
    goal_behind: float = 0.05
    #: the active player defends when the nearest opponent is nearer the slow ball by this (m,
    #: not scaled)
    defend_margin: float = 0.5
    #: the defending active player stands this far (m, not scaled) from the slow ball ...
    defend_offset: float = 0.2
    #: ... towards this point behind our goal centre (x = -16: 1 m behind the goal line)
    defend_behind: float = 1.0


DEFAULT_FCP = FcpParams()


def scales(field: FieldSpec, params: FcpParams = DEFAULT_FCP) -> tuple[float, float]:
    """FCP's field to ours: (x scale, y scale)."""
    return field.length / params.field_length, field.width / params.field_width


def home(number: int, field: FieldSpec, params: FcpParams = DEFAULT_FCP) -> Point:
    """``init_pos[number - 1]`` on our field (numbers beyond eleven reuse the last line)."""
    sx, sy = scales(field, params)
    x, y = INIT_POS[min(number, len(INIT_POS)) - 1]
    return Point(x * sx, y * sy)


def slow_ball(ball: Point, velocity: Point, speed: float, deceleration: float) -> Point:
    """Where a ball rolling at ``velocity`` has slowed to ``speed`` (constant deceleration)."""
    v = math.hypot(velocity.x, velocity.y)
    if v <= speed:
        return ball
    d = (v * v - speed * speed) / (2.0 * deceleration)
    return Point(ball.x + d * velocity.x / v, ball.y + d * velocity.y / v)


def formation_spot(
    number: int, field: FieldSpec, ball: Point, possession: bool, params: FcpParams = DEFAULT_FCP
) -> Point:
    """The non-active field player's spot: its ``init_pos`` with x stretched by the ball."""
    sx, _ = scales(field, params)
    hx = field.half_length
    h = home(number, field, params)
    x = max(params.min_stretch, (ball.x + hx) / hx) * (h.x + hx) - hx
    if possession:
        x = min(x + params.possession_advance * sx, params.max_x * sx)
    return Point(x, h.y)


def active_player(numbers: list[int], dist: list[float]) -> int:
    """The number with the least distance (ties: the first listed, numbers sorted ascending)."""
    best = min(dist)
    return numbers[dist.index(best)]


def defend_spot(field: FieldSpec, ball: Point, params: FcpParams = DEFAULT_FCP) -> Point:
    """0.2 m from the slow ball towards a point 1 m (scaled) behind our goal centre."""
    sx, _ = scales(field, params)
    ux, uy = unit(-field.half_length - params.defend_behind * sx - ball.x, -ball.y)
    return Point(ball.x + params.defend_offset * ux, ball.y + params.defend_offset * uy)


class FcPortugalBrain(TeamBrain):
    params: FcpParams = DEFAULT_FCP

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.deceleration = preset.decision.ball_deceleration

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p, f = self.params, self.field
        sx, _ = scales(f, p)
        b = clamp_ball(f, ball)
        if perception.ball is not None:
            v_slow = p.slow_ball_speed * sx
            slow = clamp_ball(f, slow_ball(b, perception.ball_velocity, v_slow, self.deceleration))
        else:
            slow = b
        ours = sorted(
            (r.number, r.pose.point) for r in (perception.me, *perception.teammates) if not r.penalised
        )
        numbers = [n for n, _ in ours]
        dist = [pt.distance_to(slow) for _, pt in ours]
        theirs = [r.pose.point.distance_to(slow) for r in perception.opponents if not r.penalised]
        min_ours = min(dist)
        min_theirs = min(theirs, default=math.inf)
        active = active_player(numbers, dist)
        me = perception.me
        keeper = self.goalie or is_goalie(me)
        if active != me.number:
            if keeper:
                spot = home(1, f, p)
                facing = math.atan2(b.y - spot.y, b.x - spot.x)
                cmd = go_to(perception, self.body, Pose(spot.x, spot.y, facing), (), GOALIE_WALK)
                return cmd, Annotation("G", positioning_target=spot, mode="init-pos")
            spot = formation_spot(me.number, f, b, min_ours < min_theirs, p)
            spot = on_field(spot, f.half_length, f.half_width, 0.05)
            return face_ball_at(perception, self.body, spot, b), Annotation(
                "P", positioning_target=spot, mode="formation"
            )
        role = "G" if keeper else "K"
        if min_theirs + p.defend_margin < min_ours:
            spot = on_field(defend_spot(f, slow, p), f.half_length, f.half_width, 0.05)
            return face_ball_at(perception, self.body, spot, slow), Annotation(
                role, positioning_target=spot, mode="defend"
            )
        goal = Point(f.half_length + p.goal_behind * sx, 0.0)
        direction = math.atan2(goal.y - b.y, goal.x - b.x)
        cmd = approach_and_kick(perception, self.body, b, direction, self.max_kick)
        chosen = KickCandidate(ideal_target(b, direction, self.max_kick), 1.0)
        return cmd, Annotation("K", chosen_kick=chosen, positioning_target=goal, mode="kick")


def make_fcportugal(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> FcPortugalBrain:
    return FcPortugalBrain(number, preset, rng, body or BodySpec())
