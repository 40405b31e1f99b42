"""Hypothesis profiles (deterministic in CI, random locally) and session-wide fixtures.

CI (``CI=true`` in the environment) runs the ``ci`` profile: every property draws the
same examples on every run (``derandomize``: seeded from the test itself) and no example
database is read or written, so a CI result depends on the commit alone.  Locally the
``dev`` profile draws fresh examples each run and keeps failures in ``.hypothesis/``
(ignored by git) to replay them first next time.  ``--hypothesis-profile NAME`` on the
command line overrides either; ``--hypothesis-seed N`` replays one local run.
A failure found once becomes an explicit ``@example`` beside its test.
Neither profile has a deadline: speed is measured in benchmarks/, not in tests, and a
per-example time limit fails on a loaded machine (a 0.2 s default once failed a pure-Python
property of the nubots team while two CI runs shared the two cores).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

from soccermdp.infra import cli

settings.register_profile("ci", derandomize=True, database=None, print_blob=True, deadline=None)
settings.register_profile("dev", deadline=None)
settings.load_profile("ci" if os.environ.get("CI", "").lower() == "true" else "dev")

#: Short real matches whose logs the learning tests read: (home, away, seed, noise, seconds).
LEARNING_MATCHES = (
    ("mdp", "chaser", 3, "realistic", 40.0),
    ("chaser", "mdp", 4, "realistic", 40.0),
)


@pytest.fixture(scope="session")
def match_logs(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    """Logs of :data:`LEARNING_MATCHES`, played once per test session through the CLI."""
    out = tmp_path_factory.mktemp("logs")
    paths = []
    for home, away, seed, noise, duration in LEARNING_MATCHES:
        path = out / f"{home}-{away}-{seed}.jsonl.gz"
        argv = ["match", "--home", home, "--away", away, "--seed", str(seed), "--noise", noise]
        assert cli.main([*argv, "--duration", str(duration), "--log", str(path)]) == 0
        paths.append(path)
    return paths
