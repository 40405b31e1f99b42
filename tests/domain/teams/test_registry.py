"""The registry: five teams, unknown names refused by name, brains that think deterministically."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, GamePhase, RobotCommand
from soccermdp.domain.skills.kick import SWIFT_APPROACH
from soccermdp.domain.teams.mdp import DecisionCoreKick, MdpFactory, MdpVariant
from soccermdp.domain.teams.registry import (
    ALIASES,
    LINEUP_TIME,
    SWIFT_TIME,
    decision_overrides,
    get_team,
    list_aliases,
    list_teams,
)
from soccermdp.errors import InputError
from tests.domain.skills.kinematic import perception

NAMES = ["mdp", "chaser", "priority", "voronoi", "dominant"]
#: The opponent pool (docs/teams.md): development pool first, then the held-out pool.
POOL = ["pressing", "compact", "bhuman", "helios", "utaustinvilla"]
#: The second held-out pool (docs/evaluation-plan.md, session 6).
POOL2 = ["runswift", "naodevils", "robojackets"]
#: The third held-out pool (docs/evaluation-plan.md, session 9).
POOL3 = ["hulks", "naoth", "tigers", "stp"]
#: The fourth held-out pool (docs/evaluation-plan.md, session 10).
POOL4 = ["nubots", "roboteam", "fcportugal", "cyrus"]
#: The fifth held-out pool (docs/evaluation-plan.md, session 11).
POOL5 = ["rhoban", "spqr", "htwk", "wrighteagle"]
#: The sixth held-out pool (docs/evaluation-plan.md, session 12).
POOL6 = ["dutchnao"]
#: The seventh held-out pool (docs/evaluation-plan.md, session 12).
POOL7 = ["thunderbots", "magma"]
OWN = [(1, Pose(-2.7, 0.0, 0.0)), (2, Pose(-0.4, 0.3, 0.2)), (3, Pose(-1.2, -1.0, 0.5))]
OPP = [(1, Pose(2.7, 0.0, 3.1)), (2, Pose(0.9, -0.2, 3.0)), (3, Pose(1.5, 1.1, -3.0))]


def test_lists_the_five_teams_then_the_improvements_then_the_ablations_then_the_pool() -> None:
    assert [t.name for t in list_teams()] == [
        *NAMES, "mdp-robust", "mdp-blocking", "mdp-committed", "mdp-aligned", "mdp-closeblock",
        "mdp-support", "mdp-nobox", "mdp-duel", "mdp-duel-ours", "mdp-ready", "mdp-lineup",
        "mdp-swift", "mdp-anticipate",
        "mdp-keeper", "mdp-intercept",
        "mdp-keeper-intercept", "mdp-shooter",
        "mdp-coord",
        "mdp-learned", "mdp-learned-shots",
        "mdp-formation", "mdp-noopp", "mdp-chaserkick",
        *POOL, *POOL2, *POOL3, *POOL4, *POOL5,
        *POOL6, *POOL7,
    ]
    for t in list_teams():
        assert get_team(t.name) is t
        assert t.description


def test_best_names_the_strongest_team_and_decides_as_it() -> None:
    best = get_team("best")
    assert ALIASES["best"] in [t.name for t in list_teams()]
    assert best.name == "best"
    assert "best" not in [t.name for t in list_teams()]  # "all teams" does not play it twice
    assert [a.name for a in list_aliases()] == ["best"]
    target = get_team(ALIASES["best"])
    assert best.make is target.make
    assert ALIASES["best"] in best.description


def test_unknown_team_is_refused_by_name() -> None:
    with pytest.raises(InputError) as e:
        get_team("tiki-taka")
    assert e.value.key == "team"
    assert "'tiki-taka'" in str(e.value)
    for name in NAMES:
        assert name in str(e.value)


def _inputs(number: int, t: int) -> object:
    me = dict(OWN)[number]
    mates = [(n, p) for n, p in OWN if n != number]
    ball = None if t % 4 == 3 else Point(0.5 - 0.05 * t, 0.2)
    phase = GamePhase.READY if t < 2 else GamePhase.PLAYING
    return perception(me, ball, mates, OPP, number=number, phase=phase, time=0.1 * t)


@pytest.mark.parametrize(
    "name", [*NAMES, "mdp-swift", "best", *POOL, *POOL2, *POOL3, *POOL4, *POOL5, *POOL6, *POOL7]
)
def test_brains_think_deterministically(name: str) -> None:
    team = get_team(name)
    preset = PRESETS["spl2009"]
    runs = []
    for _ in range(2):
        brains = {n: team.make(n, preset, np.random.default_rng(7)) for n, _ in OWN}
        out = []
        for t in range(8):
            for n, b in brains.items():
                cmd, ann = b.think(_inputs(n, t))  # type: ignore[arg-type]
                assert isinstance(cmd, RobotCommand)
                assert isinstance(ann, Annotation)
                assert ann.role in {"G", "K", "P"}
                out.append((cmd, ann))
        runs.append(out)
    assert runs[0] == runs[1]
    # the goalie is robot 1 in every team
    assert all(ann.role == "G" for cmd, ann in runs[0][0::3])


def test_lineup_is_nobox_with_the_measured_lining_up_time() -> None:
    """mdp-lineup changes one number of mdp-nobox's decision: the seconds per radian."""
    nobox, lineup = decision_overrides("mdp-nobox"), decision_overrides("mdp-lineup")
    assert lineup == {**nobox, "align_time": LINEUP_TIME}
    assert nobox["align_time"] < LINEUP_TIME


def test_swift_is_nobox_with_the_quicker_line_up_and_its_price() -> None:
    """mdp-swift: mdp-nobox's decision priced at its own skill's time, and that skill."""
    spec = get_team("mdp-swift")
    assert isinstance(spec.make, MdpFactory)
    assert spec.make.variant == MdpVariant(kicking=DecisionCoreKick(approach=SWIFT_APPROACH))
    assert decision_overrides("mdp-swift") == {**decision_overrides("mdp-nobox"), "align_time": SWIFT_TIME}
    assert SWIFT_TIME < LINEUP_TIME


def test_anticipate_is_swift_deciding_for_the_rest_point() -> None:
    spec, swift = get_team("mdp-anticipate"), get_team("mdp-swift")
    assert isinstance(spec.make, MdpFactory)
    assert isinstance(swift.make, MdpFactory)
    assert spec.make.variant == replace(swift.make.variant, anticipate=True)
    assert spec.make.decision == swift.make.decision
