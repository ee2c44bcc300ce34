"""Atomic file writes: write to a temporary file in the same directory, then rename.

A reader therefore sees a complete file or none; a killed writer leaves only a ``.tmp-*``
file, which no reader of tiprub trusts."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from .failures import WriteFailed, write_failed

TMP_PREFIX = ".tmp-"


def umask() -> int:
    """The process umask: read from /proc on Linux; elsewhere set and restored, which leaves a brief
    window in which files that other threads create get no mask."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; on success fsync, give it the permissions of a
    normally created file (0666 minus the umask) and rename it into place."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=TMP_PREFIX + path.name + ".", dir=path.parent)
    except OSError as err:
        raise write_failed(path, err) from err
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        with open(tmp_path, "rb+") as fh:
            os.fsync(fh.fileno())
        os.chmod(tmp_path, 0o666 & ~umask())  # mkstemp makes 0600; results are ordinary files
        os.replace(tmp_path, path)
    except OSError as err:  # no space, no permission: the status says which (pipeline.io.failures)
        tmp_path.unlink(missing_ok=True)  # first: a full disk gets back the room for the status
        if isinstance(err, WriteFailed):
            raise
        raise write_failed(path, err) from err
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)
    return Path(path)
