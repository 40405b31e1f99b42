"""decide(): asking for one robot's positioning changes nothing else."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings

from soccermdp.domain.decision import DecisionMaker, decide
from tests import strategies as strat


@settings(max_examples=40, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8, min_own=2))
def test_positioning_for_one_robot_is_that_robot_of_the_whole_decision(c: strat.Case) -> None:
    s = strat.to_situation(c)
    whole = decide(s)
    for r in s.own:
        one = decide(s, positioning_for=r.id)
        assert one.positioning == ({r.id: whole.positioning[r.id]} if r.id in whole.positioning else {})
        assert one.roles == whole.roles
        assert one.p_now == whole.p_now
        assert np.array_equal(one.value.own, whole.value.own)
        assert np.array_equal(one.kicks.q_us, whole.kicks.q_us)
        assert np.array_equal(one.kicks.q_them, whole.kicks.q_them)
        assert (one.kicks.best, one.kicks.worst) == (whole.kicks.best, whole.kicks.worst)


def test_the_maker_passes_positioning_for_on() -> None:
    own = (
        strat.RobotCase(1, -2.8, 0.0, goalie=True),
        strat.RobotCase(2, 0.3, -0.4),
        strat.RobotCase(3, -0.5, 1.2),
    )
    opp = (strat.RobotCase(1, 2.8, 0.0, goalie=True), strat.RobotCase(2, 0.4, 0.5))
    params = strat.ParamsCase(0.5, 0.9, (0.75, 1.5), 24)
    c = strat.Case(strat.FieldCase(6.0, 4.0, 1.4), params, (0.0, 0.0), own, opp)
    s = strat.to_situation(c)
    whole = DecisionMaker().decide(s)
    assert set(whole.positioning) == {3}  # 2 kicks, 3 positions
    assert DecisionMaker().decide(s, positioning_for=2).positioning == {}
    assert DecisionMaker().decide(s, positioning_for=3).positioning == whole.positioning
