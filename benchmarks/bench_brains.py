"""Per-think cost of every team's brain on spl2009 3v3 (median over a few hundred thinks).

Run: ``.venv/bin/python benchmarks/bench_brains.py [thinks]``.  Perceptions
are built by hand (no engine): both teams in a kick-off-like layout, the
ball drifting across the field and every robot jittering a little per
think, so the warm start and the roles see realistic, changing input.
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import GamePhase, Perception, SeenRobot
from soccermdp.domain.teams.registry import list_teams

BASE_OWN = [(1, -2.7, 0.0), (2, -0.5, 0.2), (3, -1.5, -0.8)]
BASE_OPP = [(1, 2.7, 0.0), (2, 0.8, -0.3), (3, 1.6, 0.9)]


def perception_for(number: int, t: int, rng: np.random.Generator) -> Perception:
    def seen(n: int, x: float, y: float) -> SeenRobot:
        j = rng.normal(0.0, 0.05, 3)
        return SeenRobot(n, Pose(x + j[0], y + j[1], j[2]), goalie=n == 1)

    own = [seen(n, x, y) for n, x, y in BASE_OWN]
    opp = [seen(n, x, y) for n, x, y in BASE_OPP]
    ball = Point(2.5 * np.sin(0.01 * t), 1.5 * np.cos(0.013 * t))
    me = next(r for r in own if r.number == number)
    return Perception(
        time=0.1 * t, phase=GamePhase.PLAYING, me=me,
        teammates=tuple(r for r in own if r.number != number), opponents=tuple(opp),
        ball=ball, ball_velocity=Point(0.0, 0.0), our_kickoff=False,
    )


def main(thinks: int = 300) -> None:
    preset = PRESETS["spl2009"]
    for team in list_teams():
        rng = np.random.default_rng(1)
        brains = {n: team.make(n, preset, np.random.default_rng(n)) for n, _, _ in BASE_OWN}
        for t in range(30):  # warm-up: numba compilation, caches
            for n, b in brains.items():
                b.think(perception_for(n, t, rng))
        costs: dict[int, list[float]] = {n: [] for n in brains}
        for t in range(thinks):
            for n, b in brains.items():
                p = perception_for(n, t, rng)
                t0 = time.perf_counter()
                b.think(p)
                costs[n].append(time.perf_counter() - t0)
        allc = [c for v in costs.values() for c in v]
        per = ", ".join(f"#{n} {1e6 * statistics.median(v):.0f}" for n, v in costs.items())
        print(f"{team.name:9s} median {1e6 * statistics.median(allc):6.0f} us/think  ({per})")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 300)
