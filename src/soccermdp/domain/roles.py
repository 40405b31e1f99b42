"""Role assignment: goalie, kicker, positioning robots (MODEL.md, "Roles").

Each robot runs this on its own world model; with the same beliefs every
robot of the team reaches the same assignment, so nothing is negotiated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Point
from soccermdp.domain.situation import RobotState


class Role(Enum):
    GOALIE = "goalie"
    KICKER = "kicker"
    POSITIONING = "positioning"
    PENALISED = "penalised"

    @property
    def letter(self) -> str:
        """G, K, P (or X for a penalised robot), as the viewer draws them."""
        return {"goalie": "G", "kicker": "K", "positioning": "P", "penalised": "X"}[self.value]


@dataclass(frozen=True, slots=True)
class Roles:
    """Who does what; ``kicker`` is None only when no own robot is on the field."""

    by_id: dict[int, Role]
    kicker: RobotState | None
    positioning: tuple[RobotState, ...]


def assign_roles(
    own: tuple[RobotState, ...], ball: Point, keep: int | None = None, margin: float = 0.0
) -> Roles:
    """The goalie is fixed; the field player nearest the ball kicks (ties: lowest id).

    A team whose only robot on the field is its goalie lets the goalie kick.  ``keep``: the
    kicker of the previous cycle, which stays kicker while it is within ``margin`` (m) of the
    nearest field player's distance (hysteresis; the default, None, is MODEL.md's rule).
    """
    by_id: dict[int, Role] = {}
    field_players: list[RobotState] = []
    goalie: RobotState | None = None
    bx, by = ball.x, ball.y
    hypot = math.hypot
    kicker: RobotState | None = None
    best, best_id = 0.0, 0
    for r in own:
        if r.penalised:
            by_id[r.id] = Role.PENALISED
        elif r.goalie:
            by_id[r.id] = Role.GOALIE
            goalie = r
        else:
            field_players.append(r)
            p = r.pose
            d = hypot(p.x - bx, p.y - by)
            # the min of (distance, id) in one pass, as the tuples compare (no tuples built)
            if kicker is None or d < best or (d == best and r.id < best_id):
                kicker, best, best_id = r, d, r.id
    if kicker is None:
        return _roles(by_id, goalie, ())
    if keep is not None and keep != kicker.id:
        for r in field_players:
            if r.id == keep and hypot(r.pose.x - bx, r.pose.y - by) <= best + margin:
                kicker = r
                break
    by_id[kicker.id] = Role.KICKER
    positioning = tuple([r for r in field_players if r is not kicker])
    for r in positioning:
        by_id[r.id] = Role.POSITIONING
    return _roles(by_id, kicker, positioning)


#: Roles(by_id, kicker, positioning), built faster (fastnew): one a decision.
_roles = maker(Roles)
