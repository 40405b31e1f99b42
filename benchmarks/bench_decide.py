"""Decision-core speed: cold solve, warm solve and the whole decide, against a naive solve.

Usage: .venv/bin/python benchmarks/bench_decide.py [--repeat N] [--naive-repeat N]

Prints one table: for each configuration the median wall time (ms) of
- ``naive``: value iteration whose disk extremum is a footprint filter (one
  numpy max/min per disk offset per sweep), the way one would write it first;
- ``plain``: our solver as plain value iteration (``rounds=0``: Jacobi sweeps,
  MODEL.md's iterates exactly) from V = 0;
- ``cold``: our solver (sweeps with policy evaluation between them, see
  ``soccermdp.domain.solver``) from V = 0;
- ``warm plain`` / ``warm``: the same two started from the solution of the
  previous cycle (every robot moved 5 cm), as a robot solves in play;
- ``decide``: the whole typed decision (solve from V = 0, all kicks, roles,
  every positioning robot), what a robot calls every cycle;
- ``json``: ``soccermdp.decide`` on a dict: MODEL.md's objects, the value grids as numpy arrays;
and the ratios naive / cold and warm plain / warm.  The process is pinned to one core.  Grid geometry
(cell centres, reach spans) is built once per configuration and cached, as a
robot does for its fixed configuration; ``setup`` reports that one-off cost.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from soccermdp import decide as decide_json
from soccermdp.domain import mdp
from soccermdp.domain.config import VALUE_TOLERANCE, DecisionParams, FieldSpec
from soccermdp.domain.decision import decide
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.grid import Grid, _build, grid_for
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.infra.machine import describe

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Config:
    name: str
    field: FieldSpec
    params: DecisionParams
    robots: int


CONFIGS = (
    Config("spl2009 6x4 @0.5 m", FieldSpec(6.0, 4.0, 1.4), DecisionParams(cell=0.5), 3),
    Config(
        "9x6 @0.25 m",
        FieldSpec(9.0, 6.0, 1.5),
        DecisionParams(cell=0.25, kicks=(1.125, 2.25, 3.375, 4.5)),
        5,
    ),
    Config(
        "9x6 @0.1 m",
        FieldSpec(9.0, 6.0, 1.5),
        DecisionParams(cell=0.1, kicks=(1.125, 2.25, 3.375, 4.5)),
        5,
    ),
)


def situation(cfg: Config, rng: np.random.Generator, jitter: float = 0.0) -> Situation:
    """A plausible game: own robots spread over the field, opponents too, goalies in goal."""
    f = cfg.field
    hx, hy = f.half_length, f.half_width

    def team(sign: float, seed_xy: np.ndarray) -> tuple[RobotState, ...]:
        robots = [RobotState(1, Pose(sign * (hx - 0.2), 0.0, 0.0), goalie=True)]
        for k in range(1, cfg.robots):
            x, y = seed_xy[k]
            robots.append(RobotState(k + 1, Pose(float(x), float(y), 0.0)))
        return tuple(robots)

    own_xy = rng.uniform((-hx, -hy), (hx, hy), size=(cfg.robots, 2))
    opp_xy = rng.uniform((-hx, -hy), (hx, hy), size=(cfg.robots, 2))
    if jitter:
        own_xy = own_xy + rng.normal(0.0, jitter, own_xy.shape)
        opp_xy = opp_xy + rng.normal(0.0, jitter, opp_xy.shape)
    ball = rng.uniform((-hx * 0.8, -hy * 0.8), (hx * 0.8, hy * 0.8))
    return Situation(
        f, cfg.params, Point(float(ball[0]), float(ball[1])),
        team(-1.0, own_xy), team(1.0, opp_xy),
    )


def situation_json(s: Situation) -> dict[str, object]:
    f = s.field
    return {
        "field": {"length": f.length, "width": f.width, "goal_width": f.goal_width},
        "cell": s.params.cell,
        "kicks": list(s.params.kicks),
        "ball": [s.ball.x, s.ball.y],
        "own": [{"id": r.id, "pose": [r.pose.x, r.pose.y, r.pose.theta], "goalie": r.goalie} for r in s.own],
        "opp": [{"id": r.id, "pose": [r.pose.x, r.pose.y, r.pose.theta], "goalie": r.goalie} for r in s.opp],
    }


def naive_solve(g: Grid, own: np.ndarray, opp: np.ndarray, gamma: float) -> tuple[np.ndarray, int]:
    """Value iteration with a footprint filter: one shifted max/min per disk offset."""
    nx, ny = g.shape
    xx, yy = np.meshgrid(g.xs, g.ys, indexing="ij")
    d = np.min(np.hypot(xx[..., None] - own[:, 0], yy[..., None] - own[:, 1]), axis=-1)
    e = np.min(np.hypot(xx[..., None] - opp[:, 0], yy[..., None] - opp[:, 1]), axis=-1)
    p, q = e / (d + e), d / (d + e)
    r = int(g.r_max / min(g.dx, g.dy)) + 1
    offsets = [
        (a, b)
        for a in range(-r, r + 1)
        for b in range(-r, r + 1)
        if 0 < np.hypot(a * g.dx, b * g.dy) <= g.r_max + 1e-9
    ]
    v0 = np.zeros((nx, ny))
    v1 = np.zeros((nx, ny))
    for it in range(1, 10_000):
        ev = p * v0 + q * v1
        hi_pad = np.full((nx + 2 * r, ny + 2 * r), -np.inf)
        lo_pad = np.full((nx + 2 * r, ny + 2 * r), np.inf)
        hi_pad[r : r + nx, r : r + ny] = ev
        lo_pad[r : r + nx, r : r + ny] = ev
        hi = np.full((nx, ny), -np.inf)
        lo = np.full((nx, ny), np.inf)
        for a, b in offsets:
            np.maximum(hi, hi_pad[r + a : r + a + nx, r + b : r + b + ny], out=hi)
            np.minimum(lo, lo_pad[r + a : r + a + nx, r + b : r + b + ny], out=lo)
        n0 = np.where(g.goal_for, gamma, gamma * hi)
        n1 = np.where(g.goal_against, -gamma, gamma * lo)
        change = max(np.abs(n0 - v0).max(), np.abs(n1 - v1).max())
        v0, v1 = n0, n1
        if change < VALUE_TOLERANCE:
            return np.stack((v0, v1)), it
    raise RuntimeError("naive solve did not converge")


def median_ms(fn: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1e3


def cold_process_ms(repeat: int) -> float:
    exe = ROOT / ".venv" / "bin" / "soccermdp"
    cmd = [str(exe) if exe.exists() else "soccermdp", "decide", str(ROOT / "examples" / "situation.json")]
    subprocess.run(cmd, check=True, capture_output=True)  # make sure the kernel cache is warm
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1e3


def machine() -> str:
    """This machine, in the line every benchmark table prints (:mod:`soccermdp.infra.machine`)."""
    return describe("numpy", "numba", note="pinned to 1")


def measure(cfg: Config, rng: np.random.Generator, seed: int, repeat: int, naive_repeat: int) -> str:
    """One table row for one configuration."""
    s = situation(cfg, rng)
    _build.cache_clear()
    t = time.perf_counter()
    g = grid_for(cfg.field, cfg.params)
    setup_ms = (time.perf_counter() - t) * 1e3
    gamma = cfg.params.gamma
    own, opp = s.own_xy, s.opp_xy
    sol = mdp.solve(g, own, opp, gamma)  # compile / warm caches
    plain = mdp.solve(g, own, opp, gamma, rounds=0)
    naive_v, _ = naive_solve(g, own, opp, gamma)
    err = float(np.max(np.abs(naive_v - np.stack((plain.own, plain.opp)))))
    assert err < 1e-12, f"{cfg.name}: plain and naive solves differ by {err:g}"
    bound = 2 * gamma / (1 - gamma) * VALUE_TOLERANCE  # both within their stopping error of V*
    err = float(np.max(np.abs(naive_v - np.stack((sol.own, sol.opp)))))
    assert err < bound, f"{cfg.name}: fast and naive solves differ by {err:g}"
    naive_ms = median_ms(lambda: naive_solve(g, own, opp, gamma), naive_repeat)
    plain_ms = median_ms(lambda: mdp.solve(g, own, opp, gamma, rounds=0), repeat)
    cold_ms = median_ms(lambda: mdp.solve(g, own, opp, gamma), repeat)
    moved = situation(cfg, np.random.default_rng(seed), jitter=0.05)
    previous = mdp.solve(g, moved.own_xy, moved.opp_xy, gamma)
    warm_plain_ms = median_ms(lambda: mdp.solve(g, own, opp, gamma, previous, rounds=0), repeat)
    warm_ms = median_ms(lambda: mdp.solve(g, own, opp, gamma, previous), repeat)
    warm = mdp.solve(g, own, opp, gamma, previous)
    warm_plain = mdp.solve(g, own, opp, gamma, previous, rounds=0)
    decide(s)
    decide_ms = median_ms(lambda: decide(s), repeat)
    js = situation_json(s)
    decide_json(js)
    json_ms = median_ms(lambda: decide_json(js), max(5, repeat // 5))
    return (
        f"| {cfg.name:20s} | {g.nx:>3d}x{g.ny:<3d} | {plain.iterations:>3d}/{sol.iterations:<3d} "
        f"| {warm_plain.iterations:>3d}/{warm.iterations:<3d} | {setup_ms:6.2f} "
        f"| {naive_ms:8.2f} | {plain_ms:7.3f} | {cold_ms:7.3f} | {warm_plain_ms:10.3f} | {warm_ms:7.3f} "
        f"| {decide_ms:7.3f} | {json_ms:7.3f} | {naive_ms / cold_ms:9.0f}x "
        f"| {warm_plain_ms / warm_ms:15.1f}x |"
    )


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=50, help="runs per fast measurement (median)")
    ap.add_argument("--naive-repeat", type=int, default=3, help="runs of the naive solve (median)")
    ap.add_argument("--seed", type=int, default=7)
    args = ap.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    rng = np.random.default_rng(args.seed)
    print(f"machine: {machine()}")
    print(f"median of {args.repeat} runs (naive: {args.naive_repeat}); times in ms\n")
    header = (
        f"| {'configuration':20s} | {'grid':7s} | sweeps  | warm sw | {'setup':>6s} | {'naive':>8s} "
        f"| {'plain':>7s} | {'cold':>7s} | warm plain | {'warm':>7s} | {'decide':>7s} | {'json':>7s} "
        f"| naive/cold | warm plain/warm |"
    )
    print(header)
    print("|" + "|".join("-" * (len(c)) for c in header.split("|")[1:-1]) + "|")
    for cfg in CONFIGS:
        print(measure(cfg, rng, args.seed, args.repeat, args.naive_repeat))
    cold = cold_process_ms(5)
    print(f"\ncold process `soccermdp decide examples/situation.json`: {cold:.0f} ms (median of 5)")
    print("sweeps: plain / ours; plain and naive values agree to 1e-12 on every configuration, ours")
    print("within both stopping errors (2 gamma / (1 - gamma) x 1e-9)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
