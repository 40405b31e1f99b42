"""What a figure shows, as plain frozen values: field, robots, kicks, markers, arrows, values.

Built either from a decision of the decision core (:func:`scene_from_decision`,
the deciding team's frame: it attacks +x) or from a moment of a match log
(:func:`scene_from_log`, world frame, the decisions as the robots logged them).
Nothing here recomputes a decision: every square, marker and arrow is one
the decision (or the robot's annotation) contains.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from soccermdp.domain.decision import Decision
from soccermdp.domain.roles import assign_roles
from soccermdp.infra.viewer.adapter import ReplayLog, moment

#: Carpet around the lines and goal depth drawn when the source does not say (the simulator's defaults).
BORDER = 0.7
GOAL_DEPTH = 0.5
ROBOT_RADIUS = 0.12
#: The centre circle of a log that names none: every log before the field carried it was
#: refereed with 0.6 m.
CENTRE_CIRCLE_RADIUS = 0.6


@dataclass(frozen=True, slots=True)
class FieldGeometry:
    length: float
    width: float
    goal_width: float
    border: float = BORDER
    goal_depth: float = GOAL_DEPTH
    robot_radius: float = ROBOT_RADIUS
    centre_circle_radius: float = CENTRE_CIRCLE_RADIUS


@dataclass(frozen=True, slots=True)
class SceneRobot:
    team: str  # "analysed" (the deciding team) or "other"
    number: int
    x: float
    y: float
    theta: float
    role: str  # G, K, P, X or "" (unknown)


@dataclass(frozen=True, slots=True)
class Mark:
    """A kick's ideal ball destination and its Q."""

    x: float
    y: float
    q: float


@dataclass(frozen=True, slots=True)
class Arrow:
    number: int
    x0: float
    y0: float
    x1: float
    y1: float


@dataclass(frozen=True, slots=True)
class ValueGrid:
    """V at the cell centres: ``own[i][j]`` at ``(xs[i], ys[j])``, the deciding team in control."""

    xs: tuple[float, ...]
    ys: tuple[float, ...]
    own: tuple[tuple[float, ...], ...]
    opp: tuple[tuple[float, ...], ...]


@dataclass(frozen=True, slots=True)
class Scene:
    field: FieldGeometry
    ball: tuple[float, float]
    robots: tuple[SceneRobot, ...]
    kicks: tuple[Mark, ...]
    best: Mark | None
    opponent_best: Mark | None
    arrows: tuple[Arrow, ...]
    value: ValueGrid | None
    title: str
    #: Names of the analysed and the other team, for the legend.
    names: tuple[str, str] = ("own", "opponents")
    #: Where the analysed robot believed the ball was (a logged decision; None: ``ball`` is it).
    believed_ball: tuple[float, float] | None = None


def scene_from_decision(d: Decision, title: str = "") -> Scene:
    """The scene of one decision of :func:`soccermdp.domain.decision.decide`."""
    s = d.situation
    f = s.field
    ev = d.kicks
    ball = ev.ball
    own_roles = d.roles.by_id
    opp_roles = assign_roles(s.opp, ball).by_id
    robots = [
        SceneRobot("analysed", r.id, r.pose.x, r.pose.y, r.pose.theta, own_roles[r.id].letter) for r in s.own
    ] + [SceneRobot("other", r.id, r.pose.x, r.pose.y, r.pose.theta, opp_roles[r.id].letter) for r in s.opp]
    kicks = tuple(
        Mark(float(x), float(y), float(q))
        for (x, y), q in zip(ev.targets.tolist(), ev.q_us.tolist(), strict=True)
    )
    best, opp = ev.best_kick, ev.opponent_kick
    by_id = {r.id: r for r in s.own}
    arrows = tuple(
        Arrow(rid, by_id[rid].pose.x, by_id[rid].pose.y, c.target.x, c.target.y)
        for rid, c in sorted(d.positioning.items())
    )
    g = d.value.grid
    value = ValueGrid(
        tuple(float(x) for x in g.xs),
        tuple(float(y) for y in g.ys),
        tuple(tuple(float(v) for v in row) for row in d.value.own.tolist()),
        tuple(tuple(float(v) for v in row) for row in d.value.opp.tolist()),
    )
    if not title:
        parts = [f"best kick Q {best.q:+.3f}", f"opponents' best Q {opp.q:+.3f}"]
        parts += [f"P{rid} {c.mode}" for rid, c in sorted(d.positioning.items())]
        title = ", ".join(parts)
    return Scene(
        FieldGeometry(f.length, f.width, f.goal_width),
        (ball.x, ball.y),
        tuple(robots),
        kicks,
        Mark(best.target.x, best.target.y, best.q),
        Mark(opp.target.x, opp.target.y, opp.q),
        arrows,
        value,
        title,
    )


class SceneError(Exception):
    """The log moment cannot be drawn as asked (one-line message)."""


def _mark(v: Any) -> Mark | None:
    if isinstance(v, list) and len(v) >= 3:
        return Mark(float(v[0]), float(v[1]), float(v[2]))
    return None


def _value(v: Any) -> ValueGrid | None:
    if not isinstance(v, dict):
        return None
    try:
        return ValueGrid(
            tuple(float(x) for x in v["x"]),
            tuple(float(y) for y in v["y"]),
            tuple(tuple(float(a) for a in row) for row in v["own"]),
            tuple(tuple(float(a) for a in row) for row in v["opp"]),
        )
    except (KeyError, TypeError, ValueError):
        return None


def scene_from_log(log: ReplayLog, t: float, side: str = "home", number: int | None = None) -> Scene:
    """The match moment nearest ``t``: its frame, and ``side``'s decisions logged nearest it.

    The squares and markers are those of robot ``number`` of ``side`` (default:
    that team's kicker, else any of its robots that evaluated kicks); arrows go
    to the targets of the team's positioning robots (role P).
    """
    if side not in ("home", "away"):
        raise SceneError(f"--side: expected home or away, got {side!r}")
    h = log.header
    fh = h["field"]
    geom = FieldGeometry(
        float(fh["length"]),
        float(fh["width"]),
        float(fh["goal_width"]),
        float(fh.get("border", BORDER)),
        float(fh.get("goal_depth", GOAL_DEPTH)),
        float(fh.get("robot_radius", ROBOT_RADIUS)),
        float(fh.get("centre_circle_radius", CENTRE_CIRCLE_RADIUS)),
    )
    frame, dec = moment(log, t)
    keys = [(str(k[0]), int(k[1])) for k in h["robots"]]
    recs: dict[tuple[str, int], dict[str, Any]] = {}
    if dec is not None:
        for r in dec.get("robots", []):
            recs[(str(r["robot"][0]), int(r["robot"][1]))] = r
    pos = {k: frame["robots"][i] for i, k in enumerate(keys)}
    robots = tuple(
        SceneRobot(
            "analysed" if k[0] == side else "other",
            k[1],
            float(p[0]),
            float(p[1]),
            float(p[2]),
            str(recs.get(k, {}).get("role", "")),
        )
        for k, p in pos.items()
    )
    mine = [(k, r) for k, r in recs.items() if k[0] == side]
    chosen: dict[str, Any] | None = None
    if number is not None:
        if (side, number) not in pos:
            raise SceneError(f"--robot: {side} has no robot {number}")
        chosen = recs.get((side, number))
    else:
        for pick in (
            lambda r: r.get("role") == "K" and r.get("kicks"),
            lambda r: bool(r.get("kicks")),
            lambda r: r.get("kick") is not None,
        ):
            found = [r for _, r in sorted(mine, key=lambda kr: kr[0][1]) if pick(r)]
            if found:
                chosen = found[0]
                break
    arrows = tuple(
        Arrow(k[1], float(pos[k][0]), float(pos[k][1]), float(r["target"][0]), float(r["target"][1]))
        for k, r in sorted(mine, key=lambda kr: kr[0][1])
        if r.get("role") == "P" and isinstance(r.get("target"), list)
    )
    kicks: tuple[Mark, ...] = ()
    best = opp = None
    value = None
    if chosen is not None:
        kicks = tuple(m for m in (_mark(k) for k in chosen.get("kicks", [])) if m is not None)
        best, opp = _mark(chosen.get("kick")), _mark(chosen.get("opp_kick"))
        value = _value(chosen.get("value"))
    names = (str(h.get(side, side)), str(h.get("away" if side == "home" else "home", "")))
    who = f"{side} {chosen['robot'][1]} ({chosen.get('role', '')})" if chosen is not None else f"{side}: none"
    title = (
        f"{h.get('home', 'home')} {frame['score'][0]} - {frame['score'][1]} {h.get('away', 'away')}, "
        f"t = {frame['t']:.1f} s, {frame['phase']}; decision of {who}"
    )
    b = frame["ball"]
    believed = None
    if len(kicks) >= 3:  # MODEL.md's kick targets: the ball plus equally spaced directions; their mean is it
        believed = (sum(m.x for m in kicks) / len(kicks), sum(m.y for m in kicks) / len(kicks))
    return Scene(
        geom, (float(b[0]), float(b[1])), robots, kicks, best, opp, arrows, value, title, names, believed
    )
