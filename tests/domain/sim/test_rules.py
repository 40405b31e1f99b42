"""The referee's rules as pure functions, and scenario checking."""

from __future__ import annotations

import math

import pytest

from soccermdp.domain.sim import referee as rules
from soccermdp.domain.sim.scenario import parse_scenario, scenario_state
from soccermdp.domain.sim.spec import SimSpec
from soccermdp.errors import InputError


def test_ball_zone_needs_the_whole_ball_over_the_line(spec: SimSpec) -> None:
    r, hl, hw = spec.ball.radius, spec.field.half_length, spec.field.half_width
    assert rules.ball_zone(spec, hl + r * 0.9, 0.0) == rules.IN_PLAY
    assert rules.ball_zone(spec, hl + r * 1.1, 0.0) == rules.GOAL_POSITIVE
    assert rules.ball_zone(spec, -hl - r * 1.1, 0.3) == rules.GOAL_NEGATIVE
    assert rules.ball_zone(spec, hl + r * 1.1, 0.8) == rules.OUT  # wide of the post
    assert rules.ball_zone(spec, 0.0, hw + r * 1.1) == rules.OUT
    assert rules.ball_zone(spec, 0.0, -hw - r * 0.9) == rules.IN_PLAY


@pytest.mark.parametrize("kicking", [True, False])
def test_standard_kickoff_poses_are_legal_and_distinct(spec: SimSpec, kicking: bool) -> None:
    for n in (1, 3, 5, 7, 11):
        s = SimSpec(spec.field, spec.kicks, n)
        poses = rules.kickoff_poses(s, kicking)
        assert len(poses) == n
        assert all(rules.legal_kickoff_pose(s, p, kicking) for p in poses)
        for i, a in enumerate(poses):
            for b in poses[i + 1 :]:
                assert math.hypot(a.x - b.x, a.y - b.y) > 2 * s.body.radius


def test_kickoff_striker_has_the_ball_in_its_kick_zone(spec: SimSpec) -> None:
    p = rules.kickoff_poses(spec, kicking=True)[1]
    bx = -p.x  # ball on the centre spot, robot facing +x
    assert spec.body.kick_zone_x[0] <= bx <= spec.body.kick_zone_x[1]
    assert p.y == 0.0


def test_defenders_may_not_stand_in_the_centre_circle(spec: SimSpec) -> None:
    from soccermdp.domain.frame import Pose

    assert rules.legal_kickoff_pose(spec, Pose(-0.3, 0.0), kicking=True)
    assert not rules.legal_kickoff_pose(spec, Pose(-0.3, 0.0), kicking=False)
    assert not rules.legal_kickoff_pose(spec, Pose(0.5, 1.5), kicking=True)  # opponents' half


def test_out_placement(spec: SimSpec) -> None:
    hl, hw, m = spec.field.half_length, spec.field.half_width, spec.referee.throw_in_margin
    assert rules.out_placement(spec, 0.5, 2.1, +1.0) == pytest.approx((-0.5, hw - m))
    assert rules.out_placement(spec, 0.5, -2.1, -1.0) == pytest.approx((1.5, -(hw - m)))
    assert rules.out_placement(spec, 0.5, 2.1, 0.0) == pytest.approx((0.5, hw - m))
    # over the goal line by the attacker: 1 m back from the line
    assert rules.out_placement(spec, 3.1, -1.0, +1.0) == pytest.approx((hl - 1.0, -(hw - m)))
    # by the defender: clamped into the corner
    assert rules.out_placement(spec, 3.1, 1.0, -1.0) == pytest.approx((hl - m, hw - m))


def test_stuck_placement_skips_occupied_points(spec: SimSpec) -> None:
    assert rules.stuck_placement(spec, 2.0, 1.3, []) == (1.5, 1.0)
    assert rules.stuck_placement(spec, 2.0, 1.3, [(1.5, 1.0)]) == (1.5, -1.0)
    assert rules.stuck_placement(spec, 0.5, 0.1, []) == (0.0, 0.0)
    # never where the ball is stuck already
    assert rules.stuck_placement(spec, 0.1, 0.1, []) == (1.5, 1.0)


@pytest.mark.parametrize(
    ("obj", "key"),
    [
        ({}, "ball"),
        ({"ball": [4.0, 0.0]}, "ball"),
        ({"ball": [0, 0], "home": [{"number": 1, "pose": [0.0, 5.0]}]}, "home[number 1].pose"),
        (
            {"ball": [0, 0], "home": [{"number": 1, "pose": [0, 1]}, {"number": 1, "pose": [0, -1]}]},
            "home[number 1]",
        ),
        (
            {
                "ball": [0, 0],
                "home": [{"number": 2, "pose": [0.5, 0]}],
                "away": [{"number": 1, "pose": [0.6, 0]}],
            },
            "away[number 1].pose",
        ),
        ({"ball": [0, 0], "phase": "halftime"}, "phase"),
        ({"ball": [0, 0], "bal": 1}, "bal"),
        ({"ball": [0, "x"]}, "ball[1]"),
        ({"ball": [0, 0], "home": [{"number": 1}]}, "home[0]"),
        ({"ball": [0, 0], "half": 3}, "half"),
    ],
)
def test_bad_scenarios_name_the_key(spec: SimSpec, obj: dict[str, object], key: str) -> None:
    with pytest.raises(InputError) as err:
        scenario_state(spec, parse_scenario(obj), 600.0)
    assert err.value.key == key


def test_the_referee_reads_the_kick_outcome_codes() -> None:
    """One set of codes: the referee's zones are the kicking decision's outcomes (world frame)."""
    from soccermdp.domain.kicking import Outcome as KickingOutcome
    from soccermdp.domain.outcome import Outcome

    assert KickingOutcome is Outcome
    assert (rules.IN_PLAY, rules.GOAL_POSITIVE, rules.GOAL_NEGATIVE, rules.OUT) == (
        Outcome.FIELD, Outcome.GOAL_FOR, Outcome.GOAL_AGAINST, Outcome.OUT
    )
    assert list(Outcome) == [Outcome.FIELD, Outcome.GOAL_FOR, Outcome.GOAL_AGAINST, Outcome.OUT]
