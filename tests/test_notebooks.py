"""The report notebooks execute on a small real sweep (jupytext percent scripts, run as Python)."""

from __future__ import annotations

import os
import runpy
import subprocess
import sys

import pytest

from tests.conftest import ROOT

FAST = ["stage=transient", "transient.duration=0.04", "integrator.step=4e-5", "transient.replay_frames=5",
        "model.blade_modes=2"]


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    d = tmp_path_factory.mktemp("nb") / "sweep"
    out = subprocess.run([sys.executable, "-m", "pipeline", "-m", "clearance=3,6,12", *FAST, f"hydra.sweep.dir={d}"],
                         cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    return d


def _run(notebook, env, monkeypatch):
    monkeypatch.setenv("MPLBACKEND", "Agg")
    for k, v in env.items():
        monkeypatch.setenv(k, str(v))
    runpy.run_path(str(ROOT / "notebooks" / notebook), run_name="__main__")


def test_transient_report_runs(sweep, monkeypatch, capsys):
    job = sorted(p for p in sweep.iterdir() if p.is_dir() and not p.name.startswith("."))[0]
    _run("transient_report.py", {"TIPRUB_RUN_DIR": job}, monkeypatch)
    printed = capsys.readouterr().out
    figures = {p.name for p in (job / "report").glob("*.png")}
    assert figures == {"transient_disk_movement_contact_load_speed.png", "transient_orbit_and_tip_loads.png",
                       "transient_bearing3_response_fig8_and_bearing_loads.png",
                       "transient_full_spectrum_and_order_map.png"}, figures
    import pandas as pd

    summary = pd.read_parquet(job / "summary.parquet").iloc[0]
    assert "Summary (SI units)" in printed and "Events by kind" in printed
    assert f"{summary.peak_disk_radial:.6f}" in printed, "run as a script, it prints its tables"


def test_sweep_report_runs(sweep, monkeypatch, capsys):
    _run("sweep_report.py", {"TIPRUB_SWEEP_DIR": sweep}, monkeypatch)
    printed = capsys.readouterr().out
    assert {p.name for p in (sweep / "report").glob("*.png")} == {"sweep_figs13_14_15_against_clearance.png"}
    assert "Next to the paper's printed values" in printed and "load ratio at 0.03, air gap" in printed
    assert "The sweep's jobs" in printed and "0_clearance=3" in printed


def test_modal_report_runs(tmp_path, monkeypatch, capsys):
    from pipeline.__main__ import run_job
    from tests.conftest import compose_config

    job = tmp_path / "modal"
    run_job(compose_config(["stage=modal", "modal.campbell_points=7", "modal.unbalance_points=41",
                            "modal.convergence_mode_counts=[2,4]", "modal.fig7_points=7"]), job)
    _run("modal_report.py", {"TIPRUB_RUN_DIR": job}, monkeypatch)
    printed = capsys.readouterr().out
    assert {p.name for p in (job / "report").glob("*.png")} == {
        "modal_fig7_spinning_tip_disk_cantilever.png", "modal_campbell_diagram.png",
        "modal_fig6_unbalance_response.png"}
    for title in ("Table 2:", "Table 3:", "Table 4:", "Critical speeds", "System modes"):
        assert title in printed, title
    assert "3.51602" in printed and "2.9678" in printed, "Table 2: the exact value and the paper's printed one"


def test_stability_report_runs(tmp_path, monkeypatch, capsys):
    from pipeline.__main__ import run_job
    from tests.conftest import compose_config

    job = tmp_path / "stability"
    run_job(compose_config(["stage=stability", "stability.speed_points=5", "stability.parameter_values=[0.0,0.005]",
                            "stability.modes=4", "stability.parametric.speed_points=3",
                            "stability.parametric.floquet_checks=1", "model.blade_modes=2"]), job)
    _run("stability_report.py", {"TIPRUB_RUN_DIR": job}, monkeypatch)
    printed = capsys.readouterr().out
    assert {p.name for p in (job / "report").glob("*.png")} == {
        "stability_stability_map.png", "stability_tracked_modes_log_decrement.png",
        "stability_parametric_instability.png"}
    assert "Stability boundaries" in printed and "Neutral (undamped) modes" in printed


def test_report_on_a_wrong_directory_says_which_variable(tmp_path, monkeypatch):
    with pytest.raises(SystemExit, match="TIPRUB_SWEEP_DIR"):
        _run("sweep_report.py", {"TIPRUB_SWEEP_DIR": tmp_path}, monkeypatch)
    with pytest.raises(SystemExit, match="TIPRUB_RUN_DIR"):
        _run("transient_report.py", {"TIPRUB_RUN_DIR": tmp_path}, monkeypatch)
    with pytest.raises(SystemExit, match="TIPRUB_RUN_DIR"):
        _run("modal_report.py", {"TIPRUB_RUN_DIR": tmp_path}, monkeypatch)


def test_notebooks_convert_with_jupytext():
    jupytext = pytest.importorskip("jupytext")
    for name in ("transient_report.py", "sweep_report.py", "modal_report.py", "stability_report.py"):
        nb = jupytext.read(ROOT / "notebooks" / name)
        assert sum(c.cell_type == "code" for c in nb.cells) >= 3
    assert os.path.isdir(ROOT / "notebooks")
