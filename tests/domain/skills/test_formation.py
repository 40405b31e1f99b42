"""READY walks to a legal kick-off pose; INITIAL, SET and FINISHED stand still."""

from __future__ import annotations

import itertools

import pytest

from soccermdp.domain.config import PRESETS
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.spec import MAX_ROBOTS
from soccermdp.domain.sim.types import STAND, BodySpec, GamePhase
from soccermdp.domain.skills.formation import kickoff_pose, set_play
from tests.domain.skills.kinematic import Body, perception

SPEC = BodySpec()


@pytest.mark.parametrize("name", sorted(PRESETS))
@pytest.mark.parametrize("ours", [True, False])
@pytest.mark.parametrize("full", [False, True])
def test_kickoff_poses_are_legal(name: str, ours: bool, full: bool) -> None:
    """The preset's team, and the largest team ``--robots`` accepts (every field holds it)."""
    field = PRESETS[name].field
    n = MAX_ROBOTS if full else PRESETS[name].robots_per_team
    poses = [kickoff_pose(k, field, ours) for k in range(1, n + 1)]
    r = field.centre_circle_radius
    for k, p in enumerate(poses, start=1):
        assert -field.half_length < p.x < 0.0  # own half
        assert abs(p.y) < field.half_width
        inside_circle = p.point.distance_to(Point(0.0, 0.0)) < r
        assert inside_circle == (ours and k == 2)  # only our kick-off taker
    for a, b in itertools.combinations(poses, 2):
        assert a.point.distance_to(b.point) > 2 * SPEC.radius + 0.2


def test_ready_walks_to_the_pose_and_other_phases_stand() -> None:
    field = PRESETS["spl2009"].field
    body = Body(SPEC, Pose(1.0, 1.5, 2.0))
    for t in range(250):
        p = perception(body.pose, Point(0, 0), number=3, phase=GamePhase.READY, time=0.1 * t)
        cmd = set_play(p, SPEC, field)
        assert cmd is not None
        body.run(cmd, Point(0, 0), 0.1 * t)
    goal = kickoff_pose(3, field, False)
    assert body.pose.point.distance_to(goal.point) < 0.05
    for phase in (GamePhase.INITIAL, GamePhase.SET, GamePhase.FINISHED):
        assert set_play(perception(Pose(1.0, 1.0, 0.0), None, phase=phase), SPEC, field) == STAND
    assert set_play(perception(Pose(1.0, 1.0, 0.0), None), SPEC, field) is None


def test_waits_outside_the_centre_circle_during_their_kickoff() -> None:
    field = PRESETS["spl2009"].field
    me = Pose(-0.4, 0.0, 0.0)  # inside the circle, facing the ball
    p = perception(me, Point(0, 0), number=2, their_kickoff=True)
    cmd = set_play(p, SPEC, field)
    assert cmd is not None
    assert cmd.vx < 0.0  # backs off to its defending pose instead of going for the ball
    assert kickoff_pose(2, field, False).point.distance_to(Point(0, 0)) > field.centre_circle_radius
    # the goalie is free to play; so is everyone once the kick-off is over
    goalie = perception(Pose(-2.7, 0.0), Point(0, 0), number=1, their_kickoff=True)
    assert set_play(goalie, SPEC, field) is None
    assert set_play(perception(me, Point(0, 0), number=2), SPEC, field) is None


@pytest.mark.parametrize(
    ("name", "radius"), [("spl2009", 0.6), ("spl2020", 0.75), ("spl2023", 0.75), ("ssl-b", 0.5)]
)
def test_the_referee_and_the_skills_read_the_presets_one_centre_circle(name: str, radius: float) -> None:
    """The rule books' circles (SPL 2009: 1.2 m across; SPL 9 x 6 m: 1.5 m; SSL: 1.0 m), and the
    referee's kick-off rule accepts the skills' defending poses (on the 9 m fields the referee
    used 0.6 m and the skills 0.75 m)."""
    from soccermdp.domain.sim import referee
    from soccermdp.domain.sim.spec import sim_spec

    p = PRESETS[name]
    assert p.field.centre_circle_radius == radius
    spec = sim_spec(p)
    for ours in (True, False):
        for k in range(1, p.robots_per_team + 1):
            assert referee.legal_kickoff_pose(spec, kickoff_pose(k, p.field, ours), ours), (k, ours)
    # just inside the circle is illegal for the defenders, just outside legal, by the same radius
    assert not referee.legal_kickoff_xy(spec, -(radius - 1e-6), 0.0, False)
    assert referee.legal_kickoff_xy(spec, -(radius + 1e-6), 0.0, False)
