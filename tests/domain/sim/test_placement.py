"""The referee's placement of the robots at the start: what makes perfect-noise seeds differ."""

from __future__ import annotations

import math

import numpy as np
import pytest

from soccermdp.domain.frame import wrap_angle
from soccermdp.domain.sim.match import MatchConfig, match_start, match_streams, placement_rng
from soccermdp.domain.sim.noise import PERFECT
from soccermdp.domain.sim.scenario import PLACEMENT_TURN_PER_M, initial_state, placed
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.errors import InputError


def test_zero_placement_is_the_standard_start(spec: SimSpec) -> None:
    start = initial_state(spec, 60.0)
    assert placed(start, 0.0, np.random.default_rng(0)) is start
    assert match_start(MatchConfig(spec, PERFECT, 60.0, 5)) == start


def test_placement_scatters_poses_only_and_as_specified(spec: SimSpec) -> None:
    start = initial_state(spec, 60.0)
    sd = 0.05
    rng = np.random.default_rng(11)
    dx, dy, dt = [], [], []
    for _ in range(400):
        s = placed(start, sd, rng)
        assert (s.game, s.ball, s.tick, s.time) == (start.game, start.ball, start.tick, start.time)
        for a, b in zip(start.robots, s.robots, strict=True):
            assert (b.key, b.vx, b.vy, b.omega, b.command) == (a.key, a.vx, a.vy, a.omega, a.command)
            dx.append(b.x - a.x)
            dy.append(b.y - a.y)
            dt.append(wrap_angle(b.theta - a.theta))
    n = len(dx)
    for values, want in ((dx, sd), (dy, sd), (dt, PLACEMENT_TURN_PER_M * sd)):
        assert abs(float(np.mean(values))) < 4.0 * want / math.sqrt(n)
        assert float(np.std(values)) == pytest.approx(want, rel=0.06)
    assert float(np.corrcoef(dx, dy)[0, 1]) == pytest.approx(0.0, abs=0.1)


def test_the_start_follows_the_seed_and_leaves_the_other_streams_alone(spec: SimSpec) -> None:
    def start(seed: int) -> tuple[tuple[float, float, float], ...]:
        s = match_start(MatchConfig(spec, PERFECT, 60.0, seed, placement=0.03))
        return tuple((r.x, r.y, r.theta) for r in s.robots)

    assert start(1) == start(1)
    assert start(1) != start(2)
    keys = tuple(r.key for r in initial_state(spec, 60.0).robots)
    streams = match_streams(1, keys)
    drawn = placement_rng(1).random(4)
    for other in (streams.engine, *streams.perception.values(), *streams.brains.values()):
        assert not np.array_equal(other.random(4), drawn)


@pytest.mark.parametrize("sd", [-0.01, math.nan, math.inf, 0.51])
def test_bad_placement_is_refused(spec: SimSpec, sd: float) -> None:
    with pytest.raises(InputError) as e:
        MatchConfig(spec, PERFECT, 60.0, 0, placement=sd)
    assert e.value.key == "placement"
