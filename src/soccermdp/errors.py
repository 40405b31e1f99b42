"""The one exception type for a user's mistake."""

from __future__ import annotations


class InputError(ValueError):
    """Bad input: names the offending key so the message can be shown as is."""

    def __init__(self, key: str, problem: str) -> None:
        self.key = key
        self.problem = problem
        super().__init__(f"{key}: {problem}" if key else problem)
