"""The robot protocol: versioned messages between the engine and robot processes.

Wire format (``docs/protocol.md`` is the normative description): every
message is a *frame*, a 4-byte big-endian unsigned length ``N`` followed by
``N`` bytes of UTF-8 JSON encoding one object with a ``"type"`` key.  JSON
rather than a binary format because a robot team must be able to write a
client in any language from the document alone; the length prefix makes
framing trivial and lets the server refuse an oversized frame before
reading it.  No pickle, ever: a message is data, never code.

This module is pure: encoding, decoding and validation only, no sockets.
"""

from __future__ import annotations

import json
import math
import struct
from dataclasses import dataclass
from typing import Any

from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import (
    Annotation,
    GamePhase,
    KickCandidate,
    KickCommand,
    Perception,
    RobotCommand,
    SeenRobot,
    Side,
)

PROTOCOL_VERSION = 1
#: Largest frame either side accepts (bytes of JSON), unless configured otherwise.
MAX_FRAME = 65_536
HEADER = struct.Struct(">I")

#: Largest walk velocity (m/s, rad/s) and kick distance (m) a command may carry.
MAX_SPEED = 100.0
MAX_KICK = 100.0


class ProtocolError(ValueError):
    """A message that breaks the protocol; ``code`` is sent back in the error message."""

    def __init__(self, code: str, message: str) -> None:
        self.code = code
        super().__init__(message)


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


def decode(body: bytes) -> dict[str, Any]:
    """The message object of one frame body, with a string ``type``."""
    try:
        obj = json.loads(body.decode("utf-8"), parse_constant=_no_constant)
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


def _no_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def _finite(what: str, v: Any, limit: float = math.inf) -> float:
    """``v`` as a float; a :class:`ProtocolError` naming ``what`` unless a finite number within limit."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ProtocolError("bad_message", f"'{what}' must be a finite number")
    if abs(v) > limit:
        raise ProtocolError("bad_message", f"'{what}' is out of range (|{what}| <= {limit:g})")
    return float(v)


def _num(obj: dict[str, Any], key: str, limit: float = math.inf) -> float:
    """Member ``key`` of ``obj`` (0 when absent) as a finite float."""
    return _finite(key, obj.get(key, 0.0), limit)


# --- handshake -------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Hello:
    """A client's first message: who it is and its proof (the team's token)."""

    role: str  # "robot" or "observer"
    side: Side | None
    number: int | None
    token: str
    name: str
    version: int


def parse_hello(msg: dict[str, Any]) -> Hello:
    if msg.get("type") != "hello":
        raise ProtocolError("expected_hello", "the first message must be a 'hello'")
    version = msg.get("version")
    if version != PROTOCOL_VERSION:
        raise ProtocolError(
            "bad_version", f"protocol version {version!r} is not supported (server speaks {PROTOCOL_VERSION})"
        )
    role = msg.get("role", "robot")
    if role not in ("robot", "observer"):
        raise ProtocolError("bad_message", "'role' must be 'robot' or 'observer'")
    token = msg.get("token", "")
    if not isinstance(token, str) or len(token) > 256:
        raise ProtocolError("bad_message", "'token' must be a string")
    name = msg.get("name", "")
    if not isinstance(name, str) or len(name) > 128:
        raise ProtocolError("bad_message", "'name' must be a short string")
    if role == "observer":
        return Hello("observer", None, None, token, name, version)
    team = msg.get("team")
    if team not in ("home", "away"):
        raise ProtocolError("bad_message", "'team' must be 'home' or 'away'")
    number = msg.get("robot")
    if isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= 99:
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


def error(code: str, message: str) -> dict[str, Any]:
    return {"type": "error", "code": code, "message": message}


# --- perception (server -> robot) ----------------------------------------------------


def _robot_json(r: SeenRobot) -> dict[str, Any]:
    return {
        "number": r.number,
        "pose": [r.pose.x, r.pose.y, r.pose.theta],
        "goalie": r.goalie,
        "penalised": r.penalised,
    }


def perception_json(p: Perception) -> dict[str, Any]:
    """The ``perception`` object of a perception message (the robot's own frame)."""
    return {
        "time": p.time,
        "phase": p.phase.value,
        "me": _robot_json(p.me),
        "teammates": [_robot_json(r) for r in p.teammates],
        "opponents": [_robot_json(r) for r in p.opponents],
        "ball": None if p.ball is None else [p.ball.x, p.ball.y],
        "ball_velocity": [p.ball_velocity.x, p.ball_velocity.y],
        "our_kickoff": p.our_kickoff,
        "score": [p.score_ours, p.score_theirs],
    }


def _robot_from(o: Any) -> SeenRobot:
    if not isinstance(o, dict):
        raise ProtocolError("bad_message", "a robot must be an object")
    pose = o.get("pose")
    if not (isinstance(pose, list) and len(pose) == 3):
        raise ProtocolError("bad_message", "a robot's 'pose' must be [x, y, theta]")
    x, y, th = (_finite("pose", v) for v in pose)
    number = o.get("number")
    if isinstance(number, bool) or not isinstance(number, int):
        raise ProtocolError("bad_message", "a robot's 'number' must be an integer")
    return SeenRobot(number, Pose(x, y, th), bool(o.get("goalie", False)), bool(o.get("penalised", False)))


def perception_from(o: Any) -> Perception:
    """Inverse of :func:`perception_json` (what a Python robot client does)."""
    if not isinstance(o, dict):
        raise ProtocolError("bad_message", "'perception' must be an object")
    try:
        ball = o.get("ball")
        bv = o.get("ball_velocity", [0.0, 0.0])
        score = o.get("score", [0, 0])
        return Perception(
            time=_num(o, "time"),
            phase=GamePhase(o.get("phase")),
            me=_robot_from(o.get("me")),
            teammates=tuple(_robot_from(r) for r in o.get("teammates", [])),
            opponents=tuple(_robot_from(r) for r in o.get("opponents", [])),
            ball=None if ball is None else Point(float(ball[0]), float(ball[1])),
            ball_velocity=Point(float(bv[0]), float(bv[1])),
            our_kickoff=bool(o.get("our_kickoff", False)),
            score_ours=int(score[0]),
            score_theirs=int(score[1]),
        )
    except (TypeError, ValueError, IndexError, KeyError) as exc:
        if isinstance(exc, ProtocolError):
            raise
        raise ProtocolError("bad_message", f"malformed perception: {exc}") from None


# --- command (robot -> server) -------------------------------------------------------


def command_json(c: RobotCommand) -> dict[str, Any]:
    return {
        "vx": c.vx,
        "vy": c.vy,
        "omega": c.omega,
        "kick": None if c.kick is None else {"distance": c.kick.distance},
    }


def command_from(o: Any) -> RobotCommand:
    """A validated :class:`RobotCommand`; the engine clips it to the body's limits."""
    if not isinstance(o, dict):
        raise ProtocolError("bad_message", "'command' must be an object")
    kick = o.get("kick")
    k: KickCommand | None = None
    if kick is not None:
        if not isinstance(kick, dict):
            raise ProtocolError("bad_message", "'kick' must be null or an object")
        d = _num(kick, "distance", MAX_KICK)
        if d <= 0.0:
            raise ProtocolError("bad_message", "'distance' of a kick must be > 0")
        k = KickCommand(d)
    return RobotCommand(_num(o, "vx", MAX_SPEED), _num(o, "vy", MAX_SPEED), _num(o, "omega", MAX_SPEED), k)


def _cand_json(c: KickCandidate | None) -> list[float] | None:
    return None if c is None else [c.target.x, c.target.y, c.q]


def annotation_json(a: Annotation) -> dict[str, Any]:
    return {
        "role": a.role,
        "kicks": [[k.target.x, k.target.y, k.q] for k in a.kicks],
        "chosen_kick": _cand_json(a.chosen_kick),
        "opponent_kick": _cand_json(a.opponent_kick),
        "positioning_target": None
        if a.positioning_target is None
        else [a.positioning_target.x, a.positioning_target.y],
        "mode": a.mode,
    }


def _cand_from(v: Any) -> KickCandidate | None:
    if v is None:
        return None
    if not (isinstance(v, list) and len(v) == 3):
        raise ProtocolError("bad_message", "a kick candidate must be [x, y, q]")
    x, y, q = (_finite("kick candidate", e) for e in v)
    return KickCandidate(Point(x, y), q)


MAX_CANDIDATES = 4096


def annotation_from(o: Any) -> Annotation:
    """A validated :class:`Annotation` (absent means an empty one)."""
    if o is None:
        return Annotation(role="?")
    if not isinstance(o, dict):
        raise ProtocolError("bad_message", "'annotation' must be an object")
    role = o.get("role", "?")
    if not isinstance(role, str) or len(role) > 4:
        raise ProtocolError("bad_message", "'role' must be a one-letter string")
    kicks = o.get("kicks", [])
    if not isinstance(kicks, list) or len(kicks) > MAX_CANDIDATES:
        raise ProtocolError("bad_message", f"'kicks' must be a list of at most {MAX_CANDIDATES}")
    cands = tuple(c for c in (_cand_from(k) for k in kicks) if c is not None)
    target = o.get("positioning_target")
    pt: Point | None = None
    if target is not None:
        if not (isinstance(target, list) and len(target) == 2):
            raise ProtocolError("bad_message", "'positioning_target' must be [x, y] or null")
        pt = Point(_finite("positioning_target", target[0]), _finite("positioning_target", target[1]))
    mode = o.get("mode")
    if mode is not None and (not isinstance(mode, str) or len(mode) > 16):
        raise ProtocolError("bad_message", "'mode' must be a short string (e.g. 'attack', 'defend') or null")
    chosen = _cand_from(o.get("chosen_kick"))
    theirs = _cand_from(o.get("opponent_kick"))
    return Annotation(role, cands, chosen, theirs, pt, mode)
