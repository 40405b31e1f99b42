"""Every name a user may give for a team, resolved in one place.

Three kinds of names (docs/brain-api.md):

* a built-in team or a parameter variant of ``mdp`` (``mdp``, ``mdp@gamma=0.8``): the pure
  registry :mod:`soccermdp.domain.teams.registry`;
* ``package.module:factory`` (``factory`` may be dotted, ``module:Class.make``): imported here;
* a name another installed package registers in the entry-point group ``soccermdp.teams``
  (``[project.entry-points."soccermdp.teams"] my-team = "my_team:make_team"``).

Importing user code is the edge of the program, so it lives in infra and the domain
registry stays a table of built-in teams.  Built-in names win over plugin names.
Every failure is an :class:`InputError` on key ``team`` (one line, no traceback).
"""

from __future__ import annotations

import importlib
import importlib.metadata
import inspect
from collections.abc import Callable
from typing import Any, cast

from soccermdp.domain.sim.types import BrainFactory
from soccermdp.domain.teams.registry import ALIASES, TeamSpec, get_team, list_teams
from soccermdp.errors import InputError

#: The entry-point group installed teams register in.
ENTRY_POINT_GROUP = "soccermdp.teams"
#: The Brain API version this soccermdp offers (docs/brain-api.md).
BRAIN_API_VERSION = 1


def _first_line(obj: object) -> str:
    doc = inspect.getdoc(obj) or ""
    return doc.strip().splitlines()[0] if doc.strip() else ""


def _checked_factory(name: str, obj: object) -> BrainFactory:
    if not callable(obj):
        raise InputError("team", f"{name!r} is not callable (a team factory takes number, preset, rng)")
    return cast(BrainFactory, obj)


def _import_factory(name: str) -> TeamSpec:
    """``package.module:factory``: import the module, look the (dotted) attribute up."""
    module, _, attr = name.partition(":")
    if not module or not attr:
        raise InputError("team", f"{name!r}: expected package.module:factory")
    try:
        obj: Any = importlib.import_module(module)
    except ImportError as exc:
        raise InputError("team", f"cannot load {name!r}: {exc}") from None
    except Exception as exc:  # the user's module raised while importing
        raise InputError(
            "team", f"cannot load {name!r}: importing {module} raised {type(exc).__name__}: {exc}"
        ) from None
    for part in attr.split("."):
        try:
            obj = getattr(obj, part)
        except AttributeError:
            raise InputError("team", f"cannot load {name!r}: {module} has no attribute {attr!r}") from None
    factory = _checked_factory(name, obj)
    return TeamSpec(name, _first_line(obj) or f"user team {name}", factory)


def _entry_points() -> list[importlib.metadata.EntryPoint]:
    eps = importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)
    builtin = {t.name for t in list_teams()} | set(ALIASES)
    seen: set[str] = set()
    out = []
    for ep in sorted(eps, key=lambda e: e.name):
        if ep.name in builtin or ep.name in seen:  # built-ins win; the first of duplicates wins
            continue
        seen.add(ep.name)
        out.append(ep)
    return out


def _load_entry_point(ep: importlib.metadata.EntryPoint) -> TeamSpec:
    try:
        obj = ep.load()
    except Exception as exc:
        raise InputError(
            "team", f"cannot load installed team {ep.name!r} ({ep.value}): {type(exc).__name__}: {exc}"
        ) from None
    factory = _checked_factory(ep.name, obj)
    dist = ep.dist.name if ep.dist is not None else "an installed package"
    return TeamSpec(ep.name, _first_line(obj) or f"installed team from {dist} ({ep.value})", factory)


def resolve_team(name: str) -> TeamSpec:
    """The team ``name`` names (see the module docstring); an InputError on "team" otherwise."""
    if not isinstance(name, str) or not name:
        raise InputError("team", f"expected a team name, got {name!r}")
    if ":" in name:
        return _import_factory(name)
    if "@" in name or name in ALIASES:
        return get_team(name)
    for t in list_teams():
        if t.name == name:
            return t
    for ep in _entry_points():
        if ep.name == name:
            return _load_entry_point(ep)
    known = ", ".join([*(t.name for t in list_teams()), *ALIASES, *(ep.name for ep in _entry_points())])
    raise InputError(
        "team", f"unknown team {name!r} (known: {known}; or package.module:factory, docs/brain-api.md)"
    )


def installed_team_names() -> list[str]:
    """The names installed packages register in ``soccermdp.teams`` (not loaded)."""
    return [ep.name for ep in _entry_points()]


def all_teams() -> list[TeamSpec]:
    """The built-in teams, then every installed plugin team (a plugin that cannot load is described so)."""
    out = list(list_teams())
    for ep in _entry_points():
        try:
            out.append(_load_entry_point(ep))
        except InputError as exc:
            out.append(TeamSpec(ep.name, f"(broken) {exc.problem}", _broken(exc)))
    return out


def _broken(exc: InputError) -> BrainFactory:
    def make(*args: object, **kwargs: object) -> Any:
        raise exc

    return cast(BrainFactory, make)


#: A function that resolves a team name (what the CLI and the tournament take).
Resolver = Callable[[str], TeamSpec]
