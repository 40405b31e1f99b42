"""Reading screenshots and figures: PNG bytes to an RGB array, colour tests, the field's lines."""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np
from matplotlib import image


def rgb(png: bytes) -> np.ndarray:
    """(h, w, 3) uint8 of a PNG."""
    a = image.imread(io.BytesIO(png), format="png")
    if a.dtype != np.uint8:
        a = np.round(a * 255).astype(np.uint8)
    return np.asarray(a[:, :, :3])


def hex_rgb(colour: str) -> tuple[int, int, int]:
    c = colour.lstrip("#")
    return int(c[0:2], 16), int(c[2:4], 16), int(c[4:6], 16)


def near(img: np.ndarray, px: float, py: float, colour: tuple[int, ...], tol: int = 12,
         radius: int = 1) -> bool:
    """True when every pixel within ``radius`` of (px, py) is within ``tol`` of ``colour``."""
    x, y = round(px), round(py)
    patch = img[y - radius : y + radius + 1, x - radius : x + radius + 1].astype(int)
    if patch.size == 0:
        return False
    return bool(np.all(np.abs(patch - np.array(colour)) <= tol))


@dataclass(frozen=True)
class FieldLines:
    """The outer field lines found in a picture: pixel columns of x = -L/2, +L/2, rows of y = +W/2, -W/2."""

    left: float
    right: float
    top: float
    bottom: float

    def to_pixel(self, x: float, y: float, length: float, width: float) -> tuple[float, float]:
        px = self.left + (x + length / 2) / length * (self.right - self.left)
        py = self.top + (width / 2 - y) / width * (self.bottom - self.top)
        return px, py


def _clusters(idx: np.ndarray) -> list[tuple[int, int]]:
    out: list[tuple[int, int]] = []
    for i in idx.tolist():
        if out and i == out[-1][1] + 1:
            out[-1] = (out[-1][0], i)
        else:
            out.append((i, i))
    return out


def find_field_lines(img: np.ndarray, min_fraction: float = 0.6) -> FieldLines:
    """The field's outer rectangle from its white lines: the outermost long white rows and columns."""
    white = np.all(img >= 235, axis=2)
    cols = _clusters(np.nonzero(white.mean(axis=0) >= min_fraction * white.mean(axis=0).max())[0])
    rows = _clusters(np.nonzero(white.mean(axis=1) >= min_fraction * white.mean(axis=1).max())[0])
    if len(cols) < 2 or len(rows) < 2:
        raise AssertionError(f"field lines not found (columns {cols}, rows {rows})")
    return FieldLines(
        (cols[0][0] + cols[0][1]) / 2, (cols[-1][0] + cols[-1][1]) / 2,
        (rows[0][0] + rows[0][1]) / 2, (rows[-1][0] + rows[-1][1]) / 2,
    )
