"""The simulator's step: (state, commands, rng) -> next state, at the physics rate.

Purity and speed.  :class:`SimState` is frozen and fully describes the
match, and ``step`` never touches its input.  Building a pymunk space costs
more than a hundred physics steps, so the engine keeps a private space
*keyed to the state it produced last*: stepping exactly that state object
continues the cached space; stepping any other state (an older one, one from
a scenario, one from another engine) rebuilds a fresh space from the state.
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
"""

from __future__ import annotations

import array
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np

from soccermdp.domain.frame import Pose, mirror_pose
from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.noise import ActuationNoise
from soccermdp.domain.sim.physics import PhysicsWorld
from soccermdp.domain.sim.rolling import kick_speed
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import BallState, Event, GameState, RobotState, SimState
from soccermdp.domain.sim.types import GamePhase, KickCommand, RobotCommand, RobotKey, Side

_TWO_PI = 2.0 * math.pi
_EPS = 1e-9
#: Standard normals drawn per robot per tick under actuation noise: 3 walking, 2 for a kick.
_NOISE_PER_ROBOT = 5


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
        return GameState(**{f.name: getattr(self, f.name) for f in fields(GameState)})


class _Work:
    """The mutable copy of a state the tick loop works on (private to one ``advance``)."""

    __slots__ = (
        "ball",
        "events",
        "g",
        "kick",
        "kick_ticks",
        "sw",
        "sx",
        "sy",
        "target",
        "th",
        "tick",
        "time",
        "vx",
        "vy",
        "w",
        "wvx",
        "wvy",
        "x",
        "y",
    )

    def __init__(self, state: SimState, spec: SimSpec) -> None:
        self.tick = state.tick
        self.time = state.time
        g = state.game
        self.g = _Game(**{f.name: getattr(g, f.name) for f in fields(GameState)})
        b = state.ball
        self.ball = [b.x, b.y, b.vx, b.vy]
        rs = state.robots
        self.x = [r.x for r in rs]
        self.y = [r.y for r in rs]
        self.th = [r.theta for r in rs]
        self.vx = [r.vx for r in rs]
        self.vy = [r.vy for r in rs]
        self.w = [r.omega for r in rs]
        self.kick_ticks = [round(r.kick_left * spec.physics_hz) for r in rs]
        self.kick: list[KickCommand | None] = [r.kick for r in rs]
        self.sx = [r.slip_x for r in rs]
        self.sy = [r.slip_y for r in rs]
        self.sw = [r.slip_w for r in rs]
        self.wvx = [r.wvx for r in rs]
        self.wvy = [r.wvy for r in rs]
        self.target: list[tuple[float, float, float]] = []
        self.events: list[Event] = []


class Engine:
    """Steps matches of one :class:`SimSpec` with one actuation-noise model."""

    def __init__(self, spec: SimSpec, actuation: ActuationNoise | None = None) -> None:
        self.spec = spec
        self.actuation = actuation if actuation is not None else ActuationNoise()
        self._world: PhysicsWorld | None = None
        self._last: SimState | None = None
        self._kick_ticks = max(1, round(spec.body.kick_duration * spec.physics_hz))
        self._strike_at = self._kick_ticks - max(1, round(spec.kick_strike * self._kick_ticks))
        self._speeds: dict[float, float] = {}
        self._kickoff_cache: dict[tuple[int, Side, RobotKey], Pose] = {}
        self._arrive_cache: dict[tuple[int, Side, tuple[RobotKey, ...]], list[Pose]] = {}
        self._dt = spec.dt
        self._dec = spec.ball.deceleration * spec.dt
        self._acc = spec.body.max_accel * spec.dt
        self._tacc = spec.body.max_turn_accel * spec.dt
        self._ou_a = math.exp(-spec.dt / self.actuation.walk_correlation)
        self._ou_c = math.sqrt(1.0 - self._ou_a**2)

    # ------------------------------------------------------------------ API
    def step(
        self, state: SimState, commands: Mapping[RobotKey, RobotCommand] | None, rng: np.random.Generator
    ) -> SimState:
        """The state one physics tick later; ``commands`` replace the held ones (missing keys: keep)."""
        return self.advance(state, commands, rng, 1)

    def advance(
        self,
        state: SimState,
        commands: Mapping[RobotKey, RobotCommand] | None,
        rng: np.random.Generator,
        ticks: int,
    ) -> SimState:
        """``step`` applied ``ticks`` times with the same commands (see the module docstring)."""
        if ticks < 1:
            raise ValueError("ticks must be >= 1")
        world = self._world_for(state)
        wk = _Work(state, self.spec)
        cmds = [commands.get(r.key, r.command) if commands is not None else r.command for r in state.robots]
        wk.target = [clip_walk(self.spec, c) for c in cmds]
        keys = [r.key for r in state.robots]
        n = len(keys)
        if state.game.phase is not GamePhase.FINISHED:
            # Noise for all ticks in one draw: the stream is sequential, so this equals
            # ``ticks`` draws of _NOISE_PER_ROBOT * n values (step and advance agree).
            noisy = self.actuation.noisy
            z = rng.standard_normal(ticks * _NOISE_PER_ROBOT * n).tolist() if noisy else None
            for t in range(ticks):
                self._tick(wk, world, keys, cmds, z, t * _NOISE_PER_ROBOT * n)
                if wk.g.phase is GamePhase.FINISHED:
                    break
        out = self._materialise(wk, state, keys, cmds)
        self._last = out
        return out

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

    def _materialise(
        self, wk: _Work, prev: SimState, keys: list[RobotKey], cmds: list[RobotCommand]
    ) -> SimState:
        dt = self.spec.dt
        robots = tuple(
            RobotState(
                keys[i],
                wk.x[i],
                wk.y[i],
                wk.th[i],
                wk.vx[i],
                wk.vy[i],
                wk.w[i],
                wk.kick_ticks[i] * dt,
                wk.kick[i],
                wk.sx[i],
                wk.sy[i],
                wk.sw[i],
                cmds[i],
                wk.wvx[i],
                wk.wvy[i],
            )
            for i in range(len(keys))
        )
        b = wk.ball
        return SimState(
            wk.tick, wk.time, wk.g.freeze(), BallState(b[0], b[1], b[2], b[3]), robots, tuple(wk.events)
        )

    def _attacks_positive(self, g: _Game, side: Side) -> bool:
        return (side is Side.HOME) == (g.half == 1)

    def _tick(
        self,
        wk: _Work,
        world: PhysicsWorld,
        keys: list[RobotKey],
        cmds: list[RobotCommand],
        z: list[float] | None,
        z0: int,
    ) -> None:
        spec, act = self.spec, self.actuation
        dt = self._dt
        g = wk.g
        phase = g.phase
        wk.tick += 1
        wk.time = wk.tick * dt
        n = len(keys)
        moving = phase is GamePhase.READY or phase is GamePhase.PLAYING
        playing = phase is GamePhase.PLAYING
        ball = wk.ball
        # walking noise: a Gauss-Markov process per robot and axis
        if z is not None and act.walking_noisy:
            a = self._ou_a
            cw, ct = self._ou_c * act.walk, self._ou_c * act.turn
            for i in range(n):
                k = z0 + _NOISE_PER_ROBOT * i
                wk.sx[i] = a * wk.sx[i] + cw * z[k]
                wk.sy[i] = a * wk.sy[i] + cw * z[k + 1]
                wk.sw[i] = a * wk.sw[i] + ct * z[k + 2]
        # rolling friction on the ball
        bvx, bvy = ball[2], ball[3]
        if bvx != 0.0 or bvy != 0.0:
            sp = math.hypot(bvx, bvy)
            dec = self._dec
            if sp <= dec:
                bvx = bvy = 0.0
            else:
                f = 1.0 - dec / sp
                bvx, bvy = bvx * f, bvy * f
        # velocities for the physics: ball, robots (unchanged: what pymunk made of them), controls
        vel = [0.0] * (4 * n + 2)
        vel[2 : 2 + 2 * n : 2] = wk.wvx
        vel[3 : 3 + 2 * n : 2] = wk.wvy
        ci = 2 * n + 2  # control bodies' entries
        acc, tacc = self._acc, self._tacc
        ths, kts, kicks, tgts = wk.th, wk.kick_ticks, wk.kick, wk.target
        vxs, vys, ws, sxs, sys_, sws = wk.vx, wk.vy, wk.w, wk.sx, wk.sy, wk.sw
        cos, sin, hypot = math.cos, math.sin, math.hypot
        for i in range(n):
            th = ths[i]
            kt = kts[i]
            if kt > 0:
                kt -= 1
                kts[i] = kt
                kick = kicks[i]
                if kick is not None and kt <= self._strike_at:
                    kicks[i] = None
                    hit = self._strike(wk, i, keys[i], kick, z, z0 + _NOISE_PER_ROBOT * i + 3)
                    if hit is not None:
                        bvx, bvy = hit
                if kt == 0:
                    kicks[i] = None
                continue  # a kicking robot stands
            cmd = cmds[i]
            if playing and cmd.kick is not None and self._ball_in_zone(wk, i, 0.0):
                kts[i] = self._kick_ticks
                kicks[i] = cmd.kick
                vxs[i] = vys[i] = ws[i] = 0.0
                continue
            if moving:
                tx, ty, tw = tgts[i]
            else:
                tx = ty = tw = 0.0
            vx, vy, w = vxs[i], vys[i], ws[i]
            dx, dy = tx - vx, ty - vy
            if dx != 0.0 or dy != 0.0:
                dn = hypot(dx, dy)
                if dn > acc:
                    dx, dy = dx * acc / dn, dy * acc / dn
                vx, vy = vx + dx, vy + dy
                vxs[i], vys[i] = vx, vy
            dw = tw - w
            if dw != 0.0:
                w += tacc if dw > tacc else (-tacc if dw < -tacc else dw)
                ws[i] = w
            if vx == 0.0 and vy == 0.0 and w == 0.0:
                continue
            ex = vx * (1.0 + sxs[i])
            ey = vy * (1.0 + sys_[i])
            ew = w + sws[i]
            c, s = cos(th), sin(th)
            vel[ci + 2 * i] = c * ex - s * ey
            vel[ci + 2 * i + 1] = s * ex + c * ey
            th += ew * dt
            if th >= math.pi:
                th -= _TWO_PI
            elif th < -math.pi:
                th += _TWO_PI
            ths[i] = th
        vel[0], vel[1] = bvx, bvy
        out = world.tick(array.array("d", vel))
        ball[0], ball[1], ball[2], ball[3] = out[0], out[1], out[2], out[3]
        end = 4 + 4 * n
        wk.x = out[4:end:4]
        wk.y = out[5:end:4]
        wk.wvx = out[6:end:4]
        wk.wvy = out[7:end:4]
        if world.touches:
            i = world.touches[-1]
            g.last_touch = keys[i].side
            g.last_touch_number = keys[i].number
            if playing:
                g.kickoff_pending = False
        if playing:
            self._referee_playing(wk, world, keys)
        elif phase is GamePhase.READY:
            if (
                wk.time - g.phase_start >= spec.referee.ready_duration - _EPS
                or self._all_arrived(wk, keys)
                or self._all_settled(wk, keys)
            ):
                self._enter_set(wk, world, keys)
        elif phase is GamePhase.SET:
            if wk.time - g.phase_start >= spec.referee.set_duration - _EPS:
                self._phase(wk, GamePhase.PLAYING)
        elif phase is GamePhase.INITIAL and wk.time - g.phase_start >= spec.referee.initial_duration - _EPS:
            self._enter_ready(wk, world)

    # ------------------------------------------------------------- kicking
    def _ball_in_zone(self, wk: _Work, i: int, margin: float) -> bool:
        b = self.spec.body
        th = wk.th[i]
        dx, dy = wk.ball[0] - wk.x[i], wk.ball[1] - wk.y[i]
        c, s = math.cos(th), math.sin(th)
        bx, by = c * dx + s * dy, -s * dx + c * dy
        return (
            b.kick_zone_x[0] - margin <= bx <= b.kick_zone_x[1] + margin and abs(by) <= b.kick_zone_y + margin
        )

    def _strike(
        self, wk: _Work, i: int, key: RobotKey, kick: KickCommand, z: list[float] | None, k: int
    ) -> tuple[float, float] | None:
        if not self._ball_in_zone(wk, i, self.spec.kick_reach_margin):
            wk.events.append(Event(wk.time, "kick", key.side, key.number, wk.ball[0], wk.ball[1], "miss"))
            return None
        d = kick.distance
        d = min(d, self.spec.max_kick) if math.isfinite(d) and d > 0.0 else 0.0
        angle = wk.th[i]
        act = self.actuation
        if z is not None:
            angle += act.kick_angle * z[k]
            d = max(0.0, d * (1.0 + act.kick_strength * z[k + 1]))
        v = self.kick_speed(d)
        g = wk.g
        g.last_touch = key.side
        g.last_touch_number = key.number
        g.kickoff_pending = False
        wk.events.append(
            Event(wk.time, "kick", key.side, key.number, wk.ball[0], wk.ball[1], f"{kick.distance:g}")
        )
        return v * math.cos(angle), v * math.sin(angle)

    # ------------------------------------------------------------- referee
    def _phase(self, wk: _Work, phase: GamePhase) -> None:
        wk.g.phase = phase
        wk.g.phase_start = wk.time
        wk.events.append(Event(wk.time, "phase", detail=phase.value))

    def _place_ball(self, wk: _Work, world: PhysicsWorld, x: float, y: float) -> None:
        wk.ball[0], wk.ball[1], wk.ball[2], wk.ball[3] = x, y, 0.0, 0.0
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
            attacks_pos = (key.side is Side.HOME) == (half == 1)
            p = to_world_pose(poses[(key.number - 1) % len(poses)], attacks_pos)
            self._kickoff_cache[ck] = p
        return p

    def _all_arrived(self, wk: _Work, keys: list[RobotKey]) -> bool:
        g = wk.g
        tol = self.spec.referee.arrive_tolerance
        ck = (g.half, g.kickoff, tuple(keys))
        poses = self._arrive_cache.get(ck)
        if poses is None:
            poses = [self.kickoff_world_pose(g.half, g.kickoff, key) for key in keys]
            self._arrive_cache[ck] = poses
        xs, ys = wk.x, wk.y
        return all(math.hypot(xs[i] - p.x, ys[i] - p.y) <= tol for i, p in enumerate(poses))

    def _all_settled(self, wk: _Work, keys: list[RobotKey]) -> bool:
        """Every robot has stood still in a legal pose inside the field for ``ready_settle`` s."""
        g, rs = wk.g, self.spec.referee
        settled = True
        f = self.spec.field
        margin = -self.spec.body.radius
        for i, key in enumerate(keys):
            if abs(wk.vx[i]) + abs(wk.vy[i]) > rs.still_speed or abs(wk.w[i]) > rs.still_turn:
                settled = False
                break
            if not f.contains(wk.x[i], wk.y[i], margin):
                settled = False
                break
            own = to_world_pose(Pose(wk.x[i], wk.y[i], wk.th[i]), self._attacks_positive(g, key.side))
            if not rules.legal_kickoff_pose(self.spec, own, key.side is g.kickoff):
                settled = False
                break
        if not settled:
            g.settled_since = wk.time
            return False
        return wk.time - g.settled_since >= rs.ready_settle - _EPS

    def _enter_set(self, wk: _Work, world: PhysicsWorld, keys: list[RobotKey]) -> None:
        g = wk.g
        self._phase(wk, GamePhase.SET)
        self._place_ball(wk, world, 0.0, 0.0)
        for i, key in enumerate(keys):
            attacks_pos = self._attacks_positive(g, key.side)
            own = to_world_pose(Pose(wk.x[i], wk.y[i], wk.th[i]), attacks_pos)  # mirror is its own inverse
            kicking = key.side is g.kickoff
            if not rules.legal_kickoff_pose(self.spec, own, kicking):
                p = self.kickoff_world_pose(g.half, g.kickoff, key)
                self._place_robot(wk, world, i, p)
                wk.events.append(Event(wk.time, "placed", key.side, key.number, p.x, p.y))

    def _place_robot(self, wk: _Work, world: PhysicsWorld, i: int, p: Pose) -> None:
        wk.x[i], wk.y[i], wk.th[i] = p.x, p.y, p.theta
        wk.vx[i] = wk.vy[i] = wk.w[i] = 0.0
        wk.wvx[i] = wk.wvy[i] = 0.0
        wk.kick_ticks[i] = 0
        wk.kick[i] = None
        world.place(i + 1, p.x, p.y)

    def _referee_playing(self, wk: _Work, world: PhysicsWorld, keys: list[RobotKey]) -> None:
        spec, g, ball = self.spec, wk.g, wk.ball
        dt = spec.dt
        g.clock += dt
        rs = spec.referee
        if g.kickoff_pending and wk.time - g.phase_start >= rs.kickoff_free_time - _EPS:
            g.kickoff_pending = False
        bx, by = ball[0], ball[1]
        zone = rules.ball_zone(spec, bx, by)
        if zone == rules.GOAL_POSITIVE or zone == rules.GOAL_NEGATIVE:
            home_pos = g.half == 1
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
        elif (bx - g.stuck_x) ** 2 + (by - g.stuck_y) ** 2 > rs.stuck_radius**2:
            g.stuck_x, g.stuck_y, g.stuck_since = bx, by, g.clock
        elif g.clock - g.stuck_since >= rs.stuck_time - _EPS:
            px, py = rules.stuck_placement(spec, bx, by, list(zip(wk.x, wk.y, strict=True)))
            self._place_ball(wk, world, px, py)
            wk.events.append(Event(wk.time, "stuck_ball", None, None, px, py, f"{bx:.3f},{by:.3f}"))
        self._half_over(wk, world, keys)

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
