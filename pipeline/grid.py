"""The grid of a sweep's last invocation, read back from Hydra's ``multirun.yaml``: which job folders of a
sweep directory belong to it and which are left over from an earlier invocation with another grid (a
resumed sweep with an extra or a changed override writes new job folders beside the old ones)."""

from __future__ import annotations

import logging
from pathlib import Path

import yaml

log = logging.getLogger(__name__)


def _job_key(overrides) -> frozenset[str]:
    """A job's identity in a grid: its task overrides as a set of ``key=value`` strings."""
    return frozenset(str(o) for o in overrides)


def last_grid(sweep_dir: Path) -> set[frozenset[str]] | None:
    """The jobs (each its set of task overrides) that the invocation which last wrote ``multirun.yaml``
    expands to, as Hydra's basic sweeper (the one of every shipped launcher) expands them; None when it
    cannot be told (no or an unreadable ``multirun.yaml``, a sweep syntax that needs Hydra's config loader
    such as ``glob``): every job then counts as current."""
    path = Path(sweep_dir) / "multirun.yaml"
    if not path.is_file():
        return None
    try:
        task = yaml.safe_load(path.read_text())["hydra"]["overrides"]["task"]
    except (OSError, UnicodeDecodeError, yaml.YAMLError, KeyError, TypeError) as err:
        log.warning("multirun.yaml of %s does not say the sweep's grid (%s): every job counts as current",
                    sweep_dir, " ".join(str(err).split()))
        return None
    if not isinstance(task, list) or not all(isinstance(item, str) for item in task):
        log.warning("multirun.yaml of %s: hydra.overrides.task is not a list of overrides: every job counts as "
                    "current", sweep_dir)
        return None
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
    from hydra.core.override_parser.overrides_parser import OverridesParser

    try:
        batches = BasicSweeper.split_arguments(OverridesParser.create().parse_overrides(task), None)
    except Exception as err:  # noqa: BLE001 (Hydra raises its own and parser errors)
        log.warning("the grid %s of %s cannot be expanded here (%s): every job counts as current", task, sweep_dir,
                    " ".join(str(err).split()))
        return None
    return {_job_key(job) for batch in batches for job in batch}


def in_grid(job_overrides: list[str], grid: set[frozenset[str]] | None) -> bool:
    """Whether a job with these task overrides (its ``.hydra/overrides.yaml``) is one of ``grid``."""
    return grid is None or _job_key(job_overrides) in grid
