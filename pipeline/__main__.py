"""Hydra entry point: ``python -m pipeline [overrides]`` or ``python -m pipeline -m ...`` for sweeps."""

from __future__ import annotations

import logging
import sys
import time

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from .context import Job
from .schema import ConfigError, validate
from .stages import modal, stability, transient

log = logging.getLogger("tiprub")

STAGE_RUNNERS = {"modal": modal.run, "stability": stability.run, "transient": transient.run}


def stages_of(cfg: DictConfig) -> list[str]:
    return [cfg.stage] if isinstance(cfg.stage, str) else list(cfg.stage)


def run_job(cfg: DictConfig, out_dir) -> Job:
    """Validate, then run the selected stages into ``out_dir`` (also used by tests)."""
    validate(cfg)
    if stages_of(cfg) == ["stiffness"]:
        from .aggregate import aggregate

        aggregate(cfg.sweep_dir)
        return Job(cfg=cfg, out_dir=out_dir)
    job = Job(cfg=cfg, out_dir=out_dir)
    for name in stages_of(cfg):
        t0 = time.perf_counter()
        log.info("stage %s: start", name)
        STAGE_RUNNERS[name](job)
        log.info("stage %s: done in %.2f s", name, time.perf_counter() - t0)
    return job


@hydra.main(version_base="1.3", config_path="../conf", config_name="config")
def main(cfg: DictConfig) -> None:
    out_dir = HydraConfig.get().runtime.output_dir
    try:
        validate(cfg)
    except ConfigError as err:
        log.error("invalid config: %s", err)
        print(f"tiprub: invalid config: {err}", file=sys.stderr)
        sys.exit(2)
    try:
        job = run_job(cfg, out_dir)
    except Exception:
        # a failed job has written its status.json; in a sweep the other jobs go on, a single run fails
        log.exception("job failed")
        if HydraConfig.get().mode.name == "MULTIRUN":
            return
        raise
    log.info("wrote %d files to %s", len(job.written), out_dir)


if __name__ == "__main__":
    main()
