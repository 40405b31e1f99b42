"""A formation as a table of ball positions, interpolated by Delaunay triangulation.

Akiyama and Noda, "Multi-agent positioning mechanism in the dynamic
environment", RoboCup 2007, LNAI 5001 (2008), as released in helios-base
(github.com/helios-base/helios-base, ``src/formations-dt/*.conf``, method
``DelaunayTriangulation``; the interpolation itself lives in librcsc's
``FormationDT``): a designer places every player for a set of sample ball
positions; the sample ball positions are triangulated (Delaunay), and for a
ball inside a triangle each player's position is the barycentric
interpolation of its three sample positions.  Positions are continuous in
the ball and reproduce every sample exactly.

Coordinates here are normalised (x / half length, y / half width), so one
table serves every field.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from numba import njit
from scipy.spatial import Delaunay

FloatArray = npt.NDArray[np.float64]

#: A ball whose barycentric coordinates in one triangle are all at least this is strictly
#: inside it, far beyond scipy's tolerance (100 x machine epsilon), so scipy's search could
#: not return another triangle: :func:`_strictly_inside` answers, else scipy does.
INSIDE_MARGIN = 1e-9
#: ... provided no triangle is this many times taller than another (a barycentric coordinate
#: scales a distance by the triangle's height); a table beyond it always asks scipy.
HEIGHT_RATIO = 1e4


@njit(cache=True)
def _strictly_inside(transform: FloatArray, u: float, v: float, margin: float) -> int:
    """The first triangle whose barycentric coordinates of (u, v) are all >= ``margin``; -1 if none.

    ``transform`` is scipy's (n, 3, 2) barycentric transform; a degenerate triangle's NaN rows
    fail every comparison.  The coordinates only decide *which* triangle: the weights are
    computed afterwards exactly as before, with scipy's transform and numpy's product.
    """
    for s in range(transform.shape[0]):
        du = u - transform[s, 2, 0]
        dv = v - transform[s, 2, 1]
        b0 = transform[s, 0, 0] * du + transform[s, 0, 1] * dv
        b1 = transform[s, 1, 0] * du + transform[s, 1, 1] * dv
        if b0 >= margin and b1 >= margin and 1.0 - b0 - b1 >= margin:
            return s
    return -1


def _height_ratio(points: FloatArray, simplices: np.ndarray) -> float:
    """The tallest triangle's smallest height over the flattest one's (inf if one is degenerate)."""
    a, b, c = (points[simplices[:, i]] for i in range(3))
    area2 = np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    longest = np.maximum.reduce([np.hypot(*(b - a).T), np.hypot(*(c - b).T), np.hypot(*(a - c).T)])
    heights = area2 / longest
    return float(heights.max() / heights.min()) if heights.min() > 0.0 else float("inf")


class FormationTable:
    """Sample ball positions (k, 2) and each role's position for each sample (k, roles, 2)."""

    def __init__(self, balls: FloatArray, positions: FloatArray) -> None:
        b = np.array(balls, dtype=np.float64)
        p = np.array(positions, dtype=np.float64)
        if b.ndim != 2 or b.shape[1] != 2 or b.shape[0] < 3:
            raise ValueError("balls must be (k >= 3, 2)")
        if p.ndim != 3 or p.shape[0] != b.shape[0] or p.shape[2] != 2:
            raise ValueError("positions must be (k, roles, 2) with one row per ball sample")
        self.balls = b
        self.positions = p
        self.triangulation = Delaunay(b)
        tri = self.triangulation
        self._transform = np.ascontiguousarray(tri.transform)
        finite = bool(np.all(np.isfinite(self._transform)))
        self._fast = finite and _height_ratio(b, tri.simplices) < HEIGHT_RATIO
        self._lo = b.min(axis=0)
        self._hi = b.max(axis=0)
        lo_u, lo_v = self._lo.tolist()
        hi_u, hi_v = self._hi.tolist()
        self._lo_xy, self._hi_xy = (lo_u, lo_v), (hi_u, hi_v)

    @property
    def roles(self) -> int:
        return int(self.positions.shape[1])

    def weights(self, ball: tuple[float, float]) -> tuple[np.ndarray, FloatArray]:
        """(the 3 sample indices, their barycentric weights) of the triangle containing ``ball``.

        A ball outside the samples' bounding box is first clamped onto it; one
        still outside the hull takes the nearest sample alone.

        The clamp, the third weight and the normalisation are done on Python floats, as
        numpy's loops compute them (clip: ``a > lo ? a : lo``, then ``r < hi ? r : hi``; a sum
        of three from the left); the triangle search and the barycentric product stay
        numpy's and scipy's.  Bit for bit the numpy version (its reference in
        tests/domain/teams/test_helios.py); kept because it earns its keep (issue 16, session
        8: the formation was a tenth of a helios v helios match at 7 v 7, mostly numpy's
        per-call overhead on 2- and 3-element arrays).  The triangle itself comes from a
        compiled scan when the ball is strictly inside one (:data:`INSIDE_MARGIN`), where
        scipy's directed search can only find the same one, and from scipy otherwise (issue
        16, session 11: ``find_simplex`` is mostly Python-level overhead on cyrus'
        32-triangle tables; ``weights`` 1.6-2.5x, a cyrus v cyrus 7 v 7 match 1.09x).
        """
        u, v = ball
        lo_u, lo_v = self._lo_xy
        hi_u, hi_v = self._hi_xy
        u = u if (u != u or u > lo_u) else lo_u
        u = u if (u != u or u < hi_u) else hi_u
        v = v if (v != v or v > lo_v) else lo_v
        v = v if (v != v or v < hi_v) else hi_v
        q = np.array([u, v])
        tri = self.triangulation
        s = _strictly_inside(self._transform, u, v, INSIDE_MARGIN) if self._fast else -1
        if s < 0:  # on an edge, outside the hull or NaN: scipy's own search decides
            s = int(tri.find_simplex(q[None, :])[0])
        if s < 0:
            k = int(np.argmin(np.sum((self.balls - q) ** 2, axis=1)))
            return np.array([k, k, k]), np.array([1.0, 0.0, 0.0])
        t = tri.transform[s]
        b0, b1 = (t[:2] @ (q - t[2])).tolist()
        w = (b0, b1, 1.0 - (b0 + b1))
        c0, c1, c2 = (x if (x != x or x > 0.0) else 0.0 for x in w)
        c0, c1, c2 = (x if (x != x or x < 1.0) else 1.0 for x in (c0, c1, c2))
        total = c0 + c1 + c2
        return tri.simplices[s], np.array([c0 / total, c1 / total, c2 / total])

    def interpolate(self, ball: tuple[float, float]) -> FloatArray:
        """(roles, 2) positions for ``ball`` (normalised coordinates).

        ``np.tensordot(w, positions[idx], axes=1)`` as tensordot computes it: one ``np.dot``
        of the (1, 3) weights and the (3, roles * 2) rows, reshaped."""
        idx, w = self.weights(ball)
        rows = self.positions[idx]
        out: FloatArray = np.dot(w.reshape(1, 3), rows.reshape(3, -1)).reshape(rows.shape[1:])
        return out
