"""The ablations and parameter sweeps of the mdp team."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from soccermdp.domain.decision import decide
from soccermdp.domain.frame import Point
from soccermdp.domain.kicking import evaluate_kicks
from soccermdp.domain.positioning import position
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.domain.teams.mdp import COMMIT_BALL, COMMIT_Q, MdpBrain, MdpVariant
from soccermdp.domain.teams.priority import formation_target
from soccermdp.domain.teams.registry import ALIGN_TIME, COMMITTED_Q, get_team
from soccermdp.errors import InputError
from tests.domain.teams.test_mdp import BALL, OPP, OWN, PRESET, _view


def _situation(opponent_term: bool) -> Situation:
    params = dataclasses.replace(PRESET.decision, opponent_term=opponent_term)
    return Situation(
        PRESET.field, params, BALL,
        tuple(RobotState(n, p, goalie=n == 1) for n, p in sorted(OWN.items())),
        tuple(RobotState(n, p, goalie=n == 1) for n, p in OPP),
        PRESET.robot_speed,
    )  # fmt: skip


def test_without_the_opponents_term_eq19_only_weighs_our_kick() -> None:
    s = _situation(False)
    d = decide(s)
    choice = d.positioning[3]
    # the same choice as eq. 19 with p_now forced to 1: Q(m) = EVm(x_max)
    others = np.array([[p.x, p.y] for n, p in sorted(OWN.items()) if n != 3])
    ev = evaluate_kicks(s.field, s.params, d.value, s.ball, s.own_xy, s.opp_xy)
    forced = position(s.field, d.value, ev, OWN[3].point, choice.reach, 1.0, others, s.opp_xy)
    assert choice.target == forced.target
    assert choice.q == forced.q
    full = decide(_situation(True)).positioning[3]
    assert full.reach == choice.reach  # only the weighting differs


def test_mdp_noopp_brain_goes_where_the_core_without_the_term_says() -> None:
    target = decide(_situation(False)).positioning[3].target
    _, ann = get_team("mdp-noopp").make(3, PRESET, np.random.default_rng(0)).think(_view(OWN, 3, BALL))
    assert ann.positioning_target == target


def test_mdp_formation_positions_like_the_priority_formation() -> None:
    _, ann = get_team("mdp-formation").make(3, PRESET, np.random.default_rng(0)).think(_view(OWN, 3, BALL))
    assert ann.role == "P"
    assert ann.mode == "formation"
    assert ann.positioning_target == formation_target(PRESET.field, BALL, 0)


def test_mdp_chaserkick_shoots_at_the_goal_centre() -> None:
    _, ann = get_team("mdp-chaserkick").make(2, PRESET, np.random.default_rng(0)).think(_view(OWN, 2, BALL))
    assert ann.role == "K"
    assert ann.chosen_kick is not None
    t = ann.chosen_kick.target
    heading = math.atan2(t.y - BALL.y, t.x - BALL.x)
    assert heading == pytest.approx(math.atan2(0.0 - BALL.y, PRESET.field.half_length - BALL.x))
    assert math.hypot(t.x - BALL.x, t.y - BALL.y) == pytest.approx(max(PRESET.decision.kicks))


def test_sweep_variant_decides_with_its_parameters() -> None:
    brain = get_team("mdp@gamma=0.8,cell=0.25").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(brain, MdpBrain)
    assert brain.preset.decision.gamma == 0.8
    assert brain.preset.decision.cell == 0.25
    assert brain.preset.field == PRESET.field  # the world stays the preset's
    brain.think(_view(OWN, 2, BALL))
    assert brain.last_decision is not None
    assert brain.last_decision.value.grid.shape == (24, 16)


def test_mdp_aligned_decides_with_the_registered_align_time() -> None:
    brain = get_team("mdp-aligned").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(brain, MdpBrain)
    assert brain.variant == MdpVariant()
    assert brain.preset.decision == dataclasses.replace(PRESET.decision, align_time=ALIGN_TIME)
    brain.think(_view(OWN, 2, BALL))
    assert brain.last_decision is not None
    assert brain.last_decision.situation.params.align_time == ALIGN_TIME


def test_mdp_committed_is_mdp_with_the_registered_commitment() -> None:
    brain = get_team("mdp-committed").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(brain, MdpBrain)
    assert brain.variant == MdpVariant(commit_q=COMMITTED_Q)
    assert brain.preset == PRESET


@pytest.mark.parametrize("field", ["commit_q", "commit_ball"])
@pytest.mark.parametrize("value", [-0.1, math.nan, math.inf])
def test_a_bad_commitment_is_refused_by_the_variant_itself(field: str, value: float) -> None:
    with pytest.raises(InputError) as exc:
        MdpVariant(**{field: value})  # type: ignore[arg-type]
    assert exc.value.key == field


def test_commitment_keys_set_the_kicker_not_the_decision_core() -> None:
    brain = get_team("mdp@commit_q=0.1,commit_ball=0.5,gamma=0.8").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(brain, MdpBrain)
    assert (brain.variant.commit_q, brain.variant.commit_ball) == (0.1, 0.5)
    assert brain.preset.decision == dataclasses.replace(PRESET.decision, gamma=0.8)
    plain = get_team("mdp").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(plain, MdpBrain)
    assert (plain.variant.commit_q, plain.variant.commit_ball) == (COMMIT_Q, COMMIT_BALL)


@pytest.mark.parametrize(
    ("name", "key_word"),
    [
        ("mdp@gamma=2", "gamma"),
        ("mdp@gamma=x", "number"),
        ("mdp@speed=1", "key"),
        ("chaser@gamma=0.8", "mdp@"),
        ("mdp@commit_q=-0.1", "commit_q"),
        ("mdp@commit_ball=nan", "commit_ball"),
    ],
)
def test_bad_sweep_variants_are_input_errors(name: str, key_word: str) -> None:
    with pytest.raises(InputError) as exc:
        get_team(name)
    assert key_word in str(exc.value)


def test_opponent_term_changes_the_choice_somewhere() -> None:
    """The ablation is not a no-op: over random worlds the two weightings disagree sometimes."""
    rng = np.random.default_rng(4)
    differ = 0
    for _ in range(40):
        own = tuple(
            RobotState(k + 1, dataclasses.replace(OWN[1], x=float(x), y=float(y)), goalie=k == 0)
            for k, (x, y) in enumerate(rng.uniform((-2.8, -1.8), (2.8, 1.8), (3, 2)))
        )
        opp = tuple(
            RobotState(k + 1, dataclasses.replace(OPP[0][1], x=float(x), y=float(y)), goalie=k == 0)
            for k, (x, y) in enumerate(rng.uniform((-2.8, -1.8), (2.8, 1.8), (3, 2)))
        )
        ball = Point(*(float(v) for v in rng.uniform((-2.5, -1.5), (2.5, 1.5))))
        a, b = (
            decide(
                Situation(PRESET.field, dataclasses.replace(PRESET.decision, opponent_term=t), ball, own, opp)
            )
            for t in (True, False)
        )
        differ += any(a.positioning[k].target != b.positioning[k].target for k in a.positioning)
    assert differ > 0


def test_mdp_robust_decides_with_the_registered_scatter() -> None:
    from soccermdp.domain.teams.registry import ROBUST_KICK_ANGLE_SD, ROBUST_KICK_DISTANCE_SD

    brain = get_team("mdp-robust").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(brain, MdpBrain)
    assert brain.preset.decision.kick_angle_sd == ROBUST_KICK_ANGLE_SD > 0.0
    assert brain.preset.decision.kick_distance_sd == ROBUST_KICK_DISTANCE_SD > 0.0
    _, ann = brain.think(_view(OWN, 2, BALL))
    assert brain.last_decision is not None
    d = brain.last_decision
    assert ann.chosen_kick is not None
    assert ann.chosen_kick.q == float(d.kicks.q_us[d.kicks.best])
    # the scattered Q is what it decides on: it differs from the ideal one
    ideal = get_team("mdp").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(ideal, MdpBrain)
    ideal.think(_view(OWN, 2, BALL))
    assert ideal.last_decision is not None
    assert not np.array_equal(d.kicks.q_us, ideal.last_decision.kicks.q_us)


def test_mdp_blocking_decides_with_scatter_and_blocking() -> None:
    from soccermdp.domain.teams.registry import BLOCK_RADIUS, ROBUST_KICK_ANGLE_SD

    brain = get_team("mdp-blocking").make(2, PRESET, np.random.default_rng(0))
    assert isinstance(brain, MdpBrain)
    assert brain.preset.decision.block_radius == BLOCK_RADIUS > 0.0
    assert brain.preset.decision.kick_angle_sd == ROBUST_KICK_ANGLE_SD
    assert brain.preset.field == PRESET.field
