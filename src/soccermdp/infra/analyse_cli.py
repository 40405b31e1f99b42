"""``soccermdp analyse LOG... [--json] [--side TEAM]``: why goals are conceded and chances missed.

Reads match logs (docs/log-format.md) into :class:`soccermdp.domain.analysis.MatchRecord`
and prints, per team over all the logs, its shots by outcome, the goals it conceded by
cause, its spells of standing still and how often it had no kicker or several
(the rules: :mod:`soccermdp.domain.analysis`, docs/analysis.md).  A file that is not a
match log, or no file at all, is one line on stderr and exit 2, nothing printed.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from soccermdp.domain import analysis as an
from soccermdp.domain.config import FieldSpec
from soccermdp.domain.sim.types import GamePhase, RobotKey, Side
from soccermdp.errors import InputError
from soccermdp.infra.matchlog import FORMAT, VERSION, MatchLog, read_log

EXIT_USAGE = 2
#: The JSON output's format name and version.
OUTPUT_FORMAT = "soccermdp-analysis"
OUTPUT_VERSION = 1


def add_parser(sub: Any) -> None:
    p = sub.add_parser("analyse", help="why goals are conceded and chances missed, from match logs")
    p.add_argument("logs", nargs="*", metavar="LOG", help="match logs (written by `soccermdp match --log`)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    p.add_argument("--side", metavar="TEAM", help="only this team (a team name of the logs)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    try:
        if not args.logs:
            raise InputError("LOG", "no match log given")
        records = [load_record(p) for p in args.logs]
        teams = an.by_team(an.analyse(r) for r in records)
        if args.side is not None:
            if args.side not in teams:
                raise InputError("--side", f"{args.side!r} plays in none of the logs ({', '.join(teams)})")
            teams = {args.side: teams[args.side]}
    except InputError as exc:
        print(f"soccermdp analyse: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    if args.json:
        old = sum(1 for r in records if not an.has_touch_events(r))
        json.dump(report_json(teams, len(records), old), sys.stdout, allow_nan=False)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(report_text(teams))
    return 0


# ------------------------------------------------------------------ reading


def load_record(path: str | Path) -> an.MatchRecord:
    """The log at ``path`` as a record; :class:`InputError` naming the file if it is not a match log."""
    name = str(path)
    p = Path(path)
    if not p.exists():
        raise InputError(name, "no such file")
    if p.is_dir():
        raise InputError(name, "is a directory, not a match log")
    try:
        log = read_log(p)
    except OSError as exc:
        raise InputError(name, f"cannot read ({exc.strerror or exc})") from None
    return record_of(log, name)


def record_of(log: MatchLog, name: str) -> an.MatchRecord:
    """A read log as typed lines (:class:`InputError` when it is not a match log this version reads)."""
    h = log.header
    if h is None or h.get("format") != FORMAT:
        raise InputError(name, "not a match log (no soccermdp-match-log header)")
    version = h.get("version")
    if not isinstance(version, int) or version > VERSION:
        raise InputError(name, f"match log version {version!r}; this soccermdp reads up to {VERSION}")
    try:
        fld = h["field"]
        spec = FieldSpec(float(fld["length"]), float(fld["width"]), float(fld["goal_width"]))
        robots = tuple(RobotKey(Side(s), int(n)) for s, n in h["robots"])
        frames = tuple(_frame(f) for f in log.frames)
        events = tuple(_event(e) for e in log.events)
        decisions = tuple(_decisions(d) for d in log.decisions)
        home, away = str(h["home"]), str(h["away"])
        seed = h.get("seed")
        touch = float(fld.get("robot_radius", 0.12)) + float(fld.get("ball_radius", 0.0325))
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise InputError(name, f"damaged match log ({type(exc).__name__}: {exc})") from None
    if not frames:
        raise InputError(name, "the match log has no frame")
    return an.MatchRecord(
        home, away, spec, robots, frames, events, decisions, seed if isinstance(seed, int) else None, touch
    )


def _frame(f: dict[str, Any]) -> an.Frame:
    b = f["ball"]
    return an.Frame(
        float(f["t"]),
        GamePhase(f["phase"]),
        int(f["half"]),
        (float(b[0]), float(b[1]), float(b[2]), float(b[3])),
        tuple((float(r[0]), float(r[1])) for r in f["robots"]),
    )


def _event(e: dict[str, Any]) -> an.LogEvent:
    side = e.get("side")
    number = e.get("number")
    x, y = e.get("x"), e.get("y")
    return an.LogEvent(
        float(e["t"]),
        str(e["kind"]),
        None if side is None else Side(side),
        None if number is None else int(number),
        None if x is None else float(x),
        None if y is None else float(y),
        str(e.get("detail", "")),
    )


def _decisions(d: dict[str, Any]) -> an.DecisionInstant:
    out = []
    for r in d["robots"]:
        s, n = r["robot"]
        kick = r.get("kick")
        target = r.get("target")
        mode = r.get("mode")
        out.append(
            an.RobotDecision(
                RobotKey(Side(s), int(n)),
                str(r.get("role", "")),
                None if kick is None else (float(kick[0]), float(kick[1])),
                None if target is None else (float(target[0]), float(target[1])),
                None if mode is None else str(mode),
            )
        )
    return an.DecisionInstant(float(d["t"]), tuple(out))


# ------------------------------------------------------------------ writing


def team_json(r: an.TeamReport) -> dict[str, Any]:
    k = r.kickers
    return {
        "matches": r.matches,
        "goals_for": r.goals_for,
        "goals_against": r.goals_against,
        "shots": dict(r.shots),
        "conceded": dict(r.conceded),
        "conceded_flags": dict(r.conceded_flags),
        "still_spells": r.still,
        "kicker_instants": {"none": k.none, "one": k.one, "several": k.several},
        "stability": {
            "seconds": r.stability.seconds,
            "pairs": r.stability.pairs,
            "role_changes": r.stability.role_changes,
            "positioning_pairs": r.stability.positioning_pairs,
            "slot_switches": r.stability.slot_switches,
            "mode_changes": r.stability.mode_changes,
        },
        "shape": {
            "frames": r.shape.frames,
            "spacing": None if r.shape.frames == 0 else r.shape.spacing,
            "coverage": None if r.shape.frames == 0 else r.shape.coverage,
            "occupancy": [list(row) for row in r.shape.occupancy],
        },
    }


def report_json(teams: dict[str, an.TeamReport], n_logs: int, n_from_frames: int = 0) -> dict[str, Any]:
    """The JSON output; ``n_from_frames``: logs without touch events (touches seen in the frames)."""
    return {
        "format": OUTPUT_FORMAT,
        "version": OUTPUT_VERSION,
        "logs": n_logs,
        "touches_from_frames": n_from_frames,
        "rules": {
            "rebound_window": an.REBOUND_WINDOW,
            "still_distance": an.STILL_DISTANCE,
            "still_time": an.STILL_TIME,
            "shot_reach": an.SHOT_REACH,
            "slot_jump": an.SLOT_JUMP,
            "cover_radius": an.COVER_RADIUS,
        },
        "teams": {name: team_json(r) for name, r in teams.items()},
    }


def _per(n: int, matches: int) -> str:
    return f"{n:4d} ({n / matches:5.2f})" if matches else f"{n:4d}"


def _share(n: int, total: int) -> str:
    return f"{100.0 * n / total:5.2f} %" if total else "    -  "


def report_text(teams: dict[str, an.TeamReport]) -> str:
    """A plain table per team: totals with the per-match rate in brackets."""
    lines = []
    for name, r in teams.items():
        m = r.matches
        n_shots = sum(r.shots.values())
        lines.append(f"{name}: {m} match{'es' if m != 1 else ''}, goals {r.goals_for}:{r.goals_against}")
        lines.append(f"  shots                  {_per(n_shots, m)}")
        for o in an.OUTCOMES:
            lines.append(f"    {o:20s} {_per(r.shots.get(o, 0), m)}")
        lines.append(f"  goals conceded         {_per(r.goals_against, m)}")
        for c in an.CAUSES:
            lines.append(f"    {c:20s} {_per(r.conceded.get(c, 0), m)}")
        flags = ", ".join(f"{k} {v}" for k, v in r.conceded_flags.items())
        lines.append(f"    (flags: {flags})")
        lines.append(f"  standing still (>= {an.STILL_TIME:g} s) {_per(r.still, m)}")
        k = r.kickers
        lines.append(
            f"  kicker: none {_share(k.none, k.instants)}, several {_share(k.several, k.instants)}"
            f" of {k.instants} decision instants"
        )
        st = r.stability
        lines.append(
            f"  per field-player minute: role changes {st.per_minute(st.role_changes):.2f},"
            f" slot switches (target jumps > {an.SLOT_JUMP:g} m) {st.per_minute(st.slot_switches):.2f},"
            f" mode changes {st.per_minute(st.mode_changes):.2f} ({st.seconds / 60.0:.1f} min)"
        )
        sh = r.shape
        if sh.frames:
            lines.append(
                f"  spacing {sh.spacing:.2f} m (nearest teammate), coverage {100.0 * sh.coverage:.1f} %"
                f" of the field within {an.COVER_RADIUS:g} m, over {sh.frames} frames"
            )
    return "\n".join(lines) + "\n"
