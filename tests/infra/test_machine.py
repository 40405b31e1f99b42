"""The machine line every benchmark prints."""

from __future__ import annotations

import os
import platform
from importlib import metadata
from pathlib import Path

from soccermdp.infra.machine import cpu_model, describe, package_version


def test_the_cpu_model_is_read_from_cpuinfo(tmp_path: Path) -> None:
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nvendor_id\t: X\nmodel name\t: Example CPU @ 2.00GHz\nflags\t: a b\n")
    assert cpu_model(info) == "Example CPU @ 2.00GHz"
    assert cpu_model(tmp_path / "absent") == (platform.processor() or platform.machine() or "?")


def test_the_line_names_the_machine_and_each_library_in_order() -> None:
    line = describe("numpy", "pymunk", note="pinned to 1")
    assert f"{os.cpu_count()} logical CPUs (pinned to 1)" in line
    assert f"Python {platform.python_version()}" in line
    numpy_at = line.index(f"numpy {metadata.version('numpy')}")
    assert line.index(f"pymunk {metadata.version('pymunk')}") > numpy_at
    assert "load " in line


def test_a_library_that_is_not_installed_is_a_question_mark() -> None:
    assert package_version("no-such-distribution-soccermdp") == "?"
    assert describe("no-such-distribution-soccermdp").endswith("no-such-distribution-soccermdp ?")


def test_the_line_starts_with_this_source_tree_s_version() -> None:
    """The code's own version, not an editable install's metadata (which keeps the version it
    was installed with)."""
    import soccermdp

    assert describe().startswith(f"soccermdp {soccermdp.__version__}; ")
