"""The chaser: every field player goes for the ball and shoots at the goal centre."""

from __future__ import annotations

import math

import numpy as np

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import BodySpec
from soccermdp.domain.skills.kick import kick_pose
from soccermdp.domain.skills.motion import to_world
from soccermdp.domain.teams.chaser import make_chaser
from tests.domain.skills.kinematic import perception

PRESET = PRESETS["spl2009"]
SPEC = BodySpec()


def test_every_field_player_goes_for_the_ball() -> None:
    ball = Point(0.0, 0.0)
    own = {1: Pose(-2.7, 0.0), 2: Pose(-1.0, 1.0), 3: Pose(-1.0, -1.5)}
    for n in (2, 3):
        mates = [(m, p) for m, p in own.items() if m != n]
        brain = make_chaser(n, PRESET, np.random.default_rng(0))
        cmd, ann = brain.think(perception(own[n], ball, mates, number=n))
        assert ann.role == "K"
        wx, wy = to_world(own[n], cmd.vx, cmd.vy)
        assert wx * (ball.x - own[n].x) + wy * (ball.y - own[n].y) > 0.0


def test_shoots_at_the_goal_centre_with_the_strongest_kick() -> None:
    ball = Point(1.0, -1.0)
    direction = math.atan2(1.0, 2.0)
    me = kick_pose(SPEC, ball, direction)
    cmd, _ = make_chaser(2, PRESET, np.random.default_rng(0)).think(perception(me, ball))
    assert cmd.kick is not None
    assert cmd.kick.distance == 3.0
    # turned away from the goal centre: no kick
    cmd, _ = make_chaser(2, PRESET, np.random.default_rng(0)).think(perception(Pose(me.x, me.y, 0.0), ball))
    assert cmd.kick is None
