"""The mdp team acts on the decision core: its roles, its kick, its positioning targets."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from soccermdp.domain.config import PRESETS
from soccermdp.domain.decision import Decision, decide
from soccermdp.domain.frame import Point, Pose, wrap_angle
from soccermdp.domain.roles import Role
from soccermdp.domain.sim.types import BodySpec, Perception
from soccermdp.domain.situation import RobotState, Situation
from soccermdp.domain.skills.kick import kick_pose
from soccermdp.domain.skills.motion import to_world
from soccermdp.domain.teams.mdp import (
    ANTICIPATE_SPEED,
    COMMIT_Q,
    BisectorGuard,
    FormationPositioning,
    GoalCentreKick,
    MdpBrain,
    MdpVariant,
    make_mdp,
)
from tests.domain.skills.kinematic import Body, perception

PRESET = PRESETS["spl2009"]
SPEC = BodySpec()
OPP = [(1, Pose(2.7, 0.1, math.pi)), (2, Pose(1.2, -0.6, 3.0)), (3, Pose(1.6, 1.0, -3.0))]


def _view(own: dict[int, Pose], number: int, ball: Point | None) -> Perception:
    mates = [(n, p) for n, p in own.items() if n != number]
    return perception(own[number], ball, mates, OPP, number=number)


def _decide(own: dict[int, Pose], ball: Point) -> Decision:
    """The decision core on the same world, built independently of the team code."""
    s = Situation(
        PRESET.field, PRESET.decision, ball,
        tuple(RobotState(n, p, goalie=n == 1) for n, p in sorted(own.items())),
        tuple(RobotState(n, p, goalie=n == 1) for n, p in OPP),
        PRESET.robot_speed,
    )
    return decide(s)


OWN = {1: Pose(-2.7, 0.0, 0.0), 2: Pose(-0.3, 0.4, 0.0), 3: Pose(-1.3, -1.1, 0.3)}
BALL = Point(0.2, 0.1)


def test_roles_are_the_decision_cores() -> None:
    d = _decide(OWN, BALL)
    for n in OWN:
        _, ann = make_mdp(n, PRESET, np.random.default_rng(0)).think(_view(OWN, n, BALL))
        assert ann.role == d.roles.by_id[n].letter
    assert d.roles.by_id[2] is Role.KICKER
    assert d.roles.by_id[3] is Role.POSITIONING


def test_kicker_annotates_and_approaches_the_decision_cores_kick() -> None:
    d = _decide(OWN, BALL)
    best = d.kicks.best_kick
    cmd, ann = make_mdp(2, PRESET, np.random.default_rng(0)).think(_view(OWN, 2, BALL))
    assert ann.chosen_kick is not None
    assert ann.chosen_kick.target == best.target
    assert ann.chosen_kick.q == best.q
    assert len(ann.kicks) == d.kicks.q_us.shape[0]
    assert [k.q for k in ann.kicks] == d.kicks.q_us.tolist()
    assert ann.opponent_kick is not None
    assert ann.opponent_kick.target == d.kicks.opponent_kick.target
    # it walks towards the ball side of its kick pose
    goal = kick_pose(SPEC, BALL, best.angle)
    wx, wy = to_world(OWN[2], cmd.vx, cmd.vy)
    assert wx * (goal.x - OWN[2].x) + wy * (goal.y - OWN[2].y) > 0.0


def test_kicker_kicks_where_the_core_says_when_lined_up() -> None:
    # lined up for the core's shot from (2.0, 0.2): straight at goal with the longest kick
    ball = Point(2.0, 0.2)
    own = dict(OWN)
    own[2] = kick_pose(SPEC, ball, 0.0)
    best = _decide(own, ball).kicks.best_kick
    assert (best.angle, best.distance, best.q) == (0.0, 3.0, 1.0)
    cmd, ann = make_mdp(2, PRESET, np.random.default_rng(0)).think(_view(own, 2, ball))
    assert cmd.kick is not None
    assert cmd.kick.distance == best.distance
    assert ann.role == "K"


def test_kicker_walks_up_and_kicks_the_cores_kick() -> None:
    """Brain in the loop on a kinematic body: the kick taken is the core's choice."""
    brain = MdpBrain(2, PRESET, np.random.default_rng(0), SPEC)
    body = Body(SPEC, OWN[2])
    own = dict(OWN)
    t = 0.0
    for _ in range(400):
        own[2] = body.pose
        p = _view(own, 2, BALL)
        cmd, ann = brain.think(p)
        if cmd.kick is not None:
            d = _decide(own, BALL)
            ev = d.kicks
            assert ann.chosen_kick is not None
            chosen = [ann.chosen_kick.target.x, ann.chosen_kick.target.y]
            k = int(np.flatnonzero((ev.targets == chosen).all(1))[0])
            kick = ev.kick(k)
            # the kick taken: the core's best, or a committed one still within COMMIT_Q of it
            assert ev.q_us[k] >= ev.q_us[ev.best] - COMMIT_Q
            assert cmd.kick.distance == kick.distance
            assert abs(wrap_angle(body.pose.theta - kick.angle)) <= 0.1
        body.run(cmd, BALL, t)
        t += 0.1
        if body.kicks:
            break
    assert body.kicks
    assert body.refused == 0


def test_positioning_robot_heads_for_the_cores_target() -> None:
    d = _decide(OWN, BALL)
    target = d.positioning[3].target
    cmd, ann = make_mdp(3, PRESET, np.random.default_rng(0)).think(_view(OWN, 3, BALL))
    assert ann.role == "P"
    assert ann.positioning_target == target
    assert ann.mode == d.positioning[3].mode
    dx, dy = target.x - OWN[3].x, target.y - OWN[3].y
    wx, wy = to_world(OWN[3], cmd.vx, cmd.vy)
    assert (wx * dx + wy * dy) / (math.hypot(wx, wy) * math.hypot(dx, dy)) > 0.99


def test_unseen_ball_decides_from_the_last_seen_one() -> None:
    brain = make_mdp(3, PRESET, np.random.default_rng(0))
    _, seen = brain.think(_view(OWN, 3, BALL))
    _, unseen = brain.think(_view(OWN, 3, None))
    assert unseen.positioning_target == seen.positioning_target
    assert unseen.chosen_kick == seen.chosen_kick


class _AlwaysDeciding(MdpBrain):
    """The goalie as it was before the guarding shortcut: it runs the core every think."""

    def _guarding(self, perception: Perception, ball: Point) -> bool:
        return False


def test_guarding_goalie_skips_the_core_and_acts_the_same() -> None:
    rng = np.random.default_rng(4)
    guards = clears = 0
    for k in range(60):
        own = dict(OWN)
        own[1] = Pose(-2.7 + rng.uniform(0, 0.5), rng.uniform(-0.6, 0.6), rng.uniform(-1, 1))
        if k % 2:  # near the goal, sometimes off the field: clears and guards
            ball = Point(rng.uniform(-3.2, -2.0), rng.uniform(-1.5, 1.5))
        else:
            ball = Point(rng.uniform(-3.2, 3.2), rng.uniform(-2.2, 2.2))
        cmd, ann = make_mdp(1, PRESET, np.random.default_rng(0)).think(_view(own, 1, ball))
        ref_cmd, ref = _AlwaysDeciding(1, PRESET, np.random.default_rng(0), SPEC).think(_view(own, 1, ball))
        assert cmd == ref_cmd
        assert ann.mode == ref.mode
        assert ann.positioning_target == ref.positioning_target
        if ann.mode == "guard":
            assert ann.chosen_kick is None
            assert ann.value is None
            assert len(ann.kicks) == 0
            guards += 1
        else:
            assert ann == ref
            assert ann.mode == "clear"
            assert len(ann.kicks) == 96
            clears += 1
    assert guards > 0
    assert clears > 0


def test_clearing_goalie_kicks_the_cores_best_kick() -> None:
    own = dict(OWN)
    ball = Point(-2.6, 0.3)  # in the penalty area, near the goalie
    d = _decide(own, ball)
    _, ann = make_mdp(1, PRESET, np.random.default_rng(0)).think(_view(own, 1, ball))
    assert ann.role == "G"
    assert ann.mode == "clear"
    assert ann.chosen_kick is not None
    assert ann.chosen_kick.target == d.kicks.best_kick.target


def test_lone_goalie_acts_as_before() -> None:
    own = {1: OWN[1]}
    for ball in (BALL, Point(-2.6, 0.3)):
        cmd, ann = make_mdp(1, PRESET, np.random.default_rng(0)).think(_view(own, 1, ball))
        ref_cmd, ref = _AlwaysDeciding(1, PRESET, np.random.default_rng(0), SPEC).think(_view(own, 1, ball))
        assert (cmd, ann) == (ref_cmd, ref)


def _brain(variant: MdpVariant) -> MdpBrain:
    return MdpBrain(2, PRESET, np.random.default_rng(0), SPEC, variant)


def test_commitment_keeps_the_kick_through_a_jittered_world_while_q_is_close() -> None:
    """Perception noise moves the robots a little every cycle: a committed kicker keeps its kick.

    The second world is the first with the own robots shifted a few cm (as a noisy world model
    shows them); where that makes the core's best kick another one, the default commitment
    (COMMIT_Q) switches when the kept kick falls more than COMMIT_Q behind, a wide one keeps it.
    """
    rng = np.random.default_rng(4)
    ball = Point(-1.0, 0.5)  # in our half: several kicks of nearly equal value
    own = {**OWN, 2: Pose(-1.3, 0.3, 0.0)}
    switched = kept = 0
    for _ in range(60):
        jittered = {
            n: Pose(p.x + rng.normal(0, 0.1), p.y + rng.normal(0, 0.1), p.theta) for n, p in own.items()
        }
        first, second = _decide(own, ball).kicks, _decide(jittered, ball).kicks
        gap = second.q_us[second.best] - second.q_us[first.best]
        if first.best == second.best:
            continue
        for commit_q in (COMMIT_Q, 0.5):
            brain = _brain(MdpVariant(commit_q=commit_q))
            _, a = brain.think(_view(own, 2, ball))
            _, b = brain.think(_view(jittered, 2, ball))
            assert a.chosen_kick is not None
            assert b.chosen_kick is not None
            same = b.chosen_kick.target == a.chosen_kick.target
            assert same == (gap <= commit_q), (commit_q, gap)
            if commit_q == 0.5:
                kept += same
            else:
                switched += not same
    assert switched > 0  # the jitter did make the default kicker change its mind
    assert kept > switched // 2  # and the wide commitment kept the kick in most of those worlds


def test_commitment_ends_when_the_ball_moved() -> None:
    own = {**OWN, 2: Pose(-1.3, 0.3, 0.0)}
    here, there = Point(-1.0, 0.5), Point(0.2, 0.1)  # 1.3 m apart, different best kicks
    assert _decide(own, here).kicks.best != _decide(own, there).kicks.best
    brain = _brain(MdpVariant(commit_q=2.0, commit_ball=0.3))  # Q spans [-1, 1]: any kick is close enough
    _, first = brain.think(_view(own, 2, here))
    _, later = brain.think(_view(own, 2, there))
    assert first.chosen_kick is not None
    assert later.chosen_kick is not None
    assert first.chosen_kick.target == _decide(own, here).kicks.best_kick.target
    assert later.chosen_kick.target == _decide(own, there).kicks.best_kick.target
    wide = _brain(MdpVariant(commit_q=2.0, commit_ball=5.0))  # the ball never "moved": kept
    _, first = wide.think(_view(own, 2, here))
    _, later = wide.think(_view(own, 2, there))
    assert later.chosen_kick is not None
    assert later.chosen_kick.target != _decide(own, there).kicks.best_kick.target


def _bisector_brain(number: int) -> MdpBrain:
    return MdpBrain(number, PRESET, np.random.default_rng(0), SPEC, MdpVariant(goalie=BisectorGuard()))


def test_bisector_goalie_guards_at_bhumans_pose_whether_or_not_it_decides() -> None:
    from soccermdp.domain.teams.bhuman import goalie_pose

    rng = np.random.default_rng(11)
    seen = 0
    for _ in range(40):
        ball = Point(rng.uniform(-1.5, 3.0), rng.uniform(-1.8, 1.8))  # outside the clearing range
        own = dict(OWN)
        own[1] = Pose(-2.6, rng.uniform(-0.4, 0.4), 0.0)
        _, ann = _bisector_brain(1).think(_view(own, 1, ball))
        assert ann.mode == "guard"
        want = goalie_pose(PRESET.field, ball).point
        assert ann.positioning_target is not None
        assert ann.positioning_target.distance_to(want) < 1e-12
        _, arc = make_mdp(1, PRESET, np.random.default_rng(0)).think(_view(own, 1, ball))
        seen += arc.positioning_target is not None and arc.positioning_target.distance_to(want) > 0.05
    assert seen > 20  # the two guards differ: the variant is not the arc under another name
    # a lone goalie decides (no field player to be kicker): it still guards at the bisector pose
    alone = {1: OWN[1]}
    ball = Point(1.0, 0.5)
    _, ann = _bisector_brain(1).think(perception(alone[1], ball, [], OPP, number=1))
    if ann.mode == "guard":
        assert ann.positioning_target is not None
        assert ann.positioning_target.distance_to(goalie_pose(PRESET.field, ball).point) < 1e-12


@pytest.mark.parametrize("key", ["goalie", "kicking", "positioning"])
def test_a_behaviour_that_is_not_a_strategy_object_is_refused_by_name(key: str) -> None:
    """The old string spellings ("bisector", "chaser", "formation") are not strategies."""
    from soccermdp.errors import InputError

    with pytest.raises(InputError, match=key):
        MdpVariant(**{key: "bisector"})  # type: ignore[arg-type]


def test_the_variant_is_given_at_construction_and_picks_the_behaviour() -> None:
    """The same world: the chaser's kick and the formation differ from the paper's behaviour."""
    own = dict(OWN)
    paper = MdpBrain(2, PRESET, np.random.default_rng(0), SPEC)
    chaser = MdpBrain(2, PRESET, np.random.default_rng(0), SPEC, MdpVariant(kicking=GoalCentreKick()))
    assert paper.variant == MdpVariant()
    assert chaser.variant.kicking == GoalCentreKick()
    _, a = paper.think(_view(own, 2, BALL))
    _, b = chaser.think(_view(own, 2, BALL))
    assert (a.role, a.mode) == ("K", "kick")
    assert (b.role, b.mode) == ("K", "shoot")
    variant = MdpVariant(positioning=FormationPositioning())
    formation = MdpBrain(3, PRESET, np.random.default_rng(0), SPEC, variant)
    _, c = formation.think(_view(own, 3, BALL))
    assert (c.role, c.mode) == ("P", "formation")


ANTICIPATING = MdpVariant(anticipate=True)


def _rolling(p: Perception, vx: float, vy: float) -> Perception:
    return replace(p, ball_velocity=Point(vx, vy))


@pytest.mark.parametrize("velocity", [(0.8, 0.3), (-1.2, 0.5), (0.0, -0.9), (2.5, 2.5)])
def test_anticipating_team_decides_for_where_the_ball_stops(velocity: tuple[float, float]) -> None:
    """Reference: the ball stops v^2 / 2a on along its velocity (continuous friction), on the field."""
    vx, vy = velocity
    a = PRESET.decision.ball_deceleration
    k = math.hypot(vx, vy) / (2.0 * a)
    hx, hy = PRESET.field.half_length, PRESET.field.half_width
    rest = Point(min(max(BALL.x + k * vx, -hx), hx), min(max(BALL.y + k * vy, -hy), hy))
    d = _decide(OWN, rest)
    for n in (2, 3):
        brain = MdpBrain(n, PRESET, np.random.default_rng(0), SPEC, ANTICIPATING)
        _, ann = brain.think(_rolling(_view(OWN, n, BALL), vx, vy))
        assert ann.role == d.roles.by_id[n].letter
        if ann.role == "P":
            assert ann.positioning_target == d.positioning[n].target
        else:
            assert ann.chosen_kick is not None
            assert ann.chosen_kick.target == d.kicks.best_kick.target


def test_anticipating_team_takes_a_slow_ball_where_it_is() -> None:
    """Below ANTICIPATE_SPEED (perception noise on a ball at rest) it decides as mdp does."""
    slow = 0.99 * ANTICIPATE_SPEED / math.sqrt(2.0)
    for n in OWN:
        p = _rolling(_view(OWN, n, BALL), slow, slow)
        ours = MdpBrain(n, PRESET, np.random.default_rng(0), SPEC, ANTICIPATING).think(p)
        assert ours == MdpBrain(n, PRESET, np.random.default_rng(0), SPEC).think(p)


def test_anticipating_goalie_plays_the_ball_where_it_is() -> None:
    """A ball rolling at our goal: the team decides for its rest point, the goalie guards (and
    here comes out for) the ball it sees, as mdp's goalie does."""
    own = {1: Pose(-2.7, 0.0, 0.0), 2: Pose(0.5, 0.4, 0.0), 3: Pose(0.8, -1.1, 0.3)}
    scenes = ((Point(-1.0, 0.2), (-1.5, 0.0), False), (Point(-2.5, 0.3), (0.0, 0.6), True))
    for ball, velocity, clearing in scenes:
        p = _rolling(perception(own[1], ball, [(2, own[2]), (3, own[3])], OPP, number=1), *velocity)
        cmd, ann = MdpBrain(1, PRESET, np.random.default_rng(0), SPEC, ANTICIPATING).think(p)
        ref, ref_ann = MdpBrain(1, PRESET, np.random.default_rng(0), SPEC).think(p)
        assert ann.role == "G"
        assert ann.mode == ("clear" if clearing else "guard")
        assert ann.positioning_target == ref_ann.positioning_target
        if clearing:
            assert ann.positioning_target == ball
        else:
            assert cmd == ref
