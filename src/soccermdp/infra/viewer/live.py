"""The live viewer: a :class:`~soccermdp.domain.sim.match.MatchSink` that streams to browsers.

Usage (what ``soccermdp match --view`` does)::

    viewer = start_live_viewer(port=0)        # serving now; raises PortError if the port is taken
    print(f"viewer: {viewer.url}")
    try:
        run_match(config, start, brains, [*sinks, viewer.sink], names, streams)
    finally:
        viewer.close()

The sink paces the match: its ``frame`` returns when that frame is due at the
page's chosen speed (1x, 2x, 10x, or max: no waiting), blocks while the page
has paused, and lets one frame through per step.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

from soccermdp.domain.sim.match import Decision, MatchHeader, MatchResult
from soccermdp.domain.sim.state import Event, SimState
from soccermdp.infra.viewer import adapter
from soccermdp.infra.viewer.pacing import Pacer
from soccermdp.infra.viewer.server import LiveHub, ViewerServer


class LiveSink:
    """Streams a match to every connected page and paces the match loop (see :class:`Pacer`)."""

    def __init__(self, server: ViewerServer, hub: LiveHub) -> None:
        self._server = server
        self._hub = hub
        self.pacer = hub.pacer

    def start(self, header: MatchHeader) -> None:
        text = adapter.dumps(adapter.header_message(header))
        self._server.call(lambda: self._hub.publish_header(text))

    def frame(self, state: SimState) -> None:
        text = adapter.dumps(adapter.frame_message(state))
        self._server.call(lambda: self._hub.publish_frame(text))
        self.pacer.wait(state.time)

    def events(self, events: Sequence[Event]) -> None:
        texts = [adapter.dumps(m) for m in adapter.event_messages(events)]
        self._server.call(lambda: self._hub.publish_events(texts))

    def decisions(self, time: float, decisions: Sequence[Decision]) -> None:
        text = adapter.dumps(adapter.decisions_message(time, decisions))
        self._server.call(lambda: self._hub.publish_decisions(text))

    def flush(self) -> None:
        return None

    def finish(self, result: MatchResult) -> None:
        text = adapter.dumps(adapter.end_message(result))
        self._server.call(lambda: self._hub.publish_end(text))


@dataclass(frozen=True)
class LiveViewer:
    """A running live viewer: its URL, the sink to add to the match, and ``close``."""

    url: str
    port: int
    sink: LiveSink
    server: ViewerServer
    hub: LiveHub

    def connected(self) -> int:
        """How many pages are connected now."""
        return len(self.hub.clients)

    def wait_for_page(self, timeout: float) -> bool:
        """Block until at least one page is connected (True) or ``timeout`` s passed (False)."""
        deadline = time.monotonic() + timeout
        while self.connected() == 0:
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.02)
        return True

    def close(self) -> None:
        """Stop pacing (the match runs free) and stop the server."""
        self.sink.pacer.close()
        self.server.close()


def start_live_viewer(port: int = 0, speed: float = 1.0, paused: bool = False) -> LiveViewer:
    """Serve the live viewer on 127.0.0.1:``port`` (0: any free port) from a background thread.

    ``speed`` (1, 2, 10, or 0 for as fast as possible) and ``paused`` set the
    pacing until the page changes them.  Raises
    :class:`~soccermdp.infra.viewer.server.PortError`, an
    :class:`~soccermdp.errors.InputError` on ``--port``, when the port cannot be bound.
    """
    pacer = Pacer(speed, paused)
    hub = LiveHub(pacer)
    server = ViewerServer(hub.handle, port)
    return LiveViewer(server.url, server.port, LiveSink(server, hub), server, hub)
