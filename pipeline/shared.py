"""Stage results shared between the jobs of one sweep.

``python -m pipeline -m clearance=1,2,5,12`` runs the modal stage in every job, although its
tables depend only on the rotor, bearings, discretisation and modal settings, not on the clearance
or the rub. The first job to finish such a stage publishes its tables under
``<sweep_dir>/.shared/<stage>-<key>/``, keyed by a hash of exactly the config sections the stage
reads; a later job of the same sweep with the same key rewrites them into its own directory with its
own provenance (and a ``shared_from`` entry naming the job that computed them) instead of computing
them again. While a job looks for an entry and, not finding it, computes it, it holds the entry's lock
(``SharedStage.claim``), so that a parallel job of the same key (joblib's first two jobs) waits and
takes the tables instead of computing them too. A stage of independent parts (the modal stage's paper
checks, Campbell diagram and unbalance response: ``shared_parts``) has an entry and a lock per part, and
a job passes over a part another job holds to compute the next one, so that parallel jobs of one model
compute its parts side by side and then take each other's. Publishing is atomic (a temporary directory renamed
into place; where the file system has no locks and two jobs race, the first rename wins and the
tables are identical anyway), and a cache entry is only used
when every file its manifest lists has the SHA-256 it was published with (an entry that does not
verify is recomputed and replaced). Outside a multirun there is no cache."""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import json
import logging
import os
import shutil
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pandas as pd
from omegaconf import DictConfig, OmegaConf

from .context import Job
from .io.atomic import umask
from .io.tables import read_metadata, read_units
from .provenance import _version, source_hash
from .resume import digests, file_digest

log = logging.getLogger(__name__)

MANIFEST = "manifest.json"
#: how long [s] a job waits for another job of the sweep that computes the same stage
CLAIM_TIMEOUT = 1800.0


def section_key(cfg: DictConfig, sections: tuple[str, ...]) -> str:
    """SHA-256 of the resolved config sections ``sections`` (sorted keys) and of the code (package
    version and the hash of the source files): the cache key of a stage whose results depend on those
    sections only. The code is in the key so that a sweep resumed or rerun after an edit, committed
    or not, does not take tables of older code."""
    data = {s: OmegaConf.to_container(cfg[s], resolve=True) if isinstance(cfg[s], DictConfig) else cfg[s]
            for s in sections}
    data["code"] = [_version("tiprub"), source_hash()]
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()


class SharedStage:
    """The cache entry of one stage of a job: ``load`` the tables another job published, or
    ``publish`` this job's."""

    def __init__(self, job: Job, stage: str, sections: tuple[str, ...]):
        self.job = job
        self.stage = stage
        self.key = section_key(job.cfg, sections)
        self.dir = None if job.shared_dir is None else Path(job.shared_dir) / f"{stage}-{self.key[:16]}"
        self.origin = ""  # the job whose tables load() took
        self.origin_of: dict[str, Any] = {}

    @property
    def lock_path(self) -> Path:
        """The entry's lock file, hidden beside it (``.shared/`` lists only entries)."""
        return self.dir.parent / f".{self.dir.name}.lock"

    @contextlib.contextmanager
    def claim(self, timeout: float = CLAIM_TIMEOUT, wait: bool = True) -> Iterator[bool]:
        """Hold the entry's lock (``.<entry>.lock`` in ``.shared/``) while the block looks for the entry
        and, not finding it, computes and publishes it: a parallel job of the same key waits for it and
        then loads the tables instead of computing them too (joblib's first two jobs did both). The lock
        is the kernel's (flock): a killed job's goes with it. Where the file system has no locks, or a
        holder keeps it past ``timeout`` [s], the job goes on without it (it computes, as before). Yields
        True when the block may go on; with ``wait`` False, False at once when another job holds the lock
        (the block then leaves the entry alone)."""
        if self.dir is None:
            yield True
            return
        try:
            self.dir.parent.mkdir(parents=True, exist_ok=True)
            fh = open(self.lock_path, "a+")  # noqa: SIM115 (closed below)
        except OSError as err:  # a lock path that is a folder, a read-only .shared: no lock, as without one
            log.warning("shared %s: no lock file (%s); jobs may compute it twice", self.dir.name, err)
            yield True
            return
        with fh:
            held = _lock(fh, timeout if wait else None, self.dir.name)
            try:
                yield held is not BUSY
            finally:
                if held is True:
                    fcntl.flock(fh, fcntl.LOCK_UN)

    def load(self) -> dict[str, pd.DataFrame] | None:
        """Rewrite the published tables into this job (its provenance, plus ``shared_from``) and
        return them by name; None when there is no entry or it does not verify (``verified``: then the
        job computes the stage itself and replaces the entry)."""
        paths = self.verified()
        if not paths:
            return None
        own = set(self.job.meta) | {"description", "units"}
        frames = {}
        for path in paths:
            meta = read_metadata(path)
            extra: dict[str, Any] = {k: _json_or_text(v) for k, v in meta.items() if k not in own}
            extra["shared_from"] = self.origin_of
            df = pd.read_parquet(path)
            self.job.table(path.stem, df, units=read_units(path), description=meta.get("description", ""),
                           extra=extra)
            frames[path.stem] = df
        self.origin = self.origin_of["job"]
        return frames

    def verified(self) -> list[Path]:
        """The entry's tables if its manifest (read as hostile) has this key and every listed file has
        the SHA-256 it was published with; [] otherwise (logged, naming the file: a truncated table
        in ``.shared/`` is recomputed, never trusted)."""
        if self.dir is None or not (self.dir / MANIFEST).exists():
            return []
        try:
            manifest = json.loads((self.dir / MANIFEST).read_text())
            files, origin = dict(manifest["files"]), dict(manifest["origin"])
            ok = manifest.get("key") == self.key and files and str(origin["job"])
        except (OSError, UnicodeDecodeError, ValueError, TypeError, KeyError) as err:
            log.warning("shared %s: unreadable %s (%s); computing it", self.dir.name, MANIFEST, err)
            return []
        if not ok:
            return []
        for name, digest in files.items():
            path = self.dir / str(name)
            if not path.is_file() or file_digest(path) != digest:
                log.warning("shared %s: %s is missing or changed since it was published; computing it",
                            self.dir.name, name)
                return []
        self.origin_of = origin
        return [self.dir / str(name) for name in sorted(files)]

    def publish(self, paths: list[Path]) -> None:
        """Copy this job's tables ``paths`` into the cache entry (atomic; the first job wins)."""
        if self.dir is None or self.verified():
            return
        if self.dir.exists():  # an entry that does not verify: set aside, then replaced
            stale = Path(tempfile.mkdtemp(prefix=f".{self.dir.name}.stale.", dir=self.dir.parent))
            try:
                os.rename(self.dir, stale / "entry")
            except OSError:
                pass  # another job moved it first
            shutil.rmtree(stale, ignore_errors=True)
        self.dir.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{self.dir.name}.", dir=self.dir.parent))
        try:
            for p in paths:
                shutil.copy2(p, tmp / p.name)
            origin = {"job": self.job.out_dir.name, "config_hash": self.job.meta["config_hash"]}
            (tmp / MANIFEST).write_text(json.dumps({"key": self.key, "stage": self.stage, "origin": origin,
                                                    "files": digests(paths)}, indent=2))
            os.chmod(tmp, 0o777 & ~umask())
            os.rename(tmp, self.dir)
        except OSError:
            shutil.rmtree(tmp, ignore_errors=True)  # another job published first, or the disk is full


#: ``_lock``'s answer when another job holds the lock and the caller does not wait
BUSY = "busy"


def _lock(fh, timeout: float | None, name: str) -> bool | str:
    """Take the exclusive flock of ``fh``, waiting up to ``timeout`` [s]: True when held, False (logged)
    when it cannot be had (the caller goes on without it); ``timeout`` None: no wait, BUSY at once when
    another job holds it."""
    deadline = time.monotonic() + (timeout or 0.0)
    waited = False
    while True:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
            if waited:
                log.info("shared %s: the job computing it has finished", name)
            return True
        except BlockingIOError:
            if timeout is None:
                return BUSY
            if not waited:
                log.info("shared %s: another job of the sweep computes it; waiting for its tables", name)
                waited = True
            if time.monotonic() > deadline:
                log.warning("shared %s: still locked after %.0f s; computing it here", name, timeout)
                return False
            time.sleep(0.2)
        except OSError as err:  # a file system without locks
            log.warning("shared %s: no lock on this file system (%s); jobs may compute it twice", name, err)
            return False


def _json_or_text(value: str) -> Any:
    try:
        return json.loads(value)
    except json.JSONDecodeError:
        return value


def shared_parts(job: Job, stage: str, sections: tuple[str, ...],
                 parts: dict[str, Callable[[], dict[str, pd.DataFrame]]]) -> dict[str, pd.DataFrame]:
    """The tables of a stage made of independent ``parts`` (name -> a function that writes that part's
    tables into the job and returns those the caller needs), each a cache entry of its own
    (``<stage>.<part>-<key>``): loaded where another job of the sweep published it, else computed here
    and published. A part that another job is computing is passed over and taken last (waiting for it
    then), so that parallel jobs of one model compute different parts side by side instead of one
    computing the whole stage while the others wait. Returns the tables by name (all of a loaded part's,
    those a computed part returned)."""
    entries = {name: SharedStage(job, f"{stage}.{name}", sections) for name in parts}
    tables: dict[str, pd.DataFrame] = {}
    pending = list(parts)
    for wait in (False, True):  # first every part no other job holds, then the rest, waiting
        for name in list(pending):
            entry = entries[name]
            with entry.claim(wait=wait) as free:
                if not free:
                    continue
                loaded = entry.load()
                if loaded is not None:
                    log.info("%s: %s shared from job %s (same %s)", stage, name, entry.origin, ", ".join(sections))
                    tables.update(loaded)
                else:
                    first = len(job.written)
                    tables.update(parts[name]())
                    entry.publish([p for p in job.written[first:] if p.suffix == ".parquet"])
            pending.remove(name)
    return tables
