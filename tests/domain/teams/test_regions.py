"""Voronoi and dominant-region positioning: the target lies in the robot's own cell / region."""

from __future__ import annotations

import math

import numpy as np
import pytest

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BodySpec
from soccermdp.domain.teams.dominant import arrival_times, make_dominant, receiving_point
from soccermdp.domain.teams.voronoi import attraction_point, make_voronoi
from tests.domain.skills.kinematic import perception

PRESET = PRESETS["spl2009"]
F = PRESET.field
SPEC = BodySpec()


def _world(seed: int) -> tuple[np.ndarray, Point]:
    rng = np.random.default_rng(seed)
    poses = np.column_stack((
        rng.uniform(-F.half_length, F.half_length, 6),
        rng.uniform(-F.half_width, F.half_width, 6),
        rng.uniform(-math.pi, math.pi, 6),
    ))
    ball = Point(float(rng.uniform(-2.5, 2.5)), float(rng.uniform(-1.5, 1.5)))
    return poses, ball


@pytest.mark.parametrize("seed", range(25))
@pytest.mark.parametrize("attack", [True, False])
def test_voronoi_target_is_in_the_robots_own_cell(seed: int, attack: bool) -> None:
    poses, ball = _world(seed)
    t = attraction_point(F, poses[:, :2], 0, ball, attack)
    d = np.hypot(poses[:, 0] - t.x, poses[:, 1] - t.y)
    assert int(np.argmin(d)) == 0
    assert abs(t.x) <= F.half_length
    assert abs(t.y) <= F.half_width


def test_voronoi_leans_forward_in_attack_and_back_in_defence() -> None:
    gens = np.array([[0.0, 0.5], [-2.0, 0.0], [2.0, 0.0], [0.0, -1.5]])
    ball = Point(0.0, 0.0)
    forward = attraction_point(F, gens, 0, ball, True)
    back = attraction_point(F, gens, 0, ball, False)
    assert forward.x > back.x


@pytest.mark.parametrize("seed", range(25))
@pytest.mark.parametrize("attack", [True, False])
def test_dominant_target_is_in_the_robots_own_region(seed: int, attack: bool) -> None:
    poses, ball = _world(seed)
    opp = np.array([False, False, False, True, True, True])
    t = receiving_point(F, poses, opp, 0, ball, attack, SPEC, 3.0)
    times = arrival_times(np.array([[t.x, t.y]]), poses, SPEC)[:, 0]
    assert times[0] <= times[1:].min()


def test_arrival_time_knows_heading() -> None:
    z = np.array([[1.0, 0.0]])
    facing = arrival_times(z, np.array([[0.0, 0.0, 0.0]]), SPEC)[0, 0]
    away = arrival_times(z, np.array([[0.0, 0.0, math.pi]]), SPEC)[0, 0]
    assert facing == pytest.approx(1.0 / SPEC.max_forward)
    assert away > facing
    # two robots equally far: the one facing the point owns it
    two = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    t = arrival_times(z, two, SPEC)[:, 0]
    assert t[0] < t[1]


def test_dominant_attacker_gets_open_for_a_pass() -> None:
    me, ball = Pose(0.5, 1.2, 0.0), Point(0.0, -0.5)
    opp = [(1, Pose(2.7, 0.0, math.pi)), (2, Pose(0.8, -0.8, math.pi)), (3, Pose(1.8, 1.0, math.pi))]
    mates = [(1, Pose(-2.7, 0.0)), (2, Pose(-0.3, -0.6))]  # 2 is at the ball: it kicks
    _, ann = make_dominant(3, PRESET, np.random.default_rng(0)).think(
        perception(me, ball, mates, opp, number=3)
    )
    assert ann.role == "P"
    assert ann.mode == "attack"
    assert ann.positioning_target is not None
    t = ann.positioning_target
    assert 0.8 <= t.distance_to(ball) <= 3.0  # a real pass, within one kick


def test_voronoi_and_dominant_kick_like_the_chaser() -> None:
    ball = Point(1.0, 0.5)
    me = Pose(0.6, 0.5, 0.0)
    for make in (make_voronoi, make_dominant):
        _, ann = make(2, PRESET, np.random.default_rng(0)).think(perception(me, ball, [(3, Pose(-1, 1))]))
        assert ann.role == "K"
        assert ann.chosen_kick is not None
        # aimed at the goal centre with the strongest kick
        t = ann.chosen_kick.target
        assert t.distance_to(ball) == pytest.approx(3.0)
        assert math.atan2(t.y - ball.y, t.x - ball.x) == pytest.approx(math.atan2(-0.5, 2.0))
