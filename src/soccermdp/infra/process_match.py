"""Matches whose robots each think in their own OS process, over the robot protocol.

:func:`remote_team_pool` starts the engine's :class:`RobotServer`, makes each
team's secret token, launches one ``soccermdp robot`` process per robot
(unless the robots are remote: then it prints how to start them) and waits
until every robot has shaken hands.  The returned pool plugs into
``run_match`` in place of in-process brains; its :attr:`ProcessPool.news`
is a match sink that tells the robots the referee's decisions (``game``
messages) and the observers everything the match log says.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from typing import IO, Any

from soccermdp.domain.sim.match import Decision, MatchConfig, MatchHeader, MatchResult
from soccermdp.domain.sim.state import Event, SimState, attacks_positive_x
from soccermdp.domain.sim.types import Annotation, GamePhase, Perception, RobotCommand, RobotKey, Side
from soccermdp.errors import InputError
from soccermdp.infra import matchlog, protocol
from soccermdp.infra.remote_brains import RealtimeBrains, RemoteBrains, Timing, launch_robot
from soccermdp.infra.robot_server import RobotServer, ServerConfig, new_token

#: Event kinds the robots are told about in ``game`` messages (the referee's decisions).
GAME_EVENTS = frozenset(
    {"phase", "kickoff", "goal", "ball_out", "stuck_ball", "half_time", "finished", "placed"}
)


class MatchNews:
    """A match sink for the robot server: ``game`` messages to robots, the log's lines to observers.

    Observers get the match log's ``header`` (without the seed: it would give
    away every robot's random numbers), ``frame``, ``event``, ``decisions`` and
    ``end`` objects, so a viewer can be a plain protocol observer.  Robots get
    one ``game`` message per referee event, in their own team's frame.
    """

    def __init__(self, server: RobotServer) -> None:
        self.server = server
        self._phase = GamePhase.INITIAL
        self._half = 1
        self._score = [0, 0]

    def start(self, header: MatchHeader) -> None:
        h = matchlog.header_json(header)
        del h["seed"]
        self.server.broadcast(h)

    def frame(self, state: SimState) -> None:
        g = state.game
        self._phase, self._half, self._score = g.phase, g.half, [g.score_home, g.score_away]
        if self.server.observers():
            self.server.broadcast(matchlog.frame_json(state))

    def events(self, events: Sequence[Event]) -> None:
        for e in events:
            if self.server.observers():
                self.server.broadcast(matchlog.event_json(e))
            if e.kind == "goal" and e.side is not None:
                self._score[0 if e.side is Side.HOME else 1] += 1
            elif e.kind == "half_time":
                self._half = 2
            elif e.kind == "phase":
                self._phase = GamePhase(e.detail)
            if e.kind in GAME_EVENTS:
                for side in (Side.HOME, Side.AWAY):
                    self.server.notify_team(side, self.game_json(e, side))

    def game_json(self, e: Event, side: Side) -> dict[str, Any]:
        """Event ``e`` as team ``side``'s ``game`` message (own frame, score [ours, theirs])."""
        home = side is Side.HOME
        sign = 1.0 if attacks_positive_x(side, self._half) else -1.0
        out: dict[str, Any] = {
            "type": "game",
            "t": e.time,
            "event": e.kind,
            "phase": self._phase.value,
            "half": self._half,
            "score": self._score if home else self._score[::-1],
            "team": None if e.side is None else ("ours" if e.side is side else "theirs"),
            "robot": e.number,
            "at": None if e.x is None or e.y is None else [sign * e.x, sign * e.y],
            "detail": e.detail,
        }
        return out

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None:
        if self.server.observers():
            self.server.broadcast(matchlog.decisions_json(time, decisions, matchlog.ALL_VALUES))

    def flush(self) -> None:
        return None

    def finish(self, result: MatchResult) -> None:
        self.server.broadcast(matchlog.end_json(result))


class ProcessPool:
    """A remote brain pool that also owns the robot processes it launched."""

    def __init__(
        self,
        inner: RemoteBrains,
        processes: list[subprocess.Popen[bytes]],
        stderr_files: list[IO[bytes]],
    ) -> None:
        self.inner = inner
        self.server = inner.server
        self.processes = processes
        self.stderr_files = stderr_files
        #: Add this sink to the match: game messages to robots, the log's lines to observers.
        self.news = MatchNews(self.server)

    def think(self, requests: Sequence[tuple[RobotKey, Perception]]) -> list[tuple[RobotCommand, Annotation]]:
        return self.inner.think(requests)

    def delays(self) -> list[float]:
        return self.inner.delays()

    @property
    def think_times(self) -> dict[RobotKey, list[float]]:
        return self.inner.think_times

    def close(self) -> None:
        self.inner.close()  # the server says bye: robot processes exit on their own
        deadline = time.monotonic() + 5.0
        for p in self.processes:
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        for f in self.stderr_files:
            f.close()


def robot_seeds(seed: int, keys: Sequence[RobotKey]) -> dict[RobotKey, dict[str, Any]]:
    """Every robot's welcome seeds: its brain generator is the in-process match's own
    (``match_streams(seed, keys).brains[key]``; ``keys`` in the match's robot order)."""
    return {k: protocol.seeds_json(seed, i) for i, k in enumerate(keys)}


def remote_team_pool(
    keys: Sequence[RobotKey],
    teams: dict[Side, str],
    config: MatchConfig,
    timing: Timing,
    host: str = "127.0.0.1",
    port: int = 0,
    launch: bool = True,
    join_timeout: float | None = None,
    realtime: bool = False,
    reconnect: float | None = None,
) -> ProcessPool:
    """Serve the match's robots and (by default) launch a process for each of them.

    ``keys`` in the match's robot order (the start state's): it fixes every robot's seeds.
    """
    tokens = {Side.HOME: new_token(), Side.AWAY: new_token()}
    match = protocol.match_json(
        config.spec, config.preset_name, keys, config.duration, config.decision_period,
        "realtime" if realtime else "lockstep", timing.timeout, timing.cpu_factor,
    )  # fmt: skip
    server = RobotServer(
        set(keys), tokens, match, ServerConfig(host=host, port=port, late_answers=realtime),
        seeds=robot_seeds(config.seed, keys),
    )  # fmt: skip
    try:
        bound_host, bound_port = server.start()
    except OSError as exc:
        raise InputError("--robot-port", f"cannot listen on {host}:{port} ({exc.strerror or exc})") from None
    processes: list[subprocess.Popen[bytes]] = []
    errs: list[IO[bytes]] = []
    if launch:
        for k in keys:
            log: IO[bytes] = tempfile.TemporaryFile()  # noqa: SIM115 - lives as long as the pool
            errs.append(log)
            processes.append(
                launch_robot(
                    bound_host, bound_port, k, teams[k.side], tokens[k.side], stderr=log, reconnect=reconnect
                )
            )
    else:
        print(f"robot server listening on {bound_host}:{bound_port}", file=sys.stderr)
        for side in (Side.HOME, Side.AWAY):
            print(
                f"  {side.value} ({teams[side]}): soccermdp robot --team {teams[side]} --side {side.value} "
                f"--id N --host {bound_host} --port {bound_port} --token {tokens[side]}",
                file=sys.stderr,
            )
        print(
            f"  observers: protocol hello with role observer and token {server.observer_token}",
            file=sys.stderr,
        )
    if join_timeout is None:  # launched processes start in seconds; people starting robots need longer
        join_timeout = 60.0 if launch else 600.0
    if not server.wait_for(set(keys), join_timeout):
        missing = sorted(f"{k.side.value} {k.number}" for k in set(keys) - server.connected())
        detail = ""
        for p, err in zip(processes, errs, strict=True):
            if p.poll() is not None:
                err.seek(0)
                lines = err.read().decode(errors="replace").strip().splitlines()
                if lines:
                    detail = f" (a robot process said: {lines[-1]})"
                    break
        for p in processes:
            p.kill()
            p.wait()
        for err in errs:
            err.close()
        server.stop("robots missing", "robots_missing")
        raise InputError(
            "--processes", f"robots {', '.join(missing)} did not join within {join_timeout:g} s{detail}"
        )
    inner = RealtimeBrains(server, timing) if realtime else RemoteBrains(server, timing)
    return ProcessPool(inner, processes, errs)
