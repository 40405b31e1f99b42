"""What one robot believes about the game: the input of a decision.

Always in the deciding team's frame (see :mod:`soccermdp.domain.frame`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from dataclasses import field as dc_field

import numpy as np

from soccermdp.domain.config import DecisionParams, FieldSpec
from soccermdp.domain.frame import Point, Pose
from soccermdp.errors import InputError

#: Positions further than this outside the field are rejected as nonsense.
OUTSIDE_MARGIN = 1.0


@dataclass(frozen=True, slots=True)
class RobotState:
    """One robot as perceived: id, pose, and what the rules say about it."""

    id: int
    pose: Pose
    goalie: bool = False
    #: Penalised robots are off the field: they count for nothing.
    penalised: bool = False
    #: Walking speed (m/s); None means the preset's nominal speed.
    speed: float | None = None


@dataclass(frozen=True, eq=False)
class Situation:
    """The ball, both teams, the field and the decision parameters."""

    field: FieldSpec
    params: DecisionParams
    ball: Point
    own: tuple[RobotState, ...]
    opp: tuple[RobotState, ...]
    robot_speed: float = 0.2
    _own_xy: np.ndarray = dc_field(init=False, repr=False)
    _opp_xy: np.ndarray = dc_field(init=False, repr=False)

    def __post_init__(self) -> None:
        # Hot path (every robot, ten times a second): plain comparisons, one array per team.
        f = self.field
        lim_x = 0.5 * f.length + OUTSIDE_MARGIN
        lim_y = 0.5 * f.width + OUTSIDE_MARGIN
        b = self.ball
        # chained comparisons are False for NaN and catch +-inf: one test for "finite and near the field"
        if not (-lim_x <= b.x <= lim_x and -lim_y <= b.y <= lim_y):
            _check_point("ball", b.x, b.y, f)
        isfinite = math.isfinite
        for team, robots in (("own", self.own), ("opp", self.opp)):
            if not robots:
                raise InputError(team, "the team is empty")
            xy: list[float] = []
            for k, r in enumerate(robots):
                p = r.pose
                x, y = p.x, p.y
                if not (-lim_x <= x <= lim_x and -lim_y <= y <= lim_y):
                    _check_point(f"{team}[{k}].pose", x, y, f)
                if not isfinite(p.theta):
                    raise bad_heading(f"{team}[{k}].pose")
                if r.speed is not None and (not isfinite(r.speed) or r.speed <= 0.0):
                    raise InputError(f"{team}[{k}].speed", f"must be a finite number > 0, got {r.speed!r}")
                if not r.penalised:
                    xy.append(x)
                    xy.append(y)
            check_roster(team, robots)
            arr = np.array(xy, dtype=np.float64).reshape(-1, 2)
            arr.setflags(write=False)
            object.__setattr__(self, "_own_xy" if team == "own" else "_opp_xy", arr)

    @property
    def own_xy(self) -> np.ndarray:
        """(n, 2) positions of the own robots on the field (penalised left out)."""
        return self._own_xy

    @property
    def opp_xy(self) -> np.ndarray:
        """(n, 2) positions of the opponents on the field (penalised left out)."""
        return self._opp_xy

    def speed_of(self, robot: RobotState) -> float:
        return self.robot_speed if robot.speed is None else robot.speed

    @classmethod
    def trusted(
        cls,
        field: FieldSpec,
        params: DecisionParams,
        ball: Point,
        own: tuple[RobotState, ...],
        opp: tuple[RobotState, ...],
        robot_speed: float,
        own_xy: np.ndarray,
        opp_xy: np.ndarray,
    ) -> Situation:
        """A situation whose caller has established every check of ``__post_init__``.

        For the decision loop of a team (ten times a second per robot), which builds
        its situations from a perception it has already clamped and checked (with
        :func:`check_finite`, :func:`bad_heading`, :func:`check_roster`) in the same pass
        that builds the position arrays (:func:`soccermdp.domain.teams.mdp.situation_of`).
        The object is the same as the validating constructor's (frozen, same fields);
        ``own_xy`` / ``opp_xy`` are the (n, 2) positions of the robots not penalised, read-only.

        Kept because it earns its keep (issue 15, measured 2026-12-20, timeit minima on the
        shared machine): 1.6 us against the validating constructor's 24 us (3 a side) and
        29 us (7 a side), once per think of an MDP team: a quarter of ``mdp-aligned``'s
        think (median 60-100 us, ``benchmarks/bench_brains.py``).
        """
        s = object.__new__(cls)
        s.__dict__.update(
            field=field, params=params, ball=ball, own=own, opp=opp, robot_speed=robot_speed,
            _own_xy=own_xy, _opp_xy=opp_xy,
        )
        return s


def check_finite(key: str, x: float, y: float) -> None:
    """Refuses a position that is not two finite numbers."""
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InputError(key, f"coordinates must be finite numbers, got [{x!r}, {y!r}]")


def bad_heading(key: str) -> InputError:
    """The refusal of a heading that is not a finite number."""
    return InputError(key, "heading must be a finite number")


def check_roster(team: str, robots: Sequence[RobotState]) -> None:
    """Refuses a team with two robots of one id, or with more than one goalie."""
    if len({r.id for r in robots}) != len(robots):
        seen: set[int] = set()
        for k, r in enumerate(robots):
            if r.id in seen:
                raise InputError(f"{team}[{k}].id", f"duplicate robot id {r.id}")
            seen.add(r.id)
    goalies = sum(1 for r in robots if r.goalie)
    if goalies > 1:
        raise InputError(team, f"{goalies} robots are marked goalie; a team has at most one")


def _check_point(key: str, x: float, y: float, f: FieldSpec) -> None:
    check_finite(key, x, y)
    if not f.contains(x, y, OUTSIDE_MARGIN):
        raise InputError(
            key,
            f"({x:g}, {y:g}) lies more than {OUTSIDE_MARGIN:g} m outside the "
            f"{f.length:g} x {f.width:g} m field",
        )
