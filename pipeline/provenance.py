"""What every table and recording carries: resolved config, its hash, versions, git commit."""

from __future__ import annotations

import hashlib
import json
import subprocess
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

LIBRARIES = ("numpy", "scipy", "pandas", "pyarrow", "hydra-core", "omegaconf", "rerun-sdk")


def config_yaml(cfg: DictConfig) -> str:
    """The resolved config (without Hydra's own node) as YAML."""
    return OmegaConf.to_yaml(cfg, resolve=True, sort_keys=True)


#: keys that steer how a job runs, not what it computes: left out of the config hash
RUN_KEYS = ("resume", "debug", "sweep_dir")


def config_hash(cfg: DictConfig) -> str:
    """SHA-256 of the resolved config (sorted keys, without the run-control keys ``RUN_KEYS``):
    equal physics and discretisation give equal hashes."""
    data = OmegaConf.to_container(cfg, resolve=True)
    for key in RUN_KEYS:
        data.pop(key, None)
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


@lru_cache(maxsize=1)
def git_commit() -> str:
    """Commit of the source tree, with '+dirty' if it has uncommitted changes; '' if unknown."""
    here = Path(__file__).resolve().parent
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True,
                             timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=5).stdout.strip()
        return sha + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return ""


@lru_cache(maxsize=1)
def source_hash() -> str:
    """SHA-256 of tiprub's own source (every .py file of solvers/ and pipeline/, by relative path):
    changes with any edit, committed or not."""
    root = Path(__file__).resolve().parents[1]
    h = hashlib.sha256()
    for path in sorted(p for pkg in ("solvers", "pipeline") for p in (root / pkg).rglob("*.py")):
        h.update(str(path.relative_to(root)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def provenance(cfg: DictConfig) -> dict[str, Any]:
    """Metadata for a table or recording of this job."""
    return {
        "config": config_yaml(cfg),
        "config_hash": config_hash(cfg),
        "version": _version("tiprub"),
        "git_commit": git_commit(),
        "libraries": {name: _version(name) for name in LIBRARIES},
    }
