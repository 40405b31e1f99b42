"""Shared steps of the browser tests."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tests.infra.viewer.pixels import FieldLines, find_field_lines, rgb

JS_STATE = "window.soccerViewer"


def canvas_shot(page: Any) -> tuple[np.ndarray, dict[str, float]]:
    """The field canvas as an RGB array, and the canvas's box on the page."""
    loc = page.locator("#field")
    return rgb(loc.screenshot()), loc.bounding_box()


def wait_frame(page: Any, t: float) -> None:
    """Wait until the page shows (exactly, not interpolated) the frame at ``t``."""
    page.wait_for_function(
        f"""() => {{ const V = {JS_STATE};
            return V.cur && Math.abs(V.cur.t - {t}) < 1e-6 && V.rendered && V.rendered.exact
                   && Math.abs(V.rendered.t - {t}) < 1e-6; }}"""
    )
    # one more animation frame so the screenshot holds the drawing of that state
    page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")


def body_point(lines: FieldLines, x: float, y: float, theta: float, length: float, width: float,
               radius: float) -> tuple[float, float]:
    """A pixel inside a robot's disc, away from its heading line (half a radius behind the centre)."""
    bx, by = x - 0.5 * radius * math.cos(theta), y - 0.5 * radius * math.sin(theta)
    return lines.to_pixel(bx, by, length, width)


__all__ = ["body_point", "canvas_shot", "find_field_lines", "wait_frame"]
