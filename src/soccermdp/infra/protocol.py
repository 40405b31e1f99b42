"""The robot protocol, version 2: versioned messages between the engine and robot processes.

Wire format (``docs/protocol.md`` is the normative description): every
message is a *frame*, a 4-byte big-endian unsigned length ``N`` followed by
``N`` bytes of UTF-8 JSON encoding one object with a ``"type"`` key.  JSON
rather than a binary format because a robot team must be able to write a
client in any language from the document alone; the length prefix makes
framing trivial and lets the server refuse an oversized frame before
reading it.  No pickle, ever: a message is data, never code.

The perception, command and annotation objects are the contract types'
JSON forms (:mod:`soccermdp.domain.codec`, derived from their fields), so a
field added to :class:`~soccermdp.domain.sim.types.Perception` is on the wire
without anybody touching this module.  This module adds the rules the
document states (ranges, the role letter, integer versions) and is pure:
encoding, decoding and validation only, no sockets.
"""

from __future__ import annotations

import json
import math
import struct
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from soccermdp.domain.codec import CodecError, codec
from soccermdp.domain.sim.guard import MAX_KICK, MAX_SPEED, annotation_problem
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.types import (
    NO_ANNOTATION,
    Annotation,
    BodySpec,
    Perception,
    RobotCommand,
    RobotKey,
    Side,
)
from soccermdp.domain.skills.areas import own_penalty_area

PROTOCOL_VERSION = 2
#: Largest frame either side accepts (bytes of JSON), unless configured otherwise.
MAX_FRAME = 1 << 20
HEADER = struct.Struct(">I")

#: Largest magnitude of an integer anywhere in a message (a signed 64-bit integer).
MAX_INT = 2**63 - 1

PERCEPTION = codec(Perception)
COMMAND = codec(RobotCommand)
ANNOTATION = codec(Annotation, omit_defaults=True)
BODY = codec(BodySpec)


class ProtocolError(ValueError):
    """A message that breaks the protocol; ``code`` is sent back in the error message."""

    def __init__(self, code: str, message: str) -> None:
        self.code = code
        super().__init__(message)


class _BadNumberError(ValueError):
    pass


def encode(message: dict[str, Any], max_frame: int = MAX_FRAME) -> bytes:
    """One frame: length prefix + compact JSON (no NaN: JSON has none)."""
    body = json.dumps(message, separators=(",", ":"), allow_nan=False).encode("utf-8")
    if len(body) > max_frame:
        raise ProtocolError("too_large", f"message of {len(body)} bytes exceeds {max_frame}")
    return HEADER.pack(len(body)) + body


def frame_length(header: bytes, max_frame: int = MAX_FRAME) -> int:
    """The body length announced by a 4-byte header; refuses oversized frames."""
    (n,) = HEADER.unpack(header)
    if n > max_frame:
        raise ProtocolError("too_large", f"frame of {n} bytes exceeds the limit of {max_frame}")
    return int(n)


def _no_constant(name: str) -> float:
    raise _BadNumberError(f"{name} is not a JSON number")


def _float(s: str) -> float:
    v = float(s)
    if not math.isfinite(v):
        raise _BadNumberError(f"the number {s[:24]}{'...' if len(s) > 24 else ''} is out of range")
    return v


def _int(s: str) -> int:
    if len(s) > 20:
        raise _BadNumberError(f"the integer {s[:24]}... is out of range (|n| <= 2^63 - 1)")
    v = int(s)
    if abs(v) > MAX_INT:
        raise _BadNumberError(f"the integer {s} is out of range (|n| <= 2^63 - 1)")
    return v


def decode(body: bytes) -> dict[str, Any]:
    """The message object of one frame body, with a string ``type``.

    A number JSON cannot hold as a finite double (``1e400``), an integer beyond
    64 bits or ``NaN`` / ``Infinity`` is refused as ``bad_message``.
    """
    try:
        obj = json.loads(
            body.decode("utf-8"), parse_constant=_no_constant, parse_float=_float, parse_int=_int
        )
    except _BadNumberError as exc:
        raise ProtocolError("bad_message", str(exc)) from None
    except UnicodeDecodeError:
        raise ProtocolError("bad_json", "frame is not UTF-8") from None
    except (json.JSONDecodeError, RecursionError, ValueError) as exc:
        raise ProtocolError("bad_json", f"frame is not JSON: {exc}") from None
    if not isinstance(obj, dict):
        raise ProtocolError("bad_message", "a message must be a JSON object")
    kind = obj.get("type")
    if not isinstance(kind, str):
        raise ProtocolError("bad_message", "a message needs a string 'type'")
    return obj


def _bad(exc: CodecError, what: str) -> ProtocolError:
    return ProtocolError("bad_message", f"{what}: {exc}")


# --- handshake -------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Hello:
    """A client's first message: who it is and its proof (the team's or the observers' token)."""

    role: str  # "robot" or "observer"
    side: Side | None
    number: int | None
    token: str
    name: str
    version: int


def _string(msg: dict[str, Any], key: str, limit: int, required: bool) -> str:
    if key not in msg:
        if required:
            raise ProtocolError("bad_message", f"a hello needs '{key}'")
        return ""
    v = msg[key]
    if type(v) is not str or len(v) > limit:
        raise ProtocolError("bad_message", f"'{key}' must be a string of at most {limit} characters")
    return v


def parse_hello(msg: dict[str, Any]) -> Hello:
    """The first message, checked as ``docs/protocol.md`` states it."""
    if msg.get("type") != "hello":
        raise ProtocolError("expected_hello", "the first message must be a 'hello'")
    if "version" not in msg:
        raise ProtocolError("bad_message", "a hello needs 'version'")
    version = msg["version"]
    if type(version) is not int:
        raise ProtocolError("bad_message", f"'version' must be an integer, got {version!r}")
    if version != PROTOCOL_VERSION:
        raise ProtocolError(
            "bad_version", f"protocol version {version} is not supported (server speaks {PROTOCOL_VERSION})"
        )
    if "role" not in msg:
        raise ProtocolError("bad_message", "a hello needs 'role' ('robot' or 'observer')")
    role = msg["role"]
    if role not in ("robot", "observer") or type(role) is not str:
        raise ProtocolError("bad_message", "'role' must be 'robot' or 'observer'")
    token = _string(msg, "token", 256, True)
    name = _string(msg, "name", 128, False)
    if role == "observer":
        return Hello("observer", None, None, token, name, version)
    if "team" not in msg or "robot" not in msg:
        raise ProtocolError("bad_message", "a robot's hello needs 'team' and 'robot'")
    team = msg["team"]
    if team not in ("home", "away") or type(team) is not str:
        raise ProtocolError("bad_message", "'team' must be 'home' or 'away'")
    number = msg["robot"]
    if type(number) is not int or not 1 <= number <= 99:
        raise ProtocolError("bad_message", "'robot' must be an integer robot number 1..99")
    return Hello("robot", Side(team), number, token, name, version)


def hello(side: Side, number: int, token: str, name: str = "") -> dict[str, Any]:
    return {
        "type": "hello",
        "version": PROTOCOL_VERSION,
        "role": "robot",
        "team": side.value,
        "robot": number,
        "token": token,
        "name": name,
    }


def observer_hello(token: str, name: str = "") -> dict[str, Any]:
    return {"type": "hello", "version": PROTOCOL_VERSION, "role": "observer", "token": token, "name": name}


def error(code: str, message: str, seq: int | None = None) -> dict[str, Any]:
    out: dict[str, Any] = {"type": "error", "code": code, "message": message}
    if seq is not None:
        out["seq"] = seq
    return out


def bye(code: str, reason: str) -> dict[str, Any]:
    return {"type": "bye", "code": code, "reason": reason}


# --- the match (welcome) -----------------------------------------------------------------


def robot_seed_sequence(seed: int, index: int) -> np.random.SeedSequence:
    """The seed sequence of the ``index``-th robot's brain: the in-process match's own
    (:func:`soccermdp.domain.sim.match.match_streams`: child ``index`` of child 2 of the match seed)."""
    return np.random.SeedSequence(seed, spawn_key=(2, index))


def seeds_json(seed: int, index: int) -> dict[str, Any]:
    """The welcome's seed members for one robot: decimal strings, exact in any language."""
    ss = robot_seed_sequence(seed, index)
    return {
        "seed": str(int(ss.generate_state(1, np.uint64)[0])),
        "seed_sequence": {"entropy": str(seed), "spawn_key": [2, index]},
    }


def rng_from_welcome(msg: dict[str, Any]) -> np.random.Generator | None:
    """The brain generator the welcome seeds (numpy's, as in process), or None without seeds."""
    ss = msg.get("seed_sequence")
    if isinstance(ss, dict):
        entropy, key = ss.get("entropy"), ss.get("spawn_key")
        if isinstance(entropy, str) and entropy.isdigit() and isinstance(key, list):
            spawn = tuple(k for k in key if type(k) is int and k >= 0)
            if len(spawn) == len(key):
                return np.random.default_rng(np.random.SeedSequence(int(entropy), spawn_key=spawn))
    seed = msg.get("seed")
    if isinstance(seed, str) and seed.isdigit():
        return np.random.default_rng(int(seed))
    return None


def match_json(
    spec: SimSpec,
    preset_name: str,
    keys: Sequence[RobotKey],
    duration: float,
    decision_period: float,
    timing: str,
    think_timeout: float,
    cpu_factor: float,
) -> dict[str, Any]:
    """Everything a client needs to play the match without reading our code (the welcome's ``match``)."""
    f = spec.field
    pa = own_penalty_area(f)
    b = spec.body
    return {
        "preset": preset_name,
        "robots": {s.value: [k.number for k in keys if k.side is s] for s in (Side.HOME, Side.AWAY)},
        "goalie": 1,
        "halves": 2,
        "half_duration": 0.5 * duration,
        "duration": duration,
        "decision_period": decision_period,
        "timing": timing,
        "think_timeout": think_timeout,
        "cpu_factor": cpu_factor,
        "physics_hz": spec.physics_hz,
        "field": {
            "length": f.length,
            "width": f.width,
            "goal_width": f.goal_width,
            "goal_depth": spec.goal_depth,
            "border": spec.border,
            "post_radius": spec.post_radius,
            "centre_circle_radius": f.centre_circle_radius,
            "penalty_area": {"depth": pa.front - pa.goal_line, "width": 2.0 * pa.half_width},
        },
        "ball": {"radius": spec.ball.radius, "deceleration": spec.ball.deceleration},
        "body": BODY.encode(b),
        "kick": {
            "distances": list(spec.kicks),
            "max_distance": spec.max_kick,
            "zone_x": list(b.kick_zone_x),
            "zone_y": b.kick_zone_y,
            "duration": b.kick_duration,
            "strike_after": b.kick_duration * spec.kick_strike,
            "strike_margin": spec.kick_reach_margin,
        },
    }


# --- perception (server -> robot) ----------------------------------------------------


def perception_json(p: Perception) -> dict[str, Any]:
    """The ``perception`` object of a perception message: every field of the type (own frame)."""
    return PERCEPTION.encode(p)


def perception_from(o: Any) -> Perception:
    """Inverse of :func:`perception_json` (what a Python robot client does)."""
    try:
        return PERCEPTION.decode(o, "perception")
    except CodecError as exc:
        raise _bad(exc, "malformed perception") from None


# --- command (robot -> server) -------------------------------------------------------


def command_json(c: RobotCommand) -> dict[str, Any]:
    return COMMAND.encode(c)


def command_from(o: Any) -> RobotCommand:
    """A validated :class:`RobotCommand` (every member required); the engine clips it to the body."""
    try:
        c = COMMAND.decode(o, "command")
    except CodecError as exc:
        raise _bad(exc, "malformed command") from None
    for name, v in (("vx", c.vx), ("vy", c.vy), ("omega", c.omega)):
        if abs(v) > MAX_SPEED:
            raise ProtocolError(
                "bad_message", f"'command.{name}' is out of range (|{name}| <= {MAX_SPEED:g})"
            )
    if c.kick is not None and not 0.0 < c.kick.distance <= MAX_KICK:
        raise ProtocolError("bad_message", f"'command.kick.distance' must lie in (0, {MAX_KICK:g}]")
    return c


def annotation_json(a: Annotation) -> dict[str, Any]:
    """The annotation's JSON form (the match log's, in the team frame and unrounded)."""
    return ANNOTATION.encode(a)


def annotation_from(o: Any) -> Annotation:
    """A validated :class:`Annotation`; raises ``bad_annotation`` (the caller keeps the command)."""
    try:
        a = ANNOTATION.decode(o, "annotation")
    except CodecError as exc:
        raise ProtocolError("bad_annotation", f"annotation dropped: {exc}") from None
    problem = annotation_problem(a)
    if problem is not None:
        raise ProtocolError("bad_annotation", f"annotation dropped: {problem}")
    return a


def reply_json(seq: int, command: RobotCommand, annotation: Annotation | None) -> dict[str, Any]:
    """A ``command`` message answering perception ``seq``."""
    out: dict[str, Any] = {"type": "command", "seq": seq, "command": command_json(command)}
    if annotation is not None and annotation != NO_ANNOTATION:
        out["annotation"] = annotation_json(annotation)
    return out


def seq_of(msg: dict[str, Any]) -> int:
    """A command's ``seq``: required, an integer."""
    if "seq" not in msg:
        raise ProtocolError("bad_message", "a command needs 'seq'")
    seq = msg["seq"]
    if type(seq) is not int:
        raise ProtocolError("bad_message", f"'seq' must be an integer, got {seq!r}")
    return seq
