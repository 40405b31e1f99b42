"""Sample points covering the field, for the region-based baselines.

Voronoi cells and dominant regions are computed on these samples rather
than as exact polygons: the cell-membership test is one vectorised argmin,
it works for any arrival-time model, and 0.1 m is finer than a robot.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.teams.passing import FloatArray

#: Spacing (m) of the samples; coarsened so a field never has more than MAX_SAMPLES.
SPACING = 0.1
MAX_SAMPLES = 6000


@lru_cache(maxsize=16)
def field_samples(field: FieldSpec) -> FloatArray:
    """(n, 2) centres of a regular grid of cells covering the field."""
    h = max(SPACING, float(np.sqrt(field.length * field.width / MAX_SAMPLES)))
    nx = max(2, round(field.length / h))
    ny = max(2, round(field.width / h))
    xs = -field.half_length + (np.arange(nx) + 0.5) * (field.length / nx)
    ys = -field.half_width + (np.arange(ny) + 0.5) * (field.width / ny)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    out = np.column_stack((gx.ravel(), gy.ravel()))
    out.setflags(write=False)
    return out
