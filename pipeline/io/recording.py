"""Rerun recordings (.rrd) with a default blueprint, written atomically."""

from __future__ import annotations

import contextlib
import json
import os
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import rerun as rr

from ..signals import Terminated
from .atomic import TMP_PREFIX
from .failures import WriteFailed, write_failed


@contextlib.contextmanager
def recording(path: str | Path, app_id: str, recording_id: str, blueprint,
              provenance: dict | None = None) -> Iterator[rr.RecordingStream]:
    """A RecordingStream saving to a temporary .rrd next to ``path``; on success the stream is
    flushed and closed (footer written) and the file renamed into place. ``provenance`` (resolved
    config, hash, versions) goes in the recording's properties as 'provenance'."""
    path = Path(path)
    tmp = path.with_name(f"{TMP_PREFIX}{path.name}.{os.getpid()}")
    rec = rr.RecordingStream(app_id, recording_id=recording_id)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        rec.save(tmp, default_blueprint=blueprint)
        if provenance:
            rec.send_property("provenance", rr.AnyValues(**{k: json.dumps(v) if not isinstance(v, str) else v
                                                            for k, v in provenance.items()}))
        yield rec
        rec.flush()
        rec.disconnect()
        os.replace(tmp, path)
    except (OSError, RuntimeError) as err:  # Rerun's sink raises RuntimeError, the cause often not in it
        if isinstance(err, (WriteFailed, Terminated)):
            raise
        with contextlib.suppress(Exception):
            rec.disconnect()
        tmp.unlink(missing_ok=True)  # first: a full disk gets back the room for the status
        raise write_failed(path, err) from err
    finally:
        with contextlib.suppress(Exception):
            rec.disconnect()
        if tmp.exists():
            tmp.unlink()


def send_series(rec: rr.RecordingStream, entity: str, timeline: str, index: np.ndarray,
                values: np.ndarray, *, sequence: bool = False) -> None:
    """Log a scalar series (len(index),) or a bundle (len(index), k) in one call.

    ``sequence=True`` uses an integer sequence timeline (e.g. speed in rpm), otherwise a
    duration timeline in seconds."""
    values = np.asarray(values, dtype=float)
    if sequence:
        col = rr.TimeColumn(timeline, sequence=np.asarray(index).astype(np.int64))
    else:
        col = rr.TimeColumn(timeline, duration=np.asarray(index, dtype=float))
    rec.send_columns(entity, indexes=[col], columns=rr.Scalars.columns(scalars=values))
