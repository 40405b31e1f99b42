"""The match loop: decision period, held commands, sinks, think delays."""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import pytest

from soccermdp.domain.sim.match import LocalBrains, MatchConfig, run_match
from soccermdp.domain.sim.noise import PERFECT
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import SimState
from soccermdp.domain.sim.types import Annotation, Perception, RobotCommand, RobotKey
from tests.domain.sim.conftest import make_state


class Counting:
    """Walks forward (or stands); remembers when it was asked."""

    def __init__(self, speed: float = 0.2) -> None:
        self.times: list[float] = []
        self.speed = speed

    def think(self, p: Perception) -> tuple[RobotCommand, Annotation]:
        self.times.append(p.time)
        return RobotCommand(self.speed, 0.0, 0.0), Annotation("P")


class Frames:
    def __init__(self) -> None:
        self.states: list[SimState] = []

    def start(self, header: object) -> None: ...

    def frame(self, state: SimState) -> None:
        self.states.append(state)

    def events(self, events: Sequence[object]) -> None: ...

    def decisions(self, time: float, decisions: Sequence[object]) -> None: ...

    def flush(self) -> None: ...

    def finish(self, result: object) -> None: ...


class Delayed(LocalBrains):
    """In-process brains whose answers take ``delay`` simulated seconds to arrive."""

    def __init__(self, brains: dict[RobotKey, Counting], delay: float) -> None:
        super().__init__(brains)
        self.delay = delay
        self.asked = 0

    def delays(self) -> list[float]:
        return [self.delay] * self.asked

    def think(self, requests: Sequence[tuple[RobotKey, Perception]]) -> list[tuple[RobotCommand, Annotation]]:
        self.asked = len(requests)
        return super().think(requests)


def start(spec: SimSpec) -> SimState:
    return make_state(
        spec, {"ball": [0.0, 1.5], "home": [{"number": 2, "pose": [-1.0, 0.0, 0.0]}], "away": []}
    )


def test_brains_are_asked_once_per_decision_period(spec: SimSpec) -> None:
    s = start(spec)
    brain = Counting(speed=0.0)
    config = MatchConfig(spec, PERFECT, 2.0, 0, decision_period=0.2)
    result = run_match(config, s, LocalBrains({s.robots[0].key: brain}), [])
    assert brain.times[:5] == [0.0, 0.2, 0.4, 0.6, 0.8]
    assert all(abs(b - a - 0.2) < 1e-9 for a, b in itertools.pairwise(brain.times))
    assert len(brain.times) == int(result.sim_time / 0.2) + 1


def test_think_delay_postpones_the_command(spec: SimSpec) -> None:
    s = start(spec)
    key = s.robots[0].key
    config = MatchConfig(spec, PERFECT, 1.0, 0)
    plain, late = Frames(), Frames()
    run_match(config, s, LocalBrains({key: Counting()}), [plain])
    run_match(config, s, Delayed({key: Counting()}, 0.05), [late])
    x_plain = [f.robots[0].x for f in plain.states]
    x_late = [f.robots[0].x for f in late.states]
    assert x_plain[1] > x_late[1] > -1.0  # the delayed robot started 5 ticks later
    assert x_plain[3] - x_late[3] > 0.0


def test_a_robot_that_thinks_longer_than_a_period_is_not_asked_while_busy(spec: SimSpec) -> None:
    s = start(spec)
    key = s.robots[0].key
    brain = Counting(speed=0.0)
    config = MatchConfig(spec, PERFECT, 2.0, 0, decision_period=0.1)
    run_match(config, s, Delayed({key: brain}, 0.25), [])
    # asked at 0.0, answer effective at 0.25; next free decision instant is 0.3, and so on
    assert brain.times[:4] == pytest.approx([0.0, 0.3, 0.6, 0.9])
