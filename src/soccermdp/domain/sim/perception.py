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
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.noise import PerceptionNoise
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import SimState
from soccermdp.domain.sim.types import GamePhase, Perception, RobotKey, SeenRobot, Side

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


class Perceiver:
    """Builds :class:`Perception` objects for one match (one spec, one noise model)."""

    def __init__(self, spec: SimSpec, noise: PerceptionNoise) -> None:
        self.spec = spec
        self.noise = noise
        self._ready_poses: dict[tuple[bool, int], Pose] = {}
        self._truth_for: SimState | None = None
        self._truth_cache: _Truth | None = None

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
        t = _Truth(now, xs, ys, ths, ball, {})
        self._truth_for, self._truth_cache = now, t
        return t

    def _exact_seen(self, t: _Truth, sign: float) -> list[SeenRobot]:
        seen = t.seen.get(sign)
        if seen is None:
            turn = 0.0 if sign > 0.0 else math.pi
            seen = [
                SeenRobot(
                    r.key.number, Pose(sign * x, sign * y, wrap_angle(th + turn)), goalie=r.key.number == 1
                )
                for r, x, y, th in zip(t.now.robots, t.xs, t.ys, t.ths, strict=True)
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
        n_rob = len(now.robots)
        sign = 1.0 if now.attacks_positive_x(key.side) else -1.0
        turn = 0.0 if sign > 0.0 else math.pi
        noisy = nz.own_xy > 0.0 or nz.robot_xy > 0.0 or nz.own_theta > 0.0 or nz.robot_theta > 0.0
        noisy_ball = nz.ball_xy > 0.0 or nz.ball_xy_per_m > 0.0 or nz.ball_velocity > 0.0
        # one draw per decision: 3 per robot, 4 for the ball, 1 for detection
        z = rng.standard_normal(3 * n_rob + 4).tolist() if (noisy or noisy_ball) else None
        detect = float(rng.random()) if (nz.miss > 0.0 or nz.miss_per_m > 0.0) else 1.0
        exact = None if noisy else self._exact_seen(t, sign)
        me: SeenRobot | None = None
        mates: list[SeenRobot] = []
        opps: list[SeenRobot] = []
        mx = my = 0.0
        side, number = key.side, key.number
        for i, r in enumerate(now.robots):
            rk = r.key
            mine = rk.number == number and rk.side is side
            if exact is not None:
                seen = exact[i]
            else:
                x, y, th = t.xs[i], t.ys[i], t.ths[i]
                if z is not None:
                    sxy, sth = (nz.own_xy, nz.own_theta) if mine else (nz.robot_xy, nz.robot_theta)
                    x += sxy * z[3 * i]
                    y += sxy * z[3 * i + 1]
                    th += sth * z[3 * i + 2]
                seen = SeenRobot(
                    rk.number, Pose(sign * x, sign * y, wrap_angle(th + turn)), goalie=rk.number == 1
                )
            if mine:
                me = seen
                mx, my = t.xs[i], t.ys[i]
            elif rk.side is side:
                mates.append(seen)
            else:
                opps.append(seen)
        if me is None:
            raise KeyError(key)
        bx, by, bvx, bvy = t.ball
        dist = math.hypot(bx - mx, by - my)
        p_miss = min(0.95, nz.miss + nz.miss_per_m * dist)
        ball: Point | None = None
        if detect >= p_miss:
            if z is not None:
                s = nz.ball_xy + nz.ball_xy_per_m * dist
                k = 3 * n_rob
                bx += s * z[k]
                by += s * z[k + 1]
                bvx += nz.ball_velocity * z[k + 2]
                bvy += nz.ball_velocity * z[k + 3]
            ball = Point(sign * bx, sign * by)
            memory = BallMemory(Point(sign * bvx, sign * bvy))
        g = now.game
        ours = side
        score_ours, score_theirs = (
            (g.score_home, g.score_away) if ours is Side.HOME else (g.score_away, g.score_home)
        )
        pending = g.kickoff_pending and g.phase is not GamePhase.FINISHED
        ready = None
        if g.phase in (GamePhase.INITIAL, GamePhase.READY, GamePhase.SET):
            ready = self.ready_pose(g.kickoff is ours, number)
        perception = Perception(
            time=now.time,
            phase=g.phase,
            me=me,
            teammates=tuple(mates),
            opponents=tuple(opps),
            ball=ball,
            ball_velocity=memory.velocity,
            our_kickoff=pending and g.kickoff is ours,
            score_ours=score_ours,
            score_theirs=score_theirs,
            ready_pose=ready,
            their_kickoff=pending and g.kickoff is not ours,
            time_left=max(0.0, g.half_duration - g.clock),
            half=g.half,
        )
        return perception, memory
