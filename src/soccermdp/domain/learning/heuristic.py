"""The paper's probabilities as a model of logged samples: what the decision core assumes.

Possession (MODEL.md, "Control probability"): with d the distance from the ball to the nearest
own robot in play and e to the nearest opponent, P(own team touches next) = e / (d + e).

A kick (MODEL.md, "The kicking decision"), from the ball along the kick's direction to its
ideal target z + k (cos theta, sin theta):

* the path crosses the opponents' goal mouth: GOAL with probability 1;
* it crosses the own goal mouth: a goal against the kicking team, which the kick outcomes
  count as OUT, with probability 1;
* the target is off the field: OUT with probability 1;
* otherwise KEPT with p_own(target) and LOST with p_opp(target), every robot where it is at
  the strike (the kicker included).

Computed with the decision core's own compiled kernels (:func:`kernels.nearest`,
:func:`kernels.split`, :func:`kick_kernels.kick_values`), so this is the model the decisions use,
not a re-implementation of it.  The probabilities are exactly 0 and 1 where the model is
certain; scores that need them inside (0, 1) clip them (``calibration.EPS``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from soccermdp.domain import kernels, kick_kernels
from soccermdp.domain.learning.samples import KickOutcome, KickSamples, LogGeometry, PossessionSamples

_DUMMY_V = np.zeros((2, 2))  # kick_values' value grids: only its targets and outcome codes are used
_CENTRES = np.array([-0.5, 0.5])
_NO_GOAL = np.zeros((2, 2), np.bool_)
_NO_SPANS = np.zeros(0, np.int64)


@njit(cache=True)
def _field(hl: float, hw: float, hg: float) -> tuple[object, ...]:  # pragma: no cover - compiled
    """kick_values' grid on a field of these half sizes: 2 x 2 unit cells round the origin
    (their values, ``_DUMMY_V``, enter only the Q this module ignores)."""
    return kernels.GridArrays(
        xs=_CENTRES, ys=_CENTRES, x0=-0.5, y0=-0.5, dx=1.0, dy=1.0, goal_for=_NO_GOAL,
        goal_against=_NO_GOAL, span_di=_NO_SPANS, span_w=_NO_SPANS, imax_hi=2, imin_lo=0,
        half_length=hl, half_width=hw, half_goal=hg,
    )


@njit(cache=True)
def _p_own(ball: np.ndarray, own: np.ndarray, opp: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    n = ball.shape[0]
    out = np.empty(n)
    for i in range(n):
        d = kernels.nearest(own[i], ball[i, 0], ball[i, 1])
        e = kernels.nearest(opp[i], ball[i, 0], ball[i, 1])
        out[i] = kernels.split(d, e)[0]
    return out


@njit(cache=True)
def _kick_probs(  # pragma: no cover - compiled
    ball: np.ndarray,
    angle: np.ndarray,
    distance: np.ndarray,
    own: np.ndarray,
    opp: np.ndarray,
    hl: np.ndarray,
    hw: np.ndarray,
    hg: np.ndarray,
    v: np.ndarray,
) -> np.ndarray:
    n = ball.shape[0]
    out = np.zeros((n, 4))
    d = np.empty(1)
    a = np.empty(1)
    for i in range(n):
        d[0] = distance[i]
        a[0] = angle[i]
        tgt, _, _, kind = kick_kernels.kick_values(
            ball[i, 0], ball[i, 1], (a, d), _field(hl[i], hw[i], hg[i]), (v, v), own[i], opp[i]
        )
        k = kind[0]
        if k == 1:
            out[i, 0] = 1.0  # GOAL
        elif k == -1 or k == 2:
            out[i, 3] = 1.0  # OUT (a goal against the kicking team counts as OUT)
        else:
            po, pq = kernels.split(
                kernels.nearest(own[i], tgt[0, 0], tgt[0, 1]), kernels.nearest(opp[i], tgt[0, 0], tgt[0, 1])
            )
            out[i, 1] = po  # KEPT
            out[i, 2] = pq  # LOST
    return out


def _xy(robots: np.ndarray) -> np.ndarray:
    """(n, R, 2) positions, contiguous (NaN rows: robots not in play, which ``nearest`` skips)."""
    return np.ascontiguousarray(robots[..., :2], dtype=np.float64)


def _halves(geometry: tuple[LogGeometry, ...], log: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per-sample half length, half width and half goal width, from each sample's log."""
    g = np.array([(0.5 * x.length, 0.5 * x.width, 0.5 * x.goal_width) for x in geometry]).reshape(-1, 3)
    rows = g[log] if log.size else np.zeros((0, 3))
    return (
        np.ascontiguousarray(rows[:, 0]),
        np.ascontiguousarray(rows[:, 1]),
        np.ascontiguousarray(rows[:, 2]),
    )


class HeuristicModel:
    """The decision core's probabilities (MODEL.md), scored like any other model."""

    name = "heuristic"

    def p_own(self, s: PossessionSamples) -> np.ndarray:
        """(n,) P(own team touches next) = e / (d + e) at the ball."""
        if len(s) == 0:
            return np.zeros(0)
        return np.asarray(_p_own(np.ascontiguousarray(s.ball, dtype=np.float64), _xy(s.own), _xy(s.opp)))

    def kick_outcomes(self, s: KickSamples) -> np.ndarray:
        """(n, 4) P(GOAL, KEPT, LOST, OUT) of each executed kick, from its ideal path."""
        if len(s) == 0:
            return np.zeros((0, len(KickOutcome)))
        hl, hw, hg = _halves(s.geometry, s.log)
        return np.asarray(
            _kick_probs(
                np.ascontiguousarray(s.ball, dtype=np.float64),
                np.ascontiguousarray(s.angle, dtype=np.float64),
                np.ascontiguousarray(s.distance, dtype=np.float64),
                _xy(s.own),
                _xy(s.opp),
                hl,
                hw,
                hg,
                _DUMMY_V,
            )
        )


__all__ = ["HeuristicModel"]
