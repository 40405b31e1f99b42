"""KickCandidates: the lazy sequence of evaluated kicks an annotation carries."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import Annotation, KickCandidate, KickCandidates

finite = st.floats(-10.0, 10.0, allow_nan=False)


@given(st.lists(st.tuples(finite, finite, finite), max_size=30))
def test_reads_as_the_tuple_of_candidates(rows: list[tuple[float, float, float]]) -> None:
    xy = np.array([(x, y) for x, y, _ in rows]).reshape(-1, 2)
    q = np.array([v for _, _, v in rows])
    lazy = KickCandidates(xy, q)
    plain = tuple(KickCandidate(Point(x, y), v) for x, y, v in rows)
    assert len(lazy) == len(plain)
    assert tuple(lazy) == plain
    assert lazy == plain
    assert plain == lazy
    assert bool(lazy) is bool(plain)
    assert lazy.rows() == [[x, y, v] for x, y, v in rows]
    for i in range(-len(plain), len(plain)):
        assert lazy[i] == plain[i]
    assert lazy[1:3] == plain[1:3]
    assert Annotation("K", lazy) == Annotation("K", plain)
    if plain:
        assert hash(lazy) == hash(plain)


def test_is_a_read_only_copy() -> None:
    xy = np.array([[1.0, 2.0]])
    q = np.array([0.5])
    lazy = KickCandidates(xy, q)
    xy[0, 0] = 9.0
    q[0] = -1.0
    assert lazy[0] == KickCandidate(Point(1.0, 2.0), 0.5)
    assert lazy != (KickCandidate(Point(1.0, 2.0), 0.25),)


def test_refuses_mismatched_arrays() -> None:
    with pytest.raises(ValueError, match="2 targets but 1 values"):
        KickCandidates(np.zeros((2, 2)), np.zeros(1))
