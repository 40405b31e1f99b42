"""Protocol v2 messages without sockets: the checks exactly as docs/protocol.md states them."""

from __future__ import annotations

import dataclasses
import json
from typing import Any

import numpy as np
import pytest

from soccermdp.domain.config import preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.match import match_streams
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import (
    Annotation,
    GamePhase,
    KickCandidate,
    KickCommand,
    Perception,
    RobotCommand,
    RobotKey,
    SeenRobot,
    Side,
)
from soccermdp.infra import protocol
from soccermdp.infra.protocol import ProtocolError

GOOD_HELLO = {"type": "hello", "version": 2, "role": "robot", "team": "home", "robot": 2, "token": "t"}
GOOD_COMMAND = {"vx": 0.1, "vy": 0.0, "omega": 0.0, "kick": None}


def code_of(fn: Any, *args: Any) -> str:
    with pytest.raises(ProtocolError) as exc:
        fn(*args)
    return exc.value.code


def body(text: str) -> bytes:
    return text.encode()


@pytest.mark.parametrize(
    "text",
    [
        '{"type": "ping", "t": 1e400}',
        '{"type": "ping", "t": -1e400}',
        '{"type": "ping", "t": NaN}',
        '{"type": "ping", "t": Infinity}',
        '{"type": "ping", "t": -Infinity}',
        '{"type": "command", "seq": 1, "command": {"vx": ' + "9" * 401 + "}}",
        '{"type": "command", "seq": 9223372036854775808}',  # 2^63
        '{"type": "command", "seq": -' + "1" * 30 + "}",
    ],
)
def test_every_malformed_number_is_a_bad_message(text: str) -> None:
    assert code_of(protocol.decode, body(text)) == "bad_message"


def test_numbers_at_the_limits_are_fine() -> None:
    msg = protocol.decode(
        body('{"type": "ping", "t": [9223372036854775807, 1.7976931348623157e308, 5e-324]}')
    )
    assert msg["t"] == [2**63 - 1, 1.7976931348623157e308, 5e-324]


@pytest.mark.parametrize(
    ("change", "code"),
    [
        ({"version": True}, "bad_message"),
        ({"version": 2.0}, "bad_message"),
        ({"version": "2"}, "bad_message"),
        ({"version": None}, "bad_message"),
        ({"version": 1}, "bad_version"),
        ({"version": 3}, "bad_version"),
        ({"role": "Robot"}, "bad_message"),
        ({"role": None}, "bad_message"),
        ({"team": "HOME"}, "bad_message"),
        ({"robot": 0}, "bad_message"),
        ({"robot": 2.0}, "bad_message"),
        ({"robot": True}, "bad_message"),
        ({"token": 5}, "bad_message"),
        ({"name": ["x"]}, "bad_message"),
        ({"type": "command"}, "expected_hello"),
    ],
)
def test_hello_checks(change: dict[str, Any], code: str) -> None:
    assert code_of(protocol.parse_hello, {**GOOD_HELLO, **change}) == code


@pytest.mark.parametrize("missing", ["version", "role", "token", "team", "robot"])
def test_a_hello_without_a_required_member_is_refused(missing: str) -> None:
    msg = {k: v for k, v in GOOD_HELLO.items() if k != missing}
    assert code_of(protocol.parse_hello, msg) == "bad_message"


def test_a_good_hello() -> None:
    h = protocol.parse_hello(GOOD_HELLO)
    assert (h.role, h.side, h.number, h.token, h.name) == ("robot", Side.HOME, 2, "t", "")
    obs = protocol.parse_hello({"type": "hello", "version": 2, "role": "observer", "token": "o"})
    assert obs.role == "observer"
    assert protocol.parse_hello(protocol.hello(Side.AWAY, 3, "x", "me")).number == 3


@pytest.mark.parametrize(
    "command",
    [
        {"vy": 0.0, "omega": 0.0, "kick": None},
        {"vx": 0.0, "omega": 0.0, "kick": None},
        {"vx": 0.0, "vy": 0.0, "kick": None},
        {"vx": 0.0, "vy": 0.0, "omega": 0.0},
        {**GOOD_COMMAND, "vx": 100.5},
        {**GOOD_COMMAND, "omega": -101},
        {**GOOD_COMMAND, "vx": "0.1"},
        {**GOOD_COMMAND, "vx": False},
        {**GOOD_COMMAND, "kick": {"distance": 0.0}},
        {**GOOD_COMMAND, "kick": {"distance": 100.01}},
        {**GOOD_COMMAND, "kick": {}},
        {**GOOD_COMMAND, "kick": 2.0},
        [0.1, 0.0, 0.0, None],
        None,
    ],
)
def test_command_checks(command: Any) -> None:
    assert code_of(protocol.command_from, command) == "bad_message"


def test_a_good_command_and_its_json() -> None:
    c = protocol.command_from({"vx": 0.1, "vy": -2, "omega": 0.0, "kick": {"distance": 1.5}})
    assert c == RobotCommand(0.1, -2.0, 0.0, KickCommand(1.5))
    assert type(c.vy) is float
    assert protocol.command_from(protocol.command_json(c)) == c


@pytest.mark.parametrize("seq", ["1", 1.0, True, None, [1]])
def test_seq_must_be_an_integer(seq: Any) -> None:
    assert code_of(protocol.seq_of, {"type": "command", "seq": seq}) == "bad_message"


def test_seq_is_required() -> None:
    assert code_of(protocol.seq_of, {"type": "command"}) == "bad_message"


@pytest.mark.parametrize(
    "annotation",
    [
        {"role": "KK"},
        {"role": "k"},
        {"role": ""},
        {"role": 1},
        {},
        {"role": "K", "kicks": [[1.0, 2.0, "q"]]},
        {"role": "K", "kicks": [[0.0, 0.0, 0.0]] * 4097},
        {"role": "K", "kick": [1.0, 2.0]},
        {"role": "P", "target": [1.0]},
        {"role": "P", "mode": "x" * 17},
        {"role": "P", "value": {"x": [0.0], "y": [0.0], "own": [[0.0]]}},
        {"role": "P", "value": {"x": [0.0], "y": [0.0, 1.0], "own": [[0.0]], "opp": [[0.0]]}},
        "K",
    ],
)
def test_a_bad_annotation_is_its_own_error(annotation: Any) -> None:
    assert code_of(protocol.annotation_from, annotation) == "bad_annotation"


def test_annotations_use_the_log_members() -> None:
    a = Annotation("K", (KickCandidate(Point(1.0, 0.5), 0.25),), KickCandidate(Point(1.0, 0.5), 0.25),
                   None, Point(-1.0, 0.2), "kick")  # fmt: skip
    o = protocol.annotation_json(a)
    assert o == {"role": "K", "kicks": [[1.0, 0.5, 0.25]], "kick": [1.0, 0.5, 0.25], "target": [-1.0, 0.2],
                 "mode": "kick"}  # fmt: skip
    assert protocol.annotation_from(json.loads(json.dumps(o))) == a


def perception() -> Perception:
    me = SeenRobot(2, Pose(-0.5, 0.2, 0.1))
    return Perception(
        12.3, GamePhase.SET, me, (SeenRobot(1, Pose(-2.8, 0.0, 0.0), goalie=True),),
        (SeenRobot(3, Pose(1.0, 0.0, 3.1), penalised=True),), None, Point(0.0, 0.1), False,
        1, 2, Pose(-0.6, 0.0, 0.0), True, 123.4, 2, True,
    )  # fmt: skip


def test_the_perception_carries_every_field_of_the_type() -> None:
    p = perception()
    o = json.loads(json.dumps(protocol.perception_json(p)))
    assert set(o) == {f.name for f in dataclasses.fields(Perception)}
    assert o["their_kickoff"] is True
    assert o["ready_pose"] == [-0.6, 0.0, 0.0]
    assert (o["time_left"], o["half"], o["kicking"]) == (123.4, 2, True)
    assert protocol.perception_from(o) == p
    del o["half"]
    assert code_of(protocol.perception_from, o) == "bad_message"


def test_welcome_seeds_are_exact_decimal_strings_and_give_the_in_process_generators() -> None:
    seed = 2**64 + 12345  # beyond what a JavaScript number holds exactly
    keys = [RobotKey(Side.HOME, 1), RobotKey(Side.HOME, 2), RobotKey(Side.AWAY, 1)]
    streams = match_streams(seed, keys)
    for i, k in enumerate(keys):
        w = json.loads(json.dumps(protocol.seeds_json(seed, i)))
        assert isinstance(w["seed"], str)
        assert int(w["seed"]) < 2**64
        assert w["seed_sequence"] == {"entropy": str(seed), "spawn_key": [2, i]}
        rng = protocol.rng_from_welcome(w)
        assert rng is not None
        assert np.array_equal(rng.random(8), streams.brains[k].random(8))


def test_the_match_object_says_what_a_client_needs() -> None:
    spec = sim_spec(preset("spl2023"))
    keys = [RobotKey(s, n) for s in (Side.HOME, Side.AWAY) for n in range(1, 8)]
    m = json.loads(json.dumps(protocol.match_json(spec, "spl2023", keys, 600.0, 0.1, "lockstep", 1.0, 0.0)))
    assert m["robots"] == {"home": list(range(1, 8)), "away": list(range(1, 8))}
    assert (m["halves"], m["half_duration"], m["duration"], m["decision_period"]) == (2, 300.0, 600.0, 0.1)
    assert m["field"]["length"] == 9.0
    assert m["field"]["centre_circle_radius"] == spec.field.centre_circle_radius == 0.75  # the preset's
    assert m["ball"]["radius"] == spec.ball.radius
    body = m["body"]
    assert {f.name for f in dataclasses.fields(spec.body)} == set(body)
    assert body["max_forward"] == spec.body.max_forward
    assert m["kick"]["zone_x"] == list(spec.body.kick_zone_x)
    assert m["kick"]["max_distance"] == 4.5
