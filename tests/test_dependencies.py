"""Regression: what the command line and the team registry import is a core dependency.

A core install (``pip install soccermdp``, no extras) could not load the registry: the
``bhuman`` team imports scipy, which only the ``learn`` and ``rl`` extras named.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import tomllib
from importlib.metadata import packages_distributions
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: Modules a core install must be able to import (the CLI loads the rest lazily).
CORE_MODULES = ["soccermdp.infra.cli", "soccermdp.domain.teams.registry", "soccermdp.domain.decision"]


def _core_dependencies() -> set[str]:
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    return {re.split(r"[<>=!~\[; ]", d, maxsplit=1)[0].lower().replace("_", "-") for d in deps}


def _imported_distributions() -> set[str]:
    code = (
        "import json, sys\n"
        + "".join(f"import {m}\n" for m in CORE_MODULES)
        + "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))"
    )
    cmd = [sys.executable, "-c", code]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, timeout=120)
    tops = json.loads(out.stdout)
    dists = packages_distributions()
    found: set[str] = set()
    for top in tops:
        for d in dists.get(top, []):
            found.add(d.lower().replace("_", "-"))
    return found - {"soccermdp"}


def test_every_distribution_the_core_modules_import_is_a_core_dependency() -> None:
    imported = _imported_distributions()
    assert "numpy" in imported  # the probe sees third-party imports at all
    # distributions that come in as dependencies of a core dependency (not imported by us directly)
    transitive = {"contourpy", "cycler", "fonttools", "kiwisolver", "packaging", "pillow", "pyparsing",
                  "python-dateutil", "six", "llvmlite", "cffi", "pycparser", "aiohappyeyeballs",
                  "aiosignal", "attrs", "frozenlist", "multidict", "propcache", "yarl", "idna",
                  "typing-extensions",
                  "pyyaml",  # numba reads its optional config file with it when it is installed
                  "setuptools"}  # its .pth hook (_distutils_hack) is loaded by every interpreter
    missing = imported - _core_dependencies() - transitive
    assert not missing, f"imported at load but not core dependencies: {sorted(missing)}"
