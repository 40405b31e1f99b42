"""The robot contract stands alone: it depends on no decision core and defines one brain-factory type."""

from __future__ import annotations

import subprocess
import sys


def test_the_contract_imports_no_decision_core() -> None:
    """``Annotation`` (and the value grid it carries) depend on plain arrays, not on ``mdp``."""
    code = (
        "import sys; import soccermdp.domain.sim.types, soccermdp.domain.codec; "
        "core = sorted(m for m in sys.modules if m.startswith(('soccermdp.domain.mdp', "
        "'soccermdp.domain.decision', 'soccermdp.domain.solver', 'soccermdp.domain.teams'))); "
        "print(core); sys.exit(1 if core else 0)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stdout + out.stderr


def test_one_brain_factory_type() -> None:
    from soccermdp.domain.sim import types
    from soccermdp.domain.teams import registry
    from soccermdp.infra import robot_client, team_loader

    for module in (registry, robot_client, team_loader):  # each uses the contract's, defines none
        assert vars(module)["BrainFactory"] is types.BrainFactory, module.__name__
