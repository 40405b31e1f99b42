"""Run ``soccermdp`` in a child process, as a user's shell does (for the command-line tests)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
#: The child imports this checkout's package and the tests' helper teams.
ENV = dict(os.environ, PYTHONPATH=os.pathsep.join([str(REPO / "src"), str(REPO)]))


def run_cli(
    *args: str,
    stdin: str | None = None,
    env: dict[str, str] | None = None,
    cwd: Path = REPO,
    timeout: float = 300.0,
) -> subprocess.CompletedProcess[str]:
    """``python -m soccermdp.infra.cli ARGS``: its exit code and text output (never raises on exit)."""
    return subprocess.run(
        [sys.executable, "-m", "soccermdp.infra.cli", *args],
        input=stdin,
        cwd=cwd,
        env=ENV if env is None else env,
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


def sigint_as_a_terminal() -> None:
    """``preexec_fn`` for a child that a test interrupts as Ctrl-C would: SIGINT's default action.

    A process started in the background of a non-interactive shell (``cmd &``, as a CI runner
    or ``nohup`` script may start the test suite) inherits SIGINT *ignored*, and Python then
    installs no KeyboardInterrupt handler: the child would never see the test's Ctrl-C (a
    fresh-clone run of the suite started that way failed the two Ctrl-C tests, exit 0 for 130
    and a viewer that did not stop).  A user's terminal gives the default; so does this.
    """
    signal.signal(signal.SIGINT, signal.SIG_DFL)
