"""Named noise profiles, including the two halves of ``realistic`` used to tell their costs apart."""

from __future__ import annotations

import numpy as np
import pytest

from soccermdp.domain.sim.noise import PROFILES, REALISTIC, PerceptionNoise, noise_profile
from soccermdp.domain.sim.perception import BallMemory, Perceiver
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.errors import InputError
from tests.domain.sim.test_perception import HOME2, situation


def test_unknown_profile_names_every_known_one() -> None:
    with pytest.raises(InputError) as e:
        noise_profile("noisy")
    for name in ("perfect", "realistic", "realistic-perception", "realistic-kicks"):
        assert name in str(e.value)
        assert noise_profile(name) is PROFILES[name]


def test_realistic_kicks_perceives_the_truth_and_scatters_only_kicks(spec: SimSpec) -> None:
    kicks = noise_profile("realistic-kicks")
    s = situation(spec)
    exact, _ = Perceiver(spec, PerceptionNoise()).perceive([s], HOME2, np.random.default_rng(1), BallMemory())
    seen, _ = Perceiver(spec, kicks.perception).perceive([s], HOME2, np.random.default_rng(1), BallMemory())
    assert seen == exact
    assert not kicks.actuation.walking_noisy
    assert (kicks.actuation.kick_angle, kicks.actuation.kick_strength) == (
        REALISTIC.actuation.kick_angle,
        REALISTIC.actuation.kick_strength,
    )


def test_realistic_perception_scatters_like_realistic_and_acts_exactly(spec: SimSpec) -> None:
    half = noise_profile("realistic-perception")
    assert not half.actuation.noisy
    s = situation(spec)
    per = Perceiver(spec, half.perception)
    rng = np.random.default_rng(7)
    mem = BallMemory()
    xs = []
    for _ in range(2000):
        p, mem = per.perceive([s], HOME2, rng, mem)
        xs.append(p.me.pose.x)
    assert float(np.std(xs)) == pytest.approx(REALISTIC.perception.own_xy, rel=0.1)
