"""Sweep job directory names that stay within the file system's 255-byte limit.

Hydra names a job ``<num>_<override_dirname>``, with every override of the job in the name; a
sweep with a handful of overrides (``stage=[modal,transient]``, several ``transient.*`` and
``modal.*`` keys) passes 255 bytes and the job fails with "File name too long". The
``tiprub.dirname`` resolver keeps names up to ``MAX_LENGTH`` characters as they are; a longer one
is cut and ends in ``~`` and 8 hex digits of its SHA-1, so that different jobs keep different
names. Path separators become ``_``. The job's full overrides are in its ``.hydra/overrides.yaml``
(and the ``override.*`` columns of ``sweep_summary.parquet``)."""

from __future__ import annotations

import hashlib
import os

from omegaconf import OmegaConf

MAX_LENGTH = 120
RESOLVER = "tiprub.dirname"
#: a single run's folder: its time, then its overrides (``outputs/runs/<time>_clearance=2,rub=filler_10``)
RUN_RESOLVER = "tiprub.run_suffix"


def short_dirname(overrides: str, max_length: int = MAX_LENGTH) -> str:
    """``overrides`` with path separators replaced, cut to ``max_length`` characters with a hash."""
    name = overrides.replace(os.sep, "_")
    if len(name) <= max_length:
        return name
    digest = hashlib.sha1(overrides.encode()).hexdigest()[:8]
    return f"{name[:max_length - 9]}~{digest}"


def run_suffix(overrides: str) -> str:
    """``_<overrides>`` (shortened as a sweep job's) for a single run's folder, '' for a run of the defaults."""
    return f"_{short_dirname(overrides)}" if overrides else ""


def register() -> None:
    """Register the ``tiprub.dirname`` and ``tiprub.run_suffix`` resolvers (idempotent)."""
    for name, resolver in ((RESOLVER, short_dirname), (RUN_RESOLVER, run_suffix)):
        if not OmegaConf.has_resolver(name):
            OmegaConf.register_new_resolver(name, resolver)
