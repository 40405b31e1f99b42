"""Each robot's perception: its own team frame, noise, latency, missed detections."""

from __future__ import annotations

import math

import numpy as np
import pytest

from soccermdp.domain.frame import wrap_angle
from soccermdp.domain.sim.noise import REALISTIC, PerceptionNoise
from soccermdp.domain.sim.perception import BallMemory, Perceiver
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.domain.sim.state import BallState, SimState
from soccermdp.domain.sim.types import GamePhase, RobotKey, Side
from tests.domain.sim.conftest import make_state

HOME2, AWAY2 = RobotKey(Side.HOME, 2), RobotKey(Side.AWAY, 2)


def situation(spec: SimSpec, half: int = 1) -> SimState:
    return make_state(
        spec,
        {
            "half": half,
            "score": [2, 1],
            "ball": [1.0, 0.5],
            "home": [{"number": 1, "pose": [-2.7, 0.0, 0.0]}, {"number": 2, "pose": [0.5, -0.4, 0.3]}],
            "away": [{"number": 1, "pose": [2.7, 0.1, math.pi]}, {"number": 2, "pose": [1.5, 1.0, -2.0]}],
        },
    )


def test_perfect_perception_is_the_truth_in_the_own_frame(spec: SimSpec) -> None:
    s = situation(spec)
    per = Perceiver(spec, PerceptionNoise())
    p, _ = per.perceive([s], HOME2, np.random.default_rng(0), BallMemory())
    assert (p.me.pose.x, p.me.pose.y, p.me.pose.theta) == pytest.approx((0.5, -0.4, 0.3))
    assert p.ball is not None
    assert (p.ball.x, p.ball.y) == (1.0, 0.5)
    assert [t.number for t in p.teammates] == [1]
    assert p.teammates[0].goalie
    assert [o.number for o in p.opponents] == [1, 2]
    assert (p.score_ours, p.score_theirs) == (2, 1)
    q, _ = per.perceive([s], AWAY2, np.random.default_rng(0), BallMemory())
    # away attacks -x in the world: everything mirrored
    assert (q.me.pose.x, q.me.pose.y) == (-1.5, -1.0)
    assert q.me.pose.theta == pytest.approx(wrap_angle(-2.0 + math.pi))
    assert q.ball is not None
    assert (q.ball.x, q.ball.y) == (-1.0, -0.5)
    assert (q.score_ours, q.score_theirs) == (1, 2)
    assert q.phase is GamePhase.PLAYING
    assert q.ready_pose is None


def test_second_half_mirrors_the_home_team(spec: SimSpec) -> None:
    s = situation(spec, half=2)
    p, _ = Perceiver(spec, PerceptionNoise()).perceive([s], HOME2, np.random.default_rng(0), BallMemory())
    assert (p.me.pose.x, p.me.pose.y) == (-0.5, 0.4)
    assert p.half == 2


def test_latency_shows_the_past(spec: SimSpec) -> None:
    s0 = situation(spec)
    s1 = SimState(10, 0.1, s0.game, BallState(1.2, 0.5, 2.0, 0.0), s0.robots)
    s2 = SimState(20, 0.2, s0.game, BallState(1.4, 0.5, 2.0, 0.0), s0.robots)
    per = Perceiver(spec, PerceptionNoise(latency=0.05))
    p, _ = per.perceive([s0, s1, s2], HOME2, np.random.default_rng(0), BallMemory())
    assert p.ball is not None
    assert p.ball.x == pytest.approx(1.3)
    assert p.time == 0.2


def test_realistic_noise_scatter_and_missed_balls(spec: SimSpec) -> None:
    s = situation(spec)
    per = Perceiver(spec, REALISTIC.perception)
    rng = np.random.default_rng(42)
    xs, missed = [], 0
    mem = BallMemory()
    for _ in range(2000):
        p, mem = per.perceive([s], HOME2, rng, mem)
        xs.append(p.me.pose.x)
        missed += p.ball is None
    sd = float(np.std(xs))
    assert sd == pytest.approx(REALISTIC.perception.own_xy, rel=0.1)
    assert float(np.mean(xs)) == pytest.approx(0.5, abs=0.01)
    d = math.hypot(1.0 - 0.5, 0.5 + 0.4)
    p_miss = REALISTIC.perception.miss + REALISTIC.perception.miss_per_m * d
    assert missed / 2000 == pytest.approx(p_miss, abs=0.03)


def test_ready_pose_in_ready_for_each_team(spec: SimSpec) -> None:
    s = make_state(spec, {"phase": "ready", "kickoff": "away", "ball": [0, 0]})
    per = Perceiver(spec, PerceptionNoise())
    p, _ = per.perceive([s], HOME2, np.random.default_rng(0), BallMemory())
    q, _ = per.perceive([s], AWAY2, np.random.default_rng(0), BallMemory())
    assert p.ready_pose is not None
    assert q.ready_pose is not None
    assert p.their_kickoff
    assert not p.our_kickoff
    assert q.our_kickoff
    assert not q.their_kickoff
    assert q.ready_pose.x > p.ready_pose.x  # the kicking striker stands nearer the ball
    # the away robot stands at its ready pose: it perceives itself there
    assert (q.me.pose.x, q.me.pose.y) == pytest.approx((q.ready_pose.x, q.ready_pose.y))
