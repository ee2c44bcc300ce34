"""Sweep aggregation (Figs. 13-15): a hand-built sweep directory with a failed job and a job with
missing files gives exactly the expected tables, twice."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from pipeline.aggregate import aggregate, stiffness_peak
from pipeline.io.tables import read_metadata, write_table
from tests.conftest import ROOT

UNB = 1.0e6
R = 1.5


def _job(root, name, overrides, status=None, summary=None):
    d = root / name
    (d / ".hydra").mkdir(parents=True)
    (d / ".hydra" / "overrides.yaml").write_text("".join(f"- {o}\n" for o in overrides))
    if status is not None:
        (d / "status.json").write_text(json.dumps({"status": status, "reason": "", "simulated_time": 1.0}))
    if summary is not None:
        row = {"status": status, "clearance": summary[0], "filler_stiffness": summary[1], "rub": "x",
               "peak_disk_radial": summary[2], "peak_contact_load": summary[3], "unbalance_force": UNB,
               "tip_radius": R}
        write_table(pd.DataFrame([row]), d / "summary.parquet", units={k: "-" for k in row}, description="t",
                    provenance={})
    return d


@pytest.fixture()
def sweep(tmp_path):
    root = tmp_path / "sweep"
    # clearance [m], K_rub [N/m], peak movement [m], peak contact load [N]
    _job(root, "0_clearance=2", ["clearance=2"], "ok", (0.02, 0.0, 0.030, 20e6))
    _job(root, "1_clearance=5", ["clearance=5"], "ok", (0.05, 0.0, 0.060, 30e6))
    _job(root, "2_clearance=12", ["clearance=12"], "ok", (0.12, 0.0, 0.125, 4e6))
    _job(root, "3_clearance=5,rub=filler_10", ["clearance=5", "rub=filler_10"], "ok", (0.05, 1e7, 0.058, 15e6))
    _job(root, "4_clearance=7", ["clearance=7"], "failed")
    _job(root, "5_clearance=9", ["clearance=9"])  # killed: no status, no summary
    return root


def test_aggregation_of_a_hand_built_sweep(sweep):
    out = aggregate(sweep)
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job) == ["0_clearance=2", "1_clearance=5", "2_clearance=12", "3_clearance=5,rub=filler_10",
                           "4_clearance=7", "5_clearance=9"]
    assert list(s.job_status) == ["ok", "ok", "ok", "ok", "failed", "missing"]
    assert s["override.rub"].tolist()[3] == "filler_10"
    meta = read_metadata(sweep / "sweep_summary.parquet")
    assert json.loads(meta["failed_jobs"]) == ["4_clearance=7", "5_clearance=9"]
    f13 = pd.read_parquet(sweep / "fig13.parquet")
    np.testing.assert_allclose(f13.clearance_ratio, [0.02 / R, 0.05 / R, 0.12 / R])
    np.testing.assert_allclose(f13.load_ratio, [20.0, 30.0, 4.0])
    np.testing.assert_allclose(f13.movement_ratio, [0.03 / R, 0.06 / R, 0.125 / R])
    f14 = pd.read_parquet(sweep / "fig14.parquet")
    np.testing.assert_allclose(f14.effective_stiffness, [20e6 / 0.01, 30e6 / 0.01, 4e6 / 0.005])
    np.testing.assert_allclose(f14.overshoot, [0.01, 0.01, 0.005], atol=1e-15)
    f15 = pd.read_parquet(sweep / "fig15.parquet")
    assert sorted(set(f15.filler_stiffness)) == [0.0, 1e7]
    eff = pd.read_parquet(sweep / "effective_stiffness.parquet").set_index("job")
    assert eff.stiffness_with_air_gap["1_clearance=5"] == pytest.approx(30e6 / 0.06)
    assert (sweep / "stiffness.png").stat().st_size > 1000 and (sweep / "stiffness.rrd").exists()
    assert stiffness_peak(out["fig14"]) == pytest.approx(0.05 / R, rel=0.5)
    from rerun.chunk import RrdReader  # the sweep's recording: its provenance, the clearance as its timeline

    chunks = RrdReader(str(sweep / "stiffness.rrd")).stream().to_chunks()
    provenance = [c.to_record_batch().to_pandas() for c in chunks if str(c.entity_path) == "/__properties/provenance"]
    assert provenance and "job_config_hashes" in provenance[0].columns[1:].str.cat()
    series = pd.concat([c.to_record_batch().to_pandas() for c in chunks
                        if str(c.entity_path) == "/fig13/load_ratio/all"])
    assert sorted(series.clearance_um) == [20000, 50000, 120000]


def test_aggregation_is_idempotent(sweep):
    aggregate(sweep)
    first = {n: pd.read_parquet(sweep / f"{n}.parquet") for n in ("sweep_summary", "fig13", "fig14", "fig15")}
    aggregate(sweep)
    for n, df in first.items():
        pd.testing.assert_frame_equal(df, pd.read_parquet(sweep / f"{n}.parquet"))


def test_standalone_stiffness_stage(sweep):
    """The standalone aggregation writes the tables and, like the end of a sweep, exits 1 naming the jobs
    that failed or did not finish; 0 once they are gone."""
    def stiffness():
        return subprocess.run([sys.executable, "-m", "pipeline", "stage=stiffness", f"sweep_dir={sweep}",
                               f"hydra.run.dir={sweep.parent / 'agg'}"], cwd=ROOT, capture_output=True, text=True,
                              timeout=120)

    out = stiffness()
    assert out.returncode == 1, out.stderr[-2000:]
    said = out.stdout + out.stderr
    assert "job 4_clearance=7 failed" in said and "job 5_clearance=9 missing" in said
    assert (sweep / "fig14.parquet").exists()
    for name in ("4_clearance=7", "5_clearance=9"):
        shutil.rmtree(sweep / name)
    out = stiffness()
    assert out.returncode == 0, out.stderr[-2000:]


FAST = ["stage=transient", "transient.duration=0.04", "integrator.step=4e-5", "transient.replay_frames=5",
        "model.blade_modes=2"]


def _sweep(tmp_path, name, launcher):
    d = tmp_path / name
    cmd = [sys.executable, "-m", "pipeline", "-m", "clearance=4,8,12", *FAST, f"hydra.sweep.dir={d}"]
    if launcher:
        cmd.append(f"hydra/launcher={launcher}")
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    return pd.read_parquet(d / "sweep_summary.parquet")


@pytest.mark.skipif(shutil.which("true") is None, reason="needs a POSIX shell")
def test_the_fork_joblib_and_basic_launchers_give_identical_summaries(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_joblib_launcher")
    basic = _sweep(tmp_path, "basic", "basic")
    assert (basic.job_status == "ok").all() or set(basic.job_status) <= {"ok", "diverged"}
    for launcher in (None, "joblib"):  # None: the default, fork
        pd.testing.assert_frame_equal(basic, _sweep(tmp_path, launcher or "default", launcher))


def test_submitit_local_launcher_runs_the_same_code_path(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    d = tmp_path / "submitit"
    cmd = [sys.executable, "-m", "pipeline", "-m", "clearance=4,12", *FAST, f"hydra.sweep.dir={d}",
           "hydra/launcher=submitit_local", "hydra.launcher.timeout_min=10"]
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    s = pd.read_parquet(d / "sweep_summary.parquet")
    assert len(s) == 2 and set(s.job_status) <= {"ok", "diverged"}


def test_jobs_without_a_transient_are_done_not_missing(tmp_path):
    """A modal- or stability-only sweep has no status.json: its finished jobs are 'done' (nothing to
    aggregate, not a failure), a killed one is still 'failed'."""
    root = tmp_path / "sweep"
    done = _job(root, "0_clearance=1", ["clearance=1"])
    (done / "job.json").write_text(json.dumps({"status": "done", "stages": ["modal"], "files": []}))
    killed = _job(root, "1_clearance=2", ["clearance=2"])
    (killed / "job.json").write_text(json.dumps({"status": "running", "stages": ["stability"], "files": []}))
    s = aggregate(root)["sweep_summary"]
    assert list(s.job_status) == ["done", "failed"]
    assert json.loads(read_metadata(root / "sweep_summary.parquet")["failed_jobs"]) == ["1_clearance=2"]


@pytest.mark.parametrize("bad", ["overrides_not_yaml", "overrides_a_dict", "status_list", "status_null",
                                 "job_json_null", "job_json_list", "summary_foreign"])
def test_a_hostile_job_file_is_named_and_the_sweep_is_still_aggregated(sweep, bad):
    """A job whose .hydra/overrides.yaml is not YAML (or not a list), whose status.json is [] or null, or
    whose job.json (without status.json) is null or [], or whose summary.parquet is a well-formed table of
    other content (a text where a number belongs: it crashed the write of sweep_summary, naming no job):
    the aggregation still writes every table, lists that job as corrupt with the file named in its
    reason, and keeps the other jobs as they are."""
    job = sweep / "6_clearance=3"
    _job(sweep, job.name, ["clearance=3"], "ok", (0.03, 0.0, 0.04, 10e6))
    files = {"overrides_not_yaml": (".hydra/overrides.yaml", "- clearance=3\n  : [unclosed"),
             "overrides_a_dict": (".hydra/overrides.yaml", "clearance: 3\n"),
             "status_list": ("status.json", "[]"), "status_null": ("status.json", "null"),
             "job_json_null": ("job.json", "null"), "job_json_list": ("job.json", "[]"),
             "summary_foreign": ("summary.parquet", None)}
    name, text = files[bad]
    if name == "job.json":
        (job / "status.json").unlink()
    if text is None:
        pd.DataFrame([{"status": "ok", "clearance": "abc", "peak_contact_load": 1.0}]).to_parquet(job / name)
    else:
        (job / name).write_text(text)
    aggregate(sweep)
    s = pd.read_parquet(sweep / "sweep_summary.parquet").set_index("job")
    assert s.job_status[job.name] == "corrupt"
    assert name.split("/")[-1] in s.job_reason[job.name]
    assert list(s.job_status.iloc[:4]) == ["ok"] * 4
    assert len(pd.read_parquet(sweep / "fig13.parquet")) == 3


def test_an_aggregation_that_fails_leaves_no_tables_that_look_current(sweep, monkeypatch):
    """The previous tables go before the new ones are made: when the aggregation fails (here the figures
    raise) no sweep_summary or figure table of the earlier aggregation is left in the sweep."""
    import pipeline.aggregate as agg

    aggregate(sweep)
    assert (sweep / "sweep_summary.parquet").exists() and (sweep / "fig13.parquet").exists()

    def broken(summary):
        raise RuntimeError("figures failed")

    monkeypatch.setattr(agg, "figures", broken)
    with pytest.raises(RuntimeError):
        aggregate(sweep)
    assert not [p.name for p in agg.output_files(sweep) if p.name != "sweep_summary.parquet"]
    assert pd.read_parquet(sweep / "sweep_summary.parquet").shape[0] == 6, "only the new summary, written first"


def test_jobs_of_an_earlier_grid_are_stale(sweep):
    """multirun.yaml holds the grid of the sweep's last invocation: job folders that are not of it (left
    by an earlier invocation with another grid) are listed as stale, not counted as failed, and left out
    of the figures; a multirun.yaml that does not say the grid leaves every job current."""
    (sweep / "multirun.yaml").write_text("hydra:\n  overrides:\n    task:\n    - clearance=2,5\n")
    s = aggregate(sweep)["sweep_summary"].set_index("job")
    assert list(s.job_status) == ["ok", "ok", "stale", "stale", "stale", "stale"]
    assert json.loads(read_metadata(sweep / "sweep_summary.parquet")["failed_jobs"]) == []
    assert sorted(pd.read_parquet(sweep / "fig13.parquet").job) == ["0_clearance=2", "1_clearance=5"]
    for text in ("hydra: [unclosed", "hydra: {}\n", "hydra:\n  overrides:\n    task: 3\n"):
        (sweep / "multirun.yaml").write_text(text)
        s = aggregate(sweep)["sweep_summary"]
        assert "stale" not in set(s.job_status), text


def test_a_corrupt_job_makes_the_standalone_aggregation_exit_1_naming_it(sweep):
    """A 3-job sweep (the hand-built one's first three) with one job's status.json corrupt: the tables
    hold the other two, the corrupt one is listed as such, and the command exits 1 naming the job."""
    for name in ("3_clearance=5,rub=filler_10", "4_clearance=7", "5_clearance=9"):
        shutil.rmtree(sweep / name)
    (sweep / "1_clearance=5" / "status.json").write_text("[]")
    out = subprocess.run([sys.executable, "-m", "pipeline", "stage=stiffness", f"sweep_dir={sweep}",
                          f"hydra.run.dir={sweep.parent / 'agg'}"], cwd=ROOT, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 1
    assert "job 1_clearance=5 corrupt: unreadable status.json" in out.stdout + out.stderr
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "corrupt", "ok"]
    assert sorted(pd.read_parquet(sweep / "fig13.parquet").job) == ["0_clearance=2", "2_clearance=12"]


def test_the_grid_holds_a_configs_own_sweep_params_with_the_command_line_winning(tmp_path):
    """``python -m pipeline -m clearance=1,2 +experiment=clearance_study``: the experiment's
    hydra.sweeper.params (clearance and rub) and the command line expand together as Hydra's basic
    sweeper expands them, the command line's clearance in place of the experiment's (12 jobs ran as
    'stale' and 4 'missing' when the grid was read from the command line alone)."""
    from pipeline.grid import last_grid

    (tmp_path / "multirun.yaml").write_text(
        "hydra:\n  sweeper:\n    params:\n      clearance: 1,2,4\n      rub: air_gap,filler_10\n"
        "  overrides:\n    task:\n    - clearance=1,2\n    - +experiment=clearance_study\n")
    grid = last_grid(tmp_path)
    jobs = {frozenset(job) for job in grid.jobs}
    assert jobs == {frozenset({f"clearance={c}", f"rub={r}", "+experiment=clearance_study"})
                    for c in (1, 2) for r in ("air_gap", "filler_10")}
    assert len(grid.jobs) == 4
    assert grid.contains(["+experiment=clearance_study", "clearance=2", "rub=filler_10"])
    assert not grid.contains(["+experiment=clearance_study", "clearance=4", "rub=filler_10"])
