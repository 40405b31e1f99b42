"""The compiled solve's p_own and V(ball, 1) at the ball (issue 16, session 8) are the separate
kernels' numbers, bit for bit: what decide used before it took them from the solve."""

from __future__ import annotations

from hypothesis import given, settings

from soccermdp.domain import kernels
from soccermdp.domain.decision import _constants, _solve_and_kick
from tests import strategies as strat


@settings(max_examples=60, deadline=None)
@given(strat.situations(max_nx=8, max_ny=6))
def test_p_now_and_their_value_are_the_separate_kernels(c: strat.Case) -> None:
    s = strat.to_situation(c)
    consts = _constants(s.field, s.params)
    value, kicks, d_own, d_opp, p_now, theirs = _solve_and_kick(s, consts[0], None, consts)
    assert p_now == kernels.split(d_own, d_opp)[0]
    z = kicks.ball
    assert theirs == value.at(z.x, z.y, 1)
