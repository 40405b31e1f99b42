"""The live viewer in a real headless Chromium, streaming a real (short) simulated match."""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

import pytest

from soccermdp.infra.viewer import LiveViewer, start_live_viewer
from tests.infra.viewer.conftest import Page
from tests.infra.viewer.helpers import body_point, canvas_shot, find_field_lines, wait_frame
from tests.infra.viewer.matches import Recorder, play_in_thread
from tests.infra.viewer.pixels import hex_rgb, near

HOME, AWAY = hex_rgb("#ffc107"), hex_rgb("#00bcd4")
RED, BLUE = (255, 0, 0), (0, 0, 255)
L, W, R = 6.0, 4.0, 0.12


@pytest.fixture
def live() -> Iterator[tuple[LiveViewer, Recorder]]:
    viewer = start_live_viewer(port=0, paused=True)
    rec = Recorder()
    thread = play_in_thread([rec, viewer.sink], duration=30.0)
    yield viewer, rec
    viewer.close()  # the match runs free to its end
    thread.join(timeout=60)
    assert not thread.is_alive()


def sim_rate(pg: Any, seconds: float) -> float:
    """Simulated seconds the page saw per wall second, over about ``seconds``."""
    t0, w0 = pg.evaluate("window.soccerViewer.cur.t"), time.monotonic()
    pg.wait_for_timeout(seconds * 1000)
    t1, w1 = pg.evaluate("window.soccerViewer.cur.t"), time.monotonic()
    return float((t1 - t0) / (w1 - w0))


def settle(pg: Any, rec: Recorder) -> float:
    """Wait until the paused match and the page agree on the last frame; returns its time."""
    pg.wait_for_function("window.soccerViewer.status.paused")
    deadline = time.monotonic() + 10
    while True:
        t = rec.last_frame().time
        if pg.evaluate("window.soccerViewer.cur.t") == pytest.approx(t, abs=1e-6):
            wait_frame(pg, round(t, 4))
            if rec.last_frame().time == t:
                return t
        assert time.monotonic() < deadline, "page and match never agreed on a frame"
        pg.wait_for_timeout(20)


def test_live_match_streams_paces_pauses_and_steps(page: Page, live: tuple[LiveViewer, Recorder]) -> None:
    viewer, rec = live
    pg = page.page
    pg.goto(viewer.url)
    pg.wait_for_function("window.soccerViewer.connected && window.soccerViewer.framesReceived >= 1")
    assert pg.inner_text("#conn") == "connected"
    assert pg.inner_text("#homeName") == "mdp"
    # started paused: the match waits in its first frame
    assert pg.inner_text("#play") == "play"
    t_start = settle(pg, rec)
    pg.wait_for_timeout(300)
    assert rec.last_frame().time == t_start
    # play at 1x: simulated time runs at wall-clock speed
    pg.click("#play")
    pg.wait_for_function(f"window.soccerViewer.cur.t > {t_start} + 0.3")
    assert 0.75 < sim_rate(pg, 1.5) < 1.25
    # 10x
    pg.select_option("#speed", "10")
    pg.wait_for_function("window.soccerViewer.status.speed === 10")
    assert sim_rate(pg, 0.8) > 6.0
    pg.select_option("#speed", "1")
    # pause: the match stops where the page stops
    pg.click("#play")
    t_paused = settle(pg, rec)
    pg.wait_for_timeout(400)
    assert rec.last_frame().time == t_paused
    assert pg.evaluate("window.soccerViewer.cur.t") == pytest.approx(t_paused)
    # step: exactly one frame (0.1 s) further, then stopped again
    pg.click("#step")
    pg.wait_for_function(f"window.soccerViewer.cur.t > {t_paused} + 1e-6")
    t_step = settle(pg, rec)
    assert t_step == pytest.approx(t_paused + 0.1)
    assert pg.evaluate("window.soccerViewer.cur.t") == pytest.approx(t_step)
    # the robots are drawn where the simulator has them
    state, decisions = rec.last()
    img, box = canvas_shot(pg)
    lines = find_field_lines(img)
    for r in state.robots:
        colour = HOME if r.key.side.value == "home" else AWAY
        px, py = body_point(lines, r.x, r.y, r.theta, L, W, R)
        assert near(img, px, py, colour, tol=20), (r.key, img[round(py), round(px)])
    # select the home kicker: its own annotation's red and blue squares, in the world frame
    kicker = next(d for d in decisions if d.key.side.value == "home" and d.annotation.role == "K")
    body = state.robot(kicker.key)
    px, py = lines.to_pixel(body.x, body.y, L, W)
    pg.mouse.click(box["x"] + px, box["y"] + py)
    n = kicker.key.number
    pg.wait_for_function(f"window.soccerViewer.selected && window.soccerViewer.selected[1] === {n}")
    wait_frame(pg, round(state.time, 4))
    img, _ = canvas_shot(pg)
    a = kicker.annotation
    assert a.chosen_kick is not None
    assert a.opponent_kick is not None
    assert len(a.kicks) == 96
    for mark, colour in ((a.chosen_kick, RED), (a.opponent_kick, BLUE)):
        mx, my = lines.to_pixel(kicker.sign * mark.target.x, kicker.sign * mark.target.y, L, W)
        assert near(img, mx, my, colour, radius=3), (colour, mark)
    assert page.errors == []


def test_a_page_joining_mid_match_gets_the_match_so_far(
    browser: Any, live: tuple[LiveViewer, Recorder]
) -> None:
    viewer, rec = live
    viewer.hub.pacer.set_speed(0.0)  # as fast as possible until ...
    viewer.hub.pacer.play()
    deadline = time.monotonic() + 30
    while not rec.event_list or rec.frames[-1].time < 3.0:
        assert time.monotonic() < deadline
        time.sleep(0.01)
    viewer.hub.pacer.pause()
    ctx = browser.new_context(viewport={"width": 900, "height": 600})
    try:
        pg = ctx.new_page()
        pg.goto(viewer.url)
        pg.wait_for_function("window.soccerViewer.framesReceived >= 1 && window.soccerViewer.header !== null")
        t = settle(pg, rec)
        assert t >= 3.0
        n = pg.evaluate("window.soccerViewer.events.length")
        assert n == len(rec.event_list)
        assert n > 0
    finally:
        ctx.close()
