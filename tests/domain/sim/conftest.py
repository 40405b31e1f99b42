"""Shared set-up for engine tests: the spl2009 world and scenario helpers."""

from __future__ import annotations

from typing import Any

import pytest

from soccermdp.domain.config import preset
from soccermdp.domain.sim.scenario import parse_scenario, scenario_state
from soccermdp.domain.sim.spec import SimSpec, sim_spec
from soccermdp.domain.sim.state import SimState


@pytest.fixture
def spec() -> SimSpec:
    return sim_spec(preset("spl2009"))


def make_state(spec: SimSpec, obj: dict[str, Any], duration: float = 600.0) -> SimState:
    return scenario_state(spec, parse_scenario(obj), duration)
