"""Prioritised kick selection: shoot when the goal is open, pass when blocked, clear as last resort."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.teams.passing import path_free
from soccermdp.domain.teams.priority import Objective, choose_kick, formation_target, make_priority
from tests.domain.skills.kinematic import perception

PRESET = PRESETS["spl2009"]
F, D = PRESET.field, PRESET.decision


def _xy(*pts: tuple[float, float]) -> np.ndarray:
    return np.array(pts, dtype=np.float64).reshape(-1, 2)


def test_path_model_blocks_only_near_the_path() -> None:
    ends = _xy((3.0, 0.0))
    assert path_free(0.0, 0.0, ends, _xy((1.5, 0.0)))[0] < 0.01  # standing on the line
    assert path_free(0.0, 0.0, ends, _xy((1.5, 1.5)))[0] > 0.99  # far off it
    assert path_free(0.0, 0.0, ends, _xy((-1.0, 0.0)))[0] > 0.99  # behind the kicker
    assert path_free(0.0, 0.0, ends, _xy())[0] == 1.0


def test_shoots_when_the_goal_is_open() -> None:
    ball = Point(1.8, 0.0)
    c = choose_kick(F, D, ball, _xy((0.5, 1.0)), _xy((2.7, 0.6), (0.0, -1.0)))
    assert c.objective is Objective.SHOOT
    # the roll crosses the goal mouth, away from the goalie at y = 0.6
    t = (F.half_length - ball.x) / math.cos(c.angle)
    y = ball.y + t * math.sin(c.angle)
    assert abs(y) <= 0.5 * F.goal_width
    assert y < 0.6
    assert c.distance >= t


def test_passes_when_the_shot_is_blocked_and_a_teammate_is_free() -> None:
    ball = Point(0.5, -0.5)
    mate = (1.5, 1.2)
    wall = _xy((1.2, -0.5), (1.2, -0.2), (1.3, 0.15), (2.6, 0.0))  # every shot line covered
    c = choose_kick(F, D, ball, _xy(mate), wall)
    assert c.probabilities[0].max() <= 0.5  # no feasible shot...
    assert c.objective is Objective.PASS  # ...so the next priority
    assert c.target.distance_to(Point(*mate)) <= 0.5


def test_clears_when_nothing_else_is_feasible() -> None:
    ball = Point(-2.4, 0.0)
    # opponents crowd the ball's front, no teammate to pass to
    opps = _xy((-1.9, 0.0), (-2.0, 0.6), (-2.0, -0.6))
    c = choose_kick(F, D, ball, _xy(), opps)
    assert c.objective in (Objective.SELF_PASS, Objective.CLEAR)
    assert c.target.distance_to(Point(-F.half_length, 0.0)) > ball.distance_to(Point(-F.half_length, 0.0))
    assert c.probabilities[3, c.index] > 0.0


def test_brain_kicker_annotates_its_objective_and_others_keep_formation() -> None:
    own = {1: Pose(-2.7, 0.0), 2: Pose(1.5, 0.0), 3: Pose(-1.0, 1.0)}
    opp = [(1, Pose(2.7, 0.6, math.pi)), (2, Pose(0.0, -1.0, 0.0))]
    ball = Point(1.8, 0.0)
    views = {
        n: perception(p, ball, [(m, q) for m, q in own.items() if m != n], opp, number=n)
        for n, p in own.items()
    }
    _, k = make_priority(2, PRESET, np.random.default_rng(0)).think(views[2])
    assert k.role == "K"
    assert k.mode == "shoot"
    assert len(k.kicks) == 96
    _, p = make_priority(3, PRESET, np.random.default_rng(0)).think(views[3])
    assert p.role == "P"
    assert p.positioning_target == formation_target(F, ball, 0)


@settings(max_examples=200, deadline=None)
@given(
    st.sampled_from(["spl2009", "spl2020", "spl2023"]),
    st.floats(-1.0, 1.0),
    st.floats(-1.0, 1.0),
)
def test_formation_slots_never_share_a_spot(preset: str, fx: float, fy: float) -> None:
    """Regression (session 7): at 7 v 7 five robots take slots 0-4 and slot 4 repeated slot 0's
    spot, so two robots stood on each other.  Every slot a preset's team can fill is apart."""
    p = PRESETS[preset]
    field = p.field
    ball = Point(fx * field.half_length, fy * field.half_width)
    n = p.robots_per_team - 2  # the positioning robots: all but the goalie and the kicker
    spots = [formation_target(field, ball, k) for k in range(max(n, 1))]
    for i in range(len(spots)):
        assert abs(spots[i].x) <= field.half_length
        assert abs(spots[i].y) <= field.half_width
        for j in range(i):
            assert spots[i].distance_to(spots[j]) >= 0.3, (i, j, spots[i], spots[j])
