"""Hydra callbacks: aggregate a sweep when it ends (``python -m pipeline -m ...``)."""

from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

log = logging.getLogger(__name__)


class AggregateSweep(Callback):
    """On multirun end, run the stiffness post-processing over the sweep directory. (Hydra skips
    this when a job raised: jobs therefore catch their failures and write a status; the standalone
    ``python -m pipeline stage=stiffness sweep_dir=...`` does the same work.) Then, when a job failed,
    did not finish or has a corrupt file, the sweep exits with status 1 (after every other job ran and the
    tables are written), so that scripts and schedulers see it; a diverged job is a result, not a failure,
    and a stale job folder (of an earlier grid) is listed, not counted."""

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        from .aggregate import aggregate, verdict

        sweep = Path(config.hydra.sweep.dir)
        if not sweep.is_dir():
            return
        try:
            summary = aggregate(sweep)["sweep_summary"]
        except Exception:  # Hydra would turn it into a warning and exit 0
            log.exception("aggregation of %s failed (rerun: python -m pipeline stage=stiffness sweep_dir=%s)",
                          sweep, sweep)
            sys.exit(1)
        if verdict(summary, sweep):
            sys.exit(1)
