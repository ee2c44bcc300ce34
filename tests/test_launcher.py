"""tiprub's fork launcher (hydra_plugins/tiprub_launcher): its width, its refusal of a bad width, and a
job's return through the pipe (the sweeps themselves: tests/test_aggregate.py, tests/test_faults.py)."""

from __future__ import annotations

import subprocess
import sys

import pytest
from hydra.core.utils import JobReturn, JobStatus

from hydra_plugins.tiprub_launcher.fork_launcher import JobDied, failed_return, job_count, portable, usable_cores
from tests.conftest import ROOT


def test_the_width_is_the_usable_cores_or_the_given_count_and_never_more_than_the_jobs():
    assert job_count(-1, 1000) == usable_cores()
    assert job_count(-1, 1) == 1
    assert job_count(3, 2) == 2
    assert job_count(2, 7) == 2
    for bad in (0, -2):
        with pytest.raises(ValueError, match=rf"hydra.launcher.n_jobs = {bad}: must be >= 1, or -1"):
            job_count(bad, 4)


def test_a_return_that_does_not_pickle_is_described_not_lost():
    class Unpicklable(Exception):
        def __reduce__(self):
            raise TypeError("no")

    ret = portable(failed_return(["clearance=1"], Unpicklable("boom")))
    assert ret.status == JobStatus.FAILED and "boom" in repr(ret._return_value)
    ok = JobReturn(overrides=["clearance=1"], status=JobStatus.COMPLETED)
    ok.return_value = 3
    assert portable(ok).return_value == 3
    with pytest.raises(JobDied):
        _ = failed_return(["clearance=2"], JobDied("job 1 (clearance=2) killed by SIGKILL")).return_value


def test_a_bad_width_is_refused_before_any_job(tmp_path):
    sweep = tmp_path / "sweep"
    out = subprocess.run([sys.executable, "-m", "pipeline", "-m", "clearance=1,2", "stage=transient",
                          "hydra.launcher.n_jobs=0", f"hydra.sweep.dir={sweep}"], cwd=ROOT, capture_output=True,
                         text=True, timeout=300)
    assert out.returncode != 0
    assert "hydra.launcher.n_jobs = 0: must be >= 1, or -1" in out.stderr + out.stdout
    assert not sweep.exists() or not [p for p in sweep.iterdir() if p.name[0].isdigit()]
