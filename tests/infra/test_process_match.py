"""Matches whose robots each run in their own OS process, over real sockets."""

from __future__ import annotations

import gzip
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest

from soccermdp.domain.config import preset
from soccermdp.domain.sim.match import (
    BrainPool,
    Decision,
    LocalBrains,
    MatchConfig,
    MatchSink,
    match_start,
    match_streams,
    run_match,
)
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.scenario import parse_scenario, scenario_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.state import Event, SimState
from soccermdp.domain.sim.types import Annotation, RobotCommand, RobotKey, Side
from soccermdp.domain.teams.registry import get_team
from soccermdp.infra import protocol
from soccermdp.infra.matchlog import LogWriter, read_log
from soccermdp.infra.process_match import MatchNews, ProcessPool, remote_team_pool, robot_seeds
from soccermdp.infra.remote_brains import RemoteBrains, Timing, launch_robot
from soccermdp.infra.robot_client import Connection
from soccermdp.infra.robot_server import RobotServer, new_token
from tests.infra.brains import ROBOT_PATH

ROOT = Path(__file__).resolve().parents[2]
ENV = {"PYTHONPATH": ROBOT_PATH}


class Frames:
    """A sink that keeps every frame."""

    def __init__(self) -> None:
        self.states: list[SimState] = []

    def start(self, header: object) -> None: ...

    def frame(self, state: SimState) -> None:
        self.states.append(state)

    def events(self, events: object) -> None: ...

    def decisions(self, time: float, decisions: object) -> None: ...

    def flush(self) -> None: ...

    def finish(self, result: object) -> None: ...


SPEC = sim_spec(preset("spl2009"), 1)
#: Home 2 and away 2 standing in open field, facing each other's goal, PLAYING.
TWO_ROBOTS = parse_scenario({
    "ball": [0.0, 1.5],
    "home": [{"number": 2, "pose": [-1.0, -1.0, 0.0]}],
    "away": [{"number": 2, "pose": [1.0, -1.0, 3.14159]}],
})  # fmt: skip


@pytest.fixture(autouse=True)
def _robot_path(monkeypatch: pytest.MonkeyPatch) -> None:
    """The launched robot processes import the test brains; restored after each test."""
    monkeypatch.setenv("PYTHONPATH", ROBOT_PATH)


def two_robot_match(
    home_brain: str, away_brain: str, duration: float, timing: Timing
) -> tuple[Frames, ProcessPool]:
    """Home 2 and away 2 in their own processes, both standing in open field, PLAYING."""
    spec = SPEC
    start = scenario_state(spec, TWO_ROBOTS, duration)
    keys = tuple(r.key for r in start.robots)
    teams = {Side.HOME: f"tests.infra.brains:{home_brain}", Side.AWAY: f"tests.infra.brains:{away_brain}"}
    config = MatchConfig(spec, noise_profile("perfect"), duration, 0)
    pool = remote_team_pool(keys, teams, config, timing)
    frames = Frames()
    run_match(config, start, pool, [frames], streams=match_streams(0, keys))
    return frames, pool


def moved_at(frames: Frames, index: int, start_x: float) -> float:
    """Simulated time of the first frame where robot ``index`` has left its start."""
    for f in frames.states:
        if abs(f.robots[index].x - start_x) > 1e-6:
            return f.time
    return float("inf")


def test_think_time_is_charged_in_simulated_time() -> None:
    frames, pool = two_robot_match("walker", "slow_walker", 2.0, Timing(timeout=5.0, cpu_factor=1.0))
    fast = moved_at(frames, 0, -1.0)
    slow = moved_at(frames, 1, 1.0)
    assert fast <= 0.1  # answered within a tick or so: moving by the first frame after 0
    assert slow >= 0.2  # 200 ms of thinking cost it 200 ms of simulated time
    assert slow - fast >= 0.15
    slow_times = pool.think_times[RobotKey(Side.AWAY, 2)]
    assert min(slow_times) >= 0.2


def test_cpu_factor_scales_the_charge() -> None:
    frames, _ = two_robot_match("walker", "slow_walker", 2.0, Timing(timeout=5.0, cpu_factor=2.0))
    assert moved_at(frames, 1, 1.0) >= 0.4


def test_full_match_with_every_robot_a_process(tmp_path: Path) -> None:
    log = tmp_path / "m.jsonl.gz"
    cmd = [
        sys.executable,
        "-m",
        "soccermdp.infra.cli",
        "match",
        "--home",
        "mdp",
        "--away",
        "chaser",
        "--duration",
        "10",
        "--seed",
        "5",
        "--processes",
        "--json",
        "--log",
        str(log),
    ]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=dict(os.environ, **ENV))
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["home"] == "mdp"
    assert result["away"] == "chaser"
    assert result["duration"] == 10.0
    assert len(result["score"]) == 2
    log_read = read_log(log)
    assert log_read.complete
    deciders = {tuple(r["robot"]) for line in log_read.decisions for r in line["robots"]}
    assert len(deciders) == 6  # every robot (its own process) decided and was logged


@pytest.mark.slow
def test_sigkilled_robot_process_rejoins_and_the_match_goes_on() -> None:
    spec = SPEC
    start = scenario_state(spec, TWO_ROBOTS, 20.0)
    keys = tuple(r.key for r in start.robots)
    # home thinks 200 ms per thought: the lock-step match takes ~13 s of wall time, long enough
    # for a restarted process to start and join while the game goes on
    teams = {Side.HOME: "tests.infra.brains:slow_walker", Side.AWAY: "tests.infra.brains:slow_walker"}
    config = MatchConfig(spec, noise_profile("perfect"), 20.0, 0)
    pool = remote_team_pool(keys, teams, config, Timing(timeout=0.5))
    away = RobotKey(Side.AWAY, 2)
    victim = pool.processes[1]
    restarted: list[subprocess.Popen[bytes]] = []

    def kill_and_restart() -> None:
        while len(pool.think_times.get(away, [])) < 3:
            threading.Event().wait(0.01)
        victim.send_signal(signal.SIGKILL)
        victim.wait()
        host, port = pool.server.address
        restarted.append(
            launch_robot(
                host, port, away, teams[Side.AWAY], pool.server.tokens[Side.AWAY], stderr=subprocess.PIPE
            )
        )

    t = threading.Thread(target=kill_and_restart)
    t.start()
    frames = Frames()
    result = run_match(config, start, pool, [frames], streams=match_streams(0, keys))
    t.join()
    errors = [p.communicate(timeout=30)[1].decode() for p in restarted]
    answers = len(pool.think_times[away])
    assert victim.returncode == -signal.SIGKILL
    assert result.sim_time >= 20.0  # the game went on to the end
    assert answers > 6  # the restarted process answered again after the kill (3 before it)
    assert restarted[0].returncode == 0, errors  # and was sent off with a bye at the end


def test_realtime_match_runs_on_the_wall_clock_and_slow_robots_are_late() -> None:
    from soccermdp.infra.match_cli import _PacingSink
    from soccermdp.infra.viewer.pacing import Pacer

    spec = SPEC
    start = scenario_state(spec, TWO_ROBOTS, 3.0)
    keys = tuple(r.key for r in start.robots)
    teams = {Side.HOME: "tests.infra.brains:walker", Side.AWAY: "tests.infra.brains:slow_walker"}
    config = MatchConfig(spec, noise_profile("perfect"), 3.0, 0)
    pool = remote_team_pool(keys, teams, config, Timing(), realtime=True)
    frames = Frames()
    t0 = time.monotonic()
    result = run_match(config, start, pool, [frames, _PacingSink(Pacer(1.0))], streams=match_streams(0, keys))
    wall = time.monotonic() - t0
    assert wall >= 0.9 * result.sim_time  # paced to the wall clock, not as fast as possible
    fast = moved_at(frames, 0, -1.0)
    slow = moved_at(frames, 1, 1.0)
    # 200 ms of wall-clock thinking is 200 ms of simulated time in real time: late, whatever the load
    assert slow >= 0.2
    assert fast < slow  # both wait for a core alike; only the slow one also thinks


@pytest.mark.parametrize(
    ("args", "key"),
    [
        (["--processes", "--robot-port", "99999"], "--robot-port"),
        (["--realtime"], "--realtime"),
        (["--processes", "--cpu-factor", "-1"], "--cpu-factor"),
        (["--processes", "--think-timeout", "0"], "--think-timeout"),
        (["--processes", "--think-timeout", "nan"], "--think-timeout"),
    ],
)
def test_bad_process_options_are_one_line_errors(
    args: list[str], key: str, capsys: pytest.CaptureFixture[str]
) -> None:
    from soccermdp.infra.cli import main

    with pytest.raises(SystemExit) as exc:
        main(["match", "--home", "mdp", "--away", "chaser", "--duration", "5", *args])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert key in err
    assert "Traceback" not in err


def test_remote_robots_join_with_the_printed_commands(tmp_path: Path) -> None:
    """--remote-robots launches nothing and prints, per team, how to start its robots."""
    scenario = tmp_path / "playing.json"
    scenario.write_text(json.dumps({"phase": "playing", "ball": [0.0, 0.0]}), encoding="utf-8")
    cmd = [sys.executable, "-m", "soccermdp.infra.cli", "match", "--home", "chaser", "--away", "chaser",
           "--robots", "2", "--duration", "3", "--scenario", str(scenario),
           "--remote-robots", "--json"]  # fmt: skip
    env = dict(os.environ, PYTHONUNBUFFERED="1", **ENV)
    engine = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    robots: list[subprocess.Popen[bytes]] = []
    try:
        assert engine.stderr is not None
        assert "robot server listening on" in engine.stderr.readline()
        for _ in range(2):  # one line per team: "  home (chaser): soccermdp robot ... --id N ..."
            line = engine.stderr.readline()
            template = line.split(": ", 1)[1].split()
            for n in ("1", "2"):
                argv = [n if a == "N" else a for a in template[1:]]
                robots.append(subprocess.Popen([sys.executable, "-m", "soccermdp.infra.cli", *argv], env=env))
        out, err = engine.communicate(timeout=120)
    finally:
        engine.kill()
        for r in robots:
            r.wait(20)
    assert engine.returncode == 0, err
    assert json.loads(out)["duration"] == 3.0
    assert [r.returncode for r in robots] == [0, 0, 0, 0]  # each got its bye


# --- the same match in and out of process (protocol v2) ---------------------------------


class Recorder:
    """A sink keeping everything a match tells its sinks, as values (unrounded)."""

    def __init__(self) -> None:
        self.frames: list[SimState] = []
        self.seen: list[Event] = []
        self.decided: list[tuple[float, list[tuple[RobotKey, RobotCommand, Annotation]]]] = []

    def start(self, header: object) -> None: ...

    def frame(self, state: SimState) -> None:
        self.frames.append(state)

    def events(self, events: Sequence[Event]) -> None:
        self.seen.extend(events)

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None:
        self.decided.append((time, [(d.key, d.command, d.annotation) for d in decisions]))

    def flush(self) -> None: ...

    def finish(self, result: object) -> None: ...


def play_both_ways(
    tmp_path: Path, field: str, noise: str, duration: float, seed: int, placement: float, processes: bool
) -> tuple[Recorder, bytes]:
    """mdp v chaser, in process or with every robot in its own process (lock-step, cpu factor 0)."""
    p = preset(field)
    config = MatchConfig(
        sim_spec(p), noise_profile(noise), duration, seed, preset_name=p.name, placement=placement
    )
    start = match_start(config)
    keys = tuple(r.key for r in start.robots)
    streams = match_streams(seed, keys)
    teams = {Side.HOME: "mdp", Side.AWAY: "chaser"}
    rec = Recorder()
    path = tmp_path / f"{'processes' if processes else 'local'}.jsonl.gz"
    sinks: list[MatchSink] = [rec, LogWriter(path)]
    pool: BrainPool
    if processes:
        remote = remote_team_pool(keys, teams, config, Timing(timeout=120.0, cpu_factor=0.0))
        sinks.append(remote.news)
        pool = remote
    else:
        pool = LocalBrains({k: get_team(teams[k.side]).make(k.number, p, streams.brains[k]) for k in keys})
    run_match(config, start, pool, sinks, ("mdp", "chaser"), streams)
    return rec, path.read_bytes()


@pytest.mark.parametrize(
    ("field", "noise", "duration", "placement"),
    [
        pytest.param("spl2009", "perfect", 12.0, 0.05, id="3v3-perfect"),
        pytest.param("spl2009", "realistic", 12.0, 0.0, id="3v3-realistic"),
        pytest.param("spl2023", "perfect", 4.0, 0.05, id="7v7-perfect", marks=pytest.mark.slow),
        pytest.param("spl2023", "realistic", 4.0, 0.0, id="7v7-realistic", marks=pytest.mark.slow),
    ],
)
def test_lockstep_with_cpu_factor_0_plays_the_same_match_as_in_process(
    tmp_path: Path, field: str, noise: str, duration: float, placement: float
) -> None:
    local, local_log = play_both_ways(tmp_path, field, noise, duration, 11, placement, processes=False)
    remote, remote_log = play_both_ways(tmp_path, field, noise, duration, 11, placement, processes=True)
    assert len(local.frames) > 10
    assert remote.frames == local.frames  # every state, bit for bit (exact float equality)
    assert remote.seen == local.seen
    assert remote.decided == local.decided  # every command and annotation
    assert any(e.kind == "kick" for e in local.seen)
    assert remote_log == local_log  # and the logs, value grids included, byte for byte


def test_robots_get_game_messages_and_observers_the_log(tmp_path: Path) -> None:
    """Robots hear the referee (``game``), an observer hears exactly the log (without the seed)."""
    spec = SPEC
    start = scenario_state(spec, TWO_ROBOTS, 3.0)
    keys = tuple(r.key for r in start.robots)
    config = MatchConfig(spec, noise_profile("perfect"), 3.0, 0)
    tokens = {Side.HOME: new_token(), Side.AWAY: new_token()}
    match = protocol.match_json(spec, "spl2009", keys, 3.0, 0.1, "lockstep", 10.0, 0.0)
    server = RobotServer(set(keys), tokens, match, seeds=robot_seeds(0, keys))
    host, port = server.start()
    heard: dict[str, list[dict[str, Any]]] = {}

    def listen(name: str, first: dict[str, Any], answer: bool) -> None:
        conn = Connection(host, port)
        conn.send(first)
        got = heard.setdefault(name, [])
        while True:
            msg = conn.receive()
            got.append(msg)
            if msg["type"] == "bye":
                conn.close()
                return
            if answer and msg["type"] == "perception":
                conn.send(protocol.reply_json(msg["seq"], RobotCommand(vx=0.1), Annotation("P")))

    threads = [
        threading.Thread(
            target=listen, args=("observer", protocol.observer_hello(server.observer_token), False)
        )
    ]
    threads += [
        threading.Thread(
            target=listen, args=(k.side.value, protocol.hello(k.side, k.number, tokens[k.side]), True)
        )
        for k in keys
    ]
    for t in threads:
        t.start()
    path = tmp_path / "m.jsonl.gz"
    try:
        assert server.wait_for(set(keys), 30.0)
        assert server.wait_observers(1, 30.0)
        news = MatchNews(server)
        run_match(config, start, RemoteBrains(server, Timing(10.0, 0.0)), [LogWriter(path), news])
    finally:
        server.stop()
        for t in threads:
            t.join(30.0)
    lines = [json.loads(x) for x in gzip.decompress(path.read_bytes()).splitlines()]
    observed = heard["observer"]
    assert observed[0]["type"] == "welcome"
    assert "seed" not in json.dumps(observed[0])
    header = {k: v for k, v in lines[0].items() if k != "seed"}
    assert observed[1:-1] == [header, *lines[1:]]  # the log, line for line
    assert observed[-1] == {"type": "bye", "code": "match_over", "reason": "match over"}
    for side in ("home", "away"):
        msgs = heard[side]
        games = [m for m in msgs if m["type"] == "game"]
        assert [m["event"] for m in games].count("half_time") == 1
        assert games[-1]["phase"] == "finished"  # the end is announced before the bye
        assert msgs[-1]["code"] == "match_over"
        kickoffs = [m for m in games if m["event"] == "kickoff"]
        assert kickoffs
        assert {m["team"] for m in kickoffs} <= {"ours", "theirs"}
    home_k = [m["team"] for m in heard["home"] if m["type"] == "game" and m["event"] == "kickoff"]
    away_k = [m["team"] for m in heard["away"] if m["type"] == "game" and m["event"] == "kickoff"]
    assert home_k == [{"ours": "theirs", "theirs": "ours"}[t] for t in away_k]  # each in its own words


@pytest.mark.skipif(shutil.which("node") is None, reason="needs Node.js")
def test_a_client_written_in_javascript_from_the_doc_plays(tmp_path: Path) -> None:
    """examples/robot_client.js (written from docs/protocol.md alone) walks to the ball and kicks."""
    spec = SPEC
    scenario = parse_scenario({
        "ball": [0.5, 0.0],
        "home": [{"number": 2, "pose": [0.1, 0.1, 0.0]}],
        "away": [{"number": 2, "pose": [2.0, -1.5, 3.14159]}],
    })  # fmt: skip
    start = scenario_state(spec, scenario, 8.0)
    keys = tuple(r.key for r in start.robots)
    config = MatchConfig(spec, noise_profile("perfect"), 8.0, 0)
    tokens = {Side.HOME: new_token(), Side.AWAY: new_token()}
    match = protocol.match_json(spec, "spl2009", keys, 8.0, 0.1, "lockstep", 10.0, 0.0)
    server = RobotServer(set(keys), tokens, match, seeds=robot_seeds(0, keys))
    host, port = server.start()
    js = subprocess.Popen(
        ["node", str(ROOT / "examples" / "robot_client.js"), host, str(port), "home", "2", tokens[Side.HOME]],
        stderr=subprocess.PIPE,
    )
    away = launch_robot(host, port, keys[1], "tests.infra.brains:echo", tokens[Side.AWAY],
                        extra_env={"PYTHONPATH": ROBOT_PATH})  # fmt: skip
    try:
        assert server.wait_for(set(keys), 30.0)
        result = run_match(config, start, RemoteBrains(server, Timing(10.0, 0.0)), [])
    finally:
        server.stop()
        _, err = js.communicate(timeout=30)
        away.wait(30)
    assert js.returncode == 0, err.decode()
    kicks = [e for e in result.events if e.kind == "kick" and e.side is Side.HOME and e.detail != "miss"]
    assert kicks  # it found the ball and kicked it, from the welcome's reach window
