"""Positioning by dominant regions (after Nakanishi, Murakami and Naruse, RoboCup 2007, LNAI 5001, 2008).

A robot's dominant region is the part of the field it reaches before every
other robot: a Voronoi diagram in arrival time instead of distance.
Nakanishi et al. compute it with each robot's motion model and move the
receivers to where a pass can succeed.  Here the arrival time of a robot
at pose (x, y, theta) at point z is the faster of walking there
omnidirectionally (speed on the body's speed ellipse in that direction)
and turning to face z first, then walking forward:
``t = min(d / v(alpha), |alpha| / max_turn + d / max_forward)`` with
alpha the bearing of z off the heading (the perception carries no robot
velocities, so the robot is taken at rest).  Regions are sampled on a
0.1 m grid over every robot on the field, both teams.  A non-kicking field
player then picks, inside its own region:

* attacking (our nearest robot is at least as close to the ball): the
  sample maximising ``P(pass lane free) x (0.6 closeness to the opponents'
  goal + 0.4 dominance margin)``, among points one kick can reach and at
  least ``min_pass`` from the ball; the margin (how much sooner than any
  other robot, capped at ``margin_cap`` s) stands for the size of the
  region around the point, which the paper maximises;
* defending: the sample nearest to the point half way from the ball to the
  own goal centre (our addition, so the baseline also defends).

Kicking is the chaser's (:mod:`soccermdp.domain.teams.striker`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.types import BodySpec, Perception
from soccermdp.domain.teams.passing import BLOCK_BASE, SOFTNESS, SPEED_RATIO, FloatArray
from soccermdp.domain.teams.samples import field_samples
from soccermdp.domain.teams.striker import PositioningBaseline


@dataclass(frozen=True, slots=True)
class DominantParams:
    """How a receiving point is scored inside the dominant region."""

    min_pass: float = 0.8
    margin_cap: float = 3.0
    goal_weight: float = 0.6


DEFAULT_DOMINANT = DominantParams()


def arrival_times(samples: FloatArray, poses: FloatArray, body: BodySpec) -> FloatArray:
    """(robots, samples) time (s) for each robot at rest to reach each sample."""
    rx = samples[:, 0][None, :] - poses[:, 0][:, None]
    ry = samples[:, 1][None, :] - poses[:, 1][:, None]
    c = np.cos(poses[:, 2])[:, None]
    s = np.sin(poses[:, 2])[:, None]
    ahead = rx * c + ry * s  # body-frame offsets: d cos(alpha), d sin(alpha)
    left = ry * c - rx * s
    # (np.hypot and np.where with scalars are several times slower than this arithmetic)
    inv_vx = 1.0 / body.max_backward + (ahead >= 0.0) * (1.0 / body.max_forward - 1.0 / body.max_backward)
    ax = ahead * inv_vx
    ay = left * (1.0 / body.max_sideways)
    omni = np.sqrt(ax * ax + ay * ay)
    turn_first = np.arctan2(np.abs(left), ahead) * (1.0 / body.max_turn) + np.sqrt(rx * rx + ry * ry) * (
        1.0 / body.max_forward
    )
    t: FloatArray = np.minimum(omni, turn_first)
    return t


def region_mask(times: FloatArray, index: int) -> np.ndarray:
    """Samples robot ``index`` reaches strictly first (ties go to the lower index)."""
    out: np.ndarray = np.argmin(times, axis=0) == index
    return out


@njit(cache=True, inline="always")
def _time(
    zx: float, zy: float, px: float, py: float, c: float, s: float,
    inv_f: float, inv_b: float, inv_s: float, inv_turn: float,
) -> float:
    """:func:`arrival_times` for one robot and one sample, the same arithmetic."""
    omni = _omni(zx, zy, px, py, c, s, inv_f, inv_b, inv_s)
    rx = zx - px
    ry = zy - py
    ahead = rx * c + ry * s
    left = ry * c - rx * s
    turn_first = math.atan2(abs(left), ahead) * inv_turn + math.sqrt(rx * rx + ry * ry) * inv_f
    return min(omni, turn_first)


@njit(cache=True, inline="always")
def _omni(
    zx: float, zy: float, px: float, py: float, c: float, s: float, inv_f: float, inv_b: float, inv_s: float
) -> float:
    """The omnidirectional walk of :func:`_time` alone (the same arithmetic): an upper bound
    of the arrival time, without its arctangent."""
    rx = zx - px
    ry = zy - py
    ahead = rx * c + ry * s
    left = ry * c - rx * s
    inv_vx = inv_b + (1.0 if ahead >= 0.0 else 0.0) * (inv_f - inv_b)
    ax = ahead * inv_vx
    ay = left * inv_s
    return math.sqrt(ax * ax + ay * ay)


@njit(cache=True)
def _pick(
    samples: np.ndarray, poses: np.ndarray, is_opp: np.ndarray, index: int, bx: float, by: float,
    attack: bool, speeds: np.ndarray, reach: float, min_pass: float, margin_cap: float,
    goal_weight: float, half_length: float, length: float,
) -> int:
    """Index of the chosen sample of :func:`receiving_point`, or -1 if the region is empty.

    One pass over the samples without (robots, samples) temporaries: a sample leaves the
    region as soon as another robot is found to reach it first, trying first the robot that
    took the previous (neighbouring) sample, so most samples cost one or two arrival times
    instead of one per robot (what made the numpy version 2.6 ms a think at 7 v 7).  Where
    another robot's omnidirectional walk (:func:`_omni`, at least its arrival time) already
    settles a comparison, its arrival time is not computed: the same decisions, without most
    arctangents.
    ``speeds``: 1/max_forward, 1/max_backward, 1/max_sideways, 1/max_turn.
    """
    inv_f, inv_b, inv_s, inv_turn = speeds[0], speeds[1], speeds[2], speeds[3]
    # d / (the fastest walking speed) bounds every arrival time from below; shrunk by 1e-9 so
    # that rounding can never make the bound exceed the time it bounds
    inv_fastest = min(inv_f, inv_b, inv_s) * (1.0 - 1e-9)
    n = poses.shape[0]
    cs = np.cos(poses[:, 2])
    sn = np.sin(poses[:, 2])
    px, py, pc, ps = poses[index, 0], poses[index, 1], cs[index], sn[index]
    dx, dy = 0.5 * (bx - half_length), 0.5 * by
    best = -1
    best_score = math.inf if not attack else -math.inf
    best_ok = False
    last = -1  # the robot that took the previous sample from us: likely to take this one too
    for k in range(samples.shape[0]):
        zx, zy = samples[k, 0], samples[k, 1]
        others = math.inf
        if last >= 0:
            bound = math.sqrt((zx - px) ** 2 + (zy - py) ** 2) * inv_fastest
            lx, ly, lc, ls = poses[last, 0], poses[last, 1], cs[last], sn[last]
            if _omni(zx, zy, lx, ly, lc, ls, inv_f, inv_b, inv_s) < bound:
                continue  # t_last <= omni < bound: what the test below would find
            t_last = _time(zx, zy, lx, ly, lc, ls, inv_f, inv_b, inv_s, inv_turn)
            if t_last < bound:
                continue
            others = t_last
        t_me = _time(zx, zy, px, py, pc, ps, inv_f, inv_b, inv_s, inv_turn)
        if last >= 0 and (others < t_me or (others == t_me and last < index)):
            continue
        mine = True
        for j in range(n):
            if j == index or j == last:  # noqa: SIM109  (numba compiles plain comparisons)
                continue
            if _omni(zx, zy, poses[j, 0], poses[j, 1], cs[j], sn[j], inv_f, inv_b, inv_s) < t_me:
                mine = False  # tj <= omni < t_me: what the test below would find
                last = j
                break
            tj = _time(zx, zy, poses[j, 0], poses[j, 1], cs[j], sn[j], inv_f, inv_b, inv_s, inv_turn)
            if tj < t_me or (tj == t_me and j < index):  # argmin: the first minimum wins
                mine = False
                last = j
                break
            if tj < others:
                others = tj
        if not mine:
            continue
        if not attack:  # the sample nearest the point half way from the ball to our goal
            d2 = (zx - dx) ** 2 + (zy - dy) ** 2
            if d2 < best_score:
                best_score, best = d2, k
            continue
        margin = min(others - t_me, margin_cap) / margin_cap
        gx = zx - half_length
        goal = 1.0 - math.sqrt(gx * gx + zy * zy) / length
        vx, vy = zx - bx, zy - by
        seg = math.sqrt(vx * vx + vy * vy)
        safe = seg if seg > 0.0 else 1.0
        ux, uy = vx / safe, vy / safe
        lane = 1.0
        for j in range(n):  # passing.path_free: every opponent lets the ball through
            if not is_opp[j]:
                continue
            ox, oy = poses[j, 0] - bx, poses[j, 1] - by
            along = min(max(ox * ux + oy * uy, 0.0), seg)
            ex, ey = ox - along * ux, oy - along * uy
            a = (math.sqrt(ex * ex + ey * ey) - (BLOCK_BASE + SPEED_RATIO * along)) / SOFTNESS
            lane *= 1.0 / (1.0 + math.exp(-min(max(a, -50.0), 50.0)))
        score = lane * (goal_weight * goal + (1.0 - goal_weight) * margin)
        ok = min_pass <= seg <= reach
        if ok and not best_ok:  # the first sample in reach beats every one out of it
            best_ok, best_score, best = True, score, k
        elif ok == best_ok and score > best_score:
            best_score, best = score, k
    return best


def receiving_point(
    field: FieldSpec,
    poses: FloatArray,
    is_opponent: np.ndarray,
    index: int,
    ball: Point,
    attack: bool,
    body: BodySpec,
    reach: float,
    params: DominantParams = DEFAULT_DOMINANT,
) -> Point:
    """Where robot ``index`` of ``poses`` (x, y, theta rows) should stand, inside its region."""
    s = field_samples(field)
    speeds = np.array(
        [1.0 / body.max_forward, 1.0 / body.max_backward, 1.0 / body.max_sideways, 1.0 / body.max_turn]
    )
    k = _pick(
        s, poses, is_opponent, index, ball.x, ball.y, attack, speeds, reach, params.min_pass,
        params.margin_cap, params.goal_weight, field.half_length, field.length,
    )
    if k < 0:
        return Point(float(poses[index, 0]), float(poses[index, 1]))
    return Point(float(s[k, 0]), float(s[k, 1]))


def poses_of(perception: Perception) -> tuple[FloatArray, np.ndarray]:
    """(n, 3) poses of every robot on the field, this robot first; which rows are opponents."""
    rows = [(perception.me.pose.x, perception.me.pose.y, perception.me.pose.theta)]
    flags = [False]
    for group, opp in ((perception.teammates, False), (perception.opponents, True)):
        for r in group:
            if not r.penalised:
                rows.append((r.pose.x, r.pose.y, r.pose.theta))
                flags.append(opp)
    return np.array(rows, dtype=np.float64), np.array(flags, dtype=bool)


class DominantBrain(PositioningBaseline):
    params: DominantParams = DEFAULT_DOMINANT

    def target(self, perception: Perception, ball: Point, attack: bool) -> Point:
        poses, opp = poses_of(perception)
        return receiving_point(self.field, poses, opp, 0, ball, attack, self.body, self.max_kick, self.params)


def make_dominant(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> DominantBrain:
    return DominantBrain(number, preset, rng, body or preset.body)
