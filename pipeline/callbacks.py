"""Hydra callbacks: aggregate a sweep when it ends (``python -m pipeline -m ...``)."""

from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

log = logging.getLogger(__name__)


#: sweeps started in this process that have not reached their end (a launcher raised)
_unfinished: list[Path] = []


class AggregateSweep(Callback):
    """On multirun end, run the stiffness post-processing over the sweep directory. (Hydra skips
    this when a job raised: jobs therefore catch their failures and write a status; the standalone
    ``python -m pipeline stage=stiffness sweep_dir=...`` does the same work.) Then, when a job failed,
    did not finish or has a corrupt file, the sweep exits with status 1 (after every other job ran and the
    tables are written), so that scripts and schedulers see it; a diverged job is a result, not a failure,
    and a stale job folder (of an earlier grid) is listed, not counted."""

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        _unfinished.append(Path(config.hydra.sweep.dir))

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        _unfinished.clear()
        sweep = Path(config.hydra.sweep.dir)
        if not sweep.is_dir():
            return
        try:
            bad = finish_sweep(sweep)
        except Exception:  # Hydra would turn it into a warning and exit 0
            log.exception("aggregation of %s failed (rerun: python -m pipeline stage=stiffness sweep_dir=%s)",
                          sweep, sweep)
            sys.exit(1)
        if bad:
            sys.exit(1)


def finish_sweep(sweep: Path) -> int:
    """Aggregate ``sweep``, log its ending table (a line per job, the tables written) and the bad jobs;
    1 (the exit status) when a job failed, did not finish or is corrupt, else 0. The end of a sweep, the
    standalone ``stage=stiffness`` and an aborted sweep all end this way."""
    from .aggregate import aggregate, output_files, verdict
    from .findings import sweep_table

    summary = aggregate(sweep)["sweep_summary"]
    log.info("%s", sweep_table(summary, sweep, output_files(sweep)))
    return verdict(summary, sweep)


def aggregate_aborted_sweeps() -> None:
    """After a launcher raised instead of ending the sweep (joblib when one of its workers is killed: it
    stops every job then running and starts no other), aggregate what the jobs wrote, so that the tables
    list the jobs killed and never started, and say how to finish the sweep."""

    while _unfinished:
        sweep = _unfinished.pop()
        if not sweep.is_dir():
            continue
        log.error("the sweep %s ended on an error (a job died, or the launcher stopped); aggregating what its "
                  "jobs wrote", sweep)
        try:
            finish_sweep(sweep)
        except Exception:  # noqa: BLE001 (the launcher's error is the one to report)
            log.exception("aggregation of %s failed", sweep)
        log.error("finish the sweep with the same command and resume=true (hydra.sweep.dir=%s): only the jobs "
                  "that are not complete run again", sweep)
