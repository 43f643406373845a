"""Recordings of runs, as MCAP files and as a live view, for Foxglove and for ``p3at log``.

- :mod:`~p3at_mj.recording.schemas`: topics, frames, message schemas, the ``/episode`` lines.
- :mod:`~p3at_mj.recording.encoding`: the messages as protobuf and JSON bytes.
- :mod:`~p3at_mj.recording.foxglove_scene`: a world as a Foxglove scene.
- :mod:`~p3at_mj.recording.sinks`: an MCAP file and :class:`LiveServer`, the Foxglove WebSocket
  server, behind foxglove-sdk's one version check.
- :mod:`~p3at_mj.recording.guard`: Ctrl-C and signal handlers wait for a record to be written.
- :mod:`~p3at_mj.recording.recorder`: :class:`Recorder`, which writes files and feeds the live
  view, from :mod:`~p3at_mj.recording.episode` (the clock, the open episode, the steps of a
  batch) and :mod:`~p3at_mj.recording.rotation` (the files of a rotated recording).
- :mod:`~p3at_mj.recording.reader`: :func:`read_summary`, what ``p3at log`` prints.
- :mod:`~p3at_mj.recording.cli`: ``p3at log`` and the ``--live`` options.
"""

from __future__ import annotations

from p3at_mj.recording.foxglove_scene import build_scene, prism_triangles
from p3at_mj.recording.reader import ChannelSummary, LogSummary, read_summary
from p3at_mj.recording.recorder import Recorder
from p3at_mj.recording.rotation import part_path
from p3at_mj.recording.schemas import (
    JSON_TOPICS,
    PROTO_TOPICS,
    STEP_SCHEMA,
    TRAIN_SCHEMA,
    VALIDATION_SCHEMA,
    EpisodeSummary,
)
from p3at_mj.recording.sinks import LiveServer

__all__ = [
    "JSON_TOPICS",
    "PROTO_TOPICS",
    "STEP_SCHEMA",
    "TRAIN_SCHEMA",
    "VALIDATION_SCHEMA",
    "ChannelSummary",
    "EpisodeSummary",
    "LiveServer",
    "LogSummary",
    "Recorder",
    "build_scene",
    "part_path",
    "prism_triangles",
    "read_summary",
]
