"""Before / after on a shared machine: whole matches of two source trees, alternating, paired.

    git worktree add /tmp/before main      # the tree to compare with
    .venv/bin/python benchmarks/bench_pair.py --old /tmp/before/src --new src --duration 300 --pairs 6
    .venv/bin/python benchmarks/bench_pair.py --old /tmp/before/src --new src --field spl2023 --pairs 4

Each match runs in its own process (``PYTHONPATH`` set to the tree), after a 2 s warm-up
match (imports, numba's cache); pair i plays seed i in both trees, in the order old, new for
odd pairs and new, old for even ones, so that a change of load hits both alike.  Printed:
x real time per CPU second of every match, the brains' CPU seconds, and the median of the
paired ratios old CPU / new CPU (above 1: the new tree is faster).  Both trees must play
the same match (same score is checked); the match logs are not compared here (use
``soccermdp match ... --log`` and ``cmp``).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

ONE = """
import argparse, sys
sys.path.insert(0, {bench!r})
import bench_engine as be
from soccermdp.domain.config import preset
a = argparse.Namespace(home={team!r}, away={team!r}, duration={duration!r}, noise={noise!r}, log=False,
                       field={field!r}, robots=preset({field!r}).robots_per_team)
be.one_run(argparse.Namespace(**{{**vars(a), "duration": 2.0}}), seed=0)
sim, wall, cpu, sys_s, brain, brain_cpu, score = be.one_run(a, seed={seed})
print(sim, cpu, brain_cpu, score[0], score[1])
"""


def one(tree: str, args: argparse.Namespace, seed: int) -> tuple[float, float, float, tuple[int, int]]:
    """(simulated s, CPU s, brains' CPU s, score) of one match of ``tree``, in a new process."""
    code = ONE.format(
        bench=str(HERE), team=args.team, duration=args.duration, noise=args.noise, field=args.field, seed=seed
    )
    env = {**os.environ, "PYTHONPATH": str(Path(tree).resolve()), "NUMBA_NUM_THREADS": "1"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    sim, cpu, brains, home, away = out.stdout.split()
    return float(sim), float(cpu), float(brains), (int(home), int(away))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old", required=True, help="the src folder of the tree to compare with")
    ap.add_argument("--new", default="src", help="the src folder of the tree to measure (default src)")
    ap.add_argument("--team", default="mdp-aligned", help="registry team, both sides (default mdp-aligned)")
    ap.add_argument("--field", default="spl2009", help="field preset (default spl2009)")
    ap.add_argument("--duration", type=float, default=300.0, help="playing time per match, s (default 300)")
    ap.add_argument("--pairs", type=int, default=6, help="pairs of matches (default 6)")
    ap.add_argument("--noise", default="realistic", help="noise profile (default realistic)")
    args = ap.parse_args(argv)
    print(f"{args.team} v {args.team}, {args.field}, {args.duration:g} s, noise {args.noise}")
    print("x real time per CPU s; brains: their CPU s")
    print(f"{'seed':>4} {'old':>6} {'(brains)':>9} {'new':>6} {'(brains)':>9} {'old/new CPU':>12}")
    ratios, olds, news = [], [], []
    for seed in range(1, args.pairs + 1):
        order = ("old", "new") if seed % 2 else ("new", "old")
        got = {side: one(args.old if side == "old" else args.new, args, seed) for side in order}
        o, n = got["old"], got["new"]
        if o[3] != n[3]:
            print(f"seed {seed}: the trees play different matches ({o[3]} against {n[3]})")
            return 1
        olds.append(o[0] / o[1])
        news.append(n[0] / n[1])
        ratios.append(o[1] / n[1])
        print(f"{seed:>4} {olds[-1]:>6.0f} {o[2]:>8.2f}s {news[-1]:>6.0f} {n[2]:>8.2f}s {ratios[-1]:>12.3f}")
    print(
        f"med. {statistics.median(olds):>6.0f} {'':>9} {statistics.median(news):>6.0f} {'':>9} "
        f"{statistics.median(ratios):>12.3f}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
