"""The sinks: an MCAP file written through foxglove-sdk, behind one check of the SDK's version."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from mcap.reader import make_reader

from p3at_mj.errors import P3atError
from p3at_mj.recording import Recorder, read_summary, sinks
from p3at_mj.recording.encoding import dumps, episode_line


@pytest.fixture
def installed(monkeypatch):
    """Pretend another foxglove-sdk is installed: ``installed("0.31.0")``."""

    def pretend(version: str) -> None:
        monkeypatch.setattr(sinks.importlib.metadata, "version", lambda name: version)
        sinks.sdk.cache_clear()

    yield pretend
    monkeypatch.undo()
    sinks.sdk.cache_clear()


@pytest.mark.parametrize("version", ["0.31.0", "0.29.4", "0.300.1", "1.0.0"])
def test_another_sdk_series_is_refused_naming_both_versions(installed, tmp_path: Path, version):
    installed(version)
    with pytest.raises(sinks.UnsupportedSdkError) as error:
        Recorder(tmp_path / "x.mcap")
    message = str(error.value)
    assert f"foxglove-sdk {version} is installed" in message
    assert f"{sinks.SUPPORTED_SDK}.*" in message
    assert isinstance(error.value, P3atError)  # the CLI prints it as one line
    with pytest.raises(sinks.UnsupportedSdkError):
        sinks.LiveServer(port=0)
    assert not (tmp_path / "x.mcap").exists()


@pytest.mark.parametrize("version", [sinks.SUPPORTED_SDK, sinks.SUPPORTED_SDK + ".7"])
def test_the_supported_series_is_accepted(installed, tmp_path: Path, version):
    installed(version)
    Recorder(tmp_path / "ok.mcap").close()
    assert read_summary(tmp_path / "ok.mcap").complete


def test_mcap_sink_writes_what_it_is_given_and_flushes_on_request(tmp_path: Path):
    path = tmp_path / "sink.mcap"
    sink = sinks.McapSink(path, chunk_size=1 << 20, flush_every_s=None)
    sink.write_metadata("run", {"seed": "1"})
    sink.write([("/episode", episode_line("start", 5)), ("/train", dumps({"t": 0.5}))], 5)
    sink.write([("/train", dumps({"t": 0.75}))], 7)
    sink.attach("w/world.json", "application/json", b"{}", 5)
    assert sink.messages == 3 and set(sink.channels) == {"/episode", "/train"}
    sink.flush()
    flushed = read_summary(path)  # what a killed process leaves: everything up to the flush
    assert flushed.truncated and flushed.message_count == 3
    sink.close()
    with path.open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        got = [(c.topic, m.log_time, m.data) for _, c, m in reader.iter_messages()]
        assert {m.name: m.metadata for m in reader.iter_metadata()} == {"run": {"seed": "1"}}
        assert [a.name for a in reader.iter_attachments()] == ["w/world.json"]
    assert [(topic, t) for topic, t, _ in got] == [("/episode", 5), ("/train", 5), ("/train", 7)]
    assert json.loads(got[2][2]) == {"t": 0.75}
    assert sink.size() == path.stat().st_size
