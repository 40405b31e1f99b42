"""fastnew.maker builds the very objects the dataclass constructors build, and refuses what it cannot."""

from __future__ import annotations

from dataclasses import FrozenInstanceError, dataclass, field, fields

import numpy as np
import pytest

from soccermdp.domain.fastnew import maker
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.kicking import KickEvaluation


@dataclass(frozen=True)
class Unslotted:
    a: int
    b: str = "x"


@dataclass(frozen=True, slots=True)
class Slotted:
    a: int
    b: tuple[int, ...] = ()


@pytest.mark.parametrize(
    ("cls", "args"),
    [(Unslotted, (1, "y")), (Slotted, (2, (3, 4))), (Pose, (1.0, -2.0, 0.5)), (Point, (0.0, 3.0))],
)
def test_made_objects_equal_constructed_ones(cls: type, args: tuple[object, ...]) -> None:
    made: object = maker(cls)(*args)
    built = cls(*args)
    assert type(made) is cls
    assert made == built
    assert hash(made) == hash(built)
    assert repr(made) == repr(built)
    with pytest.raises(FrozenInstanceError):  # still frozen
        setattr(made, fields(built)[0].name, 5)


def test_an_unslotted_class_gets_its_fields_in_the_instance_dict() -> None:
    a, d = np.zeros(2), np.ones(3)
    ev = maker(KickEvaluation)(Point(0.0, 0.0), a, d, a, d, d, a, 1, 2)
    assert ev.__dict__.keys() == {
        "ball", "angles", "distances", "targets", "q_us", "q_them", "outcomes", "best", "worst"
    }
    assert ev.angles is a
    assert (ev.best, ev.worst) == (1, 2)


@dataclass
class Mutable:
    a: int


@dataclass(frozen=True)
class Checked:
    a: int

    def __post_init__(self) -> None:
        if self.a < 0:
            raise ValueError("a")


@dataclass(frozen=True)
class Derived:
    a: int
    b: int = field(init=False, default=0)


@pytest.mark.parametrize("cls", [Mutable, Checked, Derived, int])
def test_refuses_classes_whose_init_does_more_than_assign(cls: type) -> None:
    with pytest.raises(TypeError):
        maker(cls)


def test_made_functions_have_their_source_for_tracebacks() -> None:
    """The generated constructors are registered in linecache, where a traceback reads their lines."""
    import inspect
    import linecache

    made = maker(Slotted)
    assert "def make_Slotted(a, b):" in inspect.getsource(made)
    code = made.__code__
    assert linecache.getline(code.co_filename, code.co_firstlineno).startswith("def make_Slotted")
    assert linecache.getline(code.co_filename, code.co_firstlineno + 2).strip() == "set_a(o, a)"
