"""Short real matches for the live viewer tests (the simulator and the registered teams)."""

from __future__ import annotations

import threading
from collections.abc import Sequence

from soccermdp.domain.config import preset
from soccermdp.domain.sim.match import (
    Decision,
    LocalBrains,
    MatchConfig,
    MatchHeader,
    MatchResult,
    MatchSink,
    match_streams,
    run_match,
)
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.scenario import parse_scenario, scenario_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.state import Event, SimState
from soccermdp.domain.sim.types import Brain, RobotKey, Side
from soccermdp.domain.teams.registry import get_team


class Recorder:
    """A sink keeping every frame and decision (the truth the page is checked against)."""

    def __init__(self) -> None:
        self.frames: list[SimState] = []
        self.decision_list: list[tuple[float, list[Decision]]] = []
        self.event_list: list[Event] = []
        self.result: MatchResult | None = None
        self.lock = threading.Lock()

    def start(self, header: MatchHeader) -> None:
        return None

    def frame(self, state: SimState) -> None:
        with self.lock:
            self.frames.append(state)

    def events(self, events: Sequence[Event]) -> None:
        self.event_list.extend(events)

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None:
        with self.lock:
            self.decision_list.append((time, list(decisions)))

    def flush(self) -> None:
        return None

    def finish(self, result: MatchResult) -> None:
        self.result = result

    def last_frame(self) -> SimState:
        with self.lock:
            return self.frames[-1]

    def last(self) -> tuple[SimState, list[Decision]]:
        """The last frame and the last decisions (taken at the frame before it, or at it)."""
        with self.lock:
            return self.frames[-1], self.decision_list[-1][1]


def play(
    sinks: Sequence[MatchSink], duration: float = 30.0, home: str = "mdp", away: str = "chaser", seed: int = 3
) -> MatchResult:
    """A match from a kick-off-like scenario (ball near the centre, PLAYING at once)."""
    p = preset("spl2009")
    spec = sim_spec(p)
    config = MatchConfig(spec, noise_profile("perfect"), duration, seed, preset_name=p.name)
    start = scenario_state(spec, parse_scenario({"ball": [-0.3, 0.4]}), duration)
    keys = tuple(r.key for r in start.robots)
    streams = match_streams(seed, keys)
    teams = {Side.HOME: get_team(home), Side.AWAY: get_team(away)}
    brains: dict[RobotKey, Brain] = {
        k: teams[k.side].make(k.number, p, streams.brains[k]) for k in keys
    }
    return run_match(config, start, LocalBrains(brains), sinks, (home, away), streams)


def play_in_thread(sinks: Sequence[MatchSink], duration: float = 30.0) -> threading.Thread:
    t = threading.Thread(target=play, args=(sinks, duration), daemon=True)
    t.start()
    return t
