"""How far a ball rolls, and how hard to kick it so that it rolls a given distance.

The engine applies rolling friction as a constant deceleration ``a``, once per
tick before the physics step, and the physics integrates the position with the
resulting velocity (semi-implicit Euler).  A ball struck with speed ``v0``
therefore moves ``dt * sum_k max(0, v0 - k a dt)``; inverting that exact sum
(not the continuous ``v0^2 / 2a``) makes an ideal kick roll its ideal distance
to rounding error, so the decision model and the world agree.
"""

from __future__ import annotations

import math


def roll_distance(v0: float, deceleration: float, dt: float) -> float:
    """Distance (m) a ball starting at ``v0`` m/s rolls before it stops, in ticks of ``dt``."""
    if v0 <= 0.0:
        return 0.0
    step = deceleration * dt
    m = math.floor(v0 / step)  # number of friction decrements with a positive speed left
    if m * step >= v0:
        m -= 1
    return dt * ((m + 1) * v0 - step * m * (m + 1) / 2.0)


def kick_speed(distance: float, deceleration: float, dt: float) -> float:
    """The strike speed (m/s) after which the ball rolls ``distance`` m (inverse of :func:`roll_distance`)."""
    if distance <= 0.0:
        return 0.0
    lo, hi = 0.0, math.sqrt(2.0 * deceleration * distance) + deceleration * dt + 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if roll_distance(mid, deceleration, dt) < distance:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * hi:
            break
    return hi
