"""The ball-control grid: centres, reach spans and goal reach against brute force."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import DecisionParams, FieldSpec
from soccermdp.domain.grid import Grid, grid_for
from soccermdp.domain.kernels import GridArrays
from soccermdp.errors import InputError
from tests import strategies as strat
from tests.domain import reference as ref


def span_reach(g: Grid, i: int, j: int) -> set[tuple[int, int]]:
    """The cells reachable from (i, j) according to the grid's spans (cells (i + di, j + dj), |dj| <= w)."""
    out: set[tuple[int, int]] = set()
    for di, w in zip(g.span_di.tolist(), g.span_w.tolist(), strict=True):
        for dj in range(-w, w + 1):
            a, b = i + di, j + dj
            if (di, dj) != (0, 0) and 0 <= a < g.nx and 0 <= b < g.ny:
                out.add((a, b))
    return out


def check_against_reference(f: strat.FieldCase, cell: float, kicks: tuple[float, ...]) -> None:
    g = grid_for(strat.field_spec(f), DecisionParams(cell=cell, kicks=kicks))
    rg = ref.make_grid(strat.ref_field(f), cell)
    r_max = max(kicks)
    assert (g.nx, g.ny) == (rg.nx, rg.ny)
    assert g.dx == pytest.approx(f.length / g.nx, abs=1e-15)
    assert g.dy == pytest.approx(f.width / g.ny, abs=1e-15)
    np.testing.assert_allclose(g.xs, rg.xs, rtol=0, atol=1e-12)
    np.testing.assert_allclose(g.ys, rg.ys, rtol=0, atol=1e-12)
    for i, j in rg.cells:
        assert span_reach(g, i, j) == ref.reach_set(rg, r_max, i, j), (i, j)
    gf, ga = ref.goal_reach(rg, r_max)
    np.testing.assert_array_equal(g.goal_for, gf)
    np.testing.assert_array_equal(g.goal_against, ga)


@pytest.mark.parametrize(
    ("f", "cell", "kicks"),
    [
        (strat.FieldCase(6.0, 4.0, 1.4), 0.5, (0.75, 1.5, 2.25, 3.0)),
        (strat.FieldCase(6.0, 4.0, 1.4), 0.37, (0.75, 1.5, 2.25, 3.0)),  # 16 x 11, non-square cells
        (strat.FieldCase(6.0, 4.0, 1.4), 0.37, (0.4,)),  # reaches only the 8 neighbours
        (strat.FieldCase(9.0, 6.0, 1.5), 0.6, (1.125, 2.25, 4.5)),
        (strat.FieldCase(3.0, 2.0, 0.8), 0.7, (10.0,)),  # the disk covers the whole grid
        (strat.FieldCase(4.5, 3.0, 1.0), 0.1, (0.3,)),  # centres with rounding (see below)
    ],
)
def test_fixed_grids_equal_brute_force(f: strat.FieldCase, cell: float, kicks: tuple[float, ...]) -> None:
    check_against_reference(f, cell, kicks)


@settings(max_examples=40, deadline=None)
@given(strat.configs())
def test_random_grids_equal_brute_force(cfg: tuple[strat.FieldCase, strat.ParamsCase]) -> None:
    f, p = cfg
    check_against_reference(f, p.cell, p.kicks)


@settings(max_examples=25, deadline=None)
@given(strat.field_and_cell(), st.integers(1, 6), st.integers(0, 6))
def test_kick_exactly_as_long_as_a_centre_distance(fc: tuple[strat.FieldCase, float], a: int, b: int) -> None:
    """r_max equal to a centre-to-centre distance: that cell is in reach despite rounding."""
    f, cell = fc
    nx, ny = strat.grid_shape(f, cell)
    r = math.hypot(a * f.length / nx, b * f.width / ny)
    check_against_reference(f, cell, (r,))
    g = grid_for(strat.field_spec(f), DecisionParams(cell=cell, kicks=(r,)))
    if a < nx and b < ny:
        assert (a, b) in span_reach(g, 0, 0)


def test_tolerance_keeps_rounded_centres_in_reach() -> None:
    """45 cells of 0.1 m: centres 3 cells apart are 0.30000000000000027 m apart in floating point."""
    g = grid_for(FieldSpec(4.5, 3.0, 1.0), DecisionParams(cell=0.1, kicks=(0.3,)))
    assert float(g.xs[3] - g.xs[0]) > 0.3  # the case the tolerance is for
    assert {(3, 0), (0, 3), (2, 2)} <= span_reach(g, 0, 0)
    assert (3, 1) not in span_reach(g, 0, 0)  # 0.316 m: out of reach


@settings(max_examples=30, deadline=None)
@given(strat.configs())
def test_goal_columns_bounds(cfg: tuple[strat.FieldCase, strat.ParamsCase]) -> None:
    """imax_hi / imin_lo: the columns beyond them reach the goal from every cell; the next one does not."""
    f, p = cfg
    g = grid_for(strat.field_spec(f), strat.decision_params(p))
    assert g.goal_for[g.imax_hi :].all()
    if g.imax_hi > 0:
        assert not g.goal_for[g.imax_hi - 1].all()
    assert g.goal_against[: g.imin_lo].all()
    if g.imin_lo < g.nx:
        assert not g.goal_against[g.imin_lo].all()


def test_grid_is_cached_per_configuration() -> None:
    a = grid_for(FieldSpec(6.0, 4.0, 1.4), DecisionParams())
    b = grid_for(FieldSpec(6.0, 4.0, 1.4), DecisionParams(gamma=0.5, angles=8))
    assert a is b  # same field, cell and reach: same grid (what warm starts rely on)
    assert grid_for(FieldSpec(6.0, 4.0, 1.4), DecisionParams(cell=0.25)) is not a


@pytest.mark.parametrize(
    ("f", "params", "key"),
    [
        (FieldSpec(6.0, 4.0, 1.4), DecisionParams(cell=4.0), "cell"),  # 2 x 1 cells
        (FieldSpec(6.0, 4.0, 1.4), DecisionParams(cell=0.005), "cell"),  # 960 000 cells
        (FieldSpec(6.0, 4.0, 1.4), DecisionParams(kicks=(0.2, 0.4)), "kicks"),  # 0.5 m to the next cell
    ],
)
def test_unusable_grids_are_refused(f: FieldSpec, params: DecisionParams, key: str) -> None:
    with pytest.raises(InputError) as exc:
        grid_for(f, params)
    assert exc.value.key == key


def test_kick_reaching_exactly_the_next_cell_is_accepted() -> None:
    g = grid_for(FieldSpec(6.0, 4.0, 1.4), DecisionParams(kicks=(0.5,)))
    assert span_reach(g, 5, 3) == {(4, 3), (6, 3), (5, 2), (5, 4)}


def test_tiny_cell_is_an_input_error() -> None:
    with pytest.raises(InputError) as exc:
        grid_for(FieldSpec(6.0, 4.0, 1.4), DecisionParams(cell=1e-320))
    assert exc.value.key == "cell"


def test_huge_kick_reaches_every_cell() -> None:
    g = grid_for(FieldSpec(6.0, 4.0, 1.4), DecisionParams(kicks=(1e200,)))
    everything = {(i, j) for i in range(g.nx) for j in range(g.ny)} - {(0, 0)}
    assert span_reach(g, 0, 0) == everything


@settings(max_examples=25, deadline=None)
@given(strat.configs())
def test_the_kernels_bundle_is_the_grid(cfg: tuple[strat.FieldCase, strat.ParamsCase]) -> None:
    """``Grid.arrays`` names, as a :class:`GridArrays`, the grid's own arrays (the same objects,
    read-only) and numbers, and the half sizes of its field."""
    f, p = cfg
    field = strat.field_spec(f)
    g = grid_for(field, strat.decision_params(p))
    b = GridArrays(*g.arrays)
    assert type(g.arrays) is tuple  # packed: numba types a named tuple ~2 us slower a call
    for name in ("xs", "ys", "goal_for", "goal_against", "span_di", "span_w"):
        assert getattr(b, name) is getattr(g, name), name
        assert not getattr(b, name).flags.writeable, name
    assert (b.x0, b.y0, b.dx, b.dy) == (g.xs[0], g.ys[0], g.dx, g.dy)
    assert (b.imax_hi, b.imin_lo) == (g.imax_hi, g.imin_lo)
    assert (b.half_length, b.half_width, b.half_goal) == (f.length / 2, f.width / 2, f.goal_width / 2)
    assert grid_for(field, strat.decision_params(p)).arrays is g.arrays  # built once, with the grid
