"""The line that says which machine a measurement ran on.

Every table in ``benchmarks/`` prints it under its rows, so that a number quoted in the docs
carries its code and machine: the package version (this source tree's ``__version__``; an
editable install's metadata keeps the version it was installed with), CPU model, logical
CPUs, operating system, load average at the time, the Python version and the versions of the
libraries the measurement depends on.
"""

from __future__ import annotations

import os
import platform
from importlib import metadata
from pathlib import Path

from soccermdp import __version__


def cpu_model(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The CPU's model name (Linux's ``/proc/cpuinfo``; elsewhere what ``platform`` knows)."""
    try:
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "?"


def package_version(name: str) -> str:
    """The installed version of distribution ``name``, "?" when it is not installed."""
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "?"


def describe(*packages: str, note: str = "") -> str:
    """One line: soccermdp's version, CPU, logical CPUs (``note`` after them, e.g. "pinned
    to 1"), OS, load, Python, then ``name version`` of each of ``packages`` in the order given."""
    cpus = f"{os.cpu_count()} logical CPUs" + (f" ({note})" if note else "")
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "?"
    libs = "".join(f", {p} {package_version(p)}" for p in packages)
    return (
        f"soccermdp {__version__}; {cpu_model()}; {cpus}; {platform.system()} {platform.release()}; "
        f"load {load}; Python {platform.python_version()}{libs}"
    )
