"""Synthetic match logs in the documented format (docs/log-format.md), with known content.

Robots move on straight lines, so any frame's positions are known exactly;
home 2 is the kicker with 96 candidate kicks whose Q rises with the index,
home 3 a positioning robot with a target; one decision record carries a value
grid (the viewer's extension), so overlays can be checked pixel by pixel.
"""

from __future__ import annotations

import gzip
import json
import math
from pathlib import Path
from typing import Any

from soccermdp.infra.matchlog import FORMAT, VERSION

L, W, G = 6.0, 4.0, 1.4
ROBOTS = [["home", 1], ["home", 2], ["home", 3], ["away", 1], ["away", 2], ["away", 3]]
#: Start positions and headings (world frame); every robot walks +x at SPEED m/s (home) or -x (away).
START = [(-2.5, 0.0, 0.0), (-1.0, 0.6, 0.0), (-1.8, -1.0, 0.0), (2.5, 0.0, math.pi), (1.2, 1.3, math.pi),
         (1.8, -1.3, math.pi)]
SPEED = 0.05
FRAME_PERIOD = 0.1
BALL = (-0.4, 0.1)
BEST = (1.6, 0.9)  # the kicker's chosen kick (red)
OPP_BEST = (-2.2, -1.4)  # the opponents' best (blue)
TARGET = (0.4, -1.5)  # home 3's positioning target (arrow)


def robot_at(k: int, t: float) -> tuple[float, float, float]:
    x, y, th = START[k]
    v = SPEED if ROBOTS[k][0] == "home" else -SPEED
    return round(x + v * t, 4), y, th


def kicks() -> list[list[float]]:
    """96 targets around BALL (4 distances x 24 angles); Q rises with the index from -0.9 to 0.9."""
    out = []
    for a in range(24):
        for d, dist in enumerate((0.75, 1.5, 2.25, 3.0)):
            th = 2 * math.pi * a / 24
            k = a * 4 + d
            out.append([round(BALL[0] + dist * math.cos(th), 4), round(BALL[1] + dist * math.sin(th), 4),
                        round(-0.9 + 1.8 * k / 95, 4)])
    return out


def value_grid() -> dict[str, Any]:
    """A 12 x 8 grid (0.5 m cells): V own = x / 3 (clamped to [-1, 1]), V opp = -0.8 everywhere."""
    xs = [-2.75 + 0.5 * i for i in range(12)]
    ys = [-1.75 + 0.5 * j for j in range(8)]
    return {"x": xs, "y": ys, "own": [[round(max(-1.0, min(1.0, x / 3)), 4) for _ in ys] for x in xs],
            "opp": [[-0.8 for _ in ys] for _ in xs]}


def header(version: Any = VERSION, fmt: str = FORMAT) -> dict[str, Any]:
    return {
        "type": "header", "format": fmt, "version": version, "package": "0.1.0", "home": "alpha",
        "away": "beta", "seed": 0,
        "options": {"field": "spl2009", "robots": 3, "duration": 20.0, "noise": "perfect",
                    "decision_period": 0.1, "frame_period": FRAME_PERIOD, "physics_hz": 100},
        "field": {"length": L, "width": W, "goal_width": G, "border": 0.7, "goal_depth": 0.5,
                  "kicks": [0.75, 1.5, 2.25, 3.0], "robot_radius": 0.12, "ball_radius": 0.0325},
        "robots": ROBOTS,
    }


def frame(t: float) -> dict[str, Any]:
    return {"type": "frame", "t": round(t, 4), "phase": "playing", "half": 1, "clock": round(t, 4),
            "score": [0, 0], "ball": [BALL[0], BALL[1], 0.0, 0.0],
            "robots": [[*robot_at(k, t), 0] for k in range(len(ROBOTS))]}


def decisions(t: float, with_value: bool = True) -> dict[str, Any]:
    k2: dict[str, Any] = {"robot": ["home", 2], "role": "K", "cmd": [0.1, 0.0, 0.0, None], "kicks": kicks(),
          "kick": [BEST[0], BEST[1], 0.95], "opp_kick": [OPP_BEST[0], OPP_BEST[1], -0.95], "mode": "kick"}
    if with_value:
        k2["value"] = value_grid()
    p3 = {"robot": ["home", 3], "role": "P", "cmd": [0.1, 0.0, 0.0, None],
          "kick": [BEST[0], BEST[1], 0.95], "opp_kick": [OPP_BEST[0], OPP_BEST[1], -0.95],
          "target": list(TARGET), "mode": "attack"}
    others = [{"robot": r, "role": "G" if r[1] == 1 else "P", "cmd": [0.0, 0.0, 0.0, None]}
              for r in ROBOTS if r not in (["home", 2], ["home", 3])]
    return {"type": "decisions", "t": round(t, 4), "robots": [others[0], k2, p3, *others[1:]]}


def lines(duration: float = 20.0, events: bool = True) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = [header()]
    n = round(duration / FRAME_PERIOD)
    for i in range(n + 1):
        t = i * FRAME_PERIOD
        out.append(frame(t))
        out.append(decisions(t))
        if events and i % 50 == 25:
            out.append({"type": "event", "t": round(t + 0.01, 4), "kind": "kick", "side": "home",
                        "number": 2, "x": BALL[0], "y": BALL[1], "detail": "1.5"})
    out.append({"type": "end", "score": [0, 0], "sim_time": duration, "duration": duration})
    return out


def write(path: Path, objs: list[dict[str, Any]]) -> Path:
    text = "".join(json.dumps(o, separators=(",", ":")) + "\n" for o in objs)
    with gzip.open(path, "wb") as fh:
        fh.write(text.encode())
    return path


def write_log(path: Path, duration: float = 20.0) -> Path:
    return write(path, lines(duration))
