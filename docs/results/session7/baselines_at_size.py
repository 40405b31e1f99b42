"""How a team's field players spread at 5 and 7 a side, from match logs (issue 14 item 3).

Session-7 script, kept beside its results so the table in docs/teams.md can be remade:

    PYTHONPATH=src .venv/bin/python docs/results/session7/baselines_at_size.py LOG... [--json]

Per team (both sides of every log, by the team's name), over the PLAYING frames:
- spacing: mean distance (m) from a field player to its nearest teammate field player;
- stacked: fraction of frames in which two field players of the team are within 0.3 m;
- at ball: mean number of the team's field players within 1 m of the ball;
- spread: mean of the field players' standard deviation in x and y (m), how much of the field
  the team covers;
plus the still spells of ``soccermdp analyse`` (a field player within 0.1 m for 10 s) per match.
Field players: every robot but number GOALIE_NUMBER (the baselines keep the goalie's number).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict

import numpy as np

from soccermdp.domain import analysis as an
from soccermdp.domain.sim.types import GOALIE_NUMBER, GamePhase, Side
from soccermdp.infra.analyse_cli import load_record


def side_measures(rec: an.MatchRecord, side: Side) -> dict[str, float]:
    idx = [i for i, k in enumerate(rec.robots) if k.side is side and k.number != GOALIE_NUMBER]
    frames = [f for f in rec.frames if f.phase is GamePhase.PLAYING]
    xy = np.array([[f.robots[i] for i in idx] for f in frames], dtype=np.float64)  # (T, R, 2)
    ball = np.array([f.ball[:2] for f in frames], dtype=np.float64)  # (T, 2)
    d = np.linalg.norm(xy[:, :, None, :] - xy[:, None, :, :], axis=-1)
    r = len(idx)
    d[:, np.arange(r), np.arange(r)] = np.inf
    near = d.min(axis=2)
    at_ball = (np.linalg.norm(xy - ball[:, None, :], axis=-1) < 1.0).sum(axis=1)
    spells = an.still_spells(rec)
    return {
        "spacing": float(near.mean()),
        "stacked": float((d.min(axis=(1, 2)) < 0.3).mean()),
        "at_ball": float(at_ball.mean()),
        "spread": float(xy.std(axis=1).mean()),
        "still_spells": float(sum(1 for s in spells if s.key.side is side)),
    }


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("logs", nargs="+")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rows: dict[str, list[dict[str, float]]] = defaultdict(list)
    for path in args.logs:
        rec = load_record(path)
        for side in Side:
            rows[rec.team(side)].append(side_measures(rec, side))
    table = {
        team: {k: float(np.mean([m[k] for m in ms])) for k in ms[0]} | {"matches": len(ms)}
        for team, ms in sorted(rows.items())
    }
    if args.json:
        print(json.dumps(table, indent=1))
        return 0
    keys = ["spacing", "stacked", "at_ball", "spread", "still_spells", "matches"]
    print("| team | " + " | ".join(keys) + " |")
    print("|---|" + "---:|" * len(keys))
    for team, m in table.items():
        print(f"| {team} | " + " | ".join(f"{m[k]:.3g}" for k in keys) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
