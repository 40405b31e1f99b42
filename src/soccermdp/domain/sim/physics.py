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
(:mod:`pymunk.batch`'s Chipmunk iterators): per-attribute access from Python
costs more than the physics step itself.  The buffers are numpy arrays that
live as long as the world, so the engine's compiled controller reads
``out`` and writes ``vel`` in place; ``out`` holds pymunk's bodies as
read back after the last step, or as loaded or teleported since.  The batch
calls visit the space's static body too (last): its velocity entry is kept
at zero (it enters every contact with a wall, post or net).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pymunk
import pymunk.batch as pb
from pymunk._chipmunk_cffi import ffi, lib

from soccermdp.domain.sim.spec import SimSpec

BALL, ROBOT, POST, NET, WALL = 1, 2, 3, 4, 5

_FIELDS = pb.BodyFields.POSITION | pb.BodyFields.VELOCITY
_VEL = pb.BodyFields.VELOCITY
_LAYOUT = pb.get_body_layout(_FIELDS)
_each_body = lib.cpSpaceEachBody
_step = lib.cpSpaceStep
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
        # The batch calls visit every body in Chipmunk's order, the space's static body last
        # (it has a velocity too, which enters every contact with a wall, post or net).
        ids = pb.Buffer()
        pb.get_space_bodies(space, pb.BodyFields.BODY_ID, ids)
        order = [b.id for b in self.bodies + self.controls] + [space.static_body.id]
        if np.frombuffer(ids.int_buf(), dtype=np.uintp).tolist() != order:
            raise RuntimeError("pymunk body order differs from insertion order")
        space.on_collision(BALL, ROBOT, begin=self._on_touch)
        # pb.set_space_bodies and pb.get_space_bodies with their per-call setup (a fresh
        # pmBatchedData, a cffi view of the input) done once: the two C calls remain.
        nb = len(order)
        #: Written before each step: [vx, vy] per body (ball, robots, control bodies, the
        #: static body).  The static body's entries stay 0.0.
        self.vel = np.zeros(2 * nb)
        self._vin = pb.Buffer()
        self._vin.set_float_buf(self.vel)  # pymunk reads the numpy array itself
        self._vout = pb.Buffer()
        self._set = self._batch(_VEL, self._vin)
        self._get = self._batch(_FIELDS, self._vout)
        self._set_fn = ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched")
        self._get_fn = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
        self._cspace = space._space
        self._vin_arr = self._vin._float_arr
        self._vout_arr = self._vout._float_arr
        self._read()  # grows pymunk's output array to its final size (it only grows when full)
        out = self._vout_arr.arr
        self._read()
        if self._vout_arr.arr != out or self._vout_arr.num != 4 * nb:  # pragma: no cover
            raise RuntimeError("pymunk's batch output array moved; soccermdp needs it fixed")
        #: Read after each step: [x, y, vx, vy] per body, in the order of ``vel``.
        self.out = np.frombuffer(ffi.buffer(out, 8 * 4 * nb), dtype=np.float64)

    @staticmethod
    def _batch(fields: pb.BodyFields, buf: pb.Buffer) -> Any:
        data = ffi.new("pmBatchedData *")
        data.fields = fields.value
        data.floatArray = buf._float_arr
        data.intArray = buf._int_arr
        return data

    def _read(self) -> None:
        self._vout_arr.num = 0
        _each_body(self._cspace, self._get_fn, self._get)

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
        self._read()
        # the values as given (pymunk turns a position of -0.0 into 0.0)
        self.out[: 4 + 4 * len(robots)] = [*ball, *(v for r in robots for v in r)]

    def place(self, index: int, x: float, y: float) -> None:
        """Teleport body ``index`` (0 ball, 1.. robots) to (x, y), at rest."""
        body = self.bodies[index]
        body.position = (x, y)
        body.velocity = (0.0, 0.0)
        self.out[4 * index : 4 * index + 4] = (x, y, 0.0, 0.0)  # as given, like load

    def tick(self) -> None:
        """Set ``vel`` (vx, vy per body: ball, robots, control bodies), step ``dt``, read ``out``.

        The robots' entries should be their current velocities (as read back
        last time); the control bodies' entries are the wanted walking
        velocities.  ``out`` then holds [x, y, vx, vy] per body in the same order.

        ``cpSpaceStep`` is called directly: ``pymunk.Space.step`` adds only
        checks of newly added bodies and deferred additions, removals and
        post-step callbacks, none of which this world has after construction.
        """
        self.touches.clear()
        space = self._cspace
        self._vin_arr.num = 0  # the set iterator consumes the array from the start
        _each_body(space, self._set_fn, self._set)
        _step(space, self.dt)
        self._vout_arr.num = 0  # the get iterator appends
        _each_body(space, self._get_fn, self._get)
