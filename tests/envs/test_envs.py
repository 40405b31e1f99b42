"""PettingZoo and Gymnasium environments: the libraries' own checkers, seeds, frames, actions, shaping."""

from __future__ import annotations

import dataclasses
import math
import warnings
from typing import Any

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test

import soccermdp
import soccermdp.envs as envs
from soccermdp.domain.sim.types import STAND, Side
from soccermdp.envs.core import HEAD, EnvConfig, MatchCore
from soccermdp.errors import InputError


def _rollout(env: Any, seed: int, steps: int) -> list[tuple[dict[str, Any], dict[str, float]]]:
    obs, _ = env.reset(seed=seed)
    for a in env.possible_agents:
        env.action_space(a).seed(seed)
    out: list[tuple[dict[str, Any], dict[str, float]]] = [(obs, {})]
    for _ in range(steps):
        if not env.agents:
            break
        acts = {a: env.action_space(a).sample() for a in env.agents}
        obs, rew, _, _, _ = env.step(acts)
        out.append((obs, rew))
    return out


@pytest.mark.parametrize("config", [{}, {"noise": "realistic", "shaping": True, "robots": 2}])
def test_parallel_env_passes_pettingzoo_api_test(config: dict[str, Any]) -> None:
    env = envs.parallel_env(episode_seconds=15.0, **config)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the API test's warnings are failures here
        parallel_api_test(env, num_cycles=200)
    assert env.possible_agents == [f"{s}_{k}" for s in ("home", "away") for k in range(1, env.core.n + 1)]


def test_parallel_env_passes_pettingzoo_seed_test() -> None:
    parallel_seed_test(lambda: envs.parallel_env(episode_seconds=5.0, noise="realistic"))


@pytest.mark.parametrize("noise", ["perfect", "realistic"])
def test_one_seed_one_episode_bit_for_bit_and_seeds_differ(noise: str) -> None:
    a = _rollout(envs.parallel_env(noise=noise, shaping=True), 7, 60)
    b = _rollout(envs.parallel_env(noise=noise, shaping=True), 7, 60)
    c = _rollout(envs.parallel_env(noise=noise, shaping=True), 8, 60)
    assert len(a) == len(b)
    for (oa, ra), (ob, rb) in zip(a, b, strict=True):
        assert ra == rb
        assert all(np.array_equal(oa[k], ob[k]) for k in oa)
    assert not np.array_equal(a[0][0]["home_2"], c[0][0]["home_2"])  # the placement scatter differs


def test_team_env_registered_and_passes_gymnasium_check_env() -> None:
    assert envs.TEAM_ENV_ID in gymnasium.registry
    for shaping in (False, True):
        env = gymnasium.make(envs.TEAM_ENV_ID, opponent="mdp-aligned", episode_seconds=5.0, shaping=shaping)
        check_env(env.unwrapped)
        obs, info = env.reset(seed=3)
        unwrapped: Any = env.unwrapped
        assert obs.shape == (3 * unwrapped.core.obs_size,)
        assert info["score"] == (0, 0)
        env.close()


def test_team_env_takes_any_team_name_as_opponent() -> None:
    env = gymnasium.make(envs.TEAM_ENV_ID, opponent="tests.infra.brains:echo", episode_seconds=1.0)
    env.reset(seed=0)
    env.step(env.action_space.sample())
    with pytest.raises(InputError, match="unknown team"):
        gymnasium.make(envs.TEAM_ENV_ID, opponent="tiki-taka")


def test_the_still_opponent_stands() -> None:
    env: Any = gymnasium.make(envs.TEAM_ENV_ID, opponent="soccermdp.envs.team:still").unwrapped
    env.reset(seed=1)
    start = [(r.x, r.y, r.theta) for r in env.core.state.robots[3:]]
    for _ in range(20):  # HOME stands too: nobody pushes them
        env.step(np.zeros(env.action_space.shape, dtype=np.float32))
    assert all(r.command == STAND for r in env.core.state.robots[3:])
    assert [(r.x, r.y, r.theta) for r in env.core.state.robots[3:]] == start


def test_observations_are_in_each_robots_own_frame() -> None:
    env = envs.parallel_env(placement=0.2)
    obs, _ = env.reset(seed=11)
    s = env.core.state
    assert s is not None
    hl = env.core.spec.field.half_length
    for k, r in enumerate(s.robots):
        o = obs[f"{r.key.side.value}_{r.key.number}"]
        c, sn = math.cos(r.theta), math.sin(r.theta)

        def body(
            px: float, py: float, c: float = c, sn: float = sn, x: float = r.x, y: float = r.y
        ) -> list[float]:
            return [c * (px - x) + sn * (py - y), -sn * (px - x) + c * (py - y)]

        sign = 1.0 if r.key.side is Side.HOME else -1.0  # first half: HOME attacks +x
        want = [*body(s.ball.x, s.ball.y), 0.0, 0.0, sign * r.x, sign * r.y, sign * c, sign * sn]
        want += [*body(sign * hl, 0.0), *body(-sign * hl, 0.0), 1.0, 0.0, 1.0]
        mates = [q for q in s.robots if q.key.side is r.key.side and q is not r]
        opps = [q for q in s.robots if q.key.side is not r.key.side]
        for q in (*mates, *opps):
            want += body(q.x, q.y)
        np.testing.assert_allclose(o, np.array(want, dtype=np.float32), rtol=1e-6, atol=1e-6)
        assert k < len(s.robots)


def test_the_perception_path_agrees_with_the_exact_one_without_noise() -> None:
    exact = MatchCore(EnvConfig(placement=0.2))
    slow = MatchCore(EnvConfig(placement=0.2))
    slow.exact = False  # the per-robot Perceiver path the noisy profiles take, fed perfect noise
    for core in (exact, slow):
        core.reset(5)
    rng = np.random.default_rng(0)
    for _ in range(30):
        acts = rng.uniform(-1, 1, size=(6, 4))
        for core in (exact, slow):
            core.step({k: core.command(acts[i]) for i, k in enumerate(core.keys)})
        every = range(6)
        np.testing.assert_allclose(exact.observations(every), slow.observations(every), atol=1e-5)


def test_actions_map_onto_the_body_limits() -> None:
    core = MatchCore(EnvConfig())
    b = core.spec.body
    full = core.command(np.array([1.0, 1.0, 1.0, 1.0]))
    assert (full.vx, full.vy, full.omega) == (b.max_forward, b.max_sideways, b.max_turn)
    assert full.kick is not None
    assert full.kick.distance == core.spec.max_kick
    back = core.command(np.array([-1.0, -0.5, -1.0, -0.2]))
    assert (back.vx, back.vy, back.omega, back.kick) == (
        -b.max_backward,
        -0.5 * b.max_sideways,
        -b.max_turn,
        None,
    )
    wild = core.command(np.array([np.nan, 7.0, -7.0, np.nan]))
    assert (wild.vx, wild.vy, wild.omega, wild.kick) == (0.0, b.max_sideways, -b.max_turn, None)


def _reference_phi(env: Any) -> float:
    """HOME's Phi from soccermdp.decide's value grid: EV at the ball, interpolated in plain Python."""
    s = env.core.state
    n = env.core.n
    rob = [{"id": r.key.number, "pose": [r.x, r.y, r.theta]} for r in s.robots]
    out = soccermdp.decide({"ball": [s.ball.x, s.ball.y], "own": rob[:n], "opp": rob[n:]})
    v = out["value"]
    xs, ys, own, opp = list(v["x"]), list(v["y"]), np.asarray(v["own"]), np.asarray(v["opp"])

    def interp(layer: np.ndarray, x: float, y: float) -> float:
        def bracket(cs: list[float], z: float) -> tuple[int, float]:
            if z <= cs[0]:
                return 0, 0.0
            if z >= cs[-1]:
                return len(cs) - 2, 1.0
            k = max(i for i in range(len(cs) - 1) if cs[i] <= z)
            return k, (z - cs[k]) / (cs[k + 1] - cs[k])

        i, tx = bracket(xs, x)
        j, ty = bracket(ys, y)
        return float(
            (1 - tx) * (1 - ty) * layer[i, j]
            + tx * (1 - ty) * layer[i + 1, j]
            + (1 - tx) * ty * layer[i, j + 1]
            + tx * ty * layer[i + 1, j + 1]
        )

    bx, by = s.ball.x, s.ball.y
    d = min(math.hypot(bx - r.x, by - r.y) for r in s.robots[:n])
    e = min(math.hypot(bx - r.x, by - r.y) for r in s.robots[n:])
    p = 0.5 if d + e == 0 else e / (d + e)
    return p * interp(own, bx, by) + (1 - p) * interp(opp, bx, by)


def test_shaping_is_exactly_gamma_phi_next_minus_phi() -> None:
    gamma = 0.97
    env = envs.parallel_env(shaping=True, gamma=gamma, episode_seconds=8.0)
    plain = envs.parallel_env(shaping=False, episode_seconds=8.0)
    _, infos = env.reset(seed=2)
    plain.reset(seed=2)
    phi = infos["home_1"]["potential"]
    assert abs(phi - _reference_phi(env)) < 1e-8
    rng = np.random.default_rng(1)
    steps = 0
    while env.agents:
        acts = {a: rng.uniform(-1, 1, 4).astype(np.float32) for a in env.agents}
        _, rew, term, _, infos = env.step(acts)
        _, goals, _, _, _ = plain.step(acts)
        nxt = infos["home_1"]["potential"]
        if not any(term.values()):
            assert abs(nxt - _reference_phi(env)) < 1e-8
        assert rew["home_2"] - goals["home_2"] == gamma * nxt - phi  # exactly
        assert rew["away_1"] - goals["away_1"] == -(gamma * nxt - phi)
        assert infos["away_3"]["potential"] == -nxt
        phi = nxt
        steps += 1
    assert steps == 80


def test_the_goal_that_ends_an_episode_is_rewarded_and_phi_is_zero_after_it() -> None:
    env: Any = gymnasium.make(
        envs.TEAM_ENV_ID, opponent="chaser", shaping=True, episode_seconds=300.0
    ).unwrapped
    _, info = env.reset(seed=4)
    phi = info["potential"]
    stand = np.zeros(env.action_space.shape, dtype=np.float32)
    for _ in range(3000):
        _, reward, terminated, _, info = env.step(stand)
        if terminated:
            break
        phi = info["potential"]
    assert terminated  # the chaser scores against robots that stand still
    assert info["score"] == (0, 1)
    assert info["potential"] == 0.0
    assert reward == -1.0 + env.config.gamma * 0.0 - phi


def test_rgb_array_renders_the_field_from_the_figure_code() -> None:
    env = envs.parallel_env(render_mode="rgb_array")
    env.reset(seed=0)
    img = env.render()
    assert img is not None
    assert img.dtype == np.uint8
    assert img.ndim == 3
    assert img.shape[2] == 3
    colours = {tuple(c) for c in img.reshape(-1, 3)[::7].tolist()}
    assert (0x2E, 0x7D, 0x32) in colours  # the carpet
    assert envs.parallel_env().render() is None  # no render mode: nothing


def test_bad_configuration_is_an_input_error() -> None:
    with pytest.raises(InputError, match="episode_seconds"):
        envs.parallel_env(episode_seconds=0.0)
    with pytest.raises(InputError, match="noise"):
        envs.parallel_env(noise="loud")
    assert HEAD == 15


def test_the_engine_hooks_of_the_envs_agree_with_the_state() -> None:
    """``Engine.advance`` takes a list in state order as it takes the mapping; ``Engine.arrays``
    holds exactly the state's values (what the observations are built from)."""
    a, b = MatchCore(EnvConfig(placement=0.2)), MatchCore(EnvConfig(placement=0.2))
    a.reset(3)
    b.reset(3)
    assert a.state is not None
    assert a.engine.arrays(a.state) is None  # not a state the engine made
    rng = np.random.default_rng(2)
    for _ in range(40):
        cmds = a.commands(rng.uniform(-1, 1, size=(6, 4)))
        sa, _, _, _ = a.step(cmds)
        sb, _, _, _ = b.step(dict(zip(b.keys, cmds, strict=True)))
        assert sa == sb
        made = a.engine.arrays(sa)
        assert made is not None
        bodies, rob, kick_ticks = made
        assert bodies[:4].tolist() == [sa.ball.x, sa.ball.y, sa.ball.vx, sa.ball.vy]
        for i, r in enumerate(sa.robots):
            assert bodies[4 + 4 * i : 6 + 4 * i].tolist() == [r.x, r.y]
            assert rob[i, 0] == r.theta
            assert (kick_ticks[i] > 0) == (r.kick_left > 0.0)
        copy = dataclasses.replace(sa)  # equal, but not the engine's: observations from its fields
        assert a.engine.arrays(copy) is None
        np.testing.assert_array_equal(a.observations(range(6)), a._exact(copy))
    with pytest.raises(ValueError, match="5 commands for 6 robots"):
        a.step(cmds[:5])
