"""``soccermdp match`` and ``soccermdp teams``: headless matches from the command line.

Every user mistake (unknown team, field or noise profile, bad duration, bad
scenario, unwritable log) becomes an :class:`InputError` naming it; ``cli.py``
prints it on one line and exits 2.  Teams come from
``soccermdp.domain.teams.registry`` (imported lazily); tests pass their own
``resolve`` function instead.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from soccermdp.domain.config import Preset, preset
from soccermdp.domain.sim.match import (
    BrainPool,
    LocalBrains,
    MatchConfig,
    MatchResult,
    MatchSink,
    MatchStreams,
    check_placement,
    match_start,
    match_streams,
    run_match,
)
from soccermdp.domain.sim.noise import PROFILES, noise_profile
from soccermdp.domain.sim.scenario import parse_scenario, scenario_state
from soccermdp.domain.sim.spec import check_duration, check_robots, sim_spec
from soccermdp.domain.sim.state import SimState
from soccermdp.domain.sim.types import Brain, BrainFactory, RobotKey, Side
from soccermdp.errors import InputError

if TYPE_CHECKING:
    from soccermdp.infra.process_match import ProcessPool


class TeamFactory(Protocol):
    """What the match needs of a registered team (``TeamSpec`` of the registry)."""

    @property
    def name(self) -> str: ...

    @property
    def description(self) -> str: ...

    @property
    def make(self) -> BrainFactory: ...


Resolver = Callable[[str], TeamFactory]


def registry_teams() -> list[TeamFactory]:
    """The built-in teams and every installed plugin team (lazy import: the engine needs no teams)."""
    try:
        from soccermdp.infra.team_loader import all_teams
    except ImportError as exc:
        raise InputError("teams", f"the team registry is not available ({exc})") from None
    return list(all_teams())


def registry_resolve(name: str) -> TeamFactory:
    """The team ``name`` names: built-in, ``mdp@gamma=0.8``, ``package.module:factory`` or installed."""
    try:
        from soccermdp.infra.team_loader import resolve_team
    except ImportError as exc:
        raise InputError("teams", f"the team registry is not available ({exc})") from None
    return resolve_team(name)


def _read_scenario(path: str) -> Any:
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except FileNotFoundError:
        raise InputError("--scenario", f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError("--scenario", f"{path}: is a directory, not a file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError("--scenario", f"{path}: cannot read ({exc})") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError("--scenario", f"{path}: invalid JSON at line {exc.lineno}: {exc.msg}") from None
    except RecursionError:
        raise InputError("--scenario", f"{path}: JSON nested too deeply") from None


def match_config(
    field: str, noise: str, duration: float, seed: int, robots: int | None = None, placement: float = 0.0
) -> tuple[Preset, MatchConfig]:
    """The field preset and the match configuration of ``soccermdp match``'s options, checked once
    for every caller (the CLI, the tournament): an :class:`InputError` names the option."""
    p = preset(field, "--field")
    profile = noise_profile(noise, "--noise")
    d = check_duration(float(duration), "--duration")
    n = None if robots is None else check_robots(robots, "--robots")
    if seed < 0:
        raise InputError("--seed", f"must be >= 0, got {seed}")
    sd = check_placement(placement, "--placement")
    return p, MatchConfig(sim_spec(p, n), profile, d, seed, preset_name=p.name, placement=sd)


@dataclass(frozen=True, slots=True)
class MatchSetup:
    """A match ready to run: its world and configuration, its start, its seed streams."""

    preset: Preset
    config: MatchConfig
    start: SimState
    streams: MatchStreams

    @property
    def keys(self) -> tuple[RobotKey, ...]:
        return tuple(r.key for r in self.start.robots)

    def local_brains(self, home: TeamFactory, away: TeamFactory) -> LocalBrains:
        """One in-process brain per robot, each from its own seed stream."""
        brains: dict[RobotKey, Brain] = {}
        for k in self.keys:
            team = home if k.side is Side.HOME else away
            brains[k] = team.make(k.number, self.preset, self.streams.brains[k])
        return LocalBrains(brains)


def match_setup(p: Preset, config: MatchConfig, start: SimState | None = None) -> MatchSetup:
    """The match of ``config`` from ``start`` (default: the standard start, :func:`match_start`)."""
    start = match_start(config) if start is None else start
    return MatchSetup(p, config, start, match_streams(config.seed, tuple(r.key for r in start.robots)))


def play(args: argparse.Namespace, resolve: Resolver | None = None) -> MatchResult:
    """Set up and play the match ``args`` describe (raises :class:`InputError` on bad input)."""
    resolve = resolve if resolve is not None else registry_resolve
    scenario = None
    if args.scenario is not None:
        try:
            scenario = parse_scenario(_read_scenario(args.scenario))
        except InputError as exc:
            if exc.key.startswith("--scenario"):
                raise
            raise InputError(f"--scenario {args.scenario}: {exc.key}", exc.problem) from None
    n = args.robots
    if n is None and scenario is not None:
        sizes = [len(t) for t in (scenario.home, scenario.away) if t is not None]
        n = max(sizes) if sizes else None
    p, config = match_config(args.field, args.noise, args.duration, args.seed, n, args.placement)
    home, away = resolve(args.home), resolve(args.away)
    start = None
    if scenario is not None:
        if config.placement > 0.0:
            raise InputError("--placement", "places robots for the standard start; a --scenario fixes them")
        try:
            start = scenario_state(config.spec, scenario, config.duration)
        except InputError as exc:
            raise InputError(f"--scenario {args.scenario}: {exc.key}", exc.problem) from None
        if start.game.clock >= start.game.half_duration:
            raise InputError(
                f"--scenario {args.scenario}: clock", "must be less than the half's playing time"
            )
    setup = match_setup(p, config, start)
    duration = config.duration
    sinks: list[MatchSink] = []
    if args.log is not None:
        from soccermdp.infra.matchlog import LogWriter

        try:
            sinks.append(LogWriter(args.log))
        except OSError as exc:
            raise InputError("--log", f"{args.log}: cannot write ({exc.strerror or exc})") from None
    keys = setup.keys
    remote = getattr(args, "processes", False) or getattr(args, "remote_robots", False)
    realtime = getattr(args, "realtime", False)
    if realtime and not remote:
        raise InputError(
            "--realtime", "needs --processes (or --remote-robots): robots in their own processes"
        )
    pool: BrainPool
    if remote:
        remote_pool = _remote_pool(args, keys, (home.name, away.name), config)
        sinks.append(remote_pool.news)  # game messages to the robots, the log's lines to observers
        pool = remote_pool
    else:
        pool = setup.local_brains(home, away)
    closers: list[Callable[[], None]] = []
    try:
        if sys.stderr.isatty() and not getattr(args, "view", False):
            progress = ProgressSink(duration, sys.stderr)
            closers.append(progress.close)
            sinks.append(progress)
        if realtime:
            from soccermdp.infra.viewer.pacing import Pacer

            sinks.append(_PacingSink(Pacer(1.0)))
        if getattr(args, "view", False):
            from soccermdp.infra.viewer import start_live_viewer

            viewer = start_live_viewer(port=args.port)
            closers.append(viewer.close)
            print(f"soccermdp match: viewer at {viewer.url}", file=sys.stderr, flush=True)
            sinks.append(viewer.sink)  # last: its frame() blocks to keep the page's pace
        return run_match(config, setup.start, pool, sinks, (home.name, away.name), setup.streams)
    finally:
        for close in closers:
            close()
        pool.close()  # idempotent: run_match closes it when it finishes


class ProgressSink:
    """A progress bar of the playing time on a terminal (tqdm), updated once per simulated second."""

    def __init__(self, duration: float, stream: Any) -> None:
        from tqdm import tqdm

        self.bar = tqdm(
            total=round(duration), unit="s", desc="playing time", file=stream, dynamic_ncols=True,
            leave=False, bar_format="{desc}: {percentage:3.0f}%|{bar}| {n}/{total} s [{elapsed}<{remaining}]",
        )
        self.half = 0.5 * duration
        self.played = 0
        self.state: Any = None

    def start(self, header: Any) -> None: ...

    def frame(self, state: Any) -> None:
        self.state = state

    def events(self, events: Any) -> None: ...

    def decisions(self, time: float, decisions: Any) -> None: ...

    def flush(self) -> None:
        g = self.state.game if self.state is not None else None
        if g is None:
            return
        played = int(g.clock + (self.half if g.half == 2 else 0.0))
        if played > self.played:
            self.bar.update(played - self.played)
            self.bar.set_postfix_str(f"{g.score_home}-{g.score_away}", refresh=False)
            self.played = played

    def finish(self, result: Any) -> None:
        self.close()

    def close(self) -> None:
        self.bar.close()


class _PacingSink:
    """Keeps a match at 1x the wall clock (real-time mode)."""

    def __init__(self, pacer: Any) -> None:
        self.pacer = pacer

    def start(self, header: Any) -> None: ...

    def frame(self, state: Any) -> None:
        self.pacer.wait(state.time)

    def events(self, events: Any) -> None: ...

    def decisions(self, time: float, decisions: Any) -> None: ...

    def flush(self) -> None: ...

    def finish(self, result: Any) -> None:
        self.pacer.close()


def _remote_pool(
    args: argparse.Namespace,
    keys: tuple[RobotKey, ...],
    names: tuple[str, str],
    config: MatchConfig,
) -> ProcessPool:
    from soccermdp.infra.process_match import remote_team_pool
    from soccermdp.infra.remote_brains import Timing

    if not math.isfinite(args.think_timeout) or args.think_timeout <= 0.0:
        raise InputError(
            "--think-timeout", f"must be a finite number of seconds > 0, got {args.think_timeout!r}"
        )
    if not math.isfinite(args.cpu_factor) or args.cpu_factor < 0.0:
        raise InputError(
            "--cpu-factor", f"must be a finite number >= 0 (0: thinking is free), got {args.cpu_factor!r}"
        )
    if not 0 <= args.robot_port < 65536:
        raise InputError("--robot-port", f"{args.robot_port} is not a TCP port")
    return remote_team_pool(
        keys,
        {Side.HOME: names[0], Side.AWAY: names[1]},
        config,
        Timing(args.think_timeout, args.cpu_factor),
        args.robot_host,
        args.robot_port,
        launch=not args.remote_robots,
        realtime=args.realtime,
    )


def result_json(r: MatchResult, args: argparse.Namespace) -> dict[str, Any]:
    return {
        "home": r.home,
        "away": r.away,
        "score": list(r.score),
        "duration": r.duration,
        "seed": r.seed,
        "noise": args.noise,
        "field": args.field,
        "sim_time": round(r.sim_time, 3),
        "goals": [
            {
                "t": round(e.time, 3),
                "side": e.side.value if e.side else None,
                "own_goal": e.detail == "own_goal",
            }
            for e in r.events
            if e.kind == "goal"
        ],
        "log": args.log,
    }


def cmd_match(args: argparse.Namespace, resolve: Resolver | None = None) -> int:
    r = play(args, resolve)
    if args.json:
        json.dump(result_json(r, args), sys.stdout, allow_nan=False)
        sys.stdout.write("\n")
    else:
        print(
            f"{r.home} {r.score[0]} - {r.score[1]} {r.away}   (home - away; {r.duration:g} s playing time, "
            f"{r.sim_time:.1f} s simulated, seed {r.seed}, noise {args.noise}, field {args.field})"
        )
    return 0


def cmd_teams(args: argparse.Namespace) -> int:
    from soccermdp.domain.teams.registry import list_aliases

    for t in registry_teams():
        print(f"{t.name:16s} {t.description}")
    for a in list_aliases():  # stable names, listed last: a tournament of "all teams" leaves them out
        print(f"{a.name:16s} {a.description}")
    return 0


EXIT_USAGE = 2


def guarded(command: str, fn: Callable[[argparse.Namespace], int], args: argparse.Namespace) -> int:
    """Run ``fn``; a user mistake prints ``soccermdp <command>: error: <what>`` and exits 2."""
    try:
        return fn(args)
    except InputError as exc:
        message = str(exc).replace("\r", "\\r").replace("\n", "\\n")  # always one line
        print(f"soccermdp {command}: error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE) from None


def add_parser(sub: Any) -> None:
    """Add ``match`` and ``teams`` to the subcommand parser of ``cli.build_parser``."""
    p = sub.add_parser("match", help="play a headless match and print the result")
    p.add_argument(
        "--home", required=True, help="home team: `soccermdp teams`, or package.module:factory"
    )
    p.add_argument("--away", required=True, help="away team")
    p.add_argument("--seed", type=int, default=0, help="match seed (default 0)")
    p.add_argument(
        "--duration", type=float, default=600.0, help="playing time in s, both halves (default 600)"
    )
    p.add_argument(
        "--noise", default="perfect", help=f"noise profile: {', '.join(PROFILES)} (default perfect)"
    )
    p.add_argument("--field", default="spl2009", help="field preset (default spl2009)")
    p.add_argument("--robots", type=int, default=None, help="robots per team (default: the preset's)")
    p.add_argument(
        "--placement",
        type=float,
        default=0.0,
        help="scatter (m) of where the referee puts the robots down at the start, drawn from the seed "
        "(default 0; with perfect noise, what makes seeds play different matches)",
    )
    p.add_argument("--scenario", default=None, help="start from this situation (JSON file)")
    p.add_argument("--log", default=None, help="write the match log here (gzip'd JSON lines)")
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    p.add_argument("--view", action="store_true", help="serve the live viewer and print its URL")
    p.add_argument("--port", type=int, default=0, help="viewer port (default: any free port)")
    p.add_argument(
        "--processes", action="store_true", help="every robot thinks in its own OS process, over sockets"
    )
    p.add_argument(
        "--remote-robots",
        action="store_true",
        help="like --processes, but launch nothing: print how to start each robot (e.g. elsewhere)",
    )
    p.add_argument("--robot-host", default="127.0.0.1", help="robot server address (default 127.0.0.1)")
    p.add_argument("--robot-port", type=int, default=0, help="robot server port (default: any free port)")
    p.add_argument(
        "--realtime", action="store_true", help="wall-clock timing: commands take effect when they arrive"
    )
    p.add_argument(
        "--cpu-factor", type=float, default=1.0, help="lock-step: simulated s charged per s of thinking (1)"
    )
    p.add_argument(
        "--think-timeout", type=float, default=1.0, help="lock-step: longest wait for a robot's answer, s (1)"
    )
    p.set_defaults(run=lambda a: guarded("match", cmd_match, a))
    p = sub.add_parser("teams", help="list the registered teams")
    p.set_defaults(run=lambda a: guarded("teams", cmd_teams, a))


def main(argv: Sequence[str], resolve: Resolver) -> int:
    """``soccermdp match ...`` with a custom team resolver (tests, scripts)."""
    from soccermdp.infra.cli import build_parser

    args = build_parser().parse_args(list(argv))
    if args.command != "match":
        return int(args.run(args))
    return guarded("match", lambda a: cmd_match(a, resolve), args)
