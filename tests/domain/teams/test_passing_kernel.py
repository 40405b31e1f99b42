"""The compiled path_free against the numpy version it replaced (issue 16, session 8), bit for bit."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.teams.passing import BLOCK_BASE, SOFTNESS, SPEED_RATIO, FloatArray, path_free


def reference_path_free(bx: float, by: float, ends: FloatArray, opponents: FloatArray) -> FloatArray:
    """passing.path_free as numpy computed it until session 8 of issue 16."""
    if opponents.shape[0] == 0:
        return np.ones(ends.shape[0])
    vx = ends[:, 0] - bx
    vy = ends[:, 1] - by
    length = np.sqrt(vx * vx + vy * vy)
    safe = np.where(length > 0.0, length, 1.0)
    ux, uy = vx / safe, vy / safe
    ox = opponents[:, 0][None, :] - bx
    oy = opponents[:, 1][None, :] - by
    s = np.clip(ox * ux[:, None] + oy * uy[:, None], 0.0, length[:, None])
    ex = ox - s * ux[:, None]
    ey = oy - s * uy[:, None]
    d = np.sqrt(ex * ex + ey * ey)
    x = (d - (BLOCK_BASE + SPEED_RATIO * s)) / SOFTNESS
    p = 1.0 / (1.0 + np.exp(-np.clip(x, -50.0, 50.0)))
    out: FloatArray = np.prod(p, axis=1)
    return out


def _same(a: FloatArray, b: FloatArray) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


_c = st.floats(-6.0, 6.0) | st.sampled_from([0.0, 0.5, -1.25, 3.0])


@settings(max_examples=1500, deadline=None)
@given(
    st.tuples(_c, _c),
    st.lists(st.tuples(_c, _c), min_size=0, max_size=12),
    st.lists(st.tuples(_c, _c), min_size=0, max_size=8),
)
def test_path_free_is_the_numpy_one_bit_for_bit(
    ball: tuple[float, float], ends: list[tuple[float, float]], opps: list[tuple[float, float]]
) -> None:
    e = np.array([*ends, ball], dtype=np.float64).reshape(-1, 2)  # a roll of length 0 too
    o = np.array(opps + ([ball] if opps else []), dtype=np.float64).reshape(-1, 2)  # one on the ball
    assert _same(path_free(ball[0], ball[1], e, o), reference_path_free(ball[0], ball[1], e, o))


def test_path_free_on_random_scenes_and_strided_inputs() -> None:
    rng = np.random.default_rng(16)
    for _ in range(2000):
        e = rng.uniform(-5.0, 5.0, (int(rng.integers(1, 60)), 2))
        o = rng.uniform(-5.0, 5.0, (int(rng.integers(0, 8)), 2))
        bx, by = rng.uniform(-5.0, 5.0, 2).tolist()
        assert _same(path_free(bx, by, e, o), reference_path_free(bx, by, e, o))
    wide = rng.uniform(-5.0, 5.0, (30, 4))
    e, o = wide[:, 1:3], wide[::3, :2]  # views, not contiguous
    assert _same(path_free(0.5, -0.25, e, o), reference_path_free(0.5, -0.25, e, o))
