"""The go-to skill gives the very commands of its reference implementation (issue 16).

``reference_go_to`` is the skill as it was before the speed change of issue 16: every
disc (the other robots, then the obstacles) collected as a tuple first, then one loop over
them.  The skill now skips the far robots inline; the commands must stay bit for bit the
same (every seeded match log depends on them).
"""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim.types import STAND, BodySpec, GamePhase, Perception, RobotCommand, SeenRobot
from soccermdp.domain.skills.goto import DEFAULT_GOTO, GoToParams, Obstacle, go_to
from soccermdp.domain.skills.motion import heading_error, limited, to_body

SPEC = BodySpec()


def _discs(
    perception: Perception, body: BodySpec, obstacles: tuple[Obstacle, ...], influence: float
) -> list[tuple[float, float, float, float]]:
    out = [
        (r.pose.x, r.pose.y, body.radius, influence)
        for group in (perception.teammates, perception.opponents)
        for r in group
        if not r.penalised
    ]
    out.extend(
        (o.centre.x, o.centre.y, o.radius, influence if o.influence is None else o.influence)
        for o in obstacles
    )
    return out


def reference_go_to(
    perception: Perception,
    body: BodySpec,
    target: Pose,
    obstacles: tuple[Obstacle, ...] = (),
    params: GoToParams = DEFAULT_GOTO,
) -> RobotCommand:
    me = perception.me.pose
    dx, dy = target.x - me.x, target.y - me.y
    dist = math.hypot(dx, dy)
    if dist <= params.position_tolerance and abs(heading_error(me, target.theta)) <= params.heading_tolerance:
        return STAND
    vmax = body.max_forward
    if dist > 0.0:
        speed = min(vmax, params.gain * dist)
        wx, wy = dx / dist * speed, dy / dist * speed
        ux, uy = dx / dist, dy / dist
    else:
        wx = wy = ux = uy = 0.0
    for cx, cy, r, reach in _discs(perception, body, obstacles, params.influence):
        ox, oy = me.x - cx, me.y - cy
        d = math.hypot(ox, oy)
        gap = d - body.radius - r
        if gap >= reach or d == 0.0:
            continue
        ox, oy = ox / d, oy / d
        ahead = -(ox * ux + oy * uy)
        if gap > 0.02 and (ahead <= -0.2 or dist < d - r):
            continue
        s = ((reach - max(gap, 0.0)) / reach) ** 2 * vmax
        wx += params.repulsion * s * ox
        wy += params.repulsion * s * oy
        tx, ty = -oy, ox
        if tx * ux + ty * uy < 0.0:
            tx, ty = -tx, -ty
        k = params.deflection * s * max(ahead, 0.0)
        wx += k * tx
        wy += k * ty
    n = math.hypot(wx, wy)
    if n > vmax:
        wx, wy = wx / n * vmax, wy / n * vmax
    w = min(max((dist - params.face_distance) / params.face_distance, 0.0), 1.0)
    if dist > 0.0:
        heading = wrap_angle(target.theta + w * wrap_angle(math.atan2(dy, dx) - target.theta))
    else:
        heading = target.theta
    omega = params.turn_gain * heading_error(me, heading)
    bx, by = to_body(me, wx, wy)
    return limited(body, bx, by, omega)


near = st.floats(-1.0, 1.0)
heading = st.floats(-math.pi, math.pi)
robot = st.tuples(near, near, heading, st.booleans())


@settings(max_examples=400, deadline=None)
@given(
    me=st.tuples(near, near, heading),
    target=st.tuples(near, near, heading),
    mates=st.lists(robot, max_size=6),
    opps=st.lists(robot, max_size=7),
    discs=st.lists(st.tuples(near, near, st.floats(0.0, 0.2), st.none() | st.floats(0.01, 0.5)), max_size=2),
    on_top=st.booleans(),
)
def test_go_to_gives_the_reference_command(
    me: tuple[float, float, float],
    target: tuple[float, float, float],
    mates: list[tuple[float, float, float, bool]],
    opps: list[tuple[float, float, float, bool]],
    discs: list[tuple[float, float, float, float | None]],
    on_top: bool,
) -> None:
    if on_top and mates:  # a robot exactly on ours (d == 0) and one touching it
        mates[0] = (me[0], me[1], 0.0, False)
    seen = [SeenRobot(k + 2, Pose(x, y, t), penalised=pen) for k, (x, y, t, pen) in enumerate(mates)]
    them = [SeenRobot(k + 1, Pose(x, y, t), penalised=pen) for k, (x, y, t, pen) in enumerate(opps)]
    p = Perception(
        0.0, GamePhase.PLAYING, SeenRobot(1, Pose(*me)), tuple(seen), tuple(them), Point(0.0, 0.0),
        Point(0.0, 0.0), False,
    )
    obstacles = tuple(Obstacle(Point(x, y), r, i) for x, y, r, i in discs)
    goal = Pose(*target)
    for params in (DEFAULT_GOTO, GoToParams(influence=0.6, repulsion=2.0, deflection=0.5)):
        assert go_to(p, SPEC, goal, obstacles, params) == reference_go_to(p, SPEC, goal, obstacles, params)
