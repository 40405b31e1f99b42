"""Killing a tournament (SIGKILL) at any point loses nothing and duplicates nothing.

Real subprocesses: the tournament is killed while it writes, then rerun; a
worker process is killed mid-match and its match is played again.
"""

from __future__ import annotations

import os
import signal
import subprocess
from pathlib import Path

import psutil
import pytest

from soccermdp.infra.tournament.plan import schedule
from tests.infra.cli_process import sigint_as_a_terminal

from .helpers import FAST, REPO, cli_argv, config, count_rows, outcome, popen, rows, wait_for

pytestmark = pytest.mark.slow


def args(db: Path, matches: int, duration: float) -> list[str]:
    return [
        "tournament", "--teams", ",".join(FAST), "--matches", str(matches), "--duration", f"{duration:g}",
        "--noise", "realistic", "--seed", "5", "--workers", "2", "--out", str(db),
    ]


def spawn_workers(pid: int) -> list[psutil.Process]:
    out = []
    for c in psutil.Process(pid).children(recursive=True):
        try:
            if any("spawn_main" in part for part in c.cmdline()):
                out.append(c)
        except psutil.NoSuchProcess:
            pass
    return out


def test_resume_after_sigkill_records_every_match_exactly_once(tmp_path: Path) -> None:
    db = tmp_path / "r.db"
    n = 10
    proc = popen(*args(db, n, 20.0), cwd=tmp_path)
    try:
        wait_for(lambda: count_rows(db) >= 2 or proc.poll() is not None, 120, "two recorded matches")
        assert proc.poll() is None, "the tournament finished before it could be killed"
        workers = spawn_workers(proc.pid)
        assert workers
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.communicate()
    # the orphaned workers notice and leave
    wait_for(lambda: not any(w.is_running() and w.status() != psutil.STATUS_ZOMBIE for w in workers),
             30, "the orphaned workers to exit")
    before = rows(db)
    assert 2 <= len(before) < n
    again = popen(*args(db, n, 20.0), cwd=tmp_path)
    _, err = again.communicate(timeout=300)
    assert again.returncode == 0, err
    assert f"{len(before)} already in" in err
    after = rows(db)
    keys = [(r["team_a"], r["team_b"], r["match_index"]) for r in after]
    assert len(keys) == len(set(keys)) == n
    assert set(keys) == {t.key for t in schedule(config(matches=n, duration=20.0))}
    kept = {r["id"]: r for r in after}
    for r in before:
        assert kept[r["id"]] == r  # rows written before the kill are untouched


def test_a_worker_killed_mid_match_is_replayed_and_recorded_once(tmp_path: Path) -> None:
    db = tmp_path / "r.db"
    n = 6
    proc = popen(*args(db, n, 30.0), cwd=tmp_path)
    try:
        wait_for(lambda: count_rows(db) >= 1 or proc.poll() is not None, 120, "a recorded match")
        assert proc.poll() is None
        # Right after a row is committed its worker takes the next match; matches take > 1 s.
        victims = spawn_workers(proc.pid)
        assert victims
        victims[0].kill()
        _, err = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert "a worker process died; restarting the pool and replaying its matches" in err
    got = rows(db)
    keys = [(r["team_a"], r["team_b"], r["match_index"]) for r in got]
    assert len(keys) == len(set(keys)) == n
    # The replayed match is the same match: compare one uninterrupted run of the same tournament.
    clean = tmp_path / "clean.db"
    ref = popen(*args(clean, n, 30.0), cwd=tmp_path)
    _, err2 = ref.communicate(timeout=300)
    assert ref.returncode == 0, err2
    by_key = {(r["team_a"], r["team_b"], r["match_index"]): outcome(r) for r in rows(clean)}
    for r in got:
        assert outcome(r) == by_key[(r["team_a"], r["team_b"], r["match_index"])]


def _popen_here(*argv: str, cwd: Path, ctrl_c: bool = False) -> subprocess.Popen[str]:
    """``popen`` with this checkout's code on the path, whatever PYTHONPATH other tests left behind.

    ``ctrl_c``: the child takes SIGINT as a terminal's Ctrl-C (see ``sigint_as_a_terminal``)."""
    env = dict(os.environ, PYTHONUNBUFFERED="1", PYTHONPATH=os.pathsep.join([str(REPO / "src"), str(REPO)]))
    return subprocess.Popen(cli_argv(*argv), cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=sigint_as_a_terminal if ctrl_c else None)


def test_ctrl_c_says_that_rerunning_resumes_and_rerunning_does(tmp_path: Path) -> None:
    db = tmp_path / "c.db"
    proc = _popen_here(*args(db, 8, 20.0), cwd=tmp_path, ctrl_c=True)
    try:
        wait_for(lambda: count_rows(db) >= 1 or proc.poll() is not None, 120, "a recorded match")
        assert proc.poll() is None, "the tournament finished before it could be interrupted"
        proc.send_signal(signal.SIGINT)  # what Ctrl-C sends (to the tournament; its workers watch it)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130
    last = err.strip().splitlines()[-1]
    assert last == (
        f"soccermdp tournament: interrupted; every match finished so far is in {db}: "
        "run the same command again to resume"
    )
    assert "Traceback" not in err
    done = count_rows(db)
    assert done >= 1
    again = _popen_here(*args(db, 8, 20.0), cwd=tmp_path)
    _, err2 = again.communicate(timeout=600)
    assert again.returncode == 0, err2
    assert f"{done} already in {db}" in err2
    assert count_rows(db) == 8
