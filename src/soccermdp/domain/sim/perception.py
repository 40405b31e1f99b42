"""Each robot's own world model: what it perceives of the true state.

Built only at decision instants (that is all a brain ever sees), from the
true states the match runner keeps for the last few decisions: the world
model lags reality by the profile's latency (positions interpolated between
the two snapshots around ``now - latency``), every position gets Gaussian
noise, and the ball is sometimes not detected.  Game-controller information
(phase, score, kick-off) is never delayed: it comes by radio.

This is the engine's edge: everything is converted into the robot's team
frame here (x -> -x, y -> -y, theta -> theta + pi when the team attacks -x
in the world), so team code never mirrors anything.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.noise import PerceptionNoise
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import SimState, attacks_positive_x
from soccermdp.domain.sim.tick_kernel import seen_poses
from soccermdp.domain.sim.types import GOALIE_NUMBER, GamePhase, Perception, RobotKey, SeenRobot, Side

_ORIGIN = Point(0.0, 0.0)


@dataclass(frozen=True, slots=True)
class BallMemory:
    """What a robot remembers of the ball between detections (own frame)."""

    velocity: Point = _ORIGIN


def _lerp_angle(a: float, b: float, u: float) -> float:
    return wrap_angle(a + u * wrap_angle(b - a))


def _delayed(history: Sequence[SimState], t: float) -> tuple[SimState, SimState, float]:
    """The snapshots bracketing time ``t`` and the interpolation weight (history: oldest first)."""
    if t >= history[-1].time or len(history) == 1:
        return history[-1], history[-1], 0.0
    for k in range(len(history) - 1, 0, -1):
        a, b = history[k - 1], history[k]
        if a.time <= t:
            span = b.time - a.time
            return a, b, 0.0 if span <= 0.0 else (t - a.time) / span
    return history[0], history[0], 0.0


@dataclass(slots=True)
class _Truth:
    """Delayed true positions (world frame) at one decision instant."""

    now: SimState
    xs: list[float]
    ys: list[float]
    ths: list[float]
    ball: tuple[float, float, float, float]
    #: Noise-free SeenRobot lists per frame sign, built on first use.
    seen: dict[float, list[SeenRobot]]
    #: Per robot (state order): number, side, goalie.
    who: list[tuple[int, Side, bool]]
    #: The robots' keys, and their indices by the key objects' identity.
    keys: list[RobotKey]
    index: dict[int, int]
    #: xs, ys, ths as one (3, n) array, for the compiled noisy pose computation (noisy only).
    array: np.ndarray


_BEFORE_PLAY = (GamePhase.INITIAL, GamePhase.READY, GamePhase.SET)
_NO_ARRAY = np.zeros((3, 0))
# the constructors, all fields positional (see fastnew: the same objects, built faster)
_pose = maker(Pose)
_seen = maker(SeenRobot)
_point = maker(Point)
_perception = maker(Perception)
_memory = maker(BallMemory)


class Perceiver:
    """Builds :class:`Perception` objects for one match (one spec, one noise model)."""

    def __init__(self, spec: SimSpec, noise: PerceptionNoise) -> None:
        self.spec = spec
        self.noise = noise
        self._ready_poses: dict[tuple[bool, int], Pose] = {}
        self._truth_for: SimState | None = None
        self._truth_cache: _Truth | None = None
        nz = noise
        self._noisy = nz.own_xy > 0.0 or nz.robot_xy > 0.0 or nz.own_theta > 0.0 or nz.robot_theta > 0.0
        noisy_ball = nz.ball_xy > 0.0 or nz.ball_xy_per_m > 0.0 or nz.ball_velocity > 0.0
        self._draw = self._noisy or noisy_ball
        self._detect = nz.miss > 0.0 or nz.miss_per_m > 0.0
        self._sigma = np.array([nz.own_xy, nz.own_theta, nz.robot_xy, nz.robot_theta], dtype=np.float64)
        self._poses = np.zeros(0)

    def ready_pose(self, kicking: bool, number: int) -> Pose:
        key = (kicking, number)
        p = self._ready_poses.get(key)
        if p is None:
            poses = rules.kickoff_poses(self.spec, kicking)
            p = poses[(number - 1) % len(poses)]
            self._ready_poses[key] = p
        return p

    def _truth(self, history: Sequence[SimState]) -> _Truth:
        """The delayed true positions at ``history[-1]`` (shared by all robots of one instant)."""
        now = history[-1]
        if self._truth_for is now and self._truth_cache is not None:
            return self._truth_cache
        a, b, u = _delayed(history, now.time - self.noise.latency)
        xs, ys, ths = [], [], []
        for ra, rb in zip(a.robots, b.robots, strict=True):
            xs.append(ra.x + u * (rb.x - ra.x))
            ys.append(ra.y + u * (rb.y - ra.y))
            ths.append(ra.theta if u == 0.0 else _lerp_angle(ra.theta, rb.theta, u))
        ba, bb = a.ball, b.ball
        ball = (
            ba.x + u * (bb.x - ba.x),
            ba.y + u * (bb.y - ba.y),
            ba.vx + u * (bb.vx - ba.vx),
            ba.vy + u * (bb.vy - ba.vy),
        )
        keys = [r.key for r in now.robots]
        last = self._truth_cache
        if last is not None and len(last.keys) == len(keys) and all(map(operator.is_, last.keys, keys)):
            who, index = last.who, last.index  # the same robots as at the last instant
        else:
            who = [(k.number, k.side, k.number == GOALIE_NUMBER) for k in keys]
            index = {id(k): i for i, k in enumerate(keys)}
        array = np.array([xs, ys, ths], dtype=np.float64) if self._noisy else _NO_ARRAY
        t = _Truth(now, xs, ys, ths, ball, {}, who, keys, index, array)
        self._truth_for, self._truth_cache = now, t
        return t

    def _exact_seen(self, t: _Truth, sign: float) -> list[SeenRobot]:
        seen = t.seen.get(sign)
        if seen is None:
            turn = 0.0 if sign > 0.0 else math.pi
            seen = [
                _seen(num, _pose(sign * x, sign * y, wrap_angle(th + turn)), goalie, False)
                for (num, _, goalie), x, y, th in zip(t.who, t.xs, t.ys, t.ths, strict=True)
            ]
            t.seen[sign] = seen
        return seen

    def perceive(
        self,
        history: Sequence[SimState],
        key: RobotKey,
        rng: np.random.Generator,
        memory: BallMemory,
    ) -> tuple[Perception, BallMemory]:
        """Robot ``key``'s perception at ``history[-1].time`` (``history`` oldest first)."""
        t = self._truth(history)
        now = t.now
        nz = self.noise
        who = t.who
        n_rob = len(who)
        g = now.game
        side, number = key.side, key.number
        sign = 1.0 if attacks_positive_x(side, g.half) else -1.0
        # one draw per decision: 3 per robot, 4 for the ball, 1 for detection
        z = rng.standard_normal(3 * n_rob + 4) if self._draw else None
        detect = float(rng.random()) if self._detect else 1.0
        i_me = t.index.get(id(key), -1)
        if i_me < 0 or t.keys[i_me] is not key:  # an equal key, not the state's own object
            i_me = next((i for i, (num, rside, _) in enumerate(who) if num == number and rside is side), -1)
        if i_me < 0:
            raise KeyError(key)
        mates: list[SeenRobot] = []
        opps: list[SeenRobot] = []
        if self._noisy:
            assert z is not None
            if len(self._poses) != 3 * n_rob:
                self._poses = np.zeros(3 * n_rob)
            seen_poses(t.array, z, i_me, self._sigma, sign, self._poses)
            v = self._poses.tolist()
            for i, (num, rside, goalie) in enumerate(who):
                seen = _seen(num, _pose(v[3 * i], v[3 * i + 1], v[3 * i + 2]), goalie, False)
                if i == i_me:
                    me = seen
                else:
                    (mates if rside is side else opps).append(seen)
        else:
            exact = self._exact_seen(t, sign)
            me = exact[i_me]
            for i, seen in enumerate(exact):
                if i != i_me:
                    (mates if who[i][1] is side else opps).append(seen)
        mx, my = t.xs[i_me], t.ys[i_me]
        bx, by, bvx, bvy = t.ball
        dist = math.hypot(bx - mx, by - my)
        p_miss = min(0.95, nz.miss + nz.miss_per_m * dist)
        ball: Point | None = None
        if detect >= p_miss:
            if z is not None:
                s = nz.ball_xy + nz.ball_xy_per_m * dist
                k = 3 * n_rob
                bx += s * z.item(k)
                by += s * z.item(k + 1)
                bvx += nz.ball_velocity * z.item(k + 2)
                bvy += nz.ball_velocity * z.item(k + 3)
            ball = _point(sign * bx, sign * by)
            memory = _memory(_point(sign * bvx, sign * bvy))
        home = side is Side.HOME
        pending = g.kickoff_pending and g.phase is not GamePhase.FINISHED
        ours = g.kickoff is side
        perception = _perception(
            now.time,
            g.phase,
            me,
            tuple(mates),
            tuple(opps),
            ball,
            memory.velocity,
            pending and ours,
            g.score_home if home else g.score_away,
            g.score_away if home else g.score_home,
            self.ready_pose(ours, number) if g.phase in _BEFORE_PLAY else None,
            pending and not ours,
            max(0.0, g.half_duration - g.clock),
            g.half,
            now.robots[i_me].kick_left > 0.0,
        )
        return perception, memory
