"""Serving a recorded match: ``soccermdp replay LOG``."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from soccermdp.infra.viewer.adapter import ReplayLog, read_replay_log
from soccermdp.infra.viewer.server import ReplaySource, ViewerServer


@dataclass(frozen=True)
class ReplayViewer:
    url: str
    port: int
    log: ReplayLog
    server: ViewerServer

    def close(self) -> None:
        self.server.close()


def start_replay_viewer(log: str | Path | ReplayLog, port: int = 0, speed: float = 1.0) -> ReplayViewer:
    """Serve the replay of ``log`` (a path or a read log) on 127.0.0.1:``port`` from a background thread.

    Raises :class:`~soccermdp.infra.viewer.adapter.LogError` for a file that
    cannot be replayed and :class:`~soccermdp.infra.viewer.server.PortError`
    for a port that cannot be bound.
    """
    rlog = log if isinstance(log, ReplayLog) else read_replay_log(log)
    server = ViewerServer(ReplaySource(rlog, speed).handle, port)
    return ReplayViewer(server.url, server.port, rlog, server)
