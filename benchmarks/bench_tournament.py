"""Tournament throughput: matches per minute for a fixed match length, 1 and 2 local workers.

Run: ``.venv/bin/python benchmarks/bench_tournament.py [duration] [matches]``
(defaults: 60 s of playing time, 8 matches per pairing).  Each row is a fresh
round robin of ``mdp``, ``chaser`` and ``priority`` (3 pairings) under the
realistic noise, written to a temporary results file, timed from the first
submission to the last recorded row (pool start-up included).  ``match s``
is the mean wall time of one match on its worker; the speed-up of 2 workers
is bounded by the cores the machine really has free.
"""

from __future__ import annotations

import io
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from soccermdp import __version__
from soccermdp.infra.tournament.plan import MatchOptions, TournamentConfig
from soccermdp.infra.tournament.runner import RunSettings, run_tournament
from soccermdp.infra.tournament.store import read_results

TEAMS = ("mdp", "chaser", "priority")


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "?"
    return (
        f"{platform.system()} {platform.release()}, {cpu}, {os.cpu_count()} logical CPUs, load {load}; "
        f"Python {platform.python_version()}, numpy {np.__version__}, soccermdp {__version__}"
    )


def run(workers: int, duration: float, matches: int) -> tuple[int, float, float]:
    cfg = TournamentConfig(TEAMS, matches, 1, MatchOptions(duration, "realistic"))
    with tempfile.TemporaryDirectory() as d:
        db = Path(d) / "bench.db"
        t0 = time.perf_counter()
        s = run_tournament(cfg, db, RunSettings(workers=workers, quiet=True), stream=io.StringIO())
        wall = time.perf_counter() - t0
        rows = read_results(db).matches
    if s.failures:
        raise SystemExit(f"bench: {len(s.failures)} matches failed: {s.failures[0].message}")
    per_match = float(np.mean([r.wall_time for r in rows]))
    return s.played, wall, per_match


def main(duration: float = 60.0, matches: int = 8) -> None:
    print(f"machine: {machine()}")
    print(f"round robin {', '.join(TEAMS)}; {matches} matches per pairing of {duration:g} s playing time, "
          "noise realistic, field spl2009")
    print()
    print("| workers | matches | wall s | matches/min | match s | speed-up |")
    print("|---:|---:|---:|---:|---:|---:|")
    base = None
    for w in (1, 2):
        n, wall, per = run(w, duration, matches)
        rate = 60.0 * n / wall
        base = base or rate
        print(f"| {w} | {n} | {wall:.1f} | {rate:.1f} | {per:.2f} | {rate / base:.2f} |", flush=True)


if __name__ == "__main__":
    a = sys.argv[1:]
    main(float(a[0]) if a else 60.0, int(a[1]) if len(a) > 1 else 8)
