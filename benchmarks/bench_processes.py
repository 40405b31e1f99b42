"""Robots in their own processes: lock-step match speed and command round trip on loopback.

    .venv/bin/python benchmarks/bench_processes.py [--runs 3] [--duration 120] [--team mdp]

A 3 v 3 spl2009 match with 6 robot processes (``soccermdp robot``) in lock-step:
simulated seconds per wall second (process start-up and handshakes excluded),
beside the same match with in-process brains as the reference, and the median
command round trip: wall time from sending a perception to receiving its
command, for a brain that answers at once (``tests.infra.brains:echo``: the
transport alone) and for the team's real brain (transport plus thinking).
The machine has the cores it has: 6 robot processes and the engine share them.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from soccermdp.domain.config import preset
from soccermdp.domain.sim.match import LocalBrains, MatchConfig, match_streams, run_match
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.scenario import initial_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import Brain, RobotKey, Side
from soccermdp.domain.teams.registry import get_team
from soccermdp.infra.machine import describe
from soccermdp.infra.process_match import remote_team_pool
from soccermdp.infra.remote_brains import Timing

ROOT = Path(__file__).resolve().parents[1]
ROBOT_PATH = os.pathsep.join([str(ROOT), str(ROOT / "src")])


class _Clock:
    """A sink noting when the match ended (before the pool waits for its processes to exit)."""

    def __init__(self) -> None:
        self.end = 0.0

    def start(self, header: object) -> None: ...

    def frame(self, state: object) -> None: ...

    def events(self, events: object) -> None: ...

    def decisions(self, time: float, decisions: object) -> None: ...

    def flush(self) -> None: ...

    def finish(self, result: object) -> None:
        self.end = time.perf_counter()


def one_match(
    team: str, duration: float, seed: int, processes: bool, away: str | None = None
) -> tuple[float, list[float]]:
    """(simulated s per wall s, round trips in s) of one match (``away``: another team for away)."""
    p = preset("spl2009")
    spec = sim_spec(p, None)
    config = MatchConfig(spec, noise_profile("perfect"), duration, seed)
    start = initial_state(spec, duration)
    keys = tuple(r.key for r in start.robots)
    streams = match_streams(seed, keys)
    if processes:
        os.environ["PYTHONPATH"] = ROBOT_PATH
        pool = remote_team_pool(keys, {Side.HOME: team, Side.AWAY: away or team}, config, Timing(timeout=1.0))
        clock = _Clock()
        t = time.perf_counter()
        result = run_match(config, start, pool, [pool.news, clock], streams=streams)
        wall = clock.end - t
        trips = [x for v in pool.think_times.values() for x in v]
        return result.sim_time / wall, trips
    factory = get_team(team).make  # in process: a registered team
    brains: dict[RobotKey, Brain] = {k: factory(k.number, p, streams.brains[k]) for k in keys}
    t = time.perf_counter()
    result = run_match(config, start, LocalBrains(brains), [], streams=streams)
    return result.sim_time / (time.perf_counter() - t), []


def single_round_trips(n: int) -> tuple[list[float], list[float]]:
    """One echo robot process: engine-side exchange times and server-measured round trips (s)."""
    from soccermdp.domain.frame import Point, Pose
    from soccermdp.domain.sim.types import GamePhase, Perception, SeenRobot
    from soccermdp.infra.remote_brains import launch_robot
    from soccermdp.infra.robot_server import RobotServer, new_token

    key = RobotKey(Side.HOME, 1)
    tokens = {Side.HOME: new_token(), Side.AWAY: new_token()}
    server = RobotServer({key}, tokens, {"preset": "spl2009"})
    host, port = server.start()
    os.environ["PYTHONPATH"] = ROBOT_PATH
    proc = launch_robot(host, port, key, "tests.infra.brains:echo", tokens[Side.HOME])
    try:
        server.wait_for({key}, 60.0)
        me = SeenRobot(1, Pose(-2.7, 0.0, 0.0), goalie=True)
        opp = tuple(SeenRobot(i, Pose(1.0 + 0.3 * i, 0.2, 3.1)) for i in (1, 2, 3))
        per = Perception(0.0, GamePhase.PLAYING, me, (me, me), opp, Point(0.1, 0.2), Point(0.0, 0.0), False)
        engine: list[float] = []
        wire: list[float] = []
        for seq in range(1, n + 1):
            t = time.perf_counter()
            reply = server.exchange({key: per}, seq, 2.0)
            engine.append(time.perf_counter() - t)
            wire.append(reply[key].think_time)
        return engine, wire
    finally:
        server.stop()
        proc.wait(10)


def machine() -> str:
    """This machine, in the line every benchmark table prints (:mod:`soccermdp.infra.machine`)."""
    return describe("numpy")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--duration", type=float, default=120.0, help="playing time per match, s")
    ap.add_argument("--team", default="mdp", help="registered team for both sides (default mdp)")
    args = ap.parse_args()
    print(f"machine: {machine()}")
    print(
        f"3 v 3 spl2009, {args.duration:g} s playing time, perfect noise, lock-step, median of {args.runs}\n"
    )
    print("| brains | where | x real time (median) | runs | median round trip (ms) | p90 (ms) |")
    print("|---|---|---:|---|---:|---:|")
    rows: list[tuple[str, bool, str | None]] = [
        (args.team, False, None),
        (args.team, True, None),
        ("tests.infra.brains:echo", True, None),
    ]
    if args.team == "mdp":
        rows.append(("mdp", True, "tests.infra.brains:mdp_but_3_silent"))
    medians: dict[tuple[str, bool, str | None], float] = {}
    for team, processes, away in rows:
        speeds: list[float] = []
        trips: list[float] = []
        for r in range(args.runs):
            s, t = one_match(team, args.duration, 100 + r, processes, away)
            speeds.append(s)
            trips += t
        medians[(team, processes, away)] = statistics.median(speeds)
        where = "6 robot processes" if processes else "in-process (reference)"
        if away is not None:
            where += ", away 3 silent"
        rt = f"{1e3 * statistics.median(trips):.3f}" if trips else "-"
        p90 = f"{1e3 * float(np.quantile(trips, 0.9)):.3f}" if trips else "-"
        runs = ", ".join(f"{s:.0f}" for s in speeds)
        print(f"| {team} | {where} | {statistics.median(speeds):.0f} | {runs} | {rt} | {p90} |")
    silent = medians.get(("mdp", True, "tests.infra.brains:mdp_but_3_silent"))
    if silent is not None:
        print(
            f"\none silent robot (shook hands, never answers; think timeout 1 s): "
            f"{silent / medians[('mdp', True, None)]:.2f} of the speed with all six answering"
        )
    engine, wire = single_round_trips(2000)
    print(
        f"\none echo robot process, 2000 exchanges: median {1e3 * statistics.median(engine):.3f} ms "
        f"as the engine sees it (thread hop included), {1e3 * statistics.median(wire):.3f} ms on the wire "
        f"(server: perception sent -> command received); p90 {1e3 * float(np.quantile(engine, 0.9)):.3f} ms"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
