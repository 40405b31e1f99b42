"""Hand-built scenes for the pool teams' tests: every robot of one team thinking on one picture.

Each robot gets its own fresh brain (the registry's factory, rng seeded 0) and a perception in
which the others of its team are team-mates, so a test reads the roles and targets the team
would take in that instant.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.types import Annotation, RobotCommand
from soccermdp.domain.teams.registry import get_team
from tests.domain.skills.kinematic import perception

#: Seven robots of ours (goalie 1) spread over spl2023's field, for 3/5/7 a side (numbers <= k).
OWN7 = {
    1: Pose(-4.2, 0.0),
    2: Pose(0.3, 0.2),
    3: Pose(-2.6, 1.0),
    4: Pose(-0.8, 0.1),
    5: Pose(-1.9, -1.0),
    6: Pose(1.5, -1.4),
    7: Pose(-0.5, 1.4),
}


def team_thinks(
    team: str,
    preset_name: str,
    own: dict[int, Pose],
    ball: Point | None,
    opps: Sequence[tuple[int, Pose]] = (),
    velocity: Point | None = None,
) -> dict[int, tuple[RobotCommand, Annotation]]:
    """Robot number -> (command, annotation) of every robot of ``own`` thinking once."""
    preset = PRESETS[preset_name]
    make = get_team(team).make
    out: dict[int, tuple[RobotCommand, Annotation]] = {}
    for n, pose in own.items():
        mates = [(m, p) for m, p in own.items() if m != n]
        seen = perception(pose, ball, mates, list(opps), number=n)
        if velocity is not None:
            seen = dataclasses.replace(seen, ball_velocity=velocity)
        out[n] = make(n, preset, np.random.default_rng(0)).think(seen)
    return out
