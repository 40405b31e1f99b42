"""Train a small policy on soccermdp/Team-v0 with stable-baselines3's PPO, and plot its learning curve.

    python -m venv venv-sb3 && venv-sb3/bin/pip install torch stable-baselines3 -e '.[rl]'  # CPU torch
    venv-sb3/bin/python examples/train_ppo.py --out docs/figures/ppo_learning_curve.png \
        --json docs/figures/ppo_learning_curve.json

The defaults are the run of docs/envs.md ("Training example", which also says why the first
version of this script did not learn and what was tried): three robots a side (twelve action
numbers), the learner kicking off, 20 s episodes, against ``soccermdp.envs.team:still`` (a team
that stands where the referee put it), with the ball-control value as potential-based shaping
(docs/envs.md, "Rewards and shaping"), each action held for 0.5 s (``--repeat 5``), observations
normalised by a running mean (SB3's ``VecNormalize``; rewards not rescaled), and PPO's defaults
but 512 decisions per update.

Every ``--eval-every`` steps the policy (deterministic) plays the same ``--eval-episodes``
episodes (fixed seeds 10000, 10001, ...), and so, once, do two baselines on the same seeds: a
uniformly random policy (seeded) and a team that stands still.  The plot shows the evaluation
goal difference and shaped return per episode against the training steps, with both baselines;
the numbers are printed as JSON (and written next to the plot with ``--json``).

Seeds: ``--seed`` seeds PPO (torch, numpy) and the training environment; the evaluation seeds
are fixed.  torch runs on one thread.  stable-baselines3 and torch are not dependencies of
soccermdp: install them yourself (above; torch's CPU build is enough).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

import soccermdp.envs  # registers soccermdp/Team-v0

EVAL_SEED0 = 10_000


class Repeat(gymnasium.Wrapper):  # type: ignore[type-arg]
    """Hold each action for ``k`` environment steps (0.1 s each); the reward is their discounted sum.

    ``sum_i gamma^i r_i`` over the held steps, so with the learner's discount ``gamma^k`` per
    decision the shaping stays potential-based: the shaping terms add up to ``gamma^k Phi' - Phi``.
    ``info["steps"]``: the environment steps this decision took (fewer at the episode's end);
    ``info["plain_reward"]``: their rewards' plain sum (what the evaluation adds up).
    """

    def __init__(self, env: Any, k: int, gamma: float) -> None:
        super().__init__(env)
        self.k, self.gamma = k, gamma

    def step(self, action: Any) -> Any:
        total, plain, scale, steps = 0.0, 0.0, 1.0, 0
        while True:
            obs, r, term, trunc, info = self.env.step(action)
            steps += 1
            total += scale * float(r)
            plain += float(r)
            scale *= self.gamma
            if term or trunc or steps == self.k:
                break
        info["steps"] = steps
        info["plain_reward"] = plain
        return obs, total, term, trunc, info


def make_env(args: argparse.Namespace) -> Any:
    env = gymnasium.make(
        soccermdp.envs.TEAM_ENV_ID,
        opponent=args.opponent,
        robots=args.robots,
        episode_seconds=args.episode_seconds,
        kickoff=args.kickoff,
        shaping=True,
        gamma=args.gamma,
    )
    return Repeat(env, args.repeat, args.gamma) if args.repeat > 1 else env


def evaluate(env: Any, policy: Any, episodes: int) -> dict[str, float]:
    """``policy(obs) -> action`` on the fixed evaluation seeds: mean goal difference, goals, return."""
    diff, scored, conceded, ret = [], 0, 0, []
    for i in range(episodes):
        obs, _ = env.reset(seed=EVAL_SEED0 + i)
        done, total, info = False, 0.0, {}
        while not done:
            obs, r, term, trunc, info = env.step(policy(obs))
            total += float(info.get("plain_reward", r))
            done = term or trunc
        h, a = info["score"]
        scored, conceded = scored + h, conceded + a
        diff.append(h - a)
        ret.append(total)
    return {
        "goal_difference": float(np.mean(diff)),
        "goals_for": scored,
        "goals_against": conceded,
        "return": float(np.mean(ret)),
    }


def plot(curve: list[dict[str, Any]], baselines: dict[str, dict[str, float]], out: Path, title: str) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8.0, 4.2), dpi=100)
    FigureCanvasAgg(fig)
    steps = [c["steps"] for c in curve]
    for k, (key, label) in enumerate(
        [("goal_difference", "goal difference per episode"), ("return", "shaped return per episode")]
    ):
        ax = fig.add_subplot(1, 2, k + 1)
        ax.plot(steps, [c[key] for c in curve], "o-", label="PPO (deterministic)")
        for name, style, what in (("random", "--", "random policy"), ("still", ":", "standing team")):
            ax.axhline(baselines[name][key], color="grey", ls=style, label=what)
        ax.set_xlabel("training steps (0.1 s each)")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(str(out))


def _title(a: dict[str, Any], minutes: float) -> str:
    return (
        f"PPO on soccermdp/Team-v0, {a['robots']} v {a['robots']} against {a['opponent']}, shaping, "
        f"{float(a['episode_seconds']):g} s episodes,\nactions held {a['repeat']} steps, seed {a['seed']}; "
        f"deterministic policy on {a['eval_episodes']} fixed seeds; {minutes:.0f} CPU min"
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=400_000, help="env steps to train (default 400000)")
    ap.add_argument("--opponent", default="soccermdp.envs.team:still", help="the AWAY team")
    ap.add_argument("--robots", type=int, default=3, help="robots a side (default 3)")
    ap.add_argument("--episode-seconds", type=float, default=20.0, help="episode cut, s (default 20)")
    ap.add_argument("--kickoff", default="home", help="home, away or alternate (default home)")
    ap.add_argument("--gamma", type=float, default=0.99, help="discount per 0.1 s step (default 0.99)")
    ap.add_argument("--repeat", type=int, default=5, help="env steps each action is held (default 5: 0.5 s)")
    ap.add_argument("--norm-reward", action="store_true", help="also scale rewards (VecNormalize)")
    ap.add_argument("--n-steps", type=int, default=512, help="PPO's decisions per update (default 512)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--eval-every", type=int, default=50_000, help="env steps (default 50000)")
    ap.add_argument("--eval-episodes", type=int, default=20)
    ap.add_argument("--no-normalize", action="store_true", help="raw observations (no VecNormalize)")
    ap.add_argument("--out", type=Path, default=Path("ppo_learning_curve.png"), help="the learning curve PNG")
    ap.add_argument("--json", type=Path, default=None, help="write the numbers here too")
    ap.add_argument("--plot-from", type=Path, default=None, help="only plot the lines a run printed")
    args = ap.parse_args(argv)
    if args.plot_from is not None:  # a --json file, or the lines a run printed
        text = args.plot_from.read_text()
        try:
            done = json.loads(text)
            base, points, a = done["baselines"], done["curve"], done["args"]
            title = _title(a, points[-1]["cpu_minutes"])
        except (json.JSONDecodeError, KeyError):
            lines = [json.loads(x) for x in text.splitlines() if x.startswith("{")]
            base = next(x["baselines"] for x in lines if "baselines" in x)
            points = [x for x in lines if "goal_difference" in x]
            title = f"{args.plot_from.name}: {points[-1]['cpu_minutes']:.0f} CPU min"
        plot(points, base, args.out, title)
        return 0
    try:
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.callbacks import BaseCallback
        from stable_baselines3.common.monitor import Monitor
        from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
    except ImportError:
        print("train_ppo.py: needs torch and stable-baselines3 (see its docstring)", file=sys.stderr)
        return 2
    torch.set_num_threads(1)
    t0 = time.process_time()
    ev = make_env(args)
    act_dim = ev.action_space.shape[0]
    rng = np.random.default_rng(args.seed)

    def uniform(_obs: np.ndarray) -> np.ndarray:
        return rng.uniform(-1.0, 1.0, act_dim).astype(np.float32)

    baselines = {
        "random": evaluate(ev, uniform, args.eval_episodes),
        "still": evaluate(ev, lambda _o: np.zeros(act_dim, dtype=np.float32), args.eval_episodes),
    }
    print(json.dumps({"baselines": baselines}), flush=True)

    def train_env() -> Any:
        env = Monitor(make_env(args))
        env.reset(seed=args.seed)
        return env

    venv: Any = DummyVecEnv([train_env])
    venv.seed(args.seed)
    if not args.no_normalize:
        gk = args.gamma**args.repeat
        venv = VecNormalize(venv, norm_obs=True, norm_reward=args.norm_reward, clip_obs=10.0, gamma=gk)
    # one decision holds its action for --repeat steps: the learner's discount per decision
    model = PPO(
        "MlpPolicy",
        venv,
        seed=args.seed,
        verbose=0,
        gamma=args.gamma**args.repeat,
        n_steps=args.n_steps,
        device="cpu",
    )
    curve: list[dict[str, Any]] = []

    def policy(obs: np.ndarray) -> np.ndarray:
        if isinstance(venv, VecNormalize):
            obs = venv.normalize_obs(obs)
        action, _ = model.predict(obs, deterministic=True)
        return np.asarray(action)

    def record(steps: int) -> None:
        point = {"steps": steps, **evaluate(ev, policy, args.eval_episodes)}
        point["cpu_minutes"] = round((time.process_time() - t0) / 60.0, 2)
        curve.append(point)
        print(json.dumps(point), flush=True)

    class Every(BaseCallback):  # type: ignore[misc]
        """Counts environment steps (a decision holds for --repeat of them); evaluates, stops."""

        env_steps = 0
        next_eval = args.eval_every

        def _on_step(self) -> bool:
            Every.env_steps += int(self.locals["infos"][0].get("steps", 1))
            if Every.env_steps >= Every.next_eval:
                Every.next_eval += args.eval_every
                record(Every.env_steps)
            return Every.env_steps < args.steps

    record(0)
    model.learn(total_timesteps=args.steps, callback=Every())
    if curve[-1]["steps"] != Every.env_steps:
        record(Every.env_steps)
    mins = (time.process_time() - t0) / 60.0
    title = _title({k: str(v) for k, v in vars(args).items()}, mins)
    plot(curve, baselines, args.out, title)
    summary = {
        "args": {k: str(v) for k, v in vars(args).items()},
        "baselines": baselines,
        "curve": curve,
        "cpu_minutes": round(mins, 1),
    }
    if args.json is not None:
        args.json.write_text(json.dumps(summary, indent=1) + "\n")
    print(json.dumps({"cpu_minutes": round(mins, 1), "final": curve[-1]}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
