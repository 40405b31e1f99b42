"""Matches that raise or kill their worker: reported, not recorded, retried by the next run."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from soccermdp.infra.tournament.executors import Executor, LocalPool
from soccermdp.infra.tournament.runner import RunSettings, run_tournament

from . import faults
from .helpers import config, rows

pytestmark = pytest.mark.slow


def test_a_failing_match_is_reported_not_recorded_and_the_rerun_fills_it_in(tmp_path: Path) -> None:
    db = tmp_path / "r.db"
    cfg = config(matches=3, duration=10.0)

    def faulty(settings: RunSettings) -> Executor:
        return LocalPool(2, play_fn=faults.raise_on_first)

    s = run_tournament(cfg, db, RunSettings(), stream=io.StringIO(), executor_factory=faulty)
    assert [f.task.index for f in s.failures] == [0]
    assert "RuntimeError: deliberate failure in match 0" in s.failures[0].message
    assert sorted(r["match_index"] for r in rows(db)) == [1, 2]
    again = run_tournament(cfg, db, RunSettings(workers=2), stream=io.StringIO())
    assert (again.already, again.played, again.failures) == (2, 1, ())
    assert sorted(r["match_index"] for r in rows(db)) == [0, 1, 2]


def test_a_match_that_always_kills_its_worker_is_given_up_alone(tmp_path: Path) -> None:
    db = tmp_path / "r.db"
    cfg = config(matches=3, duration=10.0)
    pool = LocalPool(2, max_attempts=3, play_fn=faults.die_on_first)
    log = io.StringIO()
    s = run_tournament(cfg, db, RunSettings(), stream=log, executor_factory=lambda _: pool)
    assert [f.task.index for f in s.failures] == [0]
    assert "worker died 3 times" in s.failures[0].message
    assert pool.worker_deaths == 3
    assert "a worker process died" in log.getvalue()
    # the matches that shared the pool with it are recorded, once each
    assert sorted(r["match_index"] for r in rows(db)) == [1, 2]
