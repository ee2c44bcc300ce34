"""The modal stage end to end: tables with units and provenance, a readable .rrd, overrides."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from pipeline.__main__ import run_job
from pipeline.io.tables import read_metadata, read_units
from tests.conftest import ROOT, compose_config

MODAL_TABLES = ("table2", "table3", "fig7", "table4", "convergence", "system_modes", "campbell", "campbell_all",
                "critical_speeds", "unbalance_response")


@pytest.fixture(scope="module")
def modal_job(tmp_path_factory):
    out = tmp_path_factory.mktemp("modal")
    run_job(compose_config(["stage=modal"]), out)
    return out


def test_modal_stage_writes_tables_with_units_and_provenance(modal_job):
    for name in MODAL_TABLES:
        path = modal_job / f"{name}.parquet"
        assert path.exists(), name
        units = read_units(path)
        assert all(units.values()), f"{name}: a column without unit: {units}"
        meta = read_metadata(path)
        assert meta["table"] == name
        assert "rotor:" in meta["config"] and len(meta["config_hash"]) == 64
        assert "numpy" in meta["libraries"]
    assert read_units(modal_job / "unbalance_response.parquet")["u_amplitude"] == "m"
    assert read_units(modal_job / "campbell.parquet")["frequency_hz"] == "Hz"


def test_modal_stage_system_modes_are_the_papers(modal_job):
    df = pd.read_parquet(modal_job / "system_modes.parquet")
    rest = df[(df.speed_rpm == 0) & (df.kind == "shaft bending")]
    np.testing.assert_allclose(rest.frequency_hz.to_numpy()[[0, 2]], [14.86, 44.49], rtol=5e-3)
    assert (df[df.kind != "shaft bending"].shaft_share < 0.5).all()
    blade = df[(df.speed_rpm == 0) & df.kind.str.startswith("blade")]
    assert blade.frequency_hz.min() == pytest.approx(42.80, rel=1e-3), "decoupled blades at the clamped frequency"


def test_critical_speed_is_on_the_campbell_curve(modal_job):
    crit = pd.read_parquet(modal_job / "critical_speeds.parquet")
    camp = pd.read_parquet(modal_job / "campbell.parquet")
    fw = crit[(crit.family == "forward") & (crit["mode"] == 1)].iloc[0]
    curve = camp[(camp.family == "forward") & (camp["mode"] == 1)]
    f_at = np.interp(fw.speed_rpm, curve.speed_rpm, curve.frequency_hz)
    assert f_at == pytest.approx(fw.speed_rpm / 60.0, rel=2e-3)


def test_modes_of_one_frequency_are_listed_by_nodal_diameter(modal_job):
    """At rest the 28 identical blades' modes of every nodal diameter share one frequency (42.80 Hz): the
    system-modes table lists such a cluster by nodal diameter, forward before backward, not in the eigen-solver's
    order (which is round-off, and differs from machine to machine)."""
    modes = pd.read_parquet(modal_job / "system_modes.parquet")
    rest = modes[modes.speed_rpm == 0.0]
    cluster = rest[np.isclose(rest.frequency_hz, 42.8005, rtol=1e-5)]
    assert len(cluster) >= 20
    assert np.all(np.diff(cluster.frequency_hz) >= -1e-9 * 42.8)
    keys = list(zip(cluster.nodal_diameter, -cluster.whirl, strict=True))
    assert keys == sorted(keys) and cluster.nodal_diameter.nunique() >= 10


def test_the_listing_of_a_cluster_does_not_depend_on_the_solvers_order():
    """The modes at rest listed from the eigen-solver's set and from the same set with each cluster of equal
    frequencies reversed (another order of the degenerate modes, as another machine's round-off gives): the same
    rows, nodal diameter by nodal diameter."""
    from dataclasses import fields, replace

    from pipeline.build import discretisation_from, linear_model, rotor_from
    from pipeline.stages.modal import mode_rows
    from solvers import modal, stability

    cfg = compose_config(["stage=modal"])
    model = linear_model(rotor_from(cfg), discretisation_from(cfg))
    ms = modal.modes(model, 0.0, min_shaft_share=0.5)
    order = np.arange(ms.frequency.size)
    spans = stability.clusters(ms.frequency)
    assert spans
    for a, b in spans:
        order[a:b] = order[a:b][::-1]
    per_mode = {f.name: getattr(ms, f.name)[order] for f in fields(ms) if f.name not in ("shapes", "min_shaft_share")}
    reversed_set = replace(ms, shapes=ms.shapes[:, order], **per_mode)
    plain, other = (pd.DataFrame(mode_rows(model, 0.0, 0.5, 150.0, s)) for s in (ms, reversed_set))
    for col in ("mode", "nodal_diameter", "family", "kind"):
        assert plain[col].tolist() == other[col].tolist(), col
    np.testing.assert_allclose(plain.frequency_hz, other.frequency_hz, rtol=1e-9)


def test_critical_speeds_are_searched_beyond_the_campbell_diagram(modal_job):
    """The paper rotor's second forward critical (4208 rpm) lies above its Campbell diagram (3000 rpm): the
    search goes on beyond it, and at the speed it reports a forward whirl frequency of the model equals the spin
    (the definition, checked on the eigenvalues, not on the search); a search capped at the diagram's top
    names the branch it did not find."""
    from dataclasses import replace

    from pipeline.build import discretisation_from, linear_model, modal_settings_from, rotor_from
    from pipeline.stages.modal import critical_search_grid
    from solvers import modal

    cfg = compose_config(["stage=modal"])
    crit = pd.read_parquet(modal_job / "critical_speeds.parquet")
    second = crit[(crit.family == "forward") & (crit["mode"] == 2)]
    assert len(second) == 1 and float(second.speed_rpm.iloc[0]) > float(cfg.modal.campbell_max_rpm)
    meta = read_metadata(modal_job / "critical_speeds.parquet")
    assert json.loads(meta["not_found"]) == [] and float(meta["search_max_rpm"]) >= float(second.speed_rpm.iloc[0])
    rotor, disc = rotor_from(cfg), discretisation_from(cfg)
    model = linear_model(rotor, disc)
    w = float(second.speed_rpm.iloc[0]) * np.pi / 30.0
    ms = modal.modes(model, w, min_shaft_share=0.5)
    forward = ms.frequency[(ms.whirl > 0) & (ms.shaft_share >= 0.5)] * 2 * np.pi
    assert np.min(np.abs(forward - w)) <= 1e-6 * w
    capped = replace(modal_settings_from(cfg), critical_max_rpm=float(cfg.modal.campbell_max_rpm))
    speeds = np.linspace(0.0, capped.campbell_max_rpm * np.pi / 30.0, 11)
    grid, sets, top = critical_search_grid(capped, model, rotor.speed, speeds, modal.mode_sets(model, speeds, 0.5))
    assert grid[-1] == top == speeds[-1]
    assert [c.brackets.size for c in modal.crossing_brackets(model, grid, sets, "forward", 2)] == [1, 0]


@pytest.mark.skipif(shutil.which("rerun") is None, reason="rerun CLI not installed")
def test_recording_is_readable_by_the_rerun_cli(modal_job):
    rrd = modal_job / "modal.rrd"
    out = subprocess.run(["rerun", "rrd", "verify", str(rrd)], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    stats = subprocess.run(["rerun", "rrd", "stats", str(rrd)], capture_output=True, text=True, timeout=60)
    assert stats.returncode == 0


def test_recording_has_blueprint_and_mode_shapes(modal_job):
    from rerun.chunk import RrdReader

    reader = RrdReader(str(modal_job / "modal.rrd"))
    assert len(reader.recordings()) == 1
    assert len(reader.blueprints()) >= 1
    paths = {c.entity_path for c in reader.stream().to_chunks()}
    assert any(str(p).startswith("/modes/mode_1") for p in paths)
    assert any(str(p).startswith("/campbell/forward_1") for p in paths)
    assert any(str(p).startswith("/modes/mode_1/blades") for p in paths)


#: a modal stage of few points (the tables' content is not what these tests read)
QUICK_MODAL = ["stage=modal", "modal.campbell_points=4", "modal.unbalance_points=21",
               "modal.convergence_mode_counts=[2,4]", "modal.table2_mass_ratios=[0.0,1.0]",
               "modal.table3_inertia_ratios=[0.0,0.5]", "modal.mode_shape_count=2"]


def test_override_changes_results(tmp_path):
    short = tmp_path / "short"
    run_job(compose_config([*QUICK_MODAL, "rotor.shaft.length=3.4"]), short)
    base = compose_config(QUICK_MODAL)
    run_job(base, tmp_path / "base")
    a = pd.read_parquet(short / "system_modes.parquet").frequency_hz.iloc[0]
    b = pd.read_parquet(tmp_path / "base" / "system_modes.parquet").frequency_hz.iloc[0]
    assert a != pytest.approx(b, rel=1e-3)
    assert read_metadata(short / "table2.parquet")["config_hash"] != read_metadata(
        tmp_path / "base" / "table2.parquet")["config_hash"]


def test_cli_runs_the_default_job(tmp_path):
    """The README's main command: the default config, both stages (its transient cut to 0.2 s of the
    1.2 s, the rest as it is: the whole run is 45 s of the suite's budget; the contact is in it)."""
    run_dir = tmp_path / "run"
    out = subprocess.run([sys.executable, "-m", "pipeline", "transient.duration=0.2", f"hydra.run.dir={run_dir}"],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert (run_dir / "modal.rrd").exists() and (run_dir / "table2.parquet").exists()
    assert not list(run_dir.glob(".tmp-*")), "no temporary files left behind"
    said = out.stdout + out.stderr  # the run ends with what it found, from its own tables
    summary = pd.read_parquet(run_dir / "summary.parquet").iloc[0]
    assert f"peak disk-centre movement    {100 * summary.peak_disk_radial:.3g} cm" in said
    assert f"{summary.peak_contact_load / 1e6:.3g} MN" in said and "critical speeds" in said
    assert f"files in {run_dir}" in said and "transient.rrd" in said


def test_bearing_fit_reaches_the_papers_modes(tmp_path):
    cfg = compose_config(["stage=modal", "fit_bearings=true", "bearing.b2.kxx=1e7", "bearing.b2.kyy=1e7",
                          "bearing.b3.kxx=1e7", "bearing.b3.kyy=1e7"])
    run_job(cfg, tmp_path)
    meta = read_metadata(tmp_path / "bearing_fit.parquet")
    import json

    np.testing.assert_allclose(json.loads(meta["achieved_hz"]), [14.86, 44.49], rtol=1e-4)
    fit = pd.read_parquet(tmp_path / "bearing_fit.parquet").set_index("bearing")
    shipped = compose_config([]).bearing
    for name in ("b2", "b3"):
        assert fit.stiffness_after[name] == pytest.approx(shipped[name].kxx, rel=1e-4)


TRANSIENT_FAST = ["stage=transient", "transient.duration=0.06", "integrator.step=4e-5", "transient.replay_frames=20",
                  "model.blade_modes=4"]


def test_transient_stage_writes_its_outputs(tmp_path):
    run_job(compose_config(TRANSIENT_FAST + ["clearance=5"]), tmp_path)
    for name in ("timeseries", "events", "summary"):
        assert read_units(tmp_path / f"{name}.parquet"), name
    ts = pd.read_parquet(tmp_path / "timeseries.parquet")
    assert {"time", "speed_rpm", "disk_radial", "tip_load_1", "tip_deflection_28", "bearing_load_b3",
            "bearing_v_b3", "contact_count"} <= set(ts.columns)
    summary = pd.read_parquet(tmp_path / "summary.parquet").iloc[0]
    sampled = np.hypot(ts.bearing_u_b3, ts.bearing_v_b3).max()  # every transient.decimate steps
    assert sampled <= summary.peak_bearing_displacement_b3 <= 1.01 * sampled, "the peak is over every step"
    assert summary.clearance == pytest.approx(0.05)
    assert summary.peak_contact_load > 0, "5 cm clearance: the tips reach the case"
    import json

    status = json.loads((tmp_path / "status.json").read_text())
    assert status["status"] in ("ok", "diverged") and status["simulated_time"] > 0
    if shutil.which("rerun"):
        out = subprocess.run(["rerun", "rrd", "verify", str(tmp_path / "transient.rrd")], capture_output=True,
                             text=True, timeout=60)
        assert out.returncode == 0, out.stderr


def test_sweep_over_clearance_runs_every_job(tmp_path):
    """Both stages in a two-job sweep: each part of the modal stage is computed by one job and taken by the
    other (pipeline.shared; under the fork launcher the two compute different parts side by side), and each
    runs its own transient."""
    sweep = tmp_path / "sweep"
    fast_modal = ["modal.campbell_points=4", "modal.unbalance_points=21", "modal.convergence_mode_counts=[2,4]",
                  "modal.table2_mass_ratios=[0.0,1.0]", "modal.table3_inertia_ratios=[0.0,0.5]"]
    out = subprocess.run([sys.executable, "-m", "pipeline", "-m", "clearance=2,12", "stage=[modal,transient]",
                          *TRANSIENT_FAST[1:], *fast_modal, f"hydra.sweep.dir={sweep}"], cwd=ROOT,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    jobs = sorted(p.name for p in sweep.iterdir() if p.is_dir() and not p.name.startswith("."))
    assert [j.split(",")[0] for j in jobs] == ["0_clearance=2", "1_clearance=12"]
    loads = [pd.read_parquet(sweep / j / "summary.parquet").peak_contact_load.iloc[0] for j in jobs]
    assert loads[0] > loads[1], "a smaller clearance meets the case harder"
    for part in ("table2.parquet", "campbell.parquet", "unbalance_response.parquet"):  # the three shared parts
        sources = [read_metadata(sweep / j / part).get("shared_from") for j in jobs]
        assert sources.count(None) == 1, (part, sources)  # one job computed it (side by side under fork) ...
        assert jobs[sources.index(None)] in next(s for s in sources if s)  # ... and the other took it
    assert (sweep / jobs[1] / "modal.rrd").exists()
    said = out.stdout + out.stderr  # the sweep ends with a line per job and the tables it wrote
    table = said[said.index("sweep results:"):]
    assert "clearance" in table.splitlines()[1] and "peak movement [cm]" in table.splitlines()[1]
    assert [line.split()[:3] for line in table.splitlines()[2:4]] == [["0", "2", "ok"], ["1", "12", "ok"]]
    assert "fig13.parquet" in table and "sweep_summary.parquet" in table
    units, job_units = read_units(sweep / "sweep_summary.parquet"), read_units(sweep / jobs[0] / "summary.parquet")
    assert all(units.values()), [c for c, u in units.items() if not u]  # every column has a unit
    assert {c: units[c] for c in job_units} == job_units, "a job's column has the job's unit"
    assert units["peak_bearing_displacement_b3"] == "m" and units["peak_contact_load"] == "N"
    summary = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert summary["override.clearance"].dtype == float and units["override.clearance"] == "cm"
    assert list(summary["override.clearance"]) == [2.0, 12.0]
    assert summary["override.transient.duration"].dtype == float and units["override.transient.duration"] == "s"
    assert summary["override.stage"].tolist() == ["[modal,transient]"] * 2 and units["override.stage"] == "-"


def test_stability_stage_writes_maps_and_boundaries(tmp_path):
    run_job(compose_config(["stage=stability", "bearing=rolling_element", "stability.speed_points=9",
                            "stability.parameter_values=[0.0,0.005]",
                            "stability.modes=4", "stability.parametric.speed_points=5",
                            "stability.parametric.floquet_checks=2", "model.blade_modes=2"]), tmp_path)
    for name in ("stability_map", "boundaries", "parametric"):
        assert read_units(tmp_path / f"{name}.parquet"), name
    b = pd.read_parquet(tmp_path / "boundaries.parquet")
    onset = b[(b.axis == "speed") & (b.value == 0.005)]
    assert len(onset) >= 1 and onset.kind.iloc[0] == "destabilising"
    crit = pd.read_parquet(tmp_path / "stability_map.parquet")
    assert (crit[crit.value == 0.0].min_log_decrement > -1e-6).all(), "no damping: neutral, never unstable"
    par = pd.read_parquet(tmp_path / "parametric.parquet")
    checked = par[par.growth_rate_floquet.notna()]
    np.testing.assert_allclose(checked.growth_rate_hb, checked.growth_rate_floquet, atol=1e-6)
    if shutil.which("rerun"):
        out = subprocess.run(["rerun", "rrd", "verify", str(tmp_path / "stability.rrd")], capture_output=True,
                             text=True, timeout=60)
        assert out.returncode == 0, out.stderr


def test_recordings_carry_provenance(modal_job):
    out = subprocess.run(["rerun", "rrd", "print", str(modal_job / "modal.rrd")], capture_output=True, text=True,
                         timeout=60) if shutil.which("rerun") else None
    from rerun.chunk import RrdReader

    paths = {str(c.entity_path) for c in RrdReader(str(modal_job / "modal.rrd")).stream().to_chunks()}
    assert any("properties" in p and "provenance" in p for p in paths), sorted(paths)[:10]
    assert out is None or out.returncode == 0


def test_long_job_names_are_cut_with_a_hash():
    from pipeline.dirnames import MAX_LENGTH, short_dirname

    many = ",".join(f"transient.key_{i}={i}" for i in range(40))
    cut = short_dirname(many)
    assert len(cut) == MAX_LENGTH and cut.startswith("transient.key_0=0,") and cut[-9] == "~"
    assert short_dirname(many.replace("key_39=39", "key_39=40")) != cut, "jobs differing at the end keep apart"
    assert short_dirname("clearance=2,rub=air_gap") == "clearance=2,rub=air_gap"
    assert "/" not in short_dirname("sweep_dir=outputs/sweeps/x")


def test_neutral_blade_modes_do_not_hide_the_bearing_damping(tmp_path):
    """Undamped blade modes are neutral (|delta| ~ 1e-11): the least log decrement over all modes is 0
    whatever the bearing damping, so the map also gives it over the damped modes, which rises with it."""
    run_job(compose_config(["stage=stability", "bearing=rolling_element", "stability.parameter=bearing_damping",
                            "stability.parameter_values=[0.0,1e4,3e4]", "stability.speed_points=3",
                            "stability.modes=4", "stability.parametric.speed_points=3",
                            "stability.parametric.floquet_checks=1", "model.blade_modes=2"]), tmp_path)
    m = pd.read_parquet(tmp_path / "stability_map.parquet").drop_duplicates(["value", "speed_rpm"])
    assert (m.min_log_decrement.abs() < 1e-6).all()
    assert (m[m.value > 0].neutral_modes > 0).all()
    damped = m.pivot(index="speed_rpm", columns="value", values="min_log_decrement_damped")
    assert (damped[0.0] == 0.0).all(), "no damping anywhere: every mode neutral"
    assert (damped[3e4] > damped[1e4]).all() and (damped[1e4] > 0).all()
    assert pd.read_parquet(tmp_path / "boundaries.parquet").empty, "stable everywhere: no boundary"


def test_rounding_noise_is_not_reported_as_an_unstable_branch():
    from pipeline.stages.modal import unstable_branches

    camp = pd.DataFrame({"family": ["forward"] * 3 + ["backward"] * 3, "mode": [1] * 6,
                         "speed_rpm": [0.0, 1000.0, 2000.0] * 2,
                         "log_decrement": [-2e-14, 1e-13, -3e-12, 0.1, -0.05, -0.06]})
    assert unstable_branches(camp) == ["backward 1 from 1000 rpm (least delta -0.06)"]


def test_help_lists_the_stages_groups_experiments_and_launchers():
    """--help is a page to start from (it was Hydra's 250-line config dump): the stages, every config group
    with its options, +experiment=, every shipped launcher, and where the whole config is."""
    import subprocess
    import sys

    from tests.conftest import ROOT

    out = subprocess.run([sys.executable, "-m", "pipeline", "--help"], cwd=ROOT, capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    text = out.stdout
    for word in ("modal", "stability", "transient", "stiffness", "+experiment=", "--cfg job", "clearance [cm]",
                 "fork", "joblib", "submitit_local", "basic"):
        assert word in text, word
    from pipeline.schema import SHIPPED

    # every shipped option (not the folder's files: another test writes a rotor of its own there meanwhile)
    shipped = {**SHIPPED, "hydra/launcher": [p.stem for p in (ROOT / "conf" / "hydra" / "launcher").glob("*.yaml")]}
    for group in ("rotor", "bearing", "rub", "speed", "integrator", "experiment", "hydra/launcher"):
        assert shipped[group], group
        for option in shipped[group]:
            assert option in text, f"{group}={option}"
    assert len(text.splitlines()) < 60


def test_the_ending_table_leaves_out_a_table_it_cannot_read(tmp_path):
    """The findings are read back from the files (as hostile): a truncated summary.parquet leaves its
    lines out, the folder and its files are still said."""
    from pipeline.findings import run_table

    (tmp_path / "summary.parquet").write_bytes(b"PAR1 truncated")
    (tmp_path / "critical_speeds.parquet").write_text("not parquet")
    text = run_table(tmp_path, ["modal", "transient"], [tmp_path / "summary.parquet"])
    assert text.splitlines() == ["results:", f"1 files in {tmp_path}: summary.parquet"]


def test_transient_recording_has_events_named_series_provenance_and_a_magnified_replay(tmp_path):
    """transient.rrd read back with Rerun's own reader: the events on the timeline as a log (the blade
    loss, each blade's first contact, buckling) at the events table's times, a tip-load series per blade
    by its number, the provenance, the blueprint, and the replay twice: the shaft's displacement
    magnified by transient.replay_magnification, and at true scale."""
    from rerun.chunk import RrdReader

    run_job(compose_config(TRANSIENT_FAST + ["clearance=2", "transient.replay_frames=6",
                                             "transient.replay_magnification=4"]), tmp_path)
    reader = RrdReader(str(tmp_path / "transient.rrd"))
    assert len(reader.blueprints()) >= 1
    chunks = reader.stream().to_chunks()
    by_path: dict[str, list] = {}
    for chunk in chunks:
        by_path.setdefault(str(chunk.entity_path), []).append(chunk.to_record_batch().to_pandas())
    assert {f"/series/blades/{j:02d}/tip_load" for j in range(1, 29)} <= set(by_path)
    assert "/__properties/provenance" in by_path
    log = pd.concat(by_path["/events"])
    text = [t[0] for t in log["TextLog:text"]]
    events = pd.read_parquet(tmp_path / "events.parquet")
    assert len(text) == len(events) and "disk: blade lost (10 kg m)" in text
    first = events[events.kind == "contact_start"].iloc[0]
    assert f"{first['name']}: contact starts ({first.value:.4g} N)" in text
    logged = log.time.dt.total_seconds().to_numpy()
    np.testing.assert_allclose(np.sort(logged), np.sort(events.time.to_numpy()), atol=1e-9)
    assert any("Euler load" in t for t in text), "2 cm: the tips buckle"

    def rim_centres(origin):
        rims = pd.concat(by_path[f"{origin}/disk"]).sort_values("time")
        column = next(c for c in rims.columns if c.endswith("strips"))
        return np.array([np.asarray(list(s[0]))[:-1, :2].mean(axis=0) for s in rims[column]])

    true, magnified = rim_centres("/replay_true_scale"), rim_centres("/replay")
    assert np.abs(true).max() > 1e-3, "the disk moves"
    np.testing.assert_allclose(magnified, 4.0 * true, rtol=1e-4, atol=1e-6)  # Rerun stores float32


def test_progress_is_a_bar_on_a_terminal_and_log_lines_elsewhere(monkeypatch, caplog):
    """Without a terminal (CI, a sweep's log, a pipe) a long stage logs its progress at each quarter, with
    the part running; TIPRUB_PROGRESS=bar draws the bar anyway (on stderr), =log asks for the lines."""
    import logging

    from pipeline.progress import Progress, on_terminal

    monkeypatch.setenv("TIPRUB_PROGRESS", "log")
    assert not on_terminal()
    with caplog.at_level(logging.INFO, logger="tiprub"):
        bar = Progress("modal", 8, "parts", fmt="{:.0f}")
        for part in range(8):
            bar.advance(f"part {part}")
        bar.close()
    lines = [r.getMessage() for r in caplog.records if r.getMessage().startswith("modal:")]
    assert [line.split(" (")[0] for line in lines] == ["modal: 2/8 parts", "modal: 4/8 parts", "modal: 6/8 parts"]
    assert lines[0].endswith("part 2")
    monkeypatch.setenv("TIPRUB_PROGRESS", "bar")
    assert on_terminal()


def test_the_ending_table_says_which_table_it_could_not_read(tmp_path):
    """A summary of another shape (an older or foreign table: one row, other columns) is named in the
    ending, which goes on."""
    from pipeline.findings import run_table

    pd.DataFrame([{"status": "ok", "clearance": 0.05}]).to_parquet(tmp_path / "summary.parquet")
    text = run_table(tmp_path, ["transient"], [])
    assert "transient  (not read)  AttributeError" in text and text.endswith(f"0 files in {tmp_path}: ")


def test_progress_lines_give_the_share_done(caplog):
    """A progress line says how much is done, its percentage that share (3 of 9 parts: 33 %), once per milestone
    passed however many one update passes."""
    import logging

    from pipeline.progress import Progress

    bar = Progress("modal", 9, "parts", fmt="{:.0f}")
    with caplog.at_level(logging.INFO, logger="tiprub"):
        bar.update(3)
        bar.update(9)
    lines = [r.getMessage() for r in caplog.records if r.getMessage().startswith("modal:")]
    assert len(lines) == 2, lines
    assert "3/9 parts (33 %)" in lines[0] and "9/9 parts (100 %)" in lines[1], lines
