"""Paper-style figures (Guerrero et al. 2009, Figs. 2 and 3) of one decision, with matplotlib.

Every kick of the analysed team is a small square at its ideal ball
destination, grey by its Q (lighter is better, scaled from the lowest to the
highest Q of the figure, with a colour bar); the chosen kick (the maximum) is a
red square, the opponents' best kick (the minimum) a blue one, and a big arrow
goes from each positioning robot to its chosen destination.  Optionally the
ball-control value V (own team or opponents in control) is drawn beneath as a
heatmap (viridis, -1 to +1).  The same colours as the browser viewer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Colormap, LinearSegmentedColormap, Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrow, Rectangle

from soccermdp.infra.viewer.scene import Scene

ANALYSED = "#ffc107"
OTHER = "#00bcd4"
BEST = "#ff0000"
OPPONENT_BEST = "#0000ff"
ARROW = "#ff00ff"
CARPET = "#2e7d32"
LINE = "#ffffff"
BALL = "#ff5722"
KICK_SQUARE = 0.08
MARK_SQUARE = 0.16
#: Grey levels of the worst and the best kick (0..255), as in the browser viewer.
GREY_LO, GREY_HI = 16, 240
HEATMAPS = ("none", "own", "opp")


def grey_of(u: float) -> float:
    """The grey (0..1) of a kick whose Q lies a fraction ``u`` of the way from the lowest to the highest."""
    return (GREY_LO + (GREY_HI - GREY_LO) * min(1.0, max(0.0, u))) / 255.0


@dataclass(frozen=True, slots=True)
class FigureLayout:
    """Where field coordinates land in the PNG: pixel column = ox + x * sx, row = oy - y * sy."""

    width: int
    height: int
    ox: float
    oy: float
    sx: float
    sy: float
    q_range: tuple[float, float] | None

    def to_pixel(self, x: float, y: float) -> tuple[float, float]:
        return self.ox + x * self.sx, self.oy - y * self.sy


def _extent(scene: Scene) -> tuple[float, float, float, float]:
    f = scene.field
    hx, hy = f.length / 2 + f.border, f.width / 2 + f.border
    xs = [m.x for m in scene.kicks] + [m.x for m in (scene.best, scene.opponent_best) if m is not None]
    ys = [m.y for m in scene.kicks] + [m.y for m in (scene.best, scene.opponent_best) if m is not None]
    pad = MARK_SQUARE
    return (
        min([-hx, *(x - pad for x in xs)]),
        max([hx, *(x + pad for x in xs)]),
        min([-hy, *(y - pad for y in ys)]),
        max([hy, *(y + pad for y in ys)]),
    )


def penalty_area(length: float, width: float, goal_width: float) -> tuple[float, float]:
    """(depth, half width) of a penalty area as the skills use it (skills/areas.py): 0.1 L x (G + 1.6 m)."""
    return 0.1 * length, min(0.5 * width, 0.5 * goal_width + 0.8)


def _draw_field(ax: Axes, scene: Scene) -> None:
    f = scene.field
    hl, hw, hg = f.length / 2, f.width / 2, f.goal_width / 2
    lw = 2.0
    ax.add_patch(Rectangle((-hl, -hw), f.length, f.width, fill=False, ec=LINE, lw=lw, zorder=2))
    ax.plot([0, 0], [-hw, hw], color=LINE, lw=lw, zorder=2)
    ax.add_patch(Circle((0, 0), f.centre_circle_radius, fill=False, ec=LINE, lw=lw, zorder=2))
    pd, pw = penalty_area(f.length, f.width, f.goal_width)
    for x0 in (-hl, hl - pd):
        ax.add_patch(Rectangle((x0, -pw), pd, 2 * pw, fill=False, ec=LINE, lw=lw, zorder=2))
    for sgn, colour in ((-1, ANALYSED), (1, OTHER)):  # the analysed team defends x < 0
        x0 = -hl - f.goal_depth if sgn < 0 else hl
        ax.add_patch(Rectangle((x0, -hg), f.goal_depth, f.goal_width, fc=colour, alpha=0.45, zorder=1))
        ax.add_patch(Rectangle((x0, -hg), f.goal_depth, f.goal_width, fill=False, ec=LINE, lw=lw, zorder=2))


def _draw_heatmap(ax: Axes, scene: Scene, layer: str) -> None:
    v = scene.value
    if v is None:
        return
    grid = np.array(v.own if layer == "own" else v.opp, dtype=float)  # [i][j] = (x_i, y_j)
    xs, ys = np.array(v.xs), np.array(v.ys)
    dx = xs[1] - xs[0] if len(xs) > 1 else scene.field.length
    dy = ys[1] - ys[0] if len(ys) > 1 else scene.field.width
    ax.imshow(
        grid.T,
        origin="lower",
        extent=(xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2),
        cmap="viridis",
        vmin=-1.0,
        vmax=1.0,
        interpolation="nearest",
        zorder=0.5,
    )


def render_scene(scene: Scene, path: str | Path, heatmap: str = "none", dpi: int = 100) -> FigureLayout:
    """Draw ``scene`` into the PNG at ``path``; returns where field coordinates landed."""
    fig, ax = draw_scene(scene, heatmap, dpi)
    fig.savefig(str(path), dpi=dpi, facecolor=fig.get_facecolor())
    return _layout(fig, ax, dpi, scene)


def scene_rgb(scene: Scene, heatmap: str = "none", dpi: int = 50) -> np.ndarray:
    """``scene`` drawn as by :func:`render_scene`, as an (height, width, 3) uint8 array (no file)."""
    fig, _ = draw_scene(scene, heatmap, dpi)
    canvas: Any = fig.canvas  # the Agg canvas draw_scene attached
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[:, :, :3].copy()


def draw_scene(scene: Scene, heatmap: str = "none", dpi: int = 100) -> tuple[Figure, Axes]:
    """The matplotlib figure of ``scene`` and its field axes (drawn, not saved)."""
    if heatmap not in HEATMAPS:
        raise ValueError(f"heatmap must be one of {HEATMAPS}, got {heatmap!r}")
    x0, x1, y0, y1 = _extent(scene)
    scale = 100.0  # figure pixels per metre at dpi 100
    bar = 0.9  # inches for the colour bars and the title
    w_in = (x1 - x0) * scale / 100.0
    h_in = (y1 - y0) * scale / 100.0 + bar
    fig = Figure(figsize=(w_in, h_in), dpi=dpi, facecolor="#1b1b1b")
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0.0, bar / h_in, 1.0, 1.0 - bar / h_in))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fc=CARPET, ec="none", zorder=0))
    if heatmap != "none":
        _draw_heatmap(ax, scene, heatmap)
    _draw_field(ax, scene)
    q_range: tuple[float, float] | None = None
    if scene.kicks:
        qs = [m.q for m in scene.kicks]
        lo, hi = min(qs), max(qs)
        q_range = (lo, hi)
        span = hi - lo
        for m in scene.kicks:
            g = grey_of((m.q - lo) / span if span > 1e-12 else 0.5)
            s = KICK_SQUARE
            ax.add_patch(Rectangle((m.x - s / 2, m.y - s / 2), s, s, fc=(g, g, g), ec="none", zorder=3))
    r = scene.field.robot_radius
    for rb in scene.robots:
        colour = ANALYSED if rb.team == "analysed" else OTHER
        ax.add_patch(Circle((rb.x, rb.y), r, fc=colour, ec="black", lw=1.2, zorder=4))
        ax.plot(
            [rb.x, rb.x + 1.5 * r * math.cos(rb.theta)],
            [rb.y, rb.y + 1.5 * r * math.sin(rb.theta)],
            color="black",
            lw=2,
            zorder=5,
        )
        ax.text(rb.x, rb.y - r - 0.09, f"{rb.number}{rb.role}", ha="center", va="center",
                fontsize=10, fontweight="bold", color="black", zorder=5)
    bx, by = scene.ball
    ax.add_patch(Circle((bx, by), 0.045, fc=BALL, ec="black", lw=0.8, zorder=6))
    if scene.believed_ball is not None:  # where the analysed robot thought the ball was
        cx, cy = scene.believed_ball
        ax.add_patch(Circle((cx, cy), 0.065, fill=False, ec=BALL, lw=2.0, ls="--", zorder=6))
    for a in scene.arrows:
        dx, dy = a.x1 - a.x0, a.y1 - a.y0
        if math.hypot(dx, dy) > 1e-6:
            ax.add_patch(
                FancyArrow(a.x0, a.y0, dx, dy, width=0.06, head_width=0.18, head_length=0.15,
                           length_includes_head=True, fc=ARROW, ec=ARROW, zorder=7)
            )
    for mark, colour in ((scene.opponent_best, OPPONENT_BEST), (scene.best, BEST)):
        if mark is not None:
            s = MARK_SQUARE
            ax.add_patch(
                Rectangle((mark.x - s / 2, mark.y - s / 2), s, s, fc=colour, ec="white", lw=1, zorder=8)
            )
    fig.text(0.01, 1.0 - 0.12 / h_in, scene.title, color="#eeeeee", fontsize=9, va="top")
    legend = (
        f"{scene.names[0]} (yellow) analysed, {scene.names[1]} (cyan); red: best kick, blue: opponents' best;"
        " magenta arrow: a positioning robot's target"
        + ("; dashed ring: the ball as the robot saw it" if scene.believed_ball is not None else "")
    )
    fig.text(0.01, 1.0 - 0.32 / h_in, legend, color="#bbbbbb", fontsize=8, va="top")
    if q_range is not None:
        cax = fig.add_axes((0.05, 0.30 / h_in, 0.4, 0.12 / h_in))
        greys = LinearSegmentedColormap.from_list("q", [(grey_of(0),) * 3, (grey_of(1),) * 3])
        norm = Normalize(q_range[0], q_range[1] if q_range[1] > q_range[0] else q_range[0] + 1e-9)
        fig.colorbar(_mappable(greys, norm), cax=cax, orientation="horizontal")
        cax.set_title("Q of each kick (lighter is better)", color="#eeeeee", fontsize=8)
        cax.tick_params(colors="#eeeeee", labelsize=7)
    if heatmap != "none" and scene.value is not None:
        hax = fig.add_axes((0.55, 0.30 / h_in, 0.4, 0.12 / h_in))
        fig.colorbar(_mappable("viridis", Normalize(-1.0, 1.0)), cax=hax, orientation="horizontal")
        who = "own team" if heatmap == "own" else "opponents"
        hax.set_title(f"V, {who} in control (-1: they score, +1: we score)", color="#eeeeee", fontsize=8)
        hax.tick_params(colors="#eeeeee", labelsize=7)
    return fig, ax


def _layout(fig: Figure, ax: Axes, dpi: int, scene: Scene) -> FigureLayout:
    q_range = (min(m.q for m in scene.kicks), max(m.q for m in scene.kicks)) if scene.kicks else None
    t = ax.transData
    (px0, py0), (px1, _), (_, py1) = t.transform([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])
    height = round(fig.get_figheight() * dpi)
    width = round(fig.get_figwidth() * dpi)
    # matplotlib's display origin is the bottom left; PNG rows run from the top
    return FigureLayout(
        width, height, float(px0), height - float(py0), float(px1 - px0), float(py1 - py0), q_range
    )


def _mappable(cmap: str | Colormap, norm: Normalize) -> ScalarMappable:
    return ScalarMappable(norm=norm, cmap=cmap)
