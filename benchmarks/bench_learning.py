"""Logs per second for sample extraction and for calibration, beside a naive reader in the same run.

Run: ``.venv/bin/python benchmarks/bench_learning.py [--runs 5] [LOG_OR_DIR ...]``.  Without
logs it first plays ``--matches`` realistic-noise matches of ``--duration`` s (mdp v chaser,
seeds 1..) into a temporary directory.  Each row is the median of ``--runs`` runs over all the
logs; the ratio compares with the naive reference of the same row, timed in the same run:

* reading: :func:`soccermdp.infra.logsamples.read_records` (only the lines the samples need,
  each kind parsed in one ``json.loads`` call) against a plain ``json.loads`` per line of every
  line (as ``read_log``);
* extraction: ``samples_from_logs`` (reading + samples) against the naive reading + the same
  extraction;
* calibrate: reading with value grids + every score of ``soccermdp calibrate`` (heuristic
  model; no figures) against the naive reading + the same scores.
"""

from __future__ import annotations

import argparse
import gzip
import json
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from soccermdp.domain.learning.samples import LogRecords, samples_from_records
from soccermdp.infra import cli
from soccermdp.infra.calibrate_cli import calibrate, log_paths
from soccermdp.infra.logsamples import read_records, samples_from_logs
from soccermdp.infra.machine import describe


def machine() -> str:
    """This machine, in the line every benchmark table prints (:mod:`soccermdp.infra.machine`)."""
    return describe("numpy", "scikit-learn")


def naive_records(path: Path) -> LogRecords:
    """The obvious reader: every line through ``json.loads``, sorted by type."""
    header: dict[str, Any] = {}
    frames, events, decisions = [], [], []
    with gzip.open(path, "rb") as fh:
        for line in fh:
            obj = json.loads(line)
            kind = obj.get("type")
            if kind == "header":
                header = obj
            elif kind == "frame":
                frames.append(obj)
            elif kind == "event":
                events.append(obj)
            elif kind == "decisions":
                decisions.append(obj)
    return LogRecords(str(path), header, frames, events, decisions)


def timed(fn: Callable[[], object], runs: int) -> float:
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return statistics.median(out)


def play_logs(out: Path, matches: int, duration: float) -> list[Path]:
    paths = []
    for seed in range(1, matches + 1):
        p = out / f"mdp-chaser-{seed}.jsonl.gz"
        argv = ["match", "--home", "mdp", "--away", "chaser", "--seed", str(seed), "--noise", "realistic"]
        cli.main([*argv, "--duration", f"{duration:g}", "--log", str(p)])
        paths.append(p)
    return paths


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("logs", nargs="*", help="match logs or directories of them (default: play some)")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--matches", type=int, default=3)
    ap.add_argument("--duration", type=float, default=120.0)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        paths = log_paths(a.logs) if a.logs else play_logs(Path(tmp), a.matches, a.duration)
        n = len(paths)
        size = sum(p.stat().st_size for p in paths)
        recs = [naive_records(p) for p in paths]
        lines = sum(1 + len(r.frames) + len(r.events) + len(r.decisions) for r in recs)
        poss, kicks = samples_from_records(recs)
        calibrate([read_records(p, values=True) for p in paths], None)  # warm-up: numba, caches
        print(f"machine: {machine()}")
        print(
            f"logs: {n} ({size / 1e6:.1f} MB gzip'd, {lines} lines, {len(poss)} possession samples, "
            f"{len(kicks)} kicks); median of {a.runs} runs"
        )
        rows = [
            ("reading", lambda: [read_records(p) for p in paths], lambda: [naive_records(p) for p in paths]),
            (
                "extraction",
                lambda: samples_from_logs(paths),
                lambda: samples_from_records([naive_records(p) for p in paths]),
            ),
            (
                "calibrate",
                lambda: calibrate([read_records(p, values=True) for p in paths], None),
                lambda: calibrate([naive_records(p) for p in paths], None),
            ),
        ]
        print(f"{'step':12s} {'logs/s':>9s} {'naive logs/s':>13s} {'speed-up':>9s}")
        for name, fast, slow in rows:
            tf, ts = timed(fast, a.runs), timed(slow, a.runs)
            print(f"{name:12s} {n / tf:9.1f} {n / ts:13.1f} {ts / tf:8.2f}x")


if __name__ == "__main__":
    main()
