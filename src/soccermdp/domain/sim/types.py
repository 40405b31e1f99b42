"""The robot contract: value types shared by the simulator engine and the teams.

Perception, RobotCommand, Annotation (with KickCandidate and ValueGrid), Brain,
GamePhase and BodySpec live here and nowhere else: the robot protocol, the match
log and the viewer carry them through :mod:`soccermdp.domain.codec`, which
derives their JSON forms from these fields.

The engine works in the *world frame*: the frame of
:mod:`soccermdp.domain.frame` seen from the HOME team in the first half
(origin at the centre spot, x along the field's length, HOME defends x < 0
in the first half).  Everything a team sees (:class:`Perception`) and sends
(:class:`RobotCommand`, :class:`Annotation`) is in that team's *own* frame
(it always attacks +x); the engine converts at its edge, so team code never
mirrors anything.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING, Protocol, overload

import numpy as np

from soccermdp.domain.frame import Point, Pose

if TYPE_CHECKING:
    from soccermdp.domain.config import Preset


class Side(Enum):
    """A team's identity for the whole match (its half changes at half time)."""

    HOME = "home"
    AWAY = "away"

    def __str__(self) -> str:
        return self.value

    @property
    def other(self) -> Side:
        return Side.AWAY if self is Side.HOME else Side.HOME


class GamePhase(Enum):
    """The SPL GameController's game states."""

    INITIAL = "initial"
    READY = "ready"  # robots walk to legal kick-off positions
    SET = "set"  # robots stand still, the ball is placed
    PLAYING = "playing"
    FINISHED = "finished"


#: Robot number of the goalie (the SPL convention): a robot of this number, or flagged goalie.
GOALIE_NUMBER = 1


@dataclass(frozen=True, slots=True)
class RobotKey:
    """Which robot: its team and its number (:data:`GOALIE_NUMBER` is the goalie by convention)."""

    side: Side
    number: int

    def __str__(self) -> str:
        """``home 2``: how messages name a robot (the repr is for debugging)."""
        return f"{self.side.value} {self.number}"


@dataclass(frozen=True, slots=True)
class KickCommand:
    """Kick the ball along the robot's heading so that it ideally rolls ``distance`` m.

    The engine executes it only if the ball lies in front of the foot when the
    kick starts; a kick takes time, during which the robot does not walk.
    """

    distance: float


@dataclass(frozen=True, slots=True)
class RobotCommand:
    """What one robot asks of its body for the next control period.

    Walk velocities are in the robot's own body frame (x forward, y left),
    in m/s and rad/s; the engine clips them to the body's limits.
    """

    vx: float = 0.0
    vy: float = 0.0
    omega: float = 0.0
    kick: KickCommand | None = None


STAND = RobotCommand()


@dataclass(frozen=True, slots=True)
class SeenRobot:
    """A robot as perceived (own team's frame)."""

    number: int
    pose: Pose
    goalie: bool = False
    penalised: bool = False


@dataclass(frozen=True, slots=True)
class Perception:
    """One robot's world model at one instant, in its team's frame (attacking +x).

    ``ball`` is None when the ball is not seen (missed detections under noise);
    ``ball_velocity`` is then the last estimate.  ``teammates`` excludes ``me``.
    """

    time: float
    phase: GamePhase
    me: SeenRobot
    teammates: tuple[SeenRobot, ...]
    opponents: tuple[SeenRobot, ...]
    ball: Point | None
    ball_velocity: Point
    #: True when our team has the kick-off (in READY / SET, and PLAYING until the ball is touched)
    our_kickoff: bool
    score_ours: int = 0
    score_theirs: int = 0
    #: The standard kick-off pose the engine suggests for this robot (own frame), in
    #: INITIAL / READY / SET; None while PLAYING.  Any legal pose will do (see docs/simulator.md).
    ready_pose: Pose | None = None
    #: True when the OTHER team has the kick-off in progress (stay out of the centre circle).
    their_kickoff: bool = False
    #: Playing time left in the current half (s), and which half (1 or 2).
    time_left: float = 0.0
    half: int = 1
    #: True while this robot executes a kick (its walk commands have no effect meanwhile):
    #: the feedback that a kick it asked for was started.
    kicking: bool = False


@dataclass(frozen=True, slots=True)
class KickCandidate:
    """One evaluated kick, for the viewer: ideal target and Q (own team's frame)."""

    target: Point
    q: float


def _all_finite(a: np.ndarray) -> bool:
    """Whether every element of ``a`` is finite (one sum: a non-finite sum is checked again)."""
    s = float(np.sum(a))
    return s - s == 0.0 or bool(np.isfinite(a).all())


@dataclass(frozen=True, slots=True, eq=False)
class ValueGrid:
    """A value the decision was taken on, at the cell centres (team frame), for the viewer.

    ``own[i, j]`` is V at ``(x[i], y[j])`` with the robot's team in control of
    the ball, ``opp[i, j]`` with the opponents in control.  Plain arrays, so
    that the contract does not depend on the decision core that computed them.
    """

    x: np.ndarray = field(metadata={"ndim": 1})
    y: np.ndarray = field(metadata={"ndim": 1})
    own: np.ndarray = field(metadata={"ndim": 2})
    opp: np.ndarray = field(metadata={"ndim": 2})

    def finite(self) -> bool:
        """Whether every number is finite (a grid is written or sent only then)."""
        return all(_all_finite(a) for a in (self.own, self.opp, self.x, self.y))

    def mirrored(self) -> ValueGrid:
        """The same grid in the other team's frame (a half turn: both axes reverse)."""
        return ValueGrid(-self.x[::-1], -self.y[::-1], self.own[::-1, ::-1], self.opp[::-1, ::-1])


@dataclass(frozen=True, slots=True)
class Annotation:
    """Why a robot did what it did; logged and drawn by the viewer.

    ``role`` is one letter: G goalie, K kicker, P positioning, X penalised
    (``?``: unknown, e.g. no answer).  The ``json`` metadata names the members of
    the JSON form (the log's and the protocol's).
    """

    role: str = field(metadata={"max_len": 1})
    #: Every kick evaluated (a tuple, or the lazy :class:`KickCandidates`).
    kicks: Sequence[KickCandidate] = field(default=(), metadata={"max_items": 4096})
    chosen_kick: KickCandidate | None = field(default=None, metadata={"json": "kick"})
    opponent_kick: KickCandidate | None = field(default=None, metadata={"json": "opp_kick"})
    positioning_target: Point | None = field(default=None, metadata={"json": "target"})
    mode: str | None = field(default=None, metadata={"max_len": 16})  # "attack" / "defend" ...
    #: The ball-control value the decision was taken on (team frame), for the viewer's heatmap.
    value: ValueGrid | None = field(default=None, compare=False, repr=False)

    def mirrored(self) -> Annotation:
        """The same annotation in the other team's frame (points turned half round; values kept)."""
        kicks = self.kicks
        if isinstance(kicks, KickCandidates):
            kicks = kicks.mirrored()
        elif kicks:
            kicks = tuple(_mirror_candidate(c) for c in kicks)
        t = self.positioning_target
        return Annotation(
            self.role,
            kicks,
            None if self.chosen_kick is None else _mirror_candidate(self.chosen_kick),
            None if self.opponent_kick is None else _mirror_candidate(self.opponent_kick),
            None if t is None else Point(-t.x, -t.y),
            self.mode,
            None if self.value is None else self.value.mirrored(),
        )


def _mirror_candidate(c: KickCandidate) -> KickCandidate:
    return KickCandidate(Point(-c.target.x, -c.target.y), c.q)


#: What stands for an annotation that was missing or had to be dropped.
NO_ANNOTATION = Annotation(role="?")


def _frozen(a: np.ndarray, ndim: int) -> np.ndarray:
    """``a`` as a read-only float64 array of ``ndim`` dimensions ((n, 2) or (n,)), copied if need be."""
    if (
        type(a) is np.ndarray and a.dtype == np.float64 and a.ndim == ndim
        and not a.flags.writeable and (ndim == 1 or a.shape[1] == 2)
    ):
        return a
    out = np.array(a, dtype=np.float64).reshape((-1, 2) if ndim == 2 else -1)
    out.setflags(write=False)
    return out


class KickCandidates(Sequence[KickCandidate]):
    """Every evaluated kick as arrays, read as a sequence of :class:`KickCandidate`.

    A kicker evaluates 96 kicks ten times a second and almost nobody looks at
    them (only a log or a viewer does): the objects are made on access, not
    per decision.  Compares equal to any sequence with the same candidates.
    """

    __slots__ = ("_q", "_xy")

    def __init__(self, targets: np.ndarray, q: np.ndarray) -> None:
        """``targets``: (n, 2) ideal targets; ``q``: (n,) values (both copied read-only,
        unless they already are read-only float arrays of those shapes: then shared)."""
        xy = _frozen(targets, 2)
        qq = _frozen(q, 1)
        if xy.shape[0] != qq.shape[0]:
            raise ValueError(f"{xy.shape[0]} targets but {qq.shape[0]} values")
        self._xy = xy
        self._q = qq

    def __len__(self) -> int:
        return int(self._q.shape[0])

    @overload
    def __getitem__(self, i: int) -> KickCandidate: ...
    @overload
    def __getitem__(self, i: slice) -> tuple[KickCandidate, ...]: ...
    def __getitem__(self, i: int | slice) -> KickCandidate | tuple[KickCandidate, ...]:
        if isinstance(i, slice):
            return tuple(self)[i]
        x, y = self._xy[i].tolist()
        return KickCandidate(Point(x, y), float(self._q[i]))

    def __iter__(self) -> Iterator[KickCandidate]:
        for (x, y), q in zip(self._xy.tolist(), self._q.tolist(), strict=True):
            yield KickCandidate(Point(x, y), q)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, KickCandidates):
            return bool(np.array_equal(self._xy, other._xy) and np.array_equal(self._q, other._q))
        if isinstance(other, Sequence):
            return tuple(self) == tuple(other)
        return NotImplemented

    def __hash__(self) -> int:
        return hash(tuple(self))

    def __repr__(self) -> str:
        return f"KickCandidates({len(self)} kicks)"

    def all_finite(self) -> bool:
        """Whether every target and value is a finite number."""
        return _all_finite(self._xy) and _all_finite(self._q)

    def mirrored(self) -> KickCandidates:
        """The candidates in the other team's frame (targets turned half round, values kept)."""
        xy = -self._xy
        xy.setflags(write=False)
        return KickCandidates(xy, self._q)

    def rows(self) -> list[list[float]]:
        """[[x, y, q], ...]: the wire and log form, without the objects."""
        return np.column_stack((self._xy, self._q)).tolist()  # type: ignore[no-any-return]


@dataclass(frozen=True, slots=True)
class BodySpec:
    """A NAO-like robot body: collision size, walking limits and the kick.

    The kick zone is where the ball centre must lie, in the body frame, when a
    kick starts: ``kick_zone_x[0] <= x <= kick_zone_x[1]`` and ``|y| <= kick_zone_y``.
    """

    radius: float = 0.12
    max_forward: float = 0.2
    max_backward: float = 0.1
    max_sideways: float = 0.12
    max_turn: float = 1.0
    max_accel: float = 0.5
    #: Turn-rate change limit (rad/s^2): a walk engine ramps its turning up, it cannot jump.
    max_turn_accel: float = 4.0
    kick_duration: float = 0.6
    kick_zone_x: tuple[float, float] = (0.10, 0.24)
    kick_zone_y: float = 0.08


#: Ball radius of the SPL ball (m).
BALL_RADIUS = 0.0325


class Brain(Protocol):
    """One robot's decision making: perception in, command and annotation out.

    The engine calls ``think`` once per decision period (at most 100 ms of
    simulated time) and holds the returned command until the next call.
    """

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]: ...


class BrainFactory(Protocol):
    """What a team is: it makes the brain of robot ``number`` (:data:`GOALIE_NUMBER` is the
    goalie) for a preset, from that robot's own random stream; ``body`` defaults to the preset's.

    The registry, plugin teams (docs/brain-api.md), the match, the tournament and the
    robot process all take this one type.
    """

    def __call__(
        self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
    ) -> Brain: ...
