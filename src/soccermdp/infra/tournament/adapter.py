"""The tournament's only coupling to the simulator, the team registry and ``soccermdp match``.

:func:`play` must play exactly the match ``soccermdp match`` plays for the
same options and seed (the replay guarantee; ``tests/infra/tournament``
checks it against ``soccermdp.infra.match_cli``): both set the match up with
:func:`~soccermdp.infra.match_cli.match_config` and
:func:`~soccermdp.infra.match_cli.match_setup` (preset, noise profile, world,
kick-off state, seed streams, one brain per robot) and differ only in the sinks.
"""

from __future__ import annotations

import os
import re
import socket
import time
from dataclasses import dataclass
from pathlib import Path

from soccermdp import __version__
from soccermdp.domain.sim.match import run_match
from soccermdp.domain.stats import MatchStats, StatsSink
from soccermdp.errors import InputError
from soccermdp.infra.match_cli import match_config, match_setup, registry_resolve, registry_teams
from soccermdp.infra.matchlog import LogWriter
from soccermdp.infra.tournament.plan import MatchOptions, MatchTask


@dataclass(frozen=True, slots=True)
class MatchRecord:
    """A played match: what was asked, what happened, where and how long it took."""

    task: MatchTask
    score: tuple[int, int]
    sim_time: float
    stats: MatchStats
    package_version: str
    #: Wall-clock seconds the match took on its worker.
    wall_time: float
    #: host:pid of the worker process.
    worker: str


def known_teams() -> list[str]:
    """The registered team names."""
    return [t.name for t in registry_teams()]


def check_teams(names: tuple[str, ...]) -> None:
    """An :class:`InputError` on ``--teams`` naming the first team that cannot be resolved.

    Every name is resolved (a ``package.module:factory`` is imported) here, before anything
    is written; workers resolve it again, so the module must be importable there too.
    """
    for n in names:
        try:
            registry_resolve(n)
        except InputError as exc:
            raise InputError("--teams", exc.problem) from None


def check_options(options: MatchOptions) -> None:
    """Reject options ``soccermdp match`` would reject, before anything is played or written."""
    o = options
    match_config(o.field, o.noise, o.duration, 0, o.robots, o.placement)


_UNSAFE = re.compile(r"[^A-Za-z0-9._@=,+-]")


def log_name(task: MatchTask) -> str:
    """The file name of ``task``'s match log: pairing, match index and seed (unique in a tournament)."""
    a, b = (_UNSAFE.sub("_", t) for t in (task.team_a, task.team_b))
    return f"{a}_v_{b}_{task.index:04d}_{task.seed}.jsonl.gz"


def check_log_dir(path: str | Path) -> Path:
    """``path`` if it is (or can be made) a writable directory for match logs, else an InputError."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError("--logs", f"{path}: exists and is not a directory")
    probe = p
    while not probe.exists():
        probe = probe.parent
    if not probe.is_dir() or not os.access(probe, os.W_OK | os.X_OK):
        raise InputError("--logs", f"{path}: cannot write there")
    return p


def play(task: MatchTask, log_dir: str | None = None) -> MatchRecord:
    """Play ``task`` (the same match as ``soccermdp match`` with ``task.match_argv()``).

    With ``log_dir`` the match log is written there as :func:`log_name`: into a hidden
    temporary file first, renamed when the match is over, so a file of that name is always a
    finished log (a worker killed mid-match leaves only its temporary file).
    """
    t0 = time.perf_counter()
    o = task.options
    p, config = match_config(o.field, o.noise, o.duration, task.seed, o.robots, o.placement)
    home, away = registry_resolve(task.home), registry_resolve(task.away)
    setup = match_setup(p, config)
    sink = StatsSink()
    sinks: list[StatsSink | LogWriter] = [sink]
    final = part = None
    if log_dir is not None:
        final = Path(log_dir) / log_name(task)
        part = final.with_name(f".{final.name}.{os.getpid()}.partial")
        sinks.append(LogWriter(part))
    pool = setup.local_brains(home, away)
    result = run_match(config, setup.start, pool, sinks, (home.name, away.name), setup.streams)
    if final is not None and part is not None:
        os.replace(part, final)
    assert sink.stats is not None
    return MatchRecord(
        task,
        result.score,
        result.sim_time,
        sink.stats,
        __version__,
        time.perf_counter() - t0,
        f"{socket.gethostname()}:{os.getpid()}",
    )
