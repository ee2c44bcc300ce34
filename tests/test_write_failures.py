"""A write that fails says why in the job's status: no space (a full disk), no permission.

/dev/full fails every write with ENOSPC, as a full disk does: a job's temporary file made a link to it
is the full disk under one writer, with the rest of the directory still writable (so the status can say
it), which is what happens when a large recording fills the disk and the writer's temporary file goes."""

from __future__ import annotations

import errno
import json
import os
import subprocess
from pathlib import Path

import pytest

from tests.conftest import compose_config

FAST = ["stage=transient", "transient.duration=0.02", "integrator.step=4e-5", "transient.replay_frames=3",
        "model.blade_modes=2", "clearance=1"]

needs_dev_full = pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full (Linux)")


@needs_dev_full
def test_a_full_disk_under_the_recording_is_named_in_the_status(tmp_path):
    """Rerun's sink fails on a full disk with a message that hides the cause ("File-writer thread shut
    down prematurely" when the disk fills mid-file): status.json and job.json say which file and that
    the device is full; the tables written before it are kept, and no temporary file is left."""
    from pipeline.__main__ import run_job
    from pipeline.io.failures import WriteFailed

    job = tmp_path / "job"
    job.mkdir()
    os.symlink("/dev/full", job / f".tmp-transient.rrd.{os.getpid()}")
    with pytest.raises(WriteFailed, match="transient.rrd could not be written: no space left"):
        run_job(compose_config(FAST), job)
    status = json.loads((job / "status.json").read_text())
    assert status["status"] == "failed" and status["simulated_time"] > 0.019
    assert "transient.rrd could not be written: no space left on the device" in status["reason"]
    assert "no space left" in json.loads((job / "job.json").read_text())["reason"]
    assert (job / "timeseries.parquet").stat().st_size > 0
    assert not list(job.glob(".tmp-*"))


@needs_dev_full
def test_a_full_disk_under_a_table_is_named(tmp_path, monkeypatch):
    """The same for a Parquet table written through pipeline.io.atomic (its temporary file on /dev/full)."""
    import tempfile

    import pandas as pd

    from pipeline.io.failures import WriteFailed
    from pipeline.io.tables import write_table

    def full_mkstemp(prefix, dir):
        path = Path(dir) / f"{prefix}full"
        os.symlink("/dev/full", path)
        return os.open(path, os.O_WRONLY), str(path)

    monkeypatch.setattr(tempfile, "mkstemp", full_mkstemp)
    table = pd.DataFrame({"x": range(100_000)})
    with pytest.raises(WriteFailed, match="summary.parquet could not be written") as err:
        write_table(table, tmp_path / "summary.parquet", units={"x": "m"}, description="d", provenance={})
    assert "space" in str(err.value).lower()
    assert not (tmp_path / "summary.parquet").exists() and not list(tmp_path.glob(".tmp-*"))


@pytest.mark.parametrize("code,words", [(errno.EACCES, "permission denied"), (errno.EROFS, "read-only"),
                                        (errno.ENOSPC, "no space left"), (errno.EDQUOT, "quota")])
def test_the_cause_of_an_os_error_is_said_in_words(tmp_path, code, words):
    from pipeline.io.failures import cause_of

    assert words in cause_of(tmp_path / "a.parquet", OSError(code, os.strerror(code)))
    assert words in cause_of(tmp_path / "a.rrd", RuntimeError(f"Failed to write: x (os error {code})"))


def test_a_writer_message_without_a_cause_is_completed_by_a_probe_of_the_directory(tmp_path):
    """Rerun's "File-writer thread shut down prematurely" carries no errno: the directory is probed. On a
    full file system (a 1 MB tmpfs filled up; needs the right to mount) the probe finds ENOSPC; in a
    writable directory with room the writer's own words are kept."""
    from pipeline.io.failures import cause_of

    message = RuntimeError("File-writer thread shut down prematurely")
    assert cause_of(tmp_path / "a.rrd", message) == "File-writer thread shut down prematurely"
    small = tmp_path / "small"
    small.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(small)], capture_output=True).returncode:
        pytest.skip("cannot mount a small tmpfs here")
    try:
        with open(small / "filler", "wb") as fh, pytest.raises(OSError):
            fh.write(b"\0" * (2 << 20))
            fh.flush()
        said = cause_of(small / "a.rrd", message)
        assert said.startswith("no space left on the device (0.0 MB free"), said
    finally:
        subprocess.run(["umount", str(small)], capture_output=True)


def test_a_signal_while_the_outputs_are_written_records_the_time_reached(tmp_path, monkeypatch):
    """SIGTERM while the finished run's outputs are written (here: as the recording starts) recorded a
    simulated time of 0.0; the status now has the time the run reached, and the tables before it."""
    from pipeline.__main__ import run_job
    from pipeline.signals import Terminated

    def terminated(*args, **kwargs):
        raise Terminated("SIGTERM")

    monkeypatch.setattr("pipeline.stages.transient.record", terminated)
    job = tmp_path / "job"
    with pytest.raises(Terminated):
        run_job(compose_config(FAST), job)
    status = json.loads((job / "status.json").read_text())
    assert status["status"] == "failed" and "SIGTERM" in status["reason"]
    assert status["simulated_time"] == pytest.approx(0.02, abs=1e-4) and status["steps"] >= 500
