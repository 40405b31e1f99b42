"""``soccermdp report``: tables, plots and a markdown summary of a results file.

The numbers come from the pure functions of :mod:`soccermdp.domain.stats`;
this module reads the store, draws PNGs (matplotlib, Agg backend) and writes
``summary.md``.  Bootstrap resampling uses a generator seeded from
``ReportSettings.seed``, so the same file gives the same report.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from soccermdp import __version__
from soccermdp.domain.sim.types import Side
from soccermdp.domain.stats import (
    Game,
    PairingSummary,
    Rating,
    TeamStats,
    mean_stats,
    pairing_summary,
    ratings_with_intervals,
)
from soccermdp.errors import InputError
from soccermdp.infra.tournament.plan import schedule
from soccermdp.infra.tournament.store import StoredMatch, StoredTournament, read_results


@dataclass(frozen=True, slots=True)
class ReportSettings:
    seed: int = 0
    level: float = 0.95
    resamples: int = 10_000
    rating_resamples: int = 500


@dataclass(frozen=True, slots=True)
class TeamLine:
    """A team's average statistics per match, from its own side."""

    team: str
    matches: int
    goals: float
    shots: float
    kicks: float
    passes: float
    possession: float


@dataclass(frozen=True, slots=True)
class Report:
    tournament: StoredTournament
    expected: int
    pairings: tuple[PairingSummary, ...]
    ratings: tuple[Rating, ...]
    teams: tuple[TeamLine, ...]
    settings: ReportSettings
    #: (a, b, matches, distinct) for every pairing some of whose matches are exact copies.
    repeated: tuple[tuple[str, str, int, int], ...] = ()

    @property
    def versions(self) -> tuple[str, ...]:
        """The soccermdp versions that played the file's matches, sorted."""
        return tuple(sorted({m.package_version for m in self.tournament.matches}))


def build_report(results: StoredTournament, settings: ReportSettings) -> Report:
    """All the numbers of the report (no files written)."""
    if not results.matches:
        raise InputError("results", "no match recorded yet: nothing to report")
    if not 0.0 < settings.level < 1.0:
        raise InputError("--level", f"must lie in (0, 1), got {settings.level}")
    if settings.resamples < 100 or settings.rating_resamples < 10:
        raise InputError("--resamples", "use at least 100 resamples")
    cfg = results.config
    rng = np.random.default_rng(np.random.SeedSequence(settings.seed))
    games = [Game(m.task.home, m.task.away, m.score[0], m.score[1]) for m in results.matches]
    summaries: list[PairingSummary] = []
    repeated: list[tuple[str, str, int, int]] = []
    for a, b in cfg.pairings():
        pg = [g for g in games if {g.home, g.away} == {a, b}]
        if pg:
            summaries.append(pairing_summary(a, b, pg, rng, settings.level, settings.resamples))
            distinct = len({_outcome(m) for m in results.matches if {m.task.home, m.task.away} == {a, b}})
            if distinct < len(pg):
                repeated.append((a, b, len(pg), distinct))
    ratings = ratings_with_intervals(cfg.teams, games, rng, settings.level, settings.rating_resamples)
    lines: list[TeamLine] = []
    for t in cfg.teams:
        own: list[TeamStats] = []
        for m in results.matches:
            if m.task.home == t:
                own.append(m.stats.side(Side.HOME))
            elif m.task.away == t:
                own.append(m.stats.side(Side.AWAY))
        if own:
            s = mean_stats(own)
            lines.append(
                TeamLine(t, len(own), s["goals"], s["shots"], s["kicks"], s["passes"], s["possession"])
            )
    return Report(
        results, len(schedule(cfg)), tuple(summaries), tuple(ratings), tuple(lines), settings, tuple(repeated)
    )


def _outcome(m: StoredMatch) -> str:
    """Everything recorded of a match's play: two matches with the same are the same match."""
    return repr((m.task.home, m.task.away, m.score, m.stats, m.sim_time))


def _plot_pairings(rep: Report, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ps = rep.pairings
    fig, ax = plt.subplots(figsize=(7.0, 0.5 * len(ps) + 1.5))
    y = np.arange(len(ps))[::-1]
    est = np.array([p.goal_difference.estimate for p in ps])
    lo = est - np.array([p.goal_difference.low for p in ps])
    hi = np.array([p.goal_difference.high for p in ps]) - est
    ax.errorbar(est, y, xerr=np.vstack([lo, hi]), fmt="o", capsize=4, color="tab:blue")
    ax.axvline(0.0, color="grey", lw=0.8)
    ax.set_yticks(y, [f"{p.a} vs {p.b} (n={p.matches})" for p in ps])
    ax.set_xlabel(f"mean goal difference per match ({100 * rep.settings.level:g} % bootstrap CI)")
    ax.set_title("Goal difference by pairing (first team's view)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _plot_ratings(rep: Report, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rs = sorted(rep.ratings, key=lambda r: r.rating)
    fig, ax = plt.subplots(figsize=(7.0, 0.5 * len(rs) + 1.5))
    y = np.arange(len(rs))
    est = np.array([r.rating for r in rs])
    err = np.vstack([est - np.array([r.low for r in rs]), np.array([r.high for r in rs]) - est])
    ax.errorbar(est, y, xerr=err, fmt="s", capsize=4, color="tab:red")
    ax.axvline(0.0, color="grey", lw=0.8)
    ax.set_yticks(y, [r.team for r in rs])
    ax.set_xlabel(f"Bradley-Terry rating, Elo scale, mean 0 ({100 * rep.settings.level:g} % bootstrap CI)")
    ax.set_title("Team ratings")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _markdown(rep: Report) -> str:
    cfg = rep.tournament.config
    o = cfg.options
    n = len(rep.tournament.matches)
    pct = f"{100 * rep.settings.level:g} %"
    versions = ", ".join(rep.versions)  # more than one: flagged under the pairings
    out = [
        "# Tournament report",
        "",
        f"- teams: {', '.join(cfg.teams)}" + (f" (versus {cfg.versus})" if cfg.versus else " (round robin)"),
        f"- matches: {n} of {rep.expected} recorded ({cfg.matches} per pairing)"
        + ("" if n == rep.expected else " — **incomplete**: rerun the tournament command to finish"),
        f"- match options: duration {o.duration:g} s, noise {o.noise}, field {o.field}"
        + (f", placement {o.placement:g} m" if o.placement > 0.0 else "")
        + (f", robots {o.robots}" if o.robots is not None else ""),
        f"- tournament seed: {cfg.seed}; report bootstrap seed {rep.settings.seed}, "
        f"{rep.settings.resamples} resamples",
        f"- package versions in the file: {versions}"
        f"; report by soccermdp {__version__}",
        "",
        "## Pairings",
        "",
        "W/D/L, goals and goal difference are from the first team's point of view.",
        "",
        f"| pairing | n | W | D | L | goals for | goals against | mean goal diff. | {pct} CI |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for p in rep.pairings:
        ci = p.goal_difference
        out.append(
            f"| {p.a} vs {p.b} | {p.matches} | {p.wins} | {p.draws} | {p.losses} | {p.goals_for} | "
            f"{p.goals_against} | {ci.estimate:+.2f} | [{ci.low:+.2f}, {ci.high:+.2f}] |"
        )
    if len(rep.versions) > 1:
        out += [
            "",
            f"**Several soccermdp versions.** The file holds matches played by {versions} "
            "(a tournament resumed after an upgrade): a version can play the same seed differently "
            "(`CHANGELOG.md`), so the pairings mix two engines.",
        ]
    if rep.repeated:
        out += [
            "",
            "**Repeated matches.** Some matches are exact copies of others (same score, statistics and "
            "length), e.g. deterministic teams under `perfect` noise without `--placement`: the interval "
            "then counts copies as independent matches and means nothing.",
            "",
        ]
        out += [f"- {a} vs {b}: {n} matches, {k} distinct" for a, b, n, k in rep.repeated]
    out += [
        "",
        "![goal difference](goal_difference.png)",
        "",
        "## Ratings",
        "",
        "Bradley–Terry strengths (a draw is half a win), Elo scale (400 points = 10:1 odds), mean 0,"
        f" {pct} bootstrap interval over matches.",
        "",
        f"| team | rating | {pct} CI |",
        "|---|---:|---|",
    ]
    for r in sorted(rep.ratings, key=lambda r: -r.rating):
        out.append(f"| {r.team} | {r.rating:+.0f} | [{r.low:+.0f}, {r.high:+.0f}] |")
    out += [
        "",
        "![ratings](ratings.png)",
        "",
        "## Team statistics (mean per match)",
        "",
        "Definitions: docs/tournaments.md.",
        "",
        "| team | matches | goals | shots | kicks | passes completed | possession |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for t in rep.teams:
        out.append(
            f"| {t.team} | {t.matches} | {t.goals:.2f} | {t.shots:.2f} | {t.kicks:.2f} | {t.passes:.2f} | "
            f"{100 * t.possession:.1f} % |"
        )
    first = rep.tournament.matches[0]
    out += ["", "## Replay", "", "Every match is stored with its command; the first one:", "",
            f"    {first.command}", ""]
    return "\n".join(out)


def write_report(results_path: str | Path, out_dir: str | Path, settings: ReportSettings) -> Report:
    """Read ``results_path``; write summary.md, goal_difference.png and ratings.png to ``out_dir``."""
    rep = build_report(read_results(results_path), settings)
    d = Path(out_dir)
    try:
        d.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise InputError("-o", f"{out_dir}: exists and is not a directory") from None
    except PermissionError:
        raise InputError("-o", f"{out_dir}: permission denied") from None
    _plot_pairings(rep, d / "goal_difference.png")
    _plot_ratings(rep, d / "ratings.png")
    (d / "summary.md").write_text(_markdown(rep), encoding="utf-8")
    return rep
