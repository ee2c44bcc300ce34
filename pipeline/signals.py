"""SIGTERM and SIGINT as a clean stop: the job writes what it has and a status row naming the signal.

Python runs a signal handler at the next bytecode of the main thread, wherever that is. Inside the
compiled transient that is in the middle of numba's boxing of a result (a named tuple built by calling
Python), and an exception raised there crashes the process (a segmentation fault, nothing written). So
while the transient runs (``deferred``) the handler only notes the signal, and the run's progress
callback raises it between kernel calls (``raise_pending``); elsewhere it raises at once."""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager

#: the signals that stop a job cleanly
STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT)


class Terminated(RuntimeError):
    """The job received SIGTERM (e.g. a cluster pre-empting the node) or SIGINT (Ctrl-C)."""


_STATE = {"deferred": 0, "pending": ""}


def on_stop_signal(signum, frame) -> None:
    """The handler of STOP_SIGNALS: raise Terminated naming the signal, or note it while ``deferred``."""
    name = signal.Signals(signum).name
    if _STATE["deferred"]:
        _STATE["pending"] = _STATE["pending"] or name
        return
    raise Terminated(f"terminated by {name}")


def install() -> None:
    """Stop cleanly on STOP_SIGNALS (main thread only; a SIGINT that the parent ignores stays ignored, as
    for a job started in the background of a non-interactive shell)."""
    for sig in STOP_SIGNALS:
        if sig == signal.SIGINT and signal.getsignal(sig) is signal.SIG_IGN:
            continue
        signal.signal(sig, on_stop_signal)


def raise_pending() -> None:
    """Raise Terminated if a stop signal came while deferred (call where an exception is safe)."""
    name, _STATE["pending"] = _STATE["pending"], ""
    if name:
        raise Terminated(f"terminated by {name}")


@contextmanager
def deferred() -> Iterator[None]:
    """Within the block stop signals are noted, not raised (``raise_pending`` raises them); one still
    pending at its end waits for the next ``raise_pending`` (e.g. after a finished run's outputs are
    written, so that a signal in its last kernel call loses nothing)."""
    _STATE["deferred"] += 1
    try:
        yield
    finally:
        _STATE["deferred"] -= 1
