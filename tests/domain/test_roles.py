"""Roles (goalie, kicker, positioning, penalised) and rho, against the reference."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.decision import decide
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.positioning import reach
from soccermdp.domain.roles import Role, Roles, assign_roles
from soccermdp.domain.situation import RobotState
from soccermdp.errors import InputError
from tests import strategies as strat
from tests.domain import reference as ref

SPL = strat.FieldCase(6.0, 4.0, 1.4)


def roles_of(
    robots: tuple[strat.RobotCase, ...], ball: tuple[float, float]
) -> tuple[dict[int, str], int | None]:
    r = assign_roles(tuple(strat.robot_state(x) for x in robots), Point(*ball))
    return {k: v.value for k, v in r.by_id.items()}, (r.kicker.id if r.kicker is not None else None)


@settings(max_examples=150, deadline=None)
@given(st.data())
def test_roles_equal_reference(data: st.DataObject) -> None:
    own = data.draw(strat.teams(SPL, 1, 6))
    ball = data.draw(strat.points(SPL, 1.0))
    assert roles_of(own, ball) == ref.roles(strat.ref_robots(own), ball)


@settings(max_examples=30, deadline=None)
@given(strat.situations(max_nx=8, max_ny=6))
def test_decision_roles_and_reach_equal_reference(c: strat.Case) -> None:
    d = decide(strat.to_situation(c))
    r = strat.to_reference(c)
    assert {k: v.value for k, v in d.roles.by_id.items()} == r.roles
    assert (d.roles.kicker.id if d.roles.kicker else None) == r.kicker
    assert set(d.positioning) == set(r.rho)
    for rid, choice in d.positioning.items():
        assert choice.reach == pytest.approx(r.rho[rid], abs=1e-12)
    assert d.p_now == pytest.approx(r.p_now, abs=1e-15)


def test_equal_distances_go_to_the_lowest_id_whatever_the_order() -> None:
    ball = (0.0, 0.0)
    robots = [strat.RobotCase(9, 1.0, 0.0), strat.RobotCase(4, 0.0, -1.0), strat.RobotCase(6, -1.0, 0.0)]
    for order in (robots, robots[::-1], robots[1:] + robots[:1]):
        by_id, kicker = roles_of(tuple(order), ball)
        assert kicker == 4
        assert by_id == {9: "positioning", 4: "kicker", 6: "positioning"}


def test_goalie_never_kicks_while_a_field_player_is_on_the_field() -> None:
    by_id, kicker = roles_of(
        (strat.RobotCase(1, 0.0, 0.0, goalie=True), strat.RobotCase(2, 2.0, 1.0)), (0.1, 0.0)
    )
    assert (by_id, kicker) == ({1: "goalie", 2: "kicker"}, 2)


def test_penalised_robots_do_nothing() -> None:
    robots = (
        strat.RobotCase(1, -2.8, 0.0, goalie=True),
        strat.RobotCase(2, 0.0, 0.0, penalised=True),  # nearest the ball, but off the field
        strat.RobotCase(3, 1.0, 1.0),
        strat.RobotCase(5, -1.0, 1.5),
    )
    by_id, kicker = roles_of(robots, (0.1, 0.1))
    assert (by_id, kicker) == ({1: "goalie", 2: "penalised", 3: "kicker", 5: "positioning"}, 3)


def test_a_penalised_goalie_is_penalised() -> None:
    robots = (strat.RobotCase(1, 0.0, 0.0, goalie=True, penalised=True), strat.RobotCase(2, 2.0, 1.0))
    assert roles_of(robots, (0.0, 0.0)) == ({1: "penalised", 2: "kicker"}, 2)


def test_only_the_goalie_on_the_field_kicks_and_nobody_positions() -> None:
    c = strat.Case(
        SPL,
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 8),
        (0.0, 0.0),
        (strat.RobotCase(1, -2.8, 0.0, goalie=True), strat.RobotCase(2, 0.0, 0.0, penalised=True)),
        (strat.RobotCase(1, 2.8, 0.0, goalie=True),),
    )
    d = decide(strat.to_situation(c))
    assert d.roles.kicker is not None
    assert d.roles.kicker.id == 1
    assert d.roles.by_id == {1: Role.GOALIE, 2: Role.PENALISED}
    assert d.positioning == {}


def test_no_own_robot_on_the_field_means_no_kicker() -> None:
    r = assign_roles(
        tuple(strat.robot_state(x) for x in (strat.RobotCase(3, 0.0, 0.0, penalised=True),)), Point(0, 0)
    )
    assert r.kicker is None
    assert r.positioning == ()
    assert r.by_id == {3: Role.PENALISED}


def test_roles_use_the_ball_clamped_onto_the_field() -> None:
    """Robot 2 is nearer the ball as seen (0, 2.9) but robot 3 nearer to where it is decided, (0, 2)."""
    c = strat.Case(
        SPL,
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 8),
        (0.0, 2.9),
        (strat.RobotCase(2, 0.9, 2.9), strat.RobotCase(3, 0.0, 1.0)),
        (strat.RobotCase(1, 2.8, 0.0),),
    )
    assert math.hypot(0.9, 0.0) < math.hypot(0.0, 1.9)
    d = decide(strat.to_situation(c))
    assert d.roles.kicker is not None
    assert d.roles.kicker.id == 3
    assert d.kicks.ball == Point(0.0, 2.0)
    assert d.positioning[2].reach == pytest.approx(min(1.0, math.hypot(2.8, 2.0)), abs=1e-12)


def test_two_goalies_are_refused() -> None:
    c = strat.Case(
        SPL,
        strat.ParamsCase(0.5, 0.9, (3.0,), 8),
        (0.0, 0.0),
        (strat.RobotCase(1, -2.8, 0.0, goalie=True), strat.RobotCase(2, 0.0, 0.0, goalie=True)),
        (strat.RobotCase(1, 2.8, 0.0),),
    )
    with pytest.raises(InputError) as exc:
        strat.to_situation(c)
    assert exc.value.key == "own"


@settings(max_examples=100, deadline=None)
@given(
    st.floats(0, 8),
    st.floats(0, 8) | st.just(math.inf),
    st.floats(0.05, 3),
    st.floats(0.05, 3),
    st.floats(0, 2),
)
def test_reach_equals_reference(kd: float, od: float, own_speed: float, kick_speed: float, mr: float) -> None:
    assert reach(kd, od, own_speed, kick_speed, mr) == pytest.approx(
        ref.rho(kd, od, own_speed, kick_speed, mr), rel=1e-15, abs=1e-15
    )


@pytest.mark.parametrize(
    ("kicker_d", "opp_d", "own_speed", "kick_speed", "min_reach", "expected"),
    [
        (2.0, 1.0, 0.2, 0.2, 0.0, 1.0),  # the opponent gets there first
        (0.5, 1.0, 0.2, 0.2, 0.0, 0.5),  # our kicker does
        (0.5, 1.0, 0.4, 0.2, 0.0, 1.0),  # this robot walks twice as fast
        (0.0, 1.0, 0.2, 0.2, 0.3, 0.3),  # raised to min_reach
        (1.5, math.inf, 0.2, 0.2, 0.0, 1.5),  # no opponent on the field
    ],
)
def test_reach_cases(
    kicker_d: float, opp_d: float, own_speed: float, kick_speed: float, min_reach: float, expected: float
) -> None:
    assert reach(kicker_d, opp_d, own_speed, kick_speed, min_reach) == pytest.approx(expected, abs=1e-15)


def test_reach_uses_per_robot_speeds_and_ignores_penalised_opponents() -> None:
    c = strat.Case(
        SPL,
        strat.ParamsCase(0.5, 0.9, (0.75, 1.5, 2.25, 3.0), 8),
        (0.0, 0.0),
        (
            strat.RobotCase(1, 1.2, 0.0, speed=0.3),
            strat.RobotCase(2, -1.0, 1.0, speed=0.6),
            strat.RobotCase(3, -2.0, -1.0),
        ),
        (strat.RobotCase(1, 0.1, 0.0, penalised=True), strat.RobotCase(2, 0.0, 1.6)),
    )
    d = decide(strat.to_situation(c))
    # kicker 1 is 1.2 m away, the nearest opponent on the field 1.6 m: rho = 1.2 * speed / 0.3
    assert d.positioning[2].reach == pytest.approx(1.2 * 0.6 / 0.3, abs=1e-12)
    assert d.positioning[3].reach == pytest.approx(1.2 * strat.DEFAULT_SPEED / 0.3, abs=1e-12)


def test_the_previous_kicker_stays_kicker_within_the_margin_only() -> None:
    from soccermdp.domain.frame import Pose
    from soccermdp.domain.situation import RobotState

    own = (RobotState(1, Pose(-2.8, 0.0), goalie=True), RobotState(2, Pose(0.5, 0.0)),
           RobotState(3, Pose(0.0, 0.6)), RobotState(4, Pose(-1.0, 0.0)))
    ball = Point(0.0, 0.0)
    assert assign_roles(own, ball).kicker.id == 2  # type: ignore[union-attr]  # 0.5 m against 0.6 m
    assert assign_roles(own, ball, keep=3, margin=0.15).kicker.id == 3  # type: ignore[union-attr]
    assert assign_roles(own, ball, keep=3, margin=0.05).kicker.id == 2  # type: ignore[union-attr]
    assert assign_roles(own, ball, keep=1, margin=5.0).kicker.id == 2  # type: ignore[union-attr]  # not the goalie
    assert assign_roles(own, ball, keep=9, margin=5.0).kicker.id == 2  # type: ignore[union-attr]  # unknown id
    kept = assign_roles(own, ball, keep=3, margin=0.15)
    assert [r.id for r in kept.positioning] == [2, 4]


def previous_assign_roles(
    own: tuple[RobotState, ...], ball: Point, keep: int | None = None, margin: float = 0.0
) -> Roles:
    """assign_roles as it was before issue 16's session 8 (tuples of (distance, id)), its reference."""
    by_id: dict[int, Role] = {}
    field_players: list[RobotState] = []
    goalie: RobotState | None = None
    for r in own:
        if r.penalised:
            by_id[r.id] = Role.PENALISED
        elif r.goalie:
            by_id[r.id] = Role.GOALIE
            goalie = r
        else:
            field_players.append(r)
    if not field_players:
        if goalie is None:
            return Roles(by_id, None, ())
        return Roles(by_id, goalie, ())
    bx, by = ball.x, ball.y
    kicker = field_players[0]
    best = (math.hypot(kicker.pose.x - bx, kicker.pose.y - by), kicker.id)
    for r in field_players[1:]:
        key = (math.hypot(r.pose.x - bx, r.pose.y - by), r.id)
        if key < best:
            kicker, best = r, key
    if keep is not None and keep != kicker.id:
        for r in field_players:
            if r.id == keep and math.hypot(r.pose.x - bx, r.pose.y - by) <= best[0] + margin:
                kicker = r
                break
    by_id[kicker.id] = Role.KICKER
    positioning = tuple([r for r in field_players if r is not kicker])
    for r in positioning:
        by_id[r.id] = Role.POSITIONING
    return Roles(by_id, kicker, positioning)


_grid_coord = st.sampled_from([-1.0, -0.5, 0.0, 0.5, 1.0]) | st.floats(-3.0, 3.0)


@settings(max_examples=600, deadline=None)
@given(
    st.lists(
        st.tuples(st.integers(0, 9), _grid_coord, _grid_coord, st.booleans(), st.booleans()),
        min_size=0, max_size=8, unique_by=lambda t: t[0],
    ),
    st.tuples(_grid_coord, _grid_coord),
    st.none() | st.integers(0, 9),
    st.sampled_from([0.0, 0.25, 1.0]),
)
def test_roles_are_the_previous_implementations_exactly(
    robots: list[tuple[int, float, float, bool, bool]], ball: tuple[float, float], keep: int | None,
    margin: float,
) -> None:
    own = tuple(RobotState(i, Pose(x, y), goalie=g, penalised=p) for i, x, y, g, p in robots)
    got = assign_roles(own, Point(*ball), keep, margin)
    want = previous_assign_roles(own, Point(*ball), keep, margin)
    assert list(got.by_id.items()) == list(want.by_id.items())  # the same order too
    assert got.kicker is want.kicker
    assert got.positioning == want.positioning
    assert all(a is b for a, b in zip(got.positioning, want.positioning, strict=True))
