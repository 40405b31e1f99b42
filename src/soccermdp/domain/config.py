"""Typed configuration: the field, the decision parameters and named presets.

Every value is checked when the object is made, so a bad configuration fails
at the edge with a message that names the offending key, never deep inside a
kernel.  See ``docs/model.md`` for the choices MODEL.md leaves open.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field

from soccermdp.domain.sim.types import BodySpec
from soccermdp.errors import InputError

#: Tolerance (metres) used when a distance is compared with the kick range, so
#: that floating-point rounding of cell centres never decides reachability.
REACH_TOLERANCE = 1e-9

#: Value iteration stops when the largest change is below this (MODEL.md).
VALUE_TOLERANCE = 1e-9

#: Largest grid accepted (cells per layer): keeps memory and time bounded.
MAX_CELLS = 250_000

#: Longest field side accepted (m): larger is a unit mistake, not a soccer field.
MAX_FIELD = 1_000.0


def _finite_positive(key: str, value: float) -> float:
    if not math.isfinite(value) or value <= 0.0:
        raise InputError(key, f"must be a finite number > 0, got {value!r}")
    return float(value)


#: The centre circle's radius (m) of a field that names none: the SPL 2009 field's (1.2 m across).
CENTRE_CIRCLE_RADIUS = 0.6


@dataclass(frozen=True, slots=True)
class FieldSpec:
    """Field dimensions in metres: length L (x), width W (y), goal width G, and the markings
    the rules use: the centre circle's radius (the defenders stay outside it at a kick-off).

    The markings are the field's, one value per preset, read by the referee, the skills,
    the viewer (through the match log) and the robot protocol's welcome.
    """

    length: float
    width: float
    goal_width: float
    centre_circle_radius: float = CENTRE_CIRCLE_RADIUS

    def __post_init__(self) -> None:
        _finite_positive("field.length", self.length)
        _finite_positive("field.width", self.width)
        _finite_positive("field.goal_width", self.goal_width)
        _finite_positive("field.centre_circle_radius", self.centre_circle_radius)
        for key, v in (("field.length", self.length), ("field.width", self.width)):
            if v > MAX_FIELD:
                raise InputError(key, f"{v:g} m is not a soccer field (at most {MAX_FIELD:g} m)")
        if self.goal_width > self.width:
            raise InputError(
                "field.goal_width",
                f"{self.goal_width} m is wider than the field ({self.width} m)",
            )

    @property
    def half_length(self) -> float:
        return 0.5 * self.length

    @property
    def half_width(self) -> float:
        return 0.5 * self.width

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Whether (x, y) lies on the field, grown by ``margin`` on every side."""
        return abs(x) <= self.half_length + margin and abs(y) <= self.half_width + margin


@dataclass(frozen=True, slots=True)
class DecisionParams:
    """Parameters of the ball-control MDP and of the kicking/positioning decisions."""

    cell: float = 0.5
    gamma: float = 0.9
    kicks: tuple[float, ...] = (0.75, 1.5, 2.25, 3.0)
    angles: int = 24
    min_reach: float = 0.0
    #: Eq. 19 weighs both outcomes of the race to the ball; False keeps only ours (Q(m) =
    #: EVm(x_max)): an ablation, to measure what the defensive term earns.
    opponent_term: bool = True
    #: Kick scatter the kicking decision expects: direction (rad) and relative distance
    #: standard deviations.  0 (the default) is MODEL.md's ideal kick; > 0 scores every kick
    #: by its expected Q over that Gaussian scatter (docs/model.md, "Kicks under scatter").
    kick_angle_sd: float = 0.0
    kick_distance_sd: float = 0.0
    #: A robot whose centre lies within this (m) of a kick's path stops the ball there, and its
    #: team plays it next (0, the default: MODEL.md, where paths are never blocked).
    block_radius: float = 0.0
    #: How far (m) along a kick's path, from the ball, a robot can block it (0, the default:
    #: the whole path).  A robot standing at the ball blocks at once; farther down the path it
    #: has time to be missed or to move, which ``block_radius`` alone ignores.
    block_reach: float = 0.0
    #: How fast (m/s) a robot closes on a kick while the ball rolls past it: the block radius
    #: grows by this x the ball's time to get there (0, the default: a fixed radius).  A robot
    #: at the ball has no time; a goalie 2 s down a slow shot's path has 2 s (docs/model.md,
    #: "Interception").
    intercept_speed: float = 0.0
    #: The ball's rolling deceleration (m/s^2) the interception times assume (the simulator's
    #: carpet: 0.5).
    ball_deceleration: float = 0.5
    #: Only goalies block (``block_radius``/``intercept_speed`` apply to the other team's goalie
    #: alone): a shot must beat the goalkeeper, while passes and dribbles past field players
    #: keep MODEL.md's values (False: every robot of the other team blocks).
    block_goalie_only: bool = False
    #: Only our kicks can be blocked (``block_radius``/``intercept_speed`` stop our kicks at the
    #: opponents; the opponents' kicks, which eq. 19's defend term and the goalie read, pass our
    #: robots as in MODEL.md).  False: both teams' kicks are blocked (docs/model.md).
    block_ours_only: bool = False
    #: Seconds our kicker needs per radian it must walk round the ball to line up a kick; while
    #: it does, the nearest opponent races it to the ball (docs/model.md, "Lining up costs
    #: time").  0, the default, is MODEL.md: every kick is taken at once.
    align_time: float = 0.0
    #: When neither team's best kick lands in the field (a shot, a ball out), eq. 19 has
    #: nothing to weigh and keeps every positioning robot where it is; True makes them
    #: position for the best in-field kicks instead (docs/model.md).  False: MODEL.md.
    support_when_flat: bool = False
    #: Our kicks whose ideal target lies in our own penalty area are worth the value there for
    #: the opponents (they play the ball next): our goalie guards and clears, it does not take a
    #: pass and play on as the MDP's nearest-robot race assumes (docs/model.md, "Passes into our
    #: own penalty area").  False: MODEL.md.
    own_box_theirs: bool = False
    #: Lining up is priced at the kick's target too: the robot of ours that takes the ball there
    #: (the nearest, our kicker counted at the ball, which it follows) arrives along its path and
    #: must walk round the ball to face the opponents' goal for the next kick, by ``align_time``
    #: s per radian, racing the nearest opponent to the target (docs/model.md, "Lining up at the
    #: target").  A kick back towards our own goal leaves the kicker facing the wrong way again.
    #: Needs ``align_time`` > 0; MODEL.md's kicks only (no block, no scatter).  False: MODEL.md.
    align_at_target: bool = False

    def __post_init__(self) -> None:
        _finite_positive("cell", self.cell)
        if not math.isfinite(self.gamma) or not 0.0 < self.gamma < 1.0:
            raise InputError("gamma", f"must lie in (0, 1), got {self.gamma!r}")
        if len(self.kicks) == 0:
            raise InputError("kicks", "the kick set is empty")
        for i, k in enumerate(self.kicks):
            _finite_positive(f"kicks[{i}]", k)
        # one canonical kick set: ascending, no repeats (kick k has distance index k % n)
        canonical = tuple(sorted({float(k) for k in self.kicks}))
        if canonical != self.kicks:
            object.__setattr__(self, "kicks", canonical)
        if self.angles < 1:
            raise InputError("angles", f"must be a positive integer, got {self.angles!r}")
        if self.align_at_target and (self.blocking or self.scatter):
            raise InputError(
                "align_at_target",
                "prices MODEL.md's kicks; it cannot be combined with block_radius, intercept_speed "
                "or a kick scatter",
            )
        if self.align_at_target and not self.align_time > 0.0:
            raise InputError(
                "align_at_target", f"needs align_time > 0 (s per radian), got {self.align_time!r}"
            )
        if not math.isfinite(self.min_reach) or self.min_reach < 0.0:
            raise InputError("min_reach", f"must be a finite number >= 0, got {self.min_reach!r}")
        for key, v, top in (
            ("kick_angle_sd", self.kick_angle_sd, 1.0),
            ("kick_distance_sd", self.kick_distance_sd, 0.5),
            ("block_radius", self.block_radius, 2.0),
            ("block_reach", self.block_reach, 20.0),
            ("intercept_speed", self.intercept_speed, 20.0),
            ("align_time", self.align_time, 30.0),
        ):
            if not math.isfinite(v) or not 0.0 <= v <= top:
                raise InputError(key, f"must be a number in [0, {top:g}], got {v!r}")

        if not math.isfinite(self.ball_deceleration) or not 0.0 < self.ball_deceleration <= 100.0:
            raise InputError(
                "ball_deceleration", f"must be a number in (0, 100], got {self.ball_deceleration!r}"
            )

    @property
    def blocking(self) -> bool:
        """Whether robots can stop kicks on their way (False: MODEL.md, paths are never blocked)."""
        return self.block_radius > 0.0 or self.intercept_speed > 0.0

    @property
    def scatter(self) -> bool:
        """Whether kicks are scored over a scatter (False: MODEL.md's ideal kicks)."""
        return self.kick_angle_sd > 0.0 or self.kick_distance_sd > 0.0

    @property
    def r_max(self) -> float:
        """The longest kick distance: the reach of the ball-control MDP."""
        return max(self.kicks)


@dataclass(frozen=True, slots=True)
class Preset:
    """A named league set-up: field, team size, decision defaults, the robots' body."""

    name: str
    field: FieldSpec
    robots_per_team: int
    decision: DecisionParams = dc_field(default_factory=DecisionParams)
    #: The body every robot of the preset has: the simulator walks it, the teams' skills
    #: steer it, and the decision's speed is its (:attr:`robot_speed`).
    body: BodySpec = dc_field(default_factory=BodySpec)
    description: str = ""

    @property
    def robot_speed(self) -> float:
        """The nominal walking speed (m/s) the decisions price reach times with: the body's
        forward limit.  Absolute, not only a ratio: lining a kick up costs ``align_time`` s
        per radian while the nearest opponent walks ``distance / robot_speed`` s to the ball."""
        return self.body.max_forward


#: Centre circles after the rule books: SPL 2009 (6 x 4 m) 1.2 m across; SPL since 2020
#: (9 x 6 m) 1.5 m across; SSL 1.0 m across (radius 0.5 m).  Bodies: every preset is played
#: by the NAO-like :class:`BodySpec` (0.2 m/s forward), the only body the simulator and the
#: skills model; a preset with faster robots says so in its body, and its decisions follow.
PRESETS: dict[str, Preset] = {
    p.name: p
    for p in (
        Preset(
            "spl2009",
            FieldSpec(6.0, 4.0, 1.4, centre_circle_radius=0.6),
            3,
            DecisionParams(),  # the defaults are the paper's, on its field
            body=BodySpec(),
            description="RoboCup SPL 2009 (the paper's league): 6 x 4 m, goal 1.4 m, 3 robots",
        ),
        Preset(
            "spl2020",
            FieldSpec(9.0, 6.0, 1.5, centre_circle_radius=0.75),
            5,
            DecisionParams(kicks=(1.125, 2.25, 3.375, 4.5)),
            body=BodySpec(),
            description="RoboCup SPL 2020-2022: 9 x 6 m, goal 1.5 m, 5 robots",
        ),
        Preset(
            "spl2023",
            FieldSpec(9.0, 6.0, 1.5, centre_circle_radius=0.75),
            7,
            DecisionParams(kicks=(1.125, 2.25, 3.375, 4.5)),
            body=BodySpec(),
            description="RoboCup SPL since 2023: 9 x 6 m, goal 1.5 m, 7 robots",
        ),
        Preset(
            "ssl-b",
            FieldSpec(9.0, 6.0, 1.0, centre_circle_radius=0.5),
            6,
            DecisionParams(kicks=(1.5, 3.0, 4.5, 6.0)),
            body=BodySpec(),
            description="RoboCup SSL division B's field (9 x 6 m, goal 1.0 m), 6 NAO-like robots",
        ),
    )
}


def preset(name: str, key: str = "field") -> Preset:
    """The preset called ``name``; an :class:`InputError` on ``key`` otherwise."""
    try:
        return PRESETS[name]
    except KeyError:
        known = ", ".join(sorted(PRESETS))
        raise InputError(key, f"unknown field preset {name!r} (known: {known})") from None
