"""How each team's kicks go, read from match logs: the evidence behind docs/results.md's kicking study.

    .venv/bin/python scripts/kick_study.py LOG.jsonl.gz [LOG ...]

Per team over all logs: strikes (kicks that met the ball), misses (kicks started with the
ball out of reach), strikes per minute of play, the share of strikes after which the same
team touched the ball next (kept) or scored before anyone else struck it, the mean Q the
kicker's annotation gave its chosen kick, and the approach time: from the kicker first coming
within 0.35 m of the ball to its strike (time spent lining up), and the shots: strikes whose
chosen ideal target lies in the attacked goal (the kicker's annotation), with the share of
them that scored (with its 95 % Wilson interval); changes of mind: how often a kicker's chosen
kick turned by more than 20 degrees from one decision to the next (per strike); turn: the angle
between the kicker's way to the ball when it arrived (0.35 m) and the kick it struck, and the
approach time of straight (< 30 degrees) and round-the-ball (>= 60 degrees) kicks.
"""

from __future__ import annotations

import gzip
import json
import math
import statistics
import sys
from collections import defaultdict
from typing import Any

#: A new chosen kick direction this far (rad) from the last one is a change of mind.
CHANGE = math.radians(20.0)


def _load(path: str) -> list[dict[str, Any]]:
    with gzip.open(path, "rt") as f:
        return [json.loads(line) for line in f if line.strip()]


def study(paths: list[str]) -> dict[str, dict[str, float]]:
    acc: dict[str, dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    for path in paths:
        rows = _load(path)
        head = rows[0]
        team = {"home": head["home"], "away": head["away"]}
        strikes = []  # (t, side, number)
        goals = []  # (t, side)
        playing = 0.0
        last_q: dict[tuple[str, int], float] = {}
        last_target: dict[tuple[str, int], tuple[float, float]] = {}
        half = 1
        hl, hg = head["field"]["length"] / 2, head["field"]["goal_width"] / 2
        shot_at: list[bool] = []
        near_since: dict[tuple[str, int], float | None] = defaultdict(lambda: None)
        aim: dict[tuple[str, int], float] = {}  # direction of the kicker's chosen kick, from the ball
        came_from: dict[tuple[str, int], float] = {}  # kicker -> ball direction when it arrived
        ball = (0.0, 0.0)
        robots: list[list[float]] = []
        keys = [tuple(k) for k in head["robots"]]
        for r in rows:
            typ = r["type"]
            if typ == "frame":
                ball = (r["ball"][0], r["ball"][1])
                robots = r["robots"]
                half = r["half"]
                if r["phase"] == "playing":
                    playing += 0.1
            elif typ == "decisions":
                for d in r["robots"]:
                    key = (d["robot"][0], d["robot"][1])
                    if d.get("role") == "K" and "kick" in d:
                        last_q[key] = d["kick"][2]
                        last_target[key] = (d["kick"][0], d["kick"][1])
                        ang = math.atan2(d["kick"][1] - ball[1], d["kick"][0] - ball[0])
                        if key in aim and abs(math.remainder(ang - aim[key], math.tau)) > CHANGE:
                            acc[team[key[0]]]["changes"].append(1.0)
                        aim[key] = ang
                    else:
                        aim.pop(key, None)
                    i = keys.index(key)
                    if robots and d.get("role") == "K":
                        x, y = robots[i][0], robots[i][1]
                        if math.hypot(x - ball[0], y - ball[1]) < 0.35:
                            if near_since[key] is None:
                                near_since[key] = r["t"]
                                came_from[key] = math.atan2(ball[1] - y, ball[0] - x)
                        else:
                            near_since[key] = None
                    else:
                        near_since[key] = None
            elif typ == "event" and r["kind"] == "kick":
                key = (r["side"], r["number"])
                if r.get("detail") == "miss":
                    acc[team[r["side"]]]["miss"].append(1.0)
                    continue
                strikes.append((r["t"], r["side"], r["number"]))
                aim.pop(key, None)
                # the goal attacked lies at x = sign L / 2
                sign = 1.0 if (r["side"] == "home") == (half == 1) else -1.0
                tx, ty = last_target.get(key, (r["x"], r["y"]))
                bx, by = r["x"], r["y"]
                aimed = False
                if sign * tx >= hl and tx != bx:
                    y_at = by + (sign * hl - bx) / (tx - bx) * (ty - by)
                    aimed = abs(y_at) <= hg
                shot_at.append(aimed)
                if key in last_q:
                    acc[team[r["side"]]]["q"].append(last_q[key])
                since = near_since[key]
                if since is not None:
                    acc[team[r["side"]]]["approach"].append(r["t"] - since)
                    kick_dir = math.atan2(ty - by, tx - bx)
                    turn = math.degrees(abs(math.remainder(kick_dir - came_from[key], math.tau)))
                    acc[team[r["side"]]]["turn"].append(turn)
                    band = "straight" if turn < 30.0 else "round" if turn >= 60.0 else "middle"
                    acc[team[r["side"]]][band].append(r["t"] - since)
                near_since[key] = None
            elif typ == "event" and r["kind"] == "goal":
                goals.append((r["t"], r["side"]))
        for side in ("home", "away"):
            acc[team[side]]["minutes"].append(playing / 60.0 / (1 if team["home"] != team["away"] else 2))
        for k, (t, side, _) in enumerate(strikes):
            nxt = strikes[k + 1] if k + 1 < len(strikes) else None
            scored = any(t < gt and (nxt is None or gt <= nxt[0]) and gs == side for gt, gs in goals)
            conceded = any(t < gt and (nxt is None or gt <= nxt[0]) and gs != side for gt, gs in goals)
            kept = scored or (not conceded and nxt is not None and nxt[1] == side)
            acc[team[side]]["kept"].append(1.0 if kept else 0.0)
            acc[team[side]]["scored"].append(1.0 if scored else 0.0)
            if shot_at[k]:
                acc[team[side]]["shot_scored"].append(1.0 if scored else 0.0)
    out: dict[str, dict[str, float]] = {}
    for name, a in acc.items():
        n = len(a["kept"])
        minutes = sum(a["minutes"])
        out[name] = {
            "strikes": float(n),
            "misses": float(len(a["miss"])),
            "per_min": n / minutes if minutes else math.nan,
            "kept": statistics.fmean(a["kept"]) if n else math.nan,
            "scored": statistics.fmean(a["scored"]) if n else math.nan,
            "q": statistics.fmean(a["q"]) if a["q"] else math.nan,
            "shots": float(len(a["shot_scored"])),
            "conversion": statistics.fmean(a["shot_scored"]) if a["shot_scored"] else math.nan,
            "conversion_low": wilson(a["shot_scored"])[0],
            "conversion_high": wilson(a["shot_scored"])[1],
            "approach": statistics.median(a["approach"]) if a["approach"] else math.nan,
            "changes": len(a["changes"]) / n if n else math.nan,
            "turn": statistics.median(a["turn"]) if a["turn"] else math.nan,
            "round_share": sum(t >= 60.0 for t in a["turn"]) / len(a["turn"]) if a["turn"] else math.nan,
            "straight": statistics.median(a["straight"]) if a["straight"] else math.nan,
            "round": statistics.median(a["round"]) if a["round"] else math.nan,
        }
    return out


def wilson(outcomes: list[float], z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of a share from 0/1 outcomes (nan, nan when there are none)."""
    n = len(outcomes)
    if n == 0:
        return math.nan, math.nan
    p = sum(outcomes) / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    res = study(argv)
    print(f"{len(argv)} logs")
    print(
        "| team | strikes | misses | strikes/min | kept | scored | shots aimed at goal "
        "| shots scored [95 % CI] | mean chosen Q | median approach (s) | changes of mind per strike "
        "| median turn (deg) | turns >= 60 deg | approach, turn < 30 / >= 60 deg (s) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for name, r in sorted(res.items()):
        print(
            f"| {name} | {r['strikes']:.0f} | {r['misses']:.0f} | {r['per_min']:.2f} | {r['kept']:.0%} | "
            f"{r['scored']:.0%} | {r['shots']:.0f} | {r['conversion']:.0%} "
            f"[{r['conversion_low']:.0%}, {r['conversion_high']:.0%}] | {r['q']:+.2f} | "
            f"{r['approach']:.1f} | {r['changes']:.1f} | {r['turn']:.0f} | {r['round_share']:.0%} | "
            f"{r['straight']:.1f} / {r['round']:.1f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
