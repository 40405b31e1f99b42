"""The htwk team: the nearest robot seeing the ball strikes, the others walk to the best-rated grid cell."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, GamePhase, Perception
from soccermdp.domain.teams.htwk import (
    attackers,
    best_cell,
    candidates,
    goal_aim,
    is_attacker,
    keep_striker,
    make_htwk,
    pass_mate,
    pass_target,
    pick_striker,
    play_mode,
    should_pass,
    valuation,
)
from tests.domain.skills.kinematic import perception
from tests.domain.teams.scenes import OWN7, team_thinks

FIELDS = [PRESETS[n].field for n in ("spl2009", "spl2020", "spl2023")]


# ------------------------------------------------------------ plain references (the C++ loops)


def _ref_grid(fix_x: float, f: FieldSpec) -> list[tuple[float, float]]:
    """``for (x = fix - 2; x < fix + 2; x += 0.25) for (y = -2.5; y < 2.5; y += 0.25)``, scaled."""
    sx, sy = f.length / 9.0, f.width / 6.0
    out = []
    for i in range(16):
        for j in range(20):
            x, y = fix_x - 2.0 * sx + 0.25 * sx * i, -2.5 * sy + 0.25 * sy * j
            if abs(x) > f.half_length or abs(y) > f.half_width:
                continue
            out.append((x, y))
    return out


def _near(p: tuple[float, float], mates: list[tuple[float, float]]) -> float:
    return min((math.hypot(p[0] - mx, p[1] - my) for mx, my in mates), default=math.inf)


def _ref_atk(
    p: tuple[float, float], me: Point, mates: list[tuple[float, float]], ball: Point, mode: bool, f: FieldSpec
) -> float:
    s = f.length / 9.0
    sy = f.width / 6.0
    hx, hy = f.half_length, f.half_width
    x, y = p
    to_border = min(max(0.0, hx - abs(x)), max(0.0, hy - abs(y)))
    border = max(0.0, (0.8 * s - to_border) / (0.8 * s))
    mid = max(0.0, (abs(y) - 1.5 * sy) / (1.5 * sy))
    nei = max(0.0, (3.0 * s - _near(p, mates)) / (3.0 * s))
    max_ball = max(0.0, (math.hypot(x - ball.x, y - ball.y) - 3.0 * s) / (3.0 * s))
    walk = math.hypot(x - me.x, y - me.y) / f.width
    goal = abs((2.5 * s - max(0.0, hx - abs(x))) / (2.5 * s))
    bw = 2 if mode else 4
    return 3 * border + 3 * nei + bw * max_ball + goal + 2 * walk + mid


def _ref_def(
    p: tuple[float, float], me: Point, mates: list[tuple[float, float]], ball: Point, mode: bool, f: FieldSpec
) -> float:
    s = f.length / 9.0
    w = f.width
    hx, hy = f.half_length, f.half_width
    x, y = p
    to_border = min(max(0.0, hx - abs(x)), max(0.0, hy - abs(y)))
    border = max(0.0, (0.8 * s - to_border) / (0.8 * s))
    nei = max(0.0, (s - _near(p, mates)) / s)
    walk = math.hypot(x - me.x, y - me.y) / w
    ballv = max(0.0, (math.hypot(x - ball.x, y - ball.y) - 4.0 * s) / w)
    gx = -(hx + 0.2 * s)
    abx, aby = ball.x - gx, ball.y
    lam = ((x - gx) * abx + y * aby) / (abx * abx + aby * aby)
    between = math.hypot(x - (gx + lam * abx), y - lam * aby) / w if 0.0 < lam < 1.0 else 10.0
    friends = 0.0
    for mx, my in mates:
        bx, by = me.x - x, me.y - y
        if bx == 0.0 and by == 0.0:
            continue  # 0 / 0: lambda is NaN, the C++ comparisons fail
        lf = ((mx - x) * bx + (my - y) * by) / (bx * bx + by * by)
        if 0.0 < lf < 1.0 and math.hypot(me.x - mx, me.y - my) < 1.5 * s:
            d = math.hypot(mx - (x + lf * bx), my - (y + lf * by))
            friends += max(0.0, 1.0 - d / w)
    bw = 6 if mode else 2
    return 3 * border + 2 * walk + 4 * nei + 6 * between + bw * ballv + 3 * friends


def _pt(f: FieldSpec) -> st.SearchStrategy[tuple[float, float]]:
    return st.tuples(st.floats(-f.half_length, f.half_length), st.floats(-f.half_width, f.half_width))


# ------------------------------------------------------------------------ the rating functions


def test_grid_is_their_loops_in_their_order() -> None:
    for f in FIELDS:
        s = f.length / 9.0
        for fix in (2.0 * s, -2.0 * s):
            got = candidates(fix, f)
            want = _ref_grid(fix, f)
            assert got.shape == (320, 2)  # 16 x 20 cells, all on the field at these sizes
            assert np.allclose(got, np.array(want), atol=1e-12)


@settings(max_examples=50, deadline=None)
@given(st.sampled_from(FIELDS), st.data())
def test_ratings_are_htwk_valuations(f: FieldSpec, data: st.DataObject) -> None:
    me = Point(*data.draw(_pt(f)))
    ball = Point(*data.draw(_pt(f)))
    mates = data.draw(st.lists(_pt(f), max_size=6))
    mode = data.draw(st.booleans())
    s = f.length / 9.0
    arr = np.array(mates, dtype=np.float64).reshape(-1, 2)
    for fix, ref in ((2.0 * s, _ref_atk), (-2.0 * s, _ref_def)):
        pts = candidates(fix, f)
        got = valuation(fix > 0.0, pts, me, arr, ball, mode, f)
        want = [ref((float(x), float(y)), me, mates, ball, mode, f) for x, y in pts]
        assert np.allclose(got, want, rtol=1e-9, atol=1e-9)
        # the chosen cell is the first least one of their loop
        cell = best_cell(fix > 0.0, me, arr, ball, mode, f)
        k = min(range(len(want)), key=lambda i: (want[i], i))
        assert math.isclose(want[k], ref((cell.x, cell.y), me, mates, ball, mode, f), abs_tol=1e-9)


def test_defender_stands_on_the_line_from_our_goal_to_the_ball() -> None:
    f = PRESETS["spl2023"].field
    ball = Point(-1.0, 1.0)
    me = Point(-2.0, 0.5)
    cell = best_cell(False, me, np.zeros((0, 2)), ball, False, f)
    gx = -(f.half_length + 0.2)
    # the distance from the cell to the goal-ball segment is at most half a grid step
    t = ((cell.x - gx) * (ball.x - gx) + cell.y * ball.y) / ((ball.x - gx) ** 2 + ball.y**2)
    assert 0.0 < t < 1.0
    d = math.hypot(cell.x - (gx + t * (ball.x - gx)), cell.y - t * ball.y)
    assert d <= 0.25
    assert cell.x < 0.0


def test_attacker_stands_2_5_m_off_their_goal_line_and_off_the_mate() -> None:
    f = PRESETS["spl2023"].field
    ball = Point(1.5, 0.0)
    mate = np.array([[1.5, 0.0]])
    cell = best_cell(True, Point(1.0, 0.0), mate, ball, True, f)
    # goalBorderValuation is 0 at 2.5 m from their goal line (x = 2 m); minNeiValuation pushes
    # it off the mate on the ball, against midFieldValuation beyond |y| = 1.5 m
    assert cell.x == 2.0
    assert 1.5 < math.hypot(cell.x - 1.5, cell.y) <= 3.0
    assert abs(cell.y) <= 2.5


# ------------------------------------------------------------------------------ the role rules


def test_play_mode_lines_depend_on_who_kicked_off() -> None:
    for f in FIELDS:
        s = f.length / 9.0
        assert play_mode(-0.7 * s, True, f)
        assert not play_mode(-0.8 * s, True, f)
        assert play_mode(1.6 * s, False, f)
        assert not play_mode(1.4 * s, False, f)


def test_attackers_are_half_the_field_players() -> None:
    for n in range(0, 9):
        for mode in (False, True):
            want = n // 2 + (1 if n % 2 == 1 and mode else 0)
            assert attackers(n, mode) == want


@given(st.lists(st.floats(-4.5, 4.5), min_size=1, max_size=7), st.booleans())
def test_is_attacker_ranks_by_x_with_ties_to_the_lower_number(xs: list[float], mode: bool) -> None:
    alive = [(n + 1, x) for n, x in enumerate(xs)]
    k = attackers(len(xs) - 1, mode)
    for n, x in alive:
        ahead = sum(1 for m, y in alive if y > x or (y == x and m < n))
        assert is_attacker(n, alive, len(xs) - 1, mode) == (ahead < k)


def test_pick_striker_skips_a_far_goalie_and_flags_a_blind_robot() -> None:
    # the goalie nearest but 2 m off with three on the field: robot 3 strikes
    alive = [(1, 2.0), (2, 3.0), (3, 2.5)]
    assert pick_striker(alive, {}, 2, 1.5, True) == (3, False)
    # two on the field: the goalie strikes from anywhere
    assert pick_striker(alive[:2], {}, 2, 1.5, False) == (1, False)
    # within 1.5 m it strikes
    assert pick_striker([(1, 1.4), (2, 3.0)], {}, 2, 1.5, True) == (1, False)
    # I am nearest but do not see the ball: the next one strikes, I am "stupid"
    assert pick_striker(alive, {3: False}, 3, 1.5, True) == (2, True)
    # I am behind the striker and do not see the ball: not stupid
    assert pick_striker(alive, {2: False}, 2, 1.5, True) == (3, False)
    # alone and blind: no striker
    assert pick_striker([(2, 1.0)], {2: False}, 2, 1.5, False) == (None, True)


def test_keep_striker_damps_switching() -> None:
    # new 1.0 m (x 1.1 = 1.1), last 1.3 m: closer than 0.5, the last stays
    assert keep_striker(2, 3, 1.0, 1.3, False, 0.5) == 3
    # last 1.8 m: 0.7 apart, the new one takes over
    assert keep_striker(2, 3, 1.0, 1.8, False, 0.5) == 2
    # the ball ahead of the last: its 1.8 m count 1.62 (0.52 apart): the new one
    assert keep_striker(2, 3, 1.0, 1.8, True, 0.5) == 2
    assert keep_striker(2, 3, 1.0, 1.7, True, 0.5) == 3  # 1.53: 0.43 apart


def test_should_pass_is_3_m_from_both_goal_points_with_hysteresis() -> None:
    f = PRESETS["spl2020"].field
    hx = f.half_length
    gy = 0.7
    # on the line through the goal centre, 3 m from (hx, +-0.7) means x = hx - sqrt(9 - 0.49)
    edge = hx - math.sqrt(9.0 - gy * gy)
    assert should_pass(Point(edge - 0.05, 0.0), "none", f)
    assert not should_pass(Point(edge + 0.05, 0.0), "none", f)
    # after a shot the radius is 3.3 m, after a pass 2.7 m
    e_shot = hx - math.sqrt(3.3**2 - gy * gy)
    e_pass = hx - math.sqrt(2.7**2 - gy * gy)
    assert not should_pass(Point(e_shot + 0.05, 0.0), "shoot", f)
    assert should_pass(Point(e_shot - 0.05, 0.0), "shoot", f)
    assert should_pass(Point(e_pass - 0.05, 0.0), "pass", f)
    assert not should_pass(Point(e_pass + 0.05, 0.0), "pass", f)


def test_pass_mate_is_the_one_nearest_2_5_m_ahead() -> None:
    f = PRESETS["spl2020"].field
    ball = Point(-2.0, 0.0)
    mates = [Point(-0.5, 1.0), Point(0.4, -1.0), Point(1.5, 0.0), Point(-4.0, 0.0)]
    # ahead by >= 1.7: -0.3 and beyond: 0.4 (2.4 ahead) is nearest 2.5
    assert pass_mate(ball, mates, f) == Point(0.4, -1.0)
    assert pass_mate(ball, [Point(-0.5, 0.0)], f) is None  # 1.5 ahead only
    assert pass_target(ball, Point(0.4, -1.0), f) == Point(0.4 + 0.3, -1.0)  # off the ball's y
    assert pass_target(ball, Point(0.4, 0.2), f) == Point(0.4, 0.2)  # within 0.3 m of it


def test_goal_aim_is_behind_the_line_off_centre() -> None:
    f = PRESETS["spl2009"].field
    a = goal_aim(f)
    assert math.isclose(a.x, f.half_length + 0.1 * f.length / 9.0)
    assert math.isclose(a.y, 0.2 * f.goal_width / 1.5)


# ------------------------------------------------------------------------------ whole scenes


def _think(
    preset_name: str, own: dict[int, Pose], ball: Point | None, opps: list[tuple[int, Pose]] | None = None
) -> dict[int, Annotation]:
    return {n: ann for n, (_, ann) in team_thinks("htwk", preset_name, own, ball, opps or ()).items()}


def test_at_3_5_7_the_nearest_strikes_the_rest_split_front_and_back() -> None:
    for preset_name, k in (("spl2009", 3), ("spl2020", 5), ("spl2023", 7)):
        f = PRESETS[preset_name].field
        s = f.length / 9.0
        own = {n: Pose(p.x * s, p.y * s) for n, p in OWN7.items() if n <= k}
        ball = Point(0.8 * s, 0.3 * s)
        anns = _think(preset_name, own, ball)
        dist = {n: own[n].point.distance_to(ball) for n in own}
        striker = min(own, key=lambda n: (dist[n], n))
        assert anns[striker].role == "K"
        assert anns[1].role == "G"
        # the ball past -0.75 m, never a kick-off of ours seen: playMode needs x > 1.5 m: off
        by_x = sorted(own, key=lambda n: (-own[n].x, n))
        n_atk = (k - 1) // 2
        for n in own:
            if n in (1, striker):
                continue
            want = "attack" if by_x.index(n) < n_atk else "defend"
            assert anns[n].mode == want, (preset_name, n)
            mates = np.array([(p.x, p.y) for m, p in own.items() if m != n]).reshape(-1, 2)
            cell = best_cell(want == "attack", own[n].point, mates, ball, False, f)
            assert anns[n].positioning_target == cell
            assert (cell.x >= 0.0) == (want == "attack")
        # the striker is ranked too: among the front n_atk here, it takes an attacking slot
        taken = 1 if by_x.index(striker) < n_atk else 0
        assert taken == 1
        assert sum(1 for a in anns.values() if a.mode == "attack") == n_atk - taken


def test_after_our_kickoff_play_mode_adds_an_attacker() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.0, 0.0), 3: Pose(1.0, 1.0), 4: Pose(0.5, -1.0), 5: Pose(-2.0, -1.0)}
    ball = Point(0.2, 0.0)
    # robot 4 after seeing our kick-off (READY): ball past -0.75: playMode, 4 field players: 2 atk
    # (even: no extra); take 3 field players instead (5 penalised): 1 + 1 attackers
    brain = make_htwk(4, preset, np.random.default_rng(0))
    mates = [(m, p) for m, p in own.items() if m != 4]
    brain.think(perception(own[4], ball, mates, number=4, phase=GamePhase.READY, our_kickoff=True))
    base = perception(own[4], ball, mates, number=4, time=10.0)
    pen = dataclasses.replace(
        base, teammates=tuple(dataclasses.replace(r, penalised=r.number == 5) for r in base.teammates)
    )
    _, ann = brain.think(pen)
    assert ann.mode == "attack"  # 3 field players, playMode: 2 attackers (3 and 4; 2 strikes)
    fresh = make_htwk(4, preset, np.random.default_rng(0))
    _, ann = fresh.think(dataclasses.replace(pen, time=10.0))
    assert ann.mode == "defend"  # no kick-off of ours seen: not playMode: 1 attacker (robot 3)


def test_striker_passes_ahead_dribbles_or_shoots() -> None:
    preset = PRESETS["spl2020"]
    f = preset.field
    # far from goal, a mate 2.4 m ahead off the ball's y: pass 0.3 m beyond it
    own = {1: Pose(-4.2, 0.0), 2: Pose(-2.3, 0.0), 3: Pose(0.4, -1.0), 4: Pose(-3.0, 1.0)}
    ann = _think("spl2020", own, Point(-2.0, 0.0))[2]
    assert ann.mode == "pass"
    assert ann.positioning_target == Point(0.7, -1.0)
    assert ann.chosen_kick is not None
    want = Point(0.7, -1.0).distance_to(Point(-2.0, 0.0))
    assert math.isclose(ann.chosen_kick.target.distance_to(Point(-2.0, 0.0)), want)
    # no mate ahead: dribble at the goal with the shortest kick
    own[3] = Pose(-1.0, -1.0)
    ann = _think("spl2020", own, Point(-2.0, 0.0))[2]
    assert ann.mode == "dribble"
    assert ann.chosen_kick is not None
    assert math.isclose(ann.chosen_kick.target.distance_to(Point(-2.0, 0.0)), min(preset.decision.kicks))
    # near the goal: shoot with the longest kick at goalChance[5]
    own[2] = Pose(2.8, 0.3)
    ann = _think("spl2020", own, Point(3.0, 0.3))[2]
    assert ann.mode == "shoot"
    assert ann.positioning_target == goal_aim(f)
    assert ann.chosen_kick is not None
    assert math.isclose(ann.chosen_kick.target.distance_to(Point(3.0, 0.3)), max(preset.decision.kicks))


def test_striker_keeps_its_pass_order_while_the_mate_stays_within_0_5_m() -> None:
    preset = PRESETS["spl2020"]
    brain = make_htwk(2, preset, np.random.default_rng(0))
    me, ball = Pose(-2.3, 0.0), Point(-2.0, 0.0)
    _, a = brain.think(perception(me, ball, [(1, Pose(-4.2, 0.0)), (3, Pose(0.4, -1.0))], number=2, time=1.0))
    assert a.positioning_target == Point(0.7, -1.0)
    _, a = brain.think(perception(me, ball, [(1, Pose(-4.2, 0.0)), (3, Pose(0.6, -0.7))], number=2, time=1.1))
    assert a.positioning_target == Point(0.7, -1.0)  # the old order
    _, a = brain.think(perception(me, ball, [(1, Pose(-4.2, 0.0)), (3, Pose(0.6, 0.2))], number=2, time=1.2))
    assert a.positioning_target == Point(0.6, 0.2)  # moved 1.2 m: a new order, on the ball's y


def test_the_goalie_guards_or_strikes_within_1_5_m() -> None:
    f = PRESETS["spl2020"].field
    hx = f.half_length
    own = {1: Pose(-hx + 0.3, 0.0), 2: Pose(-1.0, 0.0), 3: Pose(0.0, 1.0)}
    anns = _think("spl2020", own, Point(-hx + 1.5, 0.2))
    assert anns[1].role == "K"  # 1.2 m from the ball, nearest
    anns = _think("spl2020", own, Point(-hx + 2.1, 0.2))
    assert anns[1].role == "G"  # 1.8 m: skipped, robot 2 strikes
    assert anns[2].role == "K"
    assert anns[1].mode in ("guard", "clear")


def test_a_robot_that_lost_the_ball_walks_to_it_and_the_next_strikes() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.0, 0.0), 3: Pose(-1.0, 1.0)}
    ball = Point(0.5, 0.0)
    brain = make_htwk(2, preset, np.random.default_rng(0))
    mates = [(1, own[1]), (3, own[3])]
    modes = []
    for k in range(60, 64):  # after 5 s of play: INTERPOLATION (seen this frame or the last)
        seen = ball if k == 60 else None
        _, a = brain.think(perception(own[2], seen, mates, number=2, time=0.1 * k))
        modes.append(a.mode)
    assert modes[0] in ("pass", "dribble", "shoot")
    assert modes[1] in ("pass", "dribble", "shoot")  # seen the frame before
    assert modes[2:] == ["stupid", "stupid"]
    # and in the first 5 s of play, several frames (5) still count
    brain = make_htwk(2, preset, np.random.default_rng(0))
    brain.think(perception(own[2], ball, mates, number=2, phase=GamePhase.SET, time=0.0))
    out = []
    for k in range(1, 9):
        _, a = brain.think(perception(own[2], ball if k == 1 else None, mates, number=2, time=0.1 * k))
        out.append(a.role)
    assert out[:6] == ["K"] * 6
    assert out[6:] == ["P", "P"]
    # robot 3 (seeing) takes robot 2 as the striker: it assumes team-mates see the ball
    anns = _think("spl2020", own, ball)
    assert anns[3].role == "P"


def _penalise(p: Perception, numbers: set[int]) -> Perception:
    mates = tuple(dataclasses.replace(r, penalised=r.number in numbers) for r in p.teammates)
    return dataclasses.replace(p, teammates=mates)


def test_penalised_robots_count_for_nothing() -> None:
    preset = PRESETS["spl2020"]
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.4, 0.0), 3: Pose(-1.0, 0.5), 4: Pose(1.0, -1.0)}
    ball = Point(0.5, 0.0)
    brain = make_htwk(3, preset, np.random.default_rng(0))
    mates = [(m, p) for m, p in own.items() if m != 3]
    _, ann = brain.think(_penalise(perception(own[3], ball, mates, number=3, time=9.0), {2, 4}))
    assert ann.role == "K"  # 2 (nearer) penalised
    # penalised me: stand
    brain = make_htwk(2, preset, np.random.default_rng(0))
    p = perception(own[2], ball, mates, number=2)
    cmd, ann = brain.think(dataclasses.replace(p, me=dataclasses.replace(p.me, penalised=True)))
    assert ann.role == "X"
    assert (cmd.vx, cmd.vy, cmd.omega, cmd.kick) == (0.0, 0.0, 0.0, None)



def test_alone_the_field_player_strikes() -> None:
    preset = PRESETS["spl2009"]
    brain = make_htwk(2, preset, np.random.default_rng(0))
    _, ann = brain.think(perception(Pose(-1.0, 0.0), Point(0.5, 0.5), number=2))
    assert ann.role == "K"

