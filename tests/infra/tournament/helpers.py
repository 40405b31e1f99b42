"""Shared bits of the tournament tests: short matches of fast teams, rows of a results file."""

from __future__ import annotations

import os
import sqlite3
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from soccermdp.infra.tournament.plan import MatchOptions, TournamentConfig

#: Two quick teams of the registry (the decision-core team is slower to think).
FAST = ("chaser", "priority")
REPO = Path(__file__).resolve().parents[3]

#: Columns that depend on where and when a match ran, not on what happened.
RUN_COLUMNS = {"id", "wall_time", "worker", "finished_at"}


def config(
    teams: tuple[str, ...] = FAST, matches: int = 2, duration: float = 10.0, noise: str = "realistic",
    seed: int = 5,
) -> TournamentConfig:
    return TournamentConfig(teams, matches, seed, MatchOptions(duration, noise))


def rows(db: Path) -> list[dict[str, Any]]:
    """Every match row (committed), as dicts, in identity order."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=30.0)
    try:
        con.row_factory = sqlite3.Row
        out = [dict(r) for r in con.execute("SELECT * FROM matches ORDER BY team_a, team_b, match_index")]
    finally:
        con.close()
    return out


def outcome(row: dict[str, Any]) -> dict[str, Any]:
    """A row without the columns that depend on the run."""
    return {k: v for k, v in row.items() if k not in RUN_COLUMNS}


def count_rows(db: Path) -> int:
    if not db.exists():
        return 0
    try:
        return len(rows(db))
    except sqlite3.OperationalError:  # created but no table yet
        return 0


def cli_argv(*args: str) -> list[str]:
    return [sys.executable, "-m", "soccermdp.infra.cli", *args]


def popen(*args: str, cwd: Path) -> subprocess.Popen[str]:
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    return subprocess.Popen(
        cli_argv(*args), cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )


def wait_for(cond: Callable[[], bool], timeout: float, what: str, every: float = 0.05) -> None:
    """Poll ``cond`` until it holds; fail the test after ``timeout`` seconds."""
    end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > end:
            raise AssertionError(f"timed out after {timeout:g} s waiting for {what}")
        time.sleep(every)
