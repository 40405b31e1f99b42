"""Whatever the robots are told, the world stays physical."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import preset
from soccermdp.domain.sim.engine import Engine
from soccermdp.domain.sim.noise import REALISTIC
from soccermdp.domain.sim.scenario import parse_scenario, scenario_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import KickCommand, RobotCommand

SPEC = sim_spec(preset("spl2009"))
speed = st.floats(-1.0, 1.0)
command = st.builds(
    RobotCommand,
    speed,
    speed,
    st.floats(-3.0, 3.0),
    st.one_of(st.none(), st.builds(KickCommand, st.floats(0.0, 10.0))),
)


@settings(max_examples=25, deadline=None)
@given(
    st.lists(st.lists(command, min_size=6, max_size=6), min_size=1, max_size=8),
    st.tuples(st.floats(-2.9, 2.9), st.floats(-1.9, 1.9)),
    st.integers(0, 2**32 - 1),
)
def test_bodies_stay_on_the_carpet_and_apart(
    plan: list[list[RobotCommand]], ball: tuple[float, float], seed: int
) -> None:
    s = scenario_state(SPEC, parse_scenario({"ball": list(ball), "phase": "playing"}), 600.0)
    keys = [r.key for r in s.robots]
    eng = Engine(SPEC, REALISTIC.actuation)
    rng = np.random.default_rng(seed)
    ex = SPEC.field.half_length + SPEC.border
    ey = SPEC.field.half_width + SPEC.border
    for cmds in plan:
        s = eng.advance(s, dict(zip(keys, cmds, strict=True)), rng, 50)
        b = s.ball
        assert all(math.isfinite(v) for v in (b.x, b.y, b.vx, b.vy))
        assert abs(b.x) <= ex
        assert abs(b.y) <= ey
        for i, r in enumerate(s.robots):
            assert abs(r.x) <= ex
            assert abs(r.y) <= ey
            assert -math.pi <= r.theta < math.pi
            for q in s.robots[i + 1 :]:
                assert math.hypot(r.x - q.x, r.y - q.y) >= 2 * SPEC.body.radius - 0.03
