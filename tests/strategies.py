"""Shared Hypothesis strategies: fields, decision parameters, robots, situations.

Grids stay small (at most 16 x 12 cells) so that the brute-force reference of
``tests/domain/reference.py`` keeps the property tests fast.  A drawn
situation is plain data (:class:`Case`); :func:`to_json`, :func:`to_situation`
and :func:`to_reference` turn it into the ``decide`` JSON input, the typed
domain object and the reference's arguments.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from hypothesis import assume
from hypothesis import strategies as st

from soccermdp.domain.config import DecisionParams, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.mdp import BallControlValue
from soccermdp.domain.situation import RobotState, Situation
from tests.domain import reference as ref

#: MODEL.md's example situation with only the required keys (the preset gives the rest).
MINIMAL_SITUATION: dict[str, Any] = {
    "ball": [0.3, -0.2],
    "own": [
        {"id": 1, "pose": [-2.8, 0.0, 0.0], "goalie": True},
        {"id": 2, "pose": [0.0, 0.0, 0.0]},
        {"id": 3, "pose": [-1.0, 1.0, 0.0]},
    ],
    "opp": [
        {"id": 1, "pose": [2.8, 0.0, 3.14159], "goalie": True},
        {"id": 2, "pose": [1.0, -0.5, 3.14159]},
        {"id": 3, "pose": [1.5, 1.0, 3.14159]},
    ],
}

MAX_NX = 16
MAX_NY = 12
#: Nominal robot speed of the ``spl2009`` preset, the default for a field given as an object.
DEFAULT_SPEED = 0.2


@dataclass(frozen=True)
class FieldCase:
    length: float
    width: float
    goal_width: float


@dataclass(frozen=True)
class ParamsCase:
    cell: float
    gamma: float
    kicks: tuple[float, ...]
    angles: int
    min_reach: float = 0.0


@dataclass(frozen=True)
class RobotCase:
    id: int
    x: float
    y: float
    theta: float = 0.0
    goalie: bool = False
    penalised: bool = False
    speed: float | None = None


@dataclass(frozen=True)
class Case:
    field: FieldCase
    params: ParamsCase
    ball: tuple[float, float]
    own: tuple[RobotCase, ...]
    opp: tuple[RobotCase, ...]


# ------------------------------------------------------------------ conversions


def grid_shape(f: FieldCase, cell: float) -> tuple[int, int]:
    return round(f.length / cell), round(f.width / cell)


def field_spec(f: FieldCase) -> FieldSpec:
    return FieldSpec(f.length, f.width, f.goal_width)


def decision_params(p: ParamsCase) -> DecisionParams:
    return DecisionParams(p.cell, p.gamma, p.kicks, p.angles, p.min_reach)


def robot_state(r: RobotCase) -> RobotState:
    return RobotState(r.id, Pose(r.x, r.y, r.theta), r.goalie, r.penalised, r.speed)


def to_situation(c: Case) -> Situation:
    return Situation(
        field_spec(c.field),
        decision_params(c.params),
        Point(*c.ball),
        tuple(robot_state(r) for r in c.own),
        tuple(robot_state(r) for r in c.opp),
        DEFAULT_SPEED,
    )


def robot_json(r: RobotCase) -> dict[str, Any]:
    out: dict[str, Any] = {"id": r.id, "pose": [r.x, r.y, r.theta]}
    if r.goalie:
        out["goalie"] = True
    if r.penalised:
        out["penalised"] = True
    if r.speed is not None:
        out["speed"] = r.speed
    return out


def to_json(c: Case) -> dict[str, Any]:
    """The ``decide`` input of MODEL.md for this case (the field as an object)."""
    return {
        "field": {"length": c.field.length, "width": c.field.width, "goal_width": c.field.goal_width},
        "cell": c.params.cell,
        "gamma": c.params.gamma,
        "kicks": list(c.params.kicks),
        "angles": c.params.angles,
        "min_reach": c.params.min_reach,
        "ball": list(c.ball),
        "own": [robot_json(r) for r in c.own],
        "opp": [robot_json(r) for r in c.opp],
    }


def ref_field(f: FieldCase) -> ref.Field:
    return ref.Field(f.length, f.width, f.goal_width)


def ref_robots(robots: tuple[RobotCase, ...]) -> list[ref.Robot]:
    return [ref.Robot(r.id, r.x, r.y, r.goalie, r.penalised, r.speed) for r in robots]


def to_reference(c: Case, value: ref.Value | None = None) -> ref.Decision:
    """The reference's decision for this case (everything but the positioning choice)."""
    p = c.params
    return ref.decide(
        ref_field(c.field),
        p.cell,
        p.gamma,
        p.kicks,
        p.angles,
        p.min_reach,
        c.ball,
        ref_robots(c.own),
        ref_robots(c.opp),
        DEFAULT_SPEED,
        value,
    )


def ref_value(v: BallControlValue) -> ref.Value:
    """The solver's value as the reference's: what is computed *from* V is checked on the same V.

    The solver and the reference's value iteration each stop within their stopping error
    of the fixed point, by different routes (tests/domain/test_mdp_exact.py checks that);
    kick and positioning values are checked to rounding on one shared V.
    """
    return ref.Value(np.array(v.own), np.array(v.opp), v.iterations, v.residual)


def on_field_xy(robots: tuple[RobotCase, ...]) -> list[tuple[float, float]]:
    return [(r.x, r.y) for r in robots if not r.penalised]


# ------------------------------------------------------------------- strategies


@st.composite
def field_and_cell(draw: st.DrawFn, max_nx: int = MAX_NX, max_ny: int = MAX_NY) -> tuple[FieldCase, float]:
    """A field and a cell size giving an nx x ny grid (2..max_nx, 2..max_ny), cells rarely square.

    L = cell (nx + u): the rounding of L / cell is never a half (|u| <= 0.4).
    """
    cell = draw(st.floats(0.2, 1.0))
    nx = draw(st.integers(min(5, max_nx), max_nx) | st.integers(2, max_nx))
    ny = draw(st.integers(min(4, max_ny), max_ny) | st.integers(2, max_ny))
    ux = draw(st.sampled_from([0.0, 0.25, -0.3]) | st.floats(-0.4, 0.4))
    uy = draw(st.sampled_from([0.0, 0.2, -0.35]) | st.floats(-0.4, 0.4))
    length = cell * (nx + ux)
    width = cell * (ny + uy)
    goal = width * draw(st.floats(0.1, 0.9))
    f = FieldCase(length, width, goal)
    assume(grid_shape(f, cell) == (nx, ny))
    return f, cell


@st.composite
def kick_sets(draw: st.DrawFn, dx: float, dy: float) -> tuple[float, ...]:
    """1..4 distinct kick distances; the longest reaches beyond the neighbouring cell."""
    far = max(dx, dy) * draw(st.floats(1.05, 4.0))
    n_more = draw(st.integers(0, 3))
    more = [far * draw(st.floats(0.15, 0.95)) for _ in range(n_more)]
    kicks = sorted({round(k, 12) for k in [far, *more]})
    if draw(st.booleans()):
        return tuple(kicks)
    return tuple(draw(st.permutations(kicks)))


@st.composite
def configs(
    draw: st.DrawFn, max_nx: int = MAX_NX, max_ny: int = MAX_NY, even_angles: bool = False
) -> tuple[FieldCase, ParamsCase]:
    """A field and decision parameters with a small grid."""
    f, cell = draw(field_and_cell(max_nx, max_ny))
    nx, ny = grid_shape(f, cell)
    kicks = draw(kick_sets(f.length / nx, f.width / ny))
    angles = draw(st.sampled_from([4, 8, 12, 16, 24]) | st.integers(1, 24))
    if even_angles and angles % 2:
        angles += 1
    gamma = draw(st.sampled_from([0.9, 0.5]) | st.floats(0.5, 0.95))
    min_reach = draw(st.sampled_from([0.0, 0.0, 0.3]) | st.floats(0.0, 1.0))
    return f, ParamsCase(cell, gamma, kicks, angles, min_reach)


def coordinate(lo: float, hi: float) -> st.SearchStrategy[float]:
    """A coordinate in [lo, hi] at nanometre resolution.

    Finer is meaningless on a soccer field, and it keeps Hypothesis away from
    distances below ~1e-154 m, whose squares underflow (a known, separately
    tested deviation of ``kernels.nearest``).
    """
    return st.floats(lo, hi).map(lambda v: min(max(round(v, 9), lo), hi))


def points(f: FieldCase, margin: float = 0.0) -> st.SearchStrategy[tuple[float, float]]:
    """Points of the field grown by ``margin`` (negative: strictly inside)."""
    hx, hy = f.length / 2 + margin, f.width / 2 + margin
    return st.tuples(coordinate(-hx, hx), coordinate(-hy, hy))


@st.composite
def teams(
    draw: st.DrawFn,
    f: FieldCase,
    min_size: int = 1,
    max_size: int = 4,
    penalised: bool = True,
    goalie: bool = True,
    speeds: bool = True,
    margin: float = 0.3,
) -> tuple[RobotCase, ...]:
    """A team: distinct ids, at most one goalie, some robots penalised, some with a speed."""
    n = draw(st.integers(min_size, max_size))
    ids = draw(st.lists(st.integers(0, 99), min_size=n, max_size=n, unique=True))
    goalie_at = draw(st.none() | st.integers(0, n - 1)) if goalie else None
    out: list[RobotCase] = []
    for k, rid in enumerate(ids):
        x, y = draw(points(f, margin))
        out.append(
            RobotCase(
                rid,
                x,
                y,
                draw(st.floats(-math.pi, math.pi)),
                goalie=k == goalie_at,
                penalised=penalised and draw(st.integers(0, 9)) == 0,
                speed=draw(st.none() | st.floats(0.05, 1.0)) if speeds else None,
            )
        )
    return tuple(out)


@st.composite
def situations(
    draw: st.DrawFn,
    max_nx: int = MAX_NX,
    max_ny: int = MAX_NY,
    even_angles: bool = False,
    penalised: bool = True,
    min_own: int = 1,
    max_own: int = 4,
) -> Case:
    """A whole situation; the ball strictly inside the field (clamping has its own tests)."""
    f, p = draw(configs(max_nx, max_ny, even_angles))
    ball = draw(points(f, -1e-3))
    own = draw(teams(f, min_own, max_own, penalised))
    opp = draw(teams(f, 1, 4, penalised))
    return Case(f, p, ball, own, opp)


def with_params(c: Case, **changes: Any) -> Case:
    return replace(c, params=replace(c.params, **changes))


#: Any float64: NaN, infinities, subnormals and -0.0 included (for bit-exact kernel checks).
any_float = st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True)
#: A finite float of the size the simulator meets (m, m/s, rad), exact zeros often.
small_float = st.one_of(st.just(0.0), st.floats(-3.0, 3.0))
#: Seconds a radian of lining up (``DecisionParams.align_time``), from quick to slow.
align_times = st.floats(0.05, 5.0)


# ------------------------------------------------------------- opponent pool scenes


def spot(hx: float, hy: float, margin: float = 0.2) -> st.SearchStrategy[tuple[float, float]]:
    """A point at least ``margin`` inside a field of half sizes ``hx`` x ``hy``."""
    return st.tuples(coordinate(-hx + margin, hx - margin), coordinate(-hy + margin, hy - margin))


@st.composite
def spots(
    draw: st.DrawFn, hx: float, hy: float, min_size: int, max_size: int, gap: float = 0.05
) -> list[tuple[float, float]]:
    """``min_size``..``max_size`` points on the field, pairwise more than ``gap`` apart (no exact ties)."""
    pts = draw(st.lists(spot(hx, hy), min_size=min_size, max_size=max_size))
    for i, (ax, ay) in enumerate(pts):
        for bx, by in pts[:i]:
            assume(math.hypot(ax - bx, ay - by) > gap)
    return pts


# ------------------------------------------------------------------- the robot contract's values


@st.composite
def value_grids(draw: st.DrawFn) -> Any:
    """A :class:`ValueGrid` with coherent shapes (own, opp: len(x) x len(y); a grid has cells)."""
    from hypothesis.extra.numpy import arrays

    from soccermdp.domain.sim.types import ValueGrid

    nx, ny = draw(st.integers(1, 5)), draw(st.integers(1, 5))
    finite = st.floats(allow_nan=False, allow_infinity=False)
    grid = [draw(arrays(np.float64, shape, elements=finite)) for shape in ((nx,), (ny,), (nx, ny), (nx, ny))]
    return ValueGrid(*grid)


@st.composite
def kick_candidate_seqs(draw: st.DrawFn) -> Any:
    """Kick candidates as a tuple or as the array-backed :class:`KickCandidates`."""
    from soccermdp.domain.sim.types import KickCandidate, KickCandidates

    cands = draw(st.lists(contract_values(KickCandidate), max_size=6))
    if draw(st.booleans()):
        return tuple(cands)
    xy = np.array([[c.target.x, c.target.y] for c in cands], dtype=np.float64).reshape(-1, 2)
    return KickCandidates(xy, np.array([c.q for c in cands], dtype=np.float64))


def _field_strategy(tp: Any, meta: Any) -> st.SearchStrategy[Any]:
    """Values of one field type, for every type the codec carries (see soccermdp.domain.codec)."""
    import dataclasses
    import enum
    import types
    import typing
    from collections.abc import Sequence

    from soccermdp.domain.sim.types import KickCandidate, ValueGrid

    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if origin in (typing.Union, types.UnionType):
        (rest,) = [a for a in args if a is not type(None)]
        return st.none() | _field_strategy(rest, meta)
    if tp is float:
        return st.floats(allow_nan=False, allow_infinity=False)
    if tp is bool:
        return st.booleans()
    if tp is int:
        return st.integers(-(2**63) + 1, 2**63 - 1)
    if tp is str:
        return st.text(max_size=int(meta.get("max_len", 20)))
    if isinstance(tp, type) and issubclass(tp, enum.Enum):
        return st.sampled_from(list(tp))
    if tp is ValueGrid:
        return value_grids()
    if origin is tuple and len(args) == 2 and args[1] is Ellipsis:
        return st.lists(_field_strategy(args[0], {}), max_size=4).map(tuple)
    if origin is tuple:
        return st.tuples(*(_field_strategy(a, {}) for a in args))
    if origin is Sequence and args == (KickCandidate,):
        return kick_candidate_seqs()
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        return contract_values(tp)
    raise TypeError(f"no strategy for {tp!r}")


def contract_values(cls: type) -> st.SearchStrategy[Any]:
    """Instances of a contract dataclass, every field drawn from its type (new fields included)."""
    import dataclasses
    import typing

    from soccermdp.domain.sim.types import ValueGrid

    if cls is ValueGrid:
        return value_grids()
    hints = typing.get_type_hints(cls)
    kwargs = {f.name: _field_strategy(hints[f.name], f.metadata) for f in dataclasses.fields(cls)}
    return st.builds(cls, **kwargs)


# ------------------------------------------------------------------- coordinated positioning


@st.composite
def squad_scenes(
    draw: st.DrawFn, hx: float, hy: float, n_own: int, n_opp: int
) -> tuple[tuple[float, float], list[tuple[float, float]], list[tuple[float, float]]]:
    """A ball and the field players of two teams on a field of half sizes ``hx`` x ``hy``
    (goalies not included), every point pairwise more than 5 cm from every other."""
    pts = draw(spots(hx, hy, 1 + n_own + n_opp, 1 + n_own + n_opp, gap=0.05))
    return pts[0], pts[1 : 1 + n_own], pts[1 + n_own :]


@st.composite
def cost_matrices(draw: st.DrawFn, max_n: int = 5) -> np.ndarray:
    """A square n x n matrix of costs (1 <= n <= ``max_n``), non-negative, finite."""
    n = draw(st.integers(1, max_n))
    vals = draw(st.lists(st.floats(0.0, 100.0, allow_nan=False), min_size=n * n, max_size=n * n))
    return np.array(vals, dtype=np.float64).reshape(n, n)


#: (preset name, robot number, ball, the robot's pose, team-mates (number, pose)): :func:`line_scenes`.
LineScene = tuple[str, int, Point, Pose, list[tuple[int, Pose]]]


@st.composite
def line_scenes(draw: st.DrawFn) -> LineScene:
    """A pool team's edge case: (preset name, the robot's number 1..3, the ball on a goal line, a
    corner or a touch line of that preset's field, the robot's pose anywhere on it, some of its
    team-mates 1..3 at fixed spots)."""
    from soccermdp.domain.config import PRESETS

    name = draw(st.sampled_from(("spl2009", "spl2020", "spl2023")))
    n = draw(st.integers(1, 3))
    f = PRESETS[name].field
    hx, hy = f.half_length, f.half_width
    lines = [Point(-hx, 0.0), Point(hx, 0.0), Point(-hx, hy), Point(hx, -hy), Point(0.0, hy)]
    ball = draw(st.sampled_from(lines))
    me = Pose(*draw(st.tuples(st.floats(-hx, hx), st.floats(-hy, hy), st.floats(-math.pi, math.pi))))
    mates = [(m, Pose(-1.0, 0.5 * m - 1.0)) for m in range(1, 4) if m != n and draw(st.booleans())]
    return name, n, ball, me, mates
