"""``gymnasium.make("soccermdp/Team-v0", opponent="mdp-aligned", ...)``: one learner plays a whole team.

The learner is HOME: its action is every robot's normalised ``[vx, vy, omega, kick]`` one after the
other (robot 1, the goalie, first), its observation every robot's observation of the PettingZoo
environment, concatenated.  AWAY is ``opponent``, any team name (built-in, ``package.module:factory``
or installed), each robot thinking on its own perception as in a match.  Reward: HOME's reward of
the PettingZoo environment (goals, plus the optional shaping).  docs/envs.md has the details.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from soccermdp.domain.config import Preset
from soccermdp.domain.sim.types import STAND, Annotation, Brain, Perception, RobotCommand
from soccermdp.envs.core import EnvConfig, MatchCore
from soccermdp.infra.team_loader import resolve_team


class Still:
    """A robot that stands where the referee put it: the weakest opponent, for a first curriculum."""

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        return STAND, Annotation(role="G" if perception.me.goalie else "P")


def still(number: int, preset: Preset, rng: np.random.Generator) -> Still:
    """Stands where the referee put it (``opponent="soccermdp.envs.team:still"``)."""
    return Still()


class TeamEnv(gymnasium.Env[np.ndarray, np.ndarray]):
    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 10}  # noqa: RUF012

    def __init__(self, opponent: str = "chaser", render_mode: str | None = None, **config: Any) -> None:
        self.config = EnvConfig(**config)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None")
        self.render_mode = render_mode
        self.opponent = resolve_team(opponent)
        self.core = MatchCore(self.config)
        n = self.core.n
        low = np.tile(self.core.obs_low, n)
        self.observation_space = spaces.Box(low, np.tile(self.core.obs_high, n), dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(4 * n,), dtype=np.float32)
        self._home = range(n)
        self._away = range(n, 2 * n)
        self._brains: list[Brain] = []  # AWAY's robots, in state order

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(0, 2**63 - 1))
        core = self.core
        core.reset(episode_seed)
        assert core.streams is not None
        self._brains = [
            self.opponent.make(core.keys[i].number, core.preset, core.streams.brains[core.keys[i]])
            for i in self._away
        ]
        return core.observations(self._home).reshape(-1), self._info()

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        core = self.core
        made = core.commands(np.asarray(action, dtype=np.float64).reshape(core.n, 4).tolist())
        perceive = core.perceive
        for i, brain in zip(self._away, self._brains, strict=True):
            made.append(brain.think(perceive(i))[0])
        state, reward, terminated, truncated = core.step(made)
        if core.potential is not None:
            phi = 0.0 if terminated else core.home_potential(state)
            reward += self.config.gamma * phi - core.phi
            core.phi = phi
        obs = core.observations(self._home).reshape(-1)
        return obs, float(reward), terminated, truncated and not terminated, self._info()

    def _info(self) -> dict[str, Any]:
        g = self.core.state.game if self.core.state is not None else None
        info: dict[str, Any] = {"score": (g.score_home, g.score_away) if g is not None else (0, 0)}
        if self.core.potential is not None:
            info["potential"] = self.core.phi
        return info

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array":
            return None
        from soccermdp.envs.render import render_state

        assert self.core.state is not None
        return render_state(self.core.state, self.core.spec)
