"""Exploration variants of mdp-coord (session 7, not registered; docs/results.md, "Session 7").

    PYTHONPATH=src:docs/results/session7 soccermdp tournament --versus mdp-aligned \
      --teams mdp-aligned,coordx:nokick,coordx:passreach ...

``nokick``: mdp-coord without the kicker's hysteresis; ``passreach``: mdp-coord whose attack
targets lie within 2.25 m (the second kick distance) of the ball.
"""
from soccermdp.domain.coordination import CoordinationParams
from soccermdp.domain.teams.mdp import CoordinatedPositioning, MdpVariant, mdp_variant
from soccermdp.domain.teams.registry import ALIGN_TIME, KICKER_MARGIN

nokick = mdp_variant(MdpVariant(positioning=CoordinatedPositioning()), {"align_time": ALIGN_TIME})
passreach = mdp_variant(
    MdpVariant(
        positioning=CoordinatedPositioning(CoordinationParams(attack_reach=2.25)), kicker_margin=KICKER_MARGIN
    ),
    {"align_time": ALIGN_TIME},
)
