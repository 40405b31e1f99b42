"""The helios team: Delaunay formation interpolation and the ball-course race, against plain references."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.teams.cyrus import TABLES as CYRUS_TABLES
from soccermdp.domain.teams.formation_table import FormationTable
from soccermdp.domain.teams.helios import (
    _MIRROR,
    ROLE_SETS,
    TABLE,
    course_margin,
    formation_positions,
    holder_choice,
    make_helios,
    roll_times,
)
from tests.domain.skills.kinematic import perception

KICKS = PRESETS["spl2009"].decision.kicks
FIELD = PRESETS["spl2009"].field


def test_table_reproduces_every_sample() -> None:
    for k, (u, v) in enumerate(TABLE.balls.tolist()):
        assert np.allclose(TABLE.interpolate((u, v)), TABLE.positions[k], atol=1e-12)


def test_table_is_mirror_symmetric_at_the_samples() -> None:
    for u, v in TABLE.balls.tolist():
        a = TABLE.interpolate((u, v))
        b = TABLE.interpolate((u, -v))
        mirrored = np.array([[b[_MIRROR[r], 0], -b[_MIRROR[r], 1]] for r in range(TABLE.roles)])
        assert np.allclose(a, mirrored, atol=1e-12)


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(-2.0, 2.0), min_size=6, max_size=6),
    st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0)),
)
def test_interpolation_is_exact_for_a_linear_formation(coef: list[float], ball: tuple[float, float]) -> None:
    """Barycentric interpolation reproduces any affine map of the ball (a plain reference)."""
    a = np.array([[coef[0], coef[1]], [coef[2], coef[3]]])
    c = np.array([coef[4], coef[5]])
    table = FormationTable(TABLE.balls, np.stack([TABLE.balls @ a.T + c, TABLE.balls @ a.T - c], axis=1))
    got = table.interpolate(ball)
    want = np.array(ball) @ a.T + c
    assert np.allclose(got[0], want, atol=1e-9)
    assert np.allclose(got[1], want - 2 * c, atol=1e-9)


@settings(max_examples=200, deadline=None)
@given(st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0)))
def test_weights_are_the_barycentric_coordinates_of_the_containing_triangle(
    ball: tuple[float, float],
) -> None:
    idx, w = TABLE.weights(ball)
    corners = TABLE.balls[idx]
    # solve [corners^T; 1 1 1] w = [ball; 1] by hand (Cramer's rule)
    (x1, y1), (x2, y2), (x3, y3) = corners.tolist()
    det = (y2 - y3) * (x1 - x3) + (x3 - x2) * (y1 - y3)
    w1 = ((y2 - y3) * (ball[0] - x3) + (x3 - x2) * (ball[1] - y3)) / det
    w2 = ((y3 - y1) * (ball[0] - x3) + (x1 - x3) * (ball[1] - y3)) / det
    ref = np.array([w1, w2, 1 - w1 - w2])
    assert np.all(ref >= -1e-9)  # the triangle contains the ball
    assert np.allclose(w, ref, atol=1e-9)


def test_formation_positions_scale_to_the_field_and_take_the_role_set() -> None:
    for name in ("spl2009", "spl2023"):
        field = PRESETS[name].field
        for n in (1, 2, 4, 6):
            pts = formation_positions(field, Point(0.0, 0.0), n)
            assert len(pts) == n
            cols = ROLE_SETS[n]
            for p, col in zip(pts, cols, strict=True):
                u, v = TABLE.interpolate((0.0, 0.0))[col]
                assert math.isclose(p.x, u * field.half_length)
                assert math.isclose(p.y, v * field.half_width)
    # the formation moves up with the ball
    back = formation_positions(FIELD, Point(-2.0, 0.0), 4)
    up = formation_positions(FIELD, Point(2.0, 0.0), 4)
    assert all(b.x < u.x for b, u in zip(back, up, strict=True))


def ref_roll_time(distance: float, s: float, decel: float = 0.5, dt: float = 1e-4) -> float:
    """Time for a ball kicked to roll ``distance`` to pass ``s``, by stepping its speed (each step exact)."""
    v, x, t = math.sqrt(2 * decel * distance), 0.0, 0.0
    while x < s - 1e-12 and v > 0.0:
        h = min(dt, v / decel)
        x += v * h - 0.5 * decel * h * h
        v -= decel * h
        t += h
    return t


@pytest.mark.parametrize(("distance", "s"), [(3.0, 0.0), (3.0, 1.0), (3.0, 2.9), (0.75, 0.5), (1.5, 1.5)])
def test_roll_times_match_a_stepped_roll(distance: float, s: float) -> None:
    got = float(roll_times(distance, np.array([s]), 0.5)[0])
    assert abs(got - ref_roll_time(distance, s)) < 2e-3 * max(1.0, got)


@settings(max_examples=100, deadline=None)
@given(
    st.tuples(st.floats(-2.0, 2.0), st.floats(-1.5, 1.5)),
    st.tuples(st.floats(-2.5, 2.5), st.floats(-1.8, 1.8)),
    st.lists(st.tuples(st.floats(-3.0, 3.0), st.floats(-2.0, 2.0)), min_size=1, max_size=4),
)
def test_course_margin_is_the_worst_race_along_the_path(
    ball: tuple[float, float], target: tuple[float, float], opps: list[tuple[float, float]]
) -> None:
    length = math.dist(ball, target)
    distance = max(length, 0.3)
    speed, decel, step = 0.2, 0.5, 0.1
    o = np.array(opps)
    controls = np.full(len(opps), 0.16)
    got = course_margin(Point(*ball), Point(*target), distance, o, controls, speed, decel, step)
    n = max(2, math.ceil(length / step) + 1)
    worst = math.inf
    for i in range(n):
        s = length * i / (n - 1)
        px = ball[0] + (target[0] - ball[0]) * (s / length if length > 0 else 0.0)
        py = ball[1] + (target[1] - ball[1]) * (s / length if length > 0 else 0.0)
        v0 = math.sqrt(2 * decel * distance)
        t_ball = (v0 - math.sqrt(max(v0 * v0 - 2 * decel * min(s, distance), 0.0))) / decel
        for ox, oy in opps:
            t_opp = max(math.dist((px, py), (ox, oy)) - 0.16, 0.0) / speed
            worst = min(worst, t_opp - t_ball)
    assert math.isclose(got, worst, abs_tol=1e-6)  # sqrt near the stop amplifies rounding


def test_shoots_on_an_open_course_and_not_through_a_wall() -> None:
    ball = Point(1.5, 0.0)
    mates = np.zeros((0, 2))
    keeper = np.array([[2.8, 0.0]])
    c = holder_choice(FIELD, ball, mates, keeper, np.array([0.25]), KICKS, 0.2, 0.5)
    assert c.mode == "shoot"
    assert c.score > 0.0  # every opponent arrives after the ball
    # the chosen course is the one with the largest margin among the 25 targets
    best = max(
        course_margin(ball, Point(3.0, y), 3.0, keeper, np.array([0.25]), 0.2, 0.5, 0.1)
        for y in np.linspace(-0.7 + 0.145, 0.7 - 0.145, 25).tolist()
    )
    assert math.isclose(c.score, best)
    wall = np.array([[2.2, y] for y in (-0.6, -0.3, 0.0, 0.3, 0.6)])
    c = holder_choice(FIELD, ball, mates, wall, np.full(5, 0.16), KICKS, 0.2, 0.5)
    assert c.mode != "shoot"


def test_passes_forward_to_a_free_teammate_when_the_shot_is_out_of_reach() -> None:
    ball = Point(-2.0, 0.0)
    mates = np.array([[0.0, 1.0]])
    opps = np.array([[-1.0, -1.2], [2.7, 0.0]])
    c = holder_choice(FIELD, ball, mates, opps, np.array([0.16, 0.25]), KICKS, 0.2, 0.5)
    assert c.mode == "pass"
    end = Point(ball.x + c.distance * math.cos(c.direction), ball.y + c.distance * math.sin(c.direction))
    assert end.distance_to(Point(0.0, 1.0)) <= 0.5 + 1e-9


def test_players_without_the_ball_take_their_formation_slots() -> None:
    preset = PRESETS["spl2023"]
    field = preset.field
    ball = Point(1.0, 0.5)
    own = {n: Pose(-1.0 + 0.3 * n, -2.0 + 0.5 * n) for n in range(2, 8)}
    own[1] = Pose(-4.3, 0.0)
    own[2] = Pose(0.9, 0.5)  # the ball holder
    for n in range(3, 8):
        brain = make_helios(n, preset, np.random.default_rng(0))
        mates = [(m, p) for m, p in own.items() if m != n]
        _, ann = brain.think(perception(own[n], ball, mates, [(1, Pose(4.3, 0.0, math.pi))], number=n))
        spots = formation_positions(field, ball, 5)
        assert ann.positioning_target == spots[n - 3]


def reference_linspace(length: float, n: int) -> np.ndarray:
    """``np.linspace(0.0, length, n)`` for n >= 2 by numpy's own steps: what the compiled
    course margin computes per point (helios' ``_linspace`` until session 8 of issue 16)."""
    div = n - 1
    step = length / div
    y = np.arange(n, dtype=np.float64)
    if step == 0.0:  # numpy's branch for a zero step
        y /= div
        y *= length
    else:
        y *= step
    y += 0.0
    y[-1] = length
    return y


def reference_course_margin(
    ball: Point, target: Point, distance: float, opponents: np.ndarray, controls: np.ndarray,
    speed: float, deceleration: float, step: float,
) -> float:
    """The numpy course margin the compiled one replaced (issue 16, session 8), kept as its reference."""
    if opponents.shape[0] == 0:
        return math.inf
    length = math.hypot(target.x - ball.x, target.y - ball.y)
    n = max(2, math.ceil(length / step) + 1)
    s = reference_linspace(length, n)
    ux, uy = (target.x - ball.x) / max(length, 1e-9), (target.y - ball.y) / max(length, 1e-9)
    px, py = ball.x + s * ux, ball.y + s * uy
    t_ball = roll_times(distance, s, deceleration)
    d = np.hypot(px[None, :] - opponents[:, 0][:, None], py[None, :] - opponents[:, 1][:, None])
    t_opp = np.maximum(d - controls[:, None], 0.0) / speed
    return float(np.minimum.reduce(t_opp - t_ball[None, :], axis=None))


@settings(max_examples=300, deadline=None)
@given(st.floats(0.0, 20.0) | st.sampled_from([0.0, 5e-324, 1e-300, 1e-9]), st.integers(2, 250))
def test_course_points_are_numpys_linspace_bit_for_bit(length: float, n: int) -> None:
    assert reference_linspace(length, n).tobytes() == np.linspace(0.0, length, n).tobytes()


_coord = st.floats(-5.0, 5.0, allow_nan=False, allow_infinity=False)


@settings(max_examples=1500, deadline=None)
@given(
    st.tuples(_coord, _coord),
    st.tuples(_coord, _coord) | st.just((0.25, -0.5)),
    st.floats(0.0, 6.0) | st.sampled_from([0.0, 0.75, 1.5, 3.0]),
    st.lists(st.tuples(_coord, _coord, st.floats(0.0, 0.4)), min_size=1, max_size=8),
    st.sampled_from([0.1, 0.05, 0.37]),
    st.sampled_from([0.2, 0.31]),
)
def test_compiled_course_margin_is_the_numpy_one_bit_for_bit(
    ball: tuple[float, float], target: tuple[float, float], distance: float,
    opps: list[tuple[float, float, float]], step: float, speed: float,
) -> None:
    o = np.array([(x, y) for x, y, _ in opps], dtype=np.float64)
    controls = np.array([c for _, _, c in opps], dtype=np.float64)
    b, t = Point(*ball), Point(*target)
    for tt in (t, b):  # a course of length 0 too
        got = course_margin(b, tt, distance, o, controls, speed, 0.5, step)
        want = reference_course_margin(b, tt, distance, o, controls, speed, 0.5, step)
        assert np.float64(got).tobytes() == np.float64(want).tobytes()


def test_compiled_course_margin_on_recorded_courses() -> None:
    """Courses as a 7 v 7 holder rates them: the same margins, bit for bit."""
    rng = np.random.default_rng(16)
    field = PRESETS["spl2023"].field
    for _ in range(3000):
        n_opp = int(rng.integers(1, 8))
        hx, hy = field.half_length, field.half_width
        o = rng.uniform((-hx, -hy), (hx, hy), (n_opp, 2))
        controls = rng.choice([0.16, 0.25], n_opp)
        b = Point(*rng.uniform((-4.5, -3.0), (4.5, 3.0)).tolist())
        t = Point(*rng.uniform((-4.5, -3.0), (4.5, 3.0)).tolist())
        d = float(rng.choice([0.75, 1.5, 3.0, 4.5]))
        got = course_margin(b, t, d, o, controls, 0.2, 0.5, 0.1)
        want = reference_course_margin(b, t, d, o, controls, 0.2, 0.5, 0.1)
        assert np.float64(got).tobytes() == np.float64(want).tobytes()


def reference_weights(table: FormationTable, ball: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """FormationTable.weights in numpy, as it was until session 8 of issue 16: its reference."""
    q = np.clip(np.array(ball, dtype=np.float64), table._lo, table._hi)
    tri = table.triangulation
    s = int(tri.find_simplex(q[None, :])[0])
    if s < 0:
        k = int(np.argmin(np.sum((table.balls - q) ** 2, axis=1)))
        return np.array([k, k, k]), np.array([1.0, 0.0, 0.0])
    t = tri.transform[s]
    bary = t[:2] @ (q - t[2])
    w = np.array([bary[0], bary[1], 1.0 - bary.sum()])
    return tri.simplices[s], np.clip(w, 0.0, 1.0) / np.clip(w, 0.0, 1.0).sum()


def reference_interpolate(table: FormationTable, ball: tuple[float, float]) -> np.ndarray:
    idx, w = reference_weights(table, ball)
    out: np.ndarray = np.tensordot(w, table.positions[idx], axes=1)
    return out


@pytest.mark.parametrize("name", ["helios", *CYRUS_TABLES])
def test_formation_interpolation_is_the_numpy_one_bit_for_bit(name: str) -> None:
    """The compiled triangle scan (issue 16, session 11) and the Python-float arithmetic
    (session 8) give scipy's triangle and numpy's weights bit for bit: random balls, the
    samples, every edge's midpoint (shared by two triangles: scipy's tie) and centroid,
    points a hair off an edge on either side, outside the box, and NaN."""
    table = TABLE if name == "helios" else CYRUS_TABLES[name]
    assert table._fast  # the scan is in use on the tables the teams play with
    rng = np.random.default_rng(16)
    balls = rng.uniform(-1.4, 1.4, (20000, 2)).tolist()
    balls += table.balls.tolist()  # the samples themselves
    simplices = table.triangulation.simplices
    for a, b, c in simplices.tolist():  # edge midpoints and centroids
        pa, pb, pc = table.balls[a], table.balls[b], table.balls[c]
        mid = (pa + pb) / 2
        off = np.array([-(pb - pa)[1], (pb - pa)[0]])  # across the edge
        balls += [mid.tolist(), ((pb + pc) / 2).tolist(), ((pa + pb + pc) / 3).tolist()]
        balls += [(mid + k * off).tolist() for k in (1e-12, -1e-12, 1e-9, -1e-9, 1e-7, -1e-7)]
    balls += [(1.0, 1.0), (-1.0, -1.0), (0.0, 0.0), (-0.0, 0.0), (5.0, -5.0), (1e-300, -1e-300)]
    balls += [(math.nan, 0.0), (0.0, math.nan)]
    for u, v in balls:
        idx, w = table.weights((u, v))
        ridx, rw = reference_weights(table, (u, v))
        assert idx.tolist() == ridx.tolist()
        assert w.tobytes() == rw.tobytes()
        got, want = table.interpolate((u, v)), reference_interpolate(table, (u, v))
        assert (got.shape, got.dtype) == (want.shape, want.dtype)
        assert got.tobytes() == want.tobytes()


def test_a_table_with_a_skinny_triangle_asks_scipy_every_time() -> None:
    """A barycentric margin is only a distance margin when no triangle is much flatter than
    another: a sliver (height 1e-6 of the others') turns the compiled scan off, and the
    weights stay scipy's and numpy's."""
    balls = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0], [0.5, 1e-6]])
    table = FormationTable(balls, np.stack([balls, -balls], axis=1))
    assert not table._fast
    for u, v in np.random.default_rng(3).uniform(0.0, 1.0, (500, 2)).tolist():
        idx, w = table.weights((u, v))
        ridx, rw = reference_weights(table, (u, v))
        assert (idx.tolist(), w.tobytes()) == (ridx.tolist(), rw.tobytes())
