"""The integration loop: fixed explicit Runge-Kutta steps over a Butcher tableau (``solvers.rk``), each
followed by the post-step events (``events``). It knows the physics only through ``rhs``."""

from __future__ import annotations

import numpy as np
from numba import njit

from .events import (
    DIVERGED,
    RUNNING,
    add_event,
    bearing_checks,
    contact_events,
    disk_radius,
    record_row,
    stop_code,
    track_peaks,
    update_wear,
)
from .rhs import rhs, tip_state
from .structures import Counters


@njit(cache=True, inline='always')
def rk_step(t, y, h, tableau, kernel, state, stages, tmp):
    """One step of size h [s] from (t, y) in place; ``stages`` (s, len(y)) and ``tmp`` are work arrays."""
    a, b, c = tableau.a, tableau.b, tableau.c
    for s in range(b.shape[0]):
        tmp[:] = y
        for r in range(s):
            if a[s, r] != 0.0:
                tmp += h * a[s, r] * stages[r]
        rhs(t + c[s] * h, tmp, stages[s], kernel, state)
    for s in range(b.shape[0]):
        if b[s] != 0.0:
            y += h * b[s] * stages[s]


@njit(cache=True)
def integrate(y, start, nsteps, tableau, kernel, state, rec, guards):
    """Advance ``nsteps`` steps of ``guards.step`` [s] with ``tableau`` from the state y at ``start``
    (Counters: time, steps, and the rows and events recorded so far), taking every step into the run's
    extremes (``rec.peaks``) and recording every ``guards.decimate``-th and the run's last step into
    ``rec``; stops early, recording that step, when the run diverges or blows up numerically
    (``events.stop_code``). Returns the Counters where it ended."""
    h = guards.step
    stages = np.zeros((tableau.b.shape[0], y.shape[0]))
    tmp = np.zeros(y.shape[0])
    t, row, count = start.time, start.rows, start.events
    unb = kernel.unbalance
    removed = unb.removed_blade
    before = disk_radius(y, kernel)
    for step in range(nsteps):
        if removed >= 0 and t >= unb.loss_time and state.present[removed]:
            state.present[removed] = False
        rk_step(t, y, h, tableau, kernel, state, stages, tmp)
        t += h
        tip_state(y, kernel, state)  # the tips' diagnostics at the accepted state
        count = contact_events(t, state, rec.events, count, kernel.contact.euler_load)
        update_wear(kernel, state)
        done = start.steps + step + 1
        stop, radius = stop_code(y, kernel, guards, before)
        before = radius
        gone = stop != RUNNING
        record = done % guards.decimate == 0 or done == guards.steps or gone
        count = bearing_checks(t, y, kernel, state, guards, rec, row if record else -1, count)
        track_peaks(t, y, kernel, state, rec.peaks)
        if record:
            row = record_row(t, y, state.tips, rec, row)
        if gone:
            count = add_event(rec.events, count, t, DIVERGED, -1, radius)
            return Counters(t, step + 1, row, count, stop)
    return Counters(t, nsteps, row, count, RUNNING)
