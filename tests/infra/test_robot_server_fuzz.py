"""Thousands of malformed messages: the server never crashes, good clients play on."""

from __future__ import annotations

import contextlib
import json
import socket
from pathlib import Path

import numpy as np

from soccermdp.domain.sim.types import RobotKey, Side
from soccermdp.infra import protocol
from soccermdp.infra.robot_server import RobotServer, ServerConfig, new_token
from tests.infra.test_robot_server import HOME1, perception, robot_process

ROOT = Path(__file__).resolve().parents[2]
AWAY1 = RobotKey(Side.AWAY, 1)

_JUNK_VALUES: list[object] = [
    None,
    True,
    0,
    -1,
    1e308,
    -1e308,
    "x",
    "",
    [],
    {},
    [1, 2],
    {"a": 1},
    "NaN",
    2**70,
]


def junk(rng: np.random.Generator, depth: int = 0) -> object:
    k = rng.integers(0, 4 if depth < 3 else 1)
    if k == 0:
        return _JUNK_VALUES[rng.integers(len(_JUNK_VALUES))]
    if k == 1:
        return [junk(rng, depth + 1) for _ in range(rng.integers(0, 4))]
    if k == 2:
        keys = ["type", "seq", "command", "vx", "kick", "distance", "annotation", "role", "kicks", "zz"]
        return {keys[rng.integers(len(keys))]: junk(rng, depth + 1) for _ in range(rng.integers(0, 4))}
    return float(rng.normal() * 10 ** rng.integers(0, 10))


def malformed_frame(rng: np.random.Generator) -> bytes:
    """One bad frame (or byte string) of a random kind."""
    kind = rng.integers(0, 8)
    if kind == 0:  # random bytes with an honest length
        body = rng.bytes(int(rng.integers(0, 200)))
        return protocol.HEADER.pack(len(body)) + body
    if kind == 1:  # JSON, but not an object
        body = json.dumps(junk(rng)).encode()
        return protocol.HEADER.pack(len(body)) + body
    if kind == 2:  # an object with junk fields
        return protocol.encode({"type": junk(rng), "junk": junk(rng)})
    if kind == 3:  # a command full of junk
        return protocol.encode(
            {"type": "command", "seq": junk(rng), "command": junk(rng), "annotation": junk(rng)}
        )
    if kind == 4:  # an almost-right command
        cmd = {"vx": junk(rng), "vy": 0.1, "omega": 0.0, "kick": {"distance": junk(rng)}}
        return protocol.encode({"type": "command", "seq": int(rng.integers(0, 5)), "command": cmd})
    if kind == 5:  # a second hello
        return protocol.encode({"type": "hello", "version": junk(rng), "team": junk(rng), "robot": junk(rng)})
    if kind == 6:  # invalid UTF-8 / NaN tokens
        body = b'{"type": "command", "seq": 1, "command": {"vx": NaN}}' if rng.integers(2) else b"\xff\xfe{"
        return protocol.HEADER.pack(len(body)) + body
    return protocol.encode({"type": "unknown-" + str(rng.integers(100))})


def opening(rng: np.random.Generator, server: RobotServer) -> bytes:
    """How a fuzzing connection starts: garbage, observer, bad token, or as robot away 1."""
    k = rng.integers(0, 4)
    if k == 0:
        return malformed_frame(rng)
    if k == 1:
        return protocol.encode({"type": "hello", "version": protocol.PROTOCOL_VERSION, "role": "observer"})
    if k == 2:
        return protocol.encode(protocol.hello(Side.HOME, 1, "wrong"))
    return protocol.encode(protocol.hello(Side.AWAY, 1, server.tokens[Side.AWAY]))


def test_fuzzed_server_never_crashes_and_good_robot_plays_on() -> None:
    tokens = {Side.HOME: new_token(), Side.AWAY: new_token()}
    server = RobotServer({HOME1, AWAY1}, tokens, {"preset": "spl2009"}, ServerConfig(max_errors=1000))
    server.start()
    good = robot_process(server, Side.HOME, 1, "echo")
    rng = np.random.default_rng(20261213)
    sent = 0
    try:
        assert server.wait_for({HOME1}, 30.0)
        for seq in range(1, 41):
            socks = []
            for _ in range(3):
                s = socket.create_connection(server.address, timeout=5.0)
                s.sendall(opening(rng, server))
                n = int(rng.integers(10, 40))
                frames = b"".join(malformed_frame(rng) for _ in range(n))
                sent += n
                if rng.integers(4) == 0:
                    frames = frames[: int(rng.integers(1, len(frames)))]  # cut mid-frame
                with contextlib.suppress(OSError):  # the server may have closed it already: allowed
                    s.sendall(frames)
                socks.append(s)
            replies = server.exchange({HOME1: perception(seq * 0.1)}, seq, 10.0)
            assert HOME1 in replies, f"the good robot missed exchange {seq}"
            assert replies[HOME1].command.vx == perception(seq * 0.1).time
            for s in socks:
                s.close()
        assert sent >= 2000
        assert not [i for i in server.incidents if i.code == "internal"], "the server hit an unexpected error"
        assert len(server.incidents) >= 100  # the garbage was noticed and logged
        assert server.connected() >= {HOME1}
    finally:
        server.stop()
        good.wait(10)
