"""What a sweep's process loads before its jobs are forked from it (``hydra/launcher=fork``'s ``warm``): the
compiled transient kernels, read from numba's cache on their first call in a process (about half a second),
and the first job's transient set-up, which a job of the same config then takes as it is."""

from __future__ import annotations

import dataclasses
import logging

from omegaconf import DictConfig

log = logging.getLogger(__name__)


def kernels(cfg: DictConfig) -> None:
    """Build the transient of ``cfg`` (the sweep's first job's) and run its first two steps (not recorded), so
    that the kernels it calls are loaded in this process; nothing for a sweep without the transient stage."""
    stages = [cfg.stage] if isinstance(cfg.stage, str) else list(cfg.stage)
    if "transient" not in stages:
        return
    from solvers import transient

    from .build import transient_setup_from

    setup = transient_setup_from(cfg)
    step = setup.step(not cfg.debug.skip_step_check)
    brief = dataclasses.replace(setup.options, duration=2 * step.step, decimate=1, chunks=1)
    transient.run(setup.model, setup.initial_state(), brief, setup.integrator, check_step=False, choice=step)
