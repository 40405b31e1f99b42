"""Engine speed: simulated seconds per wall second, headless whole matches, one core.

    .venv/bin/python benchmarks/bench_engine.py                 # scripted brains: the engine's own cost
    .venv/bin/python benchmarks/bench_engine.py --home mdp --away mdp --runs 3
    .venv/bin/python benchmarks/bench_engine.py --home dominant --away dominant --field spl2023   # 7 v 7

Each run plays a whole match (INITIAL, READY, SET, both halves) and reports
simulated time / wall time; the table shows every run and the median.  The
scripted brains are nearly free, so their figure is the engine's ceiling
(physics, referee, perception, match loop, and the log when ``--log``).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")


from soccermdp.domain.config import preset
from soccermdp.domain.frame import Pose, wrap_angle
from soccermdp.domain.sim.match import LocalBrains, MatchConfig, MatchSink, match_streams, run_match
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.scenario import initial_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import (
    STAND,
    Annotation,
    Brain,
    GamePhase,
    KickCommand,
    Perception,
    RobotCommand,
    RobotKey,
)
from soccermdp.infra.machine import describe


def _walk_to(me: Pose, x: float, y: float, heading: float) -> RobotCommand:
    dx, dy = x - me.x, y - me.y
    c, s = math.cos(me.theta), math.sin(me.theta)
    return RobotCommand(
        2.0 * (c * dx + s * dy), 2.0 * (-s * dx + c * dy), 2.0 * wrap_angle(heading - me.theta)
    )


class ScriptedChaser:
    """Goes behind the ball and shoots at the goal centre; READY: to the suggested pose."""

    def __init__(self, goalie: bool) -> None:
        self.goalie = goalie

    def think(self, p: Perception) -> tuple[RobotCommand, Annotation]:
        me = p.me.pose
        if p.phase is GamePhase.READY and p.ready_pose is not None:
            r = p.ready_pose
            return _walk_to(me, r.x, r.y, r.theta), Annotation("P")
        if p.phase is not GamePhase.PLAYING or p.ball is None:
            return STAND, Annotation("G" if self.goalie else "K")
        b = p.ball
        if self.goalie:
            return _walk_to(me, -2.7, max(-0.6, min(0.6, b.y)), 0.0), Annotation("G")
        heading = math.atan2(-b.y, 3.0 - b.x)
        tx, ty = b.x - 0.196 * math.cos(heading), b.y - 0.196 * math.sin(heading)
        if math.hypot(me.x - tx, me.y - ty) < 0.04 and abs(wrap_angle(heading - me.theta)) < 0.15:
            return RobotCommand(kick=KickCommand(3.0)), Annotation("K")
        return _walk_to(me, tx, ty, heading), Annotation("K")


class TimedBrains(LocalBrains):
    """Local brains that add up the wall and CPU time spent thinking (to separate engine and brains)."""

    def __init__(self, brains: dict[RobotKey, Brain]) -> None:
        super().__init__(brains)
        self.seconds = 0.0
        self.cpu = 0.0

    def think(self, requests: Sequence[tuple[RobotKey, Perception]]) -> list[tuple[RobotCommand, Annotation]]:
        t0, c0 = time.perf_counter(), time.process_time()
        out = super().think(requests)
        self.seconds += time.perf_counter() - t0
        self.cpu += time.process_time() - c0
        return out


def one_run(
    args: argparse.Namespace, seed: int
) -> tuple[float, float, float, float, float, float, tuple[int, int]]:
    p = preset(args.field)
    spec = sim_spec(p, args.robots)
    config = MatchConfig(spec, noise_profile(args.noise), args.duration, seed)
    start = initial_state(spec, args.duration)
    keys = tuple(r.key for r in start.robots)
    streams = match_streams(seed, keys)
    brains: dict[RobotKey, Brain] = {}
    for k in keys:
        name = args.home if k.side.value == "home" else args.away
        if name is None:
            brains[k] = ScriptedChaser(k.number == 1)
        else:
            from soccermdp.domain.teams.registry import get_team

            brains[k] = get_team(name).make(k.number, p, streams.brains[k])
    sinks: list[MatchSink] = []
    tmp = None
    if args.log:
        from soccermdp.infra.matchlog import LogWriter

        tmp = tempfile.NamedTemporaryFile(suffix=".jsonl.gz", delete=False)  # noqa: SIM115
        tmp.close()
        sinks.append(LogWriter(tmp.name))
    pool = TimedBrains(brains)
    t0, c0, s0 = time.perf_counter(), time.process_time(), os.times().system
    result = run_match(config, start, pool, sinks, streams=streams)
    wall, cpu, sys_s = time.perf_counter() - t0, time.process_time() - c0, os.times().system - s0
    if tmp is not None:
        Path(tmp.name).unlink()
    return result.sim_time, wall, cpu, sys_s, pool.seconds, pool.cpu, result.score


def machine() -> str:
    """This machine, in the line every benchmark table prints (:mod:`soccermdp.infra.machine`)."""
    return describe("numpy", "pymunk")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--home", default=None, help="registry team for HOME (default: scripted chaser)")
    ap.add_argument("--away", default=None, help="registry team for AWAY (default: scripted chaser)")
    ap.add_argument("--duration", type=float, default=120.0, help="playing time per match, s (default 120)")
    ap.add_argument("--runs", type=int, default=5, help="matches (default 5); the median is reported")
    ap.add_argument("--noise", default="realistic", help="noise profile (default realistic)")
    ap.add_argument("--log", action="store_true", help="also write the match log (to a temporary file)")
    ap.add_argument("--field", default="spl2009", help="field preset (default spl2009)")
    ap.add_argument("--robots", type=int, default=None, help="robots a team (default: the preset's)")
    args = ap.parse_args(argv)
    if args.robots is None:
        args.robots = preset(args.field).robots_per_team
    if hasattr(os, "sched_setaffinity"):
        with contextlib.suppress(OSError):
            os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    label = f"{args.home or 'scripted'} v {args.away or 'scripted'}"
    print(f"machine: {machine()}")
    print(
        f"match:   {label}, {args.field} {args.robots} v {args.robots}, {args.duration:g} s playing time, "
        f"noise {args.noise}, "
        f"physics 100 Hz, decisions 10 Hz, log {'on' if args.log else 'off'}"
    )
    print()
    warm = argparse.Namespace(**{**vars(args), "duration": 2.0})
    one_run(warm, seed=0)  # not timed: imports, numba compilation, caches
    print(
        f"{'run':>4} {'sim s':>8} {'wall s':>8} {'cpu s':>7} {'sys s':>6} {'brains s':>9} {'brains cpu':>10} "
        f"{'x real (wall)':>14} {'x real (cpu)':>13} {'engine only':>12} {'(cpu)':>6} {'score':>6}"
    )
    ratios, cpus, engines, engine_cpus = [], [], [], []
    for i in range(args.runs):
        sim, wall, cpu, sys_s, brain, brain_cpu, score = one_run(args, seed=i + 1)
        ratios.append(sim / wall)
        cpus.append(sim / cpu)
        engines.append(sim / max(1e-9, wall - brain))
        engine_cpus.append(sim / max(1e-9, cpu - brain_cpu))
        print(
            f"{i + 1:>4} {sim:>8.1f} {wall:>8.2f} {cpu:>7.2f} {sys_s:>6.2f} {brain:>9.2f} {brain_cpu:>10.2f} "
            f"{ratios[-1]:>14.0f} {cpus[-1]:>13.0f} {engines[-1]:>12.0f} {engine_cpus[-1]:>6.0f} "
            f"{score[0]:>3}:{score[1]:<2}"
        )
    print(
        f"{'med.':>4} {'':>8} {'':>8} {'':>7} {'':>6} {'':>9} {'':>10} {statistics.median(ratios):>14.0f} "
        f"{statistics.median(cpus):>13.0f} {statistics.median(engines):>12.0f} "
        f"{statistics.median(engine_cpus):>6.0f}"
    )
    print(
        "\nx real = simulated s / wall s; cpu: / process CPU s (sys: the system part of it);"
        " engine only: wall s minus time in the brains, (cpu): CPU s minus the brains' CPU s"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
