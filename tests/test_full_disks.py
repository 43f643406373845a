"""Full disks under the MCAP logs and the bench's outputs: one line, and no file that lies.

Part of the fault matrix (``docs/reliability.md``); the disks are small tmpfs mounts
(:func:`test_faults.small_disk`, skipped where they cannot be mounted).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import pytest
from processes import one_error_line
from test_faults import fill, small_disk
from test_stops import assert_same_run
from test_train_loop import tiny

from p3at_mj.cli import main
from p3at_mj.errors import WriteError
from p3at_mj.recording import Recorder, read_summary
from p3at_mj.recording.checked import CheckedRecorder, mark_truncated
from p3at_mj.recording.sinks import SDK_WRITE_LOGGER
from p3at_mj.worlds import generate
from p3at_mj_train.bench.data import META_FILE, RESULTS_DIR, export_results
from p3at_mj_train.checkpoint import Checkpoint
from p3at_mj_train.loop import train

DOCS = Path(__file__).resolve().parents[1] / "docs"


def test_p3at_eval_mcap_on_a_full_disk_is_one_line_and_a_truncated_log(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with small_disk(tmp_path / "disk", "1m") as disk:
        fill(disk, leave=30_000)
        mcap, metrics = disk / "eval.mcap", tmp_path / "metrics.json"
        argv = ["eval", "apf", "--suite", "test-easy", "--episodes", "3", "--mcap", str(mcap)]
        assert main([*argv, "--out", str(metrics)]) == 1
        line = one_error_line(capsys.readouterr().err)
        assert f"cannot write the evaluation log to {mcap}: No space left on device" in line
        assert not metrics.exists()  # no metrics of an evaluation whose log failed
        summary = read_summary(mcap)
        assert not summary.complete and summary.error  # p3at log says it is truncated


def test_a_log_whose_write_failed_never_reads_as_complete(tmp_path: Path) -> None:
    world = generate("easy", 1_000_901)
    path = tmp_path / "a.mcap"
    with Recorder(path) as rec:
        rec.begin_episode(world, 0)
        rec.end_episode("timeout", 0, 0.0)
    assert read_summary(path).complete
    mark_truncated(path)
    cut_short = read_summary(path)
    assert not cut_short.complete and not cut_short.closed and cut_short.episodes
    cut = path.read_bytes()
    mark_truncated(path)  # a file that already ends short is left as it is
    assert path.read_bytes() == cut


def test_a_write_failure_the_sdk_only_logs_is_a_write_error(tmp_path: Path) -> None:
    path = tmp_path / "b.mcap"
    log = CheckedRecorder(Recorder(path), path, "the evaluation log")
    world = generate("easy", 1_000_902)

    def failing_begin(*args: object, **kwargs: object) -> None:
        message = (
            'error logging message: McapError(Io(Os { code: 28, kind: StorageFull, message: "x" }))'
        )
        logging.getLogger(SDK_WRITE_LOGGER).warning(message)

    log.recorder.begin_episode = failing_begin  # type: ignore[method-assign]
    with pytest.raises(WriteError, match=r"the evaluation log to .*b\.mcap: No space left"):
        log.begin_episode(world, 0)
    assert log.failed and log.recorder.closed
    assert log.end_episode("timeout", 0, 0.0) is None  # nothing more is written
    log.close()
    assert not read_summary(path).complete


@pytest.mark.slow
def test_a_full_disk_under_the_training_log_alone_then_resume_is_bit_exact(tmp_path: Path) -> None:
    cfg = tiny(total_steps=4000, checkpoint_every=300, record_every=1)
    with small_disk(tmp_path / "disk", "4m") as disk:
        run = disk / "run"
        fill(disk, leave=600_000)  # room for the CSV rows and checkpoints; the log fills it
        with pytest.raises(WriteError, match=r"the training log to .*train\.mcap: No space left"):
            train(cfg, run, progress=False, actor=False)
        assert not read_summary(run / "train.mcap").complete
        assert (run / "curves.csv").read_bytes().endswith(b"\r\n")
        assert not list(run.glob("*.tmp"))
        assert 0 < Checkpoint.load_resumable(run / "last.pt").counters.step < cfg.total_steps
        (disk / "filler").unlink()
        resumed = train(cfg, run, resume=True, progress=False, actor=False)
        assert not resumed["interrupted"] and resumed["sessions"] == 2
        train(cfg, tmp_path / "full", progress=False, actor=False)
        assert_same_run(run, tmp_path / "full")


def test_export_results_on_a_full_disk_keeps_the_previous_results(tmp_path: Path) -> None:
    with small_disk(tmp_path / "disk", "1m") as out:
        (out / RESULTS_DIR).mkdir()
        (out / RESULTS_DIR / META_FILE).write_text('{"old": true}\n')
        evaluation = out / "runs" / "job" / "eval" / "test-easy.json"
        evaluation.parent.mkdir(parents=True)
        episodes = [{"world_id": f"w{k}", "outcome": "success"} for k in range(4000)]
        evaluation.write_text(json.dumps({"episode_results": episodes}))
        fill(out, leave=8192)
        with pytest.raises(WriteError, match=rf"the benchmark's results to {out / RESULTS_DIR}"):
            export_results(out, {"presets": []})
        assert json.loads((out / RESULTS_DIR / META_FILE).read_text()) == {"old": True}
        assert sorted(p.name for p in out.iterdir()) == ["filler", RESULTS_DIR, "runs"]


def test_p3at_bench_report_on_a_full_disk_is_one_line_and_keeps_the_old_report(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with small_disk(tmp_path / "disk", "1m") as disk:
        (disk / "report.md").write_text("the previous report\n")
        fill(disk, leave=0)
        assert main(["bench", "report", str(DOCS / "bench"), "--to", str(disk)]) == 1
        line = one_error_line(capsys.readouterr().err)
        assert "cannot write the report's figure" in line and str(disk) in line
        assert "No space left on device" in line
        assert (disk / "report.md").read_text() == "the previous report\n"
        assert not list(disk.glob("*.tmp"))
