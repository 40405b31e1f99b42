"""The nubots team: the nearest attacks (walk-kick or tackle), the furthest back defends, the rest support."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, Perception
from soccermdp.domain.teams.nubots import (
    closest,
    defend_spot,
    furthest_back,
    goal_target,
    include_goalie,
    keeper_spot,
    make_nubots,
    support_spot,
    tackle_direction,
)
from tests.domain.skills.kinematic import perception
from tests.domain.teams.scenes import OWN7, team_thinks

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]


def _ball(data: st.DataObject, field: FieldSpec) -> Point:
    hx, hy = field.half_length, field.half_width
    return Point(*data.draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy))))


@given(st.lists(st.tuples(st.integers(0, 7), st.floats(0.0, 5.0)), min_size=1, max_size=12))
def test_closest_is_the_least_distance_ties_to_the_higher_number(cands: list[tuple[int, float]]) -> None:
    n, d = closest(cands, 0.1)
    # the plain rule: everyone within 0.1 m of the least distance ties; of them the highest number
    best = min(c[1] for c in cands)
    tied = [c for c in cands if c[1] - best < 0.1]
    assert n == max(c[0] for c in tied)
    assert (n, d) in tied
    assert d < best + 0.1


def test_furthest_back_is_the_least_x_ties_to_the_higher_number() -> None:
    assert furthest_back([(2, -1.0), (3, 0.5), (4, -0.5)], 0.1) == 2
    assert furthest_back([(2, -1.0), (3, -0.95), (4, -0.5)], 0.1) == 3
    assert furthest_back([(5, 2.0)], 0.1) == 5


def test_the_goalie_joins_the_race_only_in_our_defending_sixth() -> None:
    f = PRESETS["spl2020"].field  # 9 m: within 1.5 m of our goal line
    assert include_goalie(f, Point(-3.1, 0.0))
    assert not include_goalie(f, Point(-2.9, 0.0))


def _roles(
    preset_name: str, own: dict[int, Pose], ball: Point, opps: list[tuple[int, Pose]]
) -> dict[int, Annotation]:
    return {n: ann for n, (_, ann) in team_thinks("nubots", preset_name, own, ball, opps).items()}


def test_with_more_robots_one_attacks_one_defends_the_rest_support() -> None:
    for preset_name, k in (("spl2009", 3), ("spl2020", 5), ("spl2023", 7)):
        f = PRESETS[preset_name].field
        s = f.length / 9.0
        own = {n: p for n, p in OWN7.items() if n <= k}
        ball = Point(0.8, 0.3)
        anns = _roles(preset_name, own, ball, [(1, Pose(f.half_length - 0.3, 0.0, math.pi))])
        # the plain reference: the nearest field player attacks, the field player furthest back
        # of the others defends, the goalie keeps goal, everyone else supports
        field = [n for n in own if n != 1]
        # (within 0.4 m of the least distance / the least x, the higher number)
        dist = {n: own[n].point.distance_to(ball) for n in field}
        attacker = max(n for n in field if dist[n] - min(dist.values()) < 0.4)
        rest = [n for n in field if n != attacker]
        defender = max(n for n in rest if own[n].x - min(own[m].x for m in rest) < 0.4)
        assert anns[1].role == "G"
        assert anns[1].mode == "bounded-box"
        assert anns[attacker].role == "K"
        assert anns[attacker].mode == "attack"
        assert anns[defender].mode == "defend"
        supporters = [n for n in field if n not in (attacker, defender)]
        assert [anns[n].mode for n in supporters] == ["support"] * (k - 3)
        # the defender stands at the front middle of our penalty area (no opponent in our third)
        t = anns[defender].positioning_target
        assert t is not None
        assert math.isclose(t.x, -f.half_length + 2.0 * s, abs_tol=1e-6)
        assert math.isclose(t.y, 0.0, abs_tol=1e-6)
        for n in supporters:
            t = anns[n].positioning_target
            assert t is not None
            assert math.isclose(t.x, ball.x, abs_tol=1e-9)  # level with the ball
            assert math.isclose(abs(t.y - ball.y), f.width / 4.0, abs_tol=1e-9)


def test_team_mates_within_0_4_m_tie_and_the_higher_number_attacks() -> None:
    ball = Point(0.0, 0.0)
    # 2 is 0.3 m nearer than 3: a tie, 3 attacks; 2 is the furthest back of the rest
    own = {1: Pose(-4.2, 0.0), 2: Pose(-0.5, 0.0), 3: Pose(0.8, 0.0), 4: Pose(0.0, 2.0)}
    anns = _roles("spl2020", own, ball, [])
    assert [n for n, a in anns.items() if a.role == "K"] == [3]
    assert anns[2].mode == "defend"
    assert anns[4].mode == "support"
    # 0.41 m nearer: no tie, 2 attacks; of 3 (x 0.9) and 4 (x 0) 4 is furthest back and defends
    own[3] = Pose(0.9, 0.1)
    anns = _roles("spl2020", own, ball, [])
    assert [n for n, a in anns.items() if a.role == "K"] == [2]
    assert anns[4].mode == "defend"
    assert anns[3].mode == "support"
    # 3 furthest back but 4 within 0.4 m of it (x 1.1 against 0.9): the higher number defends
    own[4] = Pose(1.1, 2.0)
    anns = _roles("spl2020", own, ball, [])
    assert anns[4].mode == "defend"
    assert anns[3].mode == "support"


def test_attacker_walk_kicks_at_their_goal_centre_behind_the_line() -> None:
    preset = PRESETS["spl2020"]
    f = preset.field
    ball = Point(1.0, 0.5)
    anns = _roles("spl2020", {1: Pose(-4.2, 0.0), 2: Pose(0.6, 0.2), 3: Pose(-2.0, 1.0)}, ball, [])
    ann = anns[2]
    kick = ann.chosen_kick
    assert kick is not None
    g = Point(f.half_length + 0.5 * f.length / 9.0, 0.0)
    assert goal_target(f) == g
    aim = math.atan2(kick.target.y - ball.y, kick.target.x - ball.x)
    assert math.isclose(aim, math.atan2(g.y - ball.y, g.x - ball.x), abs_tol=1e-9)
    # the walk-kick: the shortest kick of the preset
    assert math.isclose(kick.target.distance_to(ball), min(preset.decision.kicks), abs_tol=1e-9)


def test_attacker_tackles_when_an_opponent_has_the_ball() -> None:
    f = PRESETS["spl2020"].field
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.0, -1.0), 3: Pose(-2.0, 1.0)}
    for ball in (Point(1.0, -1.0), Point(1.0, 1.0)):
        # an opponent 0.3 m from the ball, our nearest 1 m: the opponent has it
        opp = [(2, Pose(ball.x + 0.3, ball.y, math.pi))]
        anns = _roles("spl2020", own, ball, opp)
        attacker = min((2, 3), key=lambda n: own[n].point.distance_to(ball))
        ann = anns[attacker]
        assert ann.mode == "tackle"
        kick = ann.chosen_kick
        assert kick is not None
        aim = math.atan2(kick.target.y - ball.y, kick.target.x - ball.x)
        g = goal_target(f)
        base = math.atan2(g.y - ball.y, g.x - ball.x)
        # 45 degrees off the line to their goal, towards the middle of the field
        assert math.isclose(abs(aim - base), math.pi / 4.0, abs_tol=1e-9)
        assert (aim - base) * ball.y < 0.0
        assert math.isclose(aim, tackle_direction(f, ball), abs_tol=1e-12)
    # an opponent nearer than us but 0.6 m from the ball does not have it: a walk-kick
    ball = Point(1.0, -1.0)
    anns = _roles("spl2020", own, ball, [(2, Pose(ball.x + 0.6, ball.y, math.pi))])
    assert anns[2].mode == "attack"
    # an opponent level with us (within 0.4 m) and within 0.5 m: the tie goes to us
    near = {1: Pose(-4.2, 0.0), 2: Pose(0.6, -1.0), 3: Pose(-2.0, 1.0)}
    anns = _roles("spl2020", near, ball, [(2, Pose(ball.x + 0.45, ball.y, math.pi))])
    assert anns[2].mode == "attack"


def test_the_tackle_waits_for_two_seconds_of_their_possession() -> None:
    preset = PRESETS["spl2020"]
    ball = Point(1.0, -1.0)
    me = Pose(0.0, -1.0)
    mates = [(1, Pose(-4.2, 0.0)), (3, Pose(-2.0, 1.0))]
    theirs = [(2, Pose(ball.x + 0.3, ball.y, math.pi))]
    brain = make_nubots(2, preset, np.random.default_rng(0))
    modes = {}
    for k in range(60):  # 6 s at the decision period; the opponent on the ball from 0.1 s to 3 s
        t = 0.1 * k
        opps = theirs if 0.05 < t < 3.05 else []
        _, ann = brain.think(perception(me, ball, mates, opps, number=2, time=t))
        modes[k] = ann.mode
    assert modes[0] == "attack"
    assert all(modes[k] == "attack" for k in range(1, 20))  # their possession held < 2 s
    assert all(modes[k] == "tackle" for k in range(22, 31))  # held > 2 s: tackle
    assert all(modes[k] == "tackle" for k in range(31, 50))  # the ball free again for < 2 s
    assert all(modes[k] == "attack" for k in range(52, 60))
    # a robot that has not attacked for a long while takes the new proposal at once
    brain = make_nubots(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(me, ball, mates, [], number=2, time=0.0))
    assert ann.mode == "attack"
    _, ann = brain.think(
        perception(me, ball, [(1, Pose(-4.2, 0.0)), (3, Pose(0.9, -1.0))], number=2, time=0.1)
    )
    assert ann.role == "P"
    _, ann = brain.think(perception(me, ball, mates, theirs, number=2, time=5.0))
    assert ann.mode == "tackle"


def test_the_attacker_kicks_in_the_attacking_third_and_walk_kicks_elsewhere() -> None:
    preset = PRESETS["spl2020"]
    f = preset.field
    for bx, want in (
        (f.length / 3.0 + 0.2, max(preset.decision.kicks)),
        (f.length / 3.0 - 0.2, min(preset.decision.kicks)),
    ):
        ball = Point(bx, 0.5)
        own = {1: Pose(-4.2, 0.0), 2: Pose(bx - 0.5, 0.4), 3: Pose(-2.0, 1.0)}
        ann = _roles("spl2020", own, ball, [])[2]
        assert ann.mode == "attack"
        assert ann.chosen_kick is not None
        assert math.isclose(ann.chosen_kick.target.distance_to(ball), want, abs_tol=1e-9)
    # the goalie's walk-kick in its box stays the walk-kick
    hx = f.half_length
    ann = _roles("spl2020", {1: Pose(-hx + 0.2, 0.0), 2: Pose(0.0, 0.0)}, Point(-hx + 0.5, 0.0), [])[1]
    assert ann.mode == "keeper-attack"
    assert ann.chosen_kick is not None
    assert math.isclose(ann.chosen_kick.target.distance_to(Point(-hx + 0.5, 0.0)), min(preset.decision.kicks))


def test_the_goalie_in_the_race_keeps_the_field_players_off_the_ball() -> None:
    f = PRESETS["spl2020"].field
    hx = f.half_length
    ball = Point(-hx + 0.5, 0.3)  # in the goalie's box and in our defending sixth
    own = {1: Pose(-hx + 0.3, 0.0), 2: Pose(-hx + 1.5, 0.5), 3: Pose(-1.0, 1.0)}
    anns = _roles("spl2020", own, ball, [(2, Pose(1.0, 0.0, math.pi))])
    assert anns[1].mode == "keeper-attack"
    assert anns[1].chosen_kick is not None
    # robot 2 is the nearest field player, but the goalie is nearer: 2 defends, 3 supports
    assert anns[2].mode == "defend"
    assert anns[3].mode == "support"
    # the same ball 1.7 m out (outside the sixth): the goalie is out of the race, 2 attacks
    ball = Point(-hx + 1.7, 0.3)
    anns = _roles("spl2020", own, ball, [(2, Pose(1.0, 0.0, math.pi))])
    assert anns[1].mode == "bounded-box"
    assert anns[2].mode == "attack"


def _reference_defend(
    field: FieldSpec, opps: list[tuple[float, float]], robots: list[tuple[float, float]]
) -> Point:
    """``optimal_pos`` in plain Python: 10 steps of 0.01 down the central-difference gradient."""
    s = field.length / 9.0
    nx, ny = -field.half_length + 2.0 * s, 0.0
    threat = [o for o in opps if -field.half_length < o[0] < -field.half_length + field.length / 3.0]

    def cost(x: float, y: float) -> float:
        c = math.hypot(x - nx, y - ny)
        if threat:
            ds = [math.hypot(x - ox, y - oy) for ox, oy in threat]
            mean = sum(ds) / len(ds)
            c += 3.0 * sum((d - mean) ** 2 for d in ds)
        for rx, ry in robots:
            d = math.hypot(x - rx, y - ry)
            if d < 0.5:
                c += 2.0 * (0.5 - d) ** 2
        return c

    x, y, e = nx, ny, 1e-5
    for _ in range(10):
        gx = (cost(x + e, y) - cost(x - e, y)) / (2 * e)
        gy = (cost(x, y + e) - cost(x, y - e)) / (2 * e)
        x, y = x - 0.01 * gx, y - 0.01 * gy
    return Point(x, y)


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_defend_spot_is_nubots_gradient_descent(field: FieldSpec, data: st.DataObject) -> None:
    hx, hy = field.half_length, field.half_width
    pts = st.tuples(st.floats(-hx, -hx + field.length / 2.0), st.floats(-hy, hy))
    opps = data.draw(st.lists(pts, max_size=4))
    robots = data.draw(st.lists(pts, max_size=4))
    got = defend_spot(field, np.array(opps).reshape(-1, 2), np.array(opps + robots).reshape(-1, 2))
    want = _reference_defend(field, opps, opps + robots)
    assert math.isclose(got.x, want.x, abs_tol=1e-6)
    assert math.isclose(got.y, want.y, abs_tol=1e-6)


def test_defend_spot_moves_off_a_robot_on_the_neutral_point() -> None:
    f = PRESETS["spl2020"].field
    neutral = Point(-f.half_length + 2.0, 0.0)
    empty = np.zeros((0, 2))
    assert defend_spot(f, empty, empty) == neutral
    spot = defend_spot(f, empty, np.array([[neutral.x, neutral.y - 0.2]]))
    assert spot.y > neutral.y  # pushed away from the robot just below it
    assert abs(spot.x - neutral.x) < 1e-6


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_support_spot_is_level_with_the_ball_a_quarter_width_aside(
    field: FieldSpec, data: st.DataObject
) -> None:
    ball = _ball(data, field)
    me = _ball(data, field)
    spot = support_spot(field, ball, me)
    lim = field.half_length - 2.0 * field.length / 9.0
    assert math.isclose(spot.x, min(max(ball.x, -lim), lim), abs_tol=1e-12)
    q = field.width / 4.0
    assert math.isclose(abs(spot.y - ball.y), q, abs_tol=1e-9)
    assert abs(spot.y) <= field.half_width + 1e-9  # one of the two sides always fits
    # on the robot's side of the ball when that side fits
    mine = ball.y + q if me.y >= ball.y else ball.y - q
    if abs(mine) <= field.half_width:
        assert math.isclose(spot.y, mine, abs_tol=1e-12)


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_keeper_plays_the_ball_in_its_box_else_stands_goal_side(
    field: FieldSpec, data: st.DataObject
) -> None:
    ball = _ball(data, field)
    s, hx = field.length / 9.0, field.half_length
    lo, hi = -hx - 0.5 * s, -hx + 1.0 * s
    spot = keeper_spot(field, ball)
    if lo < ball.x < hi:
        assert spot is None
        return
    assert spot is not None
    want_x = ball.x - 1.0 * s if ball.x <= 0.0 else ball.x
    assert math.isclose(spot.x, min(max(want_x, lo), hi), abs_tol=1e-12)
    assert spot.y == ball.y
    if ball.x > 0.0:  # the ball in their half: the box's front edge
        assert spot.x == hi


def test_keeper_faces_their_goal_at_the_box_front() -> None:
    preset = PRESETS["spl2009"]
    f = preset.field
    brain = make_nubots(1, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(Pose(-f.half_length + 0.3, 0.0), Point(1.0, 0.4), number=1))
    assert ann.role == "G"
    assert ann.positioning_target == Point(-f.half_length + f.length / 9.0, 0.4)


def _with_penalised(p: Perception, numbers: set[int]) -> Perception:
    mates = tuple(dataclasses.replace(r, penalised=r.number in numbers) for r in p.teammates)
    opps = tuple(dataclasses.replace(r, penalised=True) for r in p.opponents)
    return dataclasses.replace(p, teammates=mates, opponents=opps)


def test_penalised_robots_are_out_of_the_race_and_the_roles() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.8, 0.0), 3: Pose(-1.0, 0.5), 4: Pose(-3.0, -1.0)}
    ball = Point(1.0, 0.0)
    # 2 is nearest but penalised, 4 (furthest back) too: 3 attacks though an opponent is on the ball
    brain = make_nubots(3, preset, np.random.default_rng(0))
    mates = [(m, p) for m, p in own.items() if m != 3]
    base = perception(own[3], ball, mates, [(2, Pose(1.2, 0.0, math.pi))], number=3)
    _, ann = brain.think(_with_penalised(base, {2, 4}))
    assert ann.mode == "attack"
    # 3 not penalised, 2 penalised: 3 attacks, so for 4 the furthest back of the rest is 4 itself
    brain = make_nubots(4, preset, np.random.default_rng(0))
    mates = [(m, p) for m, p in own.items() if m != 4]
    _, ann = brain.think(_with_penalised(perception(own[4], ball, mates, number=4), {2}))
    assert ann.mode == "defend"



def test_alone_the_field_player_attacks() -> None:
    preset = PRESETS["spl2009"]
    brain = make_nubots(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(Pose(-1.0, 0.0), Point(0.5, 0.5), number=2))
    assert ann.mode == "attack"

