"""Match statistics, confidence intervals and ratings: pure functions of match records.

Per-team match statistics (definitions in ``docs/tournaments.md``):

* **goals**: the team's score (an own goal counts for the team credited by the referee).
* **kicks**: strikes that hit the ball (``kick`` events whose detail is not ``miss``).
* **shots**: strikes after which the ball, rolling straight on with the field's
  rolling friction from its position and velocity at the next frame, would
  cross the opponents' goal line between the posts; plus the team's last
  strike before one of its goals if it was not counted already (so every goal
  scored from a team's own kick is a shot).
* **passes**: completed passes: a strike followed by the next strike (misses
  ignored) by a *different* robot of the *same* team, with no restart (goal,
  ball out, stuck ball, half time, new phase) in between.
* **possession**: the share of PLAYING frames in which the team's nearest robot
  is nearer the ball than the other team's nearest robot (ties count half to
  each); home + away = 1 (0.5 each if no frame was played).

:class:`StatsSink` gathers them while a match runs (it is a
:class:`~soccermdp.domain.sim.match.MatchSink`).  Ratings and intervals take
typed game records and a caller-supplied ``numpy.random.Generator``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.sim.match import Decision, MatchHeader, MatchResult
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import BallState, Event, SimState
from soccermdp.domain.sim.types import GamePhase, Side

#: Events after which the ball is put back in play: they end a passing sequence.
RESTART_KINDS = frozenset({"goal", "ball_out", "stuck_ball", "half_time", "phase", "kickoff", "placed"})


# ------------------------------------------------------------------ match statistics
@dataclass(frozen=True, slots=True)
class TeamStats:
    """One team's statistics in one match (definitions in the module docstring)."""

    goals: int = 0
    shots: int = 0
    kicks: int = 0
    passes: int = 0
    possession: float = 0.5


@dataclass(frozen=True, slots=True)
class MatchStats:
    home: TeamStats
    away: TeamStats
    #: PLAYING frames seen (the possession denominator).
    playing_frames: int = 0

    def side(self, side: Side) -> TeamStats:
        return self.home if side is Side.HOME else self.away


@dataclass(frozen=True, slots=True)
class GoalGeometry:
    """What the shot test needs of the world."""

    half_length: float
    half_goal: float
    ball_radius: float
    deceleration: float

    @staticmethod
    def of(spec: SimSpec) -> GoalGeometry:
        return GoalGeometry(
            0.5 * spec.field.length, 0.5 * spec.field.goal_width, spec.ball.radius, spec.ball.deceleration
        )


def on_target(geo: GoalGeometry, ball: BallState, attacks_positive_x: bool) -> bool:
    """Would ``ball``, rolling straight on and slowing down, cross the goal line between the posts?

    The goal attacked is at ``x = +half_length`` if ``attacks_positive_x``, else
    at ``-half_length``.  The ball must reach the line (the rolling distance
    ``v^2 / (2 deceleration)`` covers the path to it) and cross it with its
    centre within ``half_goal - ball_radius`` of the centre line (fully inside).
    """
    sign = 1.0 if attacks_positive_x else -1.0
    vx, vy = sign * ball.vx, ball.vy
    x, y = sign * ball.x, ball.y
    if vx <= 0.0:
        return False
    dx = geo.half_length - x
    if dx < 0.0:
        return False
    y_cross = y + vy / vx * dx
    if abs(y_cross) > geo.half_goal - geo.ball_radius:
        return False
    speed2 = vx * vx + vy * vy
    path = dx * math.sqrt(speed2) / vx
    return speed2 / (2.0 * geo.deceleration) >= path


def home_control(state: SimState) -> float:
    """1 if HOME's nearest robot is nearer the ball than AWAY's, 0 if farther, 0.5 on a tie."""
    bx, by = state.ball.x, state.ball.y
    near = {Side.HOME: math.inf, Side.AWAY: math.inf}
    for r in state.robots:
        d = math.hypot(r.x - bx, r.y - by)
        if d < near[r.key.side]:
            near[r.key.side] = d
    h, a = near[Side.HOME], near[Side.AWAY]
    if h < a:
        return 1.0
    if a < h:
        return 0.0
    return 0.5


def count_passes(events: Iterable[Event]) -> dict[Side, int]:
    """Completed passes per side (see the module docstring)."""
    out = {Side.HOME: 0, Side.AWAY: 0}
    last: tuple[Side, int] | None = None
    for e in events:
        if e.kind in RESTART_KINDS:
            last = None
        elif e.kind == "kick" and e.detail != "miss" and e.side is not None and e.number is not None:
            if last is not None and last[0] is e.side and last[1] != e.number:
                out[e.side] += 1
            last = (e.side, e.number)
    return out


@dataclass(frozen=True, slots=True)
class Strike:
    """A kick that hit the ball, and whether it was on target (judged at the next frame)."""

    time: float
    side: Side
    number: int
    on_target: bool


def summarise(
    events: Sequence[Event],
    strikes: Sequence[Strike],
    home_control_frames: float,
    playing_frames: int,
    score: tuple[int, int],
) -> MatchStats:
    """The :class:`MatchStats` of a match from its events, judged strikes and possession counts."""
    shots = {Side.HOME: 0, Side.AWAY: 0}
    kicks = {Side.HOME: 0, Side.AWAY: 0}
    counted = [s.on_target for s in strikes]
    for s in strikes:
        kicks[s.side] += 1
    # A goal from a team's own last strike is a shot even if the straight-line test missed it
    # (a deflection off a post or a robot).  ``strikes`` are the striking kick events, in order.
    k = 0
    last: int | None = None
    for e in events:
        if e.kind == "kick" and e.detail != "miss" and e.side is not None:
            last = k if k < len(strikes) else None
            k += 1
        elif e.kind == "goal" and e.detail != "own_goal" and e.side is not None:
            if last is not None and strikes[last].side is e.side:
                counted[last] = True
            last = None
        elif e.kind in RESTART_KINDS:
            last = None
    for s, c in zip(strikes, counted, strict=True):
        if c:
            shots[s.side] += 1
    passes = count_passes(events)
    share = home_control_frames / playing_frames if playing_frames else 0.5
    goals = {Side.HOME: score[0], Side.AWAY: score[1]}

    def team(side: Side, poss: float) -> TeamStats:
        return TeamStats(goals[side], shots[side], kicks[side], passes[side], poss)

    return MatchStats(team(Side.HOME, share), team(Side.AWAY, 1.0 - share), playing_frames)


class StatsSink:
    """A :class:`~soccermdp.domain.sim.match.MatchSink` computing :class:`MatchStats`.

    ``stats`` is set when the match finishes.
    """

    def __init__(self) -> None:
        self._geo: GoalGeometry | None = None
        self._events: list[Event] = []
        self._pending: list[Event] = []
        self._strikes: list[Strike] = []
        self._home_control = 0.0
        self._playing = 0
        self.stats: MatchStats | None = None

    def start(self, header: MatchHeader) -> None:
        self._geo = GoalGeometry.of(header.config.spec)

    def frame(self, state: SimState) -> None:
        if self._pending:
            assert self._geo is not None
            for e in self._pending:
                assert e.side is not None
                assert e.number is not None
                hit = on_target(self._geo, state.ball, state.attacks_positive_x(e.side))
                self._strikes.append(Strike(e.time, e.side, e.number, hit))
            self._pending.clear()
        if state.game.phase is GamePhase.PLAYING:
            self._playing += 1
            self._home_control += home_control(state)

    def events(self, events: Sequence[Event]) -> None:
        for e in events:
            self._events.append(e)
            if e.kind == "kick" and e.detail != "miss" and e.side is not None and e.number is not None:
                self._pending.append(e)
            elif e.kind in RESTART_KINDS and self._pending:
                # The ball was put back before a frame showed its flight: not a shot.
                for p in self._pending:
                    assert p.side is not None
                    assert p.number is not None
                    self._strikes.append(Strike(p.time, p.side, p.number, False))
                self._pending.clear()

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None:
        return None

    def flush(self) -> None:
        return None

    def finish(self, result: MatchResult) -> None:
        for p in self._pending:
            assert p.side is not None
            assert p.number is not None
            self._strikes.append(Strike(p.time, p.side, p.number, False))
        self._pending.clear()
        self.stats = summarise(self._events, self._strikes, self._home_control, self._playing, result.score)


# ------------------------------------------------------------------ intervals
@dataclass(frozen=True, slots=True)
class Interval:
    """A confidence interval for a mean: estimate, bounds, level."""

    estimate: float
    low: float
    high: float
    level: float

    def contains(self, value: float) -> bool:
        return self.low <= value <= self.high


def bootstrap_mean_ci(
    values: Sequence[float] | np.ndarray,
    rng: np.random.Generator,
    level: float = 0.95,
    resamples: int = 10_000,
) -> Interval:
    """Percentile bootstrap interval for the mean of ``values``.

    One value (or identical values) gives a zero-width interval at that value.
    """
    x = np.asarray(values, dtype=float)
    if x.ndim != 1 or x.size == 0:
        raise ValueError("bootstrap_mean_ci needs a non-empty 1-d sample")
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must lie in (0, 1), got {level}")
    if resamples < 1:
        raise ValueError("resamples must be >= 1")
    est = float(x.mean())
    n = x.size
    means = np.empty(resamples)
    chunk = max(1, 2_000_000 // n)
    for lo in range(0, resamples, chunk):
        hi = min(resamples, lo + chunk)
        idx = rng.integers(0, n, size=(hi - lo, n))
        means[lo:hi] = x[idx].mean(axis=1)
    a = 0.5 * (1.0 - level)
    low, high = np.quantile(means, [a, 1.0 - a])
    return Interval(est, float(min(low, est)), float(max(high, est)), level)


# ------------------------------------------------------------------ pairings and ratings
@dataclass(frozen=True, slots=True)
class Game:
    """One match result as the ratings see it."""

    home: str
    away: str
    home_goals: int
    away_goals: int


@dataclass(frozen=True, slots=True)
class PairingSummary:
    """Team ``a`` against team ``b`` over all their matches (from ``a``'s point of view)."""

    a: str
    b: str
    matches: int
    wins: int
    draws: int
    losses: int
    goals_for: int
    goals_against: int
    goal_difference: Interval

    @property
    def score_rate(self) -> float:
        """Points share of ``a``: (wins + draws / 2) / matches."""
        return (self.wins + 0.5 * self.draws) / self.matches if self.matches else 0.5


def pairing_summary(
    a: str, b: str, games: Sequence[Game], rng: np.random.Generator, level: float = 0.95,
    resamples: int = 10_000,
) -> PairingSummary:
    """W/D/L, goals and the mean goal difference (bootstrap interval) of ``a`` against ``b``."""
    gf: list[int] = []
    ga: list[int] = []
    for g in games:
        if (g.home, g.away) == (a, b):
            gf.append(g.home_goals)
            ga.append(g.away_goals)
        elif (g.home, g.away) == (b, a):
            gf.append(g.away_goals)
            ga.append(g.home_goals)
    if not gf:
        raise ValueError(f"no games between {a} and {b}")
    d = np.asarray(gf, dtype=float) - np.asarray(ga, dtype=float)
    return PairingSummary(
        a, b, len(gf),
        int(np.sum(d > 0)), int(np.sum(d == 0)), int(np.sum(d < 0)),
        int(sum(gf)), int(sum(ga)),
        bootstrap_mean_ci(d, rng, level, resamples),
    )


#: Elo points per factor e of Bradley-Terry strength (400 points = 10:1 odds).
ELO_SCALE = 400.0 / math.log(10.0)


@dataclass(frozen=True, slots=True)
class Rating:
    """A team's Bradley-Terry rating on the Elo scale (mean 0), with a bootstrap interval."""

    team: str
    rating: float
    low: float
    high: float


def _game_arrays(teams: Sequence[str], games: Sequence[Game]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    index = {t: k for k, t in enumerate(teams)}
    if len(index) != len(teams):
        raise ValueError("duplicate team names")
    hi = np.array([index[g.home] for g in games], dtype=np.intp)
    ai = np.array([index[g.away] for g in games], dtype=np.intp)
    sh = np.array([np.sign(g.home_goals - g.away_goals) * 0.5 + 0.5 for g in games], dtype=float)
    return hi, ai, sh


def _fit(n: int, hi: np.ndarray, ai: np.ndarray, sh: np.ndarray, prior: float, iterations: int) -> np.ndarray:
    """Newton's method on the (concave) penalised log-likelihood; returns log-strengths, mean 0."""
    pairs = np.zeros((n, n))
    np.add.at(pairs, (hi, ai), 1.0)
    pairs = pairs + pairs.T
    score = np.full(n, 0.5 * prior)
    np.add.at(score, hi, sh)
    np.add.at(score, ai, 1.0 - sh)
    theta = np.zeros(n)

    def loglik(th: np.ndarray) -> float:
        return float(score @ th - 0.5 * np.sum(pairs * np.logaddexp(th[:, None], th[None, :]))
                     - prior * np.sum(np.logaddexp(0.0, th)))

    cur = loglik(theta)
    for _ in range(iterations):
        sig = 1.0 / (1.0 + np.exp(-(theta[:, None] - theta[None, :])))
        sref = 1.0 / (1.0 + np.exp(-theta))
        grad = score - np.sum(pairs * sig, axis=1) - prior * sref
        w = pairs * sig * (1.0 - sig)
        hess = w.copy()  # no team plays itself: the diagonal of w is 0
        hess[np.diag_indices(n)] = -w.sum(axis=1) - prior * sref * (1.0 - sref)
        step = np.linalg.lstsq(-hess, grad, rcond=None)[0]
        t = 1.0
        while True:
            new = theta + t * step
            if prior == 0.0:
                new = new - new.mean()
            val = loglik(new)
            if val >= cur - 1e-12 or t < 1e-6:
                break
            t *= 0.5
        theta, old = new, cur
        cur = val
        if float(np.max(np.abs(t * step))) < 1e-10 or abs(cur - old) < 1e-13:
            break
    out: np.ndarray = theta - theta.mean()
    return out


def bradley_terry(
    teams: Sequence[str], games: Sequence[Game], prior_games: float = 1.0, iterations: int = 100
) -> dict[str, float]:
    """Bradley-Terry ratings (Elo scale, mean 0), the penalised maximum-likelihood estimate.

    A win scores 1, a draw 1/2 for each side (a loss 0); P(i beats j) =
    1 / (1 + exp(-(r_i - r_j) / ELO_SCALE)).  ``prior_games`` virtual draws of
    every team against a reference team of rating 0 keep the estimate finite
    when a team won or lost everything (0 gives the plain maximum-likelihood
    estimate, which then may not exist).  Fitted by Newton's method with step
    halving.
    """
    hi, ai, sh = _game_arrays(teams, games)
    theta = _fit(len(teams), hi, ai, sh, prior_games, iterations)
    return {t: float(ELO_SCALE * theta[k]) for k, t in enumerate(teams)}


def ratings_with_intervals(
    teams: Sequence[str], games: Sequence[Game], rng: np.random.Generator, level: float = 0.95,
    resamples: int = 500, prior_games: float = 1.0,
) -> list[Rating]:
    """Bradley-Terry ratings with percentile-bootstrap intervals (games resampled with replacement)."""
    hi, ai, sh = _game_arrays(teams, games)
    n, m = len(teams), len(games)
    point = ELO_SCALE * _fit(n, hi, ai, sh, prior_games, 100)
    boot = np.empty((resamples, n))
    for b in range(resamples):
        idx = rng.integers(0, m, size=m) if m else np.zeros(0, dtype=np.intp)
        boot[b] = ELO_SCALE * _fit(n, hi[idx], ai[idx], sh[idx], prior_games, 100)
    a = 0.5 * (1.0 - level)
    lo = np.quantile(boot, a, axis=0)
    hi_q = np.quantile(boot, 1.0 - a, axis=0)
    return [
        Rating(t, float(point[k]), float(min(lo[k], point[k])), float(max(hi_q[k], point[k])))
        for k, t in enumerate(teams)
    ]


def mean_stats(stats: Iterable[TeamStats]) -> Mapping[str, float]:
    """Average of each statistic over matches (empty: zeros)."""
    rows = list(stats)
    names = ("goals", "shots", "kicks", "passes", "possession")
    if not rows:
        return dict.fromkeys(names, 0.0)
    return {n: float(np.mean([getattr(s, n) for s in rows])) for n in names}
