"""The match log: gzip'd JSON lines, written as the match runs (format: ``docs/log-format.md``).

The writer is a :class:`~soccermdp.domain.sim.match.MatchSink`.  It buffers
lines and hands them to gzip with ``Z_SYNC_FLUSH`` about every simulated
second, so a crash loses at most the last second and everything before it
decompresses.  The output is byte-identical for identical matches: the gzip
header carries no file name and no time stamp, floats are rounded to 0.1 mm.

The reader tolerates a truncated file: it returns every complete line.
"""

from __future__ import annotations

import gzip
import json
import logging
import zlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import IO, Any

from soccermdp import __version__
from soccermdp.domain.codec import codec
from soccermdp.domain.sim.guard import checked_annotation
from soccermdp.domain.sim.match import Decision, MatchHeader, MatchResult
from soccermdp.domain.sim.state import Event, SimState
from soccermdp.domain.sim.types import Annotation, RobotKey

log = logging.getLogger("soccermdp.brains")

FORMAT = "soccermdp-match-log"
VERSION = 1
_DIGITS = 4


def _r(v: float) -> float:
    return round(v, _DIGITS)


ANNOTATION = codec(Annotation, omit_defaults=True)
_NO_VALUE = frozenset({"value"})


def annotation_json(a: Annotation, sign: float, with_value: bool = False) -> dict[str, Any]:
    """An annotation in the world frame (``sign`` -1 mirrors a team frame that attacks -x).

    The JSON form is the contract's (:mod:`soccermdp.domain.codec`), floats rounded to 0.1 mm;
    the value grid only when ``with_value``.
    """
    world = a if sign > 0 else a.mirrored()
    return ANNOTATION.encode(world, _r, frozenset() if with_value else _NO_VALUE)


def header_json(h: MatchHeader) -> dict[str, Any]:
    c = h.config
    spec = c.spec
    return {
        "type": "header",
        "format": FORMAT,
        "version": VERSION,
        "package": __version__,
        "home": h.home,
        "away": h.away,
        "seed": c.seed,
        "options": {
            "field": c.preset_name,
            "robots": spec.robots_per_team,
            "duration": c.duration,
            "noise": c.noise.name,
            "decision_period": c.decision_period,
            "frame_period": c.frame_period,
            "physics_hz": spec.physics_hz,
            **({"placement": c.placement} if c.placement > 0.0 else {}),
        },
        "field": {
            "length": spec.field.length,
            "width": spec.field.width,
            "goal_width": spec.field.goal_width,
            "centre_circle_radius": spec.field.centre_circle_radius,
            "border": spec.border,
            "goal_depth": spec.goal_depth,
            "kicks": list(spec.kicks),
            "robot_radius": spec.body.radius,
            "ball_radius": spec.ball.radius,
        },
        "noise": {
            "perception": {f.name: getattr(c.noise.perception, f.name) for f in fields(c.noise.perception)},
            "actuation": {f.name: getattr(c.noise.actuation, f.name) for f in fields(c.noise.actuation)},
        },
        "robots": [[k.side.value, k.number] for k in h.robots],
    }


def frame_json(s: SimState) -> dict[str, Any]:
    g, b = s.game, s.ball
    return {
        "type": "frame",
        "t": _r(s.time),
        "phase": g.phase.value,
        "half": g.half,
        "clock": _r(g.clock),
        "score": [g.score_home, g.score_away],
        "ball": [_r(b.x), _r(b.y), _r(b.vx), _r(b.vy)],
        "robots": [[_r(r.x), _r(r.y), _r(r.theta), 1 if r.kick_left > 0.0 else 0] for r in s.robots],
    }


def event_json(e: Event) -> dict[str, Any]:
    out: dict[str, Any] = {"type": "event", "t": _r(e.time), "kind": e.kind}
    if e.side is not None:
        out["side"] = e.side.value
    if e.number is not None:
        out["number"] = e.number
    if e.x is not None and e.y is not None:
        out["x"], out["y"] = _r(e.x), _r(e.y)
    if e.detail:
        out["detail"] = e.detail
    return out


#: A robot's value grid is written at most this often (simulated s): it is large.
VALUE_PERIOD = 1.0


def value_due(last: float | None, t: float) -> bool:
    """Whether a robot whose value grid was last written at ``last`` gets one written at ``t``."""
    return last is None or t - last >= VALUE_PERIOD - 1e-9


def with_finite_value(rule: Callable[[Decision], bool]) -> Callable[[Decision], bool]:
    """``rule``, asked only about decisions whose value grid is finite (others get none written)."""

    def check(d: Decision) -> bool:
        v = d.annotation.value
        return v is not None and v.finite() and rule(d)

    return check


ALL_VALUES = with_finite_value(lambda d: True)


_reported: set[tuple[str, int]] = set()


def _report(d: Decision, problem: str) -> None:
    """A bad annotation of an in-process brain: logged once per robot (per process)."""
    who = (d.key.side.value, d.key.number)
    if who not in _reported and len(_reported) < 10_000:
        _reported.add(who)
        log.warning("%s %d: %s (logged once)", who[0], who[1], problem)


def decisions_json(
    t: float, ds: Sequence[Decision], with_value: Callable[[Decision], bool] | None = None
) -> dict[str, Any]:
    """The decisions of one instant; ``with_value(d)`` says whose value grid to include.

    ``with_value`` is asked only about decisions that carry a value grid; a grid with a
    non-finite number is never written (:func:`with_finite_value` wraps a rule so).
    """
    robots = []
    for d in ds:
        c = d.command
        ann, problem = checked_annotation(d.annotation)
        if problem is not None:
            _report(d, problem)
            d = Decision(d.key, d.command, ann, d.sign)
        grid = with_value is not None and ann.value is not None and with_value(d)
        rec = annotation_json(ann, d.sign, grid)
        rec["robot"] = [d.key.side.value, d.key.number]
        rec["cmd"] = [_r(c.vx), _r(c.vy), _r(c.omega), None if c.kick is None else _r(c.kick.distance)]
        robots.append(rec)
    return {"type": "decisions", "t": _r(t), "robots": robots}


def end_json(result: MatchResult) -> dict[str, Any]:
    return {
        "type": "end",
        "score": list(result.score),
        "sim_time": _r(result.sim_time),
        "duration": result.duration,
    }


class LogWriter:
    """A match sink writing the log to ``path`` (opened at once, so a bad path fails before the match)."""

    def __init__(self, path: str | Path, compresslevel: int = 6) -> None:
        self.path = Path(path)
        self._raw: IO[bytes] = open(self.path, "wb")  # noqa: SIM115 - closed in finish/close
        self._gz = gzip.GzipFile(
            filename="", mode="wb", fileobj=self._raw, mtime=0, compresslevel=compresslevel
        )
        self._lines: list[str] = []
        self._closed = False
        self._value_at: dict[RobotKey, float] = {}  # when each robot's value grid was last written

    def _add(self, obj: dict[str, Any]) -> None:
        self._lines.append(json.dumps(obj, separators=(",", ":"), allow_nan=False))

    def start(self, header: MatchHeader) -> None:
        self._add(header_json(header))
        self.flush()

    def frame(self, state: SimState) -> None:
        self._add(frame_json(state))

    def events(self, events: Sequence[Event]) -> None:
        for e in events:
            self._add(event_json(e))

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None:
        def due(d: Decision) -> bool:
            if not value_due(self._value_at.get(d.key), time):
                return False
            self._value_at[d.key] = time
            return True

        self._add(decisions_json(time, decisions, with_finite_value(due)))

    def flush(self) -> None:
        if self._lines:
            self._gz.write(("\n".join(self._lines) + "\n").encode())
            self._lines.clear()
        self._gz.flush(zlib.Z_SYNC_FLUSH)
        self._raw.flush()

    def finish(self, result: MatchResult) -> None:
        self._add(end_json(result))
        self.close()

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self._lines:
            self._gz.write(("\n".join(self._lines) + "\n").encode())
            self._lines.clear()
        self._gz.close()
        self._raw.close()


@dataclass
class MatchLog:
    """A log as read back: one list per line type, in file order."""

    header: dict[str, Any] | None = None
    frames: list[dict[str, Any]] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    decisions: list[dict[str, Any]] = field(default_factory=list)
    end: dict[str, Any] | None = None
    #: False when the file stopped early (crash, copy in progress, corrupt tail).
    complete: bool = False


def decompress(data: bytes) -> tuple[bytes, bool]:
    """What decompresses of a (possibly truncated or damaged) log, and whether the gzip stream ended.

    A damaged stream gives everything before the damage (a log is flushed about every second).
    """
    d = zlib.decompressobj(16 + zlib.MAX_WBITS)
    try:
        out = d.decompress(data)
    except zlib.error:
        d = zlib.decompressobj(16 + zlib.MAX_WBITS)
        parts: list[bytes] = []
        for k in range(0, len(data), 4096):
            try:
                parts.append(d.decompress(data[k : k + 4096]))
            except zlib.error:
                break
        return b"".join(parts), False
    return out, d.eof


def log_lines(data: bytes) -> tuple[list[bytes], bool]:
    """The complete lines of a log file's bytes, and whether the file is whole (gzip end, last newline)."""
    text, whole = decompress(data)
    lines = text.split(b"\n")
    if lines[-1] != b"":
        whole = False  # the last line was cut off
    return lines[:-1], whole


def read_lines(path: str | Path) -> tuple[list[bytes], bool]:
    """The complete lines of the gzip'd file at ``path`` (undecoded), and whether it ended cleanly.

    A truncated file gives the lines before the damage; a partial last line is left out.
    """
    with open(path, "rb") as raw:
        return log_lines(raw.read())


def read_log(path: str | Path) -> MatchLog:
    """Every complete line of the log at ``path`` (a truncated file gives what is there)."""
    lines, whole = read_lines(path)
    log = MatchLog()
    for line in lines:
        try:
            obj = json.loads(line)
        except (json.JSONDecodeError, UnicodeDecodeError):
            whole = False
            break
        kind = obj.get("type") if isinstance(obj, dict) else None
        if kind == "header":
            log.header = obj
        elif kind == "frame":
            log.frames.append(obj)
        elif kind == "event":
            log.events.append(obj)
        elif kind == "decisions":
            log.decisions.append(obj)
        elif kind == "end":
            log.end = obj
    log.complete = whole and log.end is not None
    return log
