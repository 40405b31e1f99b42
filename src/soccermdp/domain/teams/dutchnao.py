"""A Dutch-Nao-Team-like team (after the Dutch Nao Team's 2012 soul, github.com/Dutchnaoteam/Development).

What it is after: the Python "soul" the Dutch Nao Team (University of Amsterdam) played the SPL
2012 season with, commit 29e39cd (2012-06-23, the repository's last), ``naoqi/lib/soul.py``
(the phases ``BallFound``, ``KeepDistance``, ``BallNotFound``, ``Kick``, ``BallFoundKeep``,
``BallNotFoundKeep``), ``naoqi/lib/coach.py`` (``deviseStrategy``), ``naoqi/lib/motionHandler.py``
(``sWTV``, ``dive``, ``kick``) and ``naoqi/lib/visionInterface.py`` (``scanCircleGoal``, the head
sweep that finds the goal).  Robot 1 is the keeper, every other robot a field player:

* **Ball handler** (``coach.deviseStrategy``, every robot for itself): of the robots that see
  the ball, the nearest (the lower number on ties) plays it (``BallFound`` / ``Kick``); every
  other field player "keeps distance" (``KeepDistance``): walks at the ball and stops 0.4 m
  before it, facing it.  A robot that has not seen the ball for a while turns on the spot
  (``BallNotFound``: ``postWalkTo(0, 0, 2)``).
* **Kick** (``Kick``): at the ball the handler sweeps its head from right to left over
  +-1.5 rad (``scanCircleGoal``) and takes the first goal it finds, of either colour (the
  colour is read but not used): its kick angle is ``(3 x first post + second post) / 4``
  ("slightly more towards the left pole"), or the one post it saw.  No goal in sight: the kick
  goes straight ahead.  When the keeper saw the ball in the last 1.5 s (``dntKeepSawBall``) it
  clears instead: 1.1 rad to the right if the goal it saw is 0.7 rad or more to its left, else
  1.1 rad to the left.  It always kicks with its one (full) kick.
* **Keeper** (``BallFoundKeep``): stands in its goal and never walks; from its last six ball
  sightings (any miss starts them again) it compares the mean of the three older with the
  three newer: when the ball came 0.23 m nearer, or 0.05 m nearer within 0.8 m, it extends the
  line through the two means to its own lateral axis (``dir``, similar triangles) and dives
  to that side (``|dir| >= 0.5``) or puts out a foot (``motionHandler.dive``).

Their field was the SPL 2012 one, 6 x 4 m (our ``spl2009``): field distances are scaled by
our L / 6 (x), W / 4 (y) and their geometric mean (distances), the robot's and the ball's own
(the kick trigger, the keeper's thresholds, the dive's reach) are not.
*Ours / simplified* (docs/teams.md has the whole account): the source's coach thread was
switched off in its last commit (``soul.py``: ``#import coach``, commit ed682de "removed
coach", two days before); we play it on, as the repository's only team-level rule, with the
keeper out of the election (their coach let robot 1 take ``KeepDistance`` and the ball too)
and ``dntKeepSawBall`` as meant (theirs compares ``last - now < 1.5``, always true).  Our
robots do not talk: team-mates are taken to see the ball, the keeper to see it within 3 m
(their ``getBall`` accepts a ball anywhere on the field; the camera's range is not in the
code).  Walking and kicking are the shared skills (approach-and-kick lines up behind the ball
for the kick direction, where their NAO kicked at an angle), the "dive" is a walk to the point
on the keeper's lateral line, held 2 s.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import (
    Annotation,
    BodySpec,
    KickCandidate,
    Perception,
    RobotCommand,
    SeenRobot,
)
from soccermdp.domain.skills.goalie import GOALIE_WALK
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.skills.motion import limited
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.squad import on_field
from soccermdp.domain.teams.striker import ideal_target


@dataclass(frozen=True, slots=True)
class DutchNaoParams:
    """The Dutch Nao Team's constants (metres on their 6 x 4 m field unless said)."""

    field_length: float = 6.0  # SPL 2012
    field_width: float = 4.0
    #: coach.py on (the repository's team rule) or off (soul.py at the last commit: all chase)
    coach: bool = True
    # KeepDistance: vx = (x - 0.4) * 1.3 near the ball: it stands 0.4 m before it
    keep_distance: float = 0.4
    # Kick: kickangle = (3 * first[0] + second[0]) / 4
    first_post_weight: float = 0.75
    # Kick, cases 1 - 3 (the clearance)
    clear_side: float = 0.7
    clear_angle: float = 1.1
    # coach.py: timeSinceKeepSawBall within 1.5 s
    keeper_saw_time: float = 1.5
    #: ours: the keeper "sees" the ball within this distance (their field metres)
    keeper_sight: float = 3.0
    # scanCircleGoal: head yaw -1.5 .. +1.5 rad, plus half the NAO V4 camera's 60.9 deg
    sweep: float = 1.5 + 0.53
    # BallFoundKeep: maxlength 6, halfmaxlength 3, speed > 0.23 or (distnew < 0.8 and speed > 0.05)
    history: int = 6
    fast: float = 0.23
    near: float = 0.8
    slow: float = 0.05
    # motionHandler.dive: |dir| >= 0.5 a dive, else a foot (robot metres, not scaled)
    dive_limit: float = 0.5
    #: ours: how far (m) the "dive" goes at most, and how long (s) the keeper stays there
    dive_reach: float = 0.5
    dive_hold: float = 2.0
    #: ours: the keeper's stance, this far (m) in front of its goal line, facing the field
    keeper_depth: float = 0.3
    #: ours: decision periods without the ball before BallNotFound's turn on the spot
    search_after: int = 15
    #: ours: coach.py hears dntBallDist every 0.25 s, and a miss writes 0: periods "seeing"
    see_frames: int = 3
    #: ours: the kick decision (Kick phase) is taken within this distance (m) of the ball, and
    #: kept until the ball moves ``recommit`` m or the robot is ``release`` m further off
    commit_radius: float = 0.5
    recommit: float = 0.25
    release: float = 0.3


DEFAULT_DUTCHNAO = DutchNaoParams()


@dataclass(frozen=True, slots=True)
class Scale:
    """Their field to ours: x, y and distances (the geometric mean)."""

    x: float
    y: float
    d: float


def scale(field: FieldSpec, params: DutchNaoParams = DEFAULT_DUTCHNAO) -> Scale:
    sx, sy = field.length / params.field_length, field.width / params.field_width
    return Scale(sx, sy, math.sqrt(sx * sy))


def ball_handler(robots: list[tuple[int, Point]], ball: Point, sees: dict[int, bool], me: int) -> int:
    """``deviseStrategy``: the nearest robot that sees the ball (the lower number on ties,
    their loop keeps the first strictly nearer); nobody: the robot itself."""
    best, out = math.inf, me
    for n, p in sorted(robots):
        if not sees.get(n, True):
            continue
        d = p.distance_to(ball)
        if d < best:
            best, out = d, n
    return out


def keep_distance_pose(me: Point, ball: Point, distance: float) -> Pose:
    """``KeepDistance``: on the line from the robot to the ball, ``distance`` before it, facing it."""
    dx, dy = ball.x - me.x, ball.y - me.y
    d = math.hypot(dx, dy)
    if d < 1e-9:
        return Pose(ball.x - distance, ball.y, 0.0)
    return Pose(ball.x - distance * dx / d, ball.y - distance * dy / d, math.atan2(dy, dx))


def goal_posts(field: FieldSpec) -> tuple[tuple[Point, Point], tuple[Point, Point]]:
    """Their goal's posts and ours, each (the one at -y, the one at +y)."""
    hx, g = field.half_length, 0.5 * field.goal_width
    return (Point(hx, -g), Point(hx, g)), (Point(-hx, -g), Point(-hx, g))


def seen_goal(
    view: Point, heading: float, field: FieldSpec, sweep: float
) -> tuple[str, tuple[float, ...]] | None:
    """``scanCircleGoal`` from ``view`` facing ``heading``: the head sweeps from right (-sweep)
    to left (+sweep); the first goal with both posts swept is returned ("theirs" / "ours", the
    posts' bearings relative to ``heading``, left first); with no whole goal, the first post
    swept alone; nothing in the sweep: None."""
    whole: list[tuple[float, str, tuple[float, ...]]] = []
    single: list[tuple[float, str, tuple[float, ...]]] = []
    for name, posts in zip(("theirs", "ours"), goal_posts(field), strict=True):
        b = [wrap_angle(math.atan2(q.y - view.y, q.x - view.x) - heading) for q in posts]
        inside = [a for a in b if abs(a) <= sweep]
        if len(inside) == 2:
            left, right = max(inside), min(inside)
            whole.append((left, name, (left, right)))
        for a in inside:
            single.append((a, name, (a,)))
    if whole:
        _, name, bearings = min(whole)
        return name, bearings
    if single:
        _, name, bearings = min(single)
        return name, bearings
    return None


def kick_angle(bearings: tuple[float, ...], params: DutchNaoParams = DEFAULT_DUTCHNAO) -> float:
    """``Kick``: ``(3 x first + second) / 4`` of a whole goal (first: the left post), or the one post."""
    if len(bearings) == 2:
        w = params.first_post_weight
        return w * bearings[0] + (1.0 - w) * bearings[1]
    return bearings[0]


def clear_turn(angle: float, params: DutchNaoParams = DEFAULT_DUTCHNAO) -> float:
    """``Kick``, cases 1 - 3: away from a goal 0.7 rad or more to one side, else to the left."""
    if angle >= params.clear_side:
        return -params.clear_angle
    return params.clear_angle


def kick_direction(
    ball: Point, heading: float, keeper_saw: bool, field: FieldSpec, params: DutchNaoParams = DEFAULT_DUTCHNAO
) -> tuple[str, float]:
    """The ``Kick`` phase at ``ball``, facing ``heading``: (mode, field direction of the kick)."""
    goal = seen_goal(ball, heading, field, params.sweep)
    if goal is None:
        return "straight", wrap_angle(heading)
    name, bearings = goal
    angle = kick_angle(bearings, params)
    if keeper_saw:
        return "clear", wrap_angle(heading + clear_turn(angle, params))
    return ("shoot" if name == "theirs" else "own-goal"), wrap_angle(heading + angle)


def dive_point(history: list[tuple[float, float]], params: DutchNaoParams = DEFAULT_DUTCHNAO) -> float | None:
    """``BallFoundKeep``: from six ball sightings (oldest first, keeper's body frame: x ahead,
    y left) the point (m, left positive) where the ball's line crosses the keeper's lateral
    axis, when it comes in fast enough; else None.  Theirs is ``dir`` = minus this."""
    half = params.history // 2
    if len(history) < params.history:
        return None
    old, new = history[-params.history : -half], history[-half:]
    xo, yo = sum(p[0] for p in old) / half, sum(p[1] for p in old) / half
    xn, yn = sum(p[0] for p in new) / half, sum(p[1] for p in new) / half
    d_new = math.hypot(xn, yn)
    speed = math.hypot(xo, yo) - d_new
    if not (speed > params.fast or (d_new < params.near and speed > params.slow)):
        return None
    if xo == xn:
        return None  # theirs divides by zero here
    return yn - xn * (yo - yn) / (xo - xn)


def dive_offset(crossing: float, params: DutchNaoParams = DEFAULT_DUTCHNAO) -> tuple[str, float]:
    """``motionHandler.dive``: a dive beyond 0.5 m, a foot nearer; ours: where the keeper goes."""
    kind = "dive" if abs(crossing) >= params.dive_limit else "foot"
    return kind, min(max(crossing, -params.dive_reach), params.dive_reach)


class DutchNaoBrain(TeamBrain):
    params: DutchNaoParams = DEFAULT_DUTCHNAO

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        s = scale(self.field, self.params)
        self.s = s
        #: decision periods since this robot last saw the ball
        self.unseen = 10**6
        #: when a team-mate keeper last "saw" the ball (``timeSinceKeepSawBall``)
        self.keeper_saw_at = -math.inf
        #: the Kick phase's decision (mode, direction) and the ball it was taken for
        self.commit: tuple[str, float] | None = None
        self.commit_ball: Point | None = None
        #: the keeper's ball sightings (body frame) and its dive
        self.sightings: deque[tuple[float, float]] = deque(maxlen=self.params.history)
        self.dive_until = -math.inf
        self.dive_target: Pose | None = None
        self.dive_kind = "dive"

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        self.unseen = 0 if perception.ball is not None else self.unseen + 1
        return super().think(perception)

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p, f = self.params, self.field
        b = clamp_ball(f, ball)
        me = perception.me
        if self.goalie or is_goalie(me):
            return self.keep(perception)
        alive: list[SeenRobot] = [r for r in (me, *perception.teammates) if not r.penalised]
        keeper = next((r for r in alive if is_goalie(r)), None)
        if keeper is not None and keeper.pose.point.distance_to(b) <= p.keeper_sight * self.s.d:
            self.keeper_saw_at = perception.time
        if self.unseen > p.search_after:
            self.commit = None
            return limited(self.body, 0.0, 0.0, self.body.max_turn), Annotation("P", mode="search")
        handler = me.number
        if p.coach:
            players = [(r.number, r.pose.point) for r in alive if not is_goalie(r)]
            handler = ball_handler(players, b, {me.number: self.unseen <= p.see_frames}, me.number)
        if handler != me.number:
            self.commit = None
            target = keep_distance_pose(me.pose.point, b, p.keep_distance * self.s.d)
            spot = on_field(target.point, f.half_length, f.half_width, 0.05)
            cmd = go_to(perception, self.body, Pose(spot.x, spot.y, target.theta))
            return cmd, Annotation("P", positioning_target=spot, mode="keep-distance")
        keeper_saw = perception.time - self.keeper_saw_at <= p.keeper_saw_time
        return self.handle(perception, b, keeper_saw)

    def handle(
        self, perception: Perception, ball: Point, keeper_saw: bool
    ) -> tuple[RobotCommand, Annotation]:
        """``BallFound`` (walk at the ball) then ``Kick`` (decide at the ball, kick)."""
        p = self.params
        me = perception.me.pose.point
        d = me.distance_to(ball)
        heading = math.atan2(ball.y - me.y, ball.x - me.x)
        if (
            self.commit is not None
            and self.commit_ball is not None
            and (ball.distance_to(self.commit_ball) > p.recommit or d > p.commit_radius + p.release)
        ):
            self.commit = None
        if self.commit is None and d <= p.commit_radius:
            self.commit = kick_direction(ball, heading, keeper_saw, self.field, p)
            self.commit_ball = ball
        if self.commit is None:
            cmd = approach_and_kick(perception, self.body, ball, heading, self.max_kick)
            return cmd, Annotation("K", positioning_target=ball, mode="approach")
        mode, direction = self.commit
        cmd = approach_and_kick(perception, self.body, ball, direction, self.max_kick)
        chosen = KickCandidate(ideal_target(ball, direction, self.max_kick), 1.0)
        return cmd, Annotation("K", chosen_kick=chosen, positioning_target=ball, mode=mode)

    def home(self) -> Pose:
        """The keeper's stance: its goal centre, ``keeper_depth`` in front of the line."""
        return Pose(-self.field.half_length + self.params.keeper_depth, 0.0, 0.0)

    def keep(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        """``BallFoundKeep`` / ``BallNotFoundKeep``: stand, watch the ball come, dive."""
        p = self.params
        me = perception.me.pose
        now = perception.time
        if now < self.dive_until and self.dive_target is not None:
            cmd = go_to(perception, self.body, self.dive_target, (), GOALIE_WALK)
            return cmd, Annotation("G", positioning_target=self.dive_target.point, mode=self.dive_kind)
        ball = perception.ball
        if ball is None:
            self.sightings.clear()
        else:
            dx, dy = ball.x - me.x, ball.y - me.y
            c, s = math.cos(me.theta), math.sin(me.theta)
            self.sightings.append((c * dx + s * dy, -s * dx + c * dy))
            crossing = dive_point(list(self.sightings), p)
            if crossing is not None:
                self.sightings.clear()
                kind, offset = dive_offset(crossing, p)
                home = self.home()
                # the point on the keeper's lateral axis (its body y), from where it stands
                tx, ty = me.x - math.sin(me.theta) * offset, me.y + math.cos(me.theta) * offset
                ty = min(
                    max(ty, home.y - p.dive_reach - 0.5 * self.field.goal_width),
                    home.y + p.dive_reach + 0.5 * self.field.goal_width,
                )
                self.dive_target = Pose(tx, ty, me.theta)
                self.dive_kind = kind
                self.dive_until = now + p.dive_hold
                cmd = go_to(perception, self.body, self.dive_target, (), GOALIE_WALK)
                return cmd, Annotation("G", positioning_target=self.dive_target.point, mode=kind)
        home = self.home()
        cmd = go_to(perception, self.body, home, (), GOALIE_WALK)
        return cmd, Annotation("G", positioning_target=home.point, mode="stance")


def make_dutchnao(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> DutchNaoBrain:
    return DutchNaoBrain(number, preset, rng, body or BodySpec())
