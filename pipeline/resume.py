"""What ``resume=true`` may skip, read as hostile: a job whose ``job.json`` says done, for this config and
this code, and whose files are still the ones it wrote (each file's SHA-256 is in ``job.json``)."""

from __future__ import annotations

import hashlib
from pathlib import Path

from omegaconf import DictConfig

from .aggregate import UnreadableJobFile, json_object
from .provenance import config_hash, source_hash


def file_digest(path: Path) -> str:
    """SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def digests(paths) -> dict[str, str]:
    """{file name: SHA-256} of the files ``paths`` (one directory's)."""
    return {Path(p).name: file_digest(Path(p)) for p in sorted(set(map(Path, paths)))}


def unfinished(out_dir: Path, cfg: DictConfig) -> str:
    """Why the job in ``out_dir`` must run again ('' if resume may skip it): no or an unreadable
    ``job.json``, not done, another config or code, or a listed file missing or changed since it was
    written (a truncated table, an edit)."""
    path = Path(out_dir) / "job.json"
    if not path.exists():
        return "no job.json"
    try:
        info = json_object(path)
    except UnreadableJobFile as err:
        return str(err)
    if info.get("status") != "done":
        return f"status {info.get('status')!r}"
    if info.get("config_hash") != config_hash(cfg):
        return "another config"
    if info.get("source_hash") != source_hash():
        return "written by other code (the source changed)"
    files = info.get("files")
    if not isinstance(files, dict) or not files:
        return "job.json lists no file digests"
    for name, digest in files.items():
        target = Path(out_dir) / str(name)
        if not target.is_file():
            return f"{name} is missing"
        if file_digest(target) != digest:
            return f"{name} changed since it was written"
    return ""
