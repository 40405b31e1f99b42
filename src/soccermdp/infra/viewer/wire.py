"""The page <-> server protocol besides the log-shaped messages of :mod:`.adapter`.

Server to page, also JSON text messages:

* ``{"type": "status", "mode": "live"|"replay", "paused": bool, "speed": 1|2|10|0,
  "t0": float|null, "t1": float|null, "finished": bool}`` (``speed`` 0 means as fast as
  possible; ``t0``/``t1`` the replay's time range);
* ``{"type": "reset", "t": float}``: forget frames, decisions and events (a replay seek);
  what is true at ``t`` follows.

Page to server: ``{"cmd": "play"}``, ``{"cmd": "pause"}``, ``{"cmd": "step"}``,
``{"cmd": "speed", "value": 1|2|10|0}``, ``{"cmd": "seek", "t": seconds}`` (replay only).
Anything else is ignored: the page is read-only, it cannot change the match.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

#: The speeds the page offers; 0 = as fast as possible.
SPEEDS: tuple[float, ...] = (1.0, 2.0, 10.0, 0.0)
MAX_SPEED = 0.0


@dataclass(frozen=True, slots=True)
class Command:
    """One control request from a page."""

    cmd: str  # play, pause, step, speed, seek
    value: float = 0.0


def parse_command(text: str) -> Command | None:
    """The command in a page's message, or None for anything malformed (ignored)."""
    try:
        obj: Any = json.loads(text)
    except (json.JSONDecodeError, RecursionError):
        return None
    if not isinstance(obj, dict):
        return None
    cmd = obj.get("cmd")
    if cmd in ("play", "pause", "step"):
        return Command(cmd)
    if cmd == "speed":
        v = obj.get("value")
        if isinstance(v, (int, float)) and not isinstance(v, bool) and float(v) in SPEEDS:
            return Command("speed", float(v))
        return None
    if cmd == "seek":
        t = obj.get("t")
        if isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t):
            return Command("seek", float(t))
    return None


@dataclass(frozen=True, slots=True)
class Status:
    mode: str
    paused: bool
    speed: float
    t0: float | None = None
    t1: float | None = None
    finished: bool = False

    def message(self) -> dict[str, Any]:
        return {
            "type": "status",
            "mode": self.mode,
            "paused": self.paused,
            "speed": self.speed,
            "t0": self.t0,
            "t1": self.t1,
            "finished": self.finished,
        }
