"""The benchmark scripts still run against the package as it is (a short run of each kind).

Session 8 found ``bench_stages.py`` broken for a session: it patched
``kernels.position_robot`` after that kernel had moved to ``position_kernels``, and nothing
ran it.  These runs are too short to measure anything; they check that each script plays,
prints its table and exits 0.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow


def _run(script: str, *args: str) -> str:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    done = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / script), *args],
        capture_output=True, text=True, env=env, timeout=600, check=False,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def test_bench_stages_times_every_stage_it_patches() -> None:
    out = _run("bench_stages.py", "--duration", "3")
    for stage in ("solver.solve_and_kick", "position_kernels.position_robot", "kick_kernels.aligned_q",
                  "Perceiver.perceive", "Engine.advance"):
        assert stage in out


def test_bench_engine_prints_its_table() -> None:
    out = _run(
        "bench_engine.py", "--home", "mdp-aligned", "--away", "chaser", "--duration", "3", "--runs", "1"
    )
    assert "med." in out
    assert "x real" in out
