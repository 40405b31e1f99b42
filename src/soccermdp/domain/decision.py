"""One team decision from one situation: roles, the kick, every positioning target.

:class:`DecisionMaker` is the typed API for callers that decide every cycle:
it keeps the grid of its configuration and warm-starts each solve from the
previous solution (same fixed point, fewer sweeps).
"""

from __future__ import annotations

from dataclasses import dataclass

from soccermdp.domain import kernels, mdp
from soccermdp.domain.fastnew import maker
from soccermdp.domain.grid import grid_for
from soccermdp.domain.kicking import KickEvaluation, aligned, evaluate_kicks
from soccermdp.domain.mdp import BallControlValue
from soccermdp.domain.positioning import PositioningChoice, position_in_team, reach
from soccermdp.domain.roles import Roles, assign_roles
from soccermdp.domain.situation import Situation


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
    situation: Situation, start: BallControlValue | None = None, positioning_for: int | None = None
) -> Decision:
    """Solve the ball-control MDP and take every decision of MODEL.md.

    ``positioning_for``: a robot that acts on its own decision only needs its own
    positioning target; with its id, ``positioning`` holds that robot's entry alone (if it
    is a positioning robot), every other decision unchanged.
    """
    f, params = situation.field, situation.params
    grid = grid_for(f, params)
    own_xy, opp_xy = situation.own_xy, situation.opp_xy
    value = mdp.solve(grid, own_xy, opp_xy, params.gamma, start)
    kicks = evaluate_kicks(f, params, value, situation.ball, own_xy, opp_xy)
    ball = kicks.ball  # clamped onto the field
    roles = assign_roles(situation.own, ball)
    d_opp = float(kernels.nearest(opp_xy, ball.x, ball.y))
    p_now, _ = kernels.split(kernels.nearest(own_xy, ball.x, ball.y), d_opp)
    if params.align_time > 0.0 and roles.kicker is not None:  # our kicks as our kicker can take them
        at = roles.kicker.pose.point
        kicks = aligned(kicks, value, at, d_opp / situation.robot_speed, params.align_time)
    positioning: dict[int, PositioningChoice] = {}
    if roles.kicker is not None and roles.positioning:
        kicker = roles.kicker
        d_kick = kicker.pose.point.distance_to(ball)
        kicker_speed = situation.speed_of(kicker)
        row = {r.id: k for k, r in enumerate(r for r in situation.own if not r.penalised)}
        weight = float(p_now) if params.opponent_term else 1.0
        for r in roles.positioning:
            if positioning_for is not None and r.id != positioning_for:
                continue
            rho = reach(d_kick, d_opp, situation.speed_of(r), kicker_speed, params.min_reach)
            positioning[r.id] = position_in_team(f, value, kicks, own_xy, row[r.id], rho, weight, opp_xy)
    return _decision(situation, roles, value, kicks, positioning, float(p_now))


class DecisionMaker:
    """Decides cycle after cycle, warm-starting each solve from the last one."""

    def __init__(self, warm_start: bool = True) -> None:
        self.warm_start = warm_start
        self._last: BallControlValue | None = None

    def decide(self, situation: Situation, positioning_for: int | None = None) -> Decision:
        """:func:`decide`, warm-started from the previous call's value."""
        d = decide(situation, self._last if self.warm_start else None, positioning_for)
        self._last = d.value
        return d
