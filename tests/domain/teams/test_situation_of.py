"""The mdp team's situation: the same object the validating constructor builds, and the same refusals.

``situation_of`` checks and clamps in one pass and then builds the situation
unchecked (:meth:`Situation.trusted`); these tests hold it to what
``Situation(...)`` itself would give or refuse.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import SeenRobot
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.domain.teams.mdp import CLAMP_MARGIN, situation_of
from soccermdp.errors import InputError
from tests.domain.skills.kinematic import perception

P = preset("spl2009")
HX = P.field.half_length + CLAMP_MARGIN
HY = P.field.half_width + CLAMP_MARGIN


def poses(spread: float) -> st.SearchStrategy[Pose]:
    return st.builds(
        Pose,
        st.floats(-3.0 - spread, 3.0 + spread),
        st.floats(-2.0 - spread, 2.0 + spread),
        st.floats(-math.pi, math.pi),
    )


def clamped(p: Pose) -> Pose:
    return Pose(min(max(p.x, -HX), HX), min(max(p.y, -HY), HY), p.theta)


@settings(max_examples=80, deadline=None)
@given(poses(2.0), st.lists(poses(2.0), max_size=3), st.lists(poses(2.0), max_size=4), poses(2.0))
def test_equals_the_validated_situation(me: Pose, mates: list[Pose], opps: list[Pose], ball: Pose) -> None:
    per = perception(
        me, Point(ball.x, ball.y), [(k + 3, p) for k, p in enumerate(mates)],
        [(k + 1, p) for k, p in enumerate(opps)],
    )
    s = situation_of(per, P, Point(ball.x, ball.y))
    own = tuple(
        RobotState(r.number, clamped(r.pose), r.goalie or r.number == 1, r.penalised)
        for r in (per.me, *per.teammates)
    )
    opp = tuple(RobotState(r.number, clamped(r.pose), r.goalie or r.number == 1) for r in per.opponents)
    b = clamped(ball)
    expected = Situation(
        P.field, P.decision, Point(b.x, b.y), own,
        opp or (RobotState(-1, Pose(0.0, 0.0), penalised=True),), P.robot_speed,
    )
    for name in ("field", "params", "ball", "own", "opp", "robot_speed"):
        assert getattr(s, name) == getattr(expected, name), name
    assert np.array_equal(s.own_xy, expected.own_xy)
    assert np.array_equal(s.opp_xy, expected.opp_xy)
    assert s.own_xy.shape == expected.own_xy.shape
    assert s.opp_xy.shape == expected.opp_xy.shape
    assert not s.own_xy.flags.writeable
    assert not s.opp_xy.flags.writeable


@pytest.mark.parametrize(
    ("me", "mates", "opps", "key"),
    [
        (Pose(math.nan, 0.0), [], [(1, Pose(1.0, 0.0))], "own[0].pose"),
        (Pose(0.0, 0.0, math.inf), [], [(1, Pose(1.0, 0.0))], "own[0].pose"),
        (Pose(0.0, 0.0), [], [(1, Pose(1.0, math.nan))], "opp[0].pose"),
        (Pose(0.0, 0.0), [(2, Pose(1.0, 1.0))], [(1, Pose(1.0, 0.0))], "own[1].id"),  # number 2 twice
        (Pose(0.0, 0.0), [], [(1, Pose(1.0, 0.0)), (1, Pose(2.0, 0.0))], "opp[1].id"),  # number 1 twice
    ],
)
def test_refuses_what_the_situation_refuses(
    me: Pose, mates: list[tuple[int, Pose]], opps: list[tuple[int, Pose]], key: str
) -> None:
    per = perception(me, Point(0.0, 0.0), mates, opps)
    with pytest.raises(InputError) as e:
        situation_of(per, P, Point(0.0, 0.0))
    assert e.value.key == key


def test_two_goalies_are_refused() -> None:
    per = perception(Pose(0.0, 0.0), Point(0.0, 0.0), [], [(1, Pose(1.0, 0.0))])
    per = replace(per, opponents=(*per.opponents, SeenRobot(3, Pose(2.0, 0.0), goalie=True)))
    with pytest.raises(InputError) as e:
        situation_of(per, P, Point(0.0, 0.0))
    assert e.value.key == "opp"
    assert "2 robots are marked goalie" in e.value.problem


def test_a_nan_ball_is_refused() -> None:
    per = perception(Pose(0.0, 0.0), None, [], [(1, Pose(1.0, 0.0))])
    with pytest.raises(InputError) as e:
        situation_of(per, P, Point(math.nan, 0.0))
    assert e.value.key == "ball"
