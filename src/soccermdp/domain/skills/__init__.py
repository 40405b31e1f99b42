"""Robot skills shared by every team, so that teams differ only in their decisions.

Every skill is a pure function of (Perception, BodySpec, target) returning a
:class:`~soccermdp.domain.sim.types.RobotCommand`; all geometry is in the
team's own frame (attacking +x).
"""
