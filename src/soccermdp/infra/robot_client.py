"""The robot side of the protocol: one robot's brain in its own process.

Plain blocking sockets, no asyncio: a robot does one thing at a time
(receive a perception, think, answer), and the client should read like the
protocol document, for teams porting it to another language.

The brain lives as long as the process: when the connection drops (the
server cut it off, the network failed) the client reconnects with back-off
and the same brain plays on; a ``bye`` ends it (on ``replaced`` with one
line saying so).  A brain that raises or answers with a bad annotation never
ends the process: :func:`~soccermdp.domain.sim.guard.safe_think` makes the
answer playable, exactly as the engine does in process, and the fault is
reported once.
"""

from __future__ import annotations

import contextlib
import socket
import sys
import threading
import time
from dataclasses import dataclass
from typing import Any, TextIO

import numpy as np

from soccermdp.domain.config import Preset, preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.guard import safe_think
from soccermdp.domain.sim.types import (
    GOALIE_NUMBER,
    Brain,
    BrainFactory,
    GamePhase,
    Perception,
    SeenRobot,
    Side,
)
from soccermdp.infra import protocol
from soccermdp.infra.protocol import ProtocolError

#: Back-off between reconnection attempts (s): doubled from FIRST up to LAST.
BACKOFF_FIRST = 0.05
BACKOFF_LAST = 2.0


class ClientError(RuntimeError):
    """The robot cannot go on (server gone, refused, broken protocol); a one-line reason."""

    def __init__(self, message: str, exit_code: int = 1) -> None:
        self.exit_code = exit_code
        super().__init__(message)


class DroppedError(ClientError):
    """The connection broke without a bye: worth reconnecting."""


def brain_factory(team: str) -> BrainFactory:
    """A team's factory: built-in, ``package.module:factory`` or installed (docs/brain-api.md)."""
    from soccermdp.infra.team_loader import resolve_team

    return resolve_team(team).make


@dataclass(frozen=True, slots=True)
class Session:
    """What the server said in its welcome."""

    side: Side
    number: int
    preset: Preset
    rng: np.random.Generator
    info: dict[str, Any]


class Connection:
    """A framed, blocking connection to the engine."""

    def __init__(self, host: str, port: int, connect_timeout: float = 10.0) -> None:
        self.where = f"{host}:{port}"
        deadline = time.monotonic() + connect_timeout
        wait = BACKOFF_FIRST
        while True:
            try:
                self.sock = socket.create_connection((host, port), timeout=5.0)
                break
            except ConnectionRefusedError:
                if time.monotonic() + wait > deadline:
                    raise ClientError(f"could not connect to {self.where}: connection refused") from None
                time.sleep(wait)
                wait = min(2.0 * wait, BACKOFF_LAST)
            except OSError as exc:
                raise ClientError(f"could not connect to {self.where}: {exc.strerror or exc}") from None
        self.sock.settimeout(None)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def send(self, message: dict[str, Any]) -> None:
        try:
            self.sock.sendall(protocol.encode(message))
        except OSError as exc:
            raise DroppedError(f"lost the connection to the server at {self.where}: {exc}") from None

    def _exactly(self, n: int) -> bytes:
        buf = bytearray()
        while len(buf) < n:
            try:
                chunk = self.sock.recv(n - len(buf))
            except OSError as exc:
                raise DroppedError(f"lost the connection to the server at {self.where}: {exc}") from None
            if not chunk:
                raise DroppedError(f"the server at {self.where} closed the connection")
            buf += chunk
        return bytes(buf)

    def receive(self) -> dict[str, Any]:
        n = protocol.frame_length(self._exactly(protocol.HEADER.size), 1 << 24)
        return protocol.decode(self._exactly(n))

    def close(self) -> None:
        with contextlib.suppress(OSError):
            self.sock.close()


def join(conn: Connection, side: Side, number: int, token: str, name: str) -> Session:
    conn.send(protocol.hello(side, number, token, name))
    msg = conn.receive()
    if msg["type"] == "error":
        code = msg.get("code")
        raise ClientError(
            f"the server refused robot {side.value} {number}: {msg.get('message')}",
            2 if code in ("bad_token", "unknown_robot", "bad_version") else 1,
        )
    if msg["type"] != "welcome":
        raise ClientError(f"expected a welcome from the server, got {msg['type']!r}")
    match = msg.get("match")
    name_of = match.get("preset") if isinstance(match, dict) else None
    rng = protocol.rng_from_welcome(msg)
    return Session(
        side,
        number,
        preset(str(name_of or "spl2009")),
        rng if rng is not None else np.random.default_rng(number),
        msg,
    )


class Robot:
    """One robot's brain playing over (possibly several successive) connections."""

    def __init__(self, side: Side, number: int, team: str, err: TextIO | None = None) -> None:
        self.side, self.number, self.team = side, number, team
        self.factory = brain_factory(team)
        self.brain: Brain | None = None
        self.err = err if err is not None else sys.stderr
        self._reported: set[str] = set()
        #: Perceptions answered so far (over every connection).
        self.answered = 0

    def say(self, line: str) -> None:
        print(f"soccermdp robot: {self.side.value} {self.number}: {line}", file=self.err, flush=True)

    def play(self, conn: Connection, token: str) -> int:
        """Play over ``conn`` until a bye (returns the exit status) or a drop (:class:`DroppedError`)."""
        session = join(conn, self.side, self.number, token, self.team)
        if self.brain is None:  # a reconnection keeps the brain (and its generator)
            self.brain = self.factory(self.number, session.preset, session.rng)
        while True:
            msg = conn.receive()
            kind = msg["type"]
            if kind == "perception":
                seq = msg.get("seq")
                perception = protocol.perception_from(msg.get("perception"))
                command, annotation, fault = safe_think(self.brain, perception)
                if fault is not None and fault.kind not in self._reported:
                    self._reported.add(fault.kind)
                    self.say(f"{fault.message} (reported once)")
                want = bool(msg.get("want_value"))
                if annotation.value is not None and not (want and annotation.value.finite()):
                    if want and "value" not in self._reported:
                        self._reported.add("value")
                        self.say("value grid has a non-finite number; not sent (reported once)")
                    annotation = _without_value(annotation)
                conn.send(protocol.reply_json(int(seq) if isinstance(seq, int) else 0, command, annotation))
                self.answered += 1
            elif kind == "bye":
                if msg.get("code") == "replaced":
                    self.say("replaced by a new connection for this robot; exiting")
                return 0
            # "game", "error" (a complaint about one message: play on), "pong": nothing to do


def warm_up(factory: BrainFactory, number: int, limit: float = 5.0) -> None:
    """Let a throwaway brain think a few times (for at most ``limit`` s) before the robot joins.

    A brain's first decisions load its compiled kernels (numba), which can take
    longer than a decision's deadline on a busy machine; paid here, before the
    hello, it costs the match nothing.  The real brain is made afresh after the
    welcome (with its own generator), so this changes nothing in the match.  A
    brain that hangs is left to itself after ``limit`` (a daemon thread).
    """
    t = threading.Thread(target=_warm_up, args=(factory, number), name="warm-up", daemon=True)
    t.start()
    t.join(limit)


def _warm_up(factory: BrainFactory, number: int) -> None:
    p = preset("spl2009")
    hx = p.field.half_length
    others = [n for n in (1, 2, 3, 4) if n != number][:2]
    mates = tuple(
        SeenRobot(n, Pose(-hx + 0.3 + 0.8 * k, 0.8 * k - 0.4, 0.0), goalie=n == GOALIE_NUMBER)
        for k, n in enumerate(others)
    )
    opps = tuple(
        SeenRobot(n, Pose(hx - 0.8 * n, 0.6 - 0.3 * n, 3.1), goalie=n == GOALIE_NUMBER) for n in (1, 2, 3)
    )
    me = SeenRobot(
        number, Pose(-hx + 0.3, 0.0, 0.0) if number == GOALIE_NUMBER else Pose(-1.0, 0.2, 0.0),
        goalie=number == GOALIE_NUMBER,
    )
    with contextlib.suppress(Exception):
        brain = factory(number, p, np.random.default_rng(0))
        for t, ball in enumerate((Point(-0.8, 0.2), Point(1.0, -0.5), Point(-hx + 0.5, 0.1))):
            perception = Perception(
                0.1 * t, GamePhase.PLAYING, me, mates, opps, ball, Point(0.0, 0.0), False, time_left=100.0
            )
            safe_think(brain, perception)


def _without_value(a: Any) -> Any:
    from dataclasses import replace

    return replace(a, value=None)


def run_robot(
    host: str,
    port: int,
    side: Side,
    number: int,
    token: str,
    team: str,
    connect_timeout: float = 10.0,
    reconnect: float = 30.0,
) -> int:
    """Play one robot until the server says bye (0).

    After a drop (no bye) it reconnects, waiting 0.05 s, then twice as long after
    every further drop without an answered perception in between (at most 2 s),
    and gives up (:class:`ClientError`) when no connection succeeds for ``reconnect`` s.
    """
    robot = Robot(side, number, team)
    warm_up(robot.factory, number)
    conn = Connection(host, port, connect_timeout)
    wait = BACKOFF_FIRST
    while True:
        answered = robot.answered
        try:
            return robot.play(conn, token)
        except DroppedError as exc:
            conn.close()
            if reconnect <= 0:
                raise ClientError(str(exc)) from None
            if robot.answered > answered:
                wait = BACKOFF_FIRST  # it played a while: a fresh drop, not a loop of them
            time.sleep(wait)
            wait = min(2.0 * wait, BACKOFF_LAST)
            try:
                conn = Connection(host, port, reconnect)
            except ClientError:
                raise ClientError(str(exc)) from None
        except ProtocolError as exc:
            conn.close()
            raise ClientError(f"the server at {conn.where} broke the protocol: {exc}") from None


__all__ = ["ClientError", "Connection", "Robot", "Session", "brain_factory", "join", "run_robot"]
