"""Match statistics, bootstrap intervals and Bradley-Terry ratings (soccermdp.domain.stats)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from soccermdp.domain.config import preset
from soccermdp.domain.sim.match import LocalBrains, MatchConfig, match_streams, run_match
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.scenario import initial_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.state import BallState, Event
from soccermdp.domain.sim.types import Brain, RobotKey, Side
from soccermdp.domain.stats import (
    ELO_SCALE,
    Game,
    GoalGeometry,
    StatsSink,
    Strike,
    bootstrap_mean_ci,
    bradley_terry,
    count_passes,
    on_target,
    pairing_summary,
    ratings_with_intervals,
    summarise,
)
from soccermdp.domain.teams.registry import get_team

GEO = GoalGeometry(half_length=3.0, half_goal=0.7, ball_radius=0.0325, deceleration=0.5)
H, A = Side.HOME, Side.AWAY


# ------------------------------------------------------------------ shots
def test_straight_fast_ball_at_the_goal_is_on_target() -> None:
    assert on_target(GEO, BallState(0.0, 0.0, 2.0, 0.0), attacks_positive_x=True)


def test_ball_that_stops_short_is_not_on_target() -> None:
    # 1 m/s rolls 1 m at 0.5 m/s^2; the goal line is 3 m away.
    assert not on_target(GEO, BallState(0.0, 0.0, 1.0, 0.0), attacks_positive_x=True)
    # ... but from 0.9 m before the line it arrives.
    assert on_target(GEO, BallState(2.1, 0.0, 1.0, 0.0), attacks_positive_x=True)


def test_ball_wide_of_the_post_or_backwards_is_not_on_target() -> None:
    assert not on_target(GEO, BallState(0.0, 0.0, 2.0, 0.5), attacks_positive_x=True)  # crosses at y=0.75
    assert on_target(GEO, BallState(0.0, 0.0, 2.0, 0.4), attacks_positive_x=True)  # crosses at y=0.6
    assert not on_target(GEO, BallState(0.0, 0.0, -2.0, 0.0), attacks_positive_x=True)


def test_direction_of_attack_is_mirrored() -> None:
    b = BallState(0.5, 0.1, -2.5, 0.0)
    assert on_target(GEO, b, attacks_positive_x=False)
    assert not on_target(GEO, b, attacks_positive_x=True)


# ------------------------------------------------------------------ passes and summaries
def kick(t: float, side: Side, n: int, detail: str = "1.5") -> Event:
    return Event(t, "kick", side, n, 0.0, 0.0, detail)


def test_passes_need_a_different_teammate_and_no_restart() -> None:
    ev = [
        kick(1, H, 2), kick(2, H, 3),  # pass home 2 -> 3
        kick(3, H, 3),  # dribble: not a pass
        kick(4, A, 2), kick(5, A, 3, "miss"), kick(6, A, 3),  # the miss is ignored: pass away 2 -> 3
        Event(7, "ball_out", H, None, 0.0, 0.0), kick(8, A, 2),  # restart: 3 -> 2 is no pass
        kick(9, H, 2), kick(10, A, 3),  # interception
    ]
    assert count_passes(ev) == {H: 1, A: 1}


def test_summary_counts_the_scoring_strike_as_a_shot() -> None:
    ev = [kick(1, H, 2), Event(1.5, "goal", H, 2), kick(3, A, 2), Event(4, "goal", H, 2, detail="own_goal")]
    strikes = [Strike(1, H, 2, False), Strike(3, A, 2, True)]
    s = summarise(ev, strikes, home_control_frames=30.0, playing_frames=40, score=(2, 0))
    assert (s.home.goals, s.home.shots, s.home.kicks) == (2, 1, 1)
    assert (s.away.goals, s.away.shots, s.away.kicks) == (0, 1, 1)
    assert s.home.possession == pytest.approx(0.75)
    assert s.away.possession == pytest.approx(0.25)


def play_short(home: str, away: str, seed: int) -> tuple[StatsSink, tuple[int, int], tuple[Event, ...]]:
    p = preset("spl2009")
    spec = sim_spec(p)
    config = MatchConfig(spec, noise_profile("realistic"), 20.0, seed, preset_name=p.name)
    start = initial_state(spec, 20.0)
    keys = tuple(r.key for r in start.robots)
    streams = match_streams(seed, keys)
    brains: dict[RobotKey, Brain] = {
        k: get_team(home if k.side is H else away).make(k.number, p, streams.brains[k]) for k in keys
    }
    sink = StatsSink()
    r = run_match(config, start, LocalBrains(brains), [sink], (home, away), streams)
    return sink, r.score, r.events


def test_sink_on_a_real_match_agrees_with_its_events() -> None:
    sink, score, events = play_short("chaser", "chaser", seed=4)
    s = sink.stats
    assert s is not None
    strikes = [e for e in events if e.kind == "kick" and e.detail != "miss"]
    assert s.home.kicks == sum(e.side is H for e in strikes)
    assert s.away.kicks == sum(e.side is A for e in strikes)
    assert s.home.kicks + s.away.kicks > 0
    assert (s.home.goals, s.away.goals) == score
    assert s.home.shots <= s.home.kicks
    assert s.away.shots <= s.away.kicks
    assert s.home.possession + s.away.possession == pytest.approx(1.0)
    assert s.playing_frames > 150  # 20 s of play at 10 frames/s (minus stoppages)


# ------------------------------------------------------------------ intervals
def test_bootstrap_interval_covers_a_known_mean_about_95_percent() -> None:
    rng = np.random.default_rng(20240501)
    reps, n, mu = 400, 40, 1.3
    hits = 0
    for _ in range(reps):
        x = rng.normal(mu, 2.0, size=n)
        hits += bootstrap_mean_ci(x, rng, 0.95, resamples=1000).contains(mu)
    coverage = hits / reps
    # Percentile bootstrap of a mean undercovers slightly at n=40 (about 0.93-0.94);
    # 400 replications give a standard error of about 0.012.
    assert 0.90 <= coverage <= 0.98, coverage


def test_bootstrap_interval_matches_the_normal_theory_interval_for_a_large_sample() -> None:
    rng = np.random.default_rng(7)
    x = rng.normal(0.0, 1.0, size=2000)
    ci = bootstrap_mean_ci(x, rng, 0.95, resamples=20_000)
    half = 1.959964 * x.std(ddof=1) / math.sqrt(x.size)  # t(1999) is the normal to 3 decimals here
    assert ci.estimate == pytest.approx(x.mean())
    assert ci.low == pytest.approx(x.mean() - half, abs=0.1 * half)
    assert ci.high == pytest.approx(x.mean() + half, abs=0.1 * half)
    narrow = bootstrap_mean_ci(x, rng, 0.50, resamples=20_000)
    assert narrow.high - narrow.low < 0.5 * (ci.high - ci.low)


def test_bootstrap_is_reproducible_with_the_same_seed() -> None:
    x = [1.0, -1.0, 0.0, 2.0, 3.0]
    a = bootstrap_mean_ci(x, np.random.default_rng(3))
    b = bootstrap_mean_ci(x, np.random.default_rng(3))
    assert a == b
    assert bootstrap_mean_ci([2.0, 2.0], np.random.default_rng(0)) == bootstrap_mean_ci(
        [2.0, 2.0], np.random.default_rng(1)
    )


def test_pairing_summary_is_from_the_first_teams_view() -> None:
    games = [Game("a", "b", 2, 0), Game("b", "a", 1, 1), Game("b", "a", 3, 1), Game("a", "c", 5, 0)]
    s = pairing_summary("a", "b", games, np.random.default_rng(0), resamples=2000)
    assert (s.matches, s.wins, s.draws, s.losses) == (3, 1, 1, 1)
    assert (s.goals_for, s.goals_against) == (4, 4)
    assert s.goal_difference.estimate == pytest.approx(0.0)
    assert s.score_rate == pytest.approx(0.5)


# ------------------------------------------------------------------ ratings
def test_two_team_maximum_likelihood_is_the_log_odds() -> None:
    games = [Game("x", "y", 1, 0)] * 30 + [Game("y", "x", 1, 0)] * 10
    r = bradley_terry(["x", "y"], games, prior_games=0.0)
    assert r["x"] - r["y"] == pytest.approx(ELO_SCALE * math.log(30 / 10), rel=1e-6)
    assert r["x"] + r["y"] == pytest.approx(0.0, abs=1e-9)


def test_ratings_recover_known_strengths_from_synthetic_results() -> None:
    rng = np.random.default_rng(11)
    truth = {"s0": -300.0, "s1": -100.0, "s2": 0.0, "s3": 150.0, "s4": 250.0}
    teams = list(truth)
    games: list[Game] = []
    for i, a in enumerate(teams):
        for b in teams[i + 1 :]:
            p = 1.0 / (1.0 + math.exp(-(truth[a] - truth[b]) / ELO_SCALE))
            for k in range(200):
                win = rng.random() < p
                home, away = (a, b) if k % 2 == 0 else (b, a)
                a_home = home == a
                games.append(Game(home, away, int(win == a_home), int(win != a_home)))
    fit = bradley_terry(teams, games)
    mean_truth = sum(truth.values()) / len(truth)
    for t in teams:
        assert fit[t] == pytest.approx(truth[t] - mean_truth, abs=45.0), (t, fit[t])
    assert sorted(teams, key=fit.__getitem__) == sorted(teams, key=truth.__getitem__)
    rated = ratings_with_intervals(teams, games, rng, resamples=200)
    covered = sum(r.low <= truth[r.team] - mean_truth <= r.high for r in rated)
    assert covered >= 4


def test_a_team_that_won_everything_gets_a_finite_top_rating() -> None:
    games = [Game("w", "l", 3, 0), Game("l", "w", 0, 2), Game("w", "m", 1, 0), Game("m", "l", 1, 1)]
    r = bradley_terry(["w", "m", "l"], games)
    assert all(math.isfinite(v) for v in r.values())
    assert r["w"] > r["m"] > r["l"]
