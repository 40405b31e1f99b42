"""Named noise profiles: what each robot perceives wrongly and executes imprecisely.

Every parameter is a typed field with its unit; all randomness comes from the
``numpy.random.Generator`` the caller passes in (one stream per robot for
perception, one for the engine's actuation), never from global state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from soccermdp.errors import InputError


@dataclass(frozen=True, slots=True)
class PerceptionNoise:
    """Errors of one robot's world model (all Gaussian, independent per decision)."""

    #: Own pose (self-localisation): position (m) and heading (rad) standard deviations.
    own_xy: float = 0.0
    own_theta: float = 0.0
    #: Other robots (teammates and opponents).
    robot_xy: float = 0.0
    robot_theta: float = 0.0
    #: Ball position: sigma = ball_xy + ball_xy_per_m * distance from the robot.
    ball_xy: float = 0.0
    ball_xy_per_m: float = 0.0
    #: Ball velocity estimate (m/s).
    ball_velocity: float = 0.0
    #: The world model lags reality by this much (s); positions are interpolated.
    latency: float = 0.0
    #: Probability the ball is not detected: miss + miss_per_m * distance, at most 0.95.
    miss: float = 0.0
    miss_per_m: float = 0.0


@dataclass(frozen=True, slots=True)
class ActuationNoise:
    """Errors of the body: walking slip (a Gauss-Markov process) and kick scatter."""

    #: Stationary standard deviation of the relative walking speed error (per axis).
    walk: float = 0.0
    #: Stationary standard deviation of the turn-rate error (rad/s), only while walking or turning.
    turn: float = 0.0
    #: Correlation time of the walking errors (s).
    walk_correlation: float = 1.0
    #: Kick direction (rad) and relative kick distance standard deviations.
    kick_angle: float = 0.0
    kick_strength: float = 0.0

    @property
    def walking_noisy(self) -> bool:
        return self.walk > 0.0 or self.turn > 0.0

    @property
    def noisy(self) -> bool:
        return self.walking_noisy or self.kick_angle > 0.0 or self.kick_strength > 0.0


@dataclass(frozen=True, slots=True)
class NoiseProfile:
    name: str
    perception: PerceptionNoise
    actuation: ActuationNoise

    def __post_init__(self) -> None:
        for part in (self.perception, self.actuation):
            for f in fields(part):
                v = getattr(part, f.name)
                if not math.isfinite(v) or v < 0.0:
                    raise InputError(f"noise.{f.name}", f"must be a finite number >= 0, got {v!r}")
        if self.actuation.walk_correlation <= 0.0:
            raise InputError("noise.walk_correlation", "must be > 0")


PERFECT = NoiseProfile("perfect", PerceptionNoise(), ActuationNoise())

REALISTIC = NoiseProfile(
    "realistic",
    PerceptionNoise(
        own_xy=0.05,
        own_theta=0.05,
        robot_xy=0.10,
        robot_theta=0.15,
        ball_xy=0.03,
        ball_xy_per_m=0.03,
        ball_velocity=0.10,
        latency=0.10,
        miss=0.05,
        miss_per_m=0.05,
    ),
    ActuationNoise(
        walk=0.10, turn=0.10, walk_correlation=1.0, kick_angle=math.radians(5.0), kick_strength=0.10
    ),
)

#: The two halves of ``realistic``, to tell what each costs a team (docs/results.md's kicking study).
REALISTIC_PERCEPTION = NoiseProfile("realistic-perception", REALISTIC.perception, ActuationNoise())
#: Only the realistic kick scatter: perception and walking exact.
REALISTIC_KICKS = NoiseProfile(
    "realistic-kicks",
    PerceptionNoise(),
    ActuationNoise(
        kick_angle=REALISTIC.actuation.kick_angle, kick_strength=REALISTIC.actuation.kick_strength
    ),
)

PROFILES: dict[str, NoiseProfile] = {
    p.name: p for p in (PERFECT, REALISTIC, REALISTIC_PERCEPTION, REALISTIC_KICKS)
}


def noise_profile(name: str, key: str = "noise") -> NoiseProfile:
    """The profile called ``name``; an :class:`InputError` on ``key`` otherwise."""
    try:
        return PROFILES[name]
    except KeyError:
        known = ", ".join(sorted(PROFILES))
        raise InputError(key, f"unknown noise profile {name!r} (known: {known})") from None
