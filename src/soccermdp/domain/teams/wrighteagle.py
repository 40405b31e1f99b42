"""A WrightEagle-like team (after the WrightEagle 2D base, github.com/wrighteagle2d/wrighteaglebase).

What it is after: WrightEagle (USTC; RoboCup 2D soccer simulation champion 2009, 2011 and
2013-2015), its base code release (C++), commit 758b7fc3 (2022-09-18, "minor update"; the
2010 base with later clean-ups).  Files read: ``src/DecisionTree.cpp`` (``Search``: penalty,
set play, then ``BehaviorAttackPlanner`` and, only if that planned nothing, ``BehaviorDefensePlanner``
or for the goalie ``BehaviorGoaliePlanner``; the best behaviour by its evaluation),
``BehaviorAttack.cpp``, ``BehaviorIntercept.cpp``, ``BehaviorShoot.cpp``, ``BehaviorPass.cpp``,
``BehaviorDribble.cpp``, ``BehaviorHold.cpp``, ``BehaviorPosition.cpp``, ``BehaviorDefense.cpp``,
``BehaviorFormation.cpp``, ``BehaviorBlock.cpp``, ``BehaviorMark.cpp``, ``BehaviorGoalie.cpp``,
``Strategy.cpp`` (``BallPossessionAnalyse``, ``SituationAnalyse``, ``GetTeammateSBSPPosition``),
``Analyser.cpp`` (the "light house": the ball's interception point), ``InterceptInfo.cpp``
(``CalcTightInterception``: the first cycle at which the player reaches the ball's predicted
position), ``Dasher.cpp`` (``CycleNeedToPoint``: a turn, then the run; backwards if that is
quicker), ``Formation.cpp`` (``GetTeammateFormationPoint``, ``SetHInterval``, ``SetVInterval``),
``formations/433_Attack`` and ``433_Defend``, ``PositionInfo.cpp`` (``GetShootAngle``),
``Evaluation.cpp`` with ``Net.cpp`` and ``data/sensitivity.net`` (the position evaluation: a
2-6-1 sigmoid network on the normalised position; its 25 weights are copied below) and
``conf/server.conf`` / ``conf/player.conf`` for the constants.

Scaling: rcss metres (a 105 x 68 m pitch) are scaled by L / 105 in x and in distances, by
W / 68 for the formation's widths; an rcss *cycle* of running (``player_speed_max`` 1.05 m)
becomes the time our robot needs for 1.05 m scaled (0.3 s on the 6 m field).  Angles and the
evaluation network (it reads normalised coordinates) are not scaled.  The module's docs
(docs/teams-pool5d.md) list what was taken and what was simplified.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.spec import BallSpec
from soccermdp.domain.sim.types import (
    Annotation,
    BodySpec,
    KickCandidate,
    Perception,
    RobotCommand,
    SeenRobot,
)
from soccermdp.domain.skills.goalie import GOALIE_WALK, clear_direction
from soccermdp.domain.skills.goto import go_to
from soccermdp.domain.skills.kick import approach_and_kick, kick_pose, kick_standoff
from soccermdp.domain.teams.aim import Commitment
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.cyrus import offside_line
from soccermdp.domain.teams.formation_table import FloatArray
from soccermdp.domain.teams.squad import face_ball_at, on_field
from soccermdp.domain.teams.striker import ideal_target

# --------------------------------------------------------------------------- the evaluation net

#: ``data/sensitivity.net`` (binary: 3 layers of 2, 6, 1 units; per unit its input weights, then
#: its bias): the hidden layer's rows (w_x, w_y, bias).
NET_HIDDEN = np.array(
    [
        [0.5641151098043068, -0.863492124367377, -0.7356658221280923],
        [-3.788385258967547, -0.8258296840769982, 3.6324938918953635],
        [-3.9143862026874494, 0.24013002510456236, -2.2824803312405146],
        [-3.1312706666879517, -0.7176849387927917, 3.0211692262088086],
        [-0.22017457705201263, 0.40549378836389555, -1.1237726811818474],
        [-5.918544048115403, -0.21767053293290037, 3.4952349670028777],
    ]
)
#: The output unit's six weights, then its bias.
NET_OUTPUT = np.array(
    [
        -0.6190683852541555,
        3.4357199057033654,
        -4.224576009305835,
        2.7521910903764026,
        0.4559655358291419,
        -4.751287637886109,
        -0.6021740221299955,
    ]
)


def evaluate_positions(field: FieldSpec, xy: FloatArray, ourside: bool) -> FloatArray:
    """``Evaluation::EvaluatePosition`` at each row of ``xy`` (n, 2): the net on
    (x / (L/2), |y| / (W/2) * 2 - 1), x negated when not ``ourside`` (as the source does)."""
    x = xy[:, 0] / field.half_length
    if not ourside:
        x = -x
    y = np.abs(xy[:, 1]) / field.half_width * 2.0 - 1.0
    z = NET_HIDDEN[:, 0][None, :] * x[:, None] + NET_HIDDEN[:, 1][None, :] * y[:, None] + NET_HIDDEN[:, 2]
    h = 1.0 / (1.0 + np.exp(-z))
    out: FloatArray = 1.0 / (1.0 + np.exp(-(h @ NET_OUTPUT[:6] + NET_OUTPUT[6])))
    return out


def evaluate(field: FieldSpec, p: Point, ourside: bool) -> float:
    return float(evaluate_positions(field, np.array([[p.x, p.y]]), ourside)[0])


# --------------------------------------------------------------------------- parameters


@dataclass(frozen=True, slots=True)
class WrightEagleParams:
    """WrightEagle's constants in rcss metres / cycles / degrees unless said (scaled at use)."""

    pitch_length: float = 105.0
    pitch_width: float = 68.0
    #: server.conf ``player_speed_max``: one cycle of running
    player_speed_max: float = 1.05
    #: server.conf ``ball_decay`` and ``ball_speed_max`` (m/cycle), for the kick speeds' rolls
    ball_decay: float = 0.94
    ball_speed_max: float = 3.0
    #: BehaviorPass: ``GetBallSpeed(5, distance)``, at least 2.0 m/cycle
    pass_cycles: int = 5
    pass_min_speed: float = 2.0
    #: BehaviorPass: a pass is blocked by an opponent within 10 degrees of its line, not more
    #: than 3 m further than the receiver
    pass_block_angle: float = 10.0
    pass_block_extra: float = 3.0
    #: BehaviorDribble: -90 .. 90 degrees every 2.5; opponents within 15 m and 10 degrees block
    dribble_step: float = 2.5
    dribble_block_angle: float = 10.0
    dribble_block_range: float = 15.0
    #: fast dribble: kicked at the effective top speed towards a point 10 cycles on, no opponent
    #: within 12 cycles of running of it; valued by the mean of 8 points along
    dribble_fast_cycles: float = 10.0
    dribble_fast_clear: float = 12.0
    dribble_fast_points: int = 8
    #: player.conf ``shoot_max_distance``
    shoot_max_distance: float = 32.5
    #: GetShootAngle's margins (degrees: Rad2Deg(1/10), Rad2Deg(1/4))
    shoot_margin_a: float = math.degrees(0.1)
    shoot_margin_b: float = math.degrees(0.25)
    #: BehaviorShoot: the open interval must exceed 3 x the kick's random angle; GetRandAngle at
    #: full power, ball speed max 3, the ball still at the ideal spot: kick_rand 0.1 x 1.0 / 3
    shoot_rand_angle: float = math.degrees(0.1 / 3.0)
    shoot_rand_times: float = 3.0
    #: BehaviorIntercept: mine <= the sure opponent's + 1 cycle; the double-team distance
    intercept_slack: float = 1.0
    double_team: float = 1.0
    #: InterceptInfo::AnalyseInterceptSolution: the interception point within the pitch + 4 m
    intercept_buffer: float = 4.0
    #: BehaviorHold: the sure opponent within 2 cycles
    hold_cycles: float = 2.0
    #: BehaviorClear (in BehaviorPass): -45 .. 45 degrees every 2.5 off the body
    clear_scan: float = 45.0
    clear_step: float = 2.5
    #: Strategy::SituationAnalyse: their control with the ball behind x = -10 m is defence
    defence_x: float = -10.0
    #: BehaviorFormation: defenders cover the posts with the ball behind x = -25 m
    post_cover_x: float = -25.0
    #: SBSP: 1 m behind the offside line (AT_POINT_BUFFER); forwards not behind x = -1 m;
    #: a goalie in control focuses the centre back 9 m up
    at_point_buffer: float = 1.0
    forward_min_x: float = -1.0
    goalie_focus_shift: float = 9.0
    #: BehaviorPosition: 1 m up with an opponent within 1 m; 2 m aside off an opponent within 1.5 m
    position_push: float = 1.0
    position_opp: float = 1.5
    position_shift: float = 2.0
    #: formations/433_*: FORMATIONMAX_X / _Y, H intervals (back-middle, middle-front), V intervals
    formation_max_x: float = 50.0
    formation_max_y: float = 25.0
    attack_h: tuple[float, float] = (13.5, 10.5)
    attack_v: tuple[float, float, float] = (9.0, 13.0, 16.0)
    defend_h: tuple[float, float] = (9.5, 13.5)
    defend_v: tuple[float, float, float] = (9.0, 10.0, 16.0)
    #: server.conf goal area (5.5 x 18.32 m) and penalty area (16.5 x 40.32 m)
    goal_area_length: float = 5.5
    goal_area_half_width: float = 9.16
    penalty_area_length: float = 16.5
    penalty_area_half_width: float = 20.16
    #: kickable_area (player_size 0.3 + kickable_margin 0.7 + ball_size 0.085): the mark's buffer
    kickable_area: float = 1.085
    #: ours: within this (m) of the ball a robot plans its kicks (rcss' kickable area scaled is
    #: smaller than our body), and an opponent this near "has" it
    reach: float = 0.4
    #: ours: the ball's path is sampled every 0.1 s (the decision period)
    dt: float = 0.1
    #: ours: the holder keeps its choice while the ball moved less than this (m) and it is this
    #: near it (helios' values, :class:`~soccermdp.domain.teams.aim.Commitment`)
    commit_ball: float = 0.3
    commit_near: float = 0.6


DEFAULT_WE = WrightEagleParams()

#: Field players per line (defenders, midfielders, forwards) for 1..10 field players: 4-3-3 (the
#: 433 files) with fewer robots kept in those proportions (ours).
LINE_UPS: dict[int, tuple[int, int, int]] = {
    1: (0, 1, 0),
    2: (1, 0, 1),
    3: (1, 1, 1),
    4: (2, 1, 1),
    5: (2, 2, 1),
    6: (2, 2, 2),
    7: (3, 2, 2),
    8: (3, 3, 2),
    9: (4, 3, 2),
    10: (4, 3, 3),
}


def line_up(m: int) -> tuple[int, int, int]:
    """The line-up of ``m`` field players (more than 10: the extra ones in midfield)."""
    if m in LINE_UPS:
        return LINE_UPS[m]
    d, mid, f = LINE_UPS[10]
    return d, mid + m - 10, f


@dataclass(frozen=True, slots=True)
class Role:
    """A field player's place in the formation: its line (1 defender, 2 midfielder, 3 forward),
    its index along the line (1 = the left, +y) and the line's size."""

    line: int
    index: int
    size: int


def role_of(number: int, robots: int) -> Role:
    """Robot ``number`` (2..robots) fills the defenders, then the midfield, then the forwards."""
    sizes = line_up(robots - 1)
    k = number - 2
    for line, size in enumerate(sizes, start=1):
        if k < size:
            return Role(line, k + 1, size)
        k -= size
    return Role(2, 1, 1)  # not reached for 2 <= number <= robots


class Formation:
    """``TeammateFormation`` of one 433 file on our field: the ball factors, the offsets, the
    active fields (``SetHInterval`` / ``SetVInterval``), in our frame (+y left: rcss y negated)."""

    def __init__(
        self,
        field: FieldSpec,
        robots: int,
        h: tuple[float, float],
        v: tuple[float, float, float],
        params: WrightEagleParams = DEFAULT_WE,
    ) -> None:
        p = params
        self.robots = robots
        self.sx = field.length / p.pitch_length
        self.sy = field.width / p.pitch_width
        sizes = line_up(robots - 1)
        # ball factors are ratios: the same on any field
        self.h_factor = max(0.0, (p.formation_max_x - (h[0] + h[1]) / 2.0) / p.pitch_length * 2.0)
        wide = max(v[i] * (sizes[i] - 1) for i in range(3) if sizes[i] > 0)
        self.v_factor = max(0.0, (p.formation_max_y - wide / 2.0) / p.pitch_width * 2.0)
        self.h, self.v = h, v
        self.max_x, self.max_y = p.formation_max_x, p.formation_max_y

    def offset(self, role: Role) -> Point:
        """``mOffsetMatrix[0][i]``: the role's offset from the formation centre (our metres)."""
        dx = (-self.h[0], 0.0, self.h[1])[role.line - 1]
        iy = (role.index - (role.size + 1) / 2.0) * self.v[role.line - 1]
        return Point(dx * self.sx, -iy * self.sy)

    def point(self, role: Role, ball: Point) -> Point:
        """``GetTeammateFormationPoint(unum, ball)``: ball x H-factor, y V-factor, plus the offset."""
        o = self.offset(role)
        return Point(ball.x * self.h_factor + o.x, ball.y * self.v_factor + o.y)

    def active_field(self, role: Role) -> tuple[float, float, float, float]:
        """``mActiveField``: (x_min, x_max, y_min, y_max), our metres."""
        h0, h1, mx = self.h[0], self.h[1], self.max_x
        lo, hi = ((-mx, mx - h0 - h1), (-mx + h0, mx - h1), (-mx + h0 + h1, mx))[role.line - 1]
        vv = self.v[role.line - 1]
        top = -self.max_y + (role.index - 1) * vv  # rcss y
        bottom = self.max_y - (role.size - role.index) * vv
        return lo * self.sx, hi * self.sx, -bottom * self.sy, -top * self.sy

    def focus_point(self, role: Role, focus: Role, ball: Point) -> Point:
        """``GetTeammateFormationPoint(unum, focusTm, focusPt)``: the ball kept in the focus's
        active field, plus the offset from the focus's role to this one."""
        x0, x1, y0, y1 = self.active_field(focus)
        fx, fy = min(max(ball.x, x0), x1), min(max(ball.y, y0), y1)
        if focus == role:
            return Point(fx, fy)
        a, b = self.offset(role), self.offset(focus)
        return Point(fx + a.x - b.x, fy + a.y - b.y)


# --------------------------------------------------------------------------- interception


def ball_path(ball: Point, velocity: Point, deceleration: float, dt: float) -> tuple[FloatArray, FloatArray]:
    """The ball's predicted positions every ``dt`` until it stops (our constant deceleration):
    (times (K,), points (K, 2)); the last is where it stops."""
    speed = math.hypot(velocity.x, velocity.y)
    t_stop = speed / deceleration
    k = math.ceil(t_stop / dt - 1e-9) + 1
    t = np.minimum(np.arange(k, dtype=np.float64) * dt, t_stop)
    s = speed * t - 0.5 * deceleration * t * t
    ux, uy = (velocity.x / speed, velocity.y / speed) if speed > 0.0 else (0.0, 0.0)
    pts = np.stack([ball.x + ux * s, ball.y + uy * s], axis=1)
    return t, pts


def time_to_points(poses: FloatArray, points: FloatArray, body: BodySpec, control: float) -> FloatArray:
    """``Dasher::CycleNeedToPoint`` in seconds for each pose row (x, y, theta) to each point:
    turn, then walk to within ``control`` of it; backwards (turning the other way) when the
    point is more than 90 degrees off and that is quicker.  Shape (n, K)."""
    dx = points[None, :, 0] - poses[:, None, 0]
    dy = points[None, :, 1] - poses[:, None, 1]
    d = np.maximum(np.hypot(dx, dy) - control, 0.0)
    off = np.abs(np.angle(np.exp(1j * (np.arctan2(dy, dx) - poses[:, None, 2]))))
    ahead = off / body.max_turn + d / body.max_forward
    behind = (math.pi - off) / body.max_turn + d / body.max_backward
    out: FloatArray = np.where(
        d <= 0.0, 0.0, np.where(off >= math.pi / 2.0, np.minimum(ahead, behind), ahead)
    )
    return out


def intercept_times(times: FloatArray, need: FloatArray) -> tuple[FloatArray, np.ndarray]:
    """``CalcTightInterception``: for each row of ``need`` (n, K), the first sample time at which
    the player gets there no later than the ball; past the last (the ball at rest), its need
    there.  Returns (times (n,), sample index (n,))."""
    ok = need <= times[None, :]
    first = np.argmax(ok, axis=1)
    hit = ok[np.arange(need.shape[0]), first]
    last = need.shape[1] - 1
    t = np.where(hit, times[first], np.maximum(need[:, last], times[last]))
    idx = np.where(hit, first, last)
    return t, idx


@dataclass(frozen=True, slots=True)
class Possession:
    """``Strategy::BallPossessionAnalyse`` from one robot's view.

    ``controller``: a team-mate's number (> 0, ``me`` included), an opponent's as -number, 0 for
    nobody; ``inter_pos``: the ball where the controller gets it (the "light house")."""

    my_time: float
    my_point: Point
    mate_time: float
    opp_time: float
    controller: int
    inter_pos: Point
    free: bool
    kickable: bool
    fastest_opp: int


# --------------------------------------------------------------------------- kicks


def roll(speed: float, params: WrightEagleParams = DEFAULT_WE) -> float:
    """The rcss roll (m) of a kick at ``speed`` m/cycle: speed / (1 - ball_decay)."""
    return speed / (1.0 - params.ball_decay)


def pass_roll(distance_rcss: float, params: WrightEagleParams = DEFAULT_WE) -> float:
    """``GetBallSpeed(5, d)`` clipped to [2, ball_speed_max], as its rcss roll (m)."""
    p = params
    v = distance_rcss * (1.0 - p.ball_decay) / (1.0 - p.ball_decay**p.pass_cycles)
    return roll(min(max(v, p.pass_min_speed), p.ball_speed_max), p)


def _deg_diff(a: FloatArray, b: FloatArray) -> FloatArray:
    out: FloatArray = np.abs((a - b + 180.0) % 360.0 - 180.0)
    return out


def shoot_angle(
    field: FieldSpec, me: Point, players: FloatArray, params: WrightEagleParams = DEFAULT_WE
) -> tuple[float, float]:
    """``PositionInfo::GetShootAngle`` (degrees): (shoot direction, open interval) between their
    posts as seen from ``me``, every other player (both teams, rows of ``players``) in the way."""
    p = params
    hx, g = field.half_length, field.goal_width / 2.0
    left = math.degrees(math.atan2(-g - me.y, hx - me.x))  # the lower angle (rcss' left post)
    right = math.degrees(math.atan2(g - me.y, hx - me.x))
    if players.shape[0]:
        ang = np.degrees(np.arctan2(players[:, 1] - me.y, players[:, 0] - me.x))
        inside = np.sort(ang[(ang > left) & (ang < right)])
    else:
        inside = np.zeros(0)
    if inside.shape[0] == 0:
        return (left + right) / 2.0, right - left
    edges = np.concatenate([[left], inside, [right]])
    gaps = np.diff(edges)
    k = int(np.argmax(gaps))
    gap = float(gaps[k])
    a, b = p.shoot_margin_a, p.shoot_margin_b
    if k == 0:
        interval, direction = gap - a - b, gap / 2.0 + left - a - b
    elif k == inside.shape[0]:
        interval, direction = gap - a - b, right - gap / 2.0 + a + b
    else:
        interval, direction = gap - 2.0 * a - b, float(inside[k - 1]) + gap / 2.0
    return min(max(direction, left + 1.0), right - 1.0), interval


def dribble_choice(
    field: FieldSpec,
    me: Point,
    ball: Point,
    opponents: FloatArray,
    s: float,
    params: WrightEagleParams = DEFAULT_WE,
) -> tuple[str, float, float] | None:
    """``BehaviorDribblePlanner``: the best (kind, direction (rad), evaluation) of the normal
    dribbles (a step of the top speed; no opponent within 15 m and 10 degrees) and the fast ones
    (the ball 10 cycles on, in the field, no opponent within 12 cycles of running of that point;
    the mean evaluation of 8 points along), or None."""
    p = params
    dirs = np.arange(-90.0, 90.0, p.dribble_step)
    rad = np.radians(dirs)
    step = p.player_speed_max * s
    best: tuple[str, float, float] | None = None
    near = np.zeros(0)
    if opponents.shape[0]:
        rel = opponents - np.array([ball.x, ball.y])
        close = np.hypot(rel[:, 0], rel[:, 1]) <= p.dribble_block_range * s
        near = np.degrees(np.arctan2(rel[close, 1], rel[close, 0]))
    if near.shape[0]:
        free = _deg_diff(dirs[:, None], near[None, :]).min(axis=1) >= p.dribble_block_angle
    else:
        free = np.ones(dirs.shape[0], dtype=bool)
    if free.any():
        tgt = np.stack([me.x + step * np.cos(rad[free]), me.y + step * np.sin(rad[free])], axis=1)
        ev = evaluate_positions(field, tgt, True)
        k = int(np.argmax(ev))
        best = ("dribble", float(rad[free][k]), float(ev[k]))
    far = p.dribble_fast_cycles * step
    tx, ty = ball.x + far * np.cos(rad), ball.y + far * np.sin(rad)
    ok = (np.abs(tx) <= field.half_length) & (np.abs(ty) <= field.half_width)
    if opponents.shape[0]:
        dist = np.hypot(tx[:, None] - opponents[None, :, 0], ty[:, None] - opponents[None, :, 1])
        ok &= dist.min(axis=1) >= p.dribble_fast_clear * step
    if ok.any():
        i = np.arange(1, p.dribble_fast_points + 1, dtype=np.float64) * step
        px = ball.x + np.cos(rad[ok])[:, None] * i[None, :]
        py = ball.y + np.sin(rad[ok])[:, None] * i[None, :]
        ev = evaluate_positions(field, np.stack([px.ravel(), py.ravel()], axis=1), True)
        mean = ev.reshape(px.shape).mean(axis=1)
        k = int(np.argmax(mean))
        if best is None or mean[k] > best[2]:
            best = ("dribble-fast", float(rad[ok][k]), float(mean[k]))
    return best


def open_passes(
    ball: Point, mates: FloatArray, opponents: FloatArray, s: float, params: WrightEagleParams = DEFAULT_WE
) -> np.ndarray:
    """``BehaviorPassPlanner``'s filter: for each receiver row, no opponent within 10 degrees of
    the pass line unless it is more than 3 m further from the ball than the receiver."""
    p = params
    if mates.shape[0] == 0 or opponents.shape[0] == 0:
        return np.ones(mates.shape[0], dtype=bool)
    rt = mates - np.array([ball.x, ball.y])
    ro = opponents - np.array([ball.x, ball.y])
    dt_ = np.hypot(rt[:, 0], rt[:, 1])
    do = np.hypot(ro[:, 0], ro[:, 1])
    at = np.degrees(np.arctan2(rt[:, 1], rt[:, 0]))
    ao = np.degrees(np.arctan2(ro[:, 1], ro[:, 0]))
    diff = _deg_diff(at[:, None], ao[None, :])
    counts = do[None, :] <= dt_[:, None] + p.pass_block_extra * s
    blocked = (counts & (diff < p.pass_block_angle)).any(axis=1)
    out: np.ndarray = ~blocked
    return out


# --------------------------------------------------------------------------- the brain


@dataclass(frozen=True, slots=True)
class Choice:
    """The ball holder's behaviour: a kick ``distance`` m (0: hold, no kick) towards
    ``direction``, its evaluation ``q`` and the receiver for a pass."""

    mode: str
    direction: float
    distance: float
    q: float
    target: Point | None = None


@dataclass(frozen=True, slots=True)
class Seen:
    """One robot's view of everyone: our robots (me first) and the opponents on the field."""

    numbers: np.ndarray  # our numbers, me first
    ours: FloatArray  # (n, 3) poses
    our_goalie: np.ndarray  # bool
    opp_numbers: np.ndarray
    theirs: FloatArray  # (m, 3)
    their_goalie: np.ndarray


def _poses(robots: list[SeenRobot]) -> FloatArray:
    return np.array([(r.pose.x, r.pose.y, r.pose.theta) for r in robots], dtype=np.float64).reshape(-1, 3)


class WrightEagleBrain(TeamBrain):
    params: WrightEagleParams = DEFAULT_WE

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        p, f = self.params, self.field
        self.s = f.length / p.pitch_length
        self.sy = f.width / p.pitch_width
        n = preset.robots_per_team
        self.attack_formation = Formation(f, n, p.attack_h, p.attack_v, p)
        self.defend_formation = Formation(f, n, p.defend_h, p.defend_v, p)
        self.roles = {k: role_of(k, n) for k in range(2, n + 1)}
        #: one rcss cycle of running, in our seconds
        self.cycle = p.player_speed_max * self.s / body.max_forward
        self.control = kick_standoff(body)
        self.deceleration = BallSpec().deceleration
        self.min_kick = min(preset.decision.kicks)
        #: BehaviorPass keeps its last target when no pass is open and the last behaviour was a
        #: pass (``IsLastActiveBehaviorInActOf(BT_Pass)``)
        self.last_pass: Point | None = None
        self.last_mode: str | None = None
        #: ours: the holder keeps the kick it lines up (our robots walk round the ball for
        #: several decisions; rcss kicks in one cycle), unless a shot opens
        self.commitment: Commitment[Choice] = Commitment(p.commit_ball, p.commit_near)

    # ------------------------------------------------------------------ world

    def seen(self, perception: Perception) -> Seen:
        ours = [perception.me] + [r for r in perception.teammates if not r.penalised]
        theirs = [r for r in perception.opponents if not r.penalised]
        return Seen(
            np.array([r.number for r in ours]),
            _poses(ours),
            np.array([is_goalie(r) for r in ours], dtype=bool),
            np.array([r.number for r in theirs], dtype=np.int64),
            _poses(theirs),
            np.array([is_goalie(r) for r in theirs], dtype=bool),
        )

    def possession(self, perception: Perception, ball: Point, w: Seen) -> Possession:
        """``BallPossessionAnalyse``: everyone's interception time on the ball's predicted path
        (their goalie left out), the controller and its interception point."""
        p = self.params
        vel = perception.ball_velocity if perception.ball is not None else Point(0.0, 0.0)
        times, pts = ball_path(ball, vel, self.deceleration, p.dt)
        poses = np.concatenate([w.ours, w.theirs], axis=0)
        need = time_to_points(poses, pts, self.body, self.control)
        t, idx = intercept_times(times, need)
        n = w.ours.shape[0]
        mine = float(t[0])
        my_point = Point(float(pts[idx[0], 0]), float(pts[idx[0], 1]))
        mate_t = t[1:n]
        mate = float(mate_t.min()) if mate_t.shape[0] else math.inf
        opp_t = np.where(w.their_goalie, math.inf, t[n:])
        opp = float(opp_t.min()) if opp_t.shape[0] else math.inf
        fastest_opp = (
            int(w.opp_numbers[int(np.argmin(opp_t))]) if opp_t.shape[0] and math.isfinite(opp) else 0
        )

        def at(time: float) -> Point:
            k = int(min(np.searchsorted(times, time - 1e-12), times.shape[0] - 1))
            return Point(float(pts[k, 0]), float(pts[k, 1]))

        d_ours = np.hypot(w.ours[:, 0] - ball.x, w.ours[:, 1] - ball.y)
        d_theirs = np.hypot(w.theirs[:, 0] - ball.x, w.theirs[:, 1] - ball.y)
        kick_mate = int(np.argmin(d_ours)) if d_ours.min() <= p.reach else -1
        kick_opp = int(np.argmin(d_theirs)) if d_theirs.shape[0] and d_theirs.min() <= p.reach else -1
        me = int(w.numbers[0])
        kickable = bool(d_ours[0] <= p.reach)
        if kickable:
            controller = me
            if not w.our_goalie[0]:
                # another kickable team-mate whose formation point is nearer the ball takes it
                form = self.attack_formation
                mine_d = self._formation_dist(form, me, ball)
                for k in np.argsort(d_ours, kind="stable"):
                    if k == 0:
                        continue
                    if d_ours[k] > p.reach:
                        break
                    other = int(w.numbers[k])
                    if self._formation_dist(form, other, ball) < mine_d:
                        controller, kickable = other, False
                        break
            return Possession(0.0, ball, mate, opp, controller, ball, False, kickable, fastest_opp)
        if kick_mate >= 0:
            c = int(w.numbers[kick_mate])
            return Possession(mine, my_point, mate, opp, c, ball, False, False, fastest_opp)
        if kick_opp >= 0:
            c = -int(w.opp_numbers[kick_opp])
            return Possession(mine, my_point, mate, opp, c, ball, False, False, fastest_opp)
        sure = min(mine, mate, opp)
        if mine <= sure:
            c, pos = me, my_point
        elif mate <= sure:
            c, pos = int(w.numbers[1 + int(np.argmin(mate_t))]), at(mate)
        elif math.isfinite(opp):
            c, pos = -fastest_opp, at(opp)
        else:
            c, pos = me, my_point
        return Possession(mine, my_point, mate, opp, c, pos, True, False, fastest_opp)

    def _formation_dist(self, form: Formation, number: int, ball: Point) -> float:
        if number not in self.roles:
            return 0.0 if number == 1 else math.inf  # the goalie's point is its goal: not used
        return form.point(self.roles[number], ball).distance_to(ball)

    def attacking(self, pos: Possession, ball: Point, me: int) -> bool:
        """``SituationAnalyse``: not ST_Defense."""
        if pos.controller < 0 and ball.x < self.params.defence_x * self.s:
            return False
        if not pos.free:
            return pos.controller >= 0
        return pos.controller == me or pos.mate_time <= pos.opp_time

    # ------------------------------------------------------------------ decision

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        b = clamp_ball(self.field, ball)
        w = self.seen(perception)
        pos = self.possession(perception, b, w)
        goalie = self.goalie or is_goalie(perception.me)
        cmd, ann = self.decide(perception, b, w, pos, goalie)
        self.last_mode = ann.mode
        return cmd, ann

    def decide(
        self, perception: Perception, b: Point, w: Seen, pos: Possession, goalie: bool
    ) -> tuple[RobotCommand, Annotation]:
        # BehaviorAttackPlanner: with the ball, its kicks
        if pos.kickable:
            c = self.ball_action(perception, b, w, pos, goalie)
            c = self.commitment.keep(perception.me.pose.point, b, c, c.mode == "shoot")
            if c.mode == "pass":
                self.last_pass = c.target
            return self.execute(perception, b, c, "G" if goalie else "K")
        if self.intercepts(perception, b, w, pos, goalie):
            return self.intercept(perception, pos, goalie)
        if goalie:
            return self.goalie_position(perception, b, pos)
        if pos.controller >= 0:  # BehaviorPosition (not while the opponents control the ball)
            return self.position(perception, b, w, pos)
        # BehaviorDefensePlanner: block (1 + eps) beats formation and mark (the net, below 1)
        me = perception.me.number
        closest = int(w.numbers[int(np.argmin(np.hypot(w.ours[:, 0] - b.x, w.ours[:, 1] - b.y)))])
        if closest == me or pos.my_time <= pos.mate_time:
            t = on_field(pos.inter_pos, self.field.half_length, self.field.half_width, 0.05)
            return face_ball_at(perception, self.body, t, b), Annotation(
                "P", positioning_target=t, mode="block"
            )
        return self.formation_or_mark(perception, b, w, pos)

    # ------------------------------------------------------------------ intercept

    def intercepts(self, perception: Perception, ball: Point, w: Seen, pos: Possession, goalie: bool) -> bool:
        """``BehaviorInterceptPlanner``'s rules."""
        p, f = self.params, self.field
        s = self.s
        buf = p.intercept_buffer * s
        q = pos.my_point
        interceptable = abs(q.x) <= f.half_length + buf and abs(q.y) <= f.half_width + buf
        if not interceptable:
            return goalie and self._into_our_goal(perception, ball) is not None
        me = int(w.numbers[0])
        d_ours = np.hypot(w.ours[:, 0] - ball.x, w.ours[:, 1] - ball.y)
        order = [int(w.numbers[k]) for k in np.argsort(d_ours, kind="stable")]
        second = order[1] if len(order) > 1 else None
        if (
            not goalie
            and pos.my_time <= pos.mate_time
            and pos.my_time <= pos.opp_time + p.intercept_slack * self.cycle
        ):
            return True
        if w.theirs.shape[0] == 0:
            return True
        d_theirs = np.hypot(w.theirs[:, 0] - ball.x, w.theirs[:, 1] - ball.y)
        k_tm = int(np.argmin(d_ours))
        k_op = int(np.argmin(d_theirs))
        gap = math.hypot(w.ours[k_tm, 0] - w.theirs[k_op, 0], w.ours[k_tm, 1] - w.theirs[k_op, 1])
        if gap <= p.double_team * s and second == me:
            return True
        if goalie:
            hx = f.half_length
            return (
                -hx <= q.x <= -hx + p.penalty_area_length * s and abs(q.y) <= p.goal_area_half_width * self.sy
            )
        if order[0] == me:
            return True
        goalie_number = next((int(n) for n, g in zip(w.numbers, w.our_goalie, strict=True) if g), None)
        return order[0] == goalie_number and second == me

    def _into_our_goal(self, perception: Perception, ball: Point) -> Point | None:
        """The goalie's last resort: where the ball's course crosses our goal mouth, or None."""
        v = perception.ball_velocity
        hx, g = self.field.half_length, self.field.goal_width / 2.0
        if v.x >= 0.0:
            return None
        t = (-hx - ball.x) / v.x
        y = ball.y + v.y * t
        return Point(-hx, y) if abs(y) <= g else None

    def intercept(
        self, perception: Perception, pos: Possession, goalie: bool
    ) -> tuple[RobotCommand, Annotation]:
        """``Dasher::GetBall`` at the interception point: our approach, lined up towards their goal."""
        f = self.field
        q = pos.my_point
        if goalie:
            cross = self._into_our_goal(perception, q)
            hx, buf = f.half_length, self.params.intercept_buffer * self.s
            if cross is not None and not (abs(q.x) <= hx + buf and abs(q.y) <= f.half_width + buf):
                q = cross
        q = clamp_ball(f, q)
        direction = math.atan2(-q.y, f.half_length - q.x)
        cmd = approach_and_kick(perception, self.body, q, direction, self.min_kick)
        return cmd, Annotation("G" if goalie else "K", positioning_target=q, mode="intercept")

    # ------------------------------------------------------------------ with the ball

    def ball_action(
        self, perception: Perception, ball: Point, w: Seen, pos: Possession, goalie: bool
    ) -> Choice:
        """Shoot (2 + eps) > clear / hold (1 + eps) > the best pass or dribble by the net."""
        p, f, s = self.params, self.field, self.s
        me = perception.me.pose
        # BehaviorShootPlanner
        if me.x > f.half_length - p.shoot_max_distance * s:
            others = np.concatenate([w.ours[1:, :2], w.theirs[:, :2]], axis=0)
            direction, interval = shoot_angle(f, me.point, others, p)
            if interval >= p.shoot_rand_times * p.shoot_rand_angle:
                return Choice("shoot", math.radians(direction), self.max_kick, 2.0)
        # BehaviorPassPlanner
        opps = w.theirs[:, :2]
        receivers = [k for k in range(1, w.ours.shape[0]) if not w.our_goalie[k]]
        mates = w.ours[receivers, :2] if receivers else np.zeros((0, 2))
        opp_close = False
        if pos.fastest_opp:
            k = int(np.nonzero(w.opp_numbers == pos.fastest_opp)[0][0])
            opp_close = math.hypot(w.theirs[k, 0] - ball.x, w.theirs[k, 1] - ball.y) <= p.reach
        best_pass: tuple[float, Point] | None = None
        if mates.shape[0]:
            ok = open_passes(ball, mates, opps, s, p)
            if ok.any():
                ev = evaluate_positions(f, mates[ok], True)
                k = int(np.argmax(ev))
                best_pass = (float(ev[k]), Point(float(mates[ok][k, 0]), float(mates[ok][k, 1])))
        if best_pass is not None:
            if opp_close:  # in their control: clear it, full power at the receiver
                return self.towards("clear", ball, best_pass[1], self.max_kick, 1.0)
        else:
            if self.last_mode == "pass" and self.last_pass is not None:  # the pass is kept
                best_pass = (evaluate(f, self.last_pass, True), self.last_pass)
            if opp_close:
                aim = self.clear_scan(perception, ball, w)
                if aim is not None:
                    return Choice("clear", aim, self.max_kick, 1.0)
        if goalie:
            if best_pass is not None:
                return self.pass_choice(ball, best_pass[1], best_pass[0])
            # ours: the goalie without a pass clears with the shared skill's direction
            return Choice("clear", clear_direction(f, ball), self.max_kick, 1.0)
        # BehaviorHoldPlanner: the sure opponent within 2 cycles
        hold = 0.0 < pos.opp_time <= p.hold_cycles * self.cycle
        dribble = dribble_choice(f, me.point, ball, opps, s, p)
        options: list[tuple[float, int, str]] = []
        if best_pass is not None:
            options.append((best_pass[0], 0, "pass"))
        if dribble is not None:
            options.append((dribble[2], 1, dribble[0]))
        if hold:
            options.append((1.0, 2, "hold"))
        if not options:  # ours: nothing planned, keep the ball turned to their goal
            return Choice("hold", math.atan2(-ball.y, f.half_length - ball.x), 0.0, 0.0)
        # the best evaluation; on equal ones the first planned (the list's stable sort)
        value, _, kind = max(options, key=lambda o: (o[0], -o[1]))
        if kind == "pass" and best_pass is not None:
            return self.pass_choice(ball, best_pass[1], value)
        if kind == "hold":
            return Choice("hold", math.atan2(-ball.y, f.half_length - ball.x), 0.0, 1.0)
        assert dribble is not None
        distance = self.min_kick if kind == "dribble" else min(self.max_kick, roll(p.player_speed_max, p) * s)
        return Choice(kind, dribble[1], max(self.min_kick, distance), value)

    def towards(self, mode: str, ball: Point, target: Point, distance: float, q: float) -> Choice:
        return Choice(mode, math.atan2(target.y - ball.y, target.x - ball.x), distance, q, target)

    def pass_choice(self, ball: Point, target: Point, value: float) -> Choice:
        """``GetBallSpeed(5, d)`` clipped to [2, 3] m/cycle: its rcss roll, scaled."""
        d = target.distance_to(ball) / self.s
        distance = min(self.max_kick, max(self.min_kick, pass_roll(d, self.params) * self.s))
        return self.towards("pass", ball, target, distance, value)

    def execute(
        self, perception: Perception, ball: Point, c: Choice, role: str
    ) -> tuple[RobotCommand, Annotation]:
        if c.distance <= 0.0:  # BDT_Hold_Turn: keep the ball and turn to their goal (no kick)
            cmd = go_to(perception, self.body, kick_pose(self.body, ball, c.direction))
            return cmd, Annotation(role, positioning_target=ball, mode=c.mode)
        cmd = approach_and_kick(perception, self.body, ball, c.direction, c.distance)
        chosen = KickCandidate(ideal_target(ball, c.direction, c.distance), c.q)
        return cmd, Annotation(role, chosen_kick=chosen, mode=c.mode)

    def clear_scan(self, perception: Perception, ball: Point, w: Seen) -> float | None:
        """The clear of ``BehaviorPassPlanner`` with no open pass: -45 .. 45 degrees off the body
        every 2.5, the first whose full-power ball a team-mate (the goalie left out of it) reaches
        before every opponent and that does not cross our goal line inside the penalty area."""
        p, f = self.params, self.field
        me = perception.me.pose
        rel = np.radians(np.arange(-p.clear_scan, p.clear_scan + 1e-9, p.clear_step))
        v0 = math.sqrt(2.0 * self.deceleration * self.max_kick)
        mates = w.ours[1:][~w.our_goalie[1:]]
        for a in rel:
            heading = me.theta + float(a)
            vel = Point(v0 * math.cos(heading), v0 * math.sin(heading))
            times, pts = ball_path(ball, vel, self.deceleration, p.dt)
            if mates.shape[0] == 0:
                return None
            tm, _ = intercept_times(times, time_to_points(mates, pts, self.body, self.control))
            if w.theirs.shape[0]:
                to, _ = intercept_times(times, time_to_points(w.theirs, pts, self.body, self.control))
                opp = float(to.min())
            else:
                opp = math.inf
            if opp <= float(tm.min()):
                continue
            # where the course crosses our goal line: kept if outside the penalty area's width
            c = math.cos(heading)
            if c < 0.0:
                y = ball.y + math.tan(heading) * (-f.half_length - ball.x)
                if abs(y) <= min(f.half_width, p.penalty_area_half_width * self.sy):
                    continue
            return heading
        return None

    # ------------------------------------------------------------------ without the ball

    def position(
        self, perception: Perception, ball: Point, w: Seen, pos: Possession
    ) -> tuple[RobotCommand, Annotation]:
        """``BehaviorPositionPlanner``: the situation-based strategic position (SBSP)."""
        t = self.sbsp(perception.me.number, ball, w, pos)
        p, s, sy = self.params, self.s, self.sy
        me = perception.me.pose.point
        target = t
        opps = w.theirs[:, :2]
        # a team-mate has the ball and I am the player nearest it: up 1 m with an opponent on me
        if pos.controller > 0 and not pos.free and pos.controller != perception.me.number:
            k = int(np.nonzero(w.numbers == pos.controller)[0][0])
            holder = w.ours[k, :2]
            others = np.concatenate([np.delete(w.ours[:, :2], k, axis=0), opps], axis=0)
            d = np.hypot(others[:, 0] - holder[0], others[:, 1] - holder[1])
            nearest_me = d.shape[0] > 0 and int(np.argmin(d)) == 0
            marked = opps.shape[0] > 0 and float(np.hypot(opps[:, 0] - me.x, opps[:, 1] - me.y).min()) < (
                p.position_push * s
            )
            if nearest_me and marked:
                target = Point(t.x + p.position_push * s, t.y)
        if opps.shape[0]:
            d = np.hypot(opps[:, 0] - target.x, opps[:, 1] - target.y)
            k = int(np.argmin(d))
            if d[k] < p.position_opp * s:
                o = opps[k]
                if opps.shape[0] > 1:
                    do = np.hypot(opps[:, 0] - o[0], opps[:, 1] - o[1])
                    do[k] = math.inf
                    other_y = float(opps[int(np.argmin(do)), 1])
                else:
                    other_y = float(o[1])
                # the source compares the other opponent's y with this one's x (rcss y is -ours)
                sign = -1.0 if -other_y > float(o[0]) else 1.0
                target = Point(target.x, t.y - sign * p.position_shift * sy)
        line = offside_line(ball, opps)
        if line > ball.x:
            target = Point(min(target.x, line), target.y)
        target = on_field(target, self.field.half_length, self.field.half_width, 0.1)
        cmd = face_ball_at(perception, self.body, target, ball)
        return cmd, Annotation("P", positioning_target=target, mode="position")

    def sbsp(self, number: int, ball: Point, w: Seen, pos: Possession) -> Point:
        """``GetTeammateSBSPPosition``: the attack formation focused on the controller, x at
        most the offside line less 1 m; defenders not past the centre line, forwards not
        behind -1 m."""
        p, s = self.params, self.s
        form = self.attack_formation if self.attacking(pos, ball, number) else self.defend_formation
        role = self.roles[number]
        focus = pos.controller
        if focus > 0 and (focus in self.roles or focus == 1):
            point = ball
            if focus == 1:  # the goalie: the centre back, 9 m up
                d = line_up(self.preset.robots_per_team - 1)[0]
                backs = [k for k, r in self.roles.items() if r.line == 1 and r.index == d // 2 + 1]
                point = Point(ball.x + p.goalie_focus_shift * s, ball.y)
                position = (
                    form.focus_point(role, self.roles[backs[0]], point) if backs else form.point(role, ball)
                )
            else:
                position = form.focus_point(role, self.roles[focus], point)
        else:
            position = form.point(role, ball)
        x = min(position.x, offside_line(ball, w.theirs[:, :2]) - p.at_point_buffer * s)
        if role.line == 1:
            x = min(0.0, x)
        elif role.line == 3:
            x = max(p.forward_min_x * s, x)
        return Point(x, position.y)

    def formation_or_mark(
        self, perception: Perception, ball: Point, w: Seen, pos: Possession
    ) -> tuple[RobotCommand, Annotation]:
        """``BehaviorFormationPlanner`` against ``BehaviorMarkPlanner`` by the net's evaluation."""
        p, f, s = self.params, self.field, self.s
        me = perception.me.number
        role = self.roles[me]
        defender = role.line == 1
        form = self.attack_formation if self.attacking(pos, ball, me) else self.defend_formation
        home = form.point(role, pos.inter_pos)
        if defender:
            home = Point(min(0.0, home.x), home.y)
            if ball.x < p.post_cover_x * s:
                home = self.cover_posts(w, ball, home)
        home = on_field(home, f.half_length, f.half_width, 0.1)
        best = ("formation", home, evaluate(f, home, defender))
        if w.theirs.shape[0]:
            d = np.hypot(w.theirs[:, 0] - w.ours[0, 0], w.theirs[:, 1] - w.ours[0, 1])
            k = int(np.argmin(d))
            o = w.theirs[k, :2]
            dm = np.hypot(w.ours[:, 0] - o[0], w.ours[:, 1] - o[1])
            if int(np.argmin(dm)) == 0:
                a = math.atan2(ball.y - o[1], ball.x - o[0])
                buf = max(p.kickable_area * s, self.control)
                t = on_field(
                    Point(o[0] + buf * math.cos(a), o[1] + buf * math.sin(a)),
                    f.half_length,
                    f.half_width,
                    0.1,
                )
                v = evaluate(f, t, defender)
                if v > best[2]:
                    best = ("mark", t, v)
        mode, t, _ = best
        return face_ball_at(perception, self.body, t, ball), Annotation("P", positioning_target=t, mode=mode)

    def cover_posts(self, w: Seen, ball: Point, home: Point) -> Point:
        """``BehaviorFormation``, the ball deep in our half: the defenders nearest the points
        half-way between the goalie and each post take them (the side the goalie-ball line leaves
        open first)."""
        f = self.field
        gk = [k for k in range(w.ours.shape[0]) if w.our_goalie[k]]
        if not gk:
            return home
        g = w.ours[gk[0], :2]
        hx, gw = f.half_length, f.goal_width / 2.0
        left = Point((g[0] - hx) / 2.0, (g[1] + gw) / 2.0)  # rcss' left post is our +y
        right = Point((g[0] - hx) / 2.0, (g[1] - gw) / 2.0)
        goalie_id = int(w.numbers[gk[0]])
        ids = [int(n) for n in w.numbers] + [-int(n) for n in w.opp_numbers]
        xy = np.concatenate([w.ours[:, :2], w.theirs[:, :2]], axis=0)

        def order(pt: Point, exclude: int) -> list[int]:
            d = np.hypot(xy[:, 0] - pt.x, xy[:, 1] - pt.y)
            return [ids[k] for k in np.argsort(d, kind="stable") if ids[k] != exclude]

        def side(pt: Point) -> float:
            return float((ball.x - g[0]) * (pt.y - g[1]) - (ball.y - g[1]) * (pt.x - g[0]))

        goal_side = side(Point(-hx, 0.0))
        first, other = (left, right) if side(left) * goal_side > 0.0 else (right, left)
        me = int(w.numbers[0])
        t2t = order(first, goalie_id)
        if t2t and t2t[0] == me:
            return first
        rest = order(other, t2t[0]) if t2t else []
        if rest and rest[0] == me:
            return other
        if len(rest) > 1 and rest[0] == goalie_id and rest[1] == me:
            return other
        return home

    def goalie_position(
        self, perception: Perception, ball: Point, pos: Possession
    ) -> tuple[RobotCommand, Annotation]:
        """``BehaviorGoaliePlanner``: where the ray from our goal centre to the light house leaves
        the goal area."""
        p, f = self.params, self.field
        hx = f.half_length
        depth, half = p.goal_area_length * self.s, p.goal_area_half_width * self.sy
        target = goal_area_exit(hx, depth, half, pos.inter_pos)
        heading = math.atan2(ball.y - target.y, ball.x - target.x)
        cmd = go_to(perception, self.body, Pose(target.x, target.y, heading), (), GOALIE_WALK)
        return cmd, Annotation("G", positioning_target=target, mode="goalie-position")


def goal_area_exit(hx: float, depth: float, half: float, towards: Point) -> Point:
    """Where the ray from our goal centre (-hx, 0) towards ``towards`` leaves the goal area
    (x in [-hx, -hx + depth], |y| <= half); straight out when ``towards`` is on the goal line."""
    dx, dy = towards.x + hx, towards.y
    if dx <= 1e-9 and abs(dy) <= 1e-9:
        return Point(-hx + depth, 0.0)
    t = math.inf
    if dx > 1e-9:
        t = depth / dx
    if abs(dy) > 1e-9:
        t = min(t, half / abs(dy))
    if not math.isfinite(t):
        return Point(-hx + depth, 0.0)
    return Point(-hx + max(dx, 0.0) * t, dy * t)


def make_wrighteagle(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> WrightEagleBrain:
    return WrightEagleBrain(number, preset, rng, body or preset.body)
