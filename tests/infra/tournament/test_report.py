"""``soccermdp report`` on a results file of known (synthetic) results."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from soccermdp.domain.stats import MatchStats, TeamStats
from soccermdp.infra.cli import main
from soccermdp.infra.tournament.adapter import MatchRecord
from soccermdp.infra.tournament.plan import TournamentConfig, schedule
from soccermdp.infra.tournament.report import ReportSettings, write_report
from soccermdp.infra.tournament.store import ResultsStore

from .helpers import config

#: Strong beats middling beats weak, by these mean goal margins.
STRENGTH = {"chaser": 2.0, "priority": 1.0, "voronoi": 0.0}


def fill(db: Path, cfg: TournamentConfig, seed: int = 1) -> None:
    """Record every match of ``cfg`` with Poisson goals from STRENGTH (no simulation)."""
    rng = np.random.default_rng(seed)
    store = ResultsStore.open(db, cfg)
    for t in schedule(cfg):
        gh = int(rng.poisson(0.5 + STRENGTH[t.home]))
        ga = int(rng.poisson(0.5 + STRENGTH[t.away]))
        stats = MatchStats(TeamStats(gh, gh + 1, 8, 1, 0.5), TeamStats(ga, ga + 1, 8, 1, 0.5), 100)
        store.add(MatchRecord(t, (gh, ga), 60.0, stats, "0.1.0", 1.0, "h:1"))
    store.close()


def test_report_numbers_files_and_ordering(tmp_path: Path) -> None:
    db = tmp_path / "r.db"
    cfg = config(teams=("chaser", "priority", "voronoi"), matches=40)
    fill(db, cfg)
    rep = write_report(db, tmp_path / "out", ReportSettings(seed=3, resamples=2000, rating_resamples=100))
    by = {(p.a, p.b): p for p in rep.pairings}
    cv = by[("chaser", "voronoi")]
    assert cv.matches == 40
    assert cv.wins + cv.draws + cv.losses == 40
    assert cv.goal_difference.low > 0.5  # true mean margin 2
    assert cv.goal_difference.contains(2.0)
    order = [r.team for r in sorted(rep.ratings, key=lambda r: -r.rating)]
    assert order == ["chaser", "priority", "voronoi"]
    for name in ("goal_difference.png", "ratings.png"):
        assert (tmp_path / "out" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (tmp_path / "out" / "summary.md").read_text()
    assert f"| chaser vs voronoi | 40 | {cv.wins} | {cv.draws} | {cv.losses} |" in md
    assert "120 of 120 recorded" in md
    # same file, same seed: the same report
    again = write_report(db, tmp_path / "again", ReportSettings(seed=3, resamples=2000, rating_resamples=100))
    assert again.pairings == rep.pairings
    assert again.ratings == rep.ratings


def test_report_command_and_its_mistakes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    db = tmp_path / "r.db"
    fill(db, config(matches=4))
    assert main(["report", str(db), "-o", str(tmp_path / "rep"), "--resamples", "500"]) == 0
    assert "wrote" in capsys.readouterr().out
    assert (tmp_path / "rep" / "summary.md").exists()
    empty = tmp_path / "empty.db"
    ResultsStore.open(empty, config()).close()
    for argv, msg in [
        (["report", str(tmp_path / "nope.db"), "-o", str(tmp_path / "x")], "no such file"),
        (["report", str(empty), "-o", str(tmp_path / "x")], "no match recorded yet"),
        (["report", str(db), "-o", str(db)], "not a directory"),
    ]:
        with pytest.raises(SystemExit) as ex:
            main(argv)
        assert ex.value.code == 2
        err = capsys.readouterr().err
        assert err.startswith("soccermdp report: error: ")
        assert msg in err
        assert err.count("\n") == 1


def test_copies_of_one_match_are_flagged_and_distinct_matches_are_not(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cfg = config(teams=("chaser", "priority"), matches=10)

    def record(db: Path, distinct: bool) -> None:
        store = ResultsStore.open(db, cfg)
        for t in schedule(cfg):
            home_wins = t.home == "chaser"
            stats = MatchStats(TeamStats(2 * home_wins, 3, 8, 1, 0.5), TeamStats(1, 2, 8, 1, 0.5), 100)
            sim_time = 400.0 + (t.index if distinct else 0.0)  # deterministic play: the same length
            store.add(MatchRecord(t, (2 * home_wins, 1), sim_time, stats, "0.1.0", 1.0, "h:1"))
        store.close()

    settings = ReportSettings(seed=0, resamples=200, rating_resamples=20)
    record(tmp_path / "copies.db", distinct=False)
    rep = write_report(tmp_path / "copies.db", tmp_path / "c", settings)
    assert rep.repeated == (("chaser", "priority", 10, 2),)
    assert "**Repeated matches.**" in (tmp_path / "c" / "summary.md").read_text()
    record(tmp_path / "distinct.db", distinct=True)
    rep = write_report(tmp_path / "distinct.db", tmp_path / "d", settings)
    assert rep.repeated == ()
    assert "Repeated" not in (tmp_path / "d" / "summary.md").read_text()
    code = main(["report", str(tmp_path / "copies.db"), "-o", str(tmp_path / "c2")])
    assert code == 0
    assert "10 matches but only 2 distinct" in capsys.readouterr().err


def test_a_file_of_several_versions_is_flagged(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A tournament resumed after an upgrade mixes engines: the report says so, once."""
    cfg = config(teams=("chaser", "priority"), matches=4)

    def record(db: Path, versions: tuple[str, ...]) -> None:
        store = ResultsStore.open(db, cfg)
        for t in schedule(cfg):
            stats = MatchStats(TeamStats(1, 3, 8, 1, 0.5), TeamStats(1, 2, 8, 1, 0.5), 100)
            v = versions[t.index % len(versions)]
            store.add(MatchRecord(t, (1, 1), 400.0 + t.index, stats, v, 1.0, "h:1"))
        store.close()

    settings = ReportSettings(seed=0, resamples=200, rating_resamples=20)
    record(tmp_path / "mixed.db", ("0.1.0", "0.2.0"))
    rep = write_report(tmp_path / "mixed.db", tmp_path / "m", settings)
    assert rep.versions == ("0.1.0", "0.2.0")
    assert "**Several soccermdp versions.**" in (tmp_path / "m" / "summary.md").read_text()
    assert main(["report", str(tmp_path / "mixed.db"), "-o", str(tmp_path / "m2")]) == 0
    assert "several soccermdp versions (0.1.0, 0.2.0)" in capsys.readouterr().err
    record(tmp_path / "one.db", ("0.2.0",))
    rep = write_report(tmp_path / "one.db", tmp_path / "o", settings)
    assert rep.versions == ("0.2.0",)
    assert "Several" not in (tmp_path / "o" / "summary.md").read_text()
    assert main(["report", str(tmp_path / "one.db"), "-o", str(tmp_path / "o2")]) == 0
    assert "versions" not in capsys.readouterr().err
