"""The files of a recording: part names, the metadata each part repeats, when to start the next.

A recorder with ``rotate_every_s`` or ``max_bytes`` closes its file when it is due and goes on in
``run-0001.mcap``, ``run-0002.mcap``, ... next to ``run.mcap`` (:func:`part_path`); each part
begins with the run's metadata records and the ``p3at.recorder`` record (:class:`FileParts`).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from p3at_mj.recording.encoding import json_text
from p3at_mj.recording.sinks import McapSink


def part_path(path: str | Path, index: int) -> Path:
    """The file name of rotation part ``index`` of a recording (part 0 is ``path`` itself).

    Args:
        path: The path given to :class:`Recorder`.
        index: Part number, 0 for the first file.

    Returns:
        ``path`` for part 0, else ``<stem>-<index:04d><suffix>`` next to it.
    """
    p = Path(path)
    if index == 0:
        return p
    return p.with_name(f"{p.stem}-{index:04d}{p.suffix or '.mcap'}")


def metadata_records(metadata: Mapping[str, Any]) -> list[tuple[str, dict[str, str]]]:
    """The metadata records of a recorder's ``metadata`` argument (see :class:`Recorder`)."""
    records: list[tuple[str, dict[str, str]]] = []
    run: dict[str, str] = {}
    for key, value in metadata.items():
        if isinstance(value, Mapping):
            items = {str(k): v if isinstance(v, str) else json_text(v) for k, v in value.items()}
            records.append((str(key), items))
        else:
            run[str(key)] = value if isinstance(value, str) else str(value)
    if run:
        records.insert(0, ("run", run))
    return records


class FileParts:
    """The files of a recording: their names, the metadata each repeats, when to start anew.

    Args:
        base_path: The first file; later parts are named by :func:`part_path`.
        metadata: The records every part begins with (:func:`metadata_records`).
        recorder: The ``p3at.recorder`` record's fields common to all parts.
        chunk_size: Uncompressed MCAP chunk size (bytes).
        flush_every_s: Chunk flush period (wall-clock s), or ``None``.
        rotate_every_s: A part's longest life (wall-clock s), or ``None``.
        max_bytes: A part's size that starts the next, or ``None``.
    """

    def __init__(
        self,
        base_path: Path,
        metadata: list[tuple[str, dict[str, str]]],
        recorder: dict[str, str],
        *,
        chunk_size: int,
        flush_every_s: float | None,
        rotate_every_s: float | None,
        max_bytes: int | None,
    ) -> None:
        self.base_path = base_path
        self.paths: list[Path] = []
        self.rotates = bool(rotate_every_s or max_bytes)
        self._metadata = metadata
        self._recorder = recorder
        self._chunk_size = chunk_size
        self._flush_every_s = flush_every_s
        self._rotate_every_s = rotate_every_s
        self._max_bytes = max_bytes

    def open_next(self) -> McapSink:
        """Open the next part and write its metadata (flushed: a killed run leaves it)."""
        index = len(self.paths)
        path = part_path(self.base_path, index)
        f = McapSink(path, self._chunk_size, self._flush_every_s)
        self.paths.append(path)
        meta = {**self._recorder, "part": str(index), "first_part": str(self.base_path.name)}
        for name, data in [*self._metadata, ("p3at.recorder", meta)]:
            f.write_metadata(name, data)
        f.flush()
        return f

    def due(self, f: McapSink) -> bool:
        """Whether ``f`` holds messages and is old enough or large enough for the next part."""
        due = self._rotate_every_s is not None and (
            time.monotonic() - f.opened >= self._rotate_every_s
        )
        if not due and self._max_bytes is not None:
            due = f.size() >= self._max_bytes
        return due and f.messages > 0
