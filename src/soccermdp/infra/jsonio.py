"""The ``decide`` JSON interface of MODEL.md: parse a situation, render a decision.

Parsing is strict: a missing, mistyped, non-finite or unknown key is an
:class:`~soccermdp.errors.InputError` that names it (``own[1].pose``), so the
command line can print one line and exit 2.  Unknown keys are refused rather
than ignored, because a misspelt ``gama`` silently falling back to the default
is the kind of bug that costs a team a match.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from soccermdp.domain.config import PRESETS, DecisionParams, FieldSpec, preset
from soccermdp.domain.decision import Decision
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import _OUTCOMES, Kick, KickEvaluation
from soccermdp.domain.outcome import Outcome
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.errors import InputError

TOP_KEYS = ("field", "cell", "gamma", "kicks", "angles", "min_reach", "ball", "own", "opp")
ROBOT_KEYS = ("id", "pose", "goalie", "penalised", "penalized", "speed")
FIELD_KEYS = ("length", "width", "goal_width")
MAX_ROBOTS = 32
MAX_ANGLES = 3600
MAX_KICKS = 64

_OUTCOME_NAMES = {
    Outcome.FIELD: "field",
    Outcome.GOAL_FOR: "goal",
    Outcome.GOAL_AGAINST: "own_goal",
    Outcome.OUT: "out",
}


def _type_name(v: Any) -> str:
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, (int, float)):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, dict):
        return "an object"
    return type(v).__name__


def _number(key: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise InputError(key, f"expected a number, got {_type_name(v)}")
    x = float(v)
    if not math.isfinite(x):
        raise InputError(key, f"expected a finite number, got {v!r}")
    return x


def _integer(key: str, v: Any) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        if isinstance(v, float) and v.is_integer():
            return int(v)
        got = repr(v) if isinstance(v, float) else _type_name(v)
        raise InputError(key, f"expected an integer, got {got}")
    return v


def _numbers(key: str, v: Any, n: int, what: str) -> list[float]:
    if not isinstance(v, list):
        raise InputError(key, f"expected {what}, got {_type_name(v)}")
    if len(v) != n:
        raise InputError(key, f"expected {what}, got {len(v)} values")
    return [_number(f"{key}[{k}]", x) for k, x in enumerate(v)]


def _boolean(key: str, v: Any) -> bool:
    if not isinstance(v, bool):
        raise InputError(key, f"expected true or false, got {_type_name(v)}")
    return v


def _object(key: str, v: Any, allowed: tuple[str, ...]) -> dict[str, Any]:
    if not isinstance(v, dict):
        raise InputError(key, f"expected an object, got {_type_name(v)}")
    for k in v:
        if k not in allowed:
            shown = k if k.isprintable() else repr(k)
            where = f"{key}.{shown}" if key else shown
            raise InputError(where, f"unknown key (allowed: {', '.join(allowed)})")
    return v


def _robot(key: str, v: Any) -> RobotState:
    o = _object(key, v, ROBOT_KEYS)
    if "id" not in o:
        raise InputError(f"{key}.id", "missing")
    if "pose" not in o:
        raise InputError(f"{key}.pose", "missing")
    rid = _integer(f"{key}.id", o["id"])
    x, y, th = _numbers(f"{key}.pose", o["pose"], 3, "[x, y, theta]")
    goalie = _boolean(f"{key}.goalie", o["goalie"]) if "goalie" in o else False
    pen = False
    for name in ("penalised", "penalized"):
        if name in o:
            pen = pen or _boolean(f"{key}.{name}", o[name])
    speed = _number(f"{key}.speed", o["speed"]) if "speed" in o and o["speed"] is not None else None
    return RobotState(rid, Pose(x, y, th), goalie, pen, speed)


def _team(key: str, v: Any) -> tuple[RobotState, ...]:
    if not isinstance(v, list):
        raise InputError(key, f"expected a list of robots, got {_type_name(v)}")
    if len(v) > MAX_ROBOTS:
        raise InputError(key, f"{len(v)} robots; at most {MAX_ROBOTS} a team")
    return tuple(_robot(f"{key}[{k}]", r) for k, r in enumerate(v))


def parse_situation(obj: Any) -> Situation:
    """A :class:`Situation` from the JSON object of MODEL.md's ``decide`` input."""
    o = _object("", obj, TOP_KEYS) if isinstance(obj, dict) else None
    if o is None:
        raise InputError("situation", f"expected a JSON object, got {_type_name(obj)}")
    for required in ("ball", "own", "opp"):
        if required not in o:
            raise InputError(required, "missing")
    raw_field = o.get("field", "spl2009")
    if isinstance(raw_field, str):
        pre = preset(raw_field)
        field = pre.field
        defaults = pre.decision
        speed = pre.robot_speed
    elif isinstance(raw_field, dict):
        fo = _object("field", raw_field, FIELD_KEYS)
        for k in FIELD_KEYS:
            if k not in fo:
                raise InputError(f"field.{k}", "missing")
        field = FieldSpec(*(_number(f"field.{k}", fo[k]) for k in FIELD_KEYS))
        base = PRESETS["spl2009"]
        defaults = base.decision
        speed = base.robot_speed
    else:
        raise InputError("field", f"expected a preset name or an object, got {_type_name(raw_field)}")
    cell = _number("cell", o["cell"]) if "cell" in o else defaults.cell
    gamma = _number("gamma", o["gamma"]) if "gamma" in o else defaults.gamma
    if "kicks" in o:
        raw = o["kicks"]
        if not isinstance(raw, list):
            raise InputError("kicks", f"expected a list of distances, got {_type_name(raw)}")
        if len(raw) > MAX_KICKS:
            raise InputError("kicks", f"{len(raw)} kicks; at most {MAX_KICKS}")
        kicks = tuple(_number(f"kicks[{k}]", x) for k, x in enumerate(raw))
    else:
        kicks = defaults.kicks
    angles = _integer("angles", o["angles"]) if "angles" in o else defaults.angles
    if angles > MAX_ANGLES:
        raise InputError("angles", f"{float(angles):.3g} directions; at most {MAX_ANGLES}")
    min_reach = _number("min_reach", o["min_reach"]) if "min_reach" in o else defaults.min_reach
    params = DecisionParams(cell=cell, gamma=gamma, kicks=kicks, angles=angles, min_reach=min_reach)
    bx, by = _numbers("ball", o["ball"], 2, "[x, y]")
    return Situation(field, params, Point(bx, by), _team("own", o["own"]), _team("opp", o["opp"]), speed)


def _kick_json(k: Kick) -> dict[str, Any]:
    return {
        "angle": k.angle,
        "distance": k.distance,
        "target": [k.target.x, k.target.y],
        "q": k.q,
        "outcome": _OUTCOME_NAMES[k.outcome],
    }


def _kicks_json(ev: KickEvaluation) -> list[dict[str, Any]]:
    """Every kick as MODEL.md's objects, straight from the evaluation's arrays (no Kick objects)."""
    ns = ev.distances.shape[0]
    angles = np.repeat(ev.angles, ns).tolist()
    dists = np.tile(ev.distances, ev.angles.shape[0]).tolist()
    names = [_OUTCOME_NAMES[_OUTCOMES[o]] for o in ev.outcomes.tolist()]
    return [
        {"angle": a, "distance": k, "target": t, "q": q, "outcome": o}
        for a, k, t, q, o in zip(angles, dists, ev.targets.tolist(), ev.q_us.tolist(), names, strict=True)
    ]


def decision_to_dict(d: Decision) -> dict[str, Any]:
    """The ``decide`` output of MODEL.md with the value grid as numpy arrays (read-only, not copied).

    What :func:`soccermdp.decide` returns: the grids are what costs most to turn into lists, and a
    Python caller wants arrays anyway.  :func:`plain` (or :func:`decision_to_json`) makes JSON of it.
    """
    ev = d.kicks
    g = d.value.grid
    kicks = _kicks_json(ev)
    return {
        "roles": {str(rid): role.value for rid, role in d.roles.by_id.items()},
        "kicker": d.roles.kicker.id if d.roles.kicker is not None else None,
        "kick": kicks[ev.best],
        "kicks": kicks,
        "opponent_kick": _kick_json(ev.opponent_kick),
        "positioning": {
            str(rid): {
                "target": [c.target.x, c.target.y],
                "q": c.q,
                "mode": c.mode,
                "reach": c.reach,
            }
            for rid, c in d.positioning.items()
        },
        "p_now": d.p_now,
        "value": {"x": _read_only(g.xs), "y": _read_only(g.ys), "own": d.value.own, "opp": d.value.opp},
        "iterations": d.value.iterations,
        "residual": d.value.residual,
    }


def _read_only(a: np.ndarray) -> np.ndarray:
    v = a.view()
    v.setflags(write=False)
    return v


def plain(out: dict[str, Any]) -> dict[str, Any]:
    """``out`` of :func:`decision_to_dict` with the value grids as lists: plain JSON, MODEL.md's form."""
    v = out["value"]
    value = {k: (x.tolist() if isinstance(x, np.ndarray) else x) for k, x in v.items()}
    return {**out, "value": value}


def decision_to_json(d: Decision) -> dict[str, Any]:
    """The ``decide`` output of MODEL.md (plain lists and numbers only)."""
    return plain(decision_to_dict(d))
