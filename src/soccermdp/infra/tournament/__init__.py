"""Tournaments: many matches between registered teams, a resumable SQLite store, reports.

Modules: :mod:`.plan` (configuration, schedule, seeds), :mod:`.adapter` (the
only coupling to the simulator and the team registry), :mod:`.executors`
(local process pool, Dask), :mod:`.store` (SQLite), :mod:`.runner`,
:mod:`.report`, :mod:`.cli`.  See ``docs/tournaments.md``.
"""
