"""The engine's step: purity, determinism, walking limits, kicks and contacts."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from soccermdp.domain.config import preset
from soccermdp.domain.sim.engine import Engine
from soccermdp.domain.sim.noise import REALISTIC
from soccermdp.domain.sim.rolling import kick_speed, roll_distance
from soccermdp.domain.sim.spec import SimSpec, sim_spec
from soccermdp.domain.sim.state import SimState
from soccermdp.domain.sim.types import GamePhase, KickCommand, RobotCommand, RobotKey, Side
from tests.domain.sim.brains import STANDOFF
from tests.domain.sim.conftest import make_state

H1, H2, A1, A2 = (
    RobotKey(Side.HOME, 1),
    RobotKey(Side.HOME, 2),
    RobotKey(Side.AWAY, 1),
    RobotKey(Side.AWAY, 2),
)


def two_robots(spec: SimSpec, ball: tuple[float, float] = (0.0, 0.0)) -> SimState:
    return make_state(
        spec,
        {
            "ball": list(ball),
            "home": [{"number": 1, "pose": [-1.0, 0.0, 0.0]}],
            "away": [{"number": 1, "pose": [1.0, 0.0, math.pi]}],
        },
    )


def run(
    engine: Engine, s: SimState, cmds: dict[RobotKey, RobotCommand], ticks: int, seed: int = 0
) -> SimState:
    rng = np.random.default_rng(seed)
    s = engine.advance(s, cmds, rng, 1)
    for _ in range(ticks - 1):
        s = engine.step(s, None, rng)
    return s


def test_step_does_not_change_its_input_and_repeats_exactly(spec: SimSpec) -> None:
    s0 = two_robots(spec, (0.5, 0.1))
    snapshot = copy.deepcopy(s0)
    eng = Engine(spec, REALISTIC.actuation)
    cmds = {H1: RobotCommand(0.2, 0.05, 0.3), A1: RobotCommand(0.2, 0.0, -0.2)}
    a = eng.step(s0, cmds, np.random.default_rng(3))
    assert s0 == snapshot
    b = eng.step(s0, cmds, np.random.default_rng(3))  # not the last state: rebuilt space
    assert a == b
    assert a.tick == s0.tick + 1
    assert a != s0


def test_advance_equals_repeated_steps(spec: SimSpec) -> None:
    s0 = two_robots(spec, (-0.7, 0.0))
    cmds = {H1: RobotCommand(0.2, 0.0, 0.1), A1: RobotCommand(0.2, 0.1, 0.0)}
    e1, e2 = Engine(spec, REALISTIC.actuation), Engine(spec, REALISTIC.actuation)
    r1, r2 = np.random.default_rng(7), np.random.default_rng(7)
    s1 = e1.advance(s0, cmds, r1, 150)
    s2 = s0
    s2 = e2.step(s2, cmds, r2)
    for _ in range(149):
        s2 = e2.step(s2, None, r2)
    assert s1.robots == s2.robots
    assert s1.ball == s2.ball
    assert s1.game == s2.game


def test_same_seed_same_world_different_seed_different_world(spec: SimSpec) -> None:
    s0 = two_robots(spec)
    cmds = {H1: RobotCommand(0.2, 0.0, 0.5), A1: RobotCommand(0.1, 0.1, 0.0)}
    a = run(Engine(spec, REALISTIC.actuation), s0, cmds, 200, seed=1)
    b = run(Engine(spec, REALISTIC.actuation), s0, cmds, 200, seed=1)
    c = run(Engine(spec, REALISTIC.actuation), s0, cmds, 200, seed=2)
    assert a == b
    assert a.robots != c.robots


def test_walking_respects_speed_and_acceleration_limits(spec: SimSpec) -> None:
    s0 = two_robots(spec)
    eng = Engine(spec)
    body = spec.body
    s = run(eng, s0, {H1: RobotCommand(5.0, 0.0, 0.0)}, 10)  # 0.1 s
    r = s.robot(H1)
    assert r.vx == pytest.approx(body.max_accel * 0.1)
    s = run(eng, s0, {H1: RobotCommand(5.0, 0.0, 0.0)}, 300)  # 3 s
    r = s.robot(H1)
    assert r.vx == pytest.approx(body.max_forward)
    # distance: 0.4 s accelerating (0.04 m) + 2.6 s at 0.2 m/s
    assert r.x - (-1.0) == pytest.approx(0.04 + 2.6 * 0.2, abs=0.005)
    s = run(eng, s0, {H1: RobotCommand(0.0, 0.0, 9.0)}, 300)
    assert s.robot(H1).omega == pytest.approx(body.max_turn)
    s = run(eng, s0, {H1: RobotCommand(-5.0, 5.0, 0.0)}, 300)
    r = s.robot(H1)
    assert (r.vx / body.max_backward) ** 2 + (r.vy / body.max_sideways) ** 2 == pytest.approx(1.0)


def test_robots_do_not_walk_through_each_other(spec: SimSpec) -> None:
    s0 = two_robots(spec, (0.0, 1.5))
    s = run(Engine(spec), s0, {H1: RobotCommand(0.2, 0.0, 0.0), A1: RobotCommand(0.2, 0.0, 0.0)}, 1000)
    h, a = s.robot(H1), s.robot(A1)
    assert a.x - h.x >= 2 * spec.body.radius - 0.01
    assert h.x > -0.3
    assert a.x < 0.3


def kick_once(
    spec: SimSpec, distance: float, heading: float = 0.0, at: tuple[float, float] = (-1.0, 0.0)
) -> SimState:
    """A robot kicks a resting ball at its standoff; run until the ball stops."""
    x, y = at
    bx, by = x + STANDOFF * math.cos(heading), y + STANDOFF * math.sin(heading)
    s0 = make_state(spec, {"ball": [bx, by], "home": [{"number": 1, "pose": [x, y, heading]}], "away": []})
    eng = Engine(spec)
    rng = np.random.default_rng(0)
    s = eng.advance(s0, {H1: RobotCommand(kick=KickCommand(distance))}, rng, 1)
    s = eng.advance(s, {H1: RobotCommand()}, rng, 999)
    assert s.ball.vx == 0.0
    assert s.ball.vy == 0.0
    return s


@pytest.mark.parametrize("distance", preset("spl2009").decision.kicks)
def test_each_ideal_kick_rolls_its_model_distance(spec: SimSpec, distance: float) -> None:
    s = kick_once(spec, distance)
    rolled = s.ball.x - (-1.0 + STANDOFF)
    assert abs(rolled - distance) <= 0.05 * distance
    assert rolled == pytest.approx(distance, abs=1e-6)  # in fact exact to rounding
    assert abs(s.ball.y) < 1e-9
    assert [e.kind for e in s.events].count("kick") == 1


def test_kicks_of_other_presets_roll_their_distance() -> None:
    spec = sim_spec(preset("spl2023"))
    for d in spec.kicks:
        s = kick_once(spec, d, at=(-4.4, 0.5))
        assert s.ball.x - (-4.4 + STANDOFF) == pytest.approx(d, rel=0.05)


def test_rolling_model_inverts() -> None:
    for d in (0.01, 0.3, 0.75, 1.5, 2.25, 3.0, 4.5):
        assert roll_distance(kick_speed(d, 0.5, 0.01), 0.5, 0.01) == pytest.approx(d, rel=1e-9)


def test_a_kick_needs_the_ball_in_front_of_the_foot(spec: SimSpec) -> None:
    s0 = make_state(
        spec, {"ball": [-1.3, 0.0], "home": [{"number": 1, "pose": [-1.0, 0.0, 0.0]}], "away": []}
    )
    eng = Engine(spec)
    s = eng.advance(s0, {H1: RobotCommand(kick=KickCommand(3.0))}, np.random.default_rng(0), 100)
    assert s.ball.x == -1.3
    assert s.ball.vx == 0.0
    assert not any(e.kind == "kick" for e in s.events)
    assert s.robot(H1).kick_left == 0.0


def test_a_kick_takes_time_and_the_robot_stands_meanwhile(spec: SimSpec) -> None:
    s0 = make_state(
        spec, {"ball": [-1.0 + STANDOFF, 0.0], "home": [{"number": 1, "pose": [-1.0, 0.0, 0.0]}], "away": []}
    )
    eng = Engine(spec)
    rng = np.random.default_rng(0)
    s = eng.advance(s0, {H1: RobotCommand(0.2, 0.0, 0.0, KickCommand(1.5))}, rng, 20)
    assert s.robot(H1).kick_left > 0.0
    assert s.ball.vx == 0.0  # not struck yet
    assert s.robot(H1).x == -1.0
    s = eng.advance(s, None, rng, 20)
    assert s.ball.vx > 0.0
    assert any(e.kind == "kick" for e in s.events)


def test_ball_bounces_off_a_post(spec: SimSpec) -> None:
    hg = 0.5 * spec.field.goal_width
    s0 = make_state(spec, {"ball": [2.5, hg], "ball_velocity": [1.5, 0.0], "home": [], "away": []})
    s = Engine(spec).advance(s0, None, np.random.default_rng(0), 60)
    assert s.ball.vx < 0.0  # came back
    assert s.game.score_home == 0


def test_ball_into_the_net_is_a_goal_and_stays_in_the_goal(spec: SimSpec) -> None:
    s0 = make_state(spec, {"ball": [2.0, 0.2], "ball_velocity": [3.0, 0.0], "home": [], "away": []})
    eng = Engine(spec)
    rng = np.random.default_rng(0)
    s = eng.advance(s0, None, rng, 40)
    assert s.game.score_home == 1
    kinds = [(e.kind, e.detail) for e in s.events]
    assert kinds[:3] == [("goal", ""), ("phase", "ready"), ("kickoff", "")]
    assert s.events[0].side is Side.HOME
    assert s.events[2].side is Side.AWAY
    assert s.game.kickoff is Side.AWAY
    assert s.game.phase is not GamePhase.PLAYING
    assert (s.ball.x, s.ball.y) == (0.0, 0.0)


def test_a_fast_ball_never_leaves_the_carpet(spec: SimSpec) -> None:
    # through the side line: the referee puts it back at once, whatever the speed
    s0 = make_state(spec, {"ball": [0.0, 1.8], "ball_velocity": [0.0, 30.0], "home": [], "away": []})
    s = Engine(spec).advance(s0, None, np.random.default_rng(0), 50)
    assert abs(s.ball.y) <= spec.field.half_width
    assert any(e.kind == "ball_out" for e in s.events)
