"""``soccermdp decide --summary``: one decision as a few lines a person reads at a glance.

The JSON output (MODEL.md) is for programs; this is the same decision in words: who does what,
the kick in metres and degrees with its Q and outcome, who wins the race to the ball (p_now),
the opponents' best kick, and where each positioning robot goes and why.  Angles are degrees
counter-clockwise from +x (the direction of the opponents' goal); Q is from our side (+1: a
goal for us).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from soccermdp.domain.decision import Decision
from soccermdp.domain.kicking import Kick
from soccermdp.domain.outcome import Outcome

_OUTCOME = {
    Outcome.FIELD: "stays in the field",
    Outcome.GOAL_FOR: "a goal",
    Outcome.GOAL_AGAINST: "an own goal",
    Outcome.OUT: "goes out",
}


def _deg(angle: float) -> float:
    d = math.degrees(angle) % 360.0
    return d - 360.0 if d > 180.0 + 1e-9 else d


def _kick(k: Kick) -> str:
    return (
        f"{k.distance:g} m at {_deg(k.angle):+.0f} deg to ({k.target.x:+.2f}, {k.target.y:+.2f}),"
        f" Q {k.q:+.3f} ({_OUTCOME[k.outcome]})"
    )


def summary(
    d: Decision, source: str = "", team: tuple[str, Mapping[str, float | bool]] | None = None
) -> str:
    """The lines ``decide --summary`` prints (no trailing newline); ``team``: (name, the decision
    parameters it set) when decided as that team (``decide --team``), which are listed."""
    s, p = d.situation, d.situation.params
    f = s.field
    head = f"decision{' for ' + source if source else ''}: field {f.length:g} x {f.width:g} m"
    head += f", cell {p.cell:g} m, gamma {p.gamma:g}, {len(p.kicks)} x {p.angles} kicks"
    head += f"; value iteration: {d.value.iterations} sweeps"
    if team is not None:
        name, overrides = team
        extra = ", ".join(
            (k if v else f"no {k}") if isinstance(v, bool) else f"{k} {v:g}" for k, v in overrides.items()
        )
        head += f"\nas team {name}" + (f": {extra}" if extra else ": MODEL.md's decision")
    by_role: dict[str, list[str]] = {}
    for rid, role in sorted(d.roles.by_id.items()):
        by_role.setdefault(role.value, []).append(str(rid))
    roles = ", ".join(f"{role} {' '.join(ids)}" for role, ids in by_role.items())
    b = d.kicks.ball
    race = "we" if d.p_now > 0.5 else ("they" if d.p_now < 0.5 else "nobody")
    lines = [
        head,
        f"roles: {roles}",
        f"ball: ({b.x:+.2f}, {b.y:+.2f}); p_now {d.p_now:.2f} ({race} win the race to it)",
    ]
    kicker = d.roles.kicker
    who = f"robot {kicker.id}" if kicker is not None else "nobody on the field"
    lines.append(f"kick ({who}): {_kick(d.kicks.best_kick)}")
    lines.append(f"opponents' best kick: {_kick(d.kicks.opponent_kick)}")
    if d.positioning:
        lines.append("positioning:")
        own = {r.id: r for r in s.own}
        for rid, c in sorted(d.positioning.items()):
            at = own[rid].pose
            dist = math.hypot(c.target.x - at.x, c.target.y - at.y)
            lines.append(
                f"  robot {rid}: {c.mode} at ({c.target.x:+.2f}, {c.target.y:+.2f}), {dist:.2f} m from"
                f" ({at.x:+.2f}, {at.y:+.2f}); Q {c.q:+.3f}, reach {c.reach:.2f} m"
            )
    else:
        lines.append("positioning: no robot positions (nobody but the kicker and the goalie)")
    return "\n".join(lines)
