"""Field areas the skills use.

The penalty area is derived from the field size so every preset gets one: 0.1 L
deep and G + 1.6 m wide (SPL 2009: 0.6 x 3.0 m).  The centre circle is the field
preset's (:attr:`FieldSpec.centre_circle_radius`), the one the referee applies.
"""

from __future__ import annotations

from dataclasses import dataclass

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.frame import Point


@dataclass(frozen=True, slots=True)
class PenaltyArea:
    """The own penalty area: x from the goal line to ``front``, |y| <= half_width."""

    goal_line: float
    front: float
    half_width: float

    def contains(self, p: Point) -> bool:
        return self.goal_line <= p.x <= self.front and abs(p.y) <= self.half_width


def own_penalty_area(field: FieldSpec) -> PenaltyArea:
    hx = field.half_length
    return PenaltyArea(-hx, -hx + 0.1 * field.length, min(field.half_width, 0.5 * field.goal_width + 0.8))


def own_goal_centre(field: FieldSpec) -> Point:
    return Point(-field.half_length, 0.0)


def opponent_goal_centre(field: FieldSpec) -> Point:
    return Point(field.half_length, 0.0)
