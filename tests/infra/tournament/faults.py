"""Matches that go wrong on purpose, run in real worker processes (picklable by reference)."""

from __future__ import annotations

import os

from soccermdp.infra.tournament.adapter import MatchRecord, play
from soccermdp.infra.tournament.plan import MatchTask


def raise_on_first(task: MatchTask) -> MatchRecord:
    """Match 0 raises (a bug); the others are played."""
    if task.index == 0:
        raise RuntimeError("deliberate failure in match 0")
    return play(task)


def die_on_first(task: MatchTask) -> MatchRecord:
    """Match 0 kills its worker process every time; the others are played."""
    if task.index == 0:
        os._exit(3)
    return play(task)
