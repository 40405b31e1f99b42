"""Game flow in real matches: scripted situations through the engine, checked from the log."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.match import LocalBrains, MatchConfig, run_match
from soccermdp.domain.sim.noise import PERFECT
from soccermdp.domain.sim.scenario import initial_state
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import SimState
from soccermdp.domain.sim.types import Brain, RobotKey
from soccermdp.infra.matchlog import LogWriter, MatchLog, read_log
from tests.domain.sim.brains import STANDOFF, Chaser, Kicker, Stander
from tests.domain.sim.conftest import make_state


def play(
    spec: SimSpec,
    start: SimState,
    brain: Callable[[RobotKey], Brain],
    duration: float,
    tmp_path: Path,
) -> MatchLog:
    config = MatchConfig(spec, PERFECT, duration, seed=5)
    path = tmp_path / "m.jsonl.gz"
    brains = LocalBrains({r.key: brain(r.key) for r in start.robots})
    run_match(config, start, brains, [LogWriter(path)])
    log = read_log(path)
    assert log.complete
    return log


def kinds(log: MatchLog) -> list[str]:
    return [e["kind"] if e["kind"] != "phase" else "phase:" + e["detail"] for e in log.events]


def frame_at(log: MatchLog, t: float) -> dict[str, Any]:
    """The first frame at or after ``t``."""
    return next(f for f in log.frames if f["t"] >= t - 1e-9)


def test_kickoff_flow_from_the_start(spec: SimSpec, tmp_path: Path) -> None:
    """INITIAL -> READY (robots walk to kick-off poses) -> SET -> PLAYING, kick-off HOME."""
    start = initial_state(spec, 20.0)
    log = play(spec, start, lambda k: Chaser(), 20.0, tmp_path)
    ks = kinds(log)
    assert ks[:4] == ["phase:ready", "kickoff", "phase:set", "phase:playing"]
    assert log.events[1]["side"] == "home"
    assert "placed" not in ks  # every robot walked to a legal pose in time
    t_set = log.events[2]["t"]
    assert t_set < 1.0 + spec.referee.ready_duration  # READY ended early: all arrived
    f = frame_at(log, t_set)
    assert f["phase"] == "set"
    assert f["ball"][:2] == [0.0, 0.0]
    for (side, _num), (x, y, *_rest) in zip(log.header["robots"], f["robots"], strict=True):  # type: ignore[index]
        own_x = x if side == "home" else -x
        assert own_x <= 0.0
        if side == "away":
            assert math.hypot(x, y) >= spec.field.centre_circle_radius
    # the kick-off: the home striker touches the ball first
    kicks = [e for e in log.events if e["kind"] == "kick"]
    assert kicks
    assert kicks[0]["side"] == "home"


def test_robots_not_in_a_legal_pose_are_placed_at_set(spec: SimSpec, tmp_path: Path) -> None:
    start = make_state(
        spec,
        {
            "phase": "ready",
            "kickoff": "away",
            "ball": [0.0, 0.0],
            "home": [{"number": 1, "pose": [1.0, 0.5, 0.0]}],  # in the opponents' half
            "away": [{"number": 1, "pose": [0.0, 0.3, 0.0]}],  # kicking team may be in the circle
        },
        20.0,
    )
    log = play(spec, start, lambda k: Stander(), 20.0, tmp_path)
    placed = [e for e in log.events if e["kind"] == "placed"]
    assert [(e["side"], e["number"]) for e in placed] == [("home", 1)]
    p = rules.kickoff_poses(spec, kicking=False)[0]
    assert (placed[0]["x"], placed[0]["y"]) == pytest.approx((p.x, p.y))


def test_goal_gives_kickoff_to_the_team_that_conceded(spec: SimSpec, tmp_path: Path) -> None:
    start = make_state(
        spec,
        {"ball": [1.8, 0.0], "home": [{"number": 2, "pose": [1.8 - STANDOFF, 0.0, 0.0]}], "away": []},
        60.0,
    )
    log = play(spec, start, lambda k: Chaser(distance=3.0), 60.0, tmp_path)
    goals = [e for e in log.events if e["kind"] == "goal"]
    assert goals[0]["side"] == "home"
    i = log.events.index(goals[0])
    after = [(e["kind"], e.get("detail"), e.get("side")) for e in log.events[i + 1 : i + 3]]
    assert after == [("phase", "ready", None), ("kickoff", None, "away")]
    f = frame_at(log, goals[0]["t"] + 0.5)
    assert f["score"] == [1, 0]
    assert f["phase"] in ("ready", "set")
    assert log.end is not None
    assert log.end["score"][0] >= 1


def test_away_attacks_negative_x_and_scores_there(spec: SimSpec, tmp_path: Path) -> None:
    """The away team's brain works in its own frame (attacking +x); the engine mirrors."""
    start = make_state(
        spec,
        {"ball": [-1.8, 0.3], "away": [{"number": 2, "pose": [-1.8 + STANDOFF, 0.3, math.pi]}], "home": []},
        60.0,
    )
    log = play(spec, start, lambda k: Chaser(distance=3.0), 60.0, tmp_path)
    goal = next(e for e in log.events if e["kind"] == "goal")
    assert goal["side"] == "away"
    assert goal["x"] < -spec.field.half_length


def test_ball_out_over_the_side_line_is_placed_against_the_kicker(spec: SimSpec, tmp_path: Path) -> None:
    """Home (attacking +x) kicks out over the side line at x ~ 0.5.

    The ball goes back on the throw-in line, 1 m towards home's goal.
    """
    start = make_state(
        spec,
        {"ball": [0.5, 1.2 + STANDOFF], "home": [{"number": 2, "pose": [0.5, 1.2, math.pi / 2]}], "away": []},
        60.0,
    )
    log = play(spec, start, lambda k: Kicker(3.0), 8.0, tmp_path)
    out = next(e for e in log.events if e["kind"] == "ball_out")
    hw, m = spec.field.half_width, spec.referee.throw_in_margin
    assert out["side"] == "away"  # the team that gets the ball
    assert out["x"] == pytest.approx(0.5 - spec.referee.out_penalty, abs=0.01)
    assert out["y"] == pytest.approx(hw - m)
    f = frame_at(log, out["t"] + 0.05)
    assert f["ball"][:2] == [pytest.approx(out["x"]), pytest.approx(out["y"])]


def test_ball_out_over_the_goal_line_by_the_defender_goes_to_the_corner(
    spec: SimSpec, tmp_path: Path
) -> None:
    """Away defends +x in the first half; it clears over its own goal line wide of the post."""
    start = make_state(
        spec,
        {"ball": [2.4 + STANDOFF, 1.2], "away": [{"number": 2, "pose": [2.4, 1.2, 0.0]}], "home": []},
        60.0,
    )
    log = play(spec, start, lambda k: Kicker(3.0), 8.0, tmp_path)
    out = next(e for e in log.events if e["kind"] == "ball_out")
    hl, hw, m = spec.field.half_length, spec.field.half_width, spec.referee.throw_in_margin
    assert out["side"] == "home"
    # 1 m towards the away goal (+x) is beyond the line: clamped to the throw-in corner
    assert (out["x"], out["y"]) == pytest.approx((hl - m, hw - m))


def test_half_time_switches_ends_and_the_kickoff(spec: SimSpec, tmp_path: Path) -> None:
    start = initial_state(spec, 20.0)
    log = play(spec, start, lambda k: Stander(), 20.0, tmp_path)
    ks = kinds(log)
    assert ks.count("half_time") == 1
    assert ks[-2:] == ["phase:finished", "finished"]
    i = ks.index("half_time")
    assert ks[i + 1 : i + 3] == ["phase:ready", "kickoff"]
    assert log.events[i + 2]["side"] == "away"  # home kicked off the first half
    plays = [e["t"] for e in log.events if e.get("detail") == "playing"]
    assert len(plays) == 2
    ht = log.events[i]["t"]
    assert ht - plays[0] == pytest.approx(10.0, abs=0.011)  # 10 s of playing time
    assert log.events[-1]["t"] - plays[1] == pytest.approx(10.0, abs=0.011)
    # after half time the home robots stand in the +x half (their own half now)
    f = frame_at(log, ht + 0.5)
    assert f["half"] == 2
    for (side, _num), r in zip(log.header["robots"], f["robots"], strict=True):  # type: ignore[index]
        assert (r[0] > 0.0) == (side == "home")


def test_stuck_ball_is_moved_to_the_nearest_free_neutral_point(spec: SimSpec, tmp_path: Path) -> None:
    start = make_state(
        spec,
        {
            "ball": [2.0, 1.3],
            "home": [{"number": 1, "pose": [1.5, 1.0, 0.0]}],  # on the nearest neutral point
            "away": [{"number": 1, "pose": [2.7, 0.0, math.pi]}],
        },
        60.0,
    )
    log = play(spec, start, lambda k: Stander(), 50.0, tmp_path)
    stuck = [e for e in log.events if e["kind"] == "stuck_ball"]
    assert stuck, kinds(log)
    assert stuck[0]["t"] == pytest.approx(spec.referee.stuck_time, abs=0.011)
    assert (stuck[0]["x"], stuck[0]["y"]) == pytest.approx((1.5, -1.0))
    assert len(stuck) == 2  # and again 20 s later


def test_ready_ends_once_everybody_stands_still_in_a_legal_pose(spec: SimSpec, tmp_path: Path) -> None:
    start = make_state(
        spec,
        {
            "phase": "ready",
            "ball": [0.0, 0.0],
            "home": [{"number": 1, "pose": [-2.0, 0.5, 0.0]}],
            "away": [{"number": 1, "pose": [1.5, -0.5, math.pi]}],
        },
        20.0,
    )
    log = play(spec, start, lambda k: Stander(), 20.0, tmp_path)
    assert kinds(log)[:2] == ["phase:set", "phase:playing"]
    assert log.events[0]["t"] == pytest.approx(spec.referee.ready_settle, abs=0.011)
    assert not any(e["kind"] == "placed" for e in log.events)
    # on the side line (INITIAL poses) nobody is "in position": READY runs its full time
    log = play(spec, initial_state(spec, 20.0), lambda k: Stander(), 20.0, tmp_path)
    assert log.events[2]["detail"] == "set"
    assert log.events[2]["t"] == pytest.approx(1.0 + spec.referee.ready_duration, abs=0.011)
