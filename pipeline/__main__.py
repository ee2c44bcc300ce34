"""Hydra entry point: ``python -m pipeline [overrides]`` or ``python -m pipeline -m ...`` for sweeps."""

from __future__ import annotations

import json
import logging
import sys
import time
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from . import blas  # first of ours: before numpy loads
from .build import basis_warnings, discretisation_from, rotor_from
from .callbacks import aggregate_aborted_sweeps, finish_sweep
from .context import Job
from .findings import run_table
from .io.atomic import write_text
from .provenance import config_hash, source_hash
from .resume import digests, unfinished
from .schema import ConfigError, check_overrides, validate
from .signals import Terminated, install

log = logging.getLogger("tiprub")

#: sweep subdirectory of the stage results shared between jobs (not a job: it has no .hydra folder)
SHARED_DIR = ".shared"

#: stage name -> module under pipeline.stages with a run(job) (imported when used: bad input fails fast)
STAGE_RUNNERS = {"modal": "modal", "stability": "stability", "transient": "transient"}


def stage_runner(name: str):
    import importlib

    return importlib.import_module(f"pipeline.stages.{STAGE_RUNNERS[name]}").run


def stages_of(cfg: DictConfig) -> list[str]:
    return [cfg.stage] if isinstance(cfg.stage, str) else list(cfg.stage)


def refuse_old_keys(argv: list[str]) -> None:
    """Exit 2 with a message naming the new key when the command line sets a key of an earlier version
    (Hydra would fail first, on 'not in struct', without saying where the key went)."""
    try:
        check_overrides(a for a in argv if not a.startswith("-"))
    except ConfigError as err:
        print(f"tiprub: invalid config: {err}", file=sys.stderr)
        sys.exit(2)


def run_job(cfg: DictConfig, out_dir, shared_dir=None, validated: bool = False) -> Job:
    """Validate (unless the caller just did: ``validated``), then run the selected stages into ``out_dir``
    (also used by tests). The job's ``job.json`` says running / done / failed with the config hash and the
    files written. Jobs given the same ``shared_dir`` (a sweep's) share stage results that depend on equal
    inputs (``pipeline.shared``)."""
    if not validated:
        validate(cfg)
    if stages_of(cfg) == ["stiffness"]:
        from .aggregate import aggregate, output_files

        aggregate(cfg.sweep_dir)
        return Job(cfg=cfg, out_dir=out_dir, written=output_files(Path(cfg.sweep_dir)))
    out_dir = Path(out_dir)
    if cfg.resume:
        why = unfinished(out_dir, cfg)
        if not why:
            log.info("resume: %s is complete for config %s, skipped", out_dir, config_hash(cfg)[:12])
            return Job(cfg=cfg, out_dir=out_dir)
        log.info("resume: %s runs again: %s", out_dir, why)
    job = Job(cfg=cfg, out_dir=out_dir, shared_dir=shared_dir)
    state = {"status": "running", "config_hash": job.meta["config_hash"], "source_hash": source_hash(),
             "stages": stages_of(cfg), "files": {}}
    write_text(out_dir / "job.json", json.dumps(state, indent=2))
    log.info("%s", blas.describe())
    for warning in basis_warnings(rotor_from(cfg), discretisation_from(cfg)):
        log.warning("%s", warning)
    try:
        with blas.limited():
            for name in stages_of(cfg):
                t0 = time.perf_counter()
                log.info("stage %s: start", name)
                stage_runner(name)(job)
                log.info("stage %s: done in %.2f s", name, time.perf_counter() - t0)
    except BaseException as err:
        state.update(status="failed", reason=f"{type(err).__name__}: {err}",
                     files=written_digests(job))  # e.g. a stopped transient's partial tables
        write_text(out_dir / "job.json", json.dumps(state, indent=2))
        raise
    state.update(status="done", files=written_digests(job))
    write_text(out_dir / "job.json", json.dumps(state, indent=2))
    for left in out_dir.glob(".tmp-*"):  # a killed earlier attempt's half-written file
        left.unlink(missing_ok=True)
    return job


def written_digests(job: Job) -> dict[str, str]:
    """{name: SHA-256} of the job's files that exist (what resume checks before it skips the job)."""
    return digests(p for p in job.written if p.is_file())


def remove_refused_run(run_dir: Path) -> None:
    """A single run refused before any work leaves no folder behind: ``run_dir`` goes if it holds only
    Hydra's ``.hydra`` and the log (the refusal is on stderr)."""
    import shutil

    entries = list(run_dir.iterdir()) if run_dir.is_dir() else []
    if entries and all(e.name == ".hydra" or e.suffix == ".log" for e in entries):
        shutil.rmtree(run_dir, ignore_errors=True)


#: the Hydra job keys one of which a sweep's job folder must interpolate to be its own
JOB_KEYS = ("hydra.job.num", "hydra.job.id", "hydra.job.override_dirname")


def check_sweep_subdir(subdir) -> None:
    """Refuse (ConfigError) a sweep whose job folder ``hydra.sweep.subdir`` (as written, before
    interpolation) names no job key: every job would write into one folder, each over the last."""
    if not any(key in str(subdir) for key in JOB_KEYS):
        raise ConfigError(f"hydra.sweep.subdir = {subdir!r}: every job of the sweep would write into the same folder; "
                          f"make it name the job, e.g. ${{hydra.job.num}}_${{hydra.job.override_dirname}}",
                          ["hydra.sweep.subdir"])


@hydra.main(version_base="1.3", config_path="../conf", config_name="config")
def main(cfg: DictConfig) -> None:
    hc = HydraConfig.get()
    out_dir = hc.runtime.output_dir
    shared_dir = Path(hc.sweep.dir) / SHARED_DIR if hc.mode.name == "MULTIRUN" else None
    install()
    try:
        validate(cfg)
        if hc.mode.name == "MULTIRUN":
            check_sweep_subdir(OmegaConf.to_container(hc.sweep, resolve=False).get("subdir"))
    except ConfigError as err:
        log.error("invalid config: %s", err)
        print(f"tiprub: invalid config: {err}", file=sys.stderr)
        if hc.mode.name != "MULTIRUN":
            remove_refused_run(Path(out_dir))
        sys.exit(2)
    if stages_of(cfg) == ["stiffness"]:
        sys.exit(finish_sweep(Path(cfg.sweep_dir)))
    try:
        job = run_job(cfg, out_dir, shared_dir, validated=True)  # validated above
    except (Exception, Terminated):
        # a failed job has written its status.json; in a sweep the other jobs go on, a single run fails
        log.exception("job failed")
        if hc.mode.name == "MULTIRUN":
            return
        raise
    log.info("%s", run_table(Path(out_dir), stages_of(cfg), job.written))


if __name__ == "__main__":
    refuse_old_keys(sys.argv[1:])
    try:
        main()
    except SystemExit as stop:
        if stop.code not in (0, 2, None):  # 2: a config refused before any work, nothing to aggregate
            aggregate_aborted_sweeps()
        raise
