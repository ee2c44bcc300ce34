"""Hydra callbacks: aggregate a sweep when it ends (``python -m pipeline -m ...``)."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

log = logging.getLogger(__name__)


class AggregateSweep(Callback):
    """On multirun end, run the stiffness post-processing over the sweep directory. (Hydra skips
    this when a job raised: jobs therefore catch their failures and write a status; the standalone
    ``python -m pipeline stage=stiffness sweep_dir=...`` does the same work.)"""

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        from .aggregate import aggregate

        sweep = Path(config.hydra.sweep.dir)
        if sweep.is_dir():
            aggregate(sweep)
