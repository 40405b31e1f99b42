"""Field markings the skills need but :class:`FieldSpec` does not carry.

Derived from the field size so every preset gets them: the penalty area is
0.1 L deep and G + 1.6 m wide (SPL 2009: 0.6 x 3.0 m), the centre circle has
radius max(0.6 m, L / 12) (0.6 m on the 6 m field, 0.75 m on the 9 m field, as
in the SPL).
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


def centre_circle_radius(field: FieldSpec) -> float:
    return max(0.6, field.length / 12.0)


def own_goal_centre(field: FieldSpec) -> Point:
    return Point(-field.half_length, 0.0)


def opponent_goal_centre(field: FieldSpec) -> Point:
    return Point(field.half_length, 0.0)
