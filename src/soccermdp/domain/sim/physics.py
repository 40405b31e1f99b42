"""The pymunk world: robots, ball, goal posts, nets and the border wall.

pymunk (Chipmunk) resolves every contact: robot-robot, robot-ball,
ball-post, ball-net and anything against the border wall.  What pymunk does
not model is done by the engine around it: the walking controller decides
each robot's wanted velocity every tick, rolling friction slows the ball, and
the referee teleports things.

A robot is not given its velocity directly (Chipmunk integrates positions
*before* it solves contacts, so a velocity written every tick walks robots
into each other).  Each robot is dragged by a kinematic "control body"
through a pivot joint with no position correction and a force limit, the
standard Chipmunk top-down control: the joint and the contacts are solved
together, so a robot walks at its wanted velocity when free and is stopped
or pushed when it meets something.  Robots and ball have infinite moments of inertia:
contacts never spin them, so a robot's heading is exactly the integral of its
commanded turn rate and is kept by the engine, not by pymunk.

Bodies are read and written in one batch call each per tick
(:mod:`pymunk.batch`): per-attribute access from Python costs more than the
physics step itself.
"""

from __future__ import annotations

import array
import math
from collections.abc import Sequence
from typing import Any, cast

import pymunk
import pymunk.batch as pb

from soccermdp.domain.sim.spec import SimSpec

BALL, ROBOT, POST, NET, WALL = 1, 2, 3, 4, 5

_FIELDS = pb.BodyFields.POSITION | pb.BodyFields.VELOCITY
_VEL = pb.BodyFields.VELOCITY
_LAYOUT = pb.get_body_layout(_FIELDS)
if (
    _LAYOUT[pb.BodyFields.POSITION] != (0, 2)
    or _LAYOUT[pb.BodyFields.VELOCITY] != (2, 2)
    or _LAYOUT.float_stride != 4
):  # pragma: no cover - the batch API is marked experimental upstream
    raise ImportError("unexpected pymunk.batch layout; soccermdp needs [x, y, vx, vy] records")


class PhysicsWorld:
    """One pymunk space: body 0 the ball, 1..n the robots (state order), n+1..2n their control bodies."""

    def __init__(self, spec: SimSpec, n_robots: int) -> None:
        self.spec = spec
        self.n_robots = n_robots
        self.dt = spec.dt
        self.space = space = pymunk.Space()
        space.iterations = 10
        space.collision_slop = 0.002  # metres: the pixel-scale default (0.1) lets robots overlap
        #: Robot indices (0-based, state order) that started touching the ball during the last step.
        self.touches: list[int] = []
        ball = pymunk.Body(spec.ball.mass, math.inf)
        shape = pymunk.Circle(ball, spec.ball.radius)
        shape.elasticity = 1.0  # Chipmunk multiplies elasticities: the other shape sets the value
        shape.friction = 0.0
        shape.collision_type = BALL
        space.add(ball, shape)
        self.bodies: list[pymunk.Body] = [ball]
        self.controls: list[pymunk.Body] = []
        for i in range(n_robots):
            body = pymunk.Body(spec.robot_mass, math.inf)
            shape = pymunk.Circle(body, spec.body.radius)
            shape.elasticity = spec.ball.elasticity_robot
            shape.friction = 0.0
            shape.collision_type = ROBOT
            body.position = (0.0, 10.0 + i)  # apart until loaded
            space.add(body, shape)
            self.bodies.append(body)
        for body in self.bodies[1:]:
            control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            space.add(control)
            joint = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
            joint.max_bias = 0.0  # match velocities only
            joint.max_force = spec.robot_push_force
            space.add(joint)
            self.controls.append(control)
        self._robot_of: dict[int, int] = {id(s): i for i, s in enumerate(self._robot_shapes())}
        self._add_statics()
        ids = [b.id for b in space.bodies]
        if ids != [b.id for b in self.bodies + self.controls]:  # the batch API works in native order
            raise RuntimeError("pymunk body order differs from insertion order")
        space.on_collision(BALL, ROBOT, begin=self._on_touch)
        self._buf = pb.Buffer()
        self._out = pb.Buffer()

    def _robot_shapes(self) -> list[pymunk.Shape]:
        return [next(iter(b.shapes)) for b in self.bodies[1:]]

    def _add_statics(self) -> None:
        spec, space = self.spec, self.space
        hl, hw, hg = spec.field.half_length, spec.field.half_width, 0.5 * spec.field.goal_width
        sb = space.static_body
        ex, ey = hl + spec.border, hw + spec.border
        walls = [
            ((-ex, -ey), (ex, -ey)),
            ((ex, -ey), (ex, ey)),
            ((ex, ey), (-ex, ey)),
            ((-ex, ey), (-ex, -ey)),
        ]
        for a, b in walls:
            s = pymunk.Segment(sb, a, b, 0.02)
            s.elasticity = spec.ball.elasticity_wall
            s.collision_type = WALL
            space.add(s)
        d = spec.goal_depth
        for sx in (-1.0, 1.0):
            for sy in (-1.0, 1.0):
                p = pymunk.Circle(sb, spec.post_radius, (sx * hl, sy * hg))
                p.elasticity = spec.ball.elasticity_post
                p.collision_type = POST
                space.add(p)
            net = [
                ((sx * hl, -hg), (sx * (hl + d), -hg)),
                ((sx * (hl + d), -hg), (sx * (hl + d), hg)),
                ((sx * (hl + d), hg), (sx * hl, hg)),
            ]
            for a, b in net:
                s = pymunk.Segment(sb, a, b, 0.01)
                s.elasticity = spec.ball.elasticity_net
                s.collision_type = NET
                space.add(s)

    def _on_touch(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: Any) -> None:
        for s in arbiter.shapes:
            i = self._robot_of.get(id(s))
            if i is not None:
                self.touches.append(i)

    def load(self, ball: Sequence[float], robots: Sequence[tuple[float, float, float, float]]) -> None:
        """Put the ball at (x, y, vx, vy) and the robots at their (x, y, vx, vy)."""
        b = self.bodies[0]
        b.position = (ball[0], ball[1])
        b.velocity = (ball[2], ball[3])
        for body, (x, y, vx, vy) in zip(self.bodies[1:], robots, strict=True):
            body.position = (x, y)
            body.velocity = (vx, vy)

    def place(self, index: int, x: float, y: float) -> None:
        """Teleport body ``index`` (0 ball, 1.. robots) to (x, y), at rest."""
        body = self.bodies[index]
        body.position = (x, y)
        body.velocity = (0.0, 0.0)

    def tick(self, velocities: array.array[float]) -> list[float]:
        """Set velocities (vx, vy per body: ball, robots, control bodies), step ``dt``, read back.

        The robots' entries should be their current velocities (as read back
        last time); the control bodies' entries are the wanted walking
        velocities.  Returns [x, y, vx, vy] per body in the same order.
        """
        self.touches.clear()
        buf = self._buf
        buf.set_float_buf(velocities)
        pb.set_space_bodies(self.space, _VEL, buf)
        self.space.step(self.dt)
        return self.read()

    def read(self) -> list[float]:
        out = self._out
        out.clear()
        pb.get_space_bodies(self.space, _FIELDS, out)
        return cast("list[float]", memoryview(out.float_buf()).cast("d").tolist())
