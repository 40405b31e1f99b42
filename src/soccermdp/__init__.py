"""soccermdp: integrated multi-agent decision making for robot soccer.

``decide(situation)`` is the JSON-in, JSON-out entry point of MODEL.md; the
typed API for callers that decide every cycle is
:class:`soccermdp.domain.decision.DecisionMaker`.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.10.0"


def decide(situation: dict[str, Any]) -> dict[str, Any]:
    """One decision from one situation: MODEL.md's JSON objects, the value grid as numpy arrays.

    ``out["value"]["x"]``, ``["y"]``, ``["own"]``, ``["opp"]`` are read-only numpy arrays
    (``own[i, j]`` is V at ``(x[i], y[j])``); everything else is plain JSON.
    :func:`as_json` turns the arrays into lists.  Raises
    :class:`soccermdp.errors.InputError` (naming the offending key) on bad input.
    """
    from soccermdp.domain.decision import decide as _decide
    from soccermdp.infra.jsonio import decision_to_dict, parse_situation

    return decision_to_dict(_decide(parse_situation(situation)))


def as_json(out: dict[str, Any]) -> dict[str, Any]:
    """A :func:`decide` result as plain JSON values (the grids as nested lists), for ``json.dump``."""
    from soccermdp.infra.jsonio import plain

    return plain(out)


__all__ = ["__version__", "as_json", "decide"]
