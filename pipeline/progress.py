"""Progress of a long stage: a tqdm bar on a terminal; elsewhere (CI, a sweep's log file, a pipe) a log
line at every quarter, so that logs stay readable and still show that the work moves."""

from __future__ import annotations

import logging
import os
import sys
import time

from tqdm import tqdm

log = logging.getLogger("tiprub")

#: the fractions at which a run without a terminal logs its progress
MILESTONES = (0.25, 0.5, 0.75)


def on_terminal() -> bool:
    """A bar is drawn: stderr is a terminal and not in CI, or TIPRUB_PROGRESS=bar asks for one anyway
    (TIPRUB_PROGRESS=log for the log lines)."""
    chosen = os.environ.get("TIPRUB_PROGRESS", "")
    if chosen in ("bar", "log"):
        return chosen == "bar"
    return sys.stderr.isatty() and os.environ.get("CI", "").lower() not in ("1", "true")


class Progress:
    """Progress of ``total`` units (``unit``: what they are, e.g. 's simulated'), named ``name``."""

    def __init__(self, name: str, total: float, unit: str, enabled: bool = True, fmt: str = "{:.3g}") -> None:
        self.name, self.total, self.unit, self.fmt = name, float(total), unit, fmt
        self.enabled, self.start, self.next = enabled, time.perf_counter(), 0
        self.bar, self.parts = None, 0
        if enabled and on_terminal():
            self.bar = tqdm(total=self.total, desc=name, bar_format="{l_bar}{bar}| {n:.3g}/{total:.3g} " + unit
                            + " [{elapsed}<{remaining}{postfix}]")

    def update(self, done: float, what: str = "") -> None:
        """``done`` units of ``total`` are done (``what``: the part now running, for the bar)."""
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.n = min(done, self.total)
            if what:
                self.bar.set_postfix_str(what, refresh=False)
            self.bar.refresh()
            return
        if self.next < len(MILESTONES) and done >= MILESTONES[self.next] * self.total:  # a milestone passed: one line
            log.info("%s: %s/%s %s (%d %%), %.1f s elapsed%s", self.name, self.fmt.format(done),
                     self.fmt.format(self.total), self.unit, round(100 * done / self.total),
                     time.perf_counter() - self.start, f", {what}" if what else "")
        while self.next < len(MILESTONES) and done >= MILESTONES[self.next] * self.total:
            self.next += 1

    def advance(self, what: str) -> None:
        """The next part, ``what``, starts (progress in parts: the ones before it are done)."""
        self.update(self.parts, what)
        self.parts += 1

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
