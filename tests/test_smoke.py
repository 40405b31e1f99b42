"""The README's example runs through the public entry point."""

from __future__ import annotations

import json
from pathlib import Path

import soccermdp

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "situation.json"


def test_example_decides_a_shot() -> None:
    out = soccermdp.decide(json.loads(EXAMPLE.read_text()))
    assert out["roles"] == {"1": "goalie", "2": "kicker", "3": "positioning"}
    # from (0.3, -0.2) only the 3 m kick straight ahead crosses the goal mouth
    assert out["kick"]["distance"] == 3.0
    assert out["kick"]["angle"] == 0.0
    assert out["kick"]["q"] == 1.0
    assert len(out["kicks"]) == 96
    assert set(out["positioning"]) == {"3"}
