"""Where a whole match's CPU time goes: perception, engine, the brains' decision and its kernels.

    .venv/bin/python benchmarks/bench_stages.py --team mdp-aligned --duration 300
    .venv/bin/python benchmarks/bench_stages.py --team mdp-aligned --field spl2023 --duration 300

Plays whole matches of ``--team`` against itself (realistic noise by default) with a CPU-time
(process time) timer around each stage, and prints each stage's share of the match and its
cost a call.  Stages nest (the kernels are inside ``decide``, ``go_to`` inside the think):
the shares do not add up.  Each timer costs about a microsecond a call, which the nested
stages carry, so read the table for proportions; ``bench_engine.py`` measures the speed.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_engine
from soccermdp.domain import decision, kick_kernels, position_kernels, solver
from soccermdp.domain.config import preset
from soccermdp.domain.sim import engine, perception
from soccermdp.domain.teams import base, mdp

SPENT: dict[str, float] = {}
CALLS: dict[str, int] = {}


def timed(owner: Any, name: str, label: str) -> None:
    """Replace ``owner.name`` by the same function that adds its CPU time to ``label``."""
    f: Callable[..., Any] = getattr(owner, name)
    clock = time.process_time

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        t0 = clock()
        try:
            return f(*args, **kwargs)
        finally:
            SPENT[label] = SPENT.get(label, 0.0) + clock() - t0
            CALLS[label] = CALLS.get(label, 0) + 1

    setattr(owner, name, wrapper)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--team", default="mdp-aligned", help="registry team, both sides (default mdp-aligned)")
    ap.add_argument("--field", default="spl2009", help="field preset (default spl2009)")
    ap.add_argument("--duration", type=float, default=300.0, help="playing time per match, s (default 300)")
    ap.add_argument("--runs", type=int, default=1, help="matches (default 1)")
    ap.add_argument("--noise", default="realistic", help="noise profile (default realistic)")
    args = ap.parse_args(argv)
    # the kernels as the decision core calls them (module attributes, looked up per call)
    timed(solver, "solve_and_kick", "kernel: solve and kick table (solver.solve_and_kick)")
    timed(position_kernels, "position_robot", "kernel: eq. 19 (position_kernels.position_robot)")
    timed(kick_kernels, "aligned_q", "kernel: lining-up price (kick_kernels.aligned_q)")
    timed(decision, "decide", "decide (everything below the situation)")
    timed(mdp, "situation_of", "situation from the perception (mdp.situation_of)")
    timed(mdp, "go_to", "go-to skill of the mdp team's positioning robots")
    timed(base.TeamBrain, "think", "brains: every think (TeamBrain.think)")
    timed(perception.Perceiver, "perceive", "perception (Perceiver.perceive)")
    timed(engine.Engine, "advance", "engine (Engine.advance: physics, controller, referee)")
    p = preset(args.field)
    run = argparse.Namespace(
        home=args.team, away=args.team, duration=args.duration, noise=args.noise, log=False,
        field=args.field, robots=p.robots_per_team,
    )
    bench_engine.one_run(argparse.Namespace(**{**vars(run), "duration": 2.0}), seed=0)  # compile, warm
    SPENT.clear()
    CALLS.clear()
    c0, sim = time.process_time(), 0.0
    for i in range(args.runs):
        sim += bench_engine.one_run(run, seed=i + 1)[0]
    cpu = time.process_time() - c0
    print(f"machine: {bench_engine.machine()}")
    print(
        f"match:   {args.team} v {args.team}, {args.field} {p.robots_per_team} v {p.robots_per_team}, "
        f"{args.duration:g} s, noise {args.noise}, {args.runs} run(s): {cpu:.2f} s CPU for {sim:.0f} s "
        f"simulated ({sim / cpu:.0f}x real time per CPU s, timers included)"
    )
    print(f"\n{'share':>6} {'us a call':>10} {'calls a match':>14}  stage")
    for label, spent in sorted(SPENT.items(), key=lambda kv: -kv[1]):
        n = CALLS[label]
        print(f"{100 * spent / cpu:5.1f}% {1e6 * spent / n:10.1f} {n / args.runs:14.0f}  {label}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
