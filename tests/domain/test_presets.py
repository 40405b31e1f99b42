"""Every preset carries its robots' body; the decisions' speed and the simulated world come from it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from soccermdp.domain.config import PRESETS
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import BodySpec
from soccermdp.domain.teams.registry import get_team


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_the_decision_speed_is_the_body_the_simulator_walks(name: str) -> None:
    """``ssl-b`` decided with 2.0 m/s (and spl2020 / spl2023 with 0.25 / 0.3 m/s) while its
    robots walked NAO-like bodies at 0.2 m/s forward."""
    p = PRESETS[name]
    assert p.robot_speed == p.body.max_forward == sim_spec(p).body.max_forward
    assert sim_spec(p).body == p.body


def test_a_faster_body_makes_the_world_the_teams_and_the_decisions_faster() -> None:
    fast = BodySpec(max_forward=0.4, max_backward=0.2, max_sideways=0.25)
    p = replace(PRESETS["spl2023"], body=fast)
    assert p.robot_speed == 0.4
    assert sim_spec(p).body is fast
    for team in ("mdp-aligned", "dominant", "chaser", "bhuman"):
        brain = get_team(team).make(2, p, np.random.default_rng(0))
        assert getattr(brain, "body", None) is fast, team  # the skills steer the preset's body
