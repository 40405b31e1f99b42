"""Where a match starts: the standard kick-off set-up, or a scripted situation.

A scenario (JSON, world frame: HOME attacks +x in the first half) fixes the
ball, the robots and the game state, so tests and experiments can start a
match from any situation.  Parsing is strict and names the offending key::

    {"phase": "playing", "half": 1, "kickoff": "home", "score": [0, 0],
     "clock": 0.0, "ball": [0.5, 0.2], "ball_velocity": [0.0, 0.0],
     "home": [{"number": 1, "pose": [-2.7, 0.0, 0.0]}, ...],
     "away": [{"number": 1, "pose": [2.7, 0.0, 3.14159]}, ...]}

Only ``ball`` is required.  A team left out stands at its standard kick-off
poses; ``phase`` defaults to ``playing``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from soccermdp.domain.frame import Pose, wrap_angle
from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.engine import to_world_pose
from soccermdp.domain.sim.spec import MAX_ROBOTS, SimSpec
from soccermdp.domain.sim.state import BallState, GameState, RobotState, SimState, attacks_positive_x
from soccermdp.domain.sim.types import GamePhase, RobotKey, Side
from soccermdp.errors import InputError

SCENARIO_KEYS = ("phase", "half", "kickoff", "score", "clock", "ball", "ball_velocity", "home", "away")
ROBOT_KEYS = ("number", "pose")


@dataclass(frozen=True, slots=True)
class Scenario:
    """A starting situation (world frame)."""

    ball: tuple[float, float]
    ball_velocity: tuple[float, float] = (0.0, 0.0)
    phase: GamePhase = GamePhase.PLAYING
    half: int = 1
    kickoff: Side = Side.HOME
    score: tuple[int, int] = (0, 0)
    clock: float = 0.0
    #: (number, pose) per robot; None: the team's standard kick-off poses.
    home: tuple[tuple[int, Pose], ...] | None = None
    away: tuple[tuple[int, Pose], ...] | None = None


def _number(key: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(float(v)):
        raise InputError(key, f"expected a finite number, got {v!r}")
    return float(v)


def _integer(key: str, v: Any) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise InputError(key, f"expected an integer, got {v!r}")
    return v


def _pair(key: str, v: Any) -> tuple[float, float]:
    if not isinstance(v, list) or len(v) != 2:
        raise InputError(key, "expected [x, y]")
    return _number(f"{key}[0]", v[0]), _number(f"{key}[1]", v[1])


def _team(key: str, v: Any) -> tuple[tuple[int, Pose], ...]:
    if not isinstance(v, list):
        raise InputError(key, "expected a list of robots")
    if len(v) > MAX_ROBOTS:
        raise InputError(key, f"at most {MAX_ROBOTS} robots")
    out: list[tuple[int, Pose]] = []
    for k, r in enumerate(v):
        rk = f"{key}[{k}]"
        if not isinstance(r, dict):
            raise InputError(rk, "expected an object with number and pose")
        for name in r:
            if name not in ROBOT_KEYS:
                raise InputError(f"{rk}.{name}", "unknown key")
        if "number" not in r or "pose" not in r:
            raise InputError(rk, "needs number and pose")
        num = _integer(f"{rk}.number", r["number"])
        pose = r["pose"]
        if not isinstance(pose, list) or len(pose) not in (2, 3):
            raise InputError(f"{rk}.pose", "expected [x, y] or [x, y, theta]")
        vals = [_number(f"{rk}.pose[{j}]", x) for j, x in enumerate(pose)]
        out.append((num, Pose(vals[0], vals[1], vals[2] if len(vals) == 3 else 0.0)))
    return tuple(out)


def parse_scenario(obj: Any) -> Scenario:
    """A :class:`Scenario` from a decoded JSON object; :class:`InputError` names the bad key."""
    if not isinstance(obj, dict):
        raise InputError("scenario", "expected a JSON object")
    for name in obj:
        if name not in SCENARIO_KEYS:
            raise InputError(name, f"unknown key (known: {', '.join(SCENARIO_KEYS)})")
    if "ball" not in obj:
        raise InputError("ball", "missing: a scenario needs the ball position [x, y]")
    ball = _pair("ball", obj["ball"])
    bvel = _pair("ball_velocity", obj["ball_velocity"]) if "ball_velocity" in obj else (0.0, 0.0)
    phase = GamePhase.PLAYING
    if "phase" in obj:
        try:
            phase = GamePhase(obj["phase"])
        except ValueError:
            known = ", ".join(p.value for p in GamePhase)
            raise InputError("phase", f"unknown phase {obj['phase']!r} (known: {known})") from None
    half = _integer("half", obj.get("half", 1))
    if half not in (1, 2):
        raise InputError("half", f"must be 1 or 2, got {half}")
    kickoff = Side.HOME
    if "kickoff" in obj:
        try:
            kickoff = Side(obj["kickoff"])
        except ValueError:
            raise InputError("kickoff", f"expected 'home' or 'away', got {obj['kickoff']!r}") from None
    score = (0, 0)
    if "score" in obj:
        s = obj["score"]
        if not isinstance(s, list) or len(s) != 2:
            raise InputError("score", "expected [home, away]")
        score = (_integer("score[0]", s[0]), _integer("score[1]", s[1]))
        if min(score) < 0:
            raise InputError("score", "goals cannot be negative")
    clock = _number("clock", obj.get("clock", 0.0))
    if clock < 0.0:
        raise InputError("clock", "must be >= 0")
    home = _team("home", obj["home"]) if "home" in obj else None
    away = _team("away", obj["away"]) if "away" in obj else None
    return Scenario(ball, bvel, phase, half, kickoff, score, clock, home, away)


def _robots(side: Side, poses: tuple[tuple[int, Pose], ...]) -> list[RobotState]:
    return [
        RobotState(RobotKey(side, num), p.x, p.y, p.theta) for num, p in sorted(poses, key=lambda t: t[0])
    ]


def _standard(
    spec: SimSpec, side: Side, half: int, kickoff: Side, initial: bool
) -> tuple[tuple[int, Pose], ...]:
    attacks_pos = attacks_positive_x(side, half)
    poses = rules.initial_poses(spec) if initial else rules.kickoff_poses(spec, side is kickoff)
    return tuple((k + 1, to_world_pose(p, attacks_pos)) for k, p in enumerate(poses))


def initial_state(spec: SimSpec, duration: float, kickoff: Side = Side.HOME) -> SimState:
    """A match about to start: INITIAL, robots on their side lines, ball on the centre spot.

    ``duration`` is the total playing time; each half lasts half of it.
    """
    game = GameState(
        phase=GamePhase.INITIAL, half_duration=0.5 * duration, kickoff=kickoff, first_kickoff=kickoff
    )
    robots = [
        *_robots(Side.HOME, _standard(spec, Side.HOME, 1, kickoff, True)),
        *_robots(Side.AWAY, _standard(spec, Side.AWAY, 1, kickoff, True)),
    ]
    return SimState(0, 0.0, game, BallState(), tuple(robots))


#: Heading scatter (rad) per metre of placement scatter: 5 cm of placement, about 6 degrees.
PLACEMENT_TURN_PER_M = 2.0


def placed(state: SimState, sd: float, rng: np.random.Generator) -> SimState:
    """``state`` with every robot put down by hand: x, y += N(0, sd), heading += N(0, 2 sd / m).

    Three draws per robot in the state's robot order; ``sd = 0`` returns ``state`` itself.
    """
    if sd <= 0.0:
        return state
    z = rng.standard_normal((len(state.robots), 3))
    turn = PLACEMENT_TURN_PER_M * sd
    robots = tuple(
        replace(r, x=r.x + sd * dx, y=r.y + sd * dy, theta=wrap_angle(r.theta + turn * dt))
        for r, (dx, dy, dt) in zip(state.robots, z.tolist(), strict=True)
    )
    return replace(state, robots=robots)


def scenario_state(spec: SimSpec, scenario: Scenario, duration: float) -> SimState:
    """The state a scenario describes, checked against the field ("robots" sizes the teams)."""
    f = spec.field
    bx, by = scenario.ball
    if not f.contains(bx, by):
        raise InputError("ball", f"({bx:g}, {by:g}) lies outside the field ({f.length:g} x {f.width:g} m)")
    half = scenario.half
    game_first = scenario.kickoff if half == 1 else scenario.kickoff.other
    robots: list[RobotState] = []
    for side, team in ((Side.HOME, scenario.home), (Side.AWAY, scenario.away)):
        poses = team if team is not None else _standard(spec, side, half, scenario.kickoff, False)
        n = spec.robots_per_team
        if len(poses) > n:
            raise InputError(side.value, f"{len(poses)} robots, but a team has {n} (--robots)")
        seen: set[int] = set()
        for num, p in poses:
            key = f"{side.value}[number {num}]"
            if num < 1 or num > MAX_ROBOTS:
                raise InputError(key, f"robot numbers run from 1 to {MAX_ROBOTS}")
            if num in seen:
                raise InputError(key, "the same number twice")
            seen.add(num)
            if not f.contains(p.x, p.y, margin=spec.body.radius):
                raise InputError(
                    f"{key}.pose",
                    f"({p.x:g}, {p.y:g}) lies outside the field ({f.length:g} x {f.width:g} m)",
                )
        robots.extend(_robots(side, poses))
    for i, a in enumerate(robots):
        for b in robots[i + 1 :]:
            if math.hypot(a.x - b.x, a.y - b.y) < 2.0 * spec.body.radius - 1e-9:
                raise InputError(
                    f"{b.key.side.value}[number {b.key.number}].pose",
                    f"overlaps {a.key.side.value} robot {a.key.number}",
                )
    game = GameState(
        phase=scenario.phase,
        half=half,
        clock=scenario.clock,
        half_duration=0.5 * duration,
        score_home=scenario.score[0],
        score_away=scenario.score[1],
        kickoff=scenario.kickoff,
        first_kickoff=game_first,
        kickoff_pending=scenario.phase is not GamePhase.PLAYING,
        stuck_x=bx,
        stuck_y=by,
        stuck_since=scenario.clock,
    )
    vx, vy = scenario.ball_velocity
    return SimState(0, 0.0, game, BallState(bx, by, vx, vy), tuple(robots))
