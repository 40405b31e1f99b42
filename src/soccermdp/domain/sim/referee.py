"""The referee's rules, as pure functions of positions (SPL GameController style).

The engine's tick loop asks these functions what the rules say (is the ball
in a goal or out, where does it go back, which kick-off poses are legal) and
applies the answer; keeping the rules here means they can be read, documented
(``docs/simulator.md``) and tested without running physics.

Poses of a team are given in that team's own frame (attacking +x); ball and
placement points in the world frame.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from soccermdp.domain.frame import Pose
from soccermdp.domain.outcome import Outcome
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.tick_kernel import legal_kickoff_at

#: :func:`ball_zone`'s answers by the names the engine reads them (world frame).
IN_PLAY = Outcome.IN_PLAY
GOAL_POSITIVE = Outcome.GOAL_POSITIVE  # the ball is in the goal at x = +L/2
GOAL_NEGATIVE = Outcome.GOAL_NEGATIVE  # the ball is in the goal at x = -L/2
OUT = Outcome.OUT


def ball_zone(spec: SimSpec, x: float, y: float) -> Outcome:
    """Where the ball is: in play, in one of the goals, or out (the whole ball over a line)."""
    f, r = spec.field, spec.ball.radius
    hl = f.half_length + r
    if -hl <= x <= hl:
        return OUT if abs(y) > f.half_width + r else IN_PLAY
    if abs(y) < 0.5 * f.goal_width:
        return GOAL_POSITIVE if x > 0.0 else GOAL_NEGATIVE
    return OUT


def kick_standoff(spec: SimSpec) -> float:
    """Robot-centre to ball-centre distance in the middle of the reachable kick zone."""
    b = spec.body
    near = max(b.kick_zone_x[0], b.radius + spec.ball.radius)
    return 0.5 * (near + b.kick_zone_x[1])


def kickoff_poses(spec: SimSpec, kicking: bool) -> tuple[Pose, ...]:
    """Standard kick-off poses of robots 1..n (own frame), all legal.

    1 (goalie) in front of its goal; 2 right behind the ball if kicking,
    else just outside the centre circle; the others spread over the own half
    in columns of at most four.
    """
    f, n = spec.field, spec.robots_per_team
    hl, hw = f.half_length, f.half_width
    poses = [Pose(-hl + 0.3, 0.0, 0.0)]
    if n >= 2:
        if kicking:
            poses.append(Pose(-kick_standoff(spec), 0.0, 0.0))
        else:
            poses.append(Pose(-(f.centre_circle_radius + spec.body.radius + 0.15), 0.0, 0.0))
    rest = n - 2
    col = 0
    while rest > 0:
        k = min(4, rest)
        x = -hl * (0.4 + 0.2 * col)
        ys = [hw * 0.5] if k == 1 else [(-hw + 0.5) + i * (2 * hw - 1.0) / (k - 1) for i in range(k)]
        poses.extend(Pose(x, y, 0.0) for y in ys)
        rest -= k
        col += 1
    return tuple(poses)


def initial_poses(spec: SimSpec) -> tuple[Pose, ...]:
    """Where robots 1..n stand before the match (own frame): on the side line of the own half."""
    f, n = spec.field, spec.robots_per_team
    return tuple(
        Pose(-f.half_length * (n + 1 - k) / (n + 1), -f.half_width, 0.5 * math.pi) for k in range(1, n + 1)
    )


def legal_kickoff_pose(spec: SimSpec, pose: Pose, kicking: bool) -> bool:
    """SPL kick-off rule (own frame): own half, on the field; defenders outside the centre circle."""
    return legal_kickoff_xy(spec, pose.x, pose.y, kicking)


def legal_kickoff_xy(spec: SimSpec, x: float, y: float, kicking: bool) -> bool:
    """:func:`legal_kickoff_pose` of a robot at (x, y), own frame (the heading does not matter).

    The rule is :func:`~soccermdp.domain.sim.tick_kernel.legal_kickoff_at`, the test READY's
    compiled end condition applies every tick, so the two can never disagree.
    """
    f = spec.field
    return bool(
        legal_kickoff_at(x, y, kicking, f.half_length, f.half_width, f.centre_circle_radius)
    )


def out_placement(spec: SimSpec, x: float, y: float, offender_sign: float) -> tuple[float, float]:
    """Where a ball that went out at (x, y) is put back (world frame).

    The exit point is clamped onto the field's outline, moved
    ``out_penalty`` m towards the goal of the team that touched the ball
    last (``offender_sign`` +1 if that team attacks +x, -1 if it attacks -x,
    0 if nobody touched it), and put on the throw-in line of the side it left
    on, ``throw_in_margin`` m inside the side line; x is kept that far inside
    the goal lines too.
    """
    f, rs = spec.field, spec.referee
    hl, hw, m = f.half_length, f.half_width, rs.throw_in_margin
    xe = min(max(x, -hl), hl)
    px = min(max(xe - rs.out_penalty * offender_sign, -(hl - m)), hl - m)
    py = (hw - m) if y >= 0.0 else -(hw - m)
    return px, py


def neutral_points(spec: SimSpec) -> tuple[tuple[float, float], ...]:
    """The centre spot and the four points (+-L/4, +-W/4): where a stuck ball is dropped."""
    qx, qy = 0.25 * spec.field.length, 0.25 * spec.field.width
    return ((0.0, 0.0), (qx, qy), (qx, -qy), (-qx, qy), (-qx, -qy))


def stuck_placement(
    spec: SimSpec, x: float, y: float, robots: Sequence[tuple[float, float]]
) -> tuple[float, float]:
    """Where a stuck ball at (x, y) goes: the nearest neutral point with no robot on it.

    "On it": a robot centre closer than robot radius + ball radius + 0.1 m.
    Points within ``stuck_radius`` of the ball are skipped (the ball is stuck
    there).  If every point is taken, the nearest other one anyway.
    """
    clear = spec.body.radius + spec.ball.radius + 0.1
    away = [p for p in neutral_points(spec) if math.hypot(p[0] - x, p[1] - y) > spec.referee.stuck_radius]
    points = sorted(away, key=lambda p: (math.hypot(p[0] - x, p[1] - y), p))
    for px, py in points:
        if all(math.hypot(px - rx, py - ry) >= clear for rx, ry in robots):
            return px, py
    return points[0]
