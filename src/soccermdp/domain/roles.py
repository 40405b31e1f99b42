"""Role assignment: goalie, kicker, positioning robots (MODEL.md, "Roles").

Each robot runs this on its own world model; with the same beliefs every
robot of the team reaches the same assignment, so nothing is negotiated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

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
    for r in own:
        if r.penalised:
            by_id[r.id] = Role.PENALISED
        elif r.goalie:
            by_id[r.id] = Role.GOALIE
            goalie = r
        else:
            field_players.append(r)
    if not field_players:
        if goalie is None:
            return Roles(by_id, None, ())
        return Roles(by_id, goalie, ())
    bx, by = ball.x, ball.y
    kicker = field_players[0]
    best = (math.hypot(kicker.pose.x - bx, kicker.pose.y - by), kicker.id)
    for r in field_players[1:]:  # the min of (distance, id): a plain loop, no key function
        key = (math.hypot(r.pose.x - bx, r.pose.y - by), r.id)
        if key < best:
            kicker, best = r, key
    if keep is not None and keep != kicker.id:
        for r in field_players:
            if r.id == keep and math.hypot(r.pose.x - bx, r.pose.y - by) <= best[0] + margin:
                kicker = r
                break
    by_id[kicker.id] = Role.KICKER
    positioning = tuple([r for r in field_players if r is not kicker])
    for r in positioning:
        by_id[r.id] = Role.POSITIONING
    return Roles(by_id, kicker, positioning)
