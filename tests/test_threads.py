"""The thread pools a job runs with: one BLAS thread for tiprub's own small dense problems unless the
user's environment chose a count (pipeline/blas.py), also for a job run from Python whose numpy
started with the library's default thread count."""

from __future__ import annotations

import pytest
from threadpoolctl import threadpool_info, threadpool_limits

from tests.conftest import compose_config


def _pools_during_a_job(tmp_path, monkeypatch) -> tuple[list[int], list[int]]:
    """Thread counts of the BLAS pools while a job's stage runs (started with 2 threads outside)."""
    import pipeline.__main__ as cli

    seen = []
    monkeypatch.setattr(cli, "stage_runner", lambda name: lambda job: seen.extend(
        p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"))
    with threadpool_limits(limits=2, user_api="blas"):
        outside = [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]
        cli.run_job(compose_config(["stage=modal"]), tmp_path / "job")
    assert seen, "no BLAS pool loaded"
    return outside, seen


def test_a_job_runs_its_stages_on_one_blas_thread_when_the_user_chose_none(tmp_path, monkeypatch):
    monkeypatch.setattr("pipeline.blas.CHOSEN", {})
    outside, seen = _pools_during_a_job(tmp_path, monkeypatch)
    if max(outside) < 2:
        pytest.skip("this BLAS runs one thread whatever is asked")
    assert set(seen) == {1}


def test_a_thread_count_the_user_chose_is_kept(tmp_path, monkeypatch):
    monkeypatch.setattr("pipeline.blas.CHOSEN", {"OPENBLAS_NUM_THREADS": "2"})
    outside, seen = _pools_during_a_job(tmp_path, monkeypatch)
    assert seen == outside
