"""The grid of a sweep's last invocation, read back from Hydra's ``multirun.yaml``: which job folders of a
sweep directory belong to it, which are left over from an earlier invocation with another grid (a
resumed sweep with an extra or a changed override writes new job folders beside the old ones), and
which of its jobs never started (a sweep stopped early, e.g. by a killed joblib worker)."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import yaml

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Grid:
    """The jobs of one invocation of a sweep."""

    #: each job's task overrides (``key=value``), in Hydra's order: the job number is the index
    jobs: tuple[tuple[str, ...], ...]
    #: keys that do not tell jobs apart (``hydra.job.config.override_dirname.exclude_keys``: resume, debug.*)
    ignored: frozenset[str] = frozenset()

    def key(self, overrides) -> frozenset[str]:
        """A job's identity: its task overrides as a set, those of the ignored keys left out."""
        return frozenset(str(o) for o in overrides if str(o).split("=", 1)[0].lstrip("+~") not in self.ignored)

    def contains(self, overrides) -> bool:
        """Whether a job with these task overrides (its ``.hydra/overrides.yaml``) is one of the grid's."""
        return self.key(overrides) in {self.key(job) for job in self.jobs}

    def unstarted(self, seen) -> list[tuple[int, tuple[str, ...]]]:
        """(job number, overrides) of the grid's jobs that none of the ``seen`` override lists is."""
        have = {self.key(overrides) for overrides in seen}
        return [(num, job) for num, job in enumerate(self.jobs) if self.key(job) not in have]


def _task_and_ignored(path: Path) -> tuple[list[str], list[str]]:
    """The sweep's arguments as Hydra's basic sweeper takes them, ``hydra.sweeper.params`` (a config's
    own grid, e.g. ``+experiment=clearance_study``'s) as ``key=value`` then hydra.overrides.task (the
    command line: a key of both takes the command line's values), and the override_dirname's
    exclude_keys, of a multirun.yaml (ValueError if it does not hold them as lists of strings and a
    mapping of scalars)."""
    try:
        hydra = yaml.safe_load(path.read_text())["hydra"]
        task = hydra["overrides"]["task"]
        params = (hydra.get("sweeper") or {}).get("params") or {}
        ignored = (((hydra.get("job") or {}).get("config") or {}).get("override_dirname") or {}).get("exclude_keys")
    except (OSError, UnicodeDecodeError, yaml.YAMLError, KeyError, TypeError, AttributeError) as err:
        raise ValueError(" ".join(str(err).split()) or type(err).__name__) from err
    ignored = ignored or []
    for name, value in (("hydra.overrides.task", task), ("exclude_keys", ignored)):
        if not isinstance(value, list) or not all(isinstance(item, str) for item in value):
            raise ValueError(f"{name} is not a list of strings")
    if not isinstance(params, dict) or not all(isinstance(v, (str, int, float, bool)) for v in params.values()):
        raise ValueError("hydra.sweeper.params is not a mapping of values")
    return [f"{k}={v}" for k, v in params.items()] + task, ignored


def last_grid(sweep_dir: Path) -> Grid | None:
    """The grid of the invocation that last wrote ``multirun.yaml``, expanded as Hydra's basic sweeper
    (the one of every shipped launcher) expands it; None when it cannot be told (no or an unreadable
    ``multirun.yaml``, a sweep syntax that needs Hydra's config loader such as ``glob``): every job
    folder then counts as current."""
    path = Path(sweep_dir) / "multirun.yaml"
    if not path.is_file():
        return None
    try:
        task, ignored = _task_and_ignored(path)
    except ValueError as err:
        log.warning("multirun.yaml of %s does not say the sweep's grid (%s): every job counts as current",
                    sweep_dir, err)
        return None
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
    from hydra.core.override_parser.overrides_parser import OverridesParser

    try:
        batches = BasicSweeper.split_arguments(OverridesParser.create().parse_overrides(task), None)
    except Exception as err:  # noqa: BLE001 (Hydra raises its own and parser errors)
        log.warning("the grid %s of %s cannot be expanded here (%s): every job counts as current", task, sweep_dir,
                    " ".join(str(err).split()))
        return None
    return Grid(jobs=tuple(tuple(job) for batch in batches for job in batch), ignored=frozenset(ignored))
