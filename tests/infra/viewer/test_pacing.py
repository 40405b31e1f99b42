"""The live match's pacing: real time x speed, pause, step, close (real threads, real clock)."""

from __future__ import annotations

import threading
import time

import pytest

from soccermdp.infra.viewer.pacing import Pacer


def run_frames(p: Pacer, n: int, dt: float = 0.1, t0: float = 0.0) -> float:
    start = time.monotonic()
    for k in range(n):
        p.wait(t0 + k * dt)
    return time.monotonic() - start


def test_speeds_set_the_wall_time_of_a_stretch_of_match() -> None:
    assert run_frames(Pacer(1.0), 6) == pytest.approx(0.5, abs=0.12)
    assert run_frames(Pacer(2.0), 11) == pytest.approx(0.5, abs=0.12)
    assert run_frames(Pacer(10.0), 51) == pytest.approx(0.5, abs=0.12)
    assert run_frames(Pacer(0.0), 500) < 0.1


def test_speed_change_takes_effect_from_the_next_frame() -> None:
    p = Pacer(1.0)
    run_frames(p, 3)
    p.set_speed(10.0)
    assert run_frames(p, 20, t0=0.3) < 0.35


def test_pause_blocks_until_step_lets_one_frame_through_and_play_resumes() -> None:
    p = Pacer(1.0, paused=True)
    passed: list[float] = []

    def loop() -> None:
        for k in range(5):
            p.wait(k * 0.1)
            passed.append(k * 0.1)

    th = threading.Thread(target=loop, daemon=True)
    th.start()
    th.join(0.3)
    assert passed == []  # paused from the start
    p.step()
    deadline = time.monotonic() + 2
    while len(passed) < 1 and time.monotonic() < deadline:
        time.sleep(0.005)
    th.join(0.3)
    assert passed == [0.0]  # exactly one frame
    p.play()
    th.join(2.0)
    assert not th.is_alive()
    assert len(passed) == 5


def test_close_releases_a_paused_match_for_good() -> None:
    p = Pacer(1.0, paused=True)
    th = threading.Thread(target=lambda: run_frames(p, 100), daemon=True)
    th.start()
    p.close()
    th.join(2.0)
    assert not th.is_alive()


def test_unknown_speed_is_refused() -> None:
    with pytest.raises(ValueError, match="speed"):
        Pacer(3.0)
