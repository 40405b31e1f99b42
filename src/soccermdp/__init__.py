"""soccermdp: integrated multi-agent decision making for robot soccer.

``decide(situation)`` is the JSON-in, JSON-out entry point of MODEL.md; the
typed API for callers that decide every cycle is
:class:`soccermdp.domain.decision.DecisionMaker`.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.2.0"


def decide(situation: dict[str, Any]) -> dict[str, Any]:
    """One decision from one situation, both as the JSON objects of MODEL.md.

    Raises :class:`soccermdp.errors.InputError` (naming the offending key) on
    bad input.
    """
    from soccermdp.domain.decision import decide as _decide
    from soccermdp.infra.jsonio import decision_to_json, parse_situation

    return decision_to_json(_decide(parse_situation(situation)))


__all__ = ["__version__", "decide"]
