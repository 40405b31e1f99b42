"""Kicks scored over their scatter: the expected Q equals a plain reference, and degrades gracefully."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import DecisionParams
from soccermdp.domain.decision import Decision, decide
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import evaluate_kicks
from soccermdp.domain.situation import Situation
from soccermdp.errors import InputError
from tests import strategies as strat
from tests.domain import reference as ref

EXACT = 1e-9
sds = st.tuples(st.floats(0.0, 0.3), st.floats(0.0, 0.3))


def _decided(c: strat.Case, a_sd: float, d_sd: float) -> Decision:
    s = strat.to_situation(c)
    return decide(replace(s, params=replace(s.params, kick_angle_sd=a_sd, kick_distance_sd=d_sd)))


def _scattered(c: strat.Case, a_sd: float, d_sd: float) -> tuple[np.ndarray, np.ndarray, int, int]:
    d = _decided(c, a_sd, d_sd)
    return d.kicks.q_us, d.kicks.q_them, d.kicks.best, d.kicks.worst


@settings(max_examples=40, deadline=None)
@given(strat.situations(), sds)
def test_expected_q_equals_the_reference(c: strat.Case, sd: tuple[float, float]) -> None:
    d = _decided(c, *sd)
    q_us, q_them, best, worst = d.kicks.q_us, d.kicks.q_them, d.kicks.best, d.kicks.worst
    r = strat.to_reference(c, strat.ref_value(d.value))
    p = c.params
    expect = ref.scattered_kicks(
        strat.ref_field(c.field), r.grid, r.value, c.ball, p.kicks, p.angles,
        strat.on_field_xy(c.own), strat.on_field_xy(c.opp), *sd,
    )
    for k, (qu, qt) in enumerate(expect):
        assert float(q_us[k]) == pytest.approx(qu, abs=EXACT)
        assert float(q_them[k]) == pytest.approx(qt, abs=EXACT)
    assert float(q_us[best]) == pytest.approx(max(q for q, _ in expect), abs=EXACT)
    assert float(q_them[worst]) == pytest.approx(min(q for _, q in expect), abs=EXACT)


@settings(max_examples=30, deadline=None)
@given(strat.situations())
def test_no_scatter_is_the_ideal_kick(c: strat.Case) -> None:
    ideal = decide(strat.to_situation(c)).kicks
    q_us, q_them, best, worst = _scattered(c, 0.0, 0.0)
    assert np.array_equal(q_us, ideal.q_us)
    assert np.array_equal(q_them, ideal.q_them)
    assert (best, worst) == (ideal.best, ideal.worst)


@settings(max_examples=30, deadline=None)
@given(strat.situations(), sds)
def test_expected_q_lies_within_the_values_bounds(c: strat.Case, sd: tuple[float, float]) -> None:
    q_us, q_them, _, _ = _scattered(c, *sd)
    assert np.all(np.abs(q_us) <= 1.0 + EXACT)
    assert np.all(np.abs(q_them) <= 1.0 + EXACT)


def test_scatter_lowers_a_shot_that_grazes_the_post() -> None:
    """A kick that just scores ideally misses sometimes under scatter; a central shot keeps its +1."""
    c = strat.Case(
        strat.FieldCase(6.0, 4.0, 1.4),
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24, 0.0),
        (1.5, 0.0),
        (strat.RobotCase(1, -2.8, 0.0, goalie=True), strat.RobotCase(2, 1.2, 0.0)),
        (strat.RobotCase(1, 2.8, 0.0, goalie=True), strat.RobotCase(2, 0.0, 1.0)),
    )
    ideal = decide(strat.to_situation(c)).kicks
    q_us, _, _, _ = _scattered(c, math.radians(5.0), 0.1)
    ns = ideal.distances.shape[0]
    straight = 0 * ns + 3  # angle 0, 3 m: through the middle of the goal
    assert ideal.q_us[straight] == 1.0
    assert q_us[straight] == pytest.approx(1.0)
    grazing = [k for k in range(ideal.q_us.shape[0]) if ideal.q_us[k] == 1.0 and q_us[k] < 1.0 - 1e-6]
    assert grazing, "some ideal goals are not sure goals under scatter"


@pytest.mark.parametrize(
    ("key", "value"),
    [("kick_angle_sd", -0.1), ("kick_angle_sd", math.nan), ("kick_angle_sd", 2.0), ("kick_distance_sd", 0.9)],
)
def test_bad_scatter_names_its_key(key: str, value: float) -> None:
    with pytest.raises(InputError, match=key):
        DecisionParams(**{key: value})  # type: ignore[arg-type]


def test_evaluate_kicks_keeps_the_ideal_targets_and_outcomes() -> None:
    c = strat.Case(
        strat.FieldCase(6.0, 4.0, 1.4),
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24, 0.0),
        (0.3, -0.4),
        (strat.RobotCase(2, 0.0, 0.0),),
        (strat.RobotCase(2, 1.0, 0.5),),
    )
    s = strat.to_situation(c)
    d = decide(s)
    p = replace(s.params, kick_angle_sd=0.1, kick_distance_sd=0.1)
    ev = evaluate_kicks(s.field, p, d.value, s.ball, s.own_xy, s.opp_xy)
    assert np.array_equal(ev.targets, d.kicks.targets)
    assert np.array_equal(ev.outcomes, d.kicks.outcomes)


#: Regression (issue 15): the opponent at (0, 1) lies on the path of the kick from (1, 1) at
#: angle pi, 1.1e-16 m off it (sin(pi) is not 0).  The reference measured that from the
#: foot's rounded absolute coordinates (0 m: blocked), the kernel squared a radius that
#: underflows to 0 (nothing blocked): -0.81 vs -0.90.  Rule: distance < radius, measured
#: from the ball and unsquared (docs/model.md).
ON_THE_PATH = strat.Case(
    strat.FieldCase(5.0, 4.0, 2.0),
    strat.ParamsCase(1.0, 0.9, (2.0,), 4),
    (1.0, 1.0),
    (strat.RobotCase(0, 0.0, 0.0, penalised=True),),
    (strat.RobotCase(0, 0.0, 1.0),),
)
#: The opponent exactly on the path (kick at angle 0 from (-1, 1)): blocked by any radius;
#: our robot at the target makes the blocked kick worth less than the ideal one.
EXACTLY_ON_THE_PATH = replace(ON_THE_PATH, ball=(-1.0, 1.0), own=(strat.RobotCase(0, 1.0, 1.0),))


#: Regression (session 7): a block reach of 4.9e-107 m, the opponent beside the ball, across the
#: kick at angle pi: its foot lies 7.6e-18 of the way down the path (sin(pi) is not 0), beyond
#: the reach; the reference let it block within a slack of 1e-12 of the way, the kernel did
#: not.  Rule: 0 < t <= end exactly, end computed as the kernel does.
BESIDE_THE_BALL = strat.Case(
    strat.FieldCase(5.0, 4.0, 2.0),
    strat.ParamsCase(1.0, 0.9, (2.0,), 4),
    (0.0, 0.0),
    (strat.RobotCase(0, 0.0, 0.0, penalised=True),),
    (strat.RobotCase(0, 0.0, 0.25),),
)


@settings(max_examples=40, deadline=None)
@given(strat.situations(), st.floats(0.01, 0.6), st.floats(0.0, 4.0))
@example(BESIDE_THE_BALL, 0.5, 4.88e-107)
def test_short_range_blocks_equal_the_reference(c: strat.Case, radius: float, reach: float) -> None:
    s = strat.to_situation(c)
    s = replace(s, params=replace(s.params, block_radius=radius, block_reach=reach))
    d = decide(s)
    r = strat.to_reference(c, strat.ref_value(d.value))
    p = c.params
    expect = ref.scattered_kicks(
        strat.ref_field(c.field), r.grid, r.value, c.ball, p.kicks, p.angles,
        strat.on_field_xy(c.own), strat.on_field_xy(c.opp), 0.0, 0.0, block_radius=radius, block_reach=reach,
    )
    for k, (qu, qt) in enumerate(expect):
        assert float(d.kicks.q_us[k]) == pytest.approx(qu, abs=EXACT)
        assert float(d.kicks.q_them[k]) == pytest.approx(qt, abs=EXACT)


def test_a_robot_beyond_the_block_reach_lets_the_kick_pass() -> None:
    s = _shot_at_goalie_situation()
    full = decide(replace(s, params=replace(s.params, block_radius=0.25))).kicks
    near = decide(replace(s, params=replace(s.params, block_radius=0.25, block_reach=0.5))).kicks
    ideal = decide(s).kicks
    straight = 0 * len(s.params.kicks) + len(s.params.kicks) - 1  # angle 0, the longest kick
    assert full.q_us[straight] < 0.5  # the goalie 2 m down the path blocks the whole path ...
    assert near.q_us[straight] == ideal.q_us[straight] == 1.0  # ... but not its first half metre


@settings(max_examples=40, deadline=None)
@given(strat.situations(), sds, st.floats(0.0, 0.6))
@example(ON_THE_PATH, (0.0, 0.0), 3.7e-252)
@example(ON_THE_PATH, (0.0, 0.0), 2.2e-309)
@example(EXACTLY_ON_THE_PATH, (0.0, 0.0), 3.7e-252)
@example(EXACTLY_ON_THE_PATH, (0.0, 0.0), 2.2e-309)
@example(EXACTLY_ON_THE_PATH, (0.1, 0.1), 2.2e-309)
def test_blocked_kicks_equal_the_reference(c: strat.Case, sd: tuple[float, float], radius: float) -> None:
    s = strat.to_situation(c)
    s = replace(s, params=replace(s.params, kick_angle_sd=sd[0], kick_distance_sd=sd[1], block_radius=radius))
    d = decide(s)
    r = strat.to_reference(c, strat.ref_value(d.value))
    p = c.params
    expect = ref.scattered_kicks(
        strat.ref_field(c.field), r.grid, r.value, c.ball, p.kicks, p.angles,
        strat.on_field_xy(c.own), strat.on_field_xy(c.opp), *sd, block_radius=radius,
    )
    for k, (qu, qt) in enumerate(expect):
        assert float(d.kicks.q_us[k]) == pytest.approx(qu, abs=EXACT)
        assert float(d.kicks.q_them[k]) == pytest.approx(qt, abs=EXACT)


@pytest.mark.parametrize("radius", [2.2e-309, 3.7e-252, 1e-160, 0.1])
def test_a_robot_exactly_on_the_path_is_blocked_by_any_radius(radius: float) -> None:
    s = strat.to_situation(EXACTLY_ON_THE_PATH)
    ideal = decide(s).kicks
    blocked = decide(replace(s, params=replace(s.params, block_radius=radius))).kicks
    straight = 0  # angle 0, 2 m from (-1, 1): through the opponent at (0, 1)
    assert blocked.q_us[straight] == pytest.approx(decide(s).value.at(0.0, 1.0, 1), abs=1e-12)
    assert blocked.q_us[straight] != ideal.q_us[straight]
    assert np.array_equal(blocked.q_us[1:], ideal.q_us[1:])  # the other kicks pass beside it


def _shot_at_goalie_situation() -> Situation:
    """The ball at (1, 0), our robot just behind it, their goalie at (2.7, 0) on the shot."""
    return strat.to_situation(strat.Case(
        strat.FieldCase(6.0, 4.0, 1.4),
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24, 0.0),
        (1.0, 0.0),
        (strat.RobotCase(2, 0.8, 0.0),),
        (strat.RobotCase(1, 2.7, 0.0, goalie=True), strat.RobotCase(2, -1.0, 1.0)),
    ))


def test_a_shot_at_the_goalie_is_blocked_and_one_beside_it_is_not() -> None:
    s = _shot_at_goalie_situation()
    ideal = decide(s).kicks
    blocked = decide(replace(s, params=replace(s.params, block_radius=0.25))).kicks
    ns = ideal.distances.shape[0]
    straight = 0 * ns + 3  # 3 m along +x: through the goalie
    beside = 1 * ns + 3  # 15 degrees: passes the goalie 0.45 m to its left, into the goal
    assert ideal.q_us[straight] == 1.0
    assert ideal.q_us[beside] == 1.0
    assert blocked.q_us[straight] < 0.5
    assert blocked.q_us[beside] == 1.0
    # the opponents' kicks are blocked by us: theirs straight through our robot at (0.8, 0)
    back = 12 * ns + 0  # 180 degrees, 0.75 m from (1.0, 0): through (0.8, 0)
    assert blocked.q_them[back] != ideal.q_them[back]


@settings(max_examples=40, deadline=None)
@given(
    strat.situations(), st.floats(0.0, 0.4), st.floats(0.0, 3.0), st.floats(0.0, 1.0), st.floats(0.05, 2.0)
)
def test_interception_equals_the_reference(
    c: strat.Case, radius: float, reach: float, speed: float, decel: float
) -> None:
    s = strat.to_situation(c)
    p = replace(
        s.params, block_radius=radius, block_reach=reach, intercept_speed=speed, ball_deceleration=decel
    )
    d = decide(replace(s, params=p))
    r = strat.to_reference(c, strat.ref_value(d.value))
    expect = ref.scattered_kicks(
        strat.ref_field(c.field), r.grid, r.value, c.ball, c.params.kicks, c.params.angles,
        strat.on_field_xy(c.own), strat.on_field_xy(c.opp), 0.0, 0.0, block_radius=radius, block_reach=reach,
        intercept_speed=speed, ball_deceleration=decel,
    )
    for k, (qu, qt) in enumerate(expect):
        assert float(d.kicks.q_us[k]) == pytest.approx(qu, abs=EXACT)
        assert float(d.kicks.q_them[k]) == pytest.approx(qt, abs=EXACT)


@settings(max_examples=25, deadline=None)
@given(strat.situations(), st.floats(0.01, 0.3), st.floats(0.01, 0.5), st.floats(0.01, 0.5))
def test_a_faster_interceptor_blocks_at_least_the_same_kicks(
    c: strat.Case, radius: float, slow: float, extra: float
) -> None:
    """Monotone: a robot that closes in faster stops every kick a slower one stops (same V)."""
    s = strat.to_situation(c)
    base = decide(s)
    r = strat.to_reference(c, strat.ref_value(base.value))
    z = ref.clamp_to_field(strat.ref_field(c.field), *c.ball)
    field, opp = strat.ref_field(c.field), strat.on_field_xy(c.opp)
    for a in range(c.params.angles):
        theta = a * (2.0 * math.pi / c.params.angles)
        for dist in sorted(c.params.kicks):
            t, *_ = ref.one_kick(field, r.grid, r.value, z, theta, dist, strat.on_field_xy(c.own), opp)
            if ref.block_point(field, z, t, opp, radius, 0.0, slow) is not None:
                assert ref.block_point(field, z, t, opp, radius, 0.0, slow + extra) is not None


def test_interception_saves_a_slow_long_shot_and_lets_a_close_one_in() -> None:
    """Their goalie at (2.7, 0.2), 1.7 m down a 3 m shot from (1, 0) at 15 degrees and 0.25 m
    off its path: a fixed 0.15 m body misses the shot; closing at 0.2 m/s for the ~1.2 s the
    ball takes to get there, it stops it."""
    s = strat.to_situation(strat.Case(
        strat.FieldCase(6.0, 4.0, 1.4),
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 24, 0.0),
        (1.0, 0.0),
        (strat.RobotCase(2, 0.8, 0.0),),
        (strat.RobotCase(1, 2.7, 0.2, goalie=True), strat.RobotCase(2, -1.0, 1.0)),
    ))
    body = replace(s.params, block_radius=0.15)
    fixed = decide(replace(s, params=body)).kicks
    closing = decide(replace(s, params=replace(body, intercept_speed=0.2))).kicks
    ns = fixed.distances.shape[0]
    beside = 1 * ns + 3  # 15 degrees, 3 m: into the goal, past the goalie's left
    u = (math.cos(math.radians(15.0)), math.sin(math.radians(15.0)))
    along = 1.7 * u[0] + 0.2 * u[1]
    off = abs(-1.7 * u[1] + 0.2 * u[0])
    v0 = math.sqrt(2 * 0.5 * 3.0)
    tau = (v0 - math.sqrt(v0 * v0 - 2 * 0.5 * along)) / 0.5
    assert 0.15 < off < 0.15 + 0.2 * tau  # the geometry the test is about
    assert fixed.q_us[beside] == 1.0
    assert closing.q_us[beside] < 0.5
    # with the ball 0.45 m from the goalie, a shot past it has too little time to be closed
    near = replace(s, ball=Point(2.3, 0.0))
    assert decide(replace(near, params=replace(body, intercept_speed=0.2))).kicks.q_us.max() == 1.0


def test_interception_only_is_blocking_and_leaves_the_paper_path() -> None:
    assert DecisionParams(intercept_speed=0.2).blocking
    assert DecisionParams(block_radius=0.1).blocking
    assert not DecisionParams().blocking


@pytest.mark.parametrize(
    ("key", "value"),
    [("intercept_speed", -0.1), ("intercept_speed", math.inf), ("ball_deceleration", 0.0),
     ("ball_deceleration", math.nan)],
)
def test_bad_interception_names_its_key(key: str, value: float) -> None:
    with pytest.raises(InputError, match=key):
        DecisionParams(**{key: value})  # type: ignore[arg-type]


def _goalies(robots: tuple[strat.RobotCase, ...]) -> list[tuple[float, float]]:
    return [(r.x, r.y) for r in robots if r.goalie and not r.penalised]


@settings(max_examples=40, deadline=None)
@given(strat.situations(), st.floats(0.01, 0.4), st.floats(0.0, 0.5))
def test_goalie_only_blocking_equals_the_reference(c: strat.Case, radius: float, speed: float) -> None:
    s = strat.to_situation(c)
    p = replace(s.params, block_radius=radius, intercept_speed=speed, block_goalie_only=True)
    d = decide(replace(s, params=p))
    r = strat.to_reference(c, strat.ref_value(d.value))
    expect = ref.scattered_kicks(
        strat.ref_field(c.field), r.grid, r.value, c.ball, c.params.kicks, c.params.angles,
        strat.on_field_xy(c.own), strat.on_field_xy(c.opp), 0.0, 0.0, block_radius=radius,
        intercept_speed=speed, own_blockers=_goalies(c.own), opp_blockers=_goalies(c.opp),
    )
    for k, (qu, qt) in enumerate(expect):
        assert float(d.kicks.q_us[k]) == pytest.approx(qu, abs=EXACT)
        assert float(d.kicks.q_them[k]) == pytest.approx(qt, abs=EXACT)


def test_only_the_goalie_blocks_a_shot_and_a_field_player_on_the_path_does_not() -> None:
    s = _shot_at_goalie_situation()  # their goalie at (2.7, 0), their field player 2 at (-1, 1)
    field_player_on_path = replace(
        s, opp=(s.opp[0], replace(s.opp[1], pose=Pose(1.8, 0.22, 3.0))), ball=Point(1.0, 0.0)
    )
    p = replace(s.params, block_radius=0.2, block_goalie_only=True)
    every = decide(replace(field_player_on_path, params=replace(p, block_goalie_only=False))).kicks
    goalie = decide(replace(field_player_on_path, params=p)).kicks
    ns = goalie.distances.shape[0]
    straight, beside = 0 * ns + 3, 1 * ns + 3  # at the goalie; 15 degrees, past field player 2
    assert goalie.q_us[straight] < 0.5  # the goalie saves a shot straight at it
    assert every.q_us[beside] < 0.5  # every robot blocks: field player 2 stands on that path
    assert goalie.q_us[beside] == 1.0  # goalie only: the field player lets it through
