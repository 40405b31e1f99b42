"""The match loop: brains decide every decision period, the engine runs in between.

Two interfaces keep the loop independent of where brains run and who
watches:

* :class:`BrainPool` answers all robots' perceptions of one decision instant
  at once, so a later implementation can send them to brain processes over
  sockets and collect the answers in parallel; :class:`LocalBrains` calls
  in-process :class:`~soccermdp.domain.sim.types.Brain` objects.
* :class:`MatchSink` receives the header, frames (the true state, at the
  frame rate), events and decisions; the log writer is one sink, a web viewer
  can be another.

Randomness: one match seed gives, through ``numpy.random.SeedSequence``,
independent streams for the engine (actuation), for every robot's
perception, and for every robot's brain (see :func:`match_streams`), and one
for the robots' placement at the start (:func:`match_start`).
"""

from __future__ import annotations

import logging
import math
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Protocol

import numpy as np

from soccermdp.domain.fastnew import maker
from soccermdp.domain.sim.engine import Engine
from soccermdp.domain.sim.guard import Fault, safe_think
from soccermdp.domain.sim.noise import NoiseProfile
from soccermdp.domain.sim.perception import BallMemory, Perceiver
from soccermdp.domain.sim.scenario import initial_state, placed
from soccermdp.domain.sim.spec import SimSpec, check_duration
from soccermdp.domain.sim.state import Event, SimState, attacks_positive_x
from soccermdp.domain.sim.types import Annotation, Brain, GamePhase, Perception, RobotCommand, RobotKey, Side
from soccermdp.errors import InputError

log = logging.getLogger("soccermdp.brains")

#: Largest placement scatter accepted (m): beyond it robots would start off their side lines.
MAX_PLACEMENT = 0.5


def check_placement(sd: float, key: str = "placement") -> float:
    """``sd`` if it is a valid placement scatter (m), else an :class:`InputError` on ``key``."""
    if not isinstance(sd, int | float) or not math.isfinite(sd) or not 0.0 <= sd <= MAX_PLACEMENT:
        raise InputError(key, f"must be a number of metres in [0, {MAX_PLACEMENT:g}], got {sd!r}")
    return float(sd)


@dataclass(frozen=True, slots=True)
class MatchConfig:
    """How a match is run (the world itself is the :class:`SimSpec`)."""

    spec: SimSpec
    noise: NoiseProfile
    #: Total playing time (both halves), seconds.
    duration: float
    seed: int
    decision_period: float = 0.1
    frame_period: float = 0.1
    #: Sinks are asked to flush about this often (simulated seconds).
    flush_period: float = 1.0
    preset_name: str = "spl2009"
    #: Scatter (m) of the referee's placement of the robots at INITIAL (see :func:`match_start`).
    placement: float = 0.0

    def __post_init__(self) -> None:
        check_duration(self.duration)
        if not isinstance(self.seed, int) or self.seed < 0:
            raise InputError("seed", f"must be an integer >= 0, got {self.seed!r}")
        check_placement(self.placement)
        for name in ("decision_period", "frame_period", "flush_period"):
            v = getattr(self, name)
            if not math.isfinite(v) or v <= 0.0:
                raise InputError(name, f"must be > 0, got {v!r}")
        for name in ("decision_period", "frame_period"):
            ticks = getattr(self, name) * self.spec.physics_hz
            if abs(ticks - round(ticks)) > 1e-9 or round(ticks) < 1:
                raise InputError(
                    name, f"must be a whole number of physics ticks (1/{self.spec.physics_hz} s)"
                )

    @property
    def decision_ticks(self) -> int:
        return round(self.decision_period * self.spec.physics_hz)

    @property
    def frame_ticks(self) -> int:
        return round(self.frame_period * self.spec.physics_hz)


@dataclass(frozen=True, slots=True)
class Decision:
    """One robot's answer at one decision instant.

    ``annotation`` is in the robot's team frame; ``sign`` is +1 if that frame
    is the world frame, -1 if it is mirrored (world = sign * own for points).
    """

    key: RobotKey
    command: RobotCommand
    annotation: Annotation
    sign: float


_decision = maker(Decision)  # Decision(key, command, annotation, sign), built faster (see fastnew)


@dataclass(frozen=True, slots=True)
class MatchHeader:
    home: str
    away: str
    config: MatchConfig
    robots: tuple[RobotKey, ...]


@dataclass(frozen=True, slots=True)
class MatchResult:
    home: str
    away: str
    score: tuple[int, int]
    duration: float
    seed: int
    #: Simulated seconds elapsed (playing time plus READY / SET pauses).
    sim_time: float
    events: tuple[Event, ...]


class BrainPool(Protocol):
    """Every robot's brain, asked all at once at a decision instant.

    A pool may also have ``delays() -> list[float]``: the simulated seconds,
    per request of the last ``think``, before each answer takes effect (its
    thinking time).  Until then the robot keeps executing its previous
    command, and it is busy: a robot still thinking at a decision instant is
    not asked again (a brain that needs 250 ms per thought decides at most
    every 300 ms with a 100 ms period, as it would on a real robot).
    """

    def think(
        self, requests: Sequence[tuple[RobotKey, Perception]]
    ) -> list[tuple[RobotCommand, Annotation]]: ...

    def close(self) -> None: ...


class LocalBrains:
    """A :class:`BrainPool` of in-process brains, called one after another.

    Every answer goes through :func:`~soccermdp.domain.sim.guard.safe_think`,
    as in a robot process: a brain that raises, or answers with a command it
    cannot play, stands for that decision; each kind of fault is logged once per
    robot (the ``soccermdp.brains`` logger) and counted in :attr:`faults`.  A bad
    annotation is dropped where it is used (the log, the viewer, the observers:
    ``matchlog.decisions_json``), with the robot processes' rule.
    """

    def __init__(self, brains: Mapping[RobotKey, Brain]) -> None:
        self.brains = dict(brains)
        #: (robot, fault kind) -> how many answers had that fault.
        self.faults: dict[tuple[RobotKey, str], int] = {}

    def think(self, requests: Sequence[tuple[RobotKey, Perception]]) -> list[tuple[RobotCommand, Annotation]]:
        out = []
        for key, p in requests:
            command, annotation, fault = safe_think(self.brains[key], p, annotations=False)
            if fault is not None:
                self._fault(key, fault)
            out.append((command, annotation))
        return out

    def _fault(self, key: RobotKey, fault: Fault) -> None:
        n = self.faults.get((key, fault.kind), 0)
        self.faults[(key, fault.kind)] = n + 1
        if n == 0:
            log.warning("%s %d: %s (logged once)", key.side.value, key.number, fault.message)

    def close(self) -> None:
        return None


class MatchSink(Protocol):
    """Receives what happens in a match, in time order."""

    def start(self, header: MatchHeader) -> None: ...

    def frame(self, state: SimState) -> None: ...

    def events(self, events: Sequence[Event]) -> None: ...

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None: ...

    def flush(self) -> None: ...

    def finish(self, result: MatchResult) -> None: ...


@dataclass(frozen=True, slots=True)
class MatchStreams:
    engine: np.random.Generator
    perception: dict[RobotKey, np.random.Generator]
    brains: dict[RobotKey, np.random.Generator]


def match_streams(seed: int, robots: Sequence[RobotKey]) -> MatchStreams:
    """Independent generators derived from ``seed``: engine, per-robot perception, per-robot brain."""
    root = np.random.SeedSequence(seed)
    eng, per, br = root.spawn(3)
    per_kids = per.spawn(len(robots))
    br_kids = br.spawn(len(robots))
    return MatchStreams(
        np.random.default_rng(eng),
        {k: np.random.default_rng(s) for k, s in zip(robots, per_kids, strict=True)},
        {k: np.random.default_rng(s) for k, s in zip(robots, br_kids, strict=True)},
    )


def placement_rng(seed: int) -> np.random.Generator:
    """The stream of the robots' placement: child 3 of the match's ``SeedSequence``.

    :func:`match_streams` uses children 0 to 2, which spawning a fourth leaves unchanged.
    """
    return np.random.default_rng(np.random.SeedSequence(seed).spawn(4)[3])


def match_start(config: MatchConfig) -> SimState:
    """A whole match's start: INITIAL, robots on their side lines as the referee placed them.

    With perfect noise a match is a deterministic function of where it starts, so without
    ``config.placement`` every seed plays the same match; a few centimetres of placement
    make the seeds play different matches, as two real kick-offs never start alike.
    """
    start = initial_state(config.spec, config.duration)
    if config.placement > 0.0:
        start = placed(start, config.placement, placement_rng(config.seed))
    return start


#: Longest think delay charged (s): a brain that hangs longer is simply absent meanwhile.
MAX_THINK_DELAY = 10.0


def _delay_ticks(delay: float, hz: int) -> int:
    """A think delay (s) in whole physics ticks (rounded up; at most MAX_THINK_DELAY)."""
    if not math.isfinite(delay) or delay <= 0.0:
        return 0
    return math.ceil(min(delay, MAX_THINK_DELAY) * hz - 1e-9)


def run_match(
    config: MatchConfig,
    start: SimState,
    brains: BrainPool,
    sinks: Sequence[MatchSink],
    names: tuple[str, str] = ("home", "away"),
    streams: MatchStreams | None = None,
) -> MatchResult:
    """Play from ``start`` until FINISHED; returns the result, having told every sink everything.

    The match length is ``config.duration`` (it overrides the start state's half duration).
    """
    spec = config.spec
    if start.game.half_duration != 0.5 * config.duration:  # the config decides the match length
        start = replace(start, game=replace(start.game, half_duration=0.5 * config.duration))
    keys = tuple(r.key for r in start.robots)
    if streams is None:
        streams = match_streams(config.seed, keys)
    engine = Engine(spec, config.noise.actuation)
    perceiver = Perceiver(spec, config.noise.perception)
    header = MatchHeader(names[0], names[1], config, keys)
    for s in sinks:
        s.start(header)
    dticks, fticks = config.decision_ticks, config.frame_ticks
    keep = max(2, math.ceil(config.noise.perception.latency / config.decision_period) + 2)
    history: deque[SimState] = deque(maxlen=keep)
    memory = [BallMemory() for _ in keys]
    per_rngs = [streams.perception[k] for k in keys]
    flush_ticks = max(1, round(config.flush_period * spec.physics_hz))
    state = start
    all_events: list[Event] = []
    t0 = start.tick
    next_flush = t0 + flush_ticks
    commands: dict[RobotKey, RobotCommand] | None = None
    delays_of = getattr(brains, "delays", None)  # optional: a pool that charges thinking time
    pending: dict[int, dict[RobotKey, RobotCommand]] = {}  # tick -> commands taking effect then
    busy: dict[RobotKey, int] = {}  # robot -> tick at which its current thought takes effect
    perceive = perceiver.perceive
    while True:
        rel = state.tick - t0
        finished = state.game.phase is GamePhase.FINISHED
        if rel % fticks == 0 or finished:
            for s in sinks:
                s.frame(state)
        if finished:
            break
        if rel % dticks == 0:
            history.append(state)
            requests = []
            for i, k in enumerate(keys):
                if busy and busy.get(k, -1) > state.tick:
                    continue  # still thinking about an earlier perception
                p, memory[i] = perceive(history, k, per_rngs[i], memory[i])
                requests.append((k, p))
            answers = brains.think(requests)
            delays = list(delays_of()) if callable(delays_of) else None
            commands = {}
            decisions = []
            home_sign = 1.0 if attacks_positive_x(Side.HOME, state.game.half) else -1.0
            for i, ((k, _), (cmd, ann)) in enumerate(zip(requests, answers, strict=True)):
                lag = 0 if delays is None else _delay_ticks(delays[i], spec.physics_hz)
                if lag == 0:
                    commands[k] = cmd
                else:
                    pending.setdefault(state.tick + lag, {})[k] = cmd
                    busy[k] = state.tick + lag
                decisions.append(_decision(k, cmd, ann, home_sign if k.side is Side.HOME else -home_sign))
            for s in sinks:
                s.decisions(state.time, decisions)
        due = pending.pop(state.tick, None)
        if due is not None:
            commands = {**due, **commands} if commands else due
        ticks = min(dticks - rel % dticks, fticks - rel % fticks)
        if pending:
            ticks = min(ticks, min(pending) - state.tick)
        state = engine.advance(state, commands, streams.engine, ticks)
        commands = None
        if state.events:
            all_events.extend(state.events)
            for s in sinks:
                s.events(state.events)
        if state.tick >= next_flush:
            next_flush += flush_ticks
            for s in sinks:
                s.flush()
    g = state.game
    result = MatchResult(
        names[0],
        names[1],
        (g.score_home, g.score_away),
        config.duration,
        config.seed,
        state.time,
        tuple(all_events),
    )
    try:  # the sinks first: a sink may still talk to the brains' processes (their news)
        for s in sinks:
            s.finish(result)
    finally:
        brains.close()
    return result


__all__ = [
    "BrainPool",
    "Decision",
    "LocalBrains",
    "MatchConfig",
    "MatchHeader",
    "MatchResult",
    "MatchSink",
    "MatchStreams",
    "Side",
    "match_streams",
    "run_match",
]
