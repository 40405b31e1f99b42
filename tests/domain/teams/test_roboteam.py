"""The roboteam team: position scores, the play decider, the dealer, walls, blockers, the goal aim, passes."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BALL_RADIUS, Perception, SeenRobot
from soccermdp.domain.skills.areas import own_penalty_area
from soccermdp.domain.teams.helios import roll_times
from soccermdp.domain.teams.roboteam import (
    ATTACK,
    ATTACKING_PASS,
    ATTACKING_PASS_PLAY,
    DEFAULT_ROBOTEAM,
    DEFEND_PASS,
    DEFEND_SHOT,
    GOAL_SHOT,
    LINE_OF_SIGHT,
    OPEN,
    ROLES,
    WEIGHT,
    World,
    ball_block_position,
    block_robot_close,
    calculate_pass,
    deal,
    dealer_target,
    decide_play,
    flag_cost,
    goal_target,
    make_roboteam,
    play_score,
    scale,
    score_pass,
    wall_positions,
    world_of,
)
from tests.domain.skills.kinematic import perception

P3, P5, P7 = PRESETS["spl2009"], PRESETS["spl2020"], PRESETS["spl2023"]
F = P3.field
R = P3.body.radius
STILL = Point(0.0, 0.0)


def world(
    own: dict[int, Pose],
    opp: list[tuple[int, Pose]],
    ball: Point,
    velocity: Point = STILL,
    field: FieldSpec = F,
    me: int = 2,
) -> World:
    mates = [(n, p) for n, p in own.items() if n != me]
    per = dataclasses.replace(perception(own[me], ball, mates, opp, number=me), ball_velocity=velocity)
    return world_of(per, ball, field, R, DEFAULT_ROBOTEAM)


OWN3 = {1: Pose(-2.8, 0.0), 2: Pose(-0.5, 0.4), 3: Pose(-1.5, -1.0)}
OPP3 = [(1, Pose(2.8, 0.0, math.pi)), (2, Pose(1.0, -0.5, math.pi)), (3, Pose(-1.0, 1.2, math.pi))]


# -- position scores against a plain transcription of RoboTeam's evaluations --------------------


def open_ref(p: tuple[float, float], opps: list[tuple[float, float]], length: float) -> int:
    score = 1.0
    for o in opps:
        d = math.dist(p, o)
        if d < length / 4:
            score -= (1 - d / (length / 4)) ** 2
    return min(max(int(score * 255), 0), 255)


def los_ref(p: tuple[float, float], ball: tuple[float, float], opps: list[tuple[float, float]]) -> int:
    score = 1.0
    pd = math.dist(p, ball)
    for o in opps:
        a = abs(
            (
                math.atan2(p[1] - ball[1], p[0] - ball[0])
                - math.atan2(o[1] - ball[1], o[0] - ball[0])
                + math.pi
            )
            % (2 * math.pi)
            - math.pi
        )
        if a < math.pi / 6:
            fade = min(max(-(math.dist(o, ball) - pd) / (8 * R) + 0.5, 0.0), 1.0)
            score -= ((math.pi / 6 - a) / (math.pi / 6)) ** 2 * fade
    return min(max(int(score * 255), 0), 255)


def test_open_and_line_of_sight_scores_are_roboteams_formulas() -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        opp = [(k + 1, Pose(float(rng.uniform(-4, 4)), float(rng.uniform(-2.5, 2.5)))) for k in range(4)]
        ball = Point(float(rng.uniform(-4, 4)), float(rng.uniform(-2.5, 2.5)))
        w = world(OWN3, opp, ball)
        pts = np.column_stack((rng.uniform(-4.5, 4.5, 30), rng.uniform(-3, 3, 30)))
        o = [(p.x, p.y) for _, p in opp]
        want_open = [open_ref((x, y), o, F.length) for x, y in pts.tolist()]
        want_los = [los_ref((x, y), (ball.x, ball.y), o) for x, y in pts.tolist()]
        assert w.scorer.score(pts, OPEN).tolist() == want_open
        assert w.scorer.score(pts, LINE_OF_SIGHT).tolist() == want_los
        # a profile is the weighted mean of its scores, truncated
        mixed = w.scorer.score(pts, ATTACKING_PASS).tolist()
        goal = w.scorer.score(pts, GOAL_SHOT).tolist()
        for m, op, los, g in zip(mixed, want_open, want_los, goal, strict=True):
            assert m == int((0.5 * op + los + g) / 2.5)


def test_only_their_robots_hide_their_goal_from_a_goal_shot() -> None:
    ball = Point(2.0, 0.0)
    spot = np.array([[2.0, 0.0]])
    base = world({1: Pose(-2.8, 0.0), 2: Pose(-1.0, 0.0)}, [(1, Pose(0.0, 2.0))], ball)
    free = int(base.scorer.score(spot, GOAL_SHOT)[0])
    ours_in_front = world(
        {1: Pose(-2.8, 0.0), 2: Pose(-1.0, 0.0), 3: Pose(2.6, 0.0)}, [(1, Pose(0.0, 2.0))], ball
    )
    theirs_in_front = world({1: Pose(-2.8, 0.0), 2: Pose(-1.0, 0.0)}, [(1, Pose(2.6, 0.0))], ball)
    assert free > 0
    assert int(ours_in_front.scorer.score(spot, GOAL_SHOT)[0]) == free
    assert int(theirs_in_front.scorer.score(spot, GOAL_SHOT)[0]) < free


# -- the play decider ---------------------------------------------------------------------------


def test_defend_shot_when_they_have_the_ball_else_the_best_attacking_play() -> None:
    holder = Pose(0.0 + R + BALL_RADIUS, 0.0, math.pi)  # touching the ball, facing it
    w = world(OWN3, [(1, Pose(2.8, 0.0, math.pi)), (2, holder)], Point(0.0, 0.0))
    assert w.they_have_ball
    play, _ = decide_play(w)
    assert play == DEFEND_SHOT  # 255, and before Defend Pass on a tie
    # nobody has the ball: Attack (goal-shot score of the ball) or AttackingPass, the first on ties
    for bx in (-2.0, 0.0, 1.5, 2.5):
        w = world(OWN3, OPP3, Point(bx, 0.3))
        assert not w.they_have_ball
        scores = {p: play_score(p, w)[0] for p in (ATTACKING_PASS_PLAY, ATTACK)}
        assert scores[ATTACK] == int(w.scorer.score(np.array([[bx, 0.3]]), GOAL_SHOT)[0])
        want = ATTACKING_PASS_PLAY if scores[ATTACKING_PASS_PLAY] >= scores[ATTACK] else ATTACK
        if max(scores.values()) == 0:
            want = ATTACKING_PASS_PLAY  # Defend Shot scores 0 too, and is later in the list
        assert decide_play(w)[0] == want


def test_a_still_ball_in_our_area_leaves_only_the_fallback_defend_shot() -> None:
    area = own_penalty_area(F)
    w = world(OWN3, OPP3, Point(area.goal_line + 0.3, 0.2))
    assert w.ball_still_in_our_area
    assert decide_play(w) == (DEFEND_SHOT, None)


def test_defend_pass_score_is_distance_times_goal_hidden_by_our_robots() -> None:
    holder = Pose(-1.0 + R + BALL_RADIUS, 0.0, math.pi)
    # our robot 3 stands in front of the holder, hiding much of our goal; robot 2 has the
    # holder's number and so does not count (RoboTeam's id test)
    own = {1: Pose(-2.8, 2.0), 2: Pose(-2.0, 0.0), 3: Pose(-1.6, 0.0)}
    w = world(own, [(2, holder)], Point(-1.0, 0.0))
    play, _ = decide_play(w)
    assert play == DEFEND_SHOT
    from soccermdp.domain.teams.roboteam import defend_pass_score, goal_visibility

    others = np.array([[-2.8, 2.0], [-1.6, 0.0]])
    vis = float(goal_visibility(F, np.array([[holder.x, holder.y]]), others, R + BALL_RADIUS, True, 41)[0])
    assert 0.0 < vis < 1.0
    assert defend_pass_score(w) == int(255 * ((holder.x + F.half_length) / F.length) * (1 - vis))


# -- the dealer ---------------------------------------------------------------------------------


def dealer_reference(w: World, play: str) -> dict[int, str]:
    """Priority by priority, the assignment of least total cost (brute force), costs as Dealer's."""
    diag = math.hypot(w.field.length, w.field.width)
    free = list(w.field_players)
    out: dict[int, str] = {}
    for prio in (3, 2, 1, 0):
        roles = sorted((r for r in ROLES[play] if r[1] == prio), key=lambda r: r[0], reverse=True)
        if not roles or not free:
            continue

        def cost(role: tuple[str, int, tuple[tuple[int, int], ...]], n: int) -> float:
            name, _, flags = role
            t = dealer_target(w, name, play, None)
            d = 0.0 if t is None else w.us[n].pose.point.distance_to(t) / diag
            fs = sum(WEIGHT[fp] * flag_cost(w, fl, n) for fl, fp in flags)
            return (d + fs) / (sum(WEIGHT[fp] for _, fp in flags) + 1.0)

        k = min(len(roles), len(free))
        best: tuple[float, dict[int, str]] | None = None
        for rs in itertools.permutations(range(len(roles)), k):
            for ns in itertools.permutations(free, k):
                total = sum(cost(roles[i], n) for i, n in zip(rs, ns, strict=True))
                if best is None or total < best[0] - 1e-12:
                    best = (total, {n: roles[i][0] for i, n in zip(rs, ns, strict=True)})
        assert best is not None
        taken = best[1]
        out.update(taken)
        free = [n for n in free if n not in taken]
    return out


def _costs(w: World, play: str, a: dict[int, str]) -> list[float]:
    """The total cost of an assignment per priority (ties may pick other roles at the same cost)."""
    diag = math.hypot(w.field.length, w.field.width)
    by = {r[0]: r for r in ROLES[play]}
    out = [0.0, 0.0, 0.0, 0.0]
    for n, name in a.items():
        _, prio, flags = by[name]
        t = dealer_target(w, name, play, None)
        d = 0.0 if t is None else w.us[n].pose.point.distance_to(t) / diag
        fs = sum(WEIGHT[fp] * flag_cost(w, fl, n) for fl, fp in flags)
        out[3 - prio] += (d + fs) / (sum(WEIGHT[fp] for _, fp in flags) + 1.0)
    return out


@pytest.mark.parametrize("play", [ATTACK, DEFEND_SHOT, DEFEND_PASS])
def test_the_dealer_gives_each_priority_its_cheapest_assignment(play: str) -> None:
    rng = np.random.default_rng(11)
    for _ in range(4):
        own = {1: Pose(-4.3, 0.0)} | {
            n: Pose(float(rng.uniform(-4, 4)), float(rng.uniform(-2.8, 2.8))) for n in range(2, 6)
        }
        opp = [
            (n, Pose(float(rng.uniform(-4, 4)), float(rng.uniform(-2.8, 2.8)), math.pi)) for n in range(1, 6)
        ]
        ball = Point(float(rng.uniform(-3, 3)), float(rng.uniform(-2, 2)))
        w = world(own, opp, ball, field=P5.field)
        got = deal(w, play, None)
        want = dealer_reference(w, play)
        assert sorted(got) == [2, 3, 4, 5]  # every field player one role, the keeper none
        assert len(set(got.values())) == 4
        assert _costs(w, play, got) == pytest.approx(_costs(w, play, want), abs=1e-9)


def test_at_three_a_side_attack_the_striker_is_nearest_the_ball_and_the_other_marks() -> None:
    w = world(OWN3, OPP3, Point(0.0, 0.3))
    a = deal(w, ATTACK, None)
    assert a[2] == "striker"  # robot 2 is nearer the ball
    assert a[3].startswith("pass_defender_")  # no target when dealt, no flags: cost 0
    brain = make_roboteam(3, P3, np.random.default_rng(0))
    mates = [(n, p) for n, p in OWN3.items() if n != 3]
    brain.think(perception(OWN3[3], Point(0.0, 0.3), mates, OPP3, number=3))
    assert brain.current == ATTACK
    _, ann = brain.think(perception(OWN3[3], Point(0.0, 0.3), mates, OPP3, number=3, time=0.1))
    # it stands 4 robot radii from the opponent nearest our goal (not the ball's) towards the ball
    mark = Point(-1.0, 1.2)
    ux, uy = -mark.x / mark.distance_to(Point(0.0, 0.3)), (0.3 - mark.y) / mark.distance_to(Point(0.0, 0.3))
    t = ann.positioning_target
    assert t is not None
    assert (t.x, t.y) == pytest.approx((mark.x + 4 * R * ux, mark.y + 4 * R * uy))


# -- walls, ball blocker, robot blocker ----------------------------------------------------------


def test_wall_in_front_of_our_area_is_across_the_ball_line_and_spaced() -> None:
    area = own_penalty_area(F)
    ball = Point(-1.0, 0.3)
    x = area.front + 2 * R
    t = (x - ball.x) / (-F.half_length - ball.x)
    y = ball.y + t * (0.0 - ball.y)
    one = wall_positions(F, ball, 1, R)
    assert (one[0].x, one[0].y) == pytest.approx((x, y))
    two = wall_positions(F, ball, 2, R)
    assert [p.x for p in two] == pytest.approx([x, x])
    assert [p.y for p in two] == pytest.approx([y - 1.25 * R, y + 1.25 * R])  # sorted by y
    three = wall_positions(F, ball, 3, R)
    assert [p.y for p in three] == pytest.approx([y - 2.5 * R, y, y + 2.5 * R])


def test_wall_beside_our_area_runs_along_its_side() -> None:
    area = own_penalty_area(F)
    ball = Point(area.front - 0.2, -(area.half_width + 0.8))
    spots = wall_positions(F, ball, 2, R)
    assert [p.y for p in spots] == pytest.approx([-(area.half_width + 2 * R)] * 2)
    assert spots[0].x < spots[1].x


def test_ball_blocker_stands_where_the_balls_line_meets_the_grown_area() -> None:
    s = scale(F)
    area = own_penalty_area(F)
    front = area.front + 1.0 * s
    # a still ball straight ahead: on its line to our goal centre
    p = ball_block_position(F, Point(1.0, 0.0), Point(0.0, 0.0), None, s)
    assert (p.x, p.y) == pytest.approx((front, 0.0))
    # a ball rolling towards our goal's corner: on its path
    b, v = Point(1.0, 0.5), Point(-2.0, -0.3)
    p = ball_block_position(F, b, v, None, s)
    t = (front - b.x) / v.x
    assert (p.x, p.y) == pytest.approx((front, b.y + t * v.y))
    # the ball inside the grown area: the ball itself
    q = Point(area.front + 0.2, 0.1)
    assert ball_block_position(F, q, Point(0.0, 0.0), None, s) == q


def test_robot_blocker_close_is_half_way_as_roboteams_guard_makes_it() -> None:
    enemy, goal = Point(-1.0, 1.0), Point(-F.half_length, 0.0)
    p = block_robot_close(enemy, goal, R)
    assert (p.x, p.y) == pytest.approx((0.5 * (enemy.x + goal.x), 0.5 * (enemy.y + goal.y)))


# -- the striker's aim --------------------------------------------------------------------------


def test_goal_target_is_the_open_goal_middle_or_the_open_side_kept_off_the_posts() -> None:
    s = scale(F)
    g = 0.5 * F.goal_width
    ball = Point(2.0, 0.0)
    assert goal_target(F, ball, np.zeros((0, 2)), R + BALL_RADIUS, s) == Point(F.half_length, 0.0)
    # their keeper covers the lower half: aim into the upper half, kept 0.4 m (scaled) off the post
    keeper = np.array([[F.half_length - 0.3, -0.4]])
    t = goal_target(F, ball, keeper, R + BALL_RADIUS, s)
    assert t.x == F.half_length
    assert 0.0 < t.y <= g - 0.4 * s + 1e-9


# -- passes ---------------------------------------------------------------------------------------


def test_pass_goes_far_enough_to_a_valid_open_point_and_the_nearest_mate_receives() -> None:
    s = scale(F)
    own = {1: Pose(-2.8, 0.0), 2: Pose(-0.5, 0.0), 3: Pose(1.5, -1.5)}
    opp = [(1, Pose(2.8, 0.0, math.pi)), (2, Pose(0.5, 1.0, math.pi))]
    ball = Point(-0.4, 0.0)
    w = world(own, opp, ball)
    info = calculate_pass(w)
    assert info is not None
    assert info.passer == 2  # nearest the ball, the keeper never passes
    assert info.receiver == 3
    if info.score > 0:
        loc = np.array([[info.location.x, info.location.y]])
        assert info.location.distance_to(ball) >= 2.0 * s
        assert int(w.scorer.score(loc, LINE_OF_SIGHT)[0]) >= 10
        assert not own_penalty_area(F).contains(info.location)
        assert info.score == int(w.scorer.score(loc, ATTACKING_PASS)[0])
        sp = score_pass(w, info)
        want = int(
            int(w.scorer.score(loc, GOAL_SHOT)[0])
            * (int(w.scorer.score(loc, LINE_OF_SIGHT)[0]) / 255)
            * (int(w.scorer.score(loc, OPEN)[0]) / 255)
            * 0.9
        )
        assert sp == want


def test_with_no_pass_the_fallback_is_roboteams_rearmost_receiver() -> None:
    # opponents all round the ball, 15 degrees apart: no point has a line of sight
    ball = Point(0.0, 0.0)
    angles = np.linspace(0, 2 * math.pi, 25)[:-1].tolist()
    ring = [(k + 1, Pose(0.4 * math.cos(a), 0.4 * math.sin(a), 0.0)) for k, a in enumerate(angles)]
    own = {1: Pose(-2.8, 0.0), 2: Pose(-0.6, 0.0), 3: Pose(2.0, 1.0), 4: Pose(-1.5, -1.0)}
    w = world(own, ring, ball, field=P5.field)
    info = calculate_pass(w)
    assert info is not None
    assert info.score == 0
    assert info.receiver == 4
    assert info.location == Point(-1.5, -1.0)


# -- the brain ------------------------------------------------------------------------------------


def team_at(preset_name: str) -> tuple[dict[int, Pose], list[tuple[int, Pose]]]:
    p = PRESETS[preset_name]
    n = p.robots_per_team
    hx, hy = p.field.half_length, p.field.half_width
    own = {1: Pose(-hx + 0.2, 0.0)} | {
        k: Pose(-hx + k * 2 * hx / (n + 1), (-1) ** k * 0.3 * k * hy / n) for k in range(2, n + 1)
    }
    opp = [(1, Pose(hx - 0.2, 0.0, math.pi))] + [
        (k, Pose(hx - k * 2 * hx / (n + 1) + 0.3, (-1) ** (k + 1) * 0.25 * k * hy / n, math.pi))
        for k in range(2, n + 1)
    ]
    return own, opp


@pytest.mark.parametrize("preset_name", ["spl2009", "spl2020", "spl2023"])
@pytest.mark.parametrize("ball", [Point(0.3, 0.2), Point(-1.5, -0.5)])
def test_every_field_player_holds_one_role_of_the_play_and_the_keeper_keeps(
    preset_name: str, ball: Point
) -> None:
    preset = PRESETS[preset_name]
    own, opp = team_at(preset_name)
    plays, assignments = set(), []
    for n in own:
        brain = make_roboteam(n, preset, np.random.default_rng(0))
        mates = [(m, p) for m, p in own.items() if m != n]
        _cmd, ann = brain.think(perception(own[n], ball, mates, opp, number=n))
        if n == 1:
            assert ann.role == "G"
        plays.add(brain.current)
        assignments.append(brain.assignment)
    assert len(plays) == 1  # the same world: the same play for all
    play = plays.pop()
    a = assignments[0]
    assert all(x == a for x in assignments)
    assert sorted(a) == list(range(2, preset.robots_per_team + 1))
    assert len(set(a.values())) == len(a)
    assert play is not None
    assert set(a.values()) <= {r[0] for r in ROLES[play]}


def test_brain_is_deterministic_and_survives_edge_cases() -> None:
    own, opp = team_at("spl2020")
    hx, hy = P5.field.half_length, P5.field.half_width
    balls = [Point(0.0, 0.0), Point(-hx, 0.0), Point(hx, hy), Point(-hx + 0.1, -hy), None, Point(hx, 0.3)]
    runs = []
    for _ in range(2):
        brains = {n: make_roboteam(n, P5, np.random.default_rng(5)) for n in own}
        out = []
        for t, ball in enumerate(balls * 2):
            for n, b in brains.items():
                mates = [(m, p) for m, p in own.items() if m != n]
                per = perception(own[n], ball, mates, opp, number=n, time=0.1 * t)
                if t >= len(balls):  # robots 3 and 4 penalised, an opponent missing
                    per = dataclasses.replace(
                        per,
                        teammates=tuple(
                            SeenRobot(r.number, r.pose, r.goalie, penalised=r.number in (3, 4))
                            for r in per.teammates
                        ),
                        opponents=per.opponents[:-1],
                    )
                cmd, ann = b.think(per)
                assert all(math.isfinite(v) for v in (cmd.vx, cmd.vy, cmd.omega))
                out.append((cmd, ann))
        runs.append(out)
    assert runs[0] == runs[1]


def test_a_lone_robot_and_no_opponents_do_not_crash() -> None:
    brain = make_roboteam(2, P3, np.random.default_rng(0))
    per: Perception = perception(Pose(0.0, 0.0), Point(1.0, 0.0), [], [], number=2)
    cmd, ann = brain.think(per)
    assert ann.role in {"K", "P"}
    assert math.isfinite(cmd.vx)


def test_modes_name_play_and_role_distinctly_within_sixteen_characters() -> None:
    from soccermdp.domain.teams.roboteam import mode_of

    for play, roles in ROLES.items():
        modes = [mode_of(play, r[0]) for r in roles]
        assert all(len(m) <= 16 for m in modes)
        assert len(set(modes)) == len(modes)
    assert len({mode_of(p, "keeper") for p in ROLES}) == len(ROLES)


@settings(max_examples=50, deadline=None)
@given(
    st.lists(st.floats(0.0, 20.0), min_size=1, max_size=40),
    st.floats(0.05, 5.0),
)
def test_pass_roll_times_at_once_equal_roll_times_point_by_point(d: list[float], decel: float) -> None:
    """Regression (session 10): calculate_pass called roll_times once per grid point."""
    at_once = roll_times(np.array(d), np.array(d), decel)
    one_by_one = [float(roll_times(x, np.array([x]), decel)[0]) for x in d]
    # ... and both are the scalar formula on Python floats, as roll_times computed it before
    plain = []
    for x in d:
        v0 = math.sqrt(2.0 * decel * x)
        plain.append((v0 - math.sqrt(max(v0 * v0 - 2.0 * decel * x, 0.0))) / decel)
    assert one_by_one == plain
    assert at_once.tolist() == one_by_one
