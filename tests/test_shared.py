"""Sweep jobs share the modal stage's tables (pipeline.shared): the same tables as a job computing
them itself, each job's own provenance, and a new computation whenever a modal input differs."""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest
import yaml

from pipeline.__main__ import run_job
from pipeline.io.tables import read_metadata, read_units
from pipeline.shared import MANIFEST
from pipeline.stages.modal import PART_COUNT
from tests.conftest import compose_config

FAST_MODAL = ["stage=modal", "modal.campbell_points=4", "modal.unbalance_points=21",
              "modal.convergence_mode_counts=[2,4]", "modal.table2_mass_ratios=[0.0,1.0]",
              "modal.table3_inertia_ratios=[0.0,0.5]", "modal.mode_shape_count=2"]
TABLES = ("table2", "table3", "fig7", "table4", "convergence", "system_modes", "campbell", "campbell_all",
          "critical_speeds", "unbalance_response")


def entries(shared):
    """The cache entries of a .shared folder (its hidden lock files left out)."""
    return sorted(p for p in shared.iterdir() if p.is_dir() and not p.name.startswith("."))


def part_entry(shared, part):
    """The one cache entry of the modal stage's ``part`` in a .shared folder."""
    (entry,) = [p for p in entries(shared) if p.name.startswith(f"modal.{part}-")]
    return entry


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    """Two jobs of one sweep that differ only in the clearance, and a lone job that differs from
    the first in every config section the modal stage does not read."""
    root = tmp_path_factory.mktemp("sweep")
    shared = root / ".shared"
    jobs = {
        "first": run_job(compose_config(FAST_MODAL + ["clearance=1"]), root / "0_first", shared),
        "second": run_job(compose_config(FAST_MODAL + ["clearance=2"]), root / "1_second", shared),
        "alone": run_job(compose_config(FAST_MODAL + ["clearance=2", "rub=full_360", "transient.duration=0.5",
                                                      "stability.speed_points=3"]), root / "alone"),
    }
    return root, jobs


def test_second_job_takes_the_first_jobs_tables(sweep):
    root, jobs = sweep
    for name in TABLES:
        first, second = root / "0_first" / f"{name}.parquet", root / "1_second" / f"{name}.parquet"
        pd.testing.assert_frame_equal(pd.read_parquet(first), pd.read_parquet(second))
        assert read_units(first) == read_units(second)
        m1, m2 = read_metadata(first), read_metadata(second)
        assert m2["description"] == m1["description"] and m2["table"] == name
        assert "shared_from" not in m1
        assert json.loads(m2["shared_from"]) == {"job": "0_first", "config_hash": jobs["first"].meta["config_hash"]}
        assert m2["config_hash"] == jobs["second"].meta["config_hash"] != m1["config_hash"]
        assert yaml.safe_load(m2["config"])["clearance"] == 2
    assert (root / "1_second" / "modal.rrd").stat().st_size > 0
    done = json.loads((root / "1_second" / "job.json").read_text())
    assert done["status"] == "done" and "campbell.parquet" in done["files"] and "modal.rrd" in done["files"]


def test_shared_tables_equal_a_job_computing_them_itself(sweep):
    """The cache key's sections are complete: clearance, rub, transient and stability settings do
    not change a single modal table."""
    root, _ = sweep
    for name in TABLES:
        pd.testing.assert_frame_equal(pd.read_parquet(root / "1_second" / f"{name}.parquet"),
                                      pd.read_parquet(root / "alone" / f"{name}.parquet"))
    assert not (root / "alone" / ".shared").exists()


def test_a_different_modal_input_is_computed_anew(sweep, tmp_path):
    root, _ = sweep
    shared = tmp_path / ".shared"
    for entry in entries(root / ".shared"):
        shutil.copytree(entry, shared / entry.name)
    run_job(compose_config(FAST_MODAL + ["modal.campbell_points=5"]), tmp_path / "0_other", shared)
    meta = read_metadata(tmp_path / "0_other" / "campbell.parquet")
    assert "shared_from" not in meta
    assert len(pd.read_parquet(tmp_path / "0_other" / "campbell.parquet").speed_rpm.unique()) == 5
    assert len(entries(shared)) == 2 * PART_COUNT, "a second entry of each part for the second key"


def test_an_entry_that_does_not_verify_is_computed_and_replaced(sweep, tmp_path):
    """A table of the entry cut short (its SHA-256 no longer the published one; a deleted one likewise):
    the job computes the stage itself and publishes a complete entry in its place."""
    root, _ = sweep
    entry = part_entry(root / ".shared", "campbell")
    broken = tmp_path / ".shared" / entry.name
    shutil.copytree(entry, broken)
    table = broken / "campbell.parquet"
    table.write_bytes(table.read_bytes()[:500])
    run_job(compose_config(FAST_MODAL + ["clearance=4"]), tmp_path / "0_job", tmp_path / ".shared")
    assert "shared_from" not in read_metadata(tmp_path / "0_job" / "campbell.parquet")
    manifest = json.loads((broken / MANIFEST).read_text())
    assert manifest["origin"]["job"] == "0_job", "the entry is replaced by the job that computed it"
    pd.testing.assert_frame_equal(pd.read_parquet(broken / "campbell.parquet"),
                                  pd.read_parquet(tmp_path / "0_job" / "campbell.parquet"))


def test_an_entry_of_other_code_is_not_used(sweep, tmp_path, monkeypatch):
    """The key holds the source hash: after an edit (committed or not) a rerun computes anew."""
    root, _ = sweep
    for entry in entries(root / ".shared"):
        shutil.copytree(entry, tmp_path / ".shared" / entry.name)
    monkeypatch.setattr("pipeline.shared.source_hash", lambda: "edited")
    run_job(compose_config(FAST_MODAL + ["clearance=4"]), tmp_path / "0_job", tmp_path / ".shared")
    assert "shared_from" not in read_metadata(tmp_path / "0_job" / "campbell.parquet")


def _run_in_sweep(args):
    cfg, out_dir, shared = args
    run_job(cfg, out_dir, shared)


def test_parallel_jobs_of_one_model_compute_each_modal_part_once(tmp_path):
    """Two jobs of the same model started together (as joblib starts a sweep's first two): each part of the
    modal stage is computed by one of them (a job passes over a part the other holds, and waits for it
    last), and the other takes its tables (both computed every part before the lock)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    shared = tmp_path / ".shared"
    jobs = [(compose_config(FAST_MODAL + [f"clearance={c}"]), tmp_path / f"{n}_job", shared)
            for n, c in enumerate((1, 2))]
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("fork")) as pool:
        list(pool.map(_run_in_sweep, jobs))
    for name in TABLES:
        taken = ["shared_from" in read_metadata(out / f"{name}.parquet") for _, out, _ in jobs]
        assert sorted(taken) == [False, True], (name, taken)
    assert len(list(shared.glob(".modal.*.lock"))) == PART_COUNT and len(entries(shared)) == PART_COUNT


def test_a_lock_path_that_cannot_be_opened_does_not_stop_the_job(tmp_path):
    """A hostile .shared/ (the lock's path taken by a folder): the job computes its tables, without lock."""
    from pipeline.shared import SharedStage

    cfg = compose_config(FAST_MODAL + ["clearance=1"])
    job = run_job(cfg, tmp_path / "0_job", tmp_path / ".shared")
    for part in ("paper", "campbell", "unbalance"):
        entry = SharedStage(job, f"modal.{part}", ("rotor", "bearing", "model", "modal", "fit_bearings"))
        entry.lock_path.unlink()
        entry.lock_path.mkdir()
        shutil.rmtree(entry.dir)
    run_job(cfg, tmp_path / "1_job", tmp_path / ".shared")
    assert "shared_from" not in read_metadata(tmp_path / "1_job" / "campbell.parquet")
    assert (tmp_path / "1_job" / "campbell.parquet").exists()


def test_a_part_another_job_holds_is_passed_over_and_taken_last(tmp_path):
    """shared_parts computes the parts no other job holds first: with part a's lock held elsewhere, b is
    computed while a is still held (a job that waited on a would get to b only after the holder's release
    5 s on); a is then waited for, and its tables published by the holder are taken, not computed."""
    import fcntl
    import threading

    from pipeline.context import Job
    from pipeline.shared import SharedStage, shared_parts

    cfg = compose_config(FAST_MODAL)
    sections = ("rotor", "modal")
    holder = Job(cfg=cfg, out_dir=tmp_path / "0_holder", shared_dir=tmp_path / ".shared")
    job = Job(cfg=cfg, out_dir=tmp_path / "1_job", shared_dir=tmp_path / ".shared")
    held = SharedStage(holder, "stage.a", sections)
    held.dir.parent.mkdir(parents=True)
    lock = open(held.lock_path, "a+")  # noqa: SIM115 (closed below)
    fcntl.flock(lock, fcntl.LOCK_EX)
    calls = []

    def release():
        if not lock.closed:
            holder.table("a_table", pd.DataFrame({"x": [1.0]}), units={"x": "m"}, description="a")
            held.publish(holder.written)
            fcntl.flock(lock, fcntl.LOCK_UN)
            lock.close()

    fallback = threading.Timer(5.0, release)
    fallback.start()

    def part_b():
        calls.append(("b", "a still held" if not lock.closed else "a released"))
        job.table("b_table", pd.DataFrame({"y": [2.0]}), units={"y": "m"}, description="b")
        release()  # the other job finishes a while this one computes b
        return {}

    def part_a():
        calls.append(("a", ""))
        return {}

    try:
        tables = shared_parts(job, "stage", sections, {"a": part_a, "b": part_b})
    finally:
        fallback.cancel()
        release()
    assert calls == [("b", "a still held")], calls
    assert list(tables) == ["a_table"] and tables["a_table"].x.tolist() == [1.0]
    assert json.loads(read_metadata(job.out_dir / "a_table.parquet")["shared_from"])["job"] == "0_holder"
    assert SharedStage(holder, "stage.b", sections).verified(), "b published by the job that computed it"
