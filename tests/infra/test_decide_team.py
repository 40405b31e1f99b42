"""``soccermdp decide --team``: one decision as an mdp team takes it (its decision parameters)."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from soccermdp.domain.config import PRESETS
from soccermdp.domain.decision import decide
from soccermdp.domain.teams.registry import decision_overrides, get_team
from soccermdp.errors import InputError
from soccermdp.infra.jsonio import decision_to_json, parse_situation
from tests.infra.cli_process import REPO, run_cli

EXAMPLE = REPO / "examples" / "situation.json"


def _brain_params(name: str) -> object:
    """The DecisionParams a brain of the team really decides with (made as a tournament makes it)."""
    brain = get_team(name).make(2, PRESETS["spl2009"], np.random.default_rng(0))
    return brain.preset.decision  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    "name", ["mdp", "mdp-aligned", "mdp-nobox", "mdp-ready", "best", "mdp-noopp", "mdp@gamma=0.8"]
)
def test_the_overrides_are_what_the_teams_brains_decide_with(name: str) -> None:
    base = PRESETS["spl2009"].decision
    assert replace(base, **decision_overrides(name)) == _brain_params(name)  # type: ignore[arg-type]


def test_the_command_decides_with_the_teams_parameters() -> None:
    obj = json.loads(EXAMPLE.read_text())
    s = parse_situation(obj)
    swift = replace(s.params, align_time=1.71, support_when_flat=True, own_box_theirs=True)  # written out
    expect = decision_to_json(decide(replace(s, params=swift)))  # best: mdp-anticipate (0.10.0)
    r = run_cli("decide", str(EXAMPLE), "--team", "best")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == json.loads(json.dumps(expect))
    plain = run_cli("decide", str(EXAMPLE))
    assert json.loads(plain.stdout) == json.loads(json.dumps(decision_to_json(decide(s))))
    summary = run_cli("decide", str(EXAMPLE), "--summary", "--team", "mdp-nobox")
    line = "as team mdp-nobox: align_time 1.5, own_box_theirs, support_when_flat"
    assert summary.stdout.splitlines()[1] == line


@pytest.mark.parametrize(
    ("name", "why"),
    [
        ("chaser", "does not decide with the ball-control MDP"),
        ("mdp-coord", "positions by CoordinatedPositioning"),
        ("mdp-formation", "positions by FormationPositioning"),
        ("mdp-chaserkick", "kicks by GoalCentreKick"),
        ("mdp-learned", "learned model"),
        ("nosuch", "unknown team 'nosuch'"),
    ],
)
def test_teams_that_decide_otherwise_are_refused_by_name(name: str, why: str) -> None:
    with pytest.raises(InputError, match=why):
        decision_overrides(name)
    r = run_cli("decide", str(EXAMPLE), "--team", name)
    assert r.returncode == 2
    assert r.stdout == ""
    assert r.stderr.startswith("soccermdp decide: error: team: ")
    assert "Traceback" not in r.stderr
