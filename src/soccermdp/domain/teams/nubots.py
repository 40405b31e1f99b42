"""A NUbots-like team (after the NUbots code release, github.com/NUbots/NUbots, C++ "Director" behaviour).

What it is after: NUbots' (University of Newcastle, humanoid KidSize) soccer purposes as the
stored index of the repository holds them (the snapshot, 1.2 GB, was too large to fetch whole;
the files were read one by one, each at the newest stored version, whose commit is given):
``module/purpose/Soccer/src/Soccer.cpp`` (00ba932; goalie or field player by the game
controller's goalie flag), ``module/purpose/FieldPlayer/src/FieldPlayer.cpp`` (000e89e; the
2025 Director version: Attack / Defend / Support), ``shared/utility/strategy/soccer_strategy.hpp``
(the 2025 version with ``get_closest_bot``, ``ball_possession``, ``closest_to_ball_on_team``,
``furthest_back``), ``module/purpose/Attack/src/Attack.cpp`` (the version with ``kick_when``
and ``confirm_possession``: ``Attack.hpp`` c2116f1, ``Attack.yaml`` 5d13d9a; the index holds 34
undated versions, the older ones dribble only (2092899) or leave the tackle a "todo" (08aaa53)),
``module/strategy/WalkToBall/src/WalkToBall.cpp`` (the version with ``WalkToKickBall``,
``TackleBall`` and ``PositionBehindBall``; also e5722eb, the older one),
``module/purpose/Defend/src/Defend.cpp`` (f8f0f24) with ``shared/utility/strategy/positioning.hpp``
(1ef0102, ``cost`` / ``optimal_pos``) and ``Defend.yaml`` (2dff257),
``module/purpose/Support/src/Support.cpp`` (2ded983), ``module/purpose/Goalie/src/Goalie.cpp``
(8cb1247) with ``Goalie.yaml`` (1fad07c) and ``module/strategy/WalkInsideBoundedBox`` (0395973),
``module/planning/PlanKick/src/PlanKick.cpp`` (0a34ff5), ``module/strategy/KickToGoal`` (f294516),
``FieldPlayer.yaml`` (73b18d9: ``ball_threshold`` 0.5, ``equidistant_threshold`` 0.4),
``WalkToBall.yaml`` (0236008).  Their field frame has +x towards *their own* goal; everything
below is in ours (+x towards the opponents).

* **Purpose** (``FieldPlayer.cpp``): every field player computes, from its own world model, the
  team-mate nearest the ball (``closest_to_ball_on_team``; robots within 0.4 m of the nearest
  distance are equal and the higher number wins).  The goalie is left out of that race unless
  the ball is within L/6 of our goal line (their code: field x > L/3, "defending third").  The
  nearest **attacks**; of the others (goalie and attacker left out) the one furthest back
  (least x, 0.4 m ties to the higher number) **defends**; the rest **support**.
* **Attack** (``Attack.cpp``, ``WalkToKickBall``): walk to behind the ball on the line to their
  goal centre 0.5 m behind the goal line (``goal_target_offset``) and walk on into it: a
  **walk-kick**, the preset's shortest kick towards that point.  With the ball in the "attacking
  third" (``kick_when: AttackingThird``: their field x < -L/3, within L/6 of their goal line)
  ``KickTo`` runs too and ``PlanKick`` kicks once the ball is at the foot: ours, the preset's
  longest kick.  When an **opponent has the ball** (``ball_possession``: the robot nearest the
  ball, opponents included, is an opponent within 0.5 m, ``ball_threshold``), and has had it for
  more than 2 s as this robot sees it (``confirm_possession``, ``possession_timeout``: the belief
  swaps once the other proposal has lasted 2 s; the time since the robot last attacked counts in
  full; ours restarts the count at a swap, where theirs keeps it, so that the next contrary
  proposal swapped back at once), it **tackles** (``TackleBall``): the same walk-kick (or kick)
  turned 45 degrees towards the middle of the field (``heading_offset``, +-pi/4 by the ball's side).
* **Defend** (``Defend.cpp``, ``optimal_pos``): from the front middle of our penalty area (the
  "neutral point"), 10 steps of gradient descent (step 0.01, central differences) on the cost
  3 x the spread of its distances to the opponents in our defending third + 1 x the distance to
  the neutral point + 2 x sum over the other robots of (0.5 m - distance)^2 within 0.5 m.
* **Support** (``Support.cpp``): level with the ball (x clamped between the penalty areas), W/4
  to the side of the ball, or the other side when that is off the field; it faces their goal.
* **Goalie** (``Goalie.cpp``, ``WalkInsideBoundedBox``): while the ball is in its box (x from
  0.5 m behind our goal line to 1 m in front of it, the whole width: ``bounded_region_*``) it
  plays the ball as the attacker does (``WalkToKickBall``); otherwise, with the ball in our half,
  it stands 1 m goal side of the ball and level with it, clamped to the box; with the ball in
  their half, at the box's front edge level with the ball; facing their goal.

Distances on NUbots' KidSize 9 x 6 m field (penalty area 2 m deep) are scaled by L / 9; the
0.5 m possession and clearance radii, the 0.4 m ties and the descent's step are robot sizes and
are not scaled.
*Ours / simplified:* the intended rules where the stored files disagree with themselves: the
stored ``get_closest_bot`` starts its tie-break from the caller (so a far robot could keep
itself), and its own test (``tests`` calling ``fastest_to_ball_on_team``) expects the nearest, as
we do; ``Defend.cpp`` builds its neutral point and its "first third" in the other frame (a
point on the touch line, an empty set of opponents, so 0 / 0 in the spread): we take what its
comments say (the middle of the front of our penalty area, opponents between our goal line and
the first third) and leave the spread out with no such opponent; ``Support.cpp`` picks the side
by the ball's bearing in the robot frame, which flips as the supporter walks round the ball: ours
takes the side of the ball the robot stands on.  The walk engine, the path planner and the kick
motion are the shared approach-and-kick and go-to; the defender faces the ball (their "todo");
``FindBall`` / localisation searches, the ready positions and set plays are the shared ones; a
newer ``formation.json`` (5 robots, ball-attracted offsets, 53549091) exists in the index but its
caller does not, so it is not used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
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
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.squad import face_ball_at, on_field
from soccermdp.domain.teams.striker import ideal_target


@dataclass(frozen=True, slots=True)
class NubotsParams:
    """NUbots' constants (metres on their KidSize 9 x 6 m field unless said)."""

    field_length: float = 9.0
    penalty_area_length: float = 2.0
    # FieldPlayer.yaml / soccer_strategy.hpp
    ball_threshold: float = 0.5
    #: FieldPlayer.yaml 73b18d9, the only stored version that sets it (0bf7e5c has none)
    equidistant_threshold: float = 0.4
    # WalkToBall.yaml / TackleBall
    goal_target_offset: float = 0.5
    tackle_offset: float = math.pi / 4.0
    # Attack.yaml: ``kick_when: "AttackingThird"`` (their field x < -L/3: ours > L/3) and
    # ``possession_timeout: 2`` (s)
    attacking_third: float = 1.0 / 3.0
    possession_timeout: float = 2.0
    # Defend.yaml (robot sizes, not scaled)
    clearance: float = 0.5
    equidist_weight: float = 3.0
    neutral_weight: float = 1.0
    avoid_weight: float = 2.0
    step_size: float = 0.01
    max_iter: int = 10
    gradient_eps: float = 1e-5
    # Goalie.yaml: bounded_region_x (their frame 3.5 .. 5 on a 4.5 m half: 1 m in front of our goal
    # line to 0.5 m behind it), y the whole field
    box_front: float = 1.0
    box_back: float = 0.5
    #: WalkInsideBoundedBox: 1 m goal side of the ball in our half
    behind_ball: float = 1.0


DEFAULT_NUBOTS = NubotsParams()


def scale(field: FieldSpec, params: NubotsParams = DEFAULT_NUBOTS) -> float:
    """NUbots' 9 m field to ours."""
    return field.length / params.field_length


def closest(candidates: list[tuple[int, float]], threshold: float) -> tuple[int, float]:
    """``get_closest_bot`` as intended: the least distance; within ``threshold`` of it the higher
    id wins (opponents are id 0, so they lose ties)."""
    best = min(d for _, d in candidates)
    tied = [(n, d) for n, d in candidates if abs(d - best) < threshold]
    return max(tied, key=lambda c: c[0])


def furthest_back(players: list[tuple[int, float]], threshold: float) -> int:
    """``furthest_back``: the least x (ours); within ``threshold`` of it the higher number wins."""
    least = min(x for _, x in players)
    return max(n for n, x in players if abs(x - least) < threshold)


def in_attacking_third(field: FieldSpec, ball: Point, params: NubotsParams = DEFAULT_NUBOTS) -> bool:
    """``kick_when: AttackingThird``: the ball more than L/3 up the field (within L/6 of their goal line)."""
    return ball.x > params.attacking_third * field.length


def include_goalie(field: FieldSpec, ball: Point) -> bool:
    """The goalie runs in the race to the ball only with the ball within L/6 of our goal line."""
    return ball.x <= -field.length / 3.0


def goal_target(field: FieldSpec, params: NubotsParams = DEFAULT_NUBOTS) -> Point:
    """``rGFf``: their goal centre, ``goal_target_offset`` (scaled) behind the line."""
    return Point(field.half_length + params.goal_target_offset * scale(field, params), 0.0)


def tackle_direction(field: FieldSpec, ball: Point, params: NubotsParams = DEFAULT_NUBOTS) -> float:
    """``TackleBall``: the heading to the goal target turned 45 degrees towards the middle."""
    g = goal_target(field, params)
    base = math.atan2(g.y - ball.y, g.x - ball.x)
    return base + (params.tackle_offset if ball.y < 0.0 else -params.tackle_offset)


def defend_cost(
    x: FloatArray,
    neutral: Point,
    opponents: FloatArray,
    robots: FloatArray,
    params: NubotsParams = DEFAULT_NUBOTS,
) -> FloatArray:
    """``positioning.hpp`` ``cost`` at each row of ``x`` (n, 2)."""
    cost = params.neutral_weight * np.hypot(x[:, 0] - neutral.x, x[:, 1] - neutral.y)
    if opponents.shape[0]:
        d = np.hypot(x[:, None, 0] - opponents[None, :, 0], x[:, None, 1] - opponents[None, :, 1])
        err = d - d.mean(axis=1, keepdims=True)
        cost = cost + params.equidist_weight * (err * err).sum(axis=1)
    if robots.shape[0]:
        d = np.hypot(x[:, None, 0] - robots[None, :, 0], x[:, None, 1] - robots[None, :, 1])
        gap = np.maximum(params.clearance - d, 0.0)
        cost = cost + params.avoid_weight * (gap * gap).sum(axis=1)
    out: FloatArray = cost
    return out


def defend_spot(
    field: FieldSpec, opponents: FloatArray, robots: FloatArray, params: NubotsParams = DEFAULT_NUBOTS
) -> Point:
    """``optimal_pos`` from the neutral point, the threatening opponents those in our defending third."""
    s = scale(field, params)
    neutral = Point(-field.half_length + params.penalty_area_length * s, 0.0)
    lo, hi = -field.half_length, -field.half_length + field.length / 3.0
    threat = opponents[(opponents[:, 0] > lo) & (opponents[:, 0] < hi)] if opponents.shape[0] else opponents
    e = params.gradient_eps
    probe = np.array([[e, 0.0], [-e, 0.0], [0.0, e], [0.0, -e]])
    x = np.array([neutral.x, neutral.y])
    for _ in range(params.max_iter):
        c = defend_cost(x[None, :] + probe, neutral, threat, robots, params)
        grad = np.array([(c[0] - c[1]) / (2 * e), (c[2] - c[3]) / (2 * e)])
        x = x - params.step_size * grad
    return Point(float(x[0]), float(x[1]))


def support_spot(field: FieldSpec, ball: Point, me: Point, params: NubotsParams = DEFAULT_NUBOTS) -> Point:
    """``Support``: level with the ball, W/4 to the side of it the robot is on (the other side
    when that is off the field), x within the penalty areas."""
    s = scale(field, params)
    q = field.width / 4.0
    y = ball.y + q if me.y >= ball.y else ball.y - q
    if y > field.half_width:
        y = ball.y - q
    elif y < -field.half_width:
        y = ball.y + q
    lim = field.half_length - params.penalty_area_length * s
    return Point(min(max(ball.x, -lim), lim), y)


def keeper_spot(field: FieldSpec, ball: Point, params: NubotsParams = DEFAULT_NUBOTS) -> Point | None:
    """``WalkInsideBoundedBox``: None when the ball is in the box (play it), else where to stand."""
    s = scale(field, params)
    x_min = -field.half_length - params.box_back * s
    x_max = -field.half_length + params.box_front * s
    if x_min < ball.x < x_max:
        return None
    x = ball.x - params.behind_ball * s if ball.x <= 0.0 else ball.x
    return Point(min(max(x, x_min), x_max), ball.y)


class NubotsBrain(TeamBrain):
    params: NubotsParams = DEFAULT_NUBOTS

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        #: the walk-kick: walking into the ball moves it the shortest kick
        self.walk_kick = min(preset.decision.kicks)
        #: ``Attack::confirm_possession``: our side's possession as the attacker believes it, the
        #: time the other proposal has been held and when this robot last attacked
        self.in_possession = False
        self.possession_duration = 0.0
        self.last_attack = -math.inf

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p, f = self.params, self.field
        b = clamp_ball(f, ball)
        me = perception.me
        if self.goalie or is_goalie(me):
            spot = keeper_spot(f, b, p)
            if spot is None:
                return self.walk_to_kick_ball(perception, b, "keeper-attack")
            spot = on_field(spot, f.half_length, f.half_width, 0.05)
            cmd = go_to(perception, self.body, Pose(spot.x, spot.y, 0.0), (), GOALIE_WALK)
            return cmd, Annotation("G", positioning_target=spot, mode="bounded-box")
        mates = [r for r in (me, *perception.teammates) if not r.penalised]
        keep_goalie = include_goalie(f, b)
        race = [
            (r.number, r.pose.point.distance_to(b)) for r in mates if keep_goalie or not is_goalie(r)
        ]
        attacker, _ = closest(race, p.equidistant_threshold)
        if attacker == me.number:
            everyone = race + [
                (0, r.pose.point.distance_to(b)) for r in perception.opponents if not r.penalised
            ]
            holder, d = closest(everyone, p.equidistant_threshold)
            self.confirm_possession(perception.time, not (holder == 0 and d <= p.ball_threshold))
            kick = self.max_kick if in_attacking_third(f, b, p) else self.walk_kick
            if not self.in_possession:
                return self.tackle(perception, b, kick)
            return self.walk_to_kick_ball(perception, b, "attack", kick)
        back = [(r.number, r.pose.x) for r in mates if r.number != attacker and not is_goalie(r)]
        if furthest_back(back, p.equidistant_threshold) == me.number:
            opponents = np.array(
                [(r.pose.x, r.pose.y) for r in perception.opponents if not r.penalised], dtype=np.float64
            ).reshape(-1, 2)
            seen = (*perception.teammates, *perception.opponents)
            others = np.array(
                [(r.pose.x, r.pose.y) for r in seen if not r.penalised], dtype=np.float64
            ).reshape(-1, 2)
            spot = on_field(defend_spot(f, opponents, others, p), f.half_length, f.half_width, 0.05)
            return face_ball_at(perception, self.body, spot, b), Annotation(
                "P", positioning_target=spot, mode="defend"
            )
        spot = on_field(support_spot(f, b, me.pose.point, p), f.half_length, f.half_width, 0.05)
        return go_to(perception, self.body, Pose(spot.x, spot.y, 0.0)), Annotation(
            "P", positioning_target=spot, mode="support"
        )

    def confirm_possession(self, now: float, proposal: bool) -> None:
        """``Attack::confirm_possession``: the belief swaps once the other proposal has been held
        longer than ``possession_timeout`` (the time since the last attack counts in full)."""
        elapsed = now - self.last_attack
        self.last_attack = now
        if self.in_possession == proposal:
            self.possession_duration = 0.0
        else:
            self.possession_duration += elapsed
        if self.possession_duration > self.params.possession_timeout:
            self.in_possession = proposal
            self.possession_duration = 0.0  # ours: theirs keeps counting (see the module doc)

    def walk_to_kick_ball(
        self, perception: Perception, ball: Point, mode: str, kick: float | None = None
    ) -> tuple[RobotCommand, Annotation]:
        """``WalkToKickBall``: line up behind the ball towards the goal target and walk it in (or,
        ``kick`` given, kick it that far: ``KickTo`` in the attacking third)."""
        distance = self.walk_kick if kick is None else kick
        g = goal_target(self.field, self.params)
        direction = math.atan2(g.y - ball.y, g.x - ball.x)
        cmd = approach_and_kick(perception, self.body, ball, direction, distance)
        chosen = KickCandidate(ideal_target(ball, direction, distance), 1.0)
        return cmd, Annotation("K", chosen_kick=chosen, positioning_target=g, mode=mode)

    def tackle(self, perception: Perception, ball: Point, kick: float) -> tuple[RobotCommand, Annotation]:
        """``TackleBall``: the walk-kick (or the kick) turned 45 degrees towards the middle."""
        direction = tackle_direction(self.field, ball, self.params)
        cmd = approach_and_kick(perception, self.body, ball, direction, kick)
        chosen = KickCandidate(ideal_target(ball, direction, kick), 1.0)
        return cmd, Annotation("K", chosen_kick=chosen, mode="tackle")


def make_nubots(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> NubotsBrain:
    return NubotsBrain(number, preset, rng, body or BodySpec())
