"""The match log: round trip, byte-identical replays, incremental flushing, truncated files."""

from __future__ import annotations

import gzip
import itertools
import json
from collections.abc import Sequence
from pathlib import Path

from soccermdp.domain.config import preset
from soccermdp.domain.frame import Point
from soccermdp.domain.sim.match import Decision, LocalBrains, MatchConfig, MatchHeader, MatchResult, run_match
from soccermdp.domain.sim.noise import PERFECT, REALISTIC
from soccermdp.domain.sim.scenario import initial_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.state import Event, SimState
from soccermdp.domain.sim.types import STAND, Annotation, KickCandidate, Perception, RobotCommand
from soccermdp.infra.matchlog import VERSION, LogWriter, MatchLog, read_log
from tests.domain.sim.brains import Chaser, Stander

SPEC = sim_spec(preset("spl2009"))


def play(path: Path, seed: int, duration: float = 30.0, extra: Sequence[object] = ()) -> MatchResult:
    config = MatchConfig(SPEC, REALISTIC, duration, seed)
    start = initial_state(SPEC, duration)
    brains = LocalBrains({r.key: Chaser() if r.key.number != 1 else Stander() for r in start.robots})
    return run_match(config, start, brains, [LogWriter(path), *extra], ("chaser", "stander"))  # type: ignore[list-item]


def test_log_round_trip(tmp_path: Path) -> None:
    path = tmp_path / "m.jsonl.gz"
    result = play(path, 1)
    log = read_log(path)
    assert log.complete
    h = log.header
    assert h is not None
    assert (h["format"], h["version"], h["seed"], h["home"], h["away"]) == (
        "soccermdp-match-log",
        VERSION,
        1,
        "chaser",
        "stander",
    )
    assert h["options"]["noise"] == "realistic"
    assert h["options"]["duration"] == 30.0
    assert len(h["robots"]) == 6
    assert h["field"]["centre_circle_radius"] == SPEC.field.centre_circle_radius == 0.6  # the viewer draws it
    # frames at 10 Hz from t = 0 to the end
    ts = [f["t"] for f in log.frames]
    assert ts[0] == 0.0
    assert ts[-1] == round(result.sim_time, 4)
    assert all(abs((b - a) - 0.1) < 1e-6 for a, b in itertools.pairwise(ts[:-1]))
    assert all(len(f["robots"]) == 6 for f in log.frames)
    assert log.end is not None
    assert log.end["score"] == list(result.score)
    assert [e["kind"] for e in log.events] == [e.kind for e in result.events]
    # one decision record per decision instant, every robot in it
    assert len(log.decisions) >= len(log.frames) - 2
    assert all(len(d["robots"]) == 6 for d in log.decisions)
    assert {r["role"] for d in log.decisions for r in d["robots"]} == {"K", "P"}


def test_same_seed_gives_byte_identical_logs(tmp_path: Path) -> None:
    a, b, c = tmp_path / "a.gz", tmp_path / "b.gz", tmp_path / "c.gz"
    play(a, 7)
    play(b, 7)
    play(c, 8)
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes() != c.read_bytes()


class Peek:
    """A sink that reads the log file on disk while the match is running."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.lag: list[float] = []
        self.t = 0.0

    def start(self, header: MatchHeader) -> None: ...

    def frame(self, state: SimState) -> None:
        self.t = state.time

    def events(self, events: Sequence[Event]) -> None: ...

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None: ...

    def flush(self) -> None:  # runs after the writer's flush (sinks are told in order)
        log = read_log(self.path)
        assert not log.complete
        self.lag.append(self.t - log.frames[-1]["t"])

    def finish(self, result: MatchResult) -> None: ...


def test_log_is_flushed_every_simulated_second(tmp_path: Path) -> None:
    path = tmp_path / "m.gz"
    peek = Peek(path)
    play(path, 3, duration=10.0, extra=[peek])
    assert len(peek.lag) > 10
    assert max(peek.lag) <= 1.0  # a crash now would lose at most the last second


def test_truncated_log_gives_every_complete_line(tmp_path: Path) -> None:
    path = tmp_path / "m.gz"
    play(path, 2, duration=10.0)
    data = path.read_bytes()
    full = gzip.decompress(data).split(b"\n")
    whole = read_log(path)
    for cut in (len(data) // 3, len(data) // 2, len(data) - 9):
        part = tmp_path / f"cut{cut}.gz"
        part.write_bytes(data[:cut])
        log = read_log(part)
        assert not log.complete
        n = 1 + len(log.frames) + len(log.events) + len(log.decisions)
        assert 0 < n < len(full)
        # what is there is exactly the beginning of the file
        assert log.frames == whole.frames[: len(log.frames)]
        assert json.loads(full[n - 1]) in (log.frames[-1:] + log.events[-1:] + log.decisions[-1:])
    garbage = tmp_path / "garbage.gz"
    garbage.write_bytes(data[:200] + b"\x00" * 50 + data[250:])
    assert not read_log(garbage).complete


class Pointing:
    """Annotates a fixed target (own frame) so the log's world-frame conversion can be checked."""

    def think(self, p: Perception) -> tuple[RobotCommand, Annotation]:
        c = KickCandidate(Point(1.0, 0.5), 0.25)
        return STAND, Annotation(
            "P", kicks=(c,), chosen_kick=c, positioning_target=Point(-1.0, 0.2), mode="attack"
        )


def test_annotations_are_logged_in_the_world_frame(tmp_path: Path) -> None:
    path = tmp_path / "m.gz"
    config = MatchConfig(SPEC, PERFECT, 2.0, 0)
    start = initial_state(SPEC, 2.0)
    brains = LocalBrains({r.key: Pointing() for r in start.robots})
    run_match(config, start, brains, [LogWriter(path)])
    log = read_log(path)
    first = log.decisions[0]["robots"]
    home = next(r for r in first if r["robot"] == ["home", 2])
    away = next(r for r in first if r["robot"] == ["away", 2])
    assert home["target"] == [-1.0, 0.2]
    assert home["kick"] == [1.0, 0.5, 0.25]
    assert home["kicks"] == [[1.0, 0.5, 0.25]]
    assert away["target"] == [1.0, -0.2]  # away attacks -x in the first half: mirrored
    assert away["kick"] == [-1.0, -0.5, 0.25]
    assert away["mode"] == "attack"
    # second half: the other way round
    late = next(d for d in log.decisions if _half(log, d["t"]) == 2)["robots"]
    assert next(r for r in late if r["robot"] == ["home", 2])["target"] == [1.0, -0.2]


def _half(log: MatchLog, t: float) -> int:
    frames = log.frames
    return int(next(f for f in frames if f["t"] >= t - 1e-9)["half"])


def test_value_grids_are_logged_about_once_a_second_per_robot(tmp_path: Path) -> None:
    from soccermdp.infra.cli import main

    log = tmp_path / "v.jsonl.gz"
    assert main(["match", "--home", "mdp", "--away", "chaser", "--duration", "6", "--log", str(log)]) == 0
    got = read_log(log)
    seen: dict[tuple[str, int], list[float]] = {}
    for line in got.decisions:
        for r in line["robots"]:
            if "value" in r:
                seen.setdefault((r["robot"][0], r["robot"][1]), []).append(line["t"])
                v = r["value"]
                assert len(v["own"]) == len(v["x"]) == 12  # spl2009: 12 x 8 cells, world frame
                assert len(v["own"][0]) == len(v["y"]) == 8
                assert v["x"] == sorted(v["x"])  # mirrored back for a team attacking -x
                pairs = zip(v["own"], v["opp"], strict=True)
                assert all(o >= p - 1e-4 for ro, rp in pairs for o, p in zip(ro, rp, strict=True))
    assert {side for side, _ in seen} == {"home"}  # only the mdp team carries value grids
    for times in seen.values():
        gaps = [b - a for a, b in itertools.pairwise(times)]
        assert gaps
        assert min(gaps) >= 1.0 - 1e-6
