"""What the live viewer costs a match, and the frame rate a browser keeps while watching.

Run: ``.venv/bin/python benchmarks/bench_viewer.py [duration]`` (needs /usr/bin/chromium).

1. A 1x live match (mdp vs chaser, spl2009, from a kick-off-like scenario,
   ``duration`` s of playing time, default 12) paced by the viewer's sink,
   first with no page connected, then with a headless Chromium page
   connected, drawing every animation frame.  The slowdown is the wall time
   over the simulated time, minus one; the page's frame rate is counted by
   the page itself (``requestAnimationFrame`` per second, ``soccerViewer.fpsSamples``).
2. The same match free-running (speed "max"): no sink at all, the sink with
   no page, the sink with a page: the per-frame cost of streaming.
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Sequence
from typing import Any

from playwright.sync_api import sync_playwright

from soccermdp.domain.config import preset
from soccermdp.domain.sim.match import LocalBrains, MatchConfig, MatchSink, match_streams, run_match
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.scenario import parse_scenario, scenario_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import Brain, RobotKey, Side
from soccermdp.domain.teams.registry import get_team
from soccermdp.infra.viewer import start_live_viewer

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def match(sinks: Sequence[MatchSink], duration: float) -> tuple[float, float]:
    """(wall seconds, simulated seconds) of one match."""
    p = preset("spl2009")
    spec = sim_spec(p)
    config = MatchConfig(spec, noise_profile("perfect"), duration, 3, preset_name=p.name)
    start = scenario_state(spec, parse_scenario({"ball": [-0.3, 0.4]}), duration)
    keys = tuple(r.key for r in start.robots)
    streams = match_streams(3, keys)
    teams = {Side.HOME: get_team("mdp"), Side.AWAY: get_team("chaser")}
    brains: dict[RobotKey, Brain] = {k: teams[k.side].make(k.number, p, streams.brains[k]) for k in keys}
    t0 = time.perf_counter()
    r = run_match(config, start, LocalBrains(brains), sinks, ("mdp", "chaser"), streams)
    return time.perf_counter() - t0, r.sim_time


def live(duration: float, speed: float, page: Any | None) -> dict[str, float]:
    viewer = start_live_viewer(port=0, speed=speed)
    try:
        if page is not None:
            page.goto(viewer.url)
            page.wait_for_function("window.soccerViewer && window.soccerViewer.connected")
            # show home 2's decision overlays (its 96 squares while it kicks) on every frame
            page.evaluate("window.soccerViewer.selected = ['home', 2]")
            page.evaluate("window.soccerViewer.fpsSamples.length = 0")
        wall, sim = match([viewer.sink], duration)
        out = {"wall": wall, "sim": sim, "frames_sent": float(viewer.hub.frames_sent)}
        if page is not None:
            samples = page.evaluate("window.soccerViewer.fpsSamples")[1:]  # the first second warms up
            out["fps_median"] = statistics.median(samples) if samples else 0.0
            out["fps_min"] = min(samples) if samples else 0.0
            out["frames_received"] = float(page.evaluate("window.soccerViewer.framesReceived"))
        return out
    finally:
        viewer.close()


def main() -> None:
    duration = float(sys.argv[1]) if len(sys.argv) > 1 else 12.0
    match([], 2.0)  # warm the numba caches
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 720})
        alone = live(duration, 1.0, None)
        watched = live(duration, 1.0, page)
        free_none = match([], duration)
        free_alone = live(duration, 0.0, None)
        free_watched = live(duration, 0.0, page)
        browser.close()
    sim = alone["sim"]
    print(f"1x live match, {duration:g} s playing time = {sim:.1f} s simulated (mdp vs chaser, spl2009)")
    print("| run | wall s | wall / simulated - 1 | page fps median (min) | frames to page |")
    print("|---|---|---|---|---|")
    print(f"| 1x, no page | {alone['wall']:.2f} | {alone['wall'] / sim - 1:+.2%} | - | - |")
    print(f"| 1x, Chromium page | {watched['wall']:.2f} | {watched['wall'] / sim - 1:+.2%} | "
          f"{watched['fps_median']:.1f} ({watched['fps_min']:.1f}) | {watched['frames_received']:.0f} |")
    print(f"slowdown of the 1x match by the connected page: {watched['wall'] / alone['wall'] - 1:+.2%}")
    print()
    print("| free-running (max speed) | wall s | x real time |")
    print("|---|---|---|")
    for name, w in (("no sink", free_none[0]), ("viewer sink, no page", free_alone["wall"]),
                    ("viewer sink, Chromium page", free_watched["wall"])):
        print(f"| {name} | {w:.2f} | {sim / w:.1f} |")


if __name__ == "__main__":
    main()
