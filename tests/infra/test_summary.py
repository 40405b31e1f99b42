"""``soccermdp decide --summary``: the decision's own numbers, in readable lines."""

from __future__ import annotations

import json
import math

from soccermdp.domain.decision import decide
from soccermdp.infra.jsonio import decision_to_json, parse_situation
from soccermdp.infra.summary import summary
from tests.infra.cli_process import REPO, run_cli

#: Subprocesses import this checkout's code, whatever PYTHONPATH other tests left behind.
EXAMPLE = REPO / "examples" / "situation.json"


def _signed_degrees(rad: float) -> float:
    d = math.degrees(rad) % 360.0
    return d - 360.0 if d > 180.0 else d


def test_the_summary_states_what_the_json_says() -> None:
    obj = json.loads(EXAMPLE.read_text())
    d = decide(parse_situation(obj))
    out = decision_to_json(d)
    text = summary(d, "x.json")
    lines = text.splitlines()
    assert lines[0].startswith("decision for x.json: field 6 x 4 m")
    assert lines[1] == "roles: goalie 1, kicker 2, positioning 3"
    assert f"p_now {out['p_now']:.2f}" in lines[2]
    k = out["kick"]
    assert lines[3] == (
        f"kick (robot 2): {k['distance']:g} m at {_signed_degrees(k['angle']):+.0f} deg to "
        f"({k['target'][0]:+.2f}, {k['target'][1]:+.2f}), Q {k['q']:+.3f} (a goal)"
    )
    o = out["opponent_kick"]
    assert f"at {_signed_degrees(o['angle']):+.0f} deg" in lines[4]
    assert f"Q {o['q']:+.3f}" in lines[4]
    pos = out["positioning"]["3"]
    assert lines[6].startswith(
        f"  robot 3: {pos['mode']} at ({pos['target'][0]:+.2f}, {pos['target'][1]:+.2f})"
    )
    assert f"Q {pos['q']:+.3f}" in lines[6]
    assert len(lines) == 7
    assert all(len(line) <= 120 for line in lines)  # readable: no JSON dump


def test_penalised_robots_and_no_positioning_robot() -> None:
    obj = json.loads(EXAMPLE.read_text())
    obj["own"][2]["penalised"] = True
    text = summary(decide(parse_situation(obj)))
    assert "roles: goalie 1, kicker 2, penalised 3" in text
    assert "positioning: no robot positions" in text


def test_the_command_prints_the_summary_and_not_json() -> None:
    r = run_cli("decide", str(EXAMPLE), "--summary")
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[1] == "roles: goalie 1, kicker 2, positioning 3"
    assert "{" not in r.stdout
    bad = run_cli("decide", "-", "--summary", stdin='{"ball": [0, 0]}')
    assert bad.returncode == 2
    assert bad.stderr.startswith("soccermdp decide: error: ")
