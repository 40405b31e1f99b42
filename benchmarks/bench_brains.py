"""Per-think cost of every team's brain at 3, 5 and 7 a side (median and p99 over many thinks).

Run: ``.venv/bin/python benchmarks/bench_brains.py [--thinks N] [--sizes spl2009,spl2020,spl2023]
[--teams runswift,naodevils,...] [--no-kernel]``.
Perceptions are built by hand (no engine): both teams at their kick-off poses, the ball
drifting across the field and every robot jittering a little per think, so the warm start and
the roles see realistic, changing input.  Every field player of the home team thinks.

A second table times the dominant team's region pick (the costliest baseline kernel) against
the plain numpy version (the reference: ``tests/domain/teams/test_dominant_kernel.py`` checks they
pick the same point), as a ratio.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the tests' reference implementation

from tests.domain.teams.test_dominant_kernel import reference_point

from soccermdp.domain.config import PRESETS, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BodySpec, GamePhase, Perception, SeenRobot
from soccermdp.domain.skills.formation import kickoff_pose
from soccermdp.domain.teams.dominant import receiving_point
from soccermdp.domain.teams.registry import get_team, list_teams
from soccermdp.infra.machine import describe


def layout(preset: Preset) -> tuple[list[tuple[int, float, float]], list[tuple[int, float, float]]]:
    """Both teams at their kick-off poses (the opponents mirrored into our frame)."""
    n = preset.robots_per_team
    own = [(k, kickoff_pose(k, preset.field, False).x, kickoff_pose(k, preset.field, False).y)
           for k in range(1, n + 1)]
    opp = [(k, -kickoff_pose(k, preset.field, True).x, -kickoff_pose(k, preset.field, True).y)
           for k in range(1, n + 1)]
    return own, opp


def perception_for(
    preset: Preset, number: int, t: int, rng: np.random.Generator, own_base: list[tuple[int, float, float]],
    opp_base: list[tuple[int, float, float]],
) -> Perception:
    def seen(n: int, x: float, y: float, theta: float) -> SeenRobot:
        j = rng.normal(0.0, 0.05, 3)
        return SeenRobot(n, Pose(x + j[0], y + j[1], theta + j[2]), goalie=n == 1)

    own = [seen(n, x, y, 0.0) for n, x, y in own_base]
    opp = [seen(n, x, y, math.pi) for n, x, y in opp_base]
    f = preset.field
    ball = Point(0.8 * f.half_length * np.sin(0.01 * t), 0.75 * f.half_width * np.cos(0.013 * t))
    me = next(r for r in own if r.number == number)
    return Perception(
        time=0.1 * t, phase=GamePhase.PLAYING, me=me,
        teammates=tuple(r for r in own if r.number != number), opponents=tuple(opp),
        ball=ball, ball_velocity=Point(0.0, 0.0), our_kickoff=False,
    )


def time_team(preset: Preset, make: object, thinks: int) -> list[float]:
    own_base, opp_base = layout(preset)
    rng = np.random.default_rng(1)
    numbers = [n for n, _, _ in own_base]
    brains = {n: make(n, preset, np.random.default_rng(n)) for n in numbers}  # type: ignore[operator]
    for t in range(20):  # warm-up: numba compilation, caches
        for n, b in brains.items():
            b.think(perception_for(preset, n, t, rng, own_base, opp_base))
    costs: list[float] = []
    for t in range(thinks):
        for n, b in brains.items():
            p = perception_for(preset, n, t, rng, own_base, opp_base)
            t0 = time.process_time()  # CPU time: the machine may be shared
            b.think(p)
            costs.append(time.process_time() - t0)
    return costs


def machine() -> str:
    """This machine, in the line every benchmark table prints (:mod:`soccermdp.infra.machine`)."""
    return describe("numpy", "numba")


def p99(xs: list[float]) -> float:
    return float(np.percentile(xs, 99))


def dominant_table(sizes: list[str], runs: int) -> None:
    print("\ndominant region pick, attacking, robot 3 (us per call; median of runs of 200 calls):")
    print(f"{'preset':9s} {'robots':>6} {'numpy':>12} {'compiled':>9} {'ratio':>6}")
    body = BodySpec()
    for name in sizes:
        p = PRESETS[name]
        rng = np.random.default_rng(3)
        own_base, opp_base = layout(p)
        poses = np.array([(x, y, 0.0) for _, x, y in own_base] + [(x, y, math.pi) for _, x, y in opp_base])
        poses[:, :2] += rng.normal(0.0, 0.05, (poses.shape[0], 2))
        opp = np.arange(poses.shape[0]) >= p.robots_per_team
        ball, reach = Point(0.5, 0.3), max(p.decision.kicks)
        medians = []
        for f in (reference_point, receiving_point):
            f(p.field, poses, opp, 2, ball, True, body, reach)
            per_run = []
            for _ in range(runs):
                t0 = time.perf_counter()
                for _ in range(200):
                    f(p.field, poses, opp, 2, ball, True, body, reach)
                per_run.append((time.perf_counter() - t0) / 200)
            medians.append(statistics.median(per_run))
        print(f"{name:9s} {2 * p.robots_per_team:6d} {1e6 * medians[0]:12.0f} {1e6 * medians[1]:9.0f} "
              f"{medians[0] / medians[1]:5.1f}x")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--thinks", type=int, default=200, help="thinks per field player (default 200)")
    ap.add_argument("--sizes", default="spl2009,spl2020,spl2023", help="presets (3, 5, 7 a side)")
    ap.add_argument("--runs", type=int, default=7, help="runs of the kernel table (default 7)")
    ap.add_argument("--teams", default="", help="comma-separated registered teams (default: every team)")
    ap.add_argument("--no-kernel", action="store_true", help="leave out the dominant kernel table")
    args = ap.parse_args()
    sizes = args.sizes.split(",")
    teams = [get_team(n) for n in args.teams.split(",")] if args.teams else list_teams()
    print(machine())
    print(f"us of CPU per think, median / p99 over {args.thinks} thinks of every home robot")
    heads = [f"{n} ({PRESETS[n].robots_per_team})" for n in sizes]
    print(f"{'team':16s}" + "".join(f" {h:>18s}" for h in heads))
    for team in teams:
        cells = []
        for name in sizes:
            c = time_team(PRESETS[name], team.make, args.thinks)
            cells.append(f"{1e6 * statistics.median(c):8.0f} / {1e6 * p99(c):6.0f}")
        print(f"{team.name:16s}" + "".join(f" {c:>18s}" for c in cells), flush=True)
    if not args.no_kernel:
        dominant_table(sizes, args.runs)


if __name__ == "__main__":
    main()
