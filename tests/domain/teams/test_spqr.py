"""The spqr team: a utility auction of roles, the striker's kick / pass / dribble, jolly, goalie."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, Perception
from soccermdp.domain.teams.spqr import (
    CENTRAL_GRAPH,
    DEFAULT_SPQR,
    JOLLY_GRAPH,
    LIBERO_GRAPH,
    ROLES,
    GraphTarget,
    Scale,
    auction,
    best_passage,
    choose_graph,
    defender_positions,
    dribble_point,
    goal_target,
    goalie_target,
    graph_step,
    make_spqr,
    neighbours,
    pass_utility,
    segment_distance,
    should_kick,
    supporter_position,
    target_on_semicircle,
    utility_matrix,
)
from tests.domain.skills.kinematic import perception

SPQR = Scale(1.0, 1.0)  # spl2023's field is SPQR's
F23 = PRESETS["spl2023"].field
coord = st.floats(-4.5, 4.5, allow_nan=False)
ycoord = st.floats(-3.0, 3.0, allow_nan=False)
xy = st.tuples(coord, ycoord)


def _arr(pts: list[tuple[float, float]]) -> np.ndarray:
    return np.array(pts, dtype=np.float64).reshape(-1, 2)


# ----------------------------------------------------------------- geometry against references


def _ref_segment(a: tuple[float, float], b: tuple[float, float], p: tuple[float, float]) -> float:
    dx, dy = b[0] - a[0], b[1] - a[1]
    dd = dx * dx + dy * dy
    if dd == 0.0:
        return math.dist(a, p)
    t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / dd
    t = min(1.0, max(0.0, t))
    return math.dist((a[0] + t * dx, a[1] + t * dy), p)


@settings(deadline=None)
@given(xy, xy, st.lists(xy, min_size=1, max_size=7))
def test_segment_distance_is_the_distance_to_the_edge(a: tuple[float, float], b: tuple[float, float],
                                                       robots: list[tuple[float, float]]) -> None:
    got = segment_distance(Point(*a), Point(*b), _arr(robots))
    for g, r in zip(got.tolist(), robots, strict=True):
        assert math.isclose(g, _ref_segment(a, b, r), abs_tol=1e-9)


@settings(deadline=None)
@given(xy, xy, xy, st.lists(xy, max_size=7))
def test_pass_utility_is_spqrs_formula(frm: tuple[float, float], target: tuple[float, float],
                                       ball: tuple[float, float], opps: list[tuple[float, float]]) -> None:
    got = pass_utility(Point(*frm), Point(*target), Point(*ball), _arr(opps))
    goal = (5.055, 0.0)
    if math.dist(goal, target) + 0.7 > math.dist(goal, frm):
        assert got == 0.0
        return
    d = math.dist(frm, target)
    gauss = math.exp(-((d - 3.0) ** 2) / (2 * 3.0**2))  # the normalised Gaussian: 1 at 3 m
    near = min((_ref_segment(ball, target, o) for o in opps), default=math.inf)
    assert math.isclose(got, min(near, 0.3) / 0.3 * gauss, rel_tol=1e-9, abs_tol=1e-12)


def test_pass_utility_peaks_at_three_metres_and_drops_with_an_opponent_on_the_line() -> None:
    me = Point(-2.0, 0.0)
    assert pass_utility(me, Point(1.0, 0.0), me, _arr([])) == 1.0
    assert pass_utility(me, Point(0.0, 0.0), me, _arr([])) < 1.0
    assert pass_utility(me, Point(1.0, 0.0), me, _arr([(-0.5, 0.15)])) == 0.5
    # no gain of 0.7 m towards their goal: no pass
    assert pass_utility(me, Point(-1.5, 2.0), me, _arr([])) == 0.0


def test_best_passage_is_the_killer_spot_past_the_best_mate() -> None:
    me = Point(-2.0, 0.0)
    spot, u = best_passage(me, me, _arr([(0.8, 0.0), (-2.5, 1.0)]), _arr([]))
    assert math.isclose(spot.x, 1.2)
    assert spot.y == 0.0
    assert u > 0.9
    _, u = best_passage(me, me, _arr([(-2.5, 1.0)]), _arr([]))  # behind me: no pass
    assert u == 0.0


@settings(max_examples=200, deadline=None)
@given(st.tuples(st.floats(-4.5, -0.01), ycoord))
def test_defenders_stand_on_the_ball_post_lines_on_their_circles(ball: tuple[float, float]) -> None:
    b = Point(*ball)
    post = 0.75
    one, two = defender_positions(b, post)
    start = Point(max(b.x, -3.5), b.y)
    dist = math.hypot(max(0.0, b.x + 2.85), max(0.0, abs(b.y) - 2.0))
    alpha = min(1.0, dist / 2.85)
    for q, post_y, (lo, hi), fallback in (
        (one, post - 0.1, (0.8, 0.9), Point(-3.0, -1.0)), (two, -post + 0.1, (1.9, 2.1), Point(-3.0, 1.0))
    ):
        if q in (fallback, Point(-3.0, 0.0)) or q.x == -4.0:
            continue  # the source's fall-backs (off the field, no crossing, x clipped)
        # on the circle round (-4.3, 0) ...
        assert math.isclose(math.hypot(q.x + 4.3, q.y), lo + alpha * (hi - lo), rel_tol=1e-6)
        # ... and on the line from the (clipped) ball to 0.1 m inside the post
        cross = (q.x - start.x) * (post_y - start.y) - (q.y - start.y) * (-4.5 - start.x)
        assert abs(cross) < 1e-6
        assert q.x >= -4.5


def test_defenders_hold_fixed_spots_with_the_ball_in_their_half() -> None:
    assert defender_positions(Point(0.5, 2.0), 0.75) == (Point(-3.6, 0.55), Point(-2.2, -0.35))


def test_defender_one_is_near_the_goal_and_two_further_out() -> None:
    one, two = defender_positions(Point(-1.0, 0.0), 0.75)
    assert math.hypot(one.x + 4.3, one.y) < 1.0 < 1.9 < math.hypot(two.x + 4.3, two.y)
    assert one.y > 0.0 > two.y  # towards the left / right post


def test_semicircle_without_a_crossing_is_the_fallback() -> None:
    # a ball far out on the touch line aimed past the post misses a small circle
    assert target_on_semicircle(Point(-4.5, 3.0), Point(-4.5, 2.9), 0.1, 0.1) == Point(-3.0, 0.0)


@settings(deadline=None)
@given(xy)
def test_supporter_is_one_and_a_half_metres_behind_the_ball_clipped(ball: tuple[float, float]) -> None:
    q = supporter_position(Point(*ball))
    assert q == Point(min(max(ball[0] - 1.5, -1.2), 0.0), min(max(ball[1], -2.5), 2.5))


@settings(deadline=None)
@given(xy)
def test_goalie_stands_on_its_line_inside_the_posts_or_waits_centrally(ball: tuple[float, float]) -> None:
    q = goalie_target(Point(*ball), 0.75)
    if ball[0] > 0.75:
        assert q == Point(-4.25, 0.0)
    else:
        assert q == Point(-4.28, min(max(ball[1], -0.55), 0.55))


# ----------------------------------------------------------------- the role auction


def _ref_matrix(poses: list[Pose], targets: list[Point]) -> list[list[float]]:
    out = []
    for r in poses:
        row = []
        for t in targets:
            dx, dy = t.x - r.x, t.y - r.y
            e = abs(math.atan2(dy, dx) - r.theta)
            e = min(e, 2 * math.pi - e)
            row.append(1.0 / (math.hypot(dx, dy) + 1e-10) + 0.01 / (e + 1e-10))
        out.append(row)
    return out


pose = st.builds(Pose, coord, ycoord, st.floats(-math.pi, math.pi))


@settings(deadline=None)
@given(st.lists(pose, min_size=1, max_size=6), st.lists(xy, min_size=6, max_size=6))
def test_utility_matrix_is_distance_and_heading_terms(
    poses: list[Pose], ts: list[tuple[float, float]]
) -> None:
    targets = [Point(*t) for t in ts]
    got = utility_matrix(poses, targets)
    ref = _ref_matrix(poses, targets)
    for g_row, r_row in zip(got.tolist(), ref, strict=True):
        for g, r in zip(g_row, r_row, strict=True):
            assert math.isclose(g, r, rel_tol=1e-9)


def _ref_auction(m: list[list[float]], me: int) -> int:
    rows = set(range(len(m)))
    for col in range(len(m[0])):
        best = max(sorted(rows), key=lambda r: m[r][col]) if rows else 0
        if best == me:
            return col
        rows.discard(best)
    return 0


@settings(deadline=None)
@given(st.integers(1, 6).flatmap(
    lambda n: st.tuples(
        st.lists(st.lists(st.floats(0.0, 100.0), min_size=6, max_size=6), min_size=n, max_size=n),
        st.integers(0, n - 1),
    )
))
def test_auction_gives_each_role_in_priority_order_to_its_best_robot(
    case: tuple[list[list[float]], int],
) -> None:
    m, me = case
    assert auction(np.array(m), me) == _ref_auction(m, me)


def _roles(preset: str, own: dict[int, Pose], ball: Point, opps: list[tuple[int, Pose]],
           penalised: frozenset[int] = frozenset()) -> dict[int, Annotation]:
    anns = {}
    for n, p in own.items():
        if n in penalised:
            continue
        brain = make_spqr(n, PRESETS[preset], np.random.default_rng(0))
        mates = [(m, q) for m, q in own.items() if m != n]
        per = perception(p, ball, mates, opps, number=n)
        per = dataclasses.replace(per, teammates=tuple(
            dataclasses.replace(r, penalised=r.number in penalised) for r in per.teammates))
        _, anns[n] = brain.think(per)
    return anns


def _role(a: Annotation) -> str:
    assert a.mode is not None
    return a.mode.split(":")[0]


OPPS = [(1, Pose(4.2, 0.0, math.pi)), (2, Pose(1.0, 0.5, math.pi)), (3, Pose(2.0, -1.0, math.pi))]


def test_three_a_side_the_nearest_strikes_the_other_is_defender_one() -> None:
    own = {1: Pose(-2.8, 0.0), 2: Pose(-0.3, 0.2, 0.3), 3: Pose(-1.8, -0.6)}
    anns = _roles("spl2009", own, Point(0.2, 0.0), OPPS)
    assert anns[1].role == "G"
    assert _role(anns[2]) == "striker"
    assert anns[2].role == "K"
    assert _role(anns[3]) == "defenderone"
    assert anns[3].positioning_target == Scale.of(PRESETS["spl2009"].field).to_ours(Point(-3.6, 0.55))


def test_five_a_side_the_four_first_roles() -> None:
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.3, 0.2), 3: Pose(-3.0, 0.5), 4: Pose(1.5, 1.8), 5: Pose(-2.0, -0.5)}
    anns = _roles("spl2020", own, Point(0.5, 0.0), OPPS)
    assert sorted(_role(anns[n]) for n in (2, 3, 4, 5)) == sorted(ROLES[:4])
    assert _role(anns[2]) == "striker"
    assert _role(anns[4]) == "jolly"


def test_seven_a_side_every_role_once() -> None:
    own = {1: Pose(-4.2, 0.0), 2: Pose(0.3, 0.2), 3: Pose(-2.6, 1.0), 4: Pose(-0.8, 0.1),
           5: Pose(-1.9, -1.0), 6: Pose(1.5, -1.4), 7: Pose(-0.5, 1.4)}
    anns = _roles("spl2023", own, Point(0.5, 0.0), OPPS)
    assert sorted(_role(anns[n]) for n in range(2, 8)) == sorted(ROLES)
    assert _role(anns[2]) == "striker"
    assert anns[3].positioning_target == Point(-3.6, 0.55)  # defender one's spot, ball in their half
    assert anns[4].positioning_target == Point(-1.0, 0.0)  # the supporter 1.5 m behind the ball


def test_penalised_robots_get_no_role() -> None:
    own = {1: Pose(-2.8, 0.0), 2: Pose(-0.2, 0.0), 3: Pose(-1.8, -0.6)}
    anns = _roles("spl2009", own, Point(0.0, 0.0), OPPS, frozenset({2}))
    assert _role(anns[3]) == "striker"  # 2 is nearer but penalised


def test_persistence_keeps_a_role_against_a_slightly_better_placed_mate() -> None:
    preset = PRESETS["spl2009"]
    brain = make_spqr(3, preset, np.random.default_rng(0))
    ball = Point(0.0, 0.0)
    mate = [(2, Pose(-1.0, 0.0, math.pi))]  # facing away: no heading bonus
    _, a = brain.think(perception(Pose(-0.6, 0.3, math.pi), ball, mate, number=3))
    assert _role(a) == "striker"
    # now the mate is a little nearer the ball (0.6 m against 0.67 m): 3 keeps striking by persistence
    mate = [(2, Pose(-0.6, 0.0, math.pi))]
    _, a = brain.think(perception(Pose(-0.6, 0.3, math.pi), ball, mate, number=3, time=0.1))
    assert _role(a) == "striker"
    fresh = make_spqr(3, preset, np.random.default_rng(0))
    _, a = fresh.think(perception(Pose(-0.6, 0.3, math.pi), ball, mate, number=3, time=0.1))
    assert _role(a) == "defenderone"  # without the history it would not


# ----------------------------------------------------------------- jolly and libero


def test_graphs_link_as_the_files_do() -> None:
    assert neighbours(JOLLY_GRAPH, 5) == [0, 1, 2, 3, 4]
    assert neighbours(JOLLY_GRAPH, 2) == [1, 3, 5, 4]
    assert neighbours(CENTRAL_GRAPH, 3) == [5, 1, 2]
    assert [(x, -y) for x, y in LIBERO_GRAPH[0]] == list(JOLLY_GRAPH[0])


def test_the_jolly_switches_to_the_central_graph_when_the_ball_is_in_its_zone() -> None:
    assert choose_graph(JOLLY_GRAPH, Point(2.0, 2.8)) is CENTRAL_GRAPH
    assert choose_graph(JOLLY_GRAPH, Point(2.0, 0.0)) is JOLLY_GRAPH
    assert choose_graph(LIBERO_GRAPH, Point(1.0, -1.5)) is CENTRAL_GRAPH


def _ref_graph_step(nodes: list[tuple[float, float]], adj: dict[int, list[int]], me: tuple[float, float],
                    ball: tuple[float, float], opps: list[tuple[float, float]]) -> tuple[float, float]:
    def u(q: tuple[float, float]) -> float:
        return pass_utility(Point(*ball), Point(*q), Point(*ball), _arr(opps))

    cur = min(range(len(nodes)), key=lambda i: (math.dist(nodes[i], me), i))
    best, best_u, margin = cur, u(nodes[cur]), 0.1
    for n in adj[cur]:
        if u(nodes[n]) > best_u + margin:
            best, best_u, margin = n, u(nodes[n]), 0.0
    return nodes[best]


def test_graph_step_moves_to_the_first_neighbour_beating_the_node_by_the_margin() -> None:
    ball = Point(-1.0, 0.0)
    # nothing in the way: the neighbours of node 4 (0.75, 1.25) do not beat it by 0.1: it stays
    assert graph_step(JOLLY_GRAPH, Point(0.7, 1.2), ball, _arr([])) == Point(0.75, 1.25)
    # an opponent on the pass line to node 4: its first neighbour (node 3, the free line) wins
    assert graph_step(JOLLY_GRAPH, Point(0.7, 1.2), ball, _arr([(0.0, 0.6)])) == Point(0.75, 2.2)
    # the ball ahead of every node: no utility, the jolly stays on its node
    assert graph_step(JOLLY_GRAPH, Point(0.7, 1.2), Point(4.0, 0.0), _arr([])) == Point(0.75, 1.25)


@settings(deadline=None)
@given(xy, xy, st.lists(xy, max_size=7), st.sampled_from([JOLLY_GRAPH, LIBERO_GRAPH, CENTRAL_GRAPH]))
def test_graph_step_is_the_scan_of_the_nearest_nodes_neighbours(
    me: tuple[float, float], ball: tuple[float, float], opps: list[tuple[float, float]],
    graph: tuple[tuple[tuple[float, float], ...], tuple[tuple[int, int], ...]],
) -> None:
    nodes = list(graph[0])
    adj: dict[int, list[int]] = {i: [] for i in range(len(nodes))}
    for a, b in graph[1]:  # UndirectedGraph::addLink links both ways in the file's order
        adj[a].append(b)
        adj[b].append(a)
    got = graph_step(graph, Point(*me), Point(*ball), _arr(opps))
    assert (got.x, got.y) == _ref_graph_step(nodes, adj, me, ball, opps)


def test_graph_target_changes_at_most_every_ten_seconds() -> None:
    g = GraphTarget(JOLLY_GRAPH)
    first = g.update(0.0, Point(0.7, 1.2), Point(4.0, 0.0), _arr([]))
    assert g.update(9.9, Point(3.0, 1.0), Point(-1.0, 0.0), _arr([])) == first
    assert g.update(10.1, Point(3.0, 1.0), Point(-1.0, 0.0), _arr([])) != first


# ----------------------------------------------------------------- the striker


@settings(deadline=None)
@given(xy, st.lists(xy, max_size=7))
def test_dribble_point_is_one_step_from_the_ball(
    ball: tuple[float, float], opps: list[tuple[float, float]]
) -> None:
    b = Point(*ball)
    q = dribble_point(b, _arr(opps))
    assert math.isclose(q.distance_to(b), DEFAULT_SPQR.steplen, rel_tol=1e-9)


def test_dribble_goes_at_the_goal_area_and_round_an_opponent_on_the_line() -> None:
    b = Point(0.0, 0.0)
    assert dribble_point(b, _arr([])) == Point(1.0, 0.0)
    q = dribble_point(b, _arr([(0.8, 0.05)]))
    assert q.y < -0.2  # on the line: to the right
    q = dribble_point(b, _arr([(0.8, 0.5)]))
    assert q.y < 0.0  # left of the line: away from it
    far = dribble_point(b, _arr([(2.5, 0.0)]))
    assert far == Point(1.0, 0.0)  # beyond 2 steps: ignored


def test_goal_target_is_the_middle_of_the_widest_free_strip() -> None:
    ball = Point(2.0, 0.0)
    aim, interval = goal_target(F23, SPQR, ball, ball, _arr([]))
    assert aim.x == 4.5
    assert abs(aim.y) < 1e-9
    assert 1.3 < interval <= 1.5
    aim, _ = goal_target(F23, SPQR, ball, ball, _arr([(4.3, 0.3)]))
    assert aim.y < 0.0  # the keeper stands left: the right strip is wider
    aim, interval = goal_target(F23, SPQR, ball, ball, _arr([(2.4, 0.0)]))
    assert aim == Point(4.5, 0.0)
    assert interval == -1.0
    aim, _ = goal_target(F23, SPQR, Point(3.8, 0.1), Point(4.0, 0.0), _arr([]))
    assert aim.x == 5.5  # close in front: aimed a metre behind the line


def _kick(me: Pose, ball: Point, opps: list[tuple[float, float]], interval: float, kicking: bool,
          seen: float = 100.0) -> bool:
    return should_kick(F23, SPQR, me, ball, _arr(opps), interval, seen, kicking)


def test_should_kick_rules() -> None:
    # a free strip wider than 8 cm past x = 0.8 m, the ball seen: shoot
    assert _kick(Pose(1.0, 0.0), Point(1.2, 0.0), [], 0.5, False)
    assert not _kick(Pose(0.5, 0.0), Point(0.7, 0.0), [], 0.5, False)  # not far enough ...
    assert _kick(Pose(0.5, 0.0), Point(0.7, 0.0), [], 0.5, True)  # ... unless already kicking
    assert not _kick(Pose(1.0, 0.0), Point(1.2, 0.0), [], 0.05, False)  # a strip too narrow
    assert _kick(Pose(1.0, 0.0), Point(1.2, 0.0), [], 0.0, True)  # kicking: any strip
    assert not _kick(Pose(1.0, 0.0), Point(1.2, 0.0), [], 0.5, False, seen=30.0)  # ball seen too little
    # in the corner strip beside their post: never
    assert not _kick(Pose(4.3, 1.5), Point(4.45, 1.5), [], 0.5, True)
    # crowded in front of their goal: kick
    crowd = [(3.6, 0.2), (3.5, -0.3), (3.7, 0.5), (3.4, 0.0)]
    assert _kick(Pose(3.0, 0.0), Point(3.2, 0.0), crowd, -1.0, False)
    # deep in our half with two opponents there: clear
    assert _kick(Pose(-3.0, 0.0), Point(-2.8, 0.0), [(-2.0, 0.0), (-1.0, 1.0)], -1.0, False)
    assert not _kick(Pose(-3.0, 0.0), Point(-2.8, 0.0), [(-2.0, 0.0)], -1.0, False)


def test_the_striker_shoots_passes_or_dribbles() -> None:
    preset = PRESETS["spl2023"]
    # in their half, the goal free: shoot (the kick state), aimed at the goal
    brain = make_spqr(2, preset, np.random.default_rng(0))
    _, a = brain.think(perception(Pose(1.3, 0.0), Point(1.5, 0.0), number=2))
    assert a.mode == "striker:kick"
    assert a.chosen_kick is not None
    assert a.chosen_kick.target.x > 4.0
    # in our half with a mate ahead: pass to its killer spot
    brain = make_spqr(2, preset, np.random.default_rng(0))
    _, a = brain.think(perception(Pose(-2.2, 0.0), Point(-2.0, 0.0), [(3, Pose(0.6, 1.0))], number=2))
    assert a.mode == "striker:pass"
    assert a.positioning_target is not None
    assert a.positioning_target.x > 0.6
    # alone in our half: dribble a step towards their goal area
    brain = make_spqr(2, preset, np.random.default_rng(0))
    _, a = brain.think(perception(Pose(-2.2, 0.0), Point(-2.0, 0.0), number=2))
    assert a.mode == "striker:dribble"
    assert a.positioning_target is not None
    assert math.isclose(a.positioning_target.x, -1.0, abs_tol=1e-9)


# ----------------------------------------------------------------- defenders and goalie


def test_a_defender_kicks_the_ball_away_within_reach() -> None:
    preset = PRESETS["spl2009"]
    ball = Point(-1.75, 0.3)
    striker = (2, Pose(-1.6, 0.3, math.pi - 0.01))  # nearer, and facing the ball
    brain = make_spqr(3, preset, np.random.default_rng(0))
    _, a = brain.think(perception(Pose(-2.1, 0.3, 0.3), ball, [striker], number=3))
    assert a.role == "K"
    assert a.mode == "defender:clear"
    # facing within 60 degrees of +x: kicked straight ahead, a long walk kick (2.5 m on SPQR's field)
    assert a.chosen_kick is not None
    t = a.chosen_kick.target
    assert math.isclose(math.atan2(t.y - ball.y, t.x - ball.x), 0.3, abs_tol=1e-9)
    assert math.isclose(t.distance_to(ball), 2.5 * 3.0 / 4.5, rel_tol=1e-9)
    # facing back: kicked straight up the field
    brain = make_spqr(3, preset, np.random.default_rng(0))
    _, a = brain.think(perception(Pose(-2.1, 0.3, 2.0), ball, [striker], number=3))
    assert a.chosen_kick is not None
    assert a.chosen_kick.target.y == ball.y
    # out of reach: it takes its spot
    brain = make_spqr(3, preset, np.random.default_rng(0))
    _, a = brain.think(perception(Pose(-2.3, 0.3, 0.3), ball, [striker], number=3))
    assert a.role == "P"
    assert a.mode == "defenderone"


def test_goalie_clears_from_its_goal_rectangle_and_guards_otherwise() -> None:
    preset = PRESETS["spl2020"]
    g = make_spqr(1, preset, np.random.default_rng(0))
    _, a = g.think(perception(Pose(-4.2, 0.0), Point(-3.6, 0.3), number=1))
    assert a.role == "G"
    assert a.mode == "clear"
    _, a = g.think(perception(Pose(-4.2, 0.0), Point(-1.0, 1.5), number=1))
    assert a.mode == "guard"
    assert a.positioning_target == Point(-4.28, 0.55)
    _, a = g.think(perception(Pose(-4.2, 0.0), Point(2.0, 1.5), number=1))
    assert a.positioning_target == Point(-4.25, 0.0)


# ----------------------------------------------------------------- robustness, determinism



def _penalise_me(p: Perception) -> Perception:
    return dataclasses.replace(p, me=dataclasses.replace(p.me, penalised=True))


def test_a_penalised_robot_stands() -> None:
    brain = make_spqr(2, PRESETS["spl2009"], np.random.default_rng(0))
    cmd, ann = brain.think(_penalise_me(perception(Pose(0.0, 0.0), Point(0.5, 0.0), number=2)))
    assert ann.role == "X"
    assert cmd.vx == cmd.vy == cmd.omega == 0.0

