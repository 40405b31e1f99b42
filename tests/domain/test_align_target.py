"""Kicks priced for lining up at their target (DecisionParams.align_at_target, team mdp-ready)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings

from soccermdp.domain.config import PRESETS, DecisionParams
from soccermdp.domain.decision import decide, receivers
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import Outcome, realigned
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.errors import InputError
from tests import strategies as strat
from tests.domain import reference as ref

EXACT = 1e-9
times = strat.align_times


def _with(s: Situation, on: bool, align_time: float, own_box: bool = False) -> Situation:
    p = replace(s.params, align_time=align_time, align_at_target=on, own_box_theirs=own_box)
    return replace(s, params=p)


def _realigned(
    s: Situation, g: ref.Grid, plain_q: float, outcome: int, target: tuple[float, float], kicker_id: int,
    v_own: np.ndarray, v_opp: np.ndarray, align_time: float,
) -> float:
    """docs/model.md "Lining up at the target", written out for one kick."""
    if outcome != Outcome.FIELD:
        return plain_q
    tx, ty = target
    opp = [(r.pose.x, r.pose.y) for r in s.opp if not r.penalised]
    own = [(r.pose.x, r.pose.y) for r in s.own if not r.penalised]
    z = s.ball
    takers = [
        (z.x, z.y) if r.id == kicker_id else (r.pose.x, r.pose.y)
        for r in s.own
        if not r.penalised and (not r.goalie or r.id == kicker_id)
    ]
    if not opp or not takers:
        return plain_q
    e = min(math.hypot(tx - x, ty - y) for x, y in opp)
    d, receiver = math.inf, (0.0, 0.0)
    for x, y in takers:  # the first of the nearest
        di = math.hypot(tx - x, ty - y)
        if di < d:
            d, receiver = di, (x, y)
    heading = math.atan2(ty - receiver[1], tx - receiver[0])
    to_goal = math.atan2(0.0 - ty, 0.5 * s.field.length - tx)
    turn = abs(math.atan2(math.sin(to_goal - heading), math.cos(to_goal - heading)))
    if turn < ref.STRAIGHT_ON:
        return plain_q
    tau = align_time * turn
    t_rem = max(e - d, 0.0) / s.robot_speed
    r = t_rem / (t_rem + tau)
    d_own = min(math.hypot(tx - x, ty - y) for x, y in own)
    p_own = e / (d_own + e) if d_own + e > 0.0 else 0.5
    v0, v1 = ref.interpolate(g, v_own, tx, ty), ref.interpolate(g, v_opp, tx, ty)
    return plain_q - p_own * (1.0 - r) * (v0 - v1)


@settings(max_examples=40, deadline=None)
@given(strat.situations(), times)
def test_realigned_q_equals_the_reference_then_the_kickers_lining_up(
    c: strat.Case, align_time: float
) -> None:
    s = strat.to_situation(c)
    plain, priced = decide(s), decide(_with(s, True, align_time))
    assert np.array_equal(priced.value.own, plain.value.own)  # the MDP is untouched
    assert np.array_equal(priced.kicks.q_them, plain.kicks.q_them)
    assert priced.kicks.worst == plain.kicks.worst
    kicker = priced.roles.kicker
    if kicker is None:
        assert np.array_equal(priced.kicks.q_us, plain.kicks.q_us)
        return
    g = ref.make_grid(strat.ref_field(c.field), c.params.cell)
    z = priced.kicks.ball
    t_opp = ref.nearest(strat.on_field_xy(c.opp), z.x, z.y) / s.robot_speed
    v_theirs = plain.value.at(z.x, z.y, 1)
    ns = plain.kicks.distances.shape[0]
    expect = []
    for k in range(plain.kicks.q_us.shape[0]):
        target = (float(plain.kicks.targets[k, 0]), float(plain.kicks.targets[k, 1]))
        q = _realigned(
            s, g, float(plain.kicks.q_us[k]), int(plain.kicks.outcomes[k]), target, kicker.id,
            plain.value.own, plain.value.opp, align_time,
        )
        angle = float(plain.kicks.angles[k // ns])
        at = (kicker.pose.x, kicker.pose.y)
        expect.append(ref.aligned_q(q, angle, (z.x, z.y), at, t_opp, align_time, v_theirs))
    assert priced.kicks.q_us.tolist() == pytest.approx(expect, abs=EXACT)
    assert float(priced.kicks.q_us[priced.kicks.best]) == pytest.approx(max(expect), abs=EXACT)


@settings(max_examples=40, deadline=None)
@given(strat.situations(), times, times)
def test_q_moves_from_modelmd_towards_their_value_at_the_target_the_more_the_slower_the_turn(
    c: strat.Case, a: float, b: float
) -> None:
    """Q' - V(t, 1) = p_own r (V(t, 0) - V(t, 1)) with r in [0, 1] falling with ``align_time``:
    Q' lies between MODEL.md's Q and V(t, 1), and a slower turn moves it further."""
    s = strat.to_situation(c)
    d = decide(s)  # MODEL.md
    kicker = d.roles.kicker
    if kicker is None:
        return
    takers = receivers(s.own, kicker, d.kicks.ball)
    fast, slow = (
        realigned(d.kicks, d.value, s.own_xy, s.opp_xy, takers, t, s.robot_speed) for t in sorted((a, b))
    )
    field = d.kicks.outcomes == int(Outcome.FIELD)
    assert np.array_equal(fast.q_us[~field], d.kicks.q_us[~field])  # goals, own goals, outs
    assert np.array_equal(fast.q_them, d.kicks.q_them)
    for k in np.flatnonzero(field).tolist():
        tx, ty = float(d.kicks.targets[k, 0]), float(d.kicks.targets[k, 1])
        q, v1 = float(d.kicks.q_us[k]), d.value.at(tx, ty, 1)
        assert min(q, v1) - EXACT <= float(fast.q_us[k]) <= max(q, v1) + EXACT
        assert abs(float(slow.q_us[k]) - q) >= abs(float(fast.q_us[k]) - q) - EXACT
    assert float(fast.q_us[fast.best]) == float(fast.q_us.max())


def _own_third_case(opponent_x: float) -> Situation:
    """Session 10's diagnosis: our kicker came from upfield and faces its own goal at the ball in our
    third; an opponent walks up from in front, our goalie in its box, a team-mate upfield."""
    p = PRESETS["spl2009"]
    ball = Point(-1.4, -0.1)
    own = (
        RobotState(1, Pose(-2.65, 0.0), goalie=True),
        RobotState(2, Pose(ball.x + 0.3, ball.y, math.pi)),
        RobotState(3, Pose(0.5, -1.0)),
    )
    opp = (
        RobotState(1, Pose(2.7, 0.0), goalie=True),
        RobotState(2, Pose(opponent_x, 0.2)),
        RobotState(3, Pose(0.8, 1.0)),
    )
    return Situation(p.field, p.decision, ball, own, opp, p.robot_speed)


@pytest.mark.parametrize("opponent_x", [-0.6, -0.2, 0.3])
def test_the_weak_kick_back_towards_our_goal_gives_way_to_a_kick_forward(opponent_x: float) -> None:
    s = _own_third_case(opponent_x)
    nobox = decide(_with(s, False, 1.5, own_box=True)).kicks  # mdp-nobox's pricing
    ready = decide(_with(s, True, 1.5, own_box=True)).kicks  # mdp-ready's
    back, forward = nobox.best_kick, ready.best_kick
    assert back.outcome is Outcome.FIELD
    assert math.cos(back.angle) < -0.9
    assert back.distance == min(s.params.kicks)
    assert math.cos(forward.angle) > 0.5
    # it is the kick back that lost value: its receiver (the kicker, following the ball) faces our goal
    assert float(ready.q_us[nobox.best]) < back.q - 0.05


def test_without_opponents_nothing_changes() -> None:
    s = _own_third_case(0.0)
    s = replace(s, opp=tuple(replace(r, penalised=True) for r in s.opp))
    assert np.array_equal(decide(_with(s, True, 1.5)).kicks.q_us, decide(_with(s, False, 1.5)).kicks.q_us)


def test_the_receiver_is_a_field_player_and_the_kicker_is_at_the_ball() -> None:
    s = _own_third_case(0.0)
    kicker = decide(s).roles.kicker
    assert kicker is not None
    assert kicker.id == 2
    assert receivers(s.own, kicker, s.ball).tolist() == [[s.ball.x, s.ball.y], [0.5, -1.0]]
    alone = replace(s, own=(s.own[0], *(replace(r, penalised=True) for r in s.own[1:])))
    goalie = decide(alone).roles.kicker
    assert goalie is not None
    assert goalie.id == 1
    assert receivers(alone.own, goalie, s.ball).tolist() == [[s.ball.x, s.ball.y]]


@pytest.mark.parametrize(
    "changes",
    [
        {"align_at_target": True},  # no align_time
        {"align_at_target": True, "align_time": 1.5, "block_radius": 0.2},
        {"align_at_target": True, "align_time": 1.5, "kick_angle_sd": 0.1},
    ],
)
def test_bad_combinations_name_the_parameter(changes: dict[str, object]) -> None:
    with pytest.raises(InputError) as e:
        DecisionParams(**changes)  # type: ignore[arg-type]
    assert "align_at_target" in str(e.value)


def test_off_by_default_is_modelmd() -> None:
    assert PRESETS["spl2009"].decision.align_at_target is False
