"""The PettingZoo ``ParallelEnv``: one agent per robot of both teams (docs/envs.md)."""

from __future__ import annotations

import functools
from collections.abc import Mapping
from itertools import repeat
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from soccermdp.domain.sim.types import RobotCommand, RobotKey, Side
from soccermdp.envs.core import EnvConfig, MatchCore, agent_name

METADATA: dict[str, Any] = {"name": "soccermdp_v0", "render_modes": ["rgb_array"], "render_fps": 10}


class SoccerParallelEnv(ParallelEnv):  # type: ignore[misc]
    """Both teams learn (or some agents are driven by code): ``home_1`` ... ``away_3``.

    A team's agents share its reward: +1 for each goal it scores, -1 for each it concedes, plus
    ``gamma Phi(s') - Phi(s)`` with ``shaping=True`` (Phi: the team's ball-control value; 0 after
    the goal that ends the episode).  ``infos[agent]["potential"]`` is Phi(s') of the agent's team.
    """

    metadata = METADATA

    def __init__(self, config: EnvConfig | None = None, render_mode: str | None = None) -> None:
        self.config = config if config is not None else EnvConfig()
        if render_mode is not None and render_mode not in METADATA["render_modes"]:
            raise ValueError(
                f"render_mode must be one of {METADATA['render_modes']} or None, got {render_mode!r}"
            )
        self.render_mode = render_mode
        self.core = MatchCore(self.config)
        self.possible_agents = [agent_name(k) for k in self.core.keys]
        self.agents: list[str] = []
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self._home = {agent_name(k): k.side is Side.HOME for k in self.core.keys}
        self._obs_space = spaces.Box(self.core.obs_low, self.core.obs_high, dtype=np.float32)
        self._act_space = spaces.Box(-1.0, 1.0, shape=(4,), dtype=np.float32)
        self._seeds = np.random.SeedSequence()
        self._all = range(len(self.possible_agents))
        self._stand = np.zeros(4)  # an agent without an action stands
        self._size = len(self.possible_agents)
        self._n = self.core.n
        self._zero = dict.fromkeys(self.possible_agents, 0.0)
        self._false = dict.fromkeys(self.possible_agents, False)
        self._true = dict.fromkeys(self.possible_agents, True)

    @functools.cache  # noqa: B019 - PettingZoo wants the same object every call
    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> spaces.Box:
        return self._act_space

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict[str, Any]]]:
        """A new episode; ``seed`` makes it (and every later episode until the next seed) reproducible."""
        if seed is not None:
            self._seeds = np.random.SeedSequence(seed)
        episode_seed = int(self._seeds.spawn(1)[0].generate_state(1)[0])
        self.core.reset(episode_seed)
        self.agents = list(self.possible_agents)
        obs = self.core.observations(self._all)
        return self._obs_dict(obs), self._infos(self.core.phi)

    def step(
        self, actions: dict[str, np.ndarray]
    ) -> tuple[
        dict[str, np.ndarray], dict[str, float], dict[str, bool], dict[str, bool], dict[str, dict[str, Any]]
    ]:
        core = self.core
        agents = self.agents
        stand = self._stand  # an agent without an action stands
        rows = map(actions.get, agents, repeat(stand))
        if len(agents) == self._size:  # every robot in play (the usual case): state order
            commands: Mapping[RobotKey, RobotCommand] | list[RobotCommand] = core.commands(rows)
        else:
            made = core.commands(rows)
            commands = {core.keys[self._index[a]]: c for a, c in zip(agents, made, strict=True)}
        state, home, terminated, truncated = core.step(commands)
        away = 0.0 - home  # not -home: 0.0, never -0.0, as before
        shaped = core.potential is not None
        if shaped:
            phi = 0.0 if terminated else core.home_potential(state)
            f = self.config.gamma * phi - core.phi
            home, away = home + f, away - f
            core.phi = phi
        obs = dict(zip(self.possible_agents, core.observations(self._all), strict=True))  # row views
        if len(agents) == self._size:
            # copies of prebuilt dicts: no per-agent Python work (a caller may change what it got)
            if shaped or terminated:
                rewards = dict(zip(agents, [home] * self._n + [away] * self._n, strict=True))
            else:
                rewards = self._zero.copy()
            terms = self._true.copy() if terminated else self._false.copy()
            truncs = self._true.copy() if truncated and not terminated else self._false.copy()
        else:
            is_home = self._home
            rewards = {a: home if is_home[a] else away for a in agents}
            terms = dict.fromkeys(agents, terminated)
            truncs = dict.fromkeys(agents, truncated and not terminated)
        infos = self._infos(core.phi)
        if terminated or truncated:
            self.agents = []
        return obs, rewards, terms, truncs, infos

    def _obs_dict(self, obs: np.ndarray) -> dict[str, np.ndarray]:
        return dict(zip(self.possible_agents, obs, strict=True))  # row views; every agent is live

    def _infos(self, phi: float) -> dict[str, dict[str, Any]]:
        if self.core.potential is None:
            return {a: {} for a in self.agents}
        return {a: {"potential": phi if self._home[a] else -phi} for a in self.agents}

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array":
            return None
        from soccermdp.envs.render import render_state

        assert self.core.state is not None
        return render_state(self.core.state, self.core.spec)

    def close(self) -> None:
        return None

    def state(self) -> np.ndarray:
        """Every robot's noise-free observation, stacked (the global state of PettingZoo's API)."""
        return self.core.true_observations().reshape(-1)
