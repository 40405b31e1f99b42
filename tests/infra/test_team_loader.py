"""Own teams everywhere: built-in names, ``package.module:factory`` and the ``soccermdp.teams`` entry points.

Entry points are found the way importlib.metadata finds them in real installs: a ``*.dist-info``
directory (METADATA, entry_points.txt) on ``sys.path``.  The slow test pip-installs
``examples/my_team`` for real and plays a tournament with it through the CLI.
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import json
import os
import sqlite3
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from soccermdp.domain.config import PRESETS
from soccermdp.domain.sim.types import BodySpec
from soccermdp.domain.teams.registry import ALIASES, get_team, list_teams
from soccermdp.errors import InputError
from soccermdp.infra.team_loader import ENTRY_POINT_GROUP, all_teams, installed_team_names, resolve_team
from tests.infra.brains import Echo
from tests.infra.cli_process import run_cli

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "my_team"


def _dist(root: Path, dist: str, entries: dict[str, str]) -> None:
    """An installed distribution's metadata, as pip writes it (no code: the targets must be importable)."""
    info = root / f"{dist.replace('-', '_')}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 1.0\n")
    lines = "".join(f"{k} = {v}\n" for k, v in entries.items())
    (info / "entry_points.txt").write_text(f"[{ENTRY_POINT_GROUP}]\n{lines}")


def test_built_in_names_and_variants_come_from_the_registry() -> None:
    for t in list_teams():
        assert resolve_team(t.name) is get_team(t.name)
    v = resolve_team("mdp@gamma=0.8")
    assert v.name == "mdp@gamma=0.8"


def test_best_resolves_everywhere_a_team_name_is_taken_and_is_listed() -> None:
    best = resolve_team("best")
    assert best.name == "best"
    assert best.make is get_team(ALIASES["best"]).make
    assert "best" not in [t.name for t in all_teams()]  # a tournament of all teams plays it once
    out = subprocess.run(
        [sys.executable, "-m", "soccermdp.infra.cli", "teams"], capture_output=True, text=True, check=True,
        env={**os.environ, "PYTHONPATH": str(REPO / "src")},
    ).stdout.splitlines()
    assert out[-1].startswith("best ")
    assert f"alias of {ALIASES['best']}" in out[-1]


def test_an_import_name_loads_the_factory_and_its_brains_think() -> None:
    t = resolve_team("tests.infra.brains:echo")
    assert t.name == "tests.infra.brains:echo"
    brain = t.make(2, PRESETS["spl2009"], np.random.default_rng(0))
    assert isinstance(brain, Echo)
    # a dotted attribute (a class's static factory) works as well
    assert resolve_team("tests.infra.test_team_loader:Holder.make").make is Holder.make


class Holder:
    @staticmethod
    def make(number: int, preset: object, rng: np.random.Generator, body: BodySpec | None = None) -> Echo:
        """Echo brains, from a class."""
        return Echo(number)


@pytest.mark.parametrize(
    ("name", "words"),
    [
        ("no_such_module_xyz:make", ["cannot load", "no_such_module_xyz"]),
        ("tests.infra.brains:nothing_here", ["has no attribute", "nothing_here"]),
        ("tests.infra.test_team_loader:REPO", ["not callable"]),
        ("tests.infra.brains:", ["package.module:factory"]),
        ("tiki-taka", ["unknown team 'tiki-taka'", "mdp", "chaser", "package.module:factory"]),
    ],
)
def test_bad_names_are_one_input_error_on_team(name: str, words: list[str]) -> None:
    with pytest.raises(InputError) as e:
        resolve_team(name)
    assert e.value.key == "team"
    for w in words:
        assert w in str(e.value)
    assert "\n" not in str(e.value)


def test_a_module_that_raises_on_import_is_reported_not_raised(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "exploding_team.py").write_text("raise RuntimeError('boom')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(InputError, match="RuntimeError: boom"):
        resolve_team("exploding_team:make")


def test_installed_entry_points_are_listed_and_resolved(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    _dist(
        tmp_path,
        "fake-teams",
        {
            "echo-team": "tests.infra.brains:echo",
            "chaser": "tests.infra.brains:echo",
            "broken-team": "no_such_module_xyz:make",
        },
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    assert installed_team_names() == ["broken-team", "echo-team"]  # a built-in name is not shadowed
    t = resolve_team("echo-team")
    assert t.name == "echo-team"
    assert isinstance(t.make(3, PRESETS["spl2009"], np.random.default_rng(0)), Echo)
    assert resolve_team("chaser") is get_team("chaser")
    with pytest.raises(InputError, match="cannot load installed team 'broken-team'"):
        resolve_team("broken-team")
    listed = {t.name: t.description for t in all_teams()}
    assert "echo-team" in listed
    assert "mdp" in listed
    assert listed["broken-team"].startswith("(broken)")
    with pytest.raises(InputError) as e:
        resolve_team("nobody")
    assert "echo-team" in str(e.value)


def _cli(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return run_cli(*args, env=env, timeout=600)


def test_match_and_robot_take_an_import_name(tmp_path: Path) -> None:
    path = os.pathsep.join([str(REPO / "src"), str(EXAMPLE / "src"), str(REPO)])
    env = dict(os.environ, PYTHONPATH=path)
    r = _cli(
        "match", "--home", "my_team:make_team", "--away", "chaser", "--duration", "10", "--json", env=env
    )
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["home"] == "my_team:make_team"
    bad = _cli("match", "--home", "my_team:nope", "--away", "chaser", "--duration", "10", env=env)
    assert bad.returncode == 2
    assert bad.stderr.strip().splitlines() == [
        "soccermdp match: error: team: cannot load 'my_team:nope': my_team has no attribute 'nope'"
    ]


def _can_build_offline() -> bool:
    """setuptools >= 70.1 builds wheels itself; older ones need the wheel package (dev extra pins it)."""
    major, minor = (int(x) for x in importlib.metadata.version("setuptools").split(".")[:2])
    return (major, minor) >= (70, 1) or importlib.util.find_spec("wheel") is not None


@pytest.mark.slow
@pytest.mark.skipif(not _can_build_offline(), reason="needs setuptools >= 70.1 or wheel (the dev extra)")
def test_the_example_package_installs_and_plays_a_tournament(tmp_path: Path) -> None:
    target = tmp_path / "site"
    pip = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "--no-deps",
            "--no-build-isolation",
            "--no-index",
            "--target",
            str(target),
            str(EXAMPLE),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert pip.returncode == 0, pip.stderr
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(target), str(REPO / "src")]))
    teams = _cli("teams", env=env)
    assert teams.returncode == 0, teams.stderr
    line = next(x for x in teams.stdout.splitlines() if x.split()[0] == "my-team")
    assert "kick hard" in line  # the factory's docstring describes it
    db = tmp_path / "t.db"
    r = _cli(
        "tournament",
        "--teams",
        "my-team,chaser",
        "--matches",
        "2",
        "--duration",
        "20",
        "--workers",
        "1",
        "--out",
        str(db),
        "--quiet",
        env=env,
    )
    assert r.returncode == 0, r.stderr
    con = sqlite3.connect(db)
    try:
        got = con.execute("SELECT team_a, team_b, COUNT(*) FROM matches GROUP BY team_a, team_b").fetchall()
    finally:
        con.close()
    assert got == [("my-team", "chaser", 2)] or got == [("chaser", "my-team", 2)]
