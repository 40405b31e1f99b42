"""The paper's team: every robot runs the decision core on its own world model.

Each think builds a :class:`Situation` from the robot's perception (itself
and its teammates as ``own``, the opponents as ``opp``; robot number 1 or a
goalie flag marks a goalie), runs :meth:`DecisionMaker.decide` (one maker per
brain, warm-started from its previous solve) and acts on its own role:

* kicker: approach the ball and kick with the chosen angle and distance.  A
  kick chosen earlier is kept while its Q stays within ``COMMIT_Q`` of the
  best and the ball has not moved ``COMMIT_BALL`` m: otherwise the choice
  can flip between near-equal kicks as the kicker walks (it changes the
  MDP), and the kicker circles the ball without kicking;
* positioning robot: walk to its eq. 19 target, facing the ball;
* goalie: the shared goalie skill; when it comes out to clear it kicks the
  decision core's best kick (the same criterion as every other kick).

When the ball is not seen the brain decides from the last position it saw
(see :mod:`soccermdp.domain.teams.base`).  Positions more than 0.9 m off the
field are clamped (the decision core refuses more than 1 m), and a team that
sees no opponent decides against an empty opponent team.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Protocol, runtime_checkable

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.coordination import DEFAULT_PARAMS, Assignment, CoordinationParams, coordinate
from soccermdp.domain.decision import Decision, DecisionMaker
from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.roles import Role
from soccermdp.domain.sim.types import (
    GOALIE_NUMBER,
    Annotation,
    BodySpec,
    KickCandidate,
    KickCandidates,
    Perception,
    RobotCommand,
    SeenRobot,
    ValueGrid,
)
from soccermdp.domain.situation import RobotState, Situation, bad_heading, check_finite, check_roster
from soccermdp.domain.skills.goalie import keep_goal, should_clear
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import DEFAULT_APPROACH, ApproachParams, approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.bhuman import goalie_pose
from soccermdp.domain.teams.priority import formation_target
from soccermdp.domain.teams.striker import shoot
from soccermdp.errors import InputError

#: Keep the previous kick while its Q is this close to the best one.
COMMIT_Q = 0.02
#: ... and while the ball has moved less than this (m) since it was chosen.
COMMIT_BALL = 0.3
#: How far (m) off the field a perceived position may be before it is clamped.
CLAMP_MARGIN = 0.9
#: An anticipating team (``MdpVariant.anticipate``) decides for the ball's rest point above this
#: perceived speed (m/s): the realistic profile's velocity noise is 0.1 m/s an axis, so a ball at
#: rest reads faster about once in a hundred perceptions, and then stops 0.09 m off at most.
ANTICIPATE_SPEED = 0.3


def rest_point(field: FieldSpec, ball: Point, velocity: Point, deceleration: float) -> Point:
    """Where a ball rolling at ``velocity`` stops (continuous v^2 / 2a), on the field."""
    k = math.hypot(velocity.x, velocity.y) / (2.0 * deceleration)
    return clamp_ball(field, Point(ball.x + k * velocity.x, ball.y + k * velocity.y))


def _clamp(preset: Preset, x: float, y: float) -> tuple[float, float]:
    hx = preset.field.half_length + CLAMP_MARGIN
    hy = preset.field.half_width + CLAMP_MARGIN
    return min(max(x, -hx), hx), min(max(y, -hy), hy)


#: Stands in for an unseen opponent team: penalised robots count for nothing.
_NOBODY = (RobotState(-1, Pose(0.0, 0.0), penalised=True),)
_robot_state = maker(RobotState)
_value_grid = maker(ValueGrid)
#: Annotation(role, kicks, chosen_kick, opponent_kick, positioning_target, mode, value), every
#: field given (fastnew: 0.8-1.1 us instead of 1.7-2.6 us with keywords, one a think; part of
#: the glue trimmed in issue 16, see decision._constants for what it saves together)
_annotation = maker(Annotation)


def value_grid(d: Decision) -> ValueGrid:
    """The decision's ball-control value as the contract's plain grid (arrays shared, not copied)."""
    v = d.value
    return _value_grid(v.grid.xs, v.grid.ys, v.own, v.opp)


def _team(
    robots: Sequence[SeenRobot], hx: float, hy: float, key: str, xy: list[float]
) -> tuple[tuple[RobotState, ...], int]:
    """The decision core's robots, in one pass; their positions on the field appended to ``xy``.

    Clamps positions more than ``CLAMP_MARGIN`` off the field, and checks what
    :class:`Situation` checks (finite positions and headings, unique ids, at most one
    goalie), so the situation can be built :meth:`~Situation.trusted`.  Returns the
    robots and how many of them are on the field (not penalised).
    """
    out: list[RobotState] = []
    append, put = out.append, xy.append
    n0 = len(xy)
    goalies = 0
    isfinite = math.isfinite
    for r in robots:
        p = r.pose
        x, y = p.x, p.y
        if not (-hx <= x <= hx and -hy <= y <= hy and isfinite(p.theta)):  # rare
            k = len(out)
            if not (-hx <= x <= hx and -hy <= y <= hy):  # clamp; NaN is refused
                check_finite(f"{key}[{k}].pose", x, y)
                x, y = min(max(x, -hx), hx), min(max(y, -hy), hy)
                p = Pose(x, y, p.theta)
            if not isfinite(p.theta):
                raise bad_heading(f"{key}[{k}].pose")
        number = r.number
        goalie = r.goalie or number == GOALIE_NUMBER
        if goalie:
            goalies += 1
        penalised = r.penalised
        append(_robot_state(number, p, goalie, penalised, None))
        if not penalised:
            put(x)
            put(y)
    if goalies > 1 or len({r.id for r in out}) != len(out):
        check_roster(key, out)  # raises, naming the robot
    return tuple(out), (len(xy) - n0) // 2


def situation_of(perception: Perception, preset: Preset, ball: Point) -> Situation:
    """The decision core's input, from one robot's perception (own frame)."""
    f = preset.field
    hx = 0.5 * f.length + CLAMP_MARGIN
    hy = 0.5 * f.width + CLAMP_MARGIN
    xy: list[float] = []
    own, n_own = _team((perception.me, *perception.teammates), hx, hy, "own", xy)
    opp, n_opp = _team(perception.opponents, hx, hy, "opp", xy) if perception.opponents else (_NOBODY, 0)
    both = np.array(xy).reshape(n_own + n_opp, 2)  # one array, two read-only views
    both.setflags(write=False)
    own_xy, opp_xy = both[:n_own], both[n_own:]
    if not (-hx <= ball.x <= hx and -hy <= ball.y <= hy):
        check_finite("ball", ball.x, ball.y)
        ball = Point(*_clamp(preset, ball.x, ball.y))
    return Situation.trusted(f, preset.decision, ball, own, opp, preset.robot_speed, own_xy, opp_xy)


@runtime_checkable
class KickerStrategy(Protocol):
    """What the team's kicker does with a decision."""

    def act(
        self, brain: MdpBrain, perception: Perception, d: Decision, opp_kick: KickCandidate
    ) -> tuple[RobotCommand, Annotation]: ...


@runtime_checkable
class PositioningStrategy(Protocol):
    """Where a positioning robot goes; None when it has no target (it then acts as the goalie does)."""

    def act(
        self, brain: MdpBrain, perception: Perception, d: Decision, best: KickCandidate,
        opp_kick: KickCandidate,
    ) -> tuple[RobotCommand, Annotation] | None: ...


@runtime_checkable
class GuardStrategy(Protocol):
    """Where the goalie guards; None: the shared skill's arc."""

    def pose(self, field: FieldSpec, ball: Point) -> Pose | None: ...


@dataclass(frozen=True, slots=True)
class DecisionCoreKick:
    """The paper's kicking decision: the core's best kick, kept while it stays as good."""

    #: How the kicker walks up to the ball and lines the kick up (the shared skill's defaults,
    #: or ``SWIFT_APPROACH``, ``mdp-swift``'s quicker line-up).
    approach: ApproachParams = DEFAULT_APPROACH

    def act(
        self, brain: MdpBrain, perception: Perception, d: Decision, opp_kick: KickCandidate
    ) -> tuple[RobotCommand, Annotation]:
        kick = d.kicks.kick(brain._chosen(d))
        ball = d.kicks.ball
        cmd = approach_and_kick(perception, brain.body, ball, kick.angle, kick.distance, self.approach)
        chosen = KickCandidate(kick.target, kick.q)
        return cmd, _annotation("K", _candidates(d), chosen, opp_kick, None, "kick", value_grid(d))


@dataclass(frozen=True, slots=True)
class GoalCentreKick:
    """The chaser's kicking (an ablation): shoot at the goal centre with the longest kick."""

    def act(
        self, brain: MdpBrain, perception: Perception, d: Decision, opp_kick: KickCandidate
    ) -> tuple[RobotCommand, Annotation]:
        cmd, ann = shoot(perception, brain.body, brain.field, d.kicks.ball, brain.max_kick)
        return cmd, replace(ann, opponent_kick=opp_kick, mode="shoot", value=value_grid(d))


@dataclass(frozen=True, slots=True)
class Eq19Positioning:
    """The paper's positioning: walk to the robot's eq. 19 target, facing the ball."""

    def act(
        self, brain: MdpBrain, perception: Perception, d: Decision, best: KickCandidate,
        opp_kick: KickCandidate,
    ) -> tuple[RobotCommand, Annotation] | None:
        choice = d.positioning.get(perception.me.number)
        if choice is None:
            return None
        b, t = d.kicks.ball, choice.target
        cmd = go_to(perception, brain.body, Pose(t.x, t.y, math.atan2(b.y - t.y, b.x - t.x)))
        return cmd, _annotation("P", (), best, opp_kick, t, choice.mode, value_grid(d))


@dataclass(frozen=True, slots=True)
class CoordinatedPositioning:
    """Issue 14's positioning: every robot computes the team's assignment of its positioning
    robots to whole-field attack and defence targets and takes its own slot
    (:mod:`soccermdp.domain.coordination`); the brain keeps the last assignment for the
    hysteresis.  With one positioning robot it is the paper's eq. 19 (:class:`Eq19Positioning`).
    """

    params: CoordinationParams = DEFAULT_PARAMS

    def act(
        self, brain: MdpBrain, perception: Perception, d: Decision, best: KickCandidate,
        opp_kick: KickCandidate,
    ) -> tuple[RobotCommand, Annotation] | None:
        team = d.roles.positioning
        if len(team) < 2:
            brain.assignment = None
            return _EQ19.act(brain, perception, d, best, opp_kick)
        s = d.situation
        xy = np.array([(r.pose.x, r.pose.y) for r in team], dtype=np.float64)
        speeds = np.array([s.speed_of(r) for r in team], dtype=np.float64)
        weight = d.p_now if s.params.opponent_term else 1.0
        a = coordinate(
            brain.field, d.value, d.kicks, weight, [r.id for r in team], xy, speeds, s.opp_xy,
            brain.assignment, self.params,
        )
        brain.assignment = a
        slot = a.slot(perception.me.number)
        if slot is None:
            return None
        t, kind = slot
        b = d.kicks.ball
        cmd = go_to(perception, brain.body, Pose(t.x, t.y, math.atan2(b.y - t.y, b.x - t.x)))
        return cmd, Annotation("P", (), best, opp_kick, t, kind, value=value_grid(d))


@dataclass(frozen=True, slots=True)
class FormationPositioning:
    """The priority team's ball-following formation (an ablation of eq. 19)."""

    def act(
        self, brain: MdpBrain, perception: Perception, d: Decision, best: KickCandidate,
        opp_kick: KickCandidate,
    ) -> tuple[RobotCommand, Annotation] | None:
        me, b = perception.me.number, d.kicks.ball
        others = sorted(r.id for r in d.situation.own if d.roles.by_id.get(r.id) is Role.POSITIONING)
        t = formation_target(brain.field, b, others.index(me) if me in others else 0)
        cmd = go_to(perception, brain.body, Pose(t.x, t.y, math.atan2(b.y - t.y, b.x - t.x)))
        return cmd, _annotation("P", (), best, opp_kick, t, "formation", value_grid(d))


@dataclass(frozen=True, slots=True)
class ArcGuard:
    """The shared goalie skill: on the ball-to-goal-centre line, 0.35 m out."""

    def pose(self, field: FieldSpec, ball: Point) -> Pose | None:
        return None


@dataclass(frozen=True, slots=True)
class BisectorGuard:
    """B-Human's goalkeeper: on the bisector of the posts' angle at the ball, as far out as
    covers that angle with its reach (:func:`~soccermdp.domain.teams.bhuman.goalie_pose`)."""

    def pose(self, field: FieldSpec, ball: Point) -> Pose | None:
        return goalie_pose(field, ball)


@dataclass(frozen=True, slots=True)
class MdpVariant:
    """Which parts of the paper's framework the team uses (ablations switch one off).

    The behaviours are strategy objects, given to the brain when it is made.
    """

    #: Eq19Positioning(): the paper's; FormationPositioning(): the priority team's formation;
    #: CoordinatedPositioning(): one assignment of the team's positioning robots (issue 14).
    positioning: PositioningStrategy = Eq19Positioning()
    #: DecisionCoreKick(): the kicking decision; GoalCentreKick(): shoot at the goal centre.
    kicking: KickerStrategy = DecisionCoreKick()
    #: The kicker keeps its chosen kick while its Q is within this of the best one ...
    commit_q: float = COMMIT_Q
    #: ... and the ball has moved less than this (m) since it was chosen.
    commit_ball: float = COMMIT_BALL
    #: Decide with the package's learned ball-control model (docs/learning.md) instead of
    #: MODEL.md's probabilities; the MDP, eq. 19 and everything else stay the paper's.
    learned: bool = False
    #: ... and its P(GOAL) of a shot from each cell in the MDP's goal transition, instead of
    #: MODEL.md's certain goal (only with ``learned``).
    learned_shots: bool = False
    #: Where the goalie guards: ArcGuard() (the shared skill) or BisectorGuard() (B-Human's).
    goalie: GuardStrategy = ArcGuard()
    #: With three or more field players on the field: the kicker of this robot's previous
    #: decision stays kicker while within this (m) of the nearest field player's distance to
    #: the ball (0: MODEL.md's nearest robot; MODEL.md's decision only, not ``learned``).
    kicker_margin: float = 0.0
    #: Decide (roles, kicks, positioning) with the ball where it will stop rolling (v^2 / 2a at
    #: the preset's ball deceleration, on the field) once it rolls faster than
    #: ``ANTICIPATE_SPEED``; the goalie guards the ball where it is.  False: MODEL.md's ball.
    anticipate: bool = False

    def __post_init__(self) -> None:
        for key in ("commit_q", "commit_ball", "kicker_margin"):
            v = getattr(self, key)
            if not math.isfinite(v) or v < 0.0:
                raise InputError(key, f"must be a finite number >= 0, got {v!r}")
        for key, kind, known in (
            ("positioning", PositioningStrategy,
             "Eq19Positioning, FormationPositioning, CoordinatedPositioning"),
            ("kicking", KickerStrategy, "DecisionCoreKick, GoalCentreKick"),
            ("goalie", GuardStrategy, "ArcGuard, BisectorGuard"),
        ):
            v = getattr(self, key)
            if not isinstance(v, kind):
                raise InputError(key, f"must be a strategy object ({known}), got {v!r}")


#: The paper's team.
PAPER = MdpVariant()
_EQ19 = Eq19Positioning()


class MdpBrain(TeamBrain):
    def __init__(
        self,
        number: int,
        preset: Preset,
        rng: np.random.Generator,
        body: BodySpec,
        variant: MdpVariant = PAPER,
    ) -> None:
        super().__init__(number, preset, rng, body)
        self.variant = variant
        if variant.learned:
            from soccermdp.domain.learning.default import default_model

            self.maker = DecisionMaker(model=default_model(), shots=variant.learned_shots)
        else:
            self.maker = DecisionMaker()
        self._commit: tuple[int, Point] | None = None  # (kick index, ball when chosen)
        #: The team's last coordinated assignment as this robot computed it (CoordinatedPositioning).
        self.assignment: Assignment | None = None
        self._kicker: int | None = None  # the kicker of this robot's previous decision
        self.last_decision: Decision | None = None

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        on_field = clamp_ball(self.field, ball)  # the ball as the core sees it
        guard = self.variant.goalie
        if self._guarding(perception, on_field):
            act = keep_goal(
                perception, self.body, self.field, on_field, None, self.max_kick,
                guard=guard.pose(self.field, on_field),
            )
            return act.command, _annotation("G", (), None, None, act.target, "guard", None)
        me = perception.me.number
        anticipated = False
        if self.variant.anticipate:
            vel = perception.ball_velocity
            if math.hypot(vel.x, vel.y) > ANTICIPATE_SPEED:
                ball = rest_point(self.field, ball, vel, self.preset.decision.ball_deceleration)
                anticipated = True
        situation = situation_of(perception, self.preset, ball)
        if self.maker.model is None:
            v = self.variant
            coordinated = isinstance(v.positioning, CoordinatedPositioning)
            three = (coordinated or v.kicker_margin > 0.0) and _field_players(perception) >= 3
            hint = None
            if three and v.kicker_margin > 0.0 and self._kicker is not None:
                hint = (self._kicker, v.kicker_margin)
            # a coordinated team with two or more positioning robots needs no eq. 19 target
            mine = _NO_ROBOT if three and coordinated else me
            d = self.maker.decide(situation, positioning_for=mine, keep_kicker=hint)
            self._kicker = None if d.roles.kicker is None else d.roles.kicker.id
        else:  # the learned model's p_now races to where the ball will stop
            d = self.maker.decide(situation, me, perception.ball_velocity)
        self.last_decision = d
        ev = d.kicks
        b = ev.ball
        role = d.roles.by_id.get(me, Role.POSITIONING)
        best = _candidate(ev.targets, ev.q_us, ev.best)
        opp_kick = _candidate(ev.targets, ev.q_them, ev.worst)
        if role is Role.KICKER:
            return self.variant.kicking.act(self, perception, d, opp_kick)
        self._commit = None
        if role is Role.POSITIONING:
            moved = self.variant.positioning.act(self, perception, d, best, opp_kick)
            if moved is not None:
                return moved
        top = ev.best_kick
        clear = (top.angle, top.distance)
        if anticipated:  # the goalie plays the ball where it is (on_field), not where it will stop
            b = on_field
        act = keep_goal(
            perception, self.body, self.field, b, clear, self.max_kick, guard=guard.pose(self.field, b)
        )
        if act.clearing:
            return act.command, _annotation(
                "G",
                _candidates(d),
                best,
                opp_kick,
                act.target,
                "clear",
                value_grid(d),
            )
        return act.command, _annotation("G", (), best, opp_kick, act.target, "guard", value_grid(d))

    def _guarding(self, perception: Perception, ball: Point) -> bool:
        """A goalie that will not clear acts on nothing the decision core says: it skips it.

        True when this robot is the goalie, a teammate field player is on the field (so
        the core's roles would make it goalie, not kicker) and the ball is not one to
        come out for.  Saves a third of the team's solves; only the annotation differs.
        """
        me = perception.me
        if not is_goalie(me) or should_clear(self.field, me.pose.point, ball):
            return False
        return any(not (r.penalised or is_goalie(r)) for r in perception.teammates)

    def _chosen(self, d: Decision) -> int:
        """The kick to take: the best one, unless the committed one is still as good."""
        ev = d.kicks
        if self._commit is not None:
            k, at = self._commit
            v = self.variant
            if at.distance_to(ev.ball) < v.commit_ball and ev.q_us[k] >= ev.q_us[ev.best] - v.commit_q:
                return k
        self._commit = (ev.best, ev.ball)
        return ev.best


#: ``positioning_for`` no robot has: the decision computes no eq. 19 target.
_NO_ROBOT = -(2**31)


def _field_players(perception: Perception) -> int:
    """How many of the robot's team (itself included) are field players on the field."""
    return sum(1 for r in (perception.me, *perception.teammates) if not (r.penalised or is_goalie(r)))


_kick_candidate = maker(KickCandidate)
_point = maker(Point)


def _candidate(targets: np.ndarray, q: np.ndarray, k: int) -> KickCandidate:
    return _kick_candidate(_point(targets.item(k, 0), targets.item(k, 1)), q.item(k))


def _candidates(d: Decision) -> KickCandidates:
    return KickCandidates(d.kicks.targets, d.kicks.q_us)


def make_mdp(number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None) -> MdpBrain:
    return MdpBrain(number, preset, rng, body or preset.body)


@dataclass(frozen=True)
class MdpFactory:
    """A factory for an ablated or re-parametrised mdp team (what :func:`mdp_variant` returns).

    It keeps what it makes readable: ``decision`` (sorted (field, value) pairs) overrides
    fields of the preset's :class:`DecisionParams`, so ``soccermdp decide --team`` can take one
    decision as the team would (:func:`~soccermdp.domain.teams.registry.decision_overrides`).
    """

    variant: MdpVariant
    decision: tuple[tuple[str, float | bool], ...] = ()

    def __call__(
        self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
    ) -> MdpBrain:
        p = preset
        if self.decision:
            p = replace(preset, decision=replace(preset.decision, **dict(self.decision)))  # type: ignore[arg-type]
        return MdpBrain(number, p, rng, body or p.body, self.variant)


def mdp_variant(variant: MdpVariant, decision: dict[str, float | bool] | None = None) -> MdpFactory:
    """A factory for an ablated or re-parametrised mdp team.

    ``decision`` overrides fields of the preset's :class:`DecisionParams` (gamma, cell,
    opponent_term, ...): the brain decides with them, the world stays the preset's.
    """
    return MdpFactory(variant, tuple(sorted((decision or {}).items())))
