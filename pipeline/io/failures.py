"""Why a write failed, in words a user can act on (no space, no permission), for the job's status.

A writer's own message often hides the cause: Rerun's file sink reports "File-writer thread shut down
prematurely" when the disk fills under it (the errno only in its Rust log). So the directory is
examined as well: its free space, whether it can be written, and a small probe write whose errno,
if it fails, is the cause."""

from __future__ import annotations

import errno
import os
import re
import shutil
import tempfile
from pathlib import Path

#: a probe write of this size [bytes] tells a full file system from other failures
PROBE_BYTES = 1 << 16

#: errnos with a cause the user can act on, in the words of the status
CAUSES = {errno.ENOSPC: "no space left on the device", errno.EDQUOT: "disk quota exceeded",
          errno.EACCES: "permission denied", errno.EPERM: "operation not permitted",
          errno.EROFS: "read-only file system"}


class WriteFailed(OSError):
    """A result file could not be written; the message names the file and the cause."""


def _errno_of(err: BaseException) -> int | None:
    """The errno of an OSError, or the 'os error N' that a library (Rerun) wrote into its message."""
    if isinstance(err, OSError) and err.errno:
        return err.errno
    found = re.search(r"os error (\d+)", str(err))
    return int(found.group(1)) if found else None


def _probe(directory: Path) -> int | None:
    """The errno of writing and syncing PROBE_BYTES in ``directory`` (None if that works)."""
    try:
        with tempfile.NamedTemporaryFile(dir=directory, prefix=".tmp-probe.") as fh:
            fh.write(b"\0" * PROBE_BYTES)
            fh.flush()
            os.fsync(fh.fileno())
    except OSError as err:
        return err.errno or errno.EIO
    return None


def cause_of(path: Path, err: BaseException) -> str:
    """Why writing ``path`` failed: the errno of ``err`` or of a probe write in its directory, with the
    free space where that matters; else the writer's own message."""
    directory = Path(path).parent
    code = _errno_of(err)
    if code not in CAUSES:
        code = _probe(directory) if directory.is_dir() else code
    if code in (errno.ENOSPC, errno.EDQUOT):
        try:
            free = shutil.disk_usage(directory).free
        except OSError:
            return f"{CAUSES[code]} ({directory})"
        return f"{CAUSES[code]} ({free / 1e6:.1f} MB free in {directory})"
    if code in CAUSES:
        return f"{CAUSES[code]} ({directory})"
    return " ".join(str(err).split()) or type(err).__name__


def write_failed(path: Path, err: BaseException) -> WriteFailed:
    """A WriteFailed naming ``path`` and the cause of ``err`` (raise it ``from err``)."""
    failed = WriteFailed(f"{Path(path).name} could not be written: {cause_of(path, err)}")
    failed.errno = _errno_of(err)
    return failed
