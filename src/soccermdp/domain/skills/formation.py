"""Kick-off positions per robot number, and what to do outside PLAYING.

In READY every robot walks to its kick-off pose in the own half, facing the
opponents' goal; in INITIAL, SET and FINISHED it stands still (the rules
forbid moving).  While the opponents' kick-off is pending in PLAYING (ball
not yet touched), field players keep to their defending kick-off pose,
outside the centre circle, as the rules ask.  Poses, as fractions of the half length / half width (own
frame, +x attacks), so they scale to every preset:

=======  ==========================  =========================================
number   kick-off pose               why
=======  ==========================  =========================================
1        guard pose (goal centre +   the goalie
         0.35 m, 0)
2        (-0.3 m, 0) with kick-off,  the striker: takes the kick-off from just
         else (-(R + 0.2 m), 0)      behind the ball (inside the centre circle
                                     of radius R (the field preset's), which only the
                                     kicking team may enter), else waits
                                     outside it
3, 4     (-0.45, -+0.4)              defenders / supporters either side
5, 6     (-0.2, +-0.7)               wingers near the halfway line
7        (-0.7, 0)                   a sweeper in front of the penalty area
8 ...    (-0.6, spread along y)      anything larger than the SPL's 7
=======  ==========================  =========================================
"""

from __future__ import annotations

from functools import lru_cache

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.frame import Pose
from soccermdp.domain.sim.types import GOALIE_NUMBER, STAND, BodySpec, GamePhase, Perception, RobotCommand
from soccermdp.domain.skills.goalie import guard_point
from soccermdp.domain.skills.goto import go_to

#: Kick-off place of robots 3..7 as (x / (L/2), y / (W/2)).
_FRACTIONS: dict[int, tuple[float, float]] = {
    3: (-0.45, -0.4),
    4: (-0.45, 0.4),
    5: (-0.2, 0.7),
    6: (-0.2, -0.7),
    7: (-0.7, 0.0),
}
#: Distance (m) from the centre spot of the kicking-off striker.
KICKOFF_DISTANCE = 0.3


@lru_cache(maxsize=256)  # asked by every robot ten times a second outside PLAYING
def kickoff_pose(number: int, field: FieldSpec, our_kickoff: bool) -> Pose:
    """The legal kick-off pose of robot ``number`` (own half, facing +x)."""
    if number == GOALIE_NUMBER:
        return guard_point(field, None)
    if number == 2:
        x = -KICKOFF_DISTANCE if our_kickoff else -(field.centre_circle_radius + 0.2)
        return Pose(x, 0.0, 0.0)
    fx, fy = _FRACTIONS.get(number, (-0.6, ((number % 5) - 2) * 0.35))
    return Pose(fx * field.half_length, fy * field.half_width, 0.0)


def set_play(perception: Perception, body: BodySpec, field: FieldSpec) -> RobotCommand | None:
    """The set-play command (READY: walk to the kick-off pose; INITIAL/SET/FINISHED: stand;
    PLAYING during their kick-off: wait outside the centre circle); None when free to play."""
    phase = perception.phase
    if phase is GamePhase.PLAYING:
        if perception.their_kickoff and perception.me.number != GOALIE_NUMBER:
            return go_to(perception, body, kickoff_pose(perception.me.number, field, False))
        return None
    if phase is GamePhase.READY:
        return go_to(perception, body, kickoff_pose(perception.me.number, field, perception.our_kickoff))
    return STAND
