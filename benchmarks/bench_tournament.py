"""Tournament throughput: matches per minute for a fixed match length, 1 and 2 local workers.

Run: ``.venv/bin/python benchmarks/bench_tournament.py [duration] [matches]``
(defaults: 60 s of playing time, 8 matches per pairing); ``--field spl2023`` for 7 v 7,
``--teams a,b,c`` and ``--versus a`` for other teams (default: a round robin of ``mdp``,
``chaser`` and ``priority``, 3 pairings).  Each row is a fresh tournament under the
realistic noise, written to a temporary results file, timed from the first
submission to the last recorded row (pool start-up included).  ``match s``
is the mean wall time of one match on its worker; the speed-up of 2 workers
is bounded by the cores the machine really has free.
"""

from __future__ import annotations

import argparse
import io
import tempfile
import time
from pathlib import Path

import numpy as np

from soccermdp.infra.machine import describe
from soccermdp.infra.tournament.plan import MatchOptions, TournamentConfig
from soccermdp.infra.tournament.runner import RunSettings, run_tournament
from soccermdp.infra.tournament.store import read_results

TEAMS = ("mdp", "chaser", "priority")


def machine() -> str:
    """This machine, in the line every benchmark table prints (:mod:`soccermdp.infra.machine`)."""
    return describe("numpy")


def run(
    workers: int, duration: float, matches: int, teams: tuple[str, ...] = TEAMS, field: str = "spl2009",
    versus: str | None = None,
) -> tuple[int, float, float]:
    """(matches played, wall s, mean wall s of a match on its worker)."""
    cfg = TournamentConfig(teams, matches, 1, MatchOptions(duration, "realistic", field), versus)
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


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("duration", nargs="?", type=float, default=60.0, help="playing time per match, s (60)")
    ap.add_argument("matches", nargs="?", type=int, default=8, help="matches per pairing (8)")
    ap.add_argument("--field", default="spl2009", help="field preset (spl2009; spl2023: 7 v 7)")
    ap.add_argument("--teams", default=",".join(TEAMS), help="comma-separated teams (mdp,chaser,priority)")
    ap.add_argument("--versus", default=None, help="that team against each other team, not a round robin")
    args = ap.parse_args(argv)
    teams = tuple(args.teams.split(","))
    kind = f"{args.versus} against each other team of" if args.versus else "round robin"
    print(f"machine: {machine()}")
    print(f"{kind} {', '.join(teams)}; {args.matches} matches per pairing of {args.duration:g} s "
          f"playing time, noise realistic, field {args.field}")
    print()
    print("| workers | matches | wall s | matches/min | match s | speed-up |")
    print("|---:|---:|---:|---:|---:|---:|")
    base = None
    for w in (1, 2):
        n, wall, per = run(w, args.duration, args.matches, teams, args.field, args.versus)
        rate = 60.0 * n / wall
        base = base or rate
        print(f"| {w} | {n} | {wall:.1f} | {rate:.1f} | {per:.2f} | {rate / base:.2f} |", flush=True)
    print(f"\nload after: {machine().split('load ', 1)[1].split(';', 1)[0]}")


if __name__ == "__main__":
    main()
