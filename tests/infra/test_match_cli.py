"""``soccermdp match`` / ``soccermdp teams``: results, determinism, scenarios, bad input."""

from __future__ import annotations

import gzip
import json
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from soccermdp.domain.config import Preset
from soccermdp.domain.sim.types import BodySpec, Brain
from soccermdp.errors import InputError
from soccermdp.infra import cli, match_cli
from tests.domain.sim.brains import STANDOFF, Chaser, Stander


@dataclass(frozen=True)
class Scripted:
    name: str
    description: str

    def make(
        self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
    ) -> Brain:
        if self.name == "stander" or number == 1:
            return Stander()
        return Chaser(aim_y=float(rng.uniform(-0.3, 0.3)))


TEAMS = {t.name: t for t in (Scripted("chaser", "goes for the ball"), Scripted("stander", "stands"))}


def resolve(name: str) -> match_cli.TeamFactory:
    try:
        return TEAMS[name]
    except KeyError:
        raise InputError("team", f"unknown team {name!r} (known: chaser, stander)") from None


def run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    try:
        code = match_cli.main(argv, resolve)
    except SystemExit as exc:
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


BASE = ["match", "--home", "chaser", "--away", "stander", "--seed", "3", "--duration", "20"]


def test_json_result(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, out, err = run([*BASE, "--json", "--noise", "realistic", "--log", str(tmp_path / "m.gz")], capsys)
    assert code == 0, err
    obj = json.loads(out)
    assert obj["home"] == "chaser"
    assert obj["away"] == "stander"
    assert obj["duration"] == 20.0
    assert obj["seed"] == 3
    assert isinstance(obj["score"], list)
    assert len(obj["score"]) == 2
    assert obj["score"][0] == len([g for g in obj["goals"] if g["side"] == "home"])
    assert (tmp_path / "m.gz").exists()


def test_text_result(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(BASE, capsys)
    assert code == 0
    assert out.startswith("chaser ")
    assert " stander" in out
    assert "seed 3" in out


def test_cli_logs_are_byte_identical(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    a, b = tmp_path / "a.gz", tmp_path / "b.gz"
    assert run([*BASE, "--noise", "realistic", "--log", str(a)], capsys)[0] == 0
    assert run([*BASE, "--noise", "realistic", "--log", str(b)], capsys)[0] == 0
    assert a.read_bytes() == b.read_bytes()


def test_scenario_starts_the_match_there(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    sc = tmp_path / "sc.json"
    sc.write_text(
        json.dumps(
            {
                "phase": "playing",
                "ball": [1.8, 0.0],
                "home": [{"number": 2, "pose": [1.8 - STANDOFF, 0.0, 0.0]}],
                "away": [{"number": 1, "pose": [2.7, 1.0, 3.14159]}],
            }
        )
    )
    code, out, err = run([*BASE, "--scenario", str(sc), "--json", "--duration", "10"], capsys)
    assert code == 0, err
    obj = json.loads(out)
    assert obj["goals"][0]["side"] == "home"
    assert obj["goals"][0]["t"] < 5.0


def write(tmp_path: Path, obj: object) -> str:
    p = tmp_path / "bad.json"
    p.write_text(json.dumps(obj))
    return str(p)


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--home", "nosuchteam"], "nosuchteam"),
        (["--noise", "foggy"], "foggy"),
        (["--duration", "-5"], "--duration"),
        (["--duration", "1e9"], "--duration"),  # the one check, keyed by the option
        (["--duration", "nan"], "--duration"),
        (["--field", "mars"], "mars"),
        (["--robots", "0"], "--robots"),
        (["--robots", "40"], "--robots"),
        (["--log", "/nonexistent-dir/x/m.gz"], "/nonexistent-dir/x/m.gz"),
        (["--scenario", "/nonexistent.json"], "/nonexistent.json"),
        (["--placement", "-0.1"], "--placement"),
        (["--placement", "nan"], "--placement"),
        (["--placement", "0.6"], "--placement"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(
    capsys: pytest.CaptureFixture[str], extra: list[str], needle: str
) -> None:
    code, out, err = run([*BASE, *extra], capsys)
    assert code == 2
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("soccermdp match: error:"), err
    assert needle in lines[0]
    assert "Traceback" not in err


@pytest.mark.parametrize(
    ("scenario", "needle"),
    [
        ({"home": []}, "ball"),
        ({"ball": [0, 0], "home": [{"number": 1, "pose": [5.0, 0.0]}]}, "home[number 1].pose"),
        ({"ball": [0, 0], "away": [{"number": 2, "pose": [0.0, -3.0, 0.0]}]}, "outside the field"),
        ([1, 2], "expected a JSON object"),
    ],
)
def test_bad_scenarios(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, scenario: object, needle: str
) -> None:
    code, _, err = run([*BASE, "--scenario", write(tmp_path, scenario)], capsys)
    assert code == 2
    assert len(err.strip().splitlines()) == 1
    assert needle in err
    assert "bad.json" in err


_FOUR_HOME = [
    {"number": 1, "pose": [-2.7, 0.0, 0.0]}, {"number": 2, "pose": [0.2, 0.2, 0.0]},
    {"number": 3, "pose": [-1.2, 0.9, 0.0]}, {"number": 4, "pose": [-1.0, -0.9, 0.0]},
]


@pytest.mark.parametrize(
    ("scenario", "extra", "needle"),
    [
        # regression: more robots than --robots gives the team played on, all of them
        ({"ball": [0.5, 0.2], "home": _FOUR_HOME}, ["--robots", "2"], "home: 4 robots, but a team has 2"),
        ({"ball": [0.5, 0.2], "away": _FOUR_HOME[:2]}, ["--robots", "1"], "away: 2 robots, but a team has 1"),
    ],
)
def test_a_scenario_with_more_robots_than_the_team_is_refused(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, scenario: object, extra: list[str], needle: str
) -> None:
    code, out, err = run([*BASE, "--scenario", write(tmp_path, scenario), *extra], capsys)
    assert code == 2
    assert out == ""
    assert len(err.strip().splitlines()) == 1, err
    assert needle in err


def test_invalid_json_scenario(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    p = tmp_path / "broken.json"
    p.write_text("{ball: ")
    code, _, err = run([*BASE, "--scenario", str(p)], capsys)
    assert code == 2
    assert "invalid JSON" in err


def test_teams_lists_the_registry(capsys: pytest.CaptureFixture[str]) -> None:
    from soccermdp.domain.teams.registry import list_aliases, list_teams

    assert cli.main(["teams"]) == 0
    out = capsys.readouterr().out.splitlines()
    names = [t.name for t in list_teams()] + [a.name for a in list_aliases()]
    assert [line.split()[0] for line in out] == names
    assert all(len(line.split()) > 1 for line in out)


@pytest.mark.slow
def test_real_cli_with_registry_teams(tmp_path: Path) -> None:
    log = tmp_path / "m.jsonl.gz"
    cmd = [sys.executable, "-m", "soccermdp.infra.cli", "match", "--home", "chaser", "--away", "chaser"]
    cmd += ["--seed", "1", "--duration", "30", "--noise", "realistic", "--log", str(log), "--json"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False)
    assert p.returncode == 0, p.stderr
    obj = json.loads(p.stdout)
    assert set(obj) >= {"home", "away", "score", "duration", "seed"}
    assert log.stat().st_size > 0
    q = subprocess.run(
        [*cmd[:-5], "--home", "nobody"], capture_output=True, text=True, timeout=60, check=False
    )
    assert q.returncode == 2
    assert "nobody" in q.stderr
    assert "Traceback" not in q.stderr


def _frames(path: Path) -> list[str]:
    """The log without its header (which names the seed)."""
    with gzip.open(path, "rt") as f:
        return f.read().splitlines()[1:]


def test_placement_makes_perfect_noise_seeds_play_different_matches(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    # real, deterministic teams: with perfect noise only the start can tell two seeds apart
    base = ["match", "--home", "chaser", "--away", "chaser", "--duration", "10", "--noise", "perfect"]

    def log(name: str, *extra: str) -> list[str]:
        code = match_cli.main([*base, *extra, "--log", str(tmp_path / name)], match_cli.registry_resolve)
        assert code == 0
        return _frames(tmp_path / name)

    assert log("s1.gz", "--seed", "1") == log("s2.gz", "--seed", "2")
    placed1 = log("p1.gz", "--seed", "1", "--placement", "0.05")
    assert placed1 != log("p2.gz", "--seed", "2", "--placement", "0.05")
    assert placed1 != log("s1.gz", "--seed", "1")
    assert placed1 == log("p1b.gz", "--seed", "1", "--placement", "0.05")
    with gzip.open(tmp_path / "p1.gz", "rt") as f:
        assert json.loads(f.readline())["options"]["placement"] == 0.05
    capsys.readouterr()


def test_placement_and_a_scenario_exclude_each_other(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    scenario = write(tmp_path, {"ball": [0, 0]})
    code, _, err = run([*BASE, "--placement", "0.05", "--scenario", scenario], capsys)
    assert code == 2
    assert "--placement" in err
    assert "Traceback" not in err
