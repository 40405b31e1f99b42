"""The ``soccermdp`` command line.

A user's mistake prints one line, ``soccermdp <command>: error: <what>``, and
exits with status 2; no traceback.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from soccermdp import __version__
from soccermdp.errors import InputError

EXIT_USAGE = 2

#: Modules that add a subcommand: each has ``add_parser(subparsers)`` setting ``run``.
COMMAND_MODULES: tuple[str, ...] = (
    "soccermdp.infra.robot_cli",
    "soccermdp.infra.match_cli",
    "soccermdp.infra.tournament.cli",
    "soccermdp.infra.viewer.cli",
    "soccermdp.infra.analyse_cli",
    "soccermdp.infra.check_team",
    "soccermdp.infra.calibrate_cli",
    "soccermdp.infra.fit_cli",
)


def _fail(command: str, message: str) -> NoReturn:
    print(f"soccermdp {command}: error: {message}", file=sys.stderr)
    raise SystemExit(EXIT_USAGE)


def _read_json(command: str, path: str) -> Any:
    name = "<stdin>" if path == "-" else path
    try:
        if path == "-":
            text = sys.stdin.read()
        else:
            with open(path, encoding="utf-8") as fh:
                text = fh.read()
    except FileNotFoundError:
        _fail(command, f"{name}: no such file")
    except IsADirectoryError:
        _fail(command, f"{name}: is a directory, not a file")
    except PermissionError:
        _fail(command, f"{name}: permission denied")
    except UnicodeDecodeError:
        _fail(command, f"{name}: not UTF-8 text")
    except OSError as exc:
        _fail(command, f"{name}: {exc.strerror or exc}")
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        _fail(command, f"{name}: invalid JSON at line {exc.lineno} column {exc.colno}: {exc.msg}")
    except RecursionError:
        _fail(command, f"{name}: JSON nested too deeply")


def _cmd_decide(args: argparse.Namespace) -> int:
    obj = _read_json("decide", args.file)
    from soccermdp.domain.decision import decide
    from soccermdp.infra.jsonio import decision_to_json, parse_situation

    team = None  # (name, its decision parameters) with --team
    try:
        situation = parse_situation(obj)
        if args.team is not None:
            from dataclasses import replace

            from soccermdp.domain.teams.registry import decision_overrides

            team = (args.team, decision_overrides(args.team))
            situation = replace(situation, params=replace(situation.params, **team[1]))  # type: ignore[arg-type]
        decision = decide(situation)
    except InputError as exc:
        _fail("decide", str(exc))
    if args.summary:
        from soccermdp.infra.summary import summary

        print(summary(decision, "<stdin>" if args.file == "-" else args.file, team))
        return 0
    out = decision_to_json(decision)
    json.dump(out, sys.stdout, indent=args.indent, allow_nan=False)
    sys.stdout.write("\n")
    return 0


def _cmd_presets(args: argparse.Namespace) -> int:
    from soccermdp.domain.config import PRESETS

    for p in PRESETS.values():
        d = p.decision
        print(
            f"{p.name:10s} {p.field.length:g} x {p.field.width:g} m, goal {p.field.goal_width:g} m, "
            f"{p.robots_per_team} robots, cell {d.cell:g} m, kicks {', '.join(f'{k:g}' for k in d.kicks)} m"
            f" x {d.angles} angles  ({p.description})"
        )
    return 0


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="soccermdp", description="Integrated MDP decision making for robot soccer.")
    parser.add_argument("--version", action="version", version=f"soccermdp {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("decide", help="one decision from one situation (JSON, see MODEL.md)")
    p.add_argument("file", help="situation JSON file, or - for standard input")
    p.add_argument("--indent", type=int, default=None, help="pretty-print with this indent")
    p.add_argument(
        "--summary", action="store_true", help="print the decision in a few readable lines instead of JSON"
    )
    p.add_argument(
        "--team",
        default=None,
        help="decide as this mdp team does (its decision parameters on top of the situation's, e.g."
        " best, mdp-aligned, mdp@gamma=0.8); the JSON stays MODEL.md's",
    )
    p.set_defaults(run=_cmd_decide)

    p = sub.add_parser("presets", help="list the field presets")
    p.set_defaults(run=_cmd_presets)

    for name in COMMAND_MODULES:
        importlib.import_module(name).add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except KeyboardInterrupt:
        print("soccermdp: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    raise SystemExit(main())
