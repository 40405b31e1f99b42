"""A long ``soccermdp match`` on a terminal shows a progress bar of the playing time; piped, nothing."""

from __future__ import annotations

import fcntl
import os
import pty
import select
import struct
import subprocess
import sys
import termios

from tests.infra.cli_process import ENV, REPO, run_cli

#: (Subprocesses import this checkout's code, whatever PYTHONPATH other tests left behind: ENV.)
ARGS = ["match", "--home", "chaser", "--away", "chaser", "--duration", "120"]


def _run_on_a_terminal() -> tuple[str, str]:
    """The match with standard error on a pseudo-terminal of 100 x 30: (stdout, what the terminal got)."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 100, 0, 0))
    p = subprocess.Popen(
        [sys.executable, "-m", "soccermdp.infra.cli", *ARGS],
        cwd=REPO,
        env=ENV,
        stdout=subprocess.PIPE,
        stderr=slave,
    )
    os.close(slave)
    got = b""
    while True:
        ready, _, _ = select.select([master], [], [], 300)
        if not ready:
            break
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        got += chunk
    os.close(master)
    out = p.stdout.read() if p.stdout is not None else b""
    assert p.wait(timeout=300) == 0
    return out.decode(), got.decode(errors="replace")


def test_a_terminal_gets_a_progress_bar_and_stdout_only_the_result() -> None:
    out, terminal = _run_on_a_terminal()
    assert "playing time:" in terminal
    assert "/120 s" in terminal
    assert out.startswith("chaser 0 - 0 chaser") or out.startswith("chaser ")
    assert "playing time:" not in out


def test_no_bar_when_standard_error_is_not_a_terminal() -> None:
    r = run_cli(*ARGS)
    assert r.returncode == 0
    assert r.stderr == ""
