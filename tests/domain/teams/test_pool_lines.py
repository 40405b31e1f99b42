"""Pool teams on the field's lines: no crash, finite commands and annotations, ball seen or not.

One test for the teams whose own test files each had a copy of it (sessions 10-11); the
scene is ``tests.strategies.line_scenes`` (the ball and our robot on or beyond a line, with
or without team-mates, at 3, 5 and 7 a side).  ``fcportugal`` keeps its own version, which
also draws the ball's velocity.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Pose
from soccermdp.domain.teams.registry import get_team
from tests import strategies as strat
from tests.domain.skills.kinematic import perception
from tests.domain.teams.test_pool_matches import finite_annotation, finite_command

TEAMS = ("nubots", "rhoban", "spqr", "htwk", "wrighteagle", "dutchnao", "thunderbots", "magma")


@pytest.mark.parametrize("team", TEAMS)
@settings(max_examples=40, deadline=None)
@given(scene=strat.line_scenes())
def test_no_crash_on_the_lines_alone_or_with_team_mates(team: str, scene: strat.LineScene) -> None:
    name, n, ball, me, mates = scene
    preset = PRESETS[name]
    hx = preset.field.half_length
    brain = get_team(team).make(n, preset, np.random.default_rng(0))
    cmd, ann = brain.think(perception(me, ball, mates, [(1, Pose(hx - 0.3, 0.0, math.pi))], number=n))
    assert finite_command(cmd)
    assert finite_annotation(ann)
    cmd, _ = brain.think(perception(me, None, mates, number=n, time=0.1))  # the ball unseen
    assert finite_command(cmd)
