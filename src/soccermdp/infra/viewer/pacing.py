"""Pacing a live match from the page: real time x speed, pause and single steps.

The match loop calls :meth:`Pacer.wait` with each frame's simulated time (from
the sink's ``frame``); it returns when that frame is due, so the loop runs at
``speed`` times real time (``speed`` 0: no waiting at all).  While paused it
blocks until ``play`` or ``step`` (one frame per step).  Thread-safe: the
viewer's event loop changes the settings from its own thread.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from soccermdp.infra.viewer.wire import MAX_SPEED, SPEEDS

#: Falling further behind than this (wall s) re-anchors the clock instead of rushing to catch up.
MAX_LAG = 0.25


class Pacer:
    def __init__(
        self, speed: float = 1.0, paused: bool = False, clock: Callable[[], float] = time.monotonic
    ) -> None:
        if speed not in SPEEDS:
            raise ValueError(f"speed must be one of {SPEEDS}, got {speed!r}")
        self._cond = threading.Condition()
        self._clock = clock
        self._speed = speed
        self._paused = paused
        self._steps = 0
        self._closed = False
        self._anchor: tuple[float, float] | None = None  # (wall, sim)
        self._last_sim: float | None = None

    @property
    def speed(self) -> float:
        return self._speed

    @property
    def paused(self) -> bool:
        return self._paused

    def _reanchor(self) -> None:
        self._anchor = None if self._last_sim is None else (self._clock(), self._last_sim)

    def set_speed(self, speed: float) -> None:
        if speed not in SPEEDS:
            raise ValueError(f"speed must be one of {SPEEDS}, got {speed!r}")
        with self._cond:
            self._speed = speed
            self._reanchor()
            self._cond.notify_all()

    def pause(self) -> None:
        with self._cond:
            self._paused = True
            self._cond.notify_all()

    def play(self) -> None:
        with self._cond:
            self._paused = False
            self._steps = 0
            self._reanchor()
            self._cond.notify_all()

    def step(self) -> None:
        """While paused: let one more frame through (pauses first if playing)."""
        with self._cond:
            self._paused = True
            self._steps += 1
            self._cond.notify_all()

    def close(self) -> None:
        """Stop pacing for good: every wait returns at once (the viewer went away)."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    def wait(self, sim_time: float) -> None:
        """Block until the frame at ``sim_time`` is due."""
        with self._cond:
            while not self._closed:
                if self._paused:
                    if self._steps > 0:
                        self._steps -= 1
                        break
                    self._cond.wait(0.5)
                    continue
                if self._speed == MAX_SPEED:
                    break
                now = self._clock()
                if self._anchor is None:
                    self._anchor = (now, sim_time)
                    break
                wall0, sim0 = self._anchor
                delay = wall0 + (sim_time - sim0) / self._speed - now
                if delay <= 0.0:
                    if -delay > MAX_LAG:
                        self._anchor = (now, sim_time)
                    break
                self._cond.wait(min(delay, 0.5))
            self._last_sim = sim_time
            if self._paused:
                self._anchor = None
