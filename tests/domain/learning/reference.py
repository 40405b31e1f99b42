"""Plain, loop-by-loop references of the learned model's features (obviously correct, slow)."""

from __future__ import annotations

import math

from soccermdp.domain.learning.features import LOG_CAP, SAME_POINT, SLACK_CAP, T_MAX, BodyModel

Robot = tuple[float, float, float, bool]  # x, y, theta, goalie (robots in play only)


def wrap(a: float) -> float:
    while a >= math.pi:
        a -= 2 * math.pi
    while a < -math.pi:
        a += 2 * math.pi
    return a


def reach_time(r: Robot, px: float, py: float, attack_x: float, b: BodyModel) -> float:
    """Walk to within reach, turn towards the point, walk round the ball to face the goal."""
    x, y, theta, _ = r
    d = math.hypot(px - x, py - y)
    phi = math.atan2(py - y, px - x) if d >= SAME_POINT else theta  # on the point: as it faces
    if math.hypot(attack_x - px, py) < SAME_POINT:  # on the goal's centre: the way it attacks
        psi = 0.0 if attack_x > 0 else math.pi
    else:
        psi = math.atan2(0.0 - py, attack_x - px)
    return (
        max(d - b.reach, 0.0) / b.speed
        + abs(wrap(phi - theta)) / b.turn_rate
        + abs(wrap(phi - psi)) * b.lineup
        + b.t_floor
    )


def log_ratio(a: float, b: float) -> float:
    if (a == 0 and b == 0) or (math.isinf(a) and math.isinf(b)):
        return 0.0
    if b == 0 or math.isinf(a):
        return LOG_CAP
    if a == 0 or math.isinf(b):
        return -LOG_CAP
    return max(-LOG_CAP, min(LOG_CAP, math.log(a / b)))


def possession(
    px: float, py: float, own: list[Robot], opp: list[Robot], half_length: float, b: BodyModel
) -> list[float]:
    d = min((math.hypot(px - r[0], py - r[1]) for r in own), default=math.inf)
    e = min((math.hypot(px - r[0], py - r[1]) for r in opp), default=math.inf)

    def times(team: list[Robot], goalie: bool, attack_x: float) -> list[float]:
        return sorted(reach_time(r, px, py, attack_x, b) for r in team if r[3] == goalie)

    fo, fp = times(own, False, half_length), times(opp, False, -half_length)
    go, gp = times(own, True, half_length), times(opp, True, -half_length)

    def k(ts: list[float], i: int) -> float:
        return min(ts[i], T_MAX) if len(ts) > i else T_MAX

    return [
        log_ratio(e, d),
        log_ratio(k(fp, 0), k(fo, 0)),
        max(-SLACK_CAP, min(SLACK_CAP, k(fp, 0) - k(fo, 0))),
        log_ratio(k(gp, 0), k(go, 0)),
        log_ratio(k(fp, 1), k(fo, 1)),
        px / half_length,
    ]


def slack(
    robots: list[tuple[float, float]], bx: float, by: float, ex: float, ey: float, dist: float, b: BodyModel
) -> float:
    """Best (ball time - robot time) to the path point nearest each robot, by brute force."""
    best = -math.inf
    length = math.hypot(ex - bx, ey - by)
    for rx, ry in robots:
        if length > 0:
            ux, uy = (ex - bx) / length, (ey - by) / length
            s = min(max((rx - bx) * ux + (ry - by) * uy, 0.0), length)
        else:
            ux = uy = s = 0.0
        h = math.hypot(rx - (bx + s * ux), ry - (by + s * uy))
        v0 = math.sqrt(2 * b.deceleration * dist)
        t_ball = (v0 - math.sqrt(max(v0 * v0 - 2 * b.deceleration * min(s, dist), 0.0))) / b.deceleration
        best = max(best, t_ball - max(h - b.block, 0.0) / b.speed)
    return -SLACK_CAP if math.isinf(best) else max(-SLACK_CAP, min(SLACK_CAP, best))
