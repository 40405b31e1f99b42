"""Where a team's field players stood: heat maps from `soccermdp analyse --json` (issue 14).

    .venv/bin/soccermdp analyse LOGS... --side TEAM --json > a.json
    .venv/bin/python scripts/team_shape_figure.py --out fig.png a.json:TEAM[:LABEL] b.json:TEAM[:LABEL]

One panel per argument: the share of the team's field-player frames in each 0.5 m cell, in
the team's attacking frame (it attacks to the right), with its spacing (mean distance to the
nearest teammate field player) and coverage (share of the field within 1.5 m of a field
player) in the title.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("panels", nargs="+", help="ANALYSIS.json:TEAM[:LABEL]")
    ap.add_argument("--out", required=True)
    ap.add_argument("--length", type=float, default=9.0, help="field length (m), default 9")
    ap.add_argument("--width", type=float, default=6.0, help="field width (m), default 6")
    args = ap.parse_args(argv)
    fig, axes = plt.subplots(1, len(args.panels), figsize=(5.6 * len(args.panels), 4.0), squeeze=False)
    hx, hy = 0.5 * args.length, 0.5 * args.width
    images = []
    for ax, spec in zip(axes[0], args.panels, strict=True):
        path, team, *rest = spec.split(":")
        label = rest[0] if rest else team
        t = json.loads(Path(path).read_text())["teams"][team]
        occ = np.array(t["shape"]["occupancy"], dtype=float)
        share = occ / occ.sum()
        images.append(ax.imshow(share.T, origin="lower", extent=(-hx, hx, -hy, hy), cmap="magma",
                                vmin=0.0, vmax=None))
        ax.plot([-hx, hx, hx, -hx, -hx], [-hy, -hy, hy, hy, -hy], color="w", lw=1)
        ax.axvline(0.0, color="w", lw=0.6)
        sh, st = t["shape"], t["stability"]
        minutes = st["seconds"] / 60.0
        ax.set_title(f"{label} ({t['matches']} matches)\n"
                     f"spacing {sh['spacing']:.2f} m, coverage {100 * sh['coverage']:.1f} %,"
                     f" slot switches {st['slot_switches'] / minutes:.1f}/min", fontsize=8)
        ax.set_xlabel("x (m), attacking to the right")
        ax.set_ylabel("y (m)")
    vmax = max(float(np.max(im.get_array())) for im in images)
    for im in images:
        im.set_clim(0.0, vmax)
    fig.colorbar(images[-1], ax=axes[0].tolist(), label="share of field-player frames per 0.5 m cell")
    fig.savefig(args.out, dpi=110)
    sys.stdout.write(f"{args.out}\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
