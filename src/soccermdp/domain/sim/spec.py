"""The simulated world's fixed parameters: geometry, physics, referee timings.

One typed, validated object (:class:`SimSpec`) built from a field preset, so
the model (the preset) and the world (the engine) cannot drift apart: the
kick set, the field and the goal come from the same :class:`Preset`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.sim.types import BALL_RADIUS, BodySpec
from soccermdp.errors import InputError

#: Longest match (playing time, seconds) accepted: a day of football.
MAX_DURATION = 86_400.0

#: Most robots a team may field.
MAX_ROBOTS = 11


def check_duration(duration: float, key: str = "duration") -> float:
    """``duration`` (playing time, s) if a match may last that long, else an InputError on ``key``."""
    if not math.isfinite(duration) or not 0.0 < duration <= MAX_DURATION:
        raise InputError(key, f"must be a number of seconds in (0, {MAX_DURATION:g}], got {duration!r}")
    return float(duration)


def check_robots(robots: int, key: str = "robots") -> int:
    """``robots`` (a team's size) if a team may field that many, else an InputError on ``key``."""
    if not 1 <= robots <= MAX_ROBOTS:
        raise InputError(key, f"must be between 1 and {MAX_ROBOTS}, got {robots}")
    return robots


def _positive(key: str, v: float) -> None:
    if not math.isfinite(v) or v <= 0.0:
        raise InputError(key, f"must be a finite number > 0, got {v!r}")


def _non_negative(key: str, v: float) -> None:
    if not math.isfinite(v) or v < 0.0:
        raise InputError(key, f"must be a finite number >= 0, got {v!r}")


@dataclass(frozen=True, slots=True)
class BallSpec:
    """The ball: size, mass and rolling friction (a constant deceleration)."""

    radius: float = BALL_RADIUS
    mass: float = 0.055
    #: Rolling friction on the carpet, m/s^2: a kicked ball slows down linearly.
    deceleration: float = 0.5
    elasticity_robot: float = 0.4
    elasticity_post: float = 0.6
    elasticity_net: float = 0.1
    elasticity_wall: float = 0.3


@dataclass(frozen=True, slots=True)
class RefereeSpec:
    """Game-controller timings and rule parameters (seconds, metres); the field's markings
    (the centre circle) are the :class:`FieldSpec`'s."""

    initial_duration: float = 1.0
    #: READY ends after this long, or earlier once every robot stands at its kick-off pose.
    ready_duration: float = 30.0
    set_duration: float = 3.0
    #: The kick-off is "in progress" until the ball is touched or this much playing time passed.
    kickoff_free_time: float = 10.0
    #: A robot at most this far from its kick-off pose counts as arrived (READY ends early).
    arrive_tolerance: float = 0.15
    #: READY also ends once every robot has stood still (walk speed <= still_speed m/s,
    #: turn <= still_turn rad/s) in a legal pose inside the field for ready_settle seconds.
    ready_settle: float = 2.0
    still_speed: float = 0.02
    still_turn: float = 0.1
    #: Ball out: placed this far inside the side line (the throw-in line) ...
    throw_in_margin: float = 0.4
    #: ... and moved this far back towards the goal of the team that touched it last.
    out_penalty: float = 1.0
    #: Stuck ball: it never left a disc of this radius for stuck_time seconds of play.
    stuck_radius: float = 0.3
    stuck_time: float = 20.0


@dataclass(frozen=True, slots=True)
class SimSpec:
    """Everything fixed about one simulated match's world."""

    field: FieldSpec
    kicks: tuple[float, ...]
    robots_per_team: int
    body: BodySpec = dc_field(default_factory=BodySpec)
    ball: BallSpec = dc_field(default_factory=BallSpec)
    referee: RefereeSpec = dc_field(default_factory=RefereeSpec)
    robot_mass: float = 5.0
    #: Largest force (N) a robot's legs exert to follow its walking velocity (pushing, being pushed).
    robot_push_force: float = 100.0
    #: Carpet beyond the lines up to the border wall (m).
    border: float = 0.7
    goal_depth: float = 0.5
    post_radius: float = 0.05
    physics_hz: int = 100
    #: A kick strikes the ball this far into its duration (fraction).
    kick_strike: float = 0.5
    #: At the strike the ball may have drifted this far outside the kick zone (m).
    kick_reach_margin: float = 0.05

    def __post_init__(self) -> None:
        check_robots(self.robots_per_team)
        if self.physics_hz < 100 or self.physics_hz > 10_000:
            raise InputError("physics_hz", f"must be between 100 and 10000, got {self.physics_hz}")
        _positive("border", self.border)
        _positive("robot_push_force", self.robot_push_force)
        _positive("goal_depth", self.goal_depth)
        _non_negative("post_radius", self.post_radius)
        _positive("ball.deceleration", self.ball.deceleration)
        if self.goal_depth >= self.border:
            raise InputError("goal_depth", "the goal must fit inside the border")
        if not 0.0 < self.kick_strike <= 1.0:
            raise InputError("kick_strike", f"must lie in (0, 1], got {self.kick_strike}")

    @property
    def dt(self) -> float:
        """The physics time step (s)."""
        return 1.0 / self.physics_hz

    @property
    def max_kick(self) -> float:
        """The longest kick the body can do (the preset's longest ideal distance)."""
        return max(self.kicks)


def sim_spec(preset: Preset, robots_per_team: int | None = None) -> SimSpec:
    """The world of ``preset``: its field, its kick set, its robots' body."""
    n = preset.robots_per_team if robots_per_team is None else robots_per_team
    return SimSpec(field=preset.field, kicks=preset.decision.kicks, robots_per_team=n, body=preset.body)
