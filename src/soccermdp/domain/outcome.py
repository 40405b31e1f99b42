"""Where a ball ends: the one set of codes the kick kernels, the kicking decision and the referee share.

The codes are plain integers (an :class:`~enum.IntEnum`), so numba kernels read
``Outcome.GOAL_FOR`` as the constant 1 and the arrays they fill (``int64``)
compare equal to the members.  They are read in a frame that attacks +x: a
team's own frame for the kicking decision (``GOAL_FOR``: into the goal the
team attacks), the world frame for the referee (``GOAL_POSITIVE``: into the
goal at x = +L/2).  The referee's names are aliases of the same members.
"""

from __future__ import annotations

from enum import IntEnum


class Outcome(IntEnum):
    """Where the ideal kick ends (own frame), or where the ball is (world frame: the aliases)."""

    FIELD = 0
    GOAL_FOR = 1
    GOAL_AGAINST = -1
    OUT = 2
    #: The referee's names (world frame: the goal at +x, the goal at -x).
    IN_PLAY = 0
    GOAL_POSITIVE = 1
    GOAL_NEGATIVE = -1
