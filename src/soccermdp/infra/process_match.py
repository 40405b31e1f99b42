"""Matches whose robots each think in their own OS process, over the robot protocol.

:func:`remote_team_pool` starts the engine's :class:`RobotServer`, makes each
team's secret token, launches one ``soccermdp robot`` process per robot
(unless the robots are remote: then it prints how to start them) and waits
until every robot has shaken hands.  The returned pool plugs into
``run_match`` in place of in-process brains.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from typing import IO

import numpy as np

from soccermdp.domain.sim.types import Annotation, Perception, RobotCommand, RobotKey, Side
from soccermdp.errors import InputError
from soccermdp.infra.remote_brains import RealtimeBrains, RemoteBrains, Timing, launch_robot
from soccermdp.infra.robot_server import RobotServer, ServerConfig, new_token


class ProcessPool:
    """A remote brain pool that also owns the robot processes it launched."""

    def __init__(
        self,
        inner: RemoteBrains,
        processes: list[subprocess.Popen[bytes]],
        stderr_files: list[IO[bytes]],
    ) -> None:
        self.inner = inner
        self.server = inner.server
        self.processes = processes
        self.stderr_files = stderr_files

    def think(self, requests: Sequence[tuple[RobotKey, Perception]]) -> list[tuple[RobotCommand, Annotation]]:
        return self.inner.think(requests)

    def delays(self) -> list[float]:
        return self.inner.delays()

    @property
    def think_times(self) -> dict[RobotKey, list[float]]:
        return self.inner.think_times

    def close(self) -> None:
        self.inner.close()  # the server says bye: robot processes exit on their own
        deadline = time.monotonic() + 5.0
        for p in self.processes:
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        for f in self.stderr_files:
            f.close()


def robot_seeds(seed: int, keys: Sequence[RobotKey]) -> dict[str, int]:
    """A brain seed for every robot, derived from the match seed (sent in the welcome)."""
    kids = np.random.SeedSequence([seed, 0x50C]).spawn(len(keys))
    return {
        f"{k.side.value}-{k.number}": int(s.generate_state(1, np.uint64)[0] >> np.uint64(1))
        for k, s in zip(keys, kids, strict=True)
    }


def remote_team_pool(
    keys: Sequence[RobotKey],
    teams: dict[Side, str],
    preset_name: str,
    seed: int,
    timing: Timing,
    decision_period: float,
    host: str = "127.0.0.1",
    port: int = 0,
    launch: bool = True,
    join_timeout: float | None = None,
    realtime: bool = False,
) -> ProcessPool:
    """Serve the match's robots and (by default) launch a process for each of them."""
    tokens = {Side.HOME: new_token(), Side.AWAY: new_token()}
    welcome = {
        "preset": preset_name,
        "decision_period": decision_period,
        "timing": "realtime" if realtime else "lockstep",
        "seeds": robot_seeds(seed, keys),
    }
    server = RobotServer(
        set(keys), tokens, welcome, ServerConfig(host=host, port=port, late_answers=realtime)
    )
    try:
        bound_host, bound_port = server.start()
    except OSError as exc:
        raise InputError("--robot-port", f"cannot listen on {host}:{port} ({exc.strerror or exc})") from None
    processes: list[subprocess.Popen[bytes]] = []
    errs: list[IO[bytes]] = []
    if launch:
        for k in keys:
            log: IO[bytes] = tempfile.TemporaryFile()  # noqa: SIM115 - lives as long as the pool
            errs.append(log)
            processes.append(
                launch_robot(bound_host, bound_port, k, teams[k.side], tokens[k.side], stderr=log)
            )
    else:
        print(f"robot server listening on {bound_host}:{bound_port}", file=sys.stderr)
        for side in (Side.HOME, Side.AWAY):
            print(
                f"  {side.value} ({teams[side]}): soccermdp robot --team {teams[side]} --side {side.value} "
                f"--id N --host {bound_host} --port {bound_port} --token {tokens[side]}",
                file=sys.stderr,
            )
    if join_timeout is None:  # launched processes start in seconds; people starting robots need longer
        join_timeout = 60.0 if launch else 600.0
    if not server.wait_for(set(keys), join_timeout):
        missing = sorted(f"{k.side.value} {k.number}" for k in set(keys) - server.connected())
        detail = ""
        for p, err in zip(processes, errs, strict=True):
            if p.poll() is not None:
                err.seek(0)
                lines = err.read().decode(errors="replace").strip().splitlines()
                if lines:
                    detail = f" (a robot process said: {lines[-1]})"
                    break
        for p in processes:
            p.kill()
            p.wait()
        for err in errs:
            err.close()
        server.stop("robots missing")
        raise InputError(
            "--processes", f"robots {', '.join(missing)} did not join within {join_timeout:g} s{detail}"
        )
    inner = RealtimeBrains(server, timing) if realtime else RemoteBrains(server, timing)
    return ProcessPool(inner, processes, errs)
