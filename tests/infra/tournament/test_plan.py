"""Tournament configuration, schedule and seed derivation (pure)."""

from __future__ import annotations

from collections import Counter

import pytest

from soccermdp.errors import InputError
from soccermdp.infra.cli import build_parser
from soccermdp.infra.tournament.plan import (
    MatchOptions,
    TournamentConfig,
    config_from_json,
    match_seed,
    schedule,
)

OPTS = MatchOptions(30.0, "realistic", "spl2009", 2)


def test_seed_depends_on_every_part_of_the_identity_and_nothing_else() -> None:
    s = match_seed(1, "mdp", "chaser", 3)
    assert s == match_seed(1, "mdp", "chaser", 3)
    others = {match_seed(2, "mdp", "chaser", 3), match_seed(1, "chaser", "mdp", 3),
              match_seed(1, "mdp", "chaser", 4), match_seed(1, "mdp", "priority", 3)}
    assert s not in others
    assert len(others) == 4
    assert 0 <= s < 2**63


def test_round_robin_has_every_pairing_with_home_and_away_swapped_evenly() -> None:
    cfg = TournamentConfig(("a", "b", "c", "d"), 4, 9, OPTS)
    tasks = schedule(cfg)
    assert len(tasks) == 6 * 4
    assert len({t.key for t in tasks}) == len(tasks)
    assert len({t.seed for t in tasks}) == len(tasks)
    homes = Counter((t.team_a, t.team_b, t.home) for t in tasks)
    for a, b in cfg.pairings():
        assert homes[(a, b, a)] == 2
        assert homes[(a, b, b)] == 2
    # interleaved: the first round of every pairing comes first
    assert [t.index for t in tasks[:6]] == [0] * 6


def test_versus_plays_one_team_against_each_other_team() -> None:
    cfg = TournamentConfig(("a", "b", "c"), 2, 0, OPTS, versus="b")
    assert cfg.pairings() == [("b", "a"), ("b", "c")]
    assert all("b" in (t.home, t.away) for t in schedule(cfg))


def test_seeds_survive_adding_a_team_and_switching_to_versus() -> None:
    small = {t.key: t.seed for t in schedule(TournamentConfig(("a", "b"), 3, 4, OPTS))}
    big = {t.key: t.seed for t in schedule(TournamentConfig(("a", "b", "c"), 3, 4, OPTS))}
    vs = {t.key: t.seed for t in schedule(TournamentConfig(("a", "b", "c"), 3, 4, OPTS, versus="a"))}
    assert small.items() <= big.items()
    assert small.items() <= vs.items()


def test_the_stored_command_parses_as_the_same_match() -> None:
    task = schedule(TournamentConfig(("mdp", "chaser"), 2, 1, OPTS))[1]
    args = build_parser().parse_args(task.command().split()[1:])
    assert args.command == "match"
    assert (args.home, args.away, args.seed) == ("chaser", "mdp", task.seed)
    assert (args.duration, args.noise, args.field, args.robots) == (30.0, "realistic", "spl2009", 2)


@pytest.mark.parametrize(
    ("teams", "matches", "versus", "key"),
    [
        (("a",), 2, None, "--teams"),
        (("a", "a"), 2, None, "--teams"),
        (("a", "b"), 0, None, "--matches"),
        (("a", "b"), 2, "c", "--versus"),
    ],
)
def test_bad_configurations_name_the_option(
    teams: tuple[str, ...], matches: int, versus: str | None, key: str
) -> None:
    with pytest.raises(InputError) as err:
        TournamentConfig(teams, matches, 0, OPTS, versus)
    assert err.value.key == key


def test_placement_is_stored_replayed_and_absent_when_zero() -> None:
    placed = MatchOptions(30.0, "perfect", "spl2009", None, 0.05)
    cfg = TournamentConfig(("mdp", "chaser"), 2, 1, placed)
    assert config_from_json(cfg.to_json()) == cfg
    task = schedule(cfg)[0]
    args = build_parser().parse_args(task.command().split()[1:])
    assert args.placement == 0.05
    # files written before the option existed hold no "placement": they still match a placement of 0
    plain = TournamentConfig(("mdp", "chaser"), 2, 1, MatchOptions(30.0, "perfect", "spl2009"))
    assert "placement" not in plain.to_json()["options"]
    assert plain.fingerprint() != cfg.fingerprint()


def test_configuration_round_trips_through_json() -> None:
    cfg = TournamentConfig(("a", "b", "c"), 7, 3, OPTS, versus="c")
    assert config_from_json(cfg.to_json()) == cfg
    assert cfg.fingerprint() != TournamentConfig(("a", "b", "c"), 8, 3, OPTS, versus="c").fingerprint()
