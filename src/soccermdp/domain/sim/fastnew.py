"""Faster constructors for the simulator's frozen value classes.

A frozen dataclass's generated ``__init__`` assigns every field through
``object.__setattr__``, looked up afresh per field and call.  The engine and
the perception build about a hundred such small objects per 100 ms of
simulated time (states, robot states, poses, perceptions), and that
construction was a good part of the simulator's own cost.  :func:`maker`
returns a function that builds the very same object (same class, same field
values; nothing else happens in those ``__init__`` methods) by calling the
slots' descriptors directly, about twice as fast.

It accepts only frozen, slotted dataclasses without ``__post_init__`` (where
``__init__`` does nothing but assign), and the made function takes every
field, positionally, in declaration order (no defaults).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


def maker(cls: type[T]) -> Callable[..., T]:
    """``f(*all_fields) == cls(*all_fields)``, built without ``cls.__init__``."""
    params = getattr(cls, "__dataclass_params__", None)
    if params is None or not params.frozen or "__slots__" not in cls.__dict__:
        raise TypeError(f"{cls.__name__} is not a frozen, slotted dataclass")
    if hasattr(cls, "__post_init__"):
        raise TypeError(f"{cls.__name__}.__init__ does more than assign fields")
    names = [f.name for f in dataclasses.fields(cls)]  # type: ignore[arg-type]
    if not all(n.isidentifier() for n in names):  # pragma: no cover - dataclasses guarantee it
        raise TypeError(f"{cls.__name__}: unexpected field names")
    ns: dict[str, Any] = {"new": object.__new__, "cls": cls}
    ns.update({f"set_{n}": getattr(cls, n).__set__ for n in names})
    # One straight-line function per class, as dataclasses itself generates __init__.
    src = (
        f"def make_{cls.__name__}({', '.join(names)}):\n"
        "    o = new(cls)\n"
        + "".join(f"    set_{n}(o, {n})\n" for n in names)
        + "    return o\n"
    )
    exec(src, ns)  # the source is built above from the dataclass's own field names
    made: Callable[..., T] = ns[f"make_{cls.__name__}"]
    return made
