"""The compiled simulator kernels against plain Python formulas, bit for bit.

Each reference below is the kernel's arithmetic as plain Python (engine tick loop,
perception, READY rules), written with ``math`` on Python floats, the form that is
easy to read and check; the kernels must agree to the last bit (``_same`` compares
the float64 bit patterns).
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import preset
from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.engine import Engine
from soccermdp.domain.sim.noise import REALISTIC
from soccermdp.domain.sim.physics import PhysicsWorld
from soccermdp.domain.sim.spec import SimSpec, sim_spec
from soccermdp.domain.sim.state import BallState, GameState, RobotState, SimState
from soccermdp.domain.sim.tick_kernel import (
    NCOLS,
    SKIP,
    SW,
    SX,
    SY,
    TH,
    TW,
    TX,
    TY,
    VX,
    VY,
    W,
    control_tick,
    py_hypot,
    ready_status,
    seen_poses,
)
from soccermdp.domain.sim.types import STAND, Perception, RobotKey, SeenRobot, Side
from tests.strategies import any_float, small_float

SPEC = sim_spec(preset("spl2009"))


def _bits(v: float) -> int:
    return int(struct.unpack("<q", struct.pack("<d", v))[0])


def _same(a: list[float], b: list[float]) -> bool:
    """Bit-identical (so 0.0 differs from -0.0, and NaN equals NaN of the same pattern)."""
    return len(a) == len(b) and all(_bits(x) == _bits(y) for x, y in zip(a, b, strict=True))


# ---------------------------------------------------------------- hypot


@settings(max_examples=2000, deadline=None)
@given(any_float, any_float)
def test_py_hypot_is_pythons_hypot(x: float, y: float) -> None:
    assert _same([py_hypot(x, y)], [math.hypot(x, y)])


def test_py_hypot_on_many_random_pairs() -> None:
    rng = np.random.default_rng(5)
    pairs = [
        (rng.uniform(-2.0, 2.0, 20000), rng.uniform(-2.0, 2.0, 20000)),
        (rng.standard_normal(20000) * 1e-6, rng.standard_normal(20000)),
        (rng.standard_normal(20000) * 1e-310, rng.standard_normal(20000) * 1e-312),  # subnormal
    ]
    for xs, ys in pairs:
        got = [py_hypot(x, y) for x, y in zip(xs.tolist(), ys.tolist(), strict=True)]
        want = [math.hypot(x, y) for x, y in zip(xs.tolist(), ys.tolist(), strict=True)]
        assert _same(got, want)


# ---------------------------------------------------------------- the walking controller


def _control_reference(
    rob: list[list[float]],
    bodies: list[float],
    z: list[float],
    z0: int,
    walk_noise: bool,
    moving: bool,
    k: list[float],
) -> list[float]:
    """The tick loop as plain Python (the reference for ``control_tick``), on lists; returns vel."""
    n = len(rob)
    a, cw, ct, dec, acc, tacc, dt = k
    if walk_noise:
        for i in range(n):
            j = z0 + 5 * i
            rob[i][SX] = a * rob[i][SX] + cw * z[j]
            rob[i][SY] = a * rob[i][SY] + cw * z[j + 1]
            rob[i][SW] = a * rob[i][SW] + ct * z[j + 2]
    bvx, bvy = bodies[2], bodies[3]
    if bvx != 0.0 or bvy != 0.0:
        sp = math.hypot(bvx, bvy)
        if sp <= dec:
            bvx = bvy = 0.0
        else:
            f = 1.0 - dec / sp
            bvx, bvy = bvx * f, bvy * f
    vel = [0.0] * (4 * n + 4)
    vel[2 : 2 + 2 * n : 2] = bodies[6 : 4 + 4 * n : 4]
    vel[3 : 3 + 2 * n : 2] = bodies[7 : 4 + 4 * n : 4]
    ci = 2 * n + 2
    for i in range(n):
        r = rob[i]
        if r[SKIP] != 0.0:
            continue
        tx, ty, tw = (r[TX], r[TY], r[TW]) if moving else (0.0, 0.0, 0.0)
        vx, vy, w = r[VX], r[VY], r[W]
        dx, dy = tx - vx, ty - vy
        if dx != 0.0 or dy != 0.0:
            dn = math.hypot(dx, dy)
            if dn > acc:
                dx, dy = dx * acc / dn, dy * acc / dn
            vx, vy = vx + dx, vy + dy
            r[VX], r[VY] = vx, vy
        dw = tw - w
        if dw != 0.0:
            w += tacc if dw > tacc else (-tacc if dw < -tacc else dw)
            r[W] = w
        if vx == 0.0 and vy == 0.0 and w == 0.0:
            continue
        ex = vx * (1.0 + r[SX])
        ey = vy * (1.0 + r[SY])
        ew = w + r[SW]
        th = r[TH]
        c, s = math.cos(th), math.sin(th)
        vel[ci + 2 * i] = c * ex - s * ey
        vel[ci + 2 * i + 1] = s * ex + c * ey
        th += ew * dt
        if th >= math.pi:
            th -= 2.0 * math.pi
        elif th < -math.pi:
            th += 2.0 * math.pi
        r[TH] = th
    vel[0], vel[1] = bvx, bvy
    return vel


#: A robot's row: heading, velocity, slip, target (near and beyond the limits), kicking or not.
robot_row = st.tuples(
    st.floats(-math.pi, math.pi, exclude_max=True),
    *[small_float] * 6,
    st.floats(-0.25, 0.25),
    st.floats(-0.15, 0.15),
    st.floats(-1.2, 1.2),
    st.sampled_from([0.0, 0.0, 0.0, 1.0]),
)


@settings(max_examples=300, deadline=None)
@given(
    st.lists(robot_row, min_size=1, max_size=8),
    st.lists(small_float, min_size=4 * 18, max_size=4 * 18),
    st.booleans(),
    st.booleans(),
    st.integers(0, 2**32 - 1),
)
def test_control_tick_is_the_python_tick(
    rows: list[tuple[float, ...]], bodies: list[float], walk_noise: bool, moving: bool, seed: int
) -> None:
    n = len(rows)
    bodies = bodies[: 4 * (2 * n + 2)]
    z = np.random.default_rng(seed).standard_normal(5 * n * 3)
    z0 = 5 * n
    eng = Engine(SPEC, REALISTIC.actuation)
    k = eng._k.tolist()
    ref_rob = [list(r) for r in rows]
    want = _control_reference(ref_rob, bodies, z.tolist(), z0, walk_noise, moving, k)
    rob = np.array(rows, dtype=np.float64).reshape(n, NCOLS)
    vel = np.full(4 * n + 4, 7.0)
    vel[-2:] = 0.0  # the static body's entries: never written
    control_tick(rob, np.array(bodies), vel, z, z0, walk_noise, moving, eng._k)
    assert _same(vel.tolist(), want)
    assert _same(rob.ravel().tolist(), [v for r in ref_rob for v in r])


def test_control_tick_stops_a_slow_ball_and_brakes_standing_robots() -> None:
    eng = Engine(SPEC)
    dec = eng._k[3]
    rob = np.zeros((1, NCOLS))
    rob[0, VX] = 0.1
    bodies = np.zeros(16)
    bodies[2] = 0.5 * dec
    vel = np.zeros(8)
    control_tick(rob, bodies, vel, np.zeros(0), 0, False, False, eng._k)
    assert vel[0] == vel[1] == 0.0
    assert 0.0 <= rob[0, VX] < 0.1  # braking towards a stand outside READY / PLAYING


# ---------------------------------------------------------------- perception


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.tuples(small_float, small_float, st.floats(-4.0, 4.0)), min_size=1, max_size=8),
    st.integers(0, 7),
    st.sampled_from([1.0, -1.0]),
    st.integers(0, 2**32 - 1),
)
def test_seen_poses_are_the_python_formula(
    truth: list[tuple[float, float, float]], me: int, sign: float, seed: int
) -> None:
    n = len(truth)
    me = me % n
    nz = REALISTIC.perception
    z = np.random.default_rng(seed).standard_normal(3 * n + 4)
    zl = z.tolist()
    turn = 0.0 if sign > 0.0 else math.pi
    want = []
    for i, (x, y, th) in enumerate(truth):
        sxy, sth = (nz.own_xy, nz.own_theta) if i == me else (nz.robot_xy, nz.robot_theta)
        x += sxy * zl[3 * i]
        y += sxy * zl[3 * i + 1]
        th += sth * zl[3 * i + 2]
        want += [sign * x, sign * y, wrap_angle(th + turn)]
    out = np.zeros(3 * n)
    sigma = np.array([nz.own_xy, nz.own_theta, nz.robot_xy, nz.robot_theta])
    seen_poses(np.array(truth, dtype=np.float64).T.copy(), z, me, sigma, sign, out)
    assert _same(out.tolist(), want)


# ---------------------------------------------------------------- READY


def _ready_reference(
    spec: SimSpec,
    rob: np.ndarray,
    bodies: list[float],
    place: list[tuple[float, float]],
    own: list[tuple[float, float]],
) -> tuple[bool, bool]:
    """engine._all_arrived and the still-and-legal test of engine._all_settled, before compiling."""
    rs, f = spec.referee, spec.field
    arrived = all(
        math.hypot(bodies[4 + 4 * i] - px, bodies[5 + 4 * i] - py) <= rs.arrive_tolerance
        for i, (px, py) in enumerate(place)
    )
    legal = True
    for i, (pos, kicking) in enumerate(own):
        x, y = bodies[4 + 4 * i], bodies[5 + 4 * i]
        vx, vy, w = float(rob[i, VX]), float(rob[i, VY]), float(rob[i, W])
        moving = abs(vx) + abs(vy) > rs.still_speed or abs(w) > rs.still_turn
        if moving or not f.contains(x, y, -spec.body.radius):
            legal = False
        else:
            pose = Pose(x, y, 0.0) if pos > 0.0 else Pose(-x, -y, 0.0)
            legal = legal and rules.legal_kickoff_pose(spec, pose, kicking == 1.0)
    return arrived, legal


@settings(max_examples=300, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(-3.5, 3.5),  # x
            st.floats(-2.5, 2.5),  # y
            st.floats(-0.02, 0.02),  # vx
            st.floats(-0.05, 0.05),  # omega
            st.sampled_from([1.0, -1.0]),  # attacks +x
            st.sampled_from([0.0, 1.0]),  # kicks off
            st.floats(-0.1, 0.1),  # offset of the kick-off position
        ),
        min_size=1,
        max_size=8,
    )
)
def test_ready_status_is_the_python_rules(robots: list[tuple[float, ...]]) -> None:
    n = len(robots)
    rob = np.zeros((n, NCOLS))
    bodies = [0.0] * (4 * n + 8)
    place, own = [], []
    for i, (x, y, v, w, pos, kicking, off) in enumerate(robots):
        rob[i, VX], rob[i, W] = v, w
        bodies[4 + 4 * i], bodies[5 + 4 * i] = x, y
        place.append((x + off, y - off))
        own.append((pos, kicking))
    eng = Engine(SPEC)
    got = ready_status(rob, np.array(bodies), np.array(place), np.array(own), eng._ready_k)
    assert tuple(got) == _ready_reference(SPEC, rob, bodies, place, own)


# ---------------------------------------------------------------- fast constructors


@dataclass(frozen=True, slots=True)
class _Checked:
    x: float

    def __post_init__(self) -> None:  # pragma: no cover - never constructed
        raise AssertionError


@dataclass(slots=True)
class _Mutable:
    x: float


def test_maker_builds_the_same_objects() -> None:
    key = RobotKey(Side.AWAY, 3)
    pose = Pose(0.5, -0.25, 1.0)
    cases: list[tuple[type, tuple[object, ...]]] = [
        (Pose, (0.5, -0.25, 1.0)),
        (Point, (1.0, -0.0)),
        (SeenRobot, (3, pose, False, False)),
        (BallState, (0.1, 0.2, 0.3, 0.4)),
        (RobotState, (key, 1.0, 2.0, 0.5, 0.1, 0.0, 0.2, 0.0, None, 0.0, 0.1, 0.2, STAND, 0.3, 0.4)),
        (GameState, tuple(getattr(GameState(), f) for f in GameState.__dataclass_fields__)),
    ]
    for cls, args in cases:
        made: object = maker(cls)(*args)
        built: object = cls(*args)
        assert type(made) is cls
        assert made == built
        assert repr(made) == repr(built)
        assert hash(made) == hash(built)
    state = maker(SimState)(0, 0.0, GameState(), BallState(), (), ())
    assert state == SimState(0, 0.0, GameState(), BallState(), ())
    assert maker(Perception) is not None


def test_maker_refuses_classes_whose_init_does_more() -> None:
    with pytest.raises(TypeError):
        maker(_Checked)
    with pytest.raises(TypeError):
        maker(_Mutable)


# ---------------------------------------------------------------- physics buffers


def test_the_static_body_keeps_a_zero_velocity() -> None:
    """Every body pymunk's batch calls visit has its velocity entry, the static body too.

    (The velocities once lacked the static body's entries, so pymunk read two
    doubles past the end of the buffer into the walls' velocity each tick.)
    """
    world = PhysicsWorld(SPEC, 6)
    assert len(world.vel) == 2 * (len(world.space.bodies) + 1)
    world.load((0.0, 0.0, 1.0, 0.5), [(-1.0 + 0.3 * i, 0.5, 0.0, 0.0) for i in range(6)])
    for _ in range(20):
        world.vel[2 * 7 :] = 0.3  # control bodies walk (static body's entries come after them)
        world.vel[-2:] = 0.0
        world.tick()
        assert tuple(world.space.static_body.velocity) == (0.0, 0.0)
