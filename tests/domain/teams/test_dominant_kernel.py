"""The compiled dominant-region pick and Voronoi cell against plain numpy versions (the reference)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from soccermdp.domain.config import PRESETS, FieldSpec
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import BodySpec
from soccermdp.domain.teams.dominant import DEFAULT_DOMINANT, DominantParams, arrival_times, receiving_point
from soccermdp.domain.teams.passing import path_free
from soccermdp.domain.teams.samples import field_samples
from soccermdp.domain.teams.voronoi import cell_mask

SPEC = BodySpec()


def reference_point(
    field: FieldSpec, poses: np.ndarray, is_opponent: np.ndarray, index: int, ball: Point,
    attack: bool, body: BodySpec, reach: float, params: DominantParams = DEFAULT_DOMINANT,
) -> Point:
    """The numpy version of soccermdp 0.2.0 (every robot's time at every sample), verbatim."""
    s = field_samples(field)
    times = arrival_times(s, poses, body)
    mine = np.argmin(times, axis=0) == index
    if not mine.any():
        return Point(float(poses[index, 0]), float(poses[index, 1]))
    z = s[mine]
    if not attack:
        dx, dy = 0.5 * (ball.x - field.half_length), 0.5 * ball.y
        k = int(np.argmin((z[:, 0] - dx) ** 2 + (z[:, 1] - dy) ** 2))
        return Point(float(z[k, 0]), float(z[k, 1]))
    others = np.delete(times[:, mine], index, axis=0)
    margin = np.minimum(others.min(axis=0) - times[index, mine], params.margin_cap) / params.margin_cap
    gx = z[:, 0] - field.half_length
    goal = 1.0 - np.sqrt(gx * gx + z[:, 1] * z[:, 1]) / field.length
    lane = path_free(ball.x, ball.y, z, poses[is_opponent, :2])
    score = lane * (params.goal_weight * goal + (1.0 - params.goal_weight) * margin)
    db = np.sqrt((z[:, 0] - ball.x) ** 2 + (z[:, 1] - ball.y) ** 2)
    ok = (db >= params.min_pass) & (db <= reach)
    if ok.any():
        score = np.where(ok, score, -np.inf)
    k = int(np.argmax(score))
    return Point(float(z[k, 0]), float(z[k, 1]))


def _world(field: FieldSpec, per_team: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, Point]:
    n = 2 * per_team
    poses = np.column_stack((
        rng.uniform(-field.half_length, field.half_length, n),
        rng.uniform(-field.half_width, field.half_width, n),
        rng.uniform(-math.pi, math.pi, n),
    ))
    opp = np.arange(n) >= per_team
    ball = Point(float(rng.uniform(-field.half_length, field.half_length)),
                 float(rng.uniform(-field.half_width, field.half_width)))
    return poses, opp, ball


@pytest.mark.parametrize(("preset", "per_team"), [("spl2009", 3), ("spl2020", 5), ("spl2023", 7)])
@pytest.mark.parametrize("attack", [True, False])
def test_compiled_pick_is_the_numpy_pick(preset: str, per_team: int, attack: bool) -> None:
    p = PRESETS[preset]
    rng = np.random.default_rng(per_team + 10 * attack)
    for _ in range(40):
        poses, opp, ball = _world(p.field, per_team, rng)
        index = int(rng.integers(0, per_team))
        reach = max(p.decision.kicks)
        got = receiving_point(p.field, poses, opp, index, ball, attack, SPEC, reach)
        want = reference_point(p.field, poses, opp, index, ball, attack, SPEC, reach)
        assert (got.x, got.y) == (want.x, want.y)


def test_a_robot_whose_region_is_empty_stays_where_it_is() -> None:
    f = PRESETS["spl2009"].field
    # robot 0 stands exactly on robot 1, which has the lower index for every tie: 0 owns nothing ...
    poses = np.array([[1.0, 0.5, 0.3], [1.0, 0.5, 0.3], [-1.0, 0.0, 0.0]])
    opp = np.array([False, False, True])
    got = receiving_point(f, poses, opp, 1, Point(0.0, 0.0), True, SPEC, 3.0)
    assert (got.x, got.y) == (1.0, 0.5)
    assert reference_point(f, poses, opp, 1, Point(0.0, 0.0), True, SPEC, 3.0) == got


def reference_cell_mask(samples: np.ndarray, generators: np.ndarray, index: int) -> np.ndarray:
    """The numpy Voronoi cell of soccermdp 0.2.0 (the whole distance table), verbatim."""
    d2 = (samples[:, 0][:, None] - generators[:, 0][None, :]) ** 2 + (
        samples[:, 1][:, None] - generators[:, 1][None, :]
    ) ** 2
    out: np.ndarray = np.argmin(d2, axis=1) == index
    return out


@pytest.mark.parametrize(("preset", "per_team"), [("spl2009", 3), ("spl2020", 5), ("spl2023", 7)])
def test_compiled_voronoi_cell_is_the_numpy_cell(preset: str, per_team: int) -> None:
    p = PRESETS[preset]
    s = field_samples(p.field)
    rng = np.random.default_rng(per_team)
    for _ in range(40):
        poses, _, _ = _world(p.field, per_team, rng)
        gens = np.ascontiguousarray(poses[:, :2])
        if rng.random() < 0.3:  # generators on a sample and on each other: ties
            gens[1] = gens[0] = s[int(rng.integers(0, s.shape[0]))]
        index = int(rng.integers(0, 2 * per_team))
        np.testing.assert_array_equal(cell_mask(s, gens, index), reference_cell_mask(s, gens, index))
