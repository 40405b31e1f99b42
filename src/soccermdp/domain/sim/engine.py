"""The simulator's step: (state, commands, rng) -> next state, at the physics rate.

Purity and speed.  :class:`SimState` is frozen and fully describes the
match, and ``step`` never touches its input.  Building a pymunk space costs
more than a hundred physics steps, so the engine keeps a private space, and
the mutable working copy of the state the tick loop runs on, *keyed to the
state it produced last*: stepping exactly that state object continues the
cached space and copy (every value in them equals the state's); stepping any
other state (an older one, one from a scenario, one from another engine)
rebuilds a fresh space and copy from the state.
The only thing a rebuilt space lacks is Chipmunk's contact warm-starting
cache (accumulated impulses of contacts that persist from the previous
step), so re-stepping an old state while robots are pushing each other can
differ from the first time in the last bits; a fresh state (no contacts yet,
e.g. every scenario and every match start) is always bit-exact, and one seed
with one call sequence always gives bit-identical results.

``advance(state, commands, rng, ticks)`` is ``step`` applied ``ticks`` times
with the same held commands, without materialising the intermediate states
(bit-identical to the loop of ``step``; events of all ticks are collected in
the returned state).  The match runner uses it between decisions.

The per-tick arithmetic (walking noise, ball friction, the walking
controller; READY's end conditions) is compiled
(:mod:`~soccermdp.domain.sim.tick_kernel`, bit-identical to the plain Python
formulas ``tests/domain/sim/test_tick_kernel.py`` holds it to); kicks, the
referee's decisions and events stay here.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Mapping
from dataclasses import dataclass, fields
from operator import attrgetter

import numpy as np

from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Pose, mirror_pose
from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.noise import ActuationNoise
from soccermdp.domain.sim.physics import PhysicsWorld
from soccermdp.domain.sim.rolling import kick_speed
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import BallState, Event, GameState, RobotState, SimState, attacks_positive_x
from soccermdp.domain.sim.tick_kernel import NCOLS, SKIP, TH, TW, TX, VX, W, control_tick, ready_status
from soccermdp.domain.sim.tick_kernel import NOISE_PER_ROBOT as _NOISE_PER_ROBOT
from soccermdp.domain.sim.types import GamePhase, KickCommand, RobotCommand, RobotKey, Side

_EPS = 1e-9
_GAME_FIELDS = tuple(f.name for f in fields(GameState))
_game_fields = attrgetter(*_GAME_FIELDS)  # a GameState's (or a _Game's) fields as a tuple
# the state constructors, all fields positional (see fastnew: the same objects, built faster)
_game_state = maker(GameState)
_robot_state = maker(RobotState)
_ball_state = maker(BallState)
_sim_state = maker(SimState)
_NO_NOISE = np.zeros(0)


def clip_walk(spec: SimSpec, cmd: RobotCommand) -> tuple[float, float, float]:
    """The body's walking limits applied to a command: speed ellipse, turn rate."""
    b = spec.body
    vx, vy = cmd.vx, cmd.vy
    if not (math.isfinite(vx) and math.isfinite(vy) and math.isfinite(cmd.omega)):
        return 0.0, 0.0, 0.0
    ax = b.max_forward if vx >= 0.0 else b.max_backward
    k = math.hypot(vx / ax, vy / b.max_sideways)
    if k > 1.0:
        vx, vy = vx / k, vy / k
    return vx, vy, min(max(cmd.omega, -b.max_turn), b.max_turn)


def to_world_pose(pose: Pose, attacks_positive: bool) -> Pose:
    """A pose in a team's own frame expressed in the world frame."""
    return pose if attacks_positive else mirror_pose(pose)


@dataclass(slots=True)
class _Game:
    """Mutable twin of :class:`GameState` (same fields)."""

    phase: GamePhase
    half: int
    phase_start: float
    clock: float
    half_duration: float
    score_home: int
    score_away: int
    kickoff: Side
    first_kickoff: Side
    kickoff_pending: bool
    last_touch: Side | None
    last_touch_number: int | None
    stuck_x: float
    stuck_y: float
    stuck_since: float
    settled_since: float

    def freeze(self) -> GameState:
        return _game_state(*_game_fields(self))


if tuple(f.name for f in fields(_Game)) != _GAME_FIELDS:  # pragma: no cover
    raise ImportError("_Game and GameState must have the same fields in the same order")


class _Work:
    """The mutable copy of a state the tick loop works on (private to the engine).

    Positions and world velocities of ball and robots are not copied: they are
    the physics world's ``out`` array (``[x, y, vx, vy]`` per body, the ball
    first).  ``rob`` holds the rest of each robot's continuous state (columns:
    :mod:`~soccermdp.domain.sim.tick_kernel`).  Like the physics world, a work
    copy is kept for the state it produced last, and stepping that state
    continues it (every value in it equals the state's).
    """

    __slots__ = ("events", "g", "keys", "kick", "kick_ticks", "kicky", "out", "rob", "tick", "time")

    def __init__(self, state: SimState, spec: SimSpec, out: np.ndarray) -> None:
        self.tick = state.tick
        self.time = state.time
        g = state.game
        self.g = _Game(*_game_fields(g))
        self.out = out
        rs = state.robots
        self.keys = [r.key for r in rs]
        #: One row per robot: theta, vx, vy, omega, slip_x, slip_y, slip_w, target (3), kicking.
        rows = [(r.theta, r.vx, r.vy, r.omega, r.slip_x, r.slip_y, r.slip_w, 0.0, 0.0, 0.0, 0.0) for r in rs]
        self.rob = np.array(rows, dtype=np.float64).reshape(len(rs), NCOLS)
        self.kick_ticks = [round(r.kick_left * spec.physics_hz) for r in rs]
        self.kick: list[KickCommand | None] = [r.kick for r in rs]
        #: Some robot is kicking or commanded to kick: the tick runs the kick logic.
        self.kicky = False
        self.events: list[Event] = []

    def ball(self) -> tuple[float, float]:
        """The ball's position (Python floats)."""
        return self.out.item(0), self.out.item(1)

    def xy(self, i: int) -> tuple[float, float]:
        """Robot ``i``'s position (Python floats)."""
        return self.out.item(4 + 4 * i), self.out.item(5 + 4 * i)


class Engine:
    """Steps matches of one :class:`SimSpec` with one actuation-noise model."""

    def __init__(self, spec: SimSpec, actuation: ActuationNoise | None = None) -> None:
        self.spec = spec
        self.actuation = actuation if actuation is not None else ActuationNoise()
        self._world: PhysicsWorld | None = None
        self._last: SimState | None = None
        self._wk: _Work | None = None  # the work copy of _last
        self._held: list[RobotCommand] = []  # the commands of _targets and _kick_cmd
        self._targets = np.zeros((0, 3))
        self._kick_cmd = False
        self._kick_ticks = max(1, round(spec.body.kick_duration * spec.physics_hz))
        self._strike_at = self._kick_ticks - max(1, round(spec.kick_strike * self._kick_ticks))
        self._speeds: dict[float, float] = {}
        self._kickoff_cache: dict[tuple[int, Side, RobotKey], Pose] = {}
        self._ready_cache: dict[tuple[int, Side], tuple[list[RobotKey], np.ndarray, np.ndarray]] = {}
        self._dt = spec.dt
        self._dec = spec.ball.deceleration * spec.dt
        self._acc = spec.body.max_accel * spec.dt
        self._tacc = spec.body.max_turn_accel * spec.dt
        self._ou_a = math.exp(-spec.dt / self.actuation.walk_correlation)
        self._ou_c = math.sqrt(1.0 - self._ou_a**2)
        act = self.actuation
        #: control_tick's constants (see its docstring).
        cw, ct = self._ou_c * act.walk, self._ou_c * act.turn
        self._k = np.array([self._ou_a, cw, ct, self._dec, self._acc, self._tacc, self._dt])
        # per-tick referee constants (the same floats the rules compute)
        f, r = spec.field, spec.ball.radius
        self._in_x = f.half_length + r
        self._in_y = f.half_width + r
        rs = spec.referee
        #: ready_status's constants (see its docstring; inside: FieldSpec.contains with margin -radius).
        inside = (f.half_length + -spec.body.radius, f.half_width + -spec.body.radius)
        still = (rs.still_speed, rs.still_turn)
        field = (f.half_length, f.half_width, f.centre_circle_radius)
        self._ready_k = np.array([rs.arrive_tolerance, *still, *inside, *field])
        self._stuck_r2 = rs.stuck_radius**2
        self._stuck_t = rs.stuck_time - _EPS
        self._free_t = rs.kickoff_free_time - _EPS

    # ------------------------------------------------------------------ API
    def step(
        self, state: SimState, commands: Mapping[RobotKey, RobotCommand] | None, rng: np.random.Generator
    ) -> SimState:
        """The state one physics tick later; ``commands`` replace the held ones (missing keys: keep)."""
        return self.advance(state, commands, rng, 1)

    def advance(
        self,
        state: SimState,
        commands: Mapping[RobotKey, RobotCommand] | list[RobotCommand] | None,
        rng: np.random.Generator,
        ticks: int,
    ) -> SimState:
        """``step`` applied ``ticks`` times with the same commands (see the module docstring).

        ``commands`` may also be a list of one command per robot in the state's order (what the
        environments, ``soccermdp.envs``, pass: no key lookups).
        """
        if ticks < 1:
            raise ValueError("ticks must be >= 1")
        reuse = self._wk is not None and state is self._last
        world = self._world_for(state)
        self._last = None  # until this call returns: an exception leaves nothing to continue
        wk = self._wk if reuse and self._wk is not None else _Work(state, self.spec, world.out)
        self._wk = None
        wk.events = []
        robots = state.robots
        keys = wk.keys
        if commands is None:
            cmds = [r.command for r in robots]
        elif type(commands) is dict and len(commands) == len(keys) and all(map(operator.is_, commands, keys)):
            cmds = list(commands.values())  # what the lookups below give, without hashing the keys
        elif isinstance(commands, list):
            if len(commands) != len(keys):
                raise ValueError(f"{len(commands)} commands for {len(keys)} robots")
            cmds = list(commands)
        else:
            cmds = [commands.get(r.key, r.command) for r in robots]
        if not (len(cmds) == len(self._held) and all(map(operator.is_, cmds, self._held))):
            # the clipped walking targets, recomputed only when a command object changes
            self._held = cmds
            self._targets = np.array([clip_walk(self.spec, c) for c in cmds], dtype=np.float64)
            self._kick_cmd = any(c.kick is not None for c in cmds)
        rob = wk.rob
        rob[:, TX : TW + 1] = self._targets.reshape(len(cmds), 3)
        rob[:, SKIP] = 0.0
        n = len(keys)
        if state.game.phase is not GamePhase.FINISHED:
            # Noise for all ticks in one draw: the stream is sequential, so this equals
            # ``ticks`` draws of _NOISE_PER_ROBOT * n values (step and advance agree).
            noisy = self.actuation.noisy
            z = rng.standard_normal(ticks * _NOISE_PER_ROBOT * n) if noisy else None
            self._ticks(wk, world, cmds, z, ticks)
        out = self._materialise(wk, keys, cmds)
        self._last, self._wk = out, wk
        return out

    def arrays(self, state: SimState) -> tuple[np.ndarray, np.ndarray, list[int]] | None:
        """The arrays ``state`` was made from, if it is the state ``step``/``advance`` returned last.

        ``(bodies, rob, kick_ticks)``: x, y, vx, vy (world frame) of the ball, then of each robot
        (``bodies`` of :mod:`~soccermdp.domain.sim.tick_kernel`, longer than that); one row per
        robot of ``rob`` (its columns, the heading first); each robot's physics ticks left of its
        kick.  Every value equals the state's (``kick_left`` is ``kick_ticks * dt``).  For reading
        only, and only until the engine steps again: the environments (``soccermdp.envs``) build
        their observations from them.  None for any other state.
        """
        wk = self._wk
        if wk is None or state is not self._last:
            return None
        return wk.out, wk.rob, wk.kick_ticks

    def kick_speed(self, distance: float) -> float:
        """The strike speed for an ideal roll of ``distance`` m (cached per distance)."""
        v = self._speeds.get(distance)
        if v is None:
            v = kick_speed(distance, self.spec.ball.deceleration, self.spec.dt)
            if len(self._speeds) < 4096:
                self._speeds[distance] = v
        return v

    # ------------------------------------------------------------ internals
    def _world_for(self, state: SimState) -> PhysicsWorld:
        if self._world is not None and state is self._last:
            return self._world
        world = PhysicsWorld(self.spec, len(state.robots))
        b = state.ball
        world.load((b.x, b.y, b.vx, b.vy), [(r.x, r.y, r.wvx, r.wvy) for r in state.robots])
        self._world = world
        return world

    def _materialise(self, wk: _Work, keys: list[RobotKey], cmds: list[RobotCommand]) -> SimState:
        dt = self.spec.dt
        n = len(keys)
        b = wk.out[:4].tolist()  # ball; robots: [x, y, wvx, wvy] each
        p = wk.out[4 : 4 + 4 * n].tolist()
        rob = wk.rob.tolist()
        robots = tuple(
            _robot_state(
                keys[i],
                p[4 * i],
                p[4 * i + 1],
                th,
                vx,
                vy,
                w,
                wk.kick_ticks[i] * dt,
                wk.kick[i],
                sx,
                sy,
                sw,
                cmds[i],
                p[4 * i + 2],
                p[4 * i + 3],
            )
            for i, (th, vx, vy, w, sx, sy, sw, *_) in enumerate(rob)
        )
        return _sim_state(wk.tick, wk.time, wk.g.freeze(), _ball_state(*b), robots, tuple(wk.events))

    def _attacks_positive(self, g: _Game, side: Side) -> bool:
        return attacks_positive_x(side, g.half)

    def _ticks(
        self, wk: _Work, world: PhysicsWorld, cmds: list[RobotCommand], z: np.ndarray | None, ticks: int
    ) -> None:
        """The tick loop of ``advance`` (stops early when the match finishes)."""
        keys = wk.keys
        g, rob, out, vel = wk.g, wk.rob, wk.out, world.vel
        dt, k = self._dt, self._k
        stride = _NOISE_PER_ROBOT * len(keys)
        zz = _NO_NOISE if z is None else z
        walk_noise = z is not None and self.actuation.walking_noisy
        kick_cmd = self._kick_cmd
        wk.kicky = kick_cmd or any(wk.kick_ticks)
        physics_tick, touches, referee = world.tick, world.touches, self._referee_playing
        for t in range(ticks):
            z0 = t * stride
            phase = g.phase
            wk.tick += 1
            wk.time = wk.tick * dt
            playing = phase is GamePhase.PLAYING
            hit = None
            kicked = wk.kicky
            if kicked:  # kicks in progress and kick starts mark their robots in rob[:, SKIP]
                hit = self._kicks(wk, keys, cmds, z, z0, playing)
                wk.kicky = kick_cmd or any(wk.kick_ticks)
            # walking noise, ball friction and the walking controller (compiled; see tick_kernel)
            control_tick(rob, out, vel, zz, z0, walk_noise, playing or phase is GamePhase.READY, k)
            if kicked and not wk.kicky:
                rob[:, SKIP] = 0.0  # nobody kicks next tick
            if hit is not None:
                vel[0], vel[1] = hit
            physics_tick()
            if touches:
                i = touches[-1]
                g.last_touch = keys[i].side
                g.last_touch_number = keys[i].number
                if playing:
                    g.kickoff_pending = False
                self._touch_events(wk, keys, touches)
            if playing:
                referee(wk, world, keys)
                if g.phase is GamePhase.FINISHED:
                    break
            else:
                self._referee_pause(wk, world, keys, phase)

    @staticmethod
    def _touch_events(wk: _Work, keys: list[RobotKey], touches: list[int]) -> None:
        """One ``touch`` event per robot that started touching the ball this tick (ball position).

        Only recorded, never read back: the state, scores and random streams do not depend on it.
        """
        bx, by = wk.ball()
        for i in dict.fromkeys(touches):  # in contact order, each robot once
            k = keys[i]
            wk.events.append(Event(wk.time, "touch", k.side, k.number, bx, by))

    def _referee_pause(self, wk: _Work, world: PhysicsWorld, keys: list[RobotKey], phase: GamePhase) -> None:
        """The referee outside PLAYING: READY ends with SET, SET with PLAYING, INITIAL with READY."""
        g, rs = wk.g, self.spec.referee
        if phase is GamePhase.READY:
            if wk.time - g.phase_start >= rs.ready_duration - _EPS or self._ready_over(wk, keys):
                self._enter_set(wk, world, keys)
        elif phase is GamePhase.SET:
            if wk.time - g.phase_start >= rs.set_duration - _EPS:
                self._phase(wk, GamePhase.PLAYING)
        elif phase is GamePhase.INITIAL and wk.time - g.phase_start >= rs.initial_duration - _EPS:
            self._enter_ready(wk, world)

    # ------------------------------------------------------------- kicking
    def _kicks(
        self,
        wk: _Work,
        keys: list[RobotKey],
        cmds: list[RobotCommand],
        z: np.ndarray | None,
        z0: int,
        playing: bool,
    ) -> tuple[float, float] | None:
        """Kicks in progress (strike, end) and kick starts, in robot order; the ball's new velocity.

        Sets ``rob[i, SKIP]`` for every robot: 1.0 if it kicks this tick (it
        stands), else 0.0 (it walks).
        """
        kts, kicks, rob = wk.kick_ticks, wk.kick, wk.rob
        hit = None
        for i, kt in enumerate(kts):
            if kt > 0:
                rob[i, SKIP] = 1.0
                kt -= 1
                kts[i] = kt
                kick = kicks[i]
                if kick is not None and kt <= self._strike_at:
                    kicks[i] = None
                    h = self._strike(wk, i, keys[i], kick, z, z0 + _NOISE_PER_ROBOT * i + 3)
                    if h is not None:
                        hit = h
                if kt == 0:
                    kicks[i] = None
                continue
            cmd = cmds[i]
            if playing and cmd.kick is not None and self._ball_in_zone(wk, i, 0.0):
                kts[i] = self._kick_ticks
                kicks[i] = cmd.kick
                rob[i, VX : W + 1] = 0.0
                rob[i, SKIP] = 1.0
                continue
            rob[i, SKIP] = 0.0
        return hit

    def _ball_in_zone(self, wk: _Work, i: int, margin: float) -> bool:
        b = self.spec.body
        th = wk.rob.item(i, TH)
        bx, by = wk.ball()
        x, y = wk.xy(i)
        dx, dy = bx - x, by - y
        c, s = math.cos(th), math.sin(th)
        bx, by = c * dx + s * dy, -s * dx + c * dy
        return (
            b.kick_zone_x[0] - margin <= bx <= b.kick_zone_x[1] + margin and abs(by) <= b.kick_zone_y + margin
        )

    def _strike(
        self, wk: _Work, i: int, key: RobotKey, kick: KickCommand, z: np.ndarray | None, k: int
    ) -> tuple[float, float] | None:
        bx, by = wk.ball()
        if not self._ball_in_zone(wk, i, self.spec.kick_reach_margin):
            wk.events.append(Event(wk.time, "kick", key.side, key.number, bx, by, "miss"))
            return None
        d = kick.distance
        d = min(d, self.spec.max_kick) if math.isfinite(d) and d > 0.0 else 0.0
        angle = wk.rob.item(i, TH)
        act = self.actuation
        if z is not None:
            angle += act.kick_angle * z.item(k)
            d = max(0.0, d * (1.0 + act.kick_strength * z.item(k + 1)))
        v = self.kick_speed(d)
        g = wk.g
        g.last_touch = key.side
        g.last_touch_number = key.number
        g.kickoff_pending = False
        wk.events.append(Event(wk.time, "kick", key.side, key.number, bx, by, f"{kick.distance:g}"))
        return v * math.cos(angle), v * math.sin(angle)

    # ------------------------------------------------------------- referee
    def _phase(self, wk: _Work, phase: GamePhase) -> None:
        wk.g.phase = phase
        wk.g.phase_start = wk.time
        wk.events.append(Event(wk.time, "phase", detail=phase.value))

    def _place_ball(self, wk: _Work, world: PhysicsWorld, x: float, y: float) -> None:
        world.place(0, x, y)
        g = wk.g
        g.stuck_x, g.stuck_y, g.stuck_since = x, y, g.clock

    def _enter_ready(self, wk: _Work, world: PhysicsWorld) -> None:
        g = wk.g
        g.kickoff_pending = True
        g.settled_since = wk.time
        self._phase(wk, GamePhase.READY)
        wk.events.append(Event(wk.time, "kickoff", g.kickoff))
        self._place_ball(wk, world, 0.0, 0.0)

    def kickoff_world_pose(self, half: int, kickoff: Side, key: RobotKey) -> Pose:
        """Robot ``key``'s standard kick-off pose in the world frame."""
        ck = (half, kickoff, key)
        p = self._kickoff_cache.get(ck)
        if p is None:
            poses = rules.kickoff_poses(self.spec, key.side is kickoff)
            attacks_pos = attacks_positive_x(key.side, half)
            p = to_world_pose(poses[(key.number - 1) % len(poses)], attacks_pos)
            self._kickoff_cache[ck] = p
        return p

    def _ready_over(self, wk: _Work, keys: list[RobotKey]) -> bool:
        """READY ends early: all robots at their kick-off poses, or all standing legally for a while.

        The second clock restarts whenever some robot moves or stands illegally
        (``GameState.settled_since``).
        """
        g, rs = wk.g, self.spec.referee
        ck = (g.half, g.kickoff)
        hit = self._ready_cache.get(ck)
        # Kept (issue 15, measured 2026-12-20): rebuilding these arrays costs ~11 us a tick of
        # READY, ~3000 ticks a match whatever its length: ~20 % of an engine-only 60 s match
        # (bench_engine's scripted teams), ~3 % of a 120 s mdp-aligned v dominant match.
        if hit is not None and len(hit[0]) == len(keys) and all(map(operator.is_, hit[0], keys)):
            place, own = hit[1], hit[2]
        else:  # (keyed by the key objects' identity: hashing them every tick of READY costs)
            poses = [self.kickoff_world_pose(g.half, g.kickoff, key) for key in keys]
            place = np.array([(p.x, p.y) for p in poses], dtype=np.float64).reshape(len(keys), 2)
            sides = [(self._attacks_positive(g, k.side), k.side is g.kickoff) for k in keys]
            own = np.array([(1.0 if pos else -1.0, float(kicks)) for pos, kicks in sides], dtype=np.float64)
            own = own.reshape(len(keys), 2)
            self._ready_cache[ck] = (list(keys), place, own)
        arrived, legal = ready_status(wk.rob, wk.out, place, own, self._ready_k)
        if arrived:
            return True
        if not legal:
            g.settled_since = wk.time
            return False
        return wk.time - g.settled_since >= rs.ready_settle - _EPS

    def _enter_set(self, wk: _Work, world: PhysicsWorld, keys: list[RobotKey]) -> None:
        g = wk.g
        self._phase(wk, GamePhase.SET)
        self._place_ball(wk, world, 0.0, 0.0)
        for i, key in enumerate(keys):
            attacks_pos = self._attacks_positive(g, key.side)
            x, y = wk.xy(i)
            own = to_world_pose(Pose(x, y, wk.rob.item(i, TH)), attacks_pos)  # mirror is its own inverse
            kicking = key.side is g.kickoff
            if not rules.legal_kickoff_pose(self.spec, own, kicking):
                p = self.kickoff_world_pose(g.half, g.kickoff, key)
                self._place_robot(wk, world, i, p)
                wk.events.append(Event(wk.time, "placed", key.side, key.number, p.x, p.y))

    def _place_robot(self, wk: _Work, world: PhysicsWorld, i: int, p: Pose) -> None:
        wk.rob[i, TH] = p.theta
        wk.rob[i, VX : W + 1] = 0.0
        wk.kick_ticks[i] = 0
        wk.kick[i] = None
        world.place(i + 1, p.x, p.y)  # position, and a world velocity of zero

    def _referee_playing(self, wk: _Work, world: PhysicsWorld, keys: list[RobotKey]) -> None:
        spec, g = self.spec, wk.g
        g.clock += self._dt
        if g.kickoff_pending and wk.time - g.phase_start >= self._free_t:
            g.kickoff_pending = False
        bx, by = wk.ball()
        in_x = self._in_x
        if -in_x <= bx <= in_x and abs(by) <= self._in_y:
            # in play (rules.ball_zone's test, its bounds computed once): the common tick
            self._stuck_rule(wk, world, keys, bx, by)
            if not g.clock < g.half_duration - _EPS:
                self._half_over(wk, world, keys)
            return
        zone = rules.ball_zone(spec, bx, by)
        if zone == rules.GOAL_POSITIVE or zone == rules.GOAL_NEGATIVE:
            home_pos = attacks_positive_x(Side.HOME, g.half)
            scorer = Side.HOME if (zone == rules.GOAL_POSITIVE) == home_pos else Side.AWAY
            if scorer is Side.HOME:
                g.score_home += 1
            else:
                g.score_away += 1
            own_goal = g.last_touch is not None and g.last_touch is not scorer
            wk.events.append(
                Event(wk.time, "goal", scorer, g.last_touch_number, bx, by, "own_goal" if own_goal else "")
            )
            g.kickoff = scorer.other
            g.last_touch = None
            g.last_touch_number = None
            if not self._half_over(wk, world, keys):
                self._enter_ready(wk, world)
            return
        if zone == rules.OUT:
            lt = g.last_touch
            sign = 0.0 if lt is None else (1.0 if self._attacks_positive(g, lt) else -1.0)
            px, py = rules.out_placement(spec, bx, by, sign)
            self._place_ball(wk, world, px, py)
            side = lt.other if lt is not None else None
            wk.events.append(Event(wk.time, "ball_out", side, None, px, py, f"{bx:.3f},{by:.3f}"))
        else:
            self._stuck_rule(wk, world, keys, bx, by)
        self._half_over(wk, world, keys)

    def _stuck_rule(self, wk: _Work, world: PhysicsWorld, keys: list[RobotKey], bx: float, by: float) -> None:
        """A ball in play that has not left its anchor's circle for ``stuck_time`` s is moved."""
        g = wk.g
        if (bx - g.stuck_x) ** 2 + (by - g.stuck_y) ** 2 > self._stuck_r2:
            g.stuck_x, g.stuck_y, g.stuck_since = bx, by, g.clock
        elif g.clock - g.stuck_since >= self._stuck_t:
            px, py = rules.stuck_placement(self.spec, bx, by, [wk.xy(i) for i in range(len(keys))])
            self._place_ball(wk, world, px, py)
            wk.events.append(Event(wk.time, "stuck_ball", None, None, px, py, f"{bx:.3f},{by:.3f}"))

    def _half_over(self, wk: _Work, world: PhysicsWorld, keys: list[RobotKey]) -> bool:
        g = wk.g
        if g.clock < g.half_duration - _EPS:
            return False
        if g.half == 2:
            self._phase(wk, GamePhase.FINISHED)
            wk.events.append(Event(wk.time, "finished", detail=f"{g.score_home}:{g.score_away}"))
            return True
        wk.events.append(Event(wk.time, "half_time", detail=f"{g.score_home}:{g.score_away}"))
        g.half = 2
        g.clock = 0.0
        g.kickoff = g.first_kickoff.other
        g.last_touch = None
        g.last_touch_number = None
        for i, key in enumerate(keys):
            self._place_robot(wk, world, i, self.kickoff_world_pose(2, g.kickoff, key))
        self._enter_ready(wk, world)
        return True
