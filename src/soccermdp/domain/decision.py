"""One team decision from one situation: roles, the kick, every positioning target.

:class:`DecisionMaker` is the typed API for callers that decide every cycle:
it keeps the grid of its configuration and warm-starts each solve from the
previous solution (same fixed point, fewer sweeps).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from soccermdp.domain import kernels, mdp, solver
from soccermdp.domain.config import VALUE_TOLERANCE, DecisionParams, FieldSpec
from soccermdp.domain.fastnew import maker
from soccermdp.domain.grid import Grid, grid_for
from soccermdp.domain.kicking import (
    KickEvaluation,
    aligned,
    aligned_at,
    clamp_ball,
    evaluate_kicks,
    kick_evaluation,
    kick_set,
    own_box_theirs,
    realigned,
)
from soccermdp.domain.mdp import BallControlValue
from soccermdp.domain.positioning import PositioningChoice, position_in_team, reach
from soccermdp.domain.roles import Roles, assign_roles
from soccermdp.domain.situation import RobotState, Situation

if TYPE_CHECKING:
    from soccermdp.domain.frame import Point
    from soccermdp.domain.learning.model import LearnedModel


@dataclass(frozen=True, eq=False)
class Decision:
    """Everything the team decided, with the evidence for it."""

    situation: Situation
    roles: Roles
    value: BallControlValue
    kicks: KickEvaluation
    positioning: dict[int, PositioningChoice]
    #: p_own at the ball with every robot where it is now (eq. 19's weight).
    p_now: float


_decision = maker(Decision)  # Decision(...), all fields positional, built faster (fastnew)


def decide(
    situation: Situation,
    start: BallControlValue | None = None,
    positioning_for: int | None = None,
    model: LearnedModel | None = None,
    ball_velocity: Point | None = None,
    keep_kicker: tuple[int, float] | None = None,
) -> Decision:
    """Solve the ball-control MDP and take every decision of MODEL.md.

    ``positioning_for``: a robot that acts on its own decision only needs its own
    positioning target; with its id, ``positioning`` holds that robot's entry alone (if it
    is a positioning robot), every other decision unchanged.  ``model``: decide with a
    learned model's probabilities (:mod:`soccermdp.domain.learning.decision`; the ball's
    ``ball_velocity`` enters its p_now); None, the default, is MODEL.md's decision.
    ``keep_kicker``: (id, margin): the previous cycle's kicker stays kicker while within ``margin``
    m of the nearest field player (:func:`~soccermdp.domain.roles.assign_roles`; MODEL.md's
    decision only).
    """
    if model is not None:
        from soccermdp.domain.learning.decision import decide_learned

        return decide_learned(situation, model, start, positioning_for, ball_velocity)
    f, params = situation.field, situation.params
    c = _constants(f, params)
    grid = c[0]
    own_xy, opp_xy = situation.own_xy, situation.opp_xy
    theirs: float | None = None  # V(ball, 1), when the compiled solve gave it
    if not params.blocking and not params.scatter:  # the paper's kicks: one compiled call
        value, kicks, d_own, d_opp, p_now, theirs = _solve_and_kick(situation, grid, start, c)
    else:
        value = mdp.solve(grid, own_xy, opp_xy, params.gamma, start)
        own_b = opp_b = None
        if params.block_goalie_only:
            own_b, opp_b = goalie_xy(situation.own), goalie_xy(situation.opp)
        kicks = evaluate_kicks(f, params, value, situation.ball, own_xy, opp_xy, own_b, opp_b)
        z = kicks.ball
        d_own, d_opp = kernels.nearest(own_xy, z.x, z.y), kernels.nearest(opp_xy, z.x, z.y)
        p_now, _ = kernels.split(d_own, d_opp)
    ball = kicks.ball  # clamped onto the field
    roles = assign_roles(situation.own, ball, *(keep_kicker or (None, 0.0)))
    kicker = roles.kicker
    if params.align_at_target and kicker is not None:  # lining up at the target (first: the box
        kicks = realigned(  # and the kicker's own lining up below apply to what it gives)
            kicks, value, own_xy, opp_xy, receivers(situation.own, kicker, ball), params.align_time,
            situation.robot_speed,
        )
    if params.own_box_theirs:  # passes to our goalie are theirs (before lining up is priced)
        kicks = own_box_theirs(kicks, value, f)
    if params.align_time > 0.0 and kicker is not None:  # our kicks as our kicker can take them
        t_opp = d_opp / situation.robot_speed
        if theirs is None:
            kicks = aligned(kicks, value, kicker.pose.point, t_opp, params.align_time)
        elif math.isfinite(t_opp):  # else nobody races (aligned's own test)
            kicks = aligned_at(kicks, theirs, kicker.pose, t_opp, params.align_time)
    positioning: dict[int, PositioningChoice] = {}
    if kicker is not None and roles.positioning:
        kp = kicker.pose
        d_kick = math.hypot(kp.x - ball.x, kp.y - ball.y)  # Point.distance_to
        kicker_speed = situation.speed_of(kicker)
        weight = float(p_now) if params.opponent_term else 1.0
        for r in roles.positioning:
            if positioning_for is not None and r.id != positioning_for:
                continue
            rho = reach(d_kick, d_opp, situation.speed_of(r), kicker_speed, params.min_reach)
            positioning[r.id] = position_in_team(
                f, value, kicks, own_xy, _row(situation.own, r.id), rho, weight, opp_xy,
                params.support_when_flat,
            )
    return _decision(situation, roles, value, kicks, positioning, float(p_now))


def _row(own: tuple[RobotState, ...], robot: int) -> int:
    """The row of ``own_xy`` (the own robots not penalised, in order) that holds ``robot``."""
    k = 0
    for r in own:
        if r.id == robot:
            return k
        if not r.penalised:
            k += 1
    raise ValueError(robot)  # pragma: no cover - positioning robots are in own


def receivers(own: tuple[RobotState, ...], kicker: RobotState, ball: Point) -> np.ndarray:
    """Who of ours can take a kick on: the field players (the goalie guards), ``kicker`` at
    ``ball``, which it follows; just ``ball`` when the kicker is the goalie (alone on the field)."""
    rows = [
        (ball.x, ball.y) if r.id == kicker.id else (r.pose.x, r.pose.y)
        for r in own
        if not r.penalised and (not r.goalie or r.id == kicker.id)
    ]
    return np.array(rows, dtype=np.float64).reshape(len(rows), 2)


def goalie_xy(team: tuple[RobotState, ...]) -> np.ndarray:
    """The (x, y) of the team's goalie on the field, as a (0 or 1) x 2 array."""
    rows = [(r.pose.x, r.pose.y) for r in team if r.goalie and not r.penalised]
    return np.array(rows, dtype=np.float64).reshape(len(rows), 2)


#: A decision's constants: the grid, the kick set and the solver's sweeps (packed bundles).
_Constants = tuple[Grid, tuple[np.ndarray, np.ndarray], tuple[Any, ...]]
#: id(params) -> (params, field, constants), for the identity check before use.
_CONSTANTS: dict[int, tuple[DecisionParams, FieldSpec, _Constants]] = {}


def _constants(f: FieldSpec, params: DecisionParams) -> _Constants:
    """``grid_for``, ``kick_set`` and ``mdp.sweeps`` of (``f``, ``params``), looked up by identity.

    Those three caches hash the field and the parameters (frozen dataclasses of a dozen and
    two dozen fields, hashed afresh on every call) once per decision; a brain decides with
    the same two objects think after think (an ``mdp_variant`` robot with its own equal
    copy of the parameters).  The objects are those ``grid_for`` returns while its cache
    holds them (64 grids: the warm start's ``start.grid is grid`` holds as before).
    1.5 us a decision saved; kept as part of the think's glue trimmed in issue 16 (with the
    fastnew annotations of the mdp team and the leaner ``situation_of``): together 1.085x on
    the mdp-aligned PLAYING think at 3 v 3 and 1.04x at 7 v 7 (paired runs, 2026-12-21).
    """
    hit = _CONSTANTS.get(id(params))
    if hit is not None and hit[0] is params and hit[1] is f:
        return hit[2]
    c = (grid_for(f, params), kick_set(params), mdp.sweeps(params.gamma, VALUE_TOLERANCE))
    if len(_CONSTANTS) >= 256:  # brains come and go (tournaments): keep it small
        _CONSTANTS.clear()
    _CONSTANTS[id(params)] = (params, f, c)  # holding params keeps its id from being reused
    return c


def _solve_and_kick(
    situation: Situation, grid: Grid, start: BallControlValue | None, c: _Constants | None = None
) -> tuple[BallControlValue, KickEvaluation, float, float, float, float]:
    """``mdp.solve``, ``evaluate_kicks``, both teams' distances to the ball, p_own there and
    V(ball, 1), in one compiled call (:func:`soccermdp.domain.solver.solve_and_kick`): the
    same numbers as the separate steps, with less call overhead (tests/domain/test_decision.py)."""
    params = situation.params
    z = clamp_ball(situation.field, situation.ball)
    if c is None:
        c = _constants(situation.field, params)
    _, kicks, sweeps = c
    work = mdp.start_arrays(grid, start)
    (done, passes, residual, targets, q_us, q_them, outcomes, best, worst, d_own, d_opp, p_now, theirs) = (
        solver.solve_and_kick(
            situation.own_xy, situation.opp_xy, grid.arrays, sweeps, work, z.x, z.y, kicks,
        )
    )
    value = mdp.value_of(grid, *work, done, residual, passes)
    angles, dists = kicks
    evaluation = kick_evaluation(z, angles, dists, targets, q_us, q_them, outcomes, best, worst)
    return value, evaluation, d_own, d_opp, p_now, theirs


class DecisionMaker:
    """Decides cycle after cycle, warm-starting each solve from the last one."""

    def __init__(
        self, warm_start: bool = True, model: LearnedModel | None = None, shots: bool = False
    ) -> None:
        self.warm_start = warm_start
        self.model = model
        #: With a model: its P(GOAL) of shots in the MDP's goal transition too.
        self.shots = shots
        self._last: BallControlValue | None = None

    def decide(
        self, situation: Situation, positioning_for: int | None = None, ball_velocity: Point | None = None,
        keep_kicker: tuple[int, float] | None = None,
    ) -> Decision:
        """:func:`decide` (with this maker's model), warm-started from the previous call's value;
        ``keep_kicker``: the kicker's hysteresis (MODEL.md's decision only)."""
        start = self._last if self.warm_start else None
        if self.model is None:
            d = decide(situation, start, positioning_for, keep_kicker=keep_kicker)
        elif self.shots:
            from soccermdp.domain.learning.decision import decide_learned

            d = decide_learned(situation, self.model, start, positioning_for, ball_velocity, shots=True)
        else:
            d = decide(situation, start, positioning_for, self.model, ball_velocity)
        self._last = d.value
        return d
