"""Faults mid-sweep: SIGTERM, SIGKILL and divergence are isolated, reported, and resumable."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

from tests.conftest import ROOT

FAST = ["stage=transient", "transient.duration=0.04", "integrator.step=4e-5", "transient.replay_frames=5",
        "model.blade_modes=2", "clearance=1"]


def _pipeline(args, timeout=900):
    return subprocess.run([sys.executable, "-m", "pipeline", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def test_sweep_survives_sigterm_and_divergence_and_resumes_only_the_failed_job(tmp_path):
    sweep = tmp_path / "sweep"
    grid = ["-m", "transient.divergence_limit=0.5,0.5,0.5,0.002", *FAST, f"hydra.sweep.dir={sweep}"]
    out = _pipeline(grid + ["debug.fault=sigterm", "debug.fault_job=1"])
    assert out.returncode == 1, "a sweep with a failed job exits non-zero, after running the others"
    assert "1 of 4 jobs failed" in out.stderr + out.stdout
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "failed", "ok", "diverged"]
    assert "SIGTERM" in s.job_reason.iloc[1]
    jobs = [p for p in sorted(sweep.iterdir()) if p.is_dir() and not p.name.startswith(".")]
    failed = json.loads((jobs[1] / "status.json").read_text())
    assert 0.0 < failed["simulated_time"] < 0.04, "the terminated job records how far it got"
    assert pd.read_parquet(jobs[1] / "timeseries.parquet").time.iloc[-1] == pytest.approx(failed["simulated_time"])
    assert "timeseries.parquet" in json.loads((jobs[1] / "job.json").read_text())["files"]
    stamps = {p.name: (p / "summary.parquet").stat().st_mtime_ns for p in jobs
              if json.loads((p / "status.json").read_text())["status"] != "failed"}
    out = _pipeline(grid + ["resume=true"])
    assert out.returncode == 0, out.stderr[-3000:]
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "ok", "ok", "diverged"]
    for p in jobs:
        if p.name in stamps:
            assert (p / "summary.parquet").stat().st_mtime_ns == stamps[p.name], f"{p.name} was rerun"
    assert "skipped" in (out.stderr + out.stdout)


def test_sigkill_leaves_no_trusted_partial_output_and_resume_reruns(tmp_path):
    run = tmp_path / "run"
    out = _pipeline([*FAST, "debug.fault=sigkill", f"hydra.run.dir={run}"])
    assert out.returncode != 0
    assert json.loads((run / "job.json").read_text())["status"] == "running"
    assert not (run / "summary.parquet").exists()
    assert not [p for p in run.iterdir() if p.suffix in (".parquet", ".rrd") and not p.name.startswith(".tmp-")]
    out = _pipeline([*FAST, "resume=true", f"hydra.run.dir={run}"])
    assert out.returncode == 0, out.stderr[-3000:]
    assert json.loads((run / "job.json").read_text())["status"] == "done"
    assert (run / "summary.parquet").exists()


@pytest.mark.slow  # 40 s: a process per job
def test_sigkilled_job_in_a_process_per_job_sweep(tmp_path):
    """submitit_local runs each job in its own process: a SIGKILL takes one job, the other two finish;
    the standalone aggregation lists it as failed, and resume=true reruns only it."""
    import pytest

    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    sweep = tmp_path / "sweep"
    grid = ["-m", "transient.divergence_limit=0.5,0.5,0.002", *FAST, f"hydra.sweep.dir={sweep}",
            "hydra/launcher=submitit_local", "hydra.launcher.timeout_min=10"]
    _pipeline(grid + ["debug.fault=sigkill", "debug.fault_job=1"])  # exits non-zero: one job died
    out = _pipeline(["stage=stiffness", f"sweep_dir={sweep}", f"hydra.run.dir={tmp_path / 'agg'}"])
    assert out.returncode == 1 and "job 1_" in out.stderr, out.stderr[-3000:]
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "failed", "diverged"]
    out = _pipeline(grid + ["resume=true"])
    assert out.returncode == 0, out.stderr[-3000:]
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "ok", "diverged"]


def _text(path):
    return path.read_text() if path.exists() else ""


def _mtimes(sweep, *names):
    return {p.name: (p / "summary.parquet").stat().st_mtime_ns for p in sorted(sweep.iterdir())
            if p.name.split("_")[0] in names}


def test_a_killed_job_under_the_fork_launcher_takes_no_other_job_and_resume_reruns_only_it(tmp_path):
    """Under hydra/launcher=fork (the default) every job is a forked process: a SIGKILL takes one job, the
    others run and are aggregated, the sweep exits 1 naming the killed job, and resume=true reruns only it."""
    sweep = tmp_path / "sweep"
    grid = ["-m", "transient.divergence_limit=0.5,0.4,0.002", *FAST, f"hydra.sweep.dir={sweep}",
            "hydra/launcher=fork", "hydra.launcher.n_jobs=2"]
    out = _pipeline(grid + ["debug.fault=sigkill", "debug.fault_job=1", "debug.fault_at=0.05"])
    assert out.returncode == 1
    assert "killed by SIGKILL" in out.stderr + out.stdout
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "failed", "diverged"], s[["job", "job_status", "job_reason"]]
    assert "killed" in s.job_reason.iloc[1]
    kept = _mtimes(sweep, "0", "2")
    out = _pipeline(grid + ["resume=true"])
    assert out.returncode == 0, out.stderr[-3000:]
    assert list(pd.read_parquet(sweep / "sweep_summary.parquet").job_status) == ["ok", "ok", "diverged"]
    assert _mtimes(sweep, "0", "2") == kept, "resume reran a complete job"


def test_a_sigterm_to_a_fork_sweep_stops_its_running_job_cleanly_and_starts_no_other(tmp_path):
    """A SIGTERM to the sweep's process (a scheduler's) is passed to the running job, which writes its
    samples and a status naming the signal; no job starts after it; the sweep aggregates and exits 1."""
    sweep = tmp_path / "sweep"
    long = [a for a in FAST if a.split("=")[0] not in ("transient.duration", "clearance")]
    proc = subprocess.Popen([sys.executable, "-m", "pipeline", "-m", "clearance=1,2,3", *long,
                             "transient.duration=2.0", f"hydra.sweep.dir={sweep}", "hydra/launcher=fork",
                             "hydra.launcher.n_jobs=1"],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 600
    while not any("transient: 0." in _text(log) for log in sweep.glob("0_*/tiprub.log")):
        assert time.monotonic() < deadline and proc.poll() is None, "the first job's transient never ran"
        time.sleep(0.02)  # waiting for the transient's progress: the kernel is running
    proc.send_signal(signal.SIGTERM)
    job = next(sweep.glob("0_*"))
    out, _ = proc.communicate(timeout=600)
    assert proc.returncode == 1, out[-3000:]
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["failed", "missing", "missing"], s[["job", "job_status", "job_reason"]]
    assert "SIGTERM" in s.job_reason.iloc[0]
    status = json.loads((job / "status.json").read_text())
    assert status["status"] == "failed" and 0.0 < status["simulated_time"] < 2.0
    assert (job / "timeseries.parquet").exists(), "the stopped job keeps its samples"


def test_a_killed_joblib_worker_stops_the_sweep_which_is_aggregated_and_resumable(tmp_path):
    """Under hydra/launcher=joblib a killed worker (SIGKILL, the out-of-memory killer) makes joblib stop
    every job then running and start no other (README: this launcher does not keep the other jobs; one
    process per job, submitit, does). The sweep exits 1 with what its jobs wrote aggregated: the killed
    jobs as failed, the job that never started as missing; resume=true then finishes exactly those."""
    pytest.importorskip("hydra_plugins.hydra_joblib_launcher")
    sweep = tmp_path / "sweep"
    grid = ["-m", "transient.divergence_limit=0.5,0.4,0.002", *FAST, f"hydra.sweep.dir={sweep}",
            "hydra/launcher=joblib", "hydra.launcher.n_jobs=2"]
    out = _pipeline(grid + ["debug.fault=sigkill", "debug.fault_job=1", "debug.fault_at=0.05"])
    assert out.returncode == 1
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    said = s[["job", "job_status", "job_reason"]]
    assert len(s) == 3 and s.job_status.iloc[1] == "failed", said  # job 0 may have finished first (then 2 ran)
    assert s.job_status.iloc[2] == "missing" and "never started" in s.job.iloc[2] or \
        s.job_status.iloc[2] == "failed" and "killed" in s.job_reason.iloc[2], said
    assert "resume=true" in out.stdout + out.stderr
    out = _pipeline(grid + ["resume=true"])
    assert out.returncode == 0, out.stderr[-3000:]
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "ok", "diverged"]


@pytest.mark.parametrize("which", ["SIGTERM", "SIGINT"])
def test_a_signal_from_outside_during_the_kernel_keeps_the_samples(tmp_path, which):
    """SIGTERM (a cluster pre-empting the node) or SIGINT (Ctrl-C) sent by another process while the
    compiled kernel runs: the job stops at the end of that kernel call (raised there, the handler crashed
    the process inside numba's boxing: a segmentation fault, nothing written) and writes its samples, with
    status.json 'failed', the signal named, and the simulated time it reached."""
    import signal
    import time

    run = tmp_path / "run"
    args = ["stage=transient", "transient.duration=3", "transient.replay_frames=5", "model.blade_modes=2",
            f"hydra.run.dir={run}"]
    errors = tmp_path / "stderr.txt"
    with errors.open("w") as sink:
        proc = subprocess.Popen([sys.executable, "-m", "pipeline", *args], cwd=ROOT, stdout=subprocess.DEVNULL,
                                stderr=sink, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
                                env={**os.environ, "TIPRUB_PROGRESS": "bar"})  # the bar though not a terminal
        deadline = time.time() + 600
        while time.time() < deadline and proc.poll() is None and errors.read_text().count("s simulated") < 4:
            time.sleep(0.1)  # the progress bar has moved: the kernel is running
        proc.send_signal(getattr(signal, which))
        proc.wait(timeout=300)
    err = errors.read_text()
    assert proc.returncode == 1, err[-3000:]
    status = json.loads((run / "status.json").read_text())
    assert status["status"] == "failed" and which in status["reason"]
    samples = pd.read_parquet(run / "timeseries.parquet")
    assert len(samples) > 10 and 0.0 < status["simulated_time"] < 3.0
    assert status["simulated_time"] == pytest.approx(samples.time.iloc[-1])


@pytest.fixture(scope="module")
def finished_job(tmp_path_factory):
    """A finished fast transient job (in-process) and its config with resume=true."""
    from pipeline.__main__ import run_job
    from tests.conftest import compose_config

    job = tmp_path_factory.mktemp("finished") / "0_job"
    run_job(compose_config(FAST), job)
    return job, compose_config([*FAST, "resume=true"])


@pytest.mark.parametrize("damage", ["timeseries truncated", "summary replaced", "job.json []",
                                    "status.json []", "code changed"])
def test_resume_reruns_a_job_whose_files_or_code_do_not_verify(finished_job, tmp_path, monkeypatch, damage):
    """resume=true skips a job only if job.json (read as hostile) says done for this config and this
    code and every file it lists still has the SHA-256 it was written with: a truncated table, a
    foreign table in a job's place, a job.json or status.json of the wrong shape, or an edit of the
    source make it run again (no traceback); an intact job is skipped; the job that completes removes a
    half-written .tmp-* of a killed attempt."""
    import shutil

    from pipeline.__main__ import run_job

    source, cfg = finished_job
    job = tmp_path / "0_job"
    shutil.copytree(source, job)
    assert run_job(cfg, job).written == [], "an intact job is skipped"
    (job / ".tmp-transient.rrd.12645").write_bytes(b"half")  # a SIGKILLed attempt's leftover
    if damage == "timeseries truncated":
        (job / "timeseries.parquet").write_bytes((job / "timeseries.parquet").read_bytes()[:2000])
    elif damage == "summary replaced":  # a well-formed table of other content
        pd.DataFrame({"clearance": ["abc"]}).to_parquet(job / "summary.parquet")
    elif damage.endswith("[]"):
        (job / damage.split()[0]).write_text("[]")
    else:
        monkeypatch.setattr("pipeline.resume.source_hash", lambda: "edited")
    again = run_job(cfg, job)
    assert {p.name for p in again.written} >= {"timeseries.parquet", "summary.parquet", "status.json"}
    assert len(pd.read_parquet(job / "timeseries.parquet")) > 1
    assert json.loads((job / "status.json").read_text())["status"] == "ok"
    assert not list(job.glob(".tmp-*")), "the completed job removes leftovers"


def test_a_sweep_whose_jobs_share_one_folder_is_refused_before_any_work(tmp_path):
    """hydra.sweep.subdir=same: every job would write over the last (job 1 overwrote job 0 and the sweep
    exited 0); refused with the key named, and no job writes anything."""
    sweep = tmp_path / "sweep"
    out = _pipeline(["-m", "clearance=2,5", *FAST, f"hydra.sweep.dir={sweep}", "hydra.sweep.subdir=same"])
    assert out.returncode == 2
    assert "hydra.sweep.subdir" in out.stderr
    assert not list(sweep.rglob("*.parquet")) and not list(sweep.rglob("job.json"))


def test_a_resumed_sweep_with_an_extra_override_lists_the_old_jobs_as_stale(tmp_path):
    """Resuming a sweep with another grid (here an extra override) writes new job folders beside the old
    ones; the old ones were aggregated with them (4 jobs listed for a 2-job sweep, the figures built from
    stale results). Now they are listed as 'stale', left out of the figures, and the sweep exits 0."""
    sweep = tmp_path / "sweep"
    grid = ["-m", "clearance=4,8", *FAST[:-1], f"hydra.sweep.dir={sweep}"]
    assert _pipeline(grid).returncode == 0
    out = _pipeline(grid + ["rub.friction_dynamic=0.1", "resume=true"])
    assert out.returncode == 0, out.stderr[-3000:]
    s = pd.read_parquet(sweep / "sweep_summary.parquet").set_index("job")
    assert len(s) == 4
    stale = s[s.job_status == "stale"]
    assert len(stale) == 2 and all("friction_dynamic" not in job for job in stale.index)
    assert list(s[s.job_status != "stale"]["override.rub.friction_dynamic"]) == [0.1, 0.1]
    fig13 = pd.read_parquet(sweep / "fig13.parquet")
    assert sorted(fig13.job) == sorted(s[s.job_status != "stale"].index)
    assert "not of the sweep's last grid" in out.stdout + out.stderr
