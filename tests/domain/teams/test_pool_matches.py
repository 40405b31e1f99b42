"""The opponent pool plays whole seeded matches at 3, 5 and 7 a side: no errors, finite, deterministic."""

from __future__ import annotations

import math
from collections.abc import Sequence

import pytest

from soccermdp.domain.config import preset
from soccermdp.domain.sim.match import (
    Decision,
    LocalBrains,
    MatchConfig,
    match_start,
    match_streams,
    run_match,
)
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import Annotation, Brain, RobotCommand, RobotKey, Side
from soccermdp.domain.teams.registry import get_team

POOL = (
    "pressing", "compact", "bhuman", "helios", "utaustinvilla", "runswift", "naodevils", "robojackets",
    "hulks", "naoth", "tigers", "stp",
    "nubots", "roboteam", "fcportugal", "cyrus",
    "rhoban",
    "spqr",
    "htwk",
    "wrighteagle",
    "dutchnao",
    "thunderbots",
    "magma",
)
PRESETS = ("spl2009", "spl2020", "spl2023")


class Sink:
    """A match sink keeping every decision as (time, decision) in ``seen``."""

    def __init__(self) -> None:
        self.seen: list[tuple[float, Decision]] = []

    def start(self, header: object) -> None: ...

    def frame(self, state: object) -> None: ...

    def events(self, events: Sequence[object]) -> None: ...

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None:
        self.seen.extend((time, d) for d in decisions)

    def flush(self) -> None: ...

    def finish(self, result: object) -> None: ...


def play(home: str, away: str, field: str, seed: int, duration: float = 16.0) -> tuple[tuple[int, int], Sink]:
    p = preset(field)
    spec = sim_spec(p)
    config = MatchConfig(spec, noise_profile("realistic"), duration, seed, preset_name=p.name)
    start = match_start(config)
    keys = tuple(r.key for r in start.robots)
    streams = match_streams(seed, keys)
    brains: dict[RobotKey, Brain] = {
        k: get_team(home if k.side is Side.HOME else away).make(k.number, p, streams.brains[k]) for k in keys
    }
    sink = Sink()
    result = run_match(config, start, LocalBrains(brains), [sink], (home, away), streams)
    return result.score, sink


def finite_command(c: RobotCommand) -> bool:
    values = [c.vx, c.vy, c.omega] + ([c.kick.distance] if c.kick is not None else [])
    return all(math.isfinite(v) for v in values)


def finite_annotation(a: Annotation) -> bool:
    values: list[float] = []
    for p in (a.positioning_target, a.chosen_kick.target if a.chosen_kick else None):
        if p is not None:
            values += [p.x, p.y]
    if a.chosen_kick is not None:
        values.append(a.chosen_kick.q)
    for k in a.kicks:
        values += [k.target.x, k.target.y, k.q]
    return all(math.isfinite(v) for v in values)


@pytest.mark.slow
@pytest.mark.parametrize("field", PRESETS)
@pytest.mark.parametrize("team", POOL)
def test_pool_team_plays_a_seeded_match_finite_and_deterministic(team: str, field: str) -> None:
    score, sink = play(team, "chaser", field, seed=11)
    ours = [d for _, d in sink.seen if d.key.side is Side.HOME]
    n = preset(field).robots_per_team
    assert {d.key.number for d in ours} == set(range(1, n + 1))
    assert all(finite_command(d.command) for _, d in sink.seen)
    assert all(finite_annotation(d.annotation) for _, d in sink.seen)
    roles = {d.annotation.role for d in ours}
    assert "K" in roles  # somebody played the ball
    assert "G" in roles  # the goalie kept goal
    if n > 3:
        assert "P" in roles  # and with more robots the others took up positions
    again, sink2 = play(team, "chaser", field, seed=11)
    assert again == score
    assert [(t, d.key, d.command) for t, d in sink.seen] == [(t, d.key, d.command) for t, d in sink2.seen]


@pytest.mark.slow
def test_pool_teams_play_each_other() -> None:
    for home, away in (
        ("pressing", "helios"), ("bhuman", "compact"), ("runswift", "naodevils"), ("robojackets", "runswift"),
        ("naodevils", "robojackets"), ("hulks", "naoth"), ("tigers", "stp"),
        ("nubots", "fcportugal"),
        ("roboteam", "tigers"),
        ("cyrus", "helios"),
        ("rhoban", "chaser"),
        ("spqr", "chaser"),
        ("htwk", "chaser"),
        ("wrighteagle", "chaser"),
        ("dutchnao", "chaser"),
        ("thunderbots", "chaser"),
        ("magma", "chaser"),
    ):
        score, sink = play(home, away, "spl2009", seed=3, duration=10.0)
        assert all(finite_command(d.command) for _, d in sink.seen)
        assert min(score) >= 0
