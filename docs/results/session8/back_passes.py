"""Session 8's diagnosis: where a team's kicks from its own third go, and what follows.

    python docs/results/session8/back_passes.py TEAM LOG...

For every kick of TEAM (log ``kick`` events, not misses) struck in its own third (team frame
x < -L/6), the chosen kick's ideal target (the kicker's ``kick`` in the decisions line before
the strike) classifies it: backward (target more than 0.2 m nearer our goal line than the
ball), into our own penalty area (0.1 L deep, goal width + 1.6 m wide) or not, and by the
kicker's role (K: field kicker, G: goalie).  Printed: kicks, and how many were followed by a
goal against within 10 s and 20 s.  Pure reading of the logs (docs/log-format.md).
"""

from __future__ import annotations

import collections
import gzip
import json
import sys


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print("usage: back_passes.py TEAM LOG...", file=sys.stderr)
        return 2
    team, paths = argv[0], argv[1:]
    rows: dict[tuple[str, str, str], list[int]] = collections.defaultdict(lambda: [0, 0, 0])
    for path in paths:
        with gzip.open(path, "rt") as f:
            lines = [json.loads(line) for line in f]
        head = lines[0]
        us = "home" if head["home"] == team else "away"
        length = head["field"]["length"]
        half_l = 0.5 * length
        box_w = min(0.5 * head["field"]["width"], 0.5 * head["field"]["goal_width"] + 0.8)
        half, last = 1, None
        events = []
        for line in lines:
            if line["type"] == "frame":
                half = line["half"]
            elif line["type"] == "decisions":
                last = line
            elif line["type"] == "event" and line["kind"] in ("kick", "goal"):
                events.append((line, half, last))
        against = [e["t"] for e, _, _ in events if e["kind"] == "goal" and e["side"] != us]
        for e, half, dec in events:
            if e["kind"] != "kick" or e["side"] != us or e.get("detail") == "miss" or dec is None:
                continue
            s = 1.0 if (us == "home") == (half == 1) else -1.0  # home attacks +x in the first half
            x = s * e["x"]
            if x >= -length / 6.0:
                continue
            mine = [r for r in dec["robots"] if r["robot"] == [us, e["number"]]]
            if not mine or mine[0].get("kick") is None:
                continue
            tx, ty = s * mine[0]["kick"][0], s * mine[0]["kick"][1]
            back = "backward" if tx < x - 0.2 else "forward"
            box = "into own box" if tx <= -half_l + 0.1 * length and abs(ty) <= box_w else "elsewhere"
            row = rows[(mine[0]["role"], back, box)]
            row[0] += 1
            row[1] += any(0.0 < g - e["t"] <= 10.0 for g in against)
            row[2] += any(0.0 < g - e["t"] <= 20.0 for g in against)
    print(f"{team}: kicks from its own third, {len(paths)} logs")
    print(f"{'role':>4} {'direction':>9} {'target':>13} {'kicks':>6} {'goal against <= 10 s':>21}", end="")
    print(f" {'<= 20 s':>8}")
    for (role, back, box), (n, g10, g20) in sorted(rows.items()):
        print(f"{role:>4} {back:>9} {box:>13} {n:6d} {g10:21d} {g20:8d}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
