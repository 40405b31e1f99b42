"""A formation round the ball with greedy role assignment (after UT Austin Villa's 3D base code).

P. MacAlpine and P. Stone, "UT Austin Villa RoboCup 3D Simulation Base Code
Release", RoboCup 2016, LNAI 9776 (2017); github.com/LARG/utaustinvilla3d,
``behaviors/simplesoccer.cc`` (``getAgentRoles``, ``getSpaceForRole``,
``selectSkill``), read for this team:

* the robot of the team nearest the ball, *the goalie included*, is ON_BALL:
  it walks to the ball and kicks it towards the centre of the opponents' goal;
* if the goalie is not on the ball it keeps its spot 0.5 m in front of the
  goal centre (ours: the shared guard radius, 0.35 m, facing the ball);
* every other role is a fixed offset from the ball (on the 30 x 20 m field:
  supporter (-2, 0), mids (-1, +-2), backs (-10, +-3), wings (0, +-7),
  forwards (5, +-3)), clamped onto the field; the remaining robots take the
  remaining roles greedily, the shortest robot-to-role distance first.

Ours scales the offsets to the field (x by L / 30, y by W / 20).  With fewer
robots than roles the roles are filled in a priority order (supporter, mids,
backs, forwards, wings; the base code has eleven robots for its eleven
roles).  Kicking is the base code's: the longest kick at the goal centre.
"""

from __future__ import annotations

import math

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import Annotation, BodySpec, Perception, RobotCommand
from soccermdp.domain.skills.areas import own_goal_centre
from soccermdp.domain.skills.goalie import DEFAULT_GOALIE, GOALIE_WALK
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.squad import face_ball_at
from soccermdp.domain.teams.striker import shoot

#: Offsets (m on the 30 x 20 m field) of the roles from the ball, in the order they are filled.
ROLE_OFFSETS: tuple[tuple[str, float, float], ...] = (
    ("supporter", -2.0, 0.0),
    ("mid-left", -1.0, 2.0),
    ("mid-right", -1.0, -2.0),
    ("back-left", -10.0, 3.0),
    ("back-right", -10.0, -3.0),
    ("forward-left", 5.0, 3.0),
    ("forward-right", 5.0, -3.0),
    ("wing-left", 0.0, 7.0),
    ("wing-right", 0.0, -7.0),
)


def role_spaces(field: FieldSpec, ball: Point, count: int) -> list[tuple[str, Point]]:
    """The first ``count`` roles (the list repeats beyond nine) and their spots for ``ball``."""
    hx, hy = field.half_length, field.half_width
    b = clamp_ball(field, ball)
    sx, sy = field.length / 30.0, field.width / 20.0
    out = []
    for k in range(count):
        name, dx, dy = ROLE_OFFSETS[k % len(ROLE_OFFSETS)]
        x = min(max(b.x + dx * sx, -hx), hx)
        y = min(max(b.y + dy * sy, -hy), hy)
        out.append((name, Point(x, y)))
    return out


def greedy_roles(agents: list[tuple[int, Point]], spaces: list[tuple[str, Point]]) -> dict[int, int]:
    """simplesoccer's greedy assignment: sort every (distance, agent, role), take each if both are free.

    Returns agent number -> role index.
    """
    pairs = sorted(
        (p.distance_to(s), n, k) for n, p in agents for k, (_, s) in enumerate(spaces)
    )
    out: dict[int, int] = {}
    taken: set[int] = set()
    for _, n, k in pairs:
        if n in out or k in taken:
            continue
        out[n] = k
        taken.add(k)
    return out


class VillaBrain(TeamBrain):
    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        b = clamp_ball(self.field, ball)
        robots = sorted(
            (r.number, r.pose.point) for r in (perception.me, *perception.teammates) if not r.penalised
        )
        me = perception.me.number
        on_ball = min(robots, key=lambda np_: (np_[1].distance_to(b), np_[0]))[0]
        i_am_goalie = self.goalie or is_goalie(perception.me)
        if on_ball == me:
            cmd, ann = shoot(perception, self.body, self.field, b, self.max_kick)
            return cmd, Annotation("K", chosen_kick=ann.chosen_kick, mode="on-ball")
        goalie_numbers = {r.number for r in (perception.me, *perception.teammates) if is_goalie(r)}
        if i_am_goalie:
            g = own_goal_centre(self.field)
            spot = Point(g.x + DEFAULT_GOALIE.guard_radius, g.y)
            heading = math.atan2(b.y - spot.y, b.x - spot.x)
            cmd = go_to(perception, self.body, Pose(spot.x, spot.y, heading), (), GOALIE_WALK)
            return cmd, Annotation("G", positioning_target=spot, mode="goalie")
        agents = [(n, p) for n, p in robots if n != on_ball and n not in goalie_numbers]
        spaces = role_spaces(self.field, b, len(agents))
        roles = greedy_roles(agents, spaces)
        name, target = spaces[roles.get(me, 0)]
        cmd = face_ball_at(perception, self.body, target, b)
        return cmd, Annotation("P", positioning_target=target, mode=name)


def make_villa(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> VillaBrain:
    return VillaBrain(number, preset, rng, body or preset.body)
