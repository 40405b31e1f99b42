"""An HTWK-like team (after Nao-Team HTWK's RoboCup 2016 team strategy, github.com/NaoHTWK/HTWKStrategy).

What it is after: the strategy HTWK Leipzig released after RoboCup 2016 (the implementation of
F. Mewes' bachelor thesis), commit 4886a577 (2016-12-01), ``engine/teamstrategy/``:
``teamstrategyrobocup.cpp`` / ``.h`` (``play``, ``findStriker``, ``choseFixSpot``,
``analyseDistance``, ``decideFixSpot``, ``nearNeighbor``, ``getATKValuation``,
``getDEFValuation``), ``strikerBehaviour.cpp`` (``StrikerBehaviour::run``), the orders in
``order/`` and ``includes/include/envinfo.h`` (``ball_precision``), ``fw_constants.h`` (their
9 x 6 m field).  Every robot runs the same code on its own world model:

* **Striker** (``findStriker``): the robots on the field (the goalie too), nearest the ball
  first; the first that sees the ball (precision at least ``INTERPOLATION``: seen this frame or
  the last; ``LONG_INTERPOLATION``, several frames, in the first 5 s of play) is the striker,
  but the goalie only within 1.5 m of the ball (or with two robots or fewer on the field).  A
  robot nearer than the striker that does not see the ball is "stupid": it walks to the ball.
  Against switching: a new striker replaces the last one only if their distances, the new one's
  x 1.1 and the last one's x 0.9 when the ball is ahead of it, differ by 0.5 m or more.
* **Striker behaviour** (``StrikerBehaviour::run``): farther than 3 m (``MAX_PASS_DISTANCE``)
  from both goal points (their goal line, 0.7 m either side of the centre; the threshold x 1.1
  after a shot, x 0.9 after a pass) it passes to the team-mate at least 1.7 m ahead of the ball
  whose x is nearest 2.5 m ahead of it (``MoveBallOrder`` to the mate, 0.3 m further on unless
  the mate is within 0.3 m of the ball's y; a new mate within 0.5 m of the last one keeps the
  last pass), and with no such mate dribbles at the goal (``DRIBL_GOAL``); nearer, it shoots
  (``SHOOT_GOAL``).  Both goal decisions move the ball at their goal 0.1 m behind the line,
  0.2 m off centre (``goalChance[5]``).
* **Field players off the ball** (``WALK``): all our robots on the field (the goalie and the
  striker too) ranked by x; the front ``num_atk``, half the field players (one more with an odd
  count in ``playMode``), are attackers, the rest defenders (``decideFixSpot``).
  ``playMode`` is on when the ball is past x = -0.75 m after our kick-off or past x = 1.5 m
  after theirs.  Each tries the cells of a 4 x 5 m grid, 0.25 m apart, round
  its fixed spot ((2, 0) attacking, (-2, 0) defending) and walks to the cell of the least
  rating (``getATKValuation`` / ``getDEFValuation``: :func:`_rate`).
* **Goalie** (``KeepGoalOrder``): the shared goal keeping, unless it is the striker.

Distances on HTWK's 9 x 6 m field are scaled by our L / 9 (along x), W / 6 (along y), the
geometric mean of the two (distances between points; all three are one number on our presets:
2/3 on spl2009, 1 on spl2020 / spl2023), their normaliser ``FIELD_WIDTH`` is our width and the
goal points' y scale with our goal width / 1.5 m.
*Ours / simplified:* the executing behaviours (walk, kick, dribble, the goalie's keep-goal) run
on the robots and are not in the release: the shared approach-and-kick (a shot with the longest
kick, a dribble with the shortest, a pass as long as the distance), go-to (facing the ball; their
``WalkToPositionOrder`` has ``useA`` false) and goalie; team-mates are taken to see the ball (no
ball sharing between our robots), so only the robot itself can be "stupid"; the team ball is the
remembered ball (so ``NOBALL``, no team ball at all, does not happen); the READY positions
(``tactics/kickoff_*.conf`` with the assignment by least squared distances) and the 5 / 9 s
kick-off waits are the shared set plays.  Their ``envinfo.h`` has +y to the right: the goal
aim (-0.2 m there) is +0.2 m here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.types import (
    Annotation,
    BodySpec,
    GamePhase,
    KickCandidate,
    Perception,
    RobotCommand,
    SeenRobot,
)
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.passing import FloatArray
from soccermdp.domain.teams.squad import face_ball_at, on_field
from soccermdp.domain.teams.striker import guard, ideal_target


@dataclass(frozen=True, slots=True)
class HtwkParams:
    """HTWK's constants (metres on their 9 x 6 m field, goal 1.5 m, unless said)."""

    field_length: float = 9.0  # fw_constants.h FIELD_LENGTH
    field_width: float = 6.0  # fw_constants.h FIELD_WIDTH
    goal_width: float = 1.5  # SPL 2016
    # teamstrategyrobocup.h
    defensive_at_line: float = -0.75  # DEFENSIVE_AT_LINE
    offensive_at_line: float = 1.5  # OFFENSIVE_AT_LINE
    # choseFixSpot: fixPointATK / fixPointDEF
    fix_x: float = 2.0
    # play(), case WALK: the grid from the fixed spot -2 .. +2 m (x), -2.5 .. +2.5 m (y), 0.25 m
    grid_half_x: float = 2.0
    grid_half_y: float = 2.5
    grid_step: float = 0.25
    # getATKValuation / getDEFValuation
    max_border_radius: float = 0.8
    distance_to_y: float = 1.5
    pass_avg_distance: float = 3.0
    goal_avg_distance: float = 2.5
    def_neighbour: float = 1.0  # neiValuation: max(0, 1 - nearest)
    def_ball: float = 4.0  # ballValuation: max(0, (d - 4) / FIELD_WIDTH)
    goal_behind: float = 0.2  # goal = (-(FIELD_SIZE_X + 0.2), 0)
    off_segment: float = 10.0  # betweenBallnGoal outside the segment
    friends_radius: float = 1.5  # betweenFriends: team-mates within 1.5 m of me
    # findStriker
    goalie_reach: float = 1.5
    new_striker_penalty: float = 1.1
    last_striker_bonus: float = 0.9
    switch_margin: float = 0.5
    long_interpolation_time: float = 5.0  # playTime < 5: LONG_INTERPOLATION
    # strikerBehaviour.cpp
    max_pass_distance: float = 3.0  # MAX_PASS_DISTANCE
    after_shot: float = 1.1
    after_pass: float = 0.9
    goal_point_y: float = 0.7  # goalChance[0] / [8]: (FIELD_SIZE_X, +-0.7)
    aim_behind: float = 0.1  # goalChance[5]: (FIELD_SIZE_X + 0.1, -0.2)
    aim_y: float = 0.2  # -0.2 in their frame (+y right, envinfo.h), +0.2 in ours
    pass_ahead_min: float = 1.7  # ball.x + 1.7 <= mate.x
    pass_ahead: float = 2.5  # |mate.x - ball.x - 2.5| least
    pass_lane: float = 0.3  # |ball.y - mate.y| <= 0.3: to the mate, else 0.3 m beyond it
    pass_lead: float = 0.3
    same_pass: float = 0.5  # dist(new, lastPassPos) <= 0.5: keep the last pass order
    # ours: envinfo.h's precisions in frames (0.1 s decision periods): INTERPOLATION "from the last
    # frame", LONG_INTERPOLATION "from one of several previous frames" (several: 5)
    interpolation_frames: int = 1
    long_interpolation_frames: int = 5


DEFAULT_HTWK = HtwkParams()


@dataclass(frozen=True, slots=True)
class Scale:
    """HTWK's field to ours: x, y, distances (the geometric mean of x and y) and goal width."""

    x: float
    y: float
    d: float
    goal: float


def scale(field: FieldSpec, params: HtwkParams = DEFAULT_HTWK) -> Scale:
    sx, sy = field.length / params.field_length, field.width / params.field_width
    return Scale(sx, sy, math.sqrt(sx * sy), field.goal_width / params.goal_width)


def play_mode(ball_x: float, had_kickoff: bool, field: FieldSpec, params: HtwkParams = DEFAULT_HTWK) -> bool:
    """``playMode`` (true: attacking): the ball past -0.75 m after our kick-off, past 1.5 m after theirs."""
    s = scale(field, params)
    line = params.defensive_at_line if had_kickoff else params.offensive_at_line
    return ball_x > line * s.x


def attackers(field_count: int, mode: bool) -> int:
    """``decideFixSpot``'s ``num_atk``: half the field players, one more if odd and attacking."""
    half = field_count // 2
    return half + 1 if field_count > 2 * half and mode else half


def is_attacker(me: int, alive: list[tuple[int, float]], field_count: int, mode: bool) -> bool:
    """``analyseDistance`` + ``decideFixSpot``: my rank among everyone on the field (the goalie
    too) by distance to their goal line, ties to the lower number, is below ``num_atk``."""
    order = [n for _, n in sorted((-x, n) for n, x in alive)]
    return order.index(me) < attackers(field_count, mode)


def candidates(fix_x: float, field: FieldSpec, params: HtwkParams = DEFAULT_HTWK) -> FloatArray:
    """The grid of ``play`` (case WALK) round the fixed spot (``fix_x``, 0), x-major as their loops,
    cells off the field left out: (k, 2)."""
    s = scale(field, params)
    n_x = round(2.0 * params.grid_half_x / params.grid_step)
    n_y = round(2.0 * params.grid_half_y / params.grid_step)
    xs = fix_x - params.grid_half_x * s.x + params.grid_step * s.x * np.arange(n_x)
    ys = -params.grid_half_y * s.y + params.grid_step * s.y * np.arange(n_y)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
    keep = (np.abs(pts[:, 0]) <= field.half_length) & (np.abs(pts[:, 1]) <= field.half_width)
    out: FloatArray = pts[keep]
    return out


@njit(cache=True)
def _rate(
    attack: bool,
    pts: FloatArray,
    me_x: float,
    me_y: float,
    mates: FloatArray,
    ball_x: float,
    ball_y: float,
    c: FloatArray,
    out: FloatArray,
) -> None:  # pragma: no cover - compiled
    """``getATKValuation`` (``attack``) or ``getDEFValuation`` of every cell into ``out``: their
    loops, one cell at a time (a numpy version with two dozen temporaries cost ~250 us a think
    at 7 v 7).  ``c``: the scaled constants of :func:`_constants`, in its order."""
    hx, hy, w, border_r, dy, pass_d, goal_d, unit, def_ball, gx, off_seg, near, bw = c
    abx = ball_x - gx
    aby = ball_y
    ab2 = abx * abx + aby * aby
    for i in range(pts.shape[0]):
        x = pts[i, 0]
        y = pts[i, 1]
        to_border = min(max(0.0, hx - abs(x)), max(0.0, hy - abs(y)))
        border = max(0.0, (border_r - to_border) / border_r)
        nearest = math.inf
        for k in range(mates.shape[0]):
            nearest = min(nearest, math.hypot(x - mates[k, 0], y - mates[k, 1]))
        walk = math.hypot(x - me_x, y - me_y) / w
        ball_d = math.hypot(x - ball_x, y - ball_y)
        if attack:
            mid = max(0.0, (abs(y) - dy) / dy)
            nei = max(0.0, (pass_d - nearest) / pass_d)
            max_ball = max(0.0, (ball_d - pass_d) / pass_d)
            goal_border = abs((goal_d - max(0.0, hx - abs(x))) / goal_d)
            out[i] = 3 * border + 3 * nei + bw * max_ball + goal_border + 2 * walk + mid
            continue
        nei = max(0.0, (unit - nearest) / unit)
        ball_v = max(0.0, (ball_d - def_ball) / w)
        lam = ((x - gx) * abx + y * aby) / ab2 if ab2 > 0.0 else math.nan
        inside = lam > 0.0 and lam < 1.0
        between = math.hypot(x - (gx + lam * abx), y - lam * aby) / w if inside else off_seg
        friends = 0.0
        for k in range(mates.shape[0]):
            mx = mates[k, 0]
            my = mates[k, 1]
            bx = me_x - x
            by = me_y - y
            b2 = bx * bx + by * by
            if b2 == 0.0 or math.hypot(me_x - mx, me_y - my) >= near:
                continue  # 0 / 0 in theirs: the comparisons with NaN fail
            lf = ((mx - x) * bx + (my - y) * by) / b2
            if lf > 0.0 and lf < 1.0:
                diff = math.hypot(mx - (x + lf * bx), my - (y + lf * by))
                friends += max(0.0, 1.0 - diff / w)
        out[i] = 3 * border + 2 * walk + 4 * nei + 6 * between + bw * ball_v + 3 * friends


def _constants(attack: bool, mode: bool, field: FieldSpec, params: HtwkParams) -> FloatArray:
    """The kernel's constants on our field (see :class:`HtwkParams` for their source lines)."""
    s = scale(field, params)
    # ballWeight: ATK 2 (4 defending), DEF 2 (6 attacking)
    bw = (2.0 if mode else 4.0) if attack else (6.0 if mode else 2.0)
    return np.array(
        [
            field.half_length,
            field.half_width,
            field.width,  # FIELD_WIDTH, the normaliser
            params.max_border_radius * s.d,
            params.distance_to_y * s.y,
            params.pass_avg_distance * s.d,
            params.goal_avg_distance * s.x,
            params.def_neighbour * s.d,
            params.def_ball * s.d,
            -(field.half_length + params.goal_behind * s.x),
            params.off_segment,
            params.friends_radius * s.d,
            bw,
        ]
    )


def valuation(
    attack: bool,
    points: FloatArray,
    me: Point,
    mates: FloatArray,
    ball: Point,
    mode: bool,
    field: FieldSpec,
    params: HtwkParams = DEFAULT_HTWK,
) -> FloatArray:
    """``getATKValuation`` (``attack``) or ``getDEFValuation`` at each row of ``points`` (the
    least is best); ``mates`` (k, 2) every other robot of ours on the field."""
    out = np.empty(points.shape[0])
    pts = np.ascontiguousarray(points, dtype=np.float64)
    m = np.ascontiguousarray(mates, dtype=np.float64).reshape(-1, 2)
    c = _constants(attack, mode, field, params)
    _rate(attack, pts, me.x, me.y, m, ball.x, ball.y, c, out)
    return out


def best_cell(
    attack: bool,
    me: Point,
    mates: FloatArray,
    ball: Point,
    mode: bool,
    field: FieldSpec,
    params: HtwkParams = DEFAULT_HTWK,
    grid: FloatArray | None = None,
) -> Point:
    """The cell of the least rating round the fixed spot (the first of equals, as their loop);
    ``grid``: :func:`candidates` of that spot, if the caller keeps it."""
    s = scale(field, params)
    fix_x = params.fix_x * s.x if attack else -params.fix_x * s.x
    pts = candidates(fix_x, field, params) if grid is None else grid
    v = valuation(fix_x >= 0.0, pts, me, mates, ball, mode, field, params)
    k = int(np.argmin(v))
    return Point(float(pts[k, 0]), float(pts[k, 1]))


def pick_striker(
    alive: list[tuple[int, float]],
    sees: dict[int, bool],
    me: int,
    goalie_far: float,
    many: bool,
) -> tuple[int | None, bool]:
    """``findStriker``'s search: (the striker, am I "stupid"); ``alive`` is (number, distance to
    the ball); ``goalie_far`` the goalie's reach; ``many`` whether more than two are on the field."""
    striker: int | None = None
    stupid = False
    for n, d in sorted(alive, key=lambda a: (a[1], a[0])):
        if sees.get(n, True):
            if n == 1 and d >= goalie_far and many:
                continue
            striker = n
            break
        if n == me:
            stupid = True
    return striker, stupid


def keep_striker(
    striker: int, last: int, d_new: float, d_last: float, ball_ahead_of_last: bool, margin: float,
    params: HtwkParams = DEFAULT_HTWK,
) -> int:
    """``findStriker``'s switch damping: the last striker stays unless the new one is clearly nearer."""
    a = d_new * params.new_striker_penalty
    b = d_last * (params.last_striker_bonus if ball_ahead_of_last else 1.0)
    return last if abs(a - b) < margin else striker


def pass_mate(
    ball: Point, mates: list[Point], field: FieldSpec, params: HtwkParams = DEFAULT_HTWK
) -> Point | None:
    """The pass receiver: a mate at least 1.7 m ahead of the ball, x nearest 2.5 m ahead (first of equals)."""
    s = scale(field, params)
    best, out = math.inf, None
    for m in mates:
        if ball.x + params.pass_ahead_min * s.x <= m.x:
            dx = abs(m.x - ball.x - params.pass_ahead * s.x)
            if best > dx:
                best, out = dx, m
    return out


def pass_target(ball: Point, mate: Point, field: FieldSpec, params: HtwkParams = DEFAULT_HTWK) -> Point:
    """``MoveBallOrder``'s point: the mate, or 0.3 m beyond it when it is off the ball's y by more."""
    s = scale(field, params)
    if abs(ball.y - mate.y) <= params.pass_lane * s.y:
        return mate
    return Point(mate.x + params.pass_lead * s.x, mate.y)


def should_pass(ball: Point, last: str, field: FieldSpec, params: HtwkParams = DEFAULT_HTWK) -> bool:
    """Far (3 m, x 1.1 after a shot, x 0.9 after a pass) from both goal points: pass or dribble."""
    s = scale(field, params)
    f = {"shoot": params.after_shot, "pass": params.after_pass}.get(last, 1.0)
    limit = params.max_pass_distance * s.d * f
    gy = params.goal_point_y * s.goal
    hx = field.half_length
    return math.hypot(ball.x - hx, ball.y - gy) > limit and math.hypot(ball.x - hx, ball.y + gy) > limit


def goal_aim(field: FieldSpec, params: HtwkParams = DEFAULT_HTWK) -> Point:
    """``goalChance[5]``: 0.1 m behind their goal line, 0.2 m off centre."""
    s = scale(field, params)
    return Point(field.half_length + params.aim_behind * s.x, params.aim_y * s.goal)


class HtwkBrain(TeamBrain):
    params: HtwkParams = DEFAULT_HTWK

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        self.min_kick = min(preset.decision.kicks)
        #: the game controller's ``kickoffTeam``: whether the last kick-off was ours
        self.had_kickoff = False
        #: ``lastKickOffTime``: when PLAYING started
        self.play_start = 0.0
        #: decision periods since this robot last saw the ball
        self.unseen = 10**6
        #: ``strikerState``: the last striker this robot chose
        self.last_striker: int | None = None
        #: StrikerBehaviour's statics: the last decision, the last receiver, the last pass point
        self.last_decision = "none"
        self.last_pass_pos: Point | None = None
        self.pass_order: Point | None = None
        sx = scale(self.field, self.params).x
        #: the two grids of ``play`` (case WALK), attacking and defending
        fix = self.params.fix_x * sx
        self.grids = {a: candidates(fix if a else -fix, self.field, self.params) for a in (True, False)}

    def think(self, perception: Perception) -> tuple[RobotCommand, Annotation]:
        if perception.our_kickoff:
            self.had_kickoff = True
        elif perception.their_kickoff:
            self.had_kickoff = False
        if perception.phase is not GamePhase.PLAYING:
            self.play_start = perception.time
            self.last_striker = None
        self.unseen = 0 if perception.ball is not None else self.unseen + 1
        return super().think(perception)

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        p, f = self.params, self.field
        s = scale(f, p)
        b = clamp_ball(f, ball)
        me = perception.me
        alive: list[SeenRobot] = [r for r in (me, *perception.teammates) if not r.penalised]
        play_time = perception.time - self.play_start
        early = play_time < p.long_interpolation_time
        frames = p.long_interpolation_frames if early else p.interpolation_frames
        i_see = self.unseen <= frames
        dist = [(r.number, r.pose.point.distance_to(b)) for r in alive]
        reach = p.goalie_reach * s.d
        striker, stupid = pick_striker(dist, {me.number: i_see}, me.number, reach, len(alive) > 2)
        last = self.last_striker
        if last is not None and (last not in dict(dist) or (last == me.number and not i_see)):
            last = None
        if last is not None and striker is not None and last != striker:
            lp = next(r for r in alive if r.number == last).pose
            striker = keep_striker(
                striker, last, dict(dist)[striker], dict(dist)[last], b.x > lp.x, p.switch_margin * s.d, p
            )
        self.last_striker = striker
        if striker == me.number:
            return self.strike(perception, b, alive)
        if stupid:
            cmd = go_to(perception, self.body, Pose(b.x, b.y, math.atan2(b.y - me.pose.y, b.x - me.pose.x)))
            return cmd, Annotation("G" if is_goalie(me) else "P", positioning_target=b, mode="stupid")
        if self.goalie or is_goalie(me):
            return guard(perception, self.body, f, b, self.max_kick)
        keeper_on = any(is_goalie(r) for r in alive)
        field_count = len(alive) - (1 if keeper_on else 0)
        mode = play_mode(b.x, self.had_kickoff, f, p)
        attack = is_attacker(me.number, [(r.number, r.pose.x) for r in alive], field_count, mode)
        mates = np.array(
            [(r.pose.x, r.pose.y) for r in alive if r.number != me.number], dtype=np.float64
        ).reshape(-1, 2)
        spot = best_cell(attack, me.pose.point, mates, b, mode, f, p, self.grids[attack])
        spot = on_field(spot, f.half_length, f.half_width, 0.05)
        return face_ball_at(perception, self.body, spot, b), Annotation(
            "P", positioning_target=spot, mode="attack" if attack else "defend"
        )

    def strike(
        self, perception: Perception, ball: Point, alive: list[SeenRobot]
    ) -> tuple[RobotCommand, Annotation]:
        """``StrikerBehaviour::run``: pass ahead, or dribble at the goal; near the goal, shoot."""
        p, f = self.params, self.field
        role = "K"
        if should_pass(ball, self.last_decision, f, p):
            mates = [r.pose.point for r in alive if r.number != perception.me.number]
            mate = pass_mate(ball, mates, f, p)
            if mate is not None:
                s = scale(f, p)
                keep = (
                    self.pass_order is not None
                    and self.last_pass_pos is not None
                    and mate.distance_to(self.last_pass_pos) <= p.same_pass * s.d
                )
                if not keep:
                    self.last_pass_pos = mate
                    self.pass_order = pass_target(ball, mate, f, p)
                    self.last_decision = "pass"
                assert self.pass_order is not None
                target = self.pass_order
                d = min(max(ball.distance_to(target), self.min_kick), self.max_kick)
                return self.kick(perception, ball, target, d, role, "pass")
            self.last_decision = "dribble"
            self.last_pass_pos = None
            return self.kick(perception, ball, goal_aim(f, p), self.min_kick, role, "dribble")
        self.last_pass_pos = None
        self.last_decision = "shoot"
        return self.kick(perception, ball, goal_aim(f, p), self.max_kick, role, "shoot")

    def kick(
        self, perception: Perception, ball: Point, target: Point, distance: float, role: str, mode: str
    ) -> tuple[RobotCommand, Annotation]:
        direction = math.atan2(target.y - ball.y, target.x - ball.x)
        cmd = approach_and_kick(perception, self.body, ball, direction, distance)
        chosen = KickCandidate(ideal_target(ball, direction, distance), 1.0)
        return cmd, Annotation(role, chosen_kick=chosen, positioning_target=target, mode=mode)


def make_htwk(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> HtwkBrain:
    return HtwkBrain(number, preset, rng, body or BodySpec())
