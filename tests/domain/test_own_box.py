"""Kicks into our own penalty area priced as the opponents' ball (DecisionParams.own_box_theirs)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings

from soccermdp.domain.config import PRESETS
from soccermdp.domain.decision import decide
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import Outcome
from soccermdp.domain.situation import RobotState, Situation
from tests import strategies as strat
from tests.domain import reference as ref

EXACT = 1e-9


def _with(s: Situation, on: bool, align_time: float = 0.0) -> Situation:
    return replace(s, params=replace(s.params, own_box_theirs=on, align_time=align_time))


def _in_own_box(s: Situation, x: float, y: float) -> bool:
    """The penalty area, written out: 0.1 L deep from our goal line, goal width + 1.6 m wide."""
    f = s.field
    return x <= -0.5 * f.length + 0.1 * f.length and abs(y) <= min(0.5 * f.width, 0.5 * f.goal_width + 0.8)


@settings(max_examples=40, deadline=None)
@given(strat.situations())
def test_kicks_into_the_own_box_are_worth_the_opponents_value_there(c: strat.Case) -> None:
    s = strat.to_situation(c)
    plain, priced = decide(_with(s, False)), decide(_with(s, True))
    assert np.array_equal(priced.value.own, plain.value.own)  # the MDP is untouched
    assert np.array_equal(priced.kicks.q_them, plain.kicks.q_them)
    assert priced.kicks.worst == plain.kicks.worst
    g = ref.make_grid(strat.ref_field(c.field), c.params.cell)
    expect = []
    for k in range(plain.kicks.q_us.shape[0]):
        x, y = plain.kicks.targets[k]
        inside = int(plain.kicks.outcomes[k]) == Outcome.FIELD and _in_own_box(s, float(x), float(y))
        v_theirs = ref.interpolate(g, plain.value.opp, float(x), float(y))
        expect.append(v_theirs if inside else float(plain.kicks.q_us[k]))
    assert priced.kicks.q_us.tolist() == pytest.approx(expect, abs=EXACT)
    assert float(priced.kicks.q_us[priced.kicks.best]) == pytest.approx(max(expect), abs=EXACT)


def _back_pass_case() -> Situation:
    """Our kicker at the edge of our box facing our goal, our goalie free, an opponent upfield."""
    p = PRESETS["spl2009"]
    ball = Point(-1.9, 0.2)
    own = (
        RobotState(1, Pose(-2.65, 0.0), goalie=True),
        RobotState(2, Pose(ball.x + 0.25, ball.y, 3.14159)),  # upfield of the ball, facing our goal
        RobotState(3, Pose(0.5, -1.0)),
    )
    opp = (
        RobotState(1, Pose(2.7, 0.0), goalie=True),
        RobotState(2, Pose(-1.0, 0.8)),
        RobotState(3, Pose(0.0, -0.5)),
    )
    return Situation(p.field, p.decision, ball, own, opp, p.robot_speed)


def test_a_back_pass_to_the_goalie_gives_way_to_a_kick_out_of_the_box() -> None:
    s = _back_pass_case()
    plain = decide(_with(s, False, 1.5)).kicks
    priced = decide(_with(s, True, 1.5)).kicks
    assert _in_own_box(s, *map(float, plain.targets[plain.best]))  # MODEL.md: pass it to the goalie
    assert not _in_own_box(s, *map(float, priced.targets[priced.best]))
    lowered = priced.q_us < plain.q_us
    assert lowered.any()
    assert all(_in_own_box(s, *map(float, plain.targets[k])) for k in np.flatnonzero(lowered))


def test_off_by_default_is_modelmd() -> None:
    assert PRESETS["spl2009"].decision.own_box_theirs is False
