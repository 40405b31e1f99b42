"""The match viewer: live and replay in the browser, and paper-style figures.

* :func:`start_live_viewer` -> :class:`LiveViewer` (``url``, ``sink``, ``close``): the
  live viewer for ``soccermdp match --view``;
* :func:`start_replay_viewer`: ``soccermdp replay LOG``;
* :mod:`.figure`: ``soccermdp figure`` (matplotlib).

See ``docs/viewer.md``.
"""

from soccermdp.infra.viewer.adapter import LogError
from soccermdp.infra.viewer.live import LiveSink, LiveViewer, start_live_viewer
from soccermdp.infra.viewer.replay import ReplayViewer, start_replay_viewer
from soccermdp.infra.viewer.server import PortError

__all__ = [
    "LiveSink",
    "LiveViewer",
    "LogError",
    "PortError",
    "ReplayViewer",
    "start_live_viewer",
    "start_replay_viewer",
]
