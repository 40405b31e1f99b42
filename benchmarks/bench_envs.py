"""Environment speed: env steps per second against the raw engine, and the overhead ratio.

    .venv/bin/python benchmarks/bench_envs.py                  # 5 runs of 2000 steps each
    .venv/bin/python benchmarks/bench_envs.py --runs 7 --steps 5000

One env step is one decision period (0.1 s, ten physics ticks) for all six robots of spl2009.
The reference ("raw") plays the very same episodes: each starts from the kick-off state the
environment itself made at its reset (made outside the clock), and the same actions, turned
into commands beforehand (keyed by the state's own key objects, as a match passes them), go
straight to ``Engine.advance`` with the episode's own engine
stream, so both loops simulate the same trajectories (checked: the final states agree) and
restart at the same steps.  The reference also does what a ``soccermdp match`` loop would do
for the robots that are not the learner's: with a noise profile other than ``perfect`` every
robot's perception (as each robot's brain gets it in a match), and with an opponent team its
robots' perception and thinking.  So the overhead is what the environment adds: actions to
commands, observations, rewards and shaping, the API's dictionaries, resets.  It is the median
over runs of env time / raw time - 1 (paired: each run's two loops run back to back on the same
actions) (goal: <= 20 % for the plain PettingZoo env).  Shaping (one ball-control solve per step)
has no counterpart in a match: its row shows what it costs.
Times are CPU seconds of the process (``time.process_time``), so other load on a shared machine
disturbs them less than wall time; medians of ``--runs`` runs, pinned to one core when the OS
allows it.
"""

from __future__ import annotations

import argparse
import gc
import os
import statistics
import time
from collections import deque
from collections.abc import Generator
from typing import Any

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import gymnasium
import numpy as np

import soccermdp.envs as envs
from soccermdp.domain.sim.perception import BallMemory
from soccermdp.domain.sim.state import SimState
from soccermdp.domain.sim.types import Brain
from soccermdp.envs.core import EnvConfig, MatchCore
from soccermdp.infra.machine import describe
from soccermdp.infra.team_loader import resolve_team


def machine() -> str:
    """This machine, in the line every benchmark table prints (:mod:`soccermdp.infra.machine`)."""
    return describe("numpy", "pymunk", "gymnasium", "pettingzoo")


#: CPU seconds of this process: what the env costs, less disturbed by other load on a shared machine
#: than wall time (the runs are single-threaded: NUMBA_NUM_THREADS=1, one core).
_clock = time.process_time


#: A timed loop: yields its CPU seconds so far after set-up and every ``chunk`` steps (its set-up
#: untimed), returns its final state.
Loop = Generator[float, None, SimState]


def _settle() -> None:
    """Before a timed loop: collect, then freeze what exists, so that neither loop pays for the
    garbage collector walking the other's set-up (the raw loop's commands made beforehand)."""
    gc.unfreeze()
    gc.collect()
    gc.freeze()


def _actions(steps: int, agents: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-1.0, 1.0, size=(steps, agents, 4)).astype(np.float32)


def _kwargs(config: EnvConfig) -> dict[str, Any]:
    return {f: getattr(config, f) for f in config.__dataclass_fields__}


class Env:
    """One row's environment: made, reset and stepped the same way on both sides."""

    def __init__(self, config: EnvConfig, opponent: str | None) -> None:
        self.opponent = opponent
        if opponent is None:
            self.env: Any = envs.parallel_env(**_kwargs(config))
        else:
            self.env = gymnasium.make(envs.TEAM_ENV_ID, opponent=opponent, **_kwargs(config)).unwrapped
        self.core: MatchCore = self.env.core

    def reset(self, seed: int | None = None) -> None:
        self.env.reset(seed=seed)

    def run(self, acts: np.ndarray, seed: int, chunk: int) -> Loop:
        """``len(acts)`` env steps (resets included); see :data:`Loop`."""
        env, n = self.env, self.core.n
        if self.opponent is None:
            names = env.possible_agents
            per_step: list[Any] = [dict(zip(names, a, strict=True)) for a in acts]
        else:
            per_step = [a[:n].reshape(-1) for a in acts]
        self.reset(seed)
        t = 0.0
        yield t  # set up
        t0 = _clock()
        for i, actions in enumerate(per_step, 1):
            if self.opponent is None:
                env.step(actions)
                if not env.agents:
                    env.reset()
            else:
                _, _, term, trunc, _ = env.step(actions)
                if term or trunc:
                    env.reset()
            if i % chunk == 0:
                t += _clock() - t0
                yield t
                t0 = _clock()
        t += _clock() - t0
        yield t
        assert self.core.state is not None
        return self.core.state


def raw_engine(config: EnvConfig, opponent: str | None, acts: np.ndarray, seed: int, chunk: int) -> Loop:
    """The same episodes on ``Engine.advance`` (see the module docstring); see :data:`Loop`."""
    side = Env(config, opponent)
    core = side.core
    team = resolve_team(opponent) if opponent is not None else None
    n = core.n
    learners = 2 * n if team is None else n
    made = [core.commands(list(a[:learners])) for a in acts]  # commands made beforehand
    perceive = core.perceiver.perceive
    noisy = not core.exact
    t = 0.0
    i = 0
    side.reset(seed)
    yield t  # set up
    while True:  # one episode per pass; everything outside the timed loop is set-up
        assert core.state is not None
        assert core.streams is not None
        state, streams, ticks = core.state, core.streams, core.ticks
        keys = list(core.keys)
        history: deque[SimState] = deque([state], maxlen=core.history.maxlen)
        memory = [BallMemory() for _ in keys]
        per_rng = [streams.perception[k] for k in keys]
        brains: list[Brain] = []
        if team is not None:
            brains = [team.make(k.number, core.preset, streams.brains[k]) for k in keys[n:]]
        them = list(range(n, 2 * n)) if team is not None else []
        mine = range(learners) if noisy else range(0)
        advance, engine_rng = core.engine.advance, streams.engine
        steps, done = 0, False
        # robot -> command keyed by the state's own key objects, as a match passes them (the
        # engine's fast path: no hashing); the opponents' commands are added to them
        plans = [dict(zip(keys, c, strict=False)) for c in made[i:]]
        t0 = _clock()
        for cmds in plans:
            for j in mine:  # what each of these robots' brains would get in a match
                _, memory[j] = perceive(history, keys[j], per_rng[j], memory[j])
            for j in them:  # the opponents think, as in Team-v0 and a match
                p, memory[j] = perceive(history, keys[j], per_rng[j], memory[j])
                cmds[keys[j]] = brains[j - n].think(p)[0]
            state = advance(state, cmds, engine_rng, ticks)
            history.append(state)
            steps += 1
            if (i + steps) % chunk == 0:
                t += _clock() - t0
                yield t
                t0 = _clock()
            if steps >= core.max_steps or (state.events and any(e.kind == "goal" for e in state.events)):
                done = True
                break
        t += _clock() - t0
        i += steps
        if i >= len(acts) or not done:
            yield t
            return state
        side.reset()


def paired(raw: Loop, env: Loop, raw_first: bool) -> tuple[float, float, SimState, SimState]:
    """Both loops, interleaved chunk by chunk (so both see the same machine load): CPU seconds
    of each and their final states.  Set-up first, then a garbage collection that freezes what
    exists, so that neither pays for the collector walking the other's set-up."""
    loops = [raw, env] if raw_first else [env, raw]
    times, finals = [0.0, 0.0], [None, None]
    for g in loops:
        next(g)
    _settle()
    live = [True, True]
    while any(live):
        for k, g in enumerate(loops):
            if live[k]:
                try:
                    times[k] = next(g)
                except StopIteration as stop:
                    finals[k], live[k] = stop.value, False
    gc.unfreeze()
    if not raw_first:
        times.reverse()
        finals.reverse()
    assert finals[0] is not None
    assert finals[1] is not None
    return times[0], times[1], finals[0], finals[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--only", default=None, help="only the rows whose label contains this")
    ap.add_argument("--chunk", type=int, default=100, help="steps each loop runs before the other's turn")
    args = ap.parse_args(argv)
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    print(f"machine: {machine()}")
    print(f"{args.runs} runs of {args.steps} env steps (0.1 s each, 3 v 3 spl2009, random actions); medians")
    print()
    rows: list[tuple[str, EnvConfig, str | None]] = [
        ("parallel_env (perfect)", EnvConfig(), None),
        ("parallel_env, shaping", EnvConfig(shaping=True), None),
        ("parallel_env, realistic noise", EnvConfig(noise="realistic"), None),
        ("Team-v0 vs chaser", EnvConfig(), "chaser"),
        ("Team-v0 vs mdp-aligned", EnvConfig(), "mdp-aligned"),
    ]
    if args.only is not None:
        rows = [r for r in rows if args.only in r[0]]
    # warm up: numba's kernels, pymunk, the opponents' first decisions
    for _, cfg, opp in rows:
        a = _actions(50, 6, 0)
        paired(raw_engine(cfg, opp, a, 0, args.chunk), Env(cfg, opp).run(a, 0, args.chunk), True)
    print(
        f"| {'environment':30s} | raw steps/s | env steps/s | overhead | runs' range "
        "| raw us/step | env us/step |"
    )
    print(f"|{'-' * 32}|-------------|-------------|----------|-------------|-------------|-------------|")
    for label, cfg, opp in rows:
        raw_t, env_t = [], []
        for r in range(args.runs):
            acts = _actions(args.steps, 6, r)
            # interleaved chunk by chunk; which goes first alternates
            raw_loop = raw_engine(cfg, opp, acts, r, args.chunk)
            rt, et, rs, es = paired(raw_loop, Env(cfg, opp).run(acts, r, args.chunk), r % 2 == 0)
            if (rs.tick, rs.ball, [q.x for q in rs.robots]) != (es.tick, es.ball, [q.x for q in es.robots]):
                raise AssertionError(f"{label}: the raw loop and the env simulated different matches")
            raw_t.append(rt)
            env_t.append(et)
        raw, env = statistics.median(raw_t), statistics.median(env_t)
        ratios = [e / r - 1.0 for e, r in zip(env_t, raw_t, strict=True)]  # paired per run
        ratio = statistics.median(ratios)
        spread = f"{100 * min(ratios):+.0f}..{100 * max(ratios):+.0f}%"
        n = args.steps
        print(
            f"| {label:30s} | {n / raw:11.0f} | {n / env:11.0f} | {100 * ratio:+7.1f}% | {spread:>11s} "
            f"| {1e6 * raw / n:11.1f} | {1e6 * env / n:11.1f} |",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
