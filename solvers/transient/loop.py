"""The integration loops: fixed explicit Runge-Kutta steps over a Butcher tableau (``solvers.rk``), fixed
central-difference steps of the second-order equations (``rk.CentralDifference``), or error-controlled
steps of an embedded pair (``adaptive``), each accepted step followed by the post-step events
(``events``). They know the physics only through ``rhs``."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from .compiled import HOT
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
from .linalg import copy_into
from .rhs import rhs, tip_state
from .structures import Counters


class FixedStepper(NamedTuple):
    """A fixed-step run's method (``rk.TableauArrays``) and its work array ``stages`` (s + 1, len(y)): the
    s stages and the trial state (the loop allocates nothing, ``compiled.HOT``)."""

    tableau: object
    stages: np.ndarray


def fixed_stepper(tableau, size: int) -> FixedStepper:
    """The FixedStepper of ``tableau`` for a state of ``size`` components."""
    return FixedStepper(tableau, np.zeros((tableau.b.shape[0] + 1, size)))


@njit(cache=True, inline='always')
def rk_step(t, y, h, tableau, kernel, state, stages, tmp):
    """One step of size h [s] from (t, y) in place; ``stages`` (s, len(y)) and ``tmp`` are work arrays."""
    a, b, c = tableau.a, tableau.b, tableau.c
    for s in range(b.shape[0]):
        combine(y, h, a[s], stages, s, tmp)
        rhs(t + c[s] * h, tmp, stages[s], kernel, state)
    combine(y, h, b, stages, b.shape[0], tmp)
    copy_into(y, tmp)


@njit(cache=True, inline='always')
def combine(y, h, weights, stages, count, out):
    """out = y + h sum_r weights[r] stages[r] over the first ``count`` stages (no temporaries; the stages of
    zero weight skipped outside the element loop, which then vectorises; the same sums in the same order)."""
    size = y.shape[0]
    for i in range(size):
        out[i] = 0.0
    for r in range(count):
        w = weights[r]
        if w != 0.0:
            row = stages[r]
            for i in range(size):
                out[i] += w * row[i]
    for i in range(size):
        out[i] = y[i] + h * out[i]


@njit(cache=True, inline='always')
def drop_lost_blade(t, kernel, state):
    """Remove the blade of ``Unbalances.removed_blade`` once t [s] reaches the loss; whether it went now."""
    unb = kernel.unbalance
    removed = unb.removed_blade
    if removed >= 0 and t >= unb.loss_time and state.present[removed]:
        state.present[removed] = False
        return True
    return False


@njit(cache=True, inline='always')
def after_step(y, kernel, state, rec, guards, at, before, due):
    """What follows an accepted step to (at.time, y), the tips' diagnostics there in ``state.tips``:
    contact events, wear, divergence, bearing loads and failures, the extremes, and the sample when
    ``due`` (or when the run stops). ``at`` holds the steps done (this one included), the rows and events
    so far; ``before`` the disk-centre radius before the step [m]. Returns the new Counters (status
    RUNNING or ``events.stop_code``'s) and the radius after the step [m]."""
    t = at.time
    count = contact_events(t, state, rec.events, at.events, kernel.contact.euler_load)
    update_wear(kernel, state)
    stop, radius = stop_code(y, kernel, guards, before)
    gone = stop != RUNNING
    record = due or gone
    row = at.rows
    count = bearing_checks(t, y, kernel, state, guards, rec, row if record else -1, count)
    track_peaks(t, y, kernel, state, rec.peaks)
    if record:
        row = record_row(t, y, state.tips, rec, row)
    if gone:
        count = add_event(rec.events, count, t, DIVERGED, -1, radius)
    return Counters(t, at.steps, row, count, stop), radius


@njit(cache=True, inline='always')
def close_fixed_step(y, at, done, kernel, state, rec, guards, before):
    """What follows a fixed step of ``guards.step`` from ``at.time`` to the state y, the run's ``done``-th: the
    tips' diagnostics at the accepted state (its own rates), then ``after_step``, the sample when due
    (every ``guards.decimate``-th step and the run's last). Returns ``after_step``'s Counters and radius."""
    tip_state(y, kernel, state)
    due = done % guards.decimate == 0 or done == guards.steps
    return after_step(y, kernel, state, rec, guards, Counters(at.time + guards.step, done, at.rows, at.events,
                                                              RUNNING), before, due)


@njit(**HOT)
def integrate(y, start, nsteps, stepper, kernel, state, rec, guards):
    """Advance ``nsteps`` steps of ``guards.step`` [s] with ``stepper`` (``FixedStepper``) from the state y at ``start``
    (Counters: time, steps, and the rows and events recorded so far), taking every step into the run's
    extremes (``rec.peaks``) and recording every ``guards.decimate``-th and the run's last step into
    ``rec``; stops early, recording that step, when the run diverges or blows up numerically
    (``events.stop_code``). Returns the Counters where it ended (its steps: this call's)."""
    h, tableau, work = guards.step, stepper.tableau, stepper.stages
    s = tableau.b.shape[0]
    stages, tmp = work[:s], work[s]
    at = start
    before = disk_radius(y, kernel)
    for step in range(nsteps):
        drop_lost_blade(at.time, kernel, state)
        rk_step(at.time, y, h, tableau, kernel, state, stages, tmp)
        at, before = close_fixed_step(y, at, start.steps + step + 1, kernel, state, rec, guards, before)
        if at.status != RUNNING:
            return Counters(at.time, step + 1, at.rows, at.events, at.status)
    return Counters(at.time, nsteps, at.rows, at.events, RUNNING)


class CentralStepper(NamedTuple):
    """A central-difference run's work arrays: ``rate`` (2, len(y)), dy/dt at the current state (the next
    step's accelerations; carried from one kernel call to the next) and the half-step rates, and
    ``started`` (1,): whether ``rate`` holds the current state's yet."""

    rate: np.ndarray
    started: np.ndarray


def central_stepper(size: int) -> CentralStepper:
    """The CentralStepper of a state of ``size`` components."""
    return CentralStepper(np.zeros((2, size)), np.zeros(1, dtype=np.int64))


@njit(cache=True, inline='always')
def central_step(t, y, h, kernel, state, rate, half):
    """One central-difference step of h [s] from (t, y) in place (``rk.CentralDifference``), y = (q, q', theta,
    Omega) with the positions (q, theta) and rates (q', Omega): ``rate`` holds dy/dt at (t, y) on entry (its
    accelerations q'', Omega') and at the new state, with the predicted rates, on return; one evaluation."""
    n = (y.shape[0] - 2) // 2
    for i in range(n + 1):
        p, r = (i, n + i) if i < n else (2 * n, 2 * n + 1)
        half[r] = y[r] + 0.5 * h * rate[r]
        y[p] += h * half[r]
        y[r] = half[r] + 0.5 * h * rate[r]  # the rates the forces see: v_0 + h a_0
    rhs(t + h, y, rate, kernel, state)
    for i in range(n + 1):
        r = n + i if i < n else 2 * n + 1
        y[r] = half[r] + 0.5 * h * rate[r]


@njit(**HOT)
def integrate_central(y, start, nsteps, stepper, kernel, state, rec, guards):
    """``integrate`` by central-difference steps (``CentralStepper``): the same events, extremes, samples and
    stops after each step; one evaluation a step (and one at the run's start, or when a blade is lost)."""
    h = guards.step
    rate, half = stepper.rate[0], stepper.rate[1]
    at = start
    before = disk_radius(y, kernel)
    for step in range(nsteps):
        if drop_lost_blade(at.time, kernel, state) or stepper.started[0] == 0:
            rhs(at.time, y, rate, kernel, state)
            stepper.started[0] = 1
        central_step(at.time, y, h, kernel, state, rate, half)
        at, before = close_fixed_step(y, at, start.steps + step + 1, kernel, state, rec, guards, before)
        if at.status != RUNNING:
            return Counters(at.time, step + 1, at.rows, at.events, at.status)
    return Counters(at.time, nsteps, at.rows, at.events, RUNNING)
