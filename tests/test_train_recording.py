"""A training run's log: the episodes it records in full, their labels, its timeline."""

from __future__ import annotations

import json
from pathlib import Path

from foxglove_schemas_protobuf.Log_pb2 import Log
from recordings import raw_messages
from test_stops import cli_flags
from test_train_loop import TINY, rows, tiny

from p3at_mj.cli import main
from p3at_mj.recording import read_summary
from p3at_mj.recording.schemas import parse_tokens
from p3at_mj_train.loop import train
from p3at_mj_train.run_files import VALIDATION_RECORDED


def test_a_run_records_episodes_and_validations_without_changing_the_run(tmp_path: Path):
    cfg = tiny(total_steps=600, val_every=300, val_worlds=3, record_every=4)
    train(cfg, tmp_path / "rec", progress=False, actor=False)
    train(cfg.replace(record_every=0), tmp_path / "plain", progress=False, actor=False)
    for name in ("curves.csv", "validation.csv"):  # recording does not touch the run
        assert rows(tmp_path / "rec" / name) == rows(tmp_path / "plain" / name)
    log = tmp_path / "rec" / "train.mcap"
    lines = [parse_tokens(Log.FromString(m.data).message) for m in raw_messages(log, "/episode")]
    starts = [fields for kind, fields in lines if kind == "start"]
    training = [f for f in starts if "kind" not in f]
    validation = [f for f in starts if f.get("kind") == "validation"]
    assert [int(f["episode"]) % 4 for f in training] == [0] * len(training) and training
    steps = [int(r["step"]) for r in rows(tmp_path / "rec" / "validation.csv")]
    assert len(steps) >= 2
    want = [(str(s), str(k)) for s in steps for k in range(VALIDATION_RECORDED)]
    assert [(f["step"], f["episode"]) for f in validation] == want
    worlds = {f["world"] for f in validation}
    assert len(worlds) == VALIDATION_RECORDED  # the same two worlds at every validation
    train_messages = [json.loads(m.data) for m in raw_messages(log, "/train")]
    assert [m["recorded"] for m in train_messages] == [
        int(m["episode"] % 4 == 0) for m in train_messages
    ]
    plain = read_summary(tmp_path / "plain" / "train.mcap")
    assert not plain.episodes and "/tf" not in {c.topic for c in plain.channels}


def test_a_resumed_session_keeps_the_run_s_time_origin(tmp_path: Path):
    cfg = tiny(total_steps=600, val_every=0, record_every=3)
    train(cfg, tmp_path / "run", progress=False, actor=False, stop_after_steps=200)
    train(cfg, tmp_path / "run", resume=True, progress=False, actor=False)
    first = read_summary(tmp_path / "run" / "train.mcap")
    second = read_summary(tmp_path / "run" / "train.1.mcap")
    assert first.time_origin_ns > 0 and second.time_origin_ns == first.time_origin_ns
    assert second.start_ns > first.end_ns  # one timeline: the second session follows the first


def test_p3at_train_sim_time_logs_simulated_time_and_a_resume_keeps_it(tmp_path: Path):
    cfg = tiny(total_steps=300, val_every=0, record_every=3)
    run = tmp_path / "run"
    flags = cli_flags({**TINY, "total_steps": 300, "val_every": 0, "record_every": 3})
    assert (
        main(["train", "--out", str(run), "--no-progress", "--one-process", "--sim-time", *flags])
        == 0
    )
    more = cfg.replace(total_steps=600)
    train(more, run, resume=True, progress=False, actor=False)  # the first log's origin, not now
    first = read_summary(run / "train.mcap")
    second = read_summary(run / "train.1.mcap")
    assert first.time_origin_ns == 0 == second.time_origin_ns
    assert first.start_ns < 600 * 10**9 and second.start_ns > first.end_ns  # 600 steps of 0.2 s
