"""The viewer's web server: aiohttp in a background thread with its own asyncio loop.

``GET /`` is the page, ``/static/...`` its script and style (shipped in the
package), ``/ws`` the websocket that streams wire messages (:mod:`.adapter`,
:mod:`.wire`).  Two sources feed it:

* :class:`LiveHub` (a live match): the match thread publishes messages; each
  connected page has a writer that sends the newest frame and decisions and
  every event, so a slow page skips frames instead of slowing the match;
* :class:`ReplaySource` (a log): each page gets its own cursor (play, pause,
  step, seek, speed) over the log's lines.

The server binds 127.0.0.1 only; port 0 picks a free port.
"""

from __future__ import annotations

import asyncio
import contextlib
import errno
import threading
import time
from collections.abc import Awaitable, Callable
from importlib import resources
from pathlib import Path
from typing import Any

from aiohttp import WSMsgType, web

from soccermdp.errors import InputError
from soccermdp.infra.viewer.adapter import ReplayLog, dumps
from soccermdp.infra.viewer.pacing import Pacer
from soccermdp.infra.viewer.wire import MAX_SPEED, Command, Status, parse_command

HOST = "127.0.0.1"
#: Events kept for pages that connect mid-match (the feed shows the latest ones).
EVENT_HISTORY = 500


class PortError(InputError):
    """The port cannot be bound: an :class:`InputError` on ``--port`` (one line, exit 2)."""

    def __init__(self, problem: str) -> None:
        super().__init__("--port", problem)


def static_dir() -> Path:
    return Path(str(resources.files("soccermdp.infra.viewer") / "static"))


Handler = Callable[[web.WebSocketResponse], Awaitable[None]]


class ViewerServer:
    """An aiohttp app serving the page and one websocket handler, in its own thread."""

    def __init__(self, ws_handler: Handler, port: int = 0) -> None:
        if not 0 <= port < 65536:
            raise PortError(f"{port} is not a TCP port (0 picks a free one)")
        self._handler = ws_handler
        self.loop = asyncio.new_event_loop()
        self._runner: web.AppRunner | None = None
        self._sockets: set[web.WebSocketResponse] = set()
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self.port = 0
        self._thread = threading.Thread(target=self._run, args=(port,), name="soccermdp-viewer", daemon=True)
        self._thread.start()
        self._ready.wait()
        if self._error is not None:
            self._thread.join()
            raise self._error

    @property
    def url(self) -> str:
        return f"http://{HOST}:{self.port}/"

    def _run(self, port: int) -> None:
        asyncio.set_event_loop(self.loop)
        try:
            self.loop.run_until_complete(self._start(port))
        except OSError as exc:
            if exc.errno == errno.EADDRINUSE:
                self._error = PortError(f"port {port} is already in use")
            elif exc.errno == errno.EACCES:
                self._error = PortError(f"port {port}: permission denied")
            else:
                self._error = PortError(f"port {port}: {exc.strerror or exc}")
        except BaseException as exc:
            self._error = exc
        if self._error is not None:
            self._ready.set()
            self.loop.close()
            return
        self._ready.set()
        try:
            self.loop.run_forever()
        finally:
            self.loop.run_until_complete(self._cleanup())
            self.loop.close()

    async def _start(self, port: int) -> None:
        app = web.Application()
        app.router.add_get("/", self._index)
        app.router.add_get("/ws", self._ws)
        app.router.add_static("/static/", static_dir(), show_index=False)
        runner = web.AppRunner(app, handle_signals=False, access_log=None, shutdown_timeout=1.0)
        await runner.setup()
        site = web.TCPSite(runner, HOST, port)
        try:
            await site.start()
        except BaseException:
            await runner.cleanup()
            raise
        self._runner = runner
        addr: Any = runner.addresses[0]
        self.port = int(addr[1])

    async def _index(self, request: web.Request) -> web.StreamResponse:
        return web.FileResponse(static_dir() / "index.html", headers={"Cache-Control": "no-store"})

    async def _ws(self, request: web.Request) -> web.StreamResponse:
        ws = web.WebSocketResponse(heartbeat=20.0, max_msg_size=1 << 16)
        await ws.prepare(request)
        self._sockets.add(ws)
        try:
            await self._handler(ws)
        finally:
            self._sockets.discard(ws)
        return ws

    async def _cleanup(self) -> None:
        for ws in list(self._sockets):
            with contextlib.suppress(Exception):
                await ws.close()
        if self._runner is not None:
            await self._runner.cleanup()

    def call(self, fn: Callable[[], None]) -> None:
        """Run ``fn`` on the server's loop (from any thread); ignored once closed."""
        with contextlib.suppress(RuntimeError):
            self.loop.call_soon_threadsafe(fn)

    def close(self) -> None:
        """Stop serving and wait for the thread to end (idempotent)."""
        if self._thread.is_alive():
            with contextlib.suppress(RuntimeError):
                self.loop.call_soon_threadsafe(self.loop.stop)
            self._thread.join(timeout=10.0)


# --------------------------------------------------------------------------- live


class _LiveClient:
    """What one page still has to receive (coalesced: only the newest frame and decisions)."""

    def __init__(self) -> None:
        self.wake = asyncio.Event()
        self.queue: list[str] = []  # header, status, events: all of them, in order
        self.frame: str | None = None
        self.decisions: str | None = None


class LiveHub:
    """The live match's side of the server: published messages fan out to every page.

    Methods named ``publish_*`` run on the server loop (via :meth:`ViewerServer.call`).
    """

    def __init__(self, pacer: Pacer) -> None:
        self.pacer = pacer
        self.header: str | None = None
        self.frame: str | None = None
        self.decisions: str | None = None
        self.end: str | None = None
        self.events: list[str] = []
        self.finished = False
        self.clients: set[_LiveClient] = set()
        #: Frames handed to page writers (for the benchmark and tests).
        self.frames_sent = 0

    def status(self) -> str:
        return dumps(Status("live", self.pacer.paused, self.pacer.speed, finished=self.finished).message())

    def _all(self, fn: Callable[[_LiveClient], None]) -> None:
        for c in self.clients:
            fn(c)
            c.wake.set()

    def publish_header(self, text: str) -> None:
        self.header = text
        self.frame = self.decisions = self.end = None
        self.events.clear()
        self.finished = False
        self._all(lambda c: c.queue.extend([text, self.status()]))

    def publish_frame(self, text: str) -> None:
        self.frame = text

        def put(c: _LiveClient) -> None:
            c.frame = text

        self._all(put)

    def publish_decisions(self, text: str) -> None:
        self.decisions = text

        def put(c: _LiveClient) -> None:
            c.decisions = text

        self._all(put)

    def publish_events(self, texts: list[str]) -> None:
        self.events.extend(texts)
        del self.events[:-EVENT_HISTORY]
        self._all(lambda c: c.queue.extend(texts))

    def publish_end(self, text: str) -> None:
        self.end = text
        self.finished = True
        self._all(lambda c: c.queue.extend([text, self.status()]))

    def publish_status(self) -> None:
        s = self.status()
        self._all(lambda c: c.queue.append(s))

    def command(self, c: Command) -> None:
        if c.cmd == "play":
            self.pacer.play()
        elif c.cmd == "pause":
            self.pacer.pause()
        elif c.cmd == "step":
            self.pacer.step()
        elif c.cmd == "speed":
            self.pacer.set_speed(c.value)
        else:
            return  # seek: a live match cannot go back
        self.publish_status()

    async def handle(self, ws: web.WebSocketResponse) -> None:
        client = _LiveClient()
        if self.header is not None:
            client.queue.append(self.header)
        client.queue.append(self.status())
        client.queue.extend(self.events)
        if self.end is not None:
            client.queue.append(self.end)
        client.decisions, client.frame = self.decisions, self.frame
        client.wake.set()
        self.clients.add(client)
        writer = asyncio.ensure_future(self._write(ws, client))
        try:
            async for msg in ws:
                if msg.type is WSMsgType.TEXT:
                    cmd = parse_command(msg.data)
                    if cmd is not None:
                        self.command(cmd)
        finally:
            self.clients.discard(client)
            writer.cancel()
            with contextlib.suppress(asyncio.CancelledError, ConnectionError):
                await writer

    async def _write(self, ws: web.WebSocketResponse, c: _LiveClient) -> None:
        with contextlib.suppress(ConnectionError):
            while not ws.closed:
                await c.wake.wait()
                c.wake.clear()
                queue, c.queue = c.queue, []
                for text in queue:
                    await ws.send_str(text)
                if c.decisions is not None:
                    text, c.decisions = c.decisions, None
                    await ws.send_str(text)
                if c.frame is not None:
                    text, c.frame = c.frame, None
                    await ws.send_str(text)
                    self.frames_sent += 1


# --------------------------------------------------------------------------- replay


class ReplaySource:
    """Serves one log; every page has its own cursor."""

    def __init__(self, log: ReplayLog, speed: float = 1.0) -> None:
        self.log = log
        self.speed = speed

    async def handle(self, ws: web.WebSocketResponse) -> None:
        session = _ReplaySession(self.log, ws, self.speed)
        player = asyncio.ensure_future(session.play_loop())
        try:
            async for msg in ws:
                if msg.type is WSMsgType.TEXT:
                    cmd = parse_command(msg.data)
                    if cmd is not None:
                        await session.command(cmd)
        finally:
            player.cancel()
            with contextlib.suppress(asyncio.CancelledError, ConnectionError):
                await player


class _ReplaySession:
    def __init__(self, log: ReplayLog, ws: web.WebSocketResponse, speed: float) -> None:
        self.log = log
        self.ws = ws
        self.speed = speed
        self.paused = False
        self.next = 0  # index of the next frame to send
        self.sent_t = -float("inf")  # time of the last frame sent
        self.sent_decisions = -1
        self.anchor: tuple[float, float] | None = None  # (wall, sim)
        self.wake = asyncio.Event()
        self.lock = asyncio.Lock()

    def status(self) -> str:
        finished = self.next >= len(self.log.frames)
        return dumps(
            Status("replay", self.paused, self.speed, self.log.t0, self.log.t1, finished).message()
        )

    async def _send_frame(self, k: int) -> None:
        """Send frame ``k`` with the events since the last frame sent and its latest decisions."""
        f = self.log.frames[k]
        for e in self.log.events_between(self.sent_t, f.t):
            await self.ws.send_str(e.text)
        d = self.log.decisions_at(f.t)
        if d >= 0 and d != self.sent_decisions:
            await self.ws.send_str(self.log.decisions[d].text)
            self.sent_decisions = d
        await self.ws.send_str(f.text)
        self.sent_t = f.t
        self.next = k + 1
        if self.next >= len(self.log.frames) and self.log.end_text is not None:
            await self.ws.send_str(self.log.end_text)

    async def command(self, c: Command) -> None:
        async with self.lock:
            if c.cmd == "play":
                if self.next >= len(self.log.frames):
                    await self._seek(self.log.t0)
                self.paused = False
            elif c.cmd == "pause":
                self.paused = True
            elif c.cmd == "step":
                self.paused = True
                if self.next < len(self.log.frames):
                    await self._send_frame(self.next)
            elif c.cmd == "speed":
                self.speed = c.value
            elif c.cmd == "seek":
                await self._seek(c.value)
            self.anchor = None
            await self.ws.send_str(self.status())
            self.wake.set()

    async def _seek(self, t: float) -> None:
        k = self.log.frame_index(t)
        await self.ws.send_str(dumps({"type": "reset", "t": self.log.frames[k].t}))
        self.sent_t = -float("inf")
        self.sent_decisions = -1
        await self._send_frame(k)

    async def play_loop(self) -> None:
        async with self.lock:
            await self.ws.send_str(self.log.header_text)
            await self.ws.send_str(self.status())
            await self._send_frame(0)
        with contextlib.suppress(ConnectionError):
            while not self.ws.closed:
                if self.paused or self.next >= len(self.log.frames):
                    self.wake.clear()
                    await self.wake.wait()
                    continue
                f = self.log.frames[self.next]
                now = time.monotonic()
                if self.speed != MAX_SPEED:
                    if self.anchor is None:
                        self.anchor = (now, self.sent_t)
                    wall0, sim0 = self.anchor
                    delay = wall0 + (f.t - sim0) / self.speed - now
                    if delay > 0.0:
                        self.wake.clear()
                        with contextlib.suppress(TimeoutError):
                            await asyncio.wait_for(self.wake.wait(), delay)
                        continue  # re-check: a command may have changed everything
                    if delay < -0.25:
                        self.anchor = (now, f.t)
                async with self.lock:
                    if self.paused or self.next >= len(self.log.frames):
                        continue
                    await self._send_frame(self.next)
                    finished = self.next >= len(self.log.frames)
                    if finished:
                        await self.ws.send_str(self.status())
                if self.speed == MAX_SPEED:
                    await asyncio.sleep(0)
