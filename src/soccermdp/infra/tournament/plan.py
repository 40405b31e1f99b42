"""What a tournament is: its configuration, its schedule and every match's seed.

Pure and deterministic: the schedule and the seeds depend only on the
:class:`TournamentConfig`, never on how many workers run it or in which order
matches finish.  A match's seed depends only on the tournament seed, the two
team names (in the pairing's order) and the match's index within the
pairing, so the same match keeps its seed when teams are added or removed.
"""

from __future__ import annotations

import hashlib
import json
import shlex
from dataclasses import dataclass
from typing import Any

import numpy as np

from soccermdp.errors import InputError

#: Bump when the seed derivation or the schedule changes (stored in the meta table).
SCHEDULE_VERSION = 1


@dataclass(frozen=True, slots=True)
class MatchOptions:
    """The ``soccermdp match`` options every match of the tournament shares."""

    duration: float = 600.0
    noise: str = "perfect"
    field: str = "spl2009"
    #: Robots per team; None: the field preset's number.
    robots: int | None = None
    #: The robots' placement scatter at the start (m), ``soccermdp match --placement``.
    placement: float = 0.0

    def argv(self) -> list[str]:
        """These options as ``soccermdp match`` arguments."""
        out = ["--duration", f"{self.duration:g}", "--noise", self.noise, "--field", self.field]
        if self.robots is not None:
            out += ["--robots", str(self.robots)]
        if self.placement > 0.0:
            out += ["--placement", repr(self.placement)]
        return out

    def to_json(self) -> dict[str, Any]:
        """As stored; ``placement`` only when set: options without it store as they always did,
        so a results file is resumed whichever version wrote it."""
        out: dict[str, Any] = {
            "duration": self.duration, "noise": self.noise, "field": self.field, "robots": self.robots
        }
        if self.placement > 0.0:
            out["placement"] = self.placement
        return out


@dataclass(frozen=True, slots=True)
class TournamentConfig:
    """Everything that decides which matches are played and how (not where)."""

    teams: tuple[str, ...]
    #: Matches per pairing.
    matches: int
    seed: int
    options: MatchOptions
    #: None: every pairing (round robin); a team name: that team against each other team.
    versus: str | None = None

    def __post_init__(self) -> None:
        if len(self.teams) < 2:
            raise InputError("--teams", f"a tournament needs at least two teams, got {len(self.teams)}")
        seen: set[str] = set()
        for t in self.teams:
            if t in seen:
                raise InputError("--teams", f"team {t!r} is listed twice")
            seen.add(t)
        if self.matches < 1:
            raise InputError("--matches", f"must be at least 1 match per pairing, got {self.matches}")
        if self.seed < 0:
            raise InputError("--seed", f"must be >= 0, got {self.seed}")
        if self.versus is not None and self.versus not in self.teams:
            raise InputError("--versus", f"{self.versus!r} is not one of the teams ({', '.join(self.teams)})")

    def pairings(self) -> list[tuple[str, str]]:
        """The pairings (a, b) in schedule order: ``a`` is home in the even-numbered matches."""
        if self.versus is not None:
            return [(self.versus, t) for t in self.teams if t != self.versus]
        return [(a, b) for i, a in enumerate(self.teams) for b in self.teams[i + 1 :]]

    def to_json(self) -> dict[str, Any]:
        """The configuration as stored in the results file's meta table."""
        return {
            "schedule_version": SCHEDULE_VERSION,
            "teams": list(self.teams),
            "versus": self.versus,
            "matches": self.matches,
            "seed": self.seed,
            "options": self.options.to_json(),
        }

    def fingerprint(self) -> str:
        return hashlib.sha256(json.dumps(self.to_json(), sort_keys=True).encode()).hexdigest()[:16]


@dataclass(frozen=True, slots=True)
class MatchTask:
    """One match of the tournament: its identity (pairing, index), who plays home, its seed."""

    pairing: int
    index: int
    team_a: str
    team_b: str
    home: str
    away: str
    seed: int
    options: MatchOptions

    @property
    def key(self) -> tuple[str, str, int]:
        """The match's identity (unique in a results file)."""
        return (self.team_a, self.team_b, self.index)

    def match_argv(self) -> list[str]:
        """``soccermdp match`` arguments that replay exactly this match."""
        return ["--home", self.home, "--away", self.away, "--seed", str(self.seed), *self.options.argv()]

    def command(self) -> str:
        return shlex.join(["soccermdp", "match", *self.match_argv()])


def _name_entropy(a: str, b: str) -> int:
    return int.from_bytes(hashlib.sha256(f"{a}\0{b}".encode()).digest()[:16], "big")


def match_seed(seed: int, team_a: str, team_b: str, index: int) -> int:
    """The seed of match ``index`` of pairing (``team_a``, ``team_b``) in a tournament seeded ``seed``.

    ``numpy.random.SeedSequence([seed, sha256(a NUL b)[:16], index])`` gives
    two 32-bit words; the seed is their 63-bit combination (fits SQLite's
    INTEGER and ``soccermdp match --seed``).
    """
    ss = np.random.SeedSequence([seed, _name_entropy(team_a, team_b), index])
    hi, lo = (int(w) for w in ss.generate_state(2, np.uint32))
    return ((hi & 0x7FFF_FFFF) << 32) | lo


def schedule(config: TournamentConfig) -> list[MatchTask]:
    """Every match, interleaved by index (round 0 of every pairing, then round 1, ...).

    In match ``k`` of pairing (a, b), ``a`` plays home when ``k`` is even, so
    home and away are swapped evenly (an odd number of matches gives ``a`` one
    home match more).
    """
    pairs = config.pairings()
    out: list[MatchTask] = []
    for k in range(config.matches):
        for p, (a, b) in enumerate(pairs):
            home, away = (a, b) if k % 2 == 0 else (b, a)
            out.append(MatchTask(p, k, a, b, home, away, match_seed(config.seed, a, b, k), config.options))
    return out


def config_from_json(obj: Any) -> TournamentConfig:
    """The inverse of :meth:`TournamentConfig.to_json` (ValueError / KeyError / TypeError on junk)."""
    o = obj["options"]
    robots = o["robots"]
    options = MatchOptions(float(o["duration"]), str(o["noise"]), str(o["field"]),
                           None if robots is None else int(robots), float(o.get("placement", 0.0)))
    versus = obj["versus"]
    return TournamentConfig(
        tuple(str(t) for t in obj["teams"]), int(obj["matches"]), int(obj["seed"]), options,
        None if versus is None else str(versus),
    )
