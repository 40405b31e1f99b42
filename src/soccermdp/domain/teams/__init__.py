"""Teams: one :class:`~soccermdp.domain.sim.types.Brain` per robot, built from the registry.

Every team uses the same skills (:mod:`soccermdp.domain.skills`); they differ
only in how they decide where to kick and where to stand.
"""
