"""What the PettingZoo and the Gymnasium environments share: a match stepped one decision at a time.

Built on the engine's functional step (:meth:`Engine.advance`: state, commands, rng -> state):
an environment step holds every robot's command for one decision period (0.1 s, ten physics
ticks), as a robot's brain does in ``soccermdp match``.  An episode starts in PLAYING from the
standard kick-off (the referee's placement scatter drawn from the episode's seed), ends
(``terminated``) at the first goal and is cut (``truncated``) after ``episode_seconds``; the
referee's other rules (ball out, stuck ball) apply as in a match.  Spaces and rewards are
documented in docs/envs.md.

Observations are in each robot's own *body frame* (x forward, y left), plus its pose in its
team's frame (it attacks +x); with the ``perfect`` noise profile they come from the true state,
vectorised over all robots; other profiles go through the match's :class:`Perceiver` (noise,
latency, missed detections), one robot at a time.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import Preset, preset
from soccermdp.domain.fastnew import maker
from soccermdp.domain.potential import Potential
from soccermdp.domain.sim.engine import Engine
from soccermdp.domain.sim.match import MatchStreams, match_streams, placement_rng
from soccermdp.domain.sim.noise import NoiseProfile, noise_profile
from soccermdp.domain.sim.perception import BallMemory, Perceiver
from soccermdp.domain.sim.scenario import Scenario, placed, scenario_state
from soccermdp.domain.sim.spec import SimSpec, check_robots, sim_spec
from soccermdp.domain.sim.state import SimState
from soccermdp.domain.sim.types import KickCommand, Perception, RobotCommand, RobotKey, Side
from soccermdp.envs.observe import observe
from soccermdp.errors import InputError

#: Ball speeds (m/s) beyond this are clipped in observations (a 3 m kick starts at ~1.8 m/s).
MAX_BALL_SPEED = 10.0
#: Observation entries before the teammates and opponents (see docs/envs.md).
HEAD = 15
_command = maker(RobotCommand)  # RobotCommand(vx, vy, omega, kick), built faster (fastnew)
_kick = maker(KickCommand)


@dataclass(frozen=True, slots=True)
class EnvConfig:
    """Everything an environment is made from (keyword arguments of ``parallel_env`` / ``make``)."""

    field: str = "spl2009"
    #: Robots per team (None: the preset's).
    robots: int | None = None
    noise: str = "perfect"
    #: An episode is cut after this much playing time (s).
    episode_seconds: float = 60.0
    #: Potential-based shaping by the ball-control value (docs/envs.md); off: goals only.
    shaping: bool = False
    #: The discount of the shaping term, gamma Phi(s') - Phi(s): the learner's own discount.
    gamma: float = 0.99
    #: Scatter (m) of the robots' kick-off positions at reset, drawn from the episode's seed.
    placement: float = 0.05
    #: The team that kicks off: "home", "away", or "alternate" (by episode).
    kickoff: str = "home"

    def __post_init__(self) -> None:
        if not math.isfinite(self.episode_seconds) or not 0.0 < self.episode_seconds <= 3600.0:
            raise InputError("episode_seconds", f"must be in (0, 3600], got {self.episode_seconds!r}")
        if not math.isfinite(self.gamma) or not 0.0 < self.gamma <= 1.0:
            raise InputError("gamma", f"must lie in (0, 1], got {self.gamma!r}")
        if not math.isfinite(self.placement) or not 0.0 <= self.placement <= 0.5:
            raise InputError("placement", f"must be in [0, 0.5] m, got {self.placement!r}")
        if self.robots is not None:
            check_robots(self.robots)
        if self.kickoff not in ("home", "away", "alternate"):
            raise InputError("kickoff", f"expected home, away or alternate, got {self.kickoff!r}")
        preset(self.field, "field")
        noise_profile(self.noise, "noise")


def agent_name(key: RobotKey) -> str:
    """``home_1`` ... ``away_3``."""
    return f"{key.side.value}_{key.number}"


class MatchCore:
    """One match, stepped a decision period at a time; observations for every robot."""

    def __init__(self, config: EnvConfig) -> None:
        self.config = config
        self.preset: Preset = preset(config.field, "field")
        self.spec: SimSpec = sim_spec(self.preset, config.robots)
        self.noise: NoiseProfile = noise_profile(config.noise, "noise")
        self.engine = Engine(self.spec, self.noise.actuation)
        self.perceiver = Perceiver(self.spec, self.noise.perception)
        self.exact = self.noise.name == "perfect"
        n = self.spec.robots_per_team
        self.n = n
        self.ticks = round(0.1 * self.spec.physics_hz)
        self.keys = tuple(RobotKey(s, k) for s in (Side.HOME, Side.AWAY) for k in range(1, n + 1))
        self.key_index = {id(k): i for i, k in enumerate(self.keys)}
        self.obs_size = HEAD + 2 * (n - 1) + 2 * n
        f, b = self.spec.field, self.spec.body
        reach = math.hypot(f.length + 2 * self.spec.border, f.width + 2 * self.spec.border)
        ex, ey = f.half_length + self.spec.border, f.half_width + self.spec.border
        lo = [-reach, -reach, -MAX_BALL_SPEED, -MAX_BALL_SPEED, -ex, -ey, -1, -1]
        lo += [-reach] * 4 + [0.0, 0.0, 0.0] + [-reach] * (self.obs_size - HEAD)
        self.obs_low = np.array(lo, dtype=np.float32)
        self.obs_high = -self.obs_low
        self.obs_high[HEAD - 3 : HEAD] = 1.0
        #: Per agent: the state indices of its teammates and of its opponents, by number.
        rows = []
        for i, k in enumerate(self.keys):
            base = 0 if k.side is Side.HOME else n
            other = n - base
            rows.append([base + j for j in range(n) if base + j != i] + [other + j for j in range(n)])
        self.others = np.array(rows, dtype=np.int64).reshape(2 * n, 2 * n - 1)
        self._bounds = np.stack([self.obs_low, self.obs_high])
        self._obs_shape = (2 * n, self.obs_size)
        self._half_length = f.half_length
        self._not_kicking = np.zeros(2 * n, dtype=np.int64)
        self.max_kick = self.spec.max_kick
        self._limits = (b.max_forward, b.max_backward, b.max_sideways, b.max_turn, self.max_kick)
        self.potential = Potential(self.spec.field, self.preset.decision) if config.shaping else None
        self.episodes = 0
        self.state: SimState | None = None
        self.steps = 0
        self.max_steps = max(1, math.ceil(config.episode_seconds / 0.1 - 1e-9))
        self.streams: MatchStreams | None = None
        self.history: deque[SimState] = deque(maxlen=2)
        self.memory: list[BallMemory] = []
        self.last_ball: list[tuple[float, float]] = []
        self.phi = 0.0
        self._perception_rngs: list[np.random.Generator] = []

    # ------------------------------------------------------------------ episode
    def reset(self, seed: int) -> SimState:
        """The kick-off of a new episode, everything random drawn from ``seed``."""
        c = self.config
        if c.kickoff == "alternate":
            kickoff = Side.HOME if self.episodes % 2 == 0 else Side.AWAY
        else:
            kickoff = Side(c.kickoff)
        self.episodes += 1
        # the referee's half time never comes within an episode
        start = scenario_state(
            self.spec, Scenario(ball=(0.0, 0.0), kickoff=kickoff), 2.0 * c.episode_seconds + 10.0
        )
        self.streams = match_streams(seed, self.keys)
        if c.placement > 0.0:
            start = placed(start, c.placement, placement_rng(seed))
        self.keys = tuple(r.key for r in start.robots)  # the state's own key objects (fast paths)
        self.key_index = {id(k): i for i, k in enumerate(self.keys)}
        self._perception_rngs = [self.streams.perception[k] for k in self.keys]
        self.state = start
        self.steps = 0
        keep = max(2, math.ceil(self.noise.perception.latency / 0.1) + 2)
        self.history = deque([start], maxlen=keep)
        self.memory = [BallMemory() for _ in self.keys]
        self.last_ball = [(0.0, 0.0) for _ in self.keys]
        self.phi = self.home_potential(start) if self.potential is not None else 0.0
        return start

    def command(self, action: np.ndarray) -> RobotCommand:
        """A normalised action [vx, vy, omega, kick] in [-1, 1] as the body's command (docs/envs.md)."""
        return self.commands([action])[0]

    def commands(
        self, actions: Iterable[np.ndarray] | Iterable[Sequence[float]] | np.ndarray
    ) -> list[RobotCommand]:
        """:meth:`command` of every action (an array or four floats): NaN counts as 0, values are
        clipped to [-1, 1].

        Plain Python over the four numbers of each robot: for six robots cheaper than any
        array round trip (benchmarks/bench_envs.py).  A value inside [-1, 1] (every value a
        policy squashed or clipped to the action space gives) takes one chained comparison.
        """
        fwd, back, side, turn, kick_max = self._limits
        cmd, kick = _command, _kick
        out: list[RobotCommand] = []
        add = out.append
        for row in actions:
            vx, vy, w, k = row.tolist() if isinstance(row, np.ndarray) else row
            if not -1.0 <= vx <= 1.0:
                vx = 0.0 if vx != vx else (1.0 if vx > 1.0 else -1.0)
            if not -1.0 <= vy <= 1.0:
                vy = 0.0 if vy != vy else (1.0 if vy > 1.0 else -1.0)
            if not -1.0 <= w <= 1.0:
                w = 0.0 if w != w else (1.0 if w > 1.0 else -1.0)
            vx = vx * fwd if vx >= 0.0 else vx * back
            # NaN > 0 is False: no kick
            add(cmd(vx, vy * side, w * turn, kick((k if k < 1.0 else 1.0) * kick_max) if k > 0.0 else None))
        return out

    def step(
        self, commands: Mapping[RobotKey, RobotCommand] | list[RobotCommand]
    ) -> tuple[SimState, float, bool, bool]:
        """One decision period; (state, HOME's goal reward, terminated, truncated).

        ``commands``: robot -> command, or (cheapest) a list of one command per robot in state
        order, as :meth:`commands` makes it (``Engine.advance`` takes both).

        HOME's goal reward is +1 per goal it scored in the period, -1 per goal it conceded
        (AWAY's is its negation).
        """
        assert self.state is not None
        assert self.streams is not None
        state = self.engine.advance(self.state, commands, self.streams.engine, self.ticks)
        self.state = state
        self.steps += 1
        self.history.append(state)
        goal = 0.0
        scored = False
        for e in state.events:
            if e.kind == "goal" and e.side is not None:
                goal += 1.0 if e.side is Side.HOME else -1.0
                scored = True
        return state, goal, scored, self.steps >= self.max_steps

    # ------------------------------------------------------------- shaping
    def home_potential(self, state: SimState) -> float:
        """Phi of HOME in its own frame (the world frame in the first half); AWAY's is its negation."""
        assert self.potential is not None
        sign = 1.0 if state.home_attacks_positive_x() else -1.0
        n = self.n
        xy = np.array([(r.x, r.y) for r in state.robots], dtype=np.float64).reshape(2 * n, 2) * sign
        b = state.ball
        return self.potential((sign * b.x, sign * b.y), xy[:n], xy[n:])

    # -------------------------------------------------------- observations
    def observations(self, robots: range) -> np.ndarray:
        """One row per robot of ``robots`` (state indices), float32, clipped to the observation space.

        Under noise each call perceives (and draws from the robot's perception stream): ask
        once per step for a robot.
        """
        assert self.state is not None
        if self.exact:
            out = self._exact(self.state)  # clipped by the kernel
            return out if len(robots) == len(self.keys) else out[robots.start : robots.stop]
        out = self._perceived(robots)
        np.clip(out, self.obs_low, self.obs_high, out=out)
        return out

    def true_observations(self) -> np.ndarray:
        """Every robot's observation from the true state (no noise, nothing drawn)."""
        assert self.state is not None
        return self._exact(self.state)

    def _time_left(self) -> float:
        return max(0.0, 1.0 - self.steps / self.max_steps)

    def _exact(self, s: SimState) -> np.ndarray:
        """Every robot's observation from the true state (compiled: :func:`observe`).

        Right after a step the engine's own arrays hold the state (``Engine.arrays``): no
        Python work per robot; otherwise (at a reset) the same arrays are built from ``s``.
        """
        made = self.engine.arrays(s)
        if made is None:
            b = s.ball
            src = [b.x, b.y, b.vx, b.vy]
            for q in s.robots:
                src += (q.x, q.y, q.vx, q.vy)  # the velocities are not read
            bodies = np.array(src)
            rob = np.array([q.theta for q in s.robots]).reshape(-1, 1)
            kicking = np.array([1 if q.kick_left > 0.0 else 0 for q in s.robots], dtype=np.int64)
        else:
            bodies, rob, ticks = made
            kicking = self._not_kicking if not any(ticks) else np.array(ticks, dtype=np.int64)
        out = np.empty(self._obs_shape, dtype=np.float32)
        flip = 1.0 if s.home_attacks_positive_x() else -1.0
        left = 1.0 - self.steps / self.max_steps  # _time_left(), inline
        if left < 0.0:
            left = 0.0
        hl = self._half_length
        observe(bodies, rob, kicking, flip, hl, left, self.n, self.others, self._bounds, out)
        return out

    def _perceived(self, robots: range) -> np.ndarray:
        assert self.state is not None
        assert self.streams is not None
        out = np.empty((len(robots), self.obs_size), dtype=np.float32)
        hl = self.spec.field.half_length
        for row_index, i in enumerate(robots):
            p = self.perceive(i)
            if p.ball is not None:
                self.last_ball[i] = (p.ball.x, p.ball.y)
            me = p.me.pose
            c, sn = math.cos(me.theta), math.sin(me.theta)

            def body(
                px: float, py: float, c: float = c, sn: float = sn, mx: float = me.x, my: float = me.y
            ) -> tuple[float, float]:
                dx, dy = px - mx, py - my
                return c * dx + sn * dy, -sn * dx + c * dy

            bx, by = self.last_ball[i]
            v = p.ball_velocity
            row = [
                *body(bx, by),
                c * v.x + sn * v.y,
                -sn * v.x + c * v.y,
                me.x,
                me.y,
                c,
                sn,
                *body(hl, 0.0),
                *body(-hl, 0.0),
                float(p.ball is not None),
                float(self.state.robots[i].kick_left > 0.0),
                self._time_left(),
            ]
            for q in (*p.teammates, *p.opponents):
                row.extend(body(q.pose.x, q.pose.y))
            out[row_index] = row
        return out

    def perceive(self, i: int) -> Perception:
        """Robot ``i``'s perception now (its team frame), as a brain in a match gets it."""
        assert self.streams is not None
        p, self.memory[i] = self.perceiver.perceive(
            self.history, self.keys[i], self._perception_rngs[i], self.memory[i]
        )
        return p
