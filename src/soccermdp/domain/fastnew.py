"""Faster constructors for frozen value classes built in the hot loops.

A frozen dataclass's generated ``__init__`` assigns every field through
``object.__setattr__``, looked up afresh per field and call.  The engine and
the perception build about a hundred such small objects per 100 ms of
simulated time (states, robot states, poses, perceptions), every robot's
decision another dozen (values, kick tables, roles, decisions).  :func:`maker`
returns a function that builds the very same object (same class, same field
values; nothing else happens in those ``__init__`` methods), two to four times
as fast: by calling the slots' descriptors directly, or, for a class without
slots, by filling the instance's ``__dict__`` in one go.

Kept because it earns its keep (issue 15, measured 2026-12-20 on the shared
2-core machine, CPU time): a 120 s ``mdp-aligned`` v ``dominant`` match on
spl2009 builds ~210,000 such objects, and the made functions save about 0.26 s
of its ~1.1-1.3 s (about a fifth); with plain constructors the thinks of
``mdp-aligned`` took 1.1x (3 a side) to 1.25x (7 a side) as long (medians of
alternating runs).  The generated source is registered in :mod:`linecache`, so a
traceback through a made function shows its lines.

It accepts only frozen dataclasses without ``__post_init__`` and without
``init=False`` fields (where ``__init__`` does nothing but assign them all), and
the made function takes every field, positionally, in declaration order (no
defaults).
"""

from __future__ import annotations

import dataclasses
import linecache
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


def maker(cls: type[T]) -> Callable[..., T]:
    """``f(*all_fields) == cls(*all_fields)``, built without ``cls.__init__``."""
    params = getattr(cls, "__dataclass_params__", None)
    if params is None or not params.frozen:
        raise TypeError(f"{cls.__name__} is not a frozen dataclass")
    fields = dataclasses.fields(cls)  # type: ignore[arg-type]
    if hasattr(cls, "__post_init__") or not all(f.init for f in fields):
        raise TypeError(f"{cls.__name__}.__init__ does more than assign fields")
    names = [f.name for f in fields]
    if not all(n.isidentifier() and not n.startswith("__") for n in names):  # pragma: no cover
        raise TypeError(f"{cls.__name__}: unexpected field names")
    ns: dict[str, Any] = {"new": object.__new__, "cls": cls}
    head = f"def make_{cls.__name__}({', '.join(names)}):\n    o = new(cls)\n"
    # One straight-line function per class, as dataclasses itself generates __init__.
    if "__slots__" in cls.__dict__:
        ns.update({f"set_{n}": getattr(cls, n).__set__ for n in names})
        body = "".join(f"    set_{n}(o, {n})\n" for n in names)
    else:  # frozen blocks setattr, not the instance dict: what object.__setattr__ fills
        body = "    o.__dict__.update({" + ", ".join(f"{n!r}: {n}" for n in names) + "})\n"
    src = head + body + "    return o\n"
    filename = f"<soccermdp.fastnew make_{cls.__module__}.{cls.__qualname__}>"
    # the source is built above from the dataclass's own field names
    exec(compile(src, filename, "exec"), ns)
    # what a traceback (and inspect.getsource) reads for that file name
    linecache.cache[filename] = (len(src), None, src.splitlines(keepends=True), filename)
    made: Callable[..., T] = ns[f"make_{cls.__name__}"]
    return made
