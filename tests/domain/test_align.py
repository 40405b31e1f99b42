"""Kicks priced for the time the kicker needs to line them up (DecisionParams.align_time)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import example, given, settings

from soccermdp.domain.config import PRESETS, DecisionParams
from soccermdp.domain.decision import decide
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.errors import InputError
from tests import strategies as strat
from tests.domain import reference as ref

EXACT = 1e-9
times = strat.align_times


def _with(s: Situation, align_time: float) -> Situation:
    return replace(s, params=replace(s.params, align_time=align_time))


#: Regression (issue 15, seed 663864): an opponent on the ball (t_opp = 0), our kicker 1 m
#: behind it along -y.  The kicks at 3 pi / 2 are straight on (tau = 0: Q kept), but the
#: reference's turn came out as |sin(2 pi)| = 2.4e-16 rad, and with t_opp = 0 any tau > 0
#: gives the ball away: -0.51 instead of -0.33..-0.23.  Turns below STRAIGHT_ON are none.
OPPONENT_ON_THE_BALL = strat.Case(
    strat.FieldCase(5.0, 4.0, 2.0),
    strat.ParamsCase(1.0, 0.9, (0.5, 1.0, 1.5, 2.0), 4),
    (0.0, 0.0),
    (
        strat.RobotCase(0, 0.0, 1.0),
        strat.RobotCase(1, 0.0, 0.0, penalised=True),
        strat.RobotCase(2, 0.0, 0.0, penalised=True),
        strat.RobotCase(3, 0.0, 0.0, penalised=True),
    ),
    (strat.RobotCase(0, 0.0, 0.0),),
)
#: The same on the diagonal: kicker at (1, 1), kicks at 5 pi / 4 straight on (8 angles).
ON_THE_DIAGONAL = strat.Case(
    strat.FieldCase(5.0, 4.0, 2.0),
    strat.ParamsCase(1.0, 0.9, (0.5, 1.0, 1.5, 2.0), 8),
    (0.0, 0.0),
    (strat.RobotCase(0, 1.0, 1.0),),
    (strat.RobotCase(0, 0.0, 0.0),),
)


@settings(max_examples=40, deadline=None)
@given(strat.situations(), times)
@example(OPPONENT_ON_THE_BALL, 1.0)
@example(ON_THE_DIAGONAL, 1.0)
def test_aligned_q_equals_the_reference(c: strat.Case, align_time: float) -> None:
    s = strat.to_situation(c)
    plain, priced = decide(s), decide(_with(s, align_time))
    assert np.array_equal(priced.kicks.q_them, plain.kicks.q_them)
    assert priced.kicks.worst == plain.kicks.worst
    kicker = priced.roles.kicker
    if kicker is None:
        assert np.array_equal(priced.kicks.q_us, plain.kicks.q_us)
        return
    z = priced.kicks.ball
    t_opp = ref.nearest(strat.on_field_xy(c.opp), z.x, z.y) / s.robot_speed
    v_theirs = plain.value.at(z.x, z.y, 1)
    ns = plain.kicks.distances.shape[0]
    expect = [
        ref.aligned_q(
            float(plain.kicks.q_us[k]), float(plain.kicks.angles[k // ns]), (z.x, z.y),
            (kicker.pose.x, kicker.pose.y), t_opp, align_time, v_theirs,
        )
        for k in range(plain.kicks.q_us.shape[0])
    ]
    assert priced.kicks.q_us.tolist() == pytest.approx(expect, abs=EXACT)
    assert float(priced.kicks.q_us[priced.kicks.best]) == pytest.approx(max(expect), abs=EXACT)
    # a convex mix of the kick's Q and the value of losing the ball
    lo = np.minimum(plain.kicks.q_us, v_theirs) - EXACT
    hi = np.maximum(plain.kicks.q_us, v_theirs) + EXACT
    assert bool(np.all((priced.kicks.q_us >= lo) & (priced.kicks.q_us <= hi)))


@pytest.mark.parametrize("c", [OPPONENT_ON_THE_BALL, ON_THE_DIAGONAL])
def test_a_kick_straight_on_keeps_its_q_with_an_opponent_on_the_ball(c: strat.Case) -> None:
    s = strat.to_situation(c)
    plain, priced = decide(s), decide(_with(s, 1.0))
    ns = plain.kicks.distances.shape[0]
    a = 3 if c.params.angles == 4 else 5  # the kick angle pointing from the kicker through the ball
    straight = slice(a * ns, (a + 1) * ns)
    assert np.array_equal(priced.kicks.q_us[straight], plain.kicks.q_us[straight])
    others = np.delete(np.arange(plain.kicks.q_us.shape[0]), np.arange(a * ns, (a + 1) * ns))
    assert np.all(priced.kicks.q_us[others] == plain.value.at(0.0, 0.0, 1))  # the race is lost at once


@settings(max_examples=25, deadline=None)
@given(strat.situations(), times, times)
def test_more_time_to_line_up_never_helps_a_kick(c: strat.Case, t1: float, t2: float) -> None:
    s = strat.to_situation(c)
    a, b = sorted((t1, t2))
    v = decide(s)
    if v.roles.kicker is None:
        return
    z = v.kicks.ball
    theirs = v.value.at(z.x, z.y, 1)
    quick, slow = decide(_with(s, a)).kicks.q_us, decide(_with(s, b)).kicks.q_us
    # the slower the kicker, the nearer every kick's value to losing the ball
    assert bool(np.all(np.abs(slow - theirs) <= np.abs(quick - theirs) + EXACT))


def _field_case() -> Situation:
    p = PRESETS["spl2009"]
    ball = Point(-0.5, 0.3)
    own = (
        RobotState(1, Pose(-2.7, 0.0), goalie=True),
        RobotState(2, Pose(ball.x - 0.3, ball.y, 0.0)),  # right behind the ball, facing +x
        RobotState(3, Pose(-1.5, -1.0)),
    )
    opp = (RobotState(1, Pose(2.7, 0.0), goalie=True), RobotState(2, Pose(0.5, 0.9)))
    return Situation(p.field, p.decision, ball, own, opp, p.robot_speed)


def test_a_kick_straight_on_keeps_its_q_and_a_kick_behind_pays_most() -> None:
    s = _field_case()
    plain, priced = decide(s).kicks, decide(_with(s, 2.0)).kicks
    ns = plain.distances.shape[0]
    ahead = slice(0, ns)  # angle 0: the kicker's line to the ball
    assert np.array_equal(priced.q_us[ahead], plain.q_us[ahead])
    behind = 12 * ns  # angle pi: the kicker must walk half round the ball
    theirs = decide(s).value.at(s.ball.x, s.ball.y, 1)
    t_opp = math.hypot(0.5 - s.ball.x, 0.9 - s.ball.y) / s.robot_speed
    keep = t_opp / (t_opp + 2.0 * math.pi)
    assert float(priced.q_us[behind]) == pytest.approx(keep * plain.q_us[behind] + (1 - keep) * theirs)


def test_nobody_to_race_leaves_the_kicks_alone() -> None:
    s = _field_case()
    nobody = replace(s, opp=(RobotState(9, Pose(0.0, 0.0), penalised=True),))
    assert np.array_equal(decide(_with(nobody, 3.0)).kicks.q_us, decide(nobody).kicks.q_us)


@pytest.mark.parametrize("value", [-0.1, math.nan, math.inf, 31.0])
def test_bad_align_time_is_refused(value: float) -> None:
    with pytest.raises(InputError) as e:
        DecisionParams(align_time=value)
    assert e.value.key == "align_time"
