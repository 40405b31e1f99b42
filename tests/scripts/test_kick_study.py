"""scripts/kick_study.py: kick outcomes read from a log, and the Wilson interval it quotes."""

from __future__ import annotations

import gzip
import importlib.util
import json
import math
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _load() -> ModuleType:
    spec = importlib.util.spec_from_file_location("kick_study", ROOT / "scripts" / "kick_study.py")
    assert spec is not None
    assert spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


kick_study = _load()


def test_wilson_interval_against_the_closed_form_and_its_bounds() -> None:
    low, high = kick_study.wilson([1.0] * 5 + [0.0] * 5)
    assert (low, high) == pytest.approx((0.2366, 0.7634), abs=1e-4)  # the textbook 5 of 10
    assert kick_study.wilson([0.0] * 20)[0] == 0.0
    assert kick_study.wilson([1.0] * 20)[1] == 1.0
    assert all(math.isnan(v) for v in kick_study.wilson([]))


def _write(path: Path, rows: list[dict[str, Any]]) -> None:
    with gzip.open(path, "wt") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")


def _decision(t: float, side: str, target: tuple[float, float], q: float) -> dict[str, Any]:
    return {"type": "decisions", "t": t, "robots": [{"robot": [side, 2], "role": "K", "kick": [*target, q]}]}


def _strike(t: float, side: str, x: float, y: float) -> dict[str, Any]:
    return {"type": "event", "kind": "kick", "t": t, "side": side, "number": 2, "x": x, "y": y}


def test_a_shot_that_scores_and_a_pass_that_is_lost(tmp_path: Path) -> None:
    head = {
        "type": "header",
        "home": "A",
        "away": "B",
        "field": {"length": 6.0, "width": 4.0, "goal_width": 1.4},
        "robots": [["home", 2], ["away", 2]],
    }
    frame = {
        "type": "frame",
        "ball": [1.0, 0.0],
        "robots": [[0.9, 0.0, 0.0], [-1.0, 0.0, 0.0]],
        "half": 1,
        "phase": "playing",
    }
    rows: list[dict[str, Any]] = [head, *[frame] * 600]  # one minute of play at 10 frames a second
    # home aims at (4, 0), through the goal mouth at x = 3, and scores
    # first it meant to pass up the field (a change of mind of 34 degrees), then 10 degrees off
    rows += [_decision(9.8, "home", (3.0, 2.0), 0.5), _decision(9.9, "home", (4.0, 0.5), 0.8)]
    rows += [_decision(10.0, "home", (4.0, 0.0), 0.9), _strike(10.1, "home", 1.0, 0.0)]
    rows.append({"type": "event", "kind": "goal", "t": 12.0, "side": "home"})
    # away passes sideways (not at a goal); home strikes next: the pass is lost
    rows += [_decision(20.0, "away", (-1.0, 1.5), 0.1), _strike(20.1, "away", -1.0, 0.0)]
    rows += [_decision(20.9, "home", (0.0, 1.5), 0.2), _strike(21.0, "home", -1.0, 1.5)]
    _write(tmp_path / "m.jsonl.gz", rows)
    out = kick_study.study([str(tmp_path / "m.jsonl.gz")])
    a, b = out["A"], out["B"]
    assert (a["strikes"], a["shots"], a["conversion"], a["scored"]) == (2.0, 1.0, 1.0, 0.5)
    assert (b["strikes"], b["shots"], b["kept"], b["scored"]) == (1.0, 0.0, 0.0, 0.0)
    assert math.isnan(b["conversion"])
    assert a["per_min"] == pytest.approx(2.0)
    assert a["q"] == pytest.approx((0.9 + 0.2) / 2)
    assert a["changes"] == pytest.approx(1 / 2)  # one change of mind, two strikes
    # both home strikes went the way the kicker came (from -x): straight, after 0.3 s and 0.1 s
    assert (a["turn"], a["round_share"]) == (0.0, 0.0)
    assert a["straight"] == pytest.approx(0.2)
    assert math.isnan(a["round"])
    assert math.isnan(b["turn"])  # the away kicker was never near the ball in the frames
