"""``soccermdp decide FILE|-``: one decision out, or one line naming the bad key and exit 2.

Most cases call :func:`soccermdp.infra.cli.main` in-process; a few run the
installed command as a subprocess (each costs ~0.6 s).
"""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from soccermdp.infra.cli import main
from tests import strategies as strat

GOOD: dict[str, Any] = strat.MINIMAL_SITUATION
GOOD_TEXT = json.dumps(GOOD)
OPP = '[{"id": 1, "pose": [1, 0, 0]}]'
TEAM = '"own": [{"id": 1, "pose": [0, 0, 0]}, {"id": 2, "pose": [-1, 1, 0]}], "opp": ' + OPP


def situation(extra: str, ball: str = "[0.3, -0.2]", team: str = TEAM) -> str:
    return "{" + (extra + ", " if extra else "") + f'"ball": {ball}, ' + team + "}"


def teams(own: str, opp: str = OPP) -> str:
    """A situation with these teams (JSON text of the two lists)."""
    return situation("", team=f'"own": {own}, "opp": {opp}')


def command() -> list[str]:
    exe = Path(sys.executable).parent / "soccermdp"
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "soccermdp.infra.cli"]


def run_main(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    try:
        code = main(argv)
    except SystemExit as exc:
        code = int(exc.code) if isinstance(exc.code, int) else 1
    out, err = capsys.readouterr()
    return code, out, err


def assert_one_line_error(code: int, out: str, err: str, key: str) -> None:
    assert code == 2
    assert out == ""
    assert "Traceback" not in err
    assert err.endswith("\n")
    assert err.count("\n") == 1, err
    assert err.startswith("soccermdp decide: error: ")
    assert key in err


def assert_decision_schema(out: dict[str, Any]) -> None:
    assert {"roles", "kick", "kicks", "opponent_kick", "positioning", "value", "iterations"} <= set(out)
    assert out["roles"] == {"1": "goalie", "2": "kicker", "3": "positioning"}
    assert len(out["kicks"]) == 96
    assert set(out["kick"]) >= {"angle", "distance", "target", "q"}
    v = out["value"]
    assert (len(v["x"]), len(v["y"])) == (12, 8)
    assert len(v["own"]) == 12
    assert all(len(row) == 8 for row in v["own"] + v["opp"])


BAD: list[tuple[str, str]] = [
    ("{", "invalid JSON"),
    ('{"ball": [0, 0],}', "invalid JSON"),
    ("", "invalid JSON"),
    ("[1, 2, 3]", "situation"),
    (situation("", ball="[NaN, 0]"), "ball"),
    (situation("", ball="[0, Infinity]"), "ball"),
    (situation('"cell": -Infinity'), "cell"),
    (situation("", ball='"centre"'), "ball"),
    (situation("", ball="[5.0, 0]"), "ball"),  # 2 m beyond the goal line
    ('{"ball": [0, 0], "opp": [{"id": 1, "pose": [1, 0, 0]}]}', "own"),
    ('{"ball": [0, 0], "own": [{"id": 1, "pose": [1, 0, 0]}]}', "opp"),
    ('{"own": [{"id": 1, "pose": [1, 0, 0]}], "opp": [{"id": 1, "pose": [1, 0, 0]}]}', "ball"),
    (teams("[]"), "own"),
    (teams('[{"pose": [0, 0, 0]}]'), "own[0].id"),
    (teams('[{"id": 1}]'), "own[0].pose"),
    (
        teams('[{"id": "a", "pose": [0, 0, 0]}]'),
        "own[0].id",
    ),
    (
        teams('[{"id": 1, "pose": [0, 0]}]'),
        "own[0].pose",
    ),
    (
        teams('[{"id": 1, "pose": [0, 0, 0]}]', '[{"id": 1, "pose": [1, NaN, 0]}]'),
        "opp[0].pose",
    ),
    (
        teams('[{"id": 4, "pose": [0, 0, 0]}, {"id": 4, "pose": [1, 1, 0]}]'),
        "own[1].id",
    ),
    (
        teams('[{"id": 1, "pose": [0, 9, 0]}]'),
        "own[0].pose",
    ),
    (situation('"field": "spl1999"'), "field"),
    (situation('"field": {"length": 6, "width": 4}'), "field.goal_width"),
    (situation('"cell": 0'), "cell"),
    (situation('"cell": -0.5'), "cell"),
    (situation('"cell": 4.0'), "cell"),  # a 2 x 1 grid: refused when the grid is built
    (situation('"cell": 0.001'), "cell"),  # 24 million cells
    (situation('"kicks": [0.2]'), "kicks"),  # does not reach the next cell
    (situation('"gamma": 1'), "gamma"),
    (situation('"gamma": 0'), "gamma"),
    (situation('"gamma": 1.0001'), "gamma"),
    (situation('"kicks": []'), "kicks"),
    (situation('"angles": 0'), "angles"),
    (situation('"gama": 0.8'), "gama"),
    (
        teams('[{"id": 1, "pose": [0, 0, 0], "goali": true}]'),
        "own[0].goali",
    ),
]


@pytest.mark.parametrize(("text", "key"), BAD)
def test_bad_input_gives_one_line_and_exit_2(
    text: str, key: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "situation.json"
    path.write_text(text, encoding="utf-8")
    assert_one_line_error(*run_main(["decide", str(path)], capsys), key)


def test_missing_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "nowhere.json"
    assert_one_line_error(*run_main(["decide", str(path)], capsys), "nowhere.json")


def test_a_directory_is_not_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert_one_line_error(*run_main(["decide", str(tmp_path)], capsys), str(tmp_path))


def test_not_utf8(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "latin1.json"
    path.write_bytes(b'{"ball": "\xe9"}')
    assert_one_line_error(*run_main(["decide", str(path)], capsys), "UTF-8")


def test_bad_stdin(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO(situation('"gamma": 2')))
    assert_one_line_error(*run_main(["decide", "-"], capsys), "gamma")


def test_good_stdin(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO(GOOD_TEXT))
    code, out, err = run_main(["decide", "-"], capsys)
    assert (code, err) == (0, "")
    assert out.count("\n") == 1
    assert_decision_schema(json.loads(out))


def test_good_file_with_indent(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "s.json"
    path.write_text(GOOD_TEXT, encoding="utf-8")
    code, out, err = run_main(["decide", str(path), "--indent", "2"], capsys)
    assert (code, err) == (0, "")
    assert out.count("\n") > 100
    plain = json.loads(out)
    assert_decision_schema(plain)
    code, compact, _ = run_main(["decide", str(path)], capsys)
    assert json.loads(compact) == plain


def test_usage_errors_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run_main(["decide"], capsys)
    assert code == 2
    assert "Traceback" not in err
    code, _, err = run_main(["frobnicate"], capsys)
    assert code == 2


def test_tiny_cell_is_a_one_line_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "s.json"
    path.write_text(situation('"cell": 1e-320'), encoding="utf-8")
    assert_one_line_error(*run_main(["decide", str(path)], capsys), "cell")


def test_huge_field_is_a_one_line_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "s.json"
    path.write_text(situation('"field": {"length": 1e308, "width": 4, "goal_width": 1}'), encoding="utf-8")
    assert_one_line_error(*run_main(["decide", str(path)], capsys), "field")


def test_huge_kick_decides_or_is_a_one_line_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "s.json"
    path.write_text(situation('"kicks": [1e200]'), encoding="utf-8")
    code, _, err = run_main(["decide", str(path)], capsys)
    assert code == 0 or "kicks" in err
    assert "Traceback" not in err


def test_unknown_key_with_a_newline_is_still_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "s.json"
    path.write_text(situation('"ga\\nma": 0.8'), encoding="utf-8")
    assert_one_line_error(*run_main(["decide", str(path)], capsys), "ga")


# ------------------------------------------------------------- real subprocesses


def run(args: list[str], stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [*command(), *args], input=stdin, capture_output=True, text=True, timeout=120, check=False
    )


def test_subprocess_decides_from_stdin() -> None:
    p = run(["decide", "-"], GOOD_TEXT)
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""
    assert_decision_schema(json.loads(p.stdout))


def test_subprocess_nan_ball(tmp_path: Path) -> None:
    path = tmp_path / "nan.json"
    path.write_text(situation("", ball="[NaN, 0.0]"), encoding="utf-8")
    p = run(["decide", str(path)])
    assert_one_line_error(p.returncode, p.stdout, p.stderr, "ball[0]")


def test_subprocess_invalid_json_on_stdin() -> None:
    p = run(["decide", "-"], '{"ball": [0, 0], "own": [')
    assert_one_line_error(p.returncode, p.stdout, p.stderr, "<stdin>")
