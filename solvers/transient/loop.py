"""The integration loops: fixed explicit Runge-Kutta steps over a Butcher tableau (``solvers.rk``), fixed
central-difference steps of the second-order equations (``rk.CentralDifference``; with exact blades a long
step of several while no tip can reach the case), or error-controlled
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
    sample_bearing_loads,
    stop_code,
    track_peaks,
    update_wear,
)
from .linalg import copy_into
from .rhs import rhs, tip_state
from .samples import hermite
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
    return after_step(y, kernel, state, rec, guards, Counters(at.time + guards.step, done, at.rows, at.events,
                                                              RUNNING), before, sample_due(done, guards))


@njit(cache=True, inline='always')
def sample_due(done, guards):
    """Whether the run's ``done``-th step is stored: every ``guards.decimate``-th and the run's last."""
    return done % guards.decimate == 0 or done == guards.steps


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
    """A central-difference run's work arrays and its long step: ``rate`` (2, len(y)), dy/dt at the current
    state (the next step's accelerations; carried from one kernel call to the next) and the half-step
    rates; ``saved`` (5, len(y)): a long step's start (the state, its dy/dt; to take it again short) and
    its interpolation's rates at both ends and a sample's state; ``started`` (1,): whether ``rate`` holds
    the current state's yet; ``clock`` (2,): the last time a tip touched the case [s] (-inf: never) and
    the evaluations so far. A long step is ``stride`` steps (1: none), taken while no tip can reach the
    case within it and none has touched it for ``quiet`` [s] (``long_step_due``)."""

    rate: np.ndarray
    saved: np.ndarray
    started: np.ndarray
    clock: np.ndarray
    stride: int
    quiet: float


#: ``CentralStepper.clock``: the last time a tip touched the case, the evaluations so far
TOUCHED, EVALUATIONS = 0, 1


def central_stepper(size: int, stride: int = 1, quiet: float = 0.0) -> CentralStepper:
    """The CentralStepper of a state of ``size`` components, long steps of ``stride`` steps ``quiet`` [s]
    after the last contact."""
    return CentralStepper(np.zeros((2, size)), np.zeros((5, size)), np.zeros(1, dtype=np.int64),
                          np.array([-np.inf, 0.0]), int(stride), float(quiet))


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


@njit(cache=True, inline='always')
def far_from_case(kernel, state, span):
    """Whether no present tip touches the case or its lining (``state.tips``) and none reaches the case
    within ``span`` [s] at its radial rate (``Scratch.reach``, ``reach_rate``, of the last evaluation)."""
    s, clearance = kernel.scratch, kernel.contact.clearance
    for j in range(state.present.shape[0]):
        if state.present[j]:
            if state.tips.force[j] > 0.0 or s.reach[j] + max(s.reach_rate[j], 0.0) * span >= clearance:
                return False
    return True


@njit(cache=True, inline='always')
def long_step_due(at, stepper, kernel, state, guards):
    """Whether the step from ``at`` (``at.steps`` of the run behind it) is a long one: a stride of steps that
    stays within the run, ``stepper.quiet`` [s] after the last contact, ``far_from_case``."""
    stride = stepper.stride
    return (stride > 1 and at.steps + stride <= guards.steps and at.time - stepper.clock[TOUCHED] >= stepper.quiet
            and far_from_case(kernel, state, stride * guards.step))


@njit(cache=True, inline='always')
def rates_of(y, rate, out):
    """dy/dt of a central-difference state into ``out``: its own rates for the positions (q', Omega), the
    accelerations of ``rate`` for the rates."""
    n = (y.shape[0] - 2) // 2
    for i in range(n + 1):
        p, r = (i, n + i) if i < n else (2 * n, 2 * n + 1)
        out[p], out[r] = y[r], rate[r]


@njit(cache=True, inline='always')
def tips_through_step(y, at, units, stepper, kernel, state, rec, guards):
    """The tips' diagnostics along a central-difference step of ``units`` steps from ``at`` (a long step's
    start and its dy/dt in ``stepper.saved``) to y (dy/dt in ``stepper.rate[0]``): at each sample strictly
    inside it (every ``guards.decimate``-th step of the run), stored with the state there, the step's cubic
    Hermite interpolant (``samples.hermite``), and at y, where they stay (one call site of the inlined
    ``tip_state`` for both). Returns the next row."""
    saved, h = stepper.saved, guards.step
    if units > 1:
        rates_of(saved[0], saved[1], saved[2])
        rates_of(y, stepper.rate[0], saved[3])
    row = at.rows
    for k in range(1, units + 1):
        point = y
        if k < units:
            if (at.steps + k) % guards.decimate != 0:
                continue
            hermite(saved[0], saved[2], y, saved[3], units * h, k / units, saved[4])
            point = saved[4]
        tip_state(point, kernel, state)
        if k < units:
            if row < rec.time.shape[0]:
                sample_bearing_loads(point, kernel, state, rec.bearing_load[row])
            row = record_row(at.time + k * h, point, state.tips, rec, row)
    return row


@njit(cache=True, inline='always')
def take_central_step(at, units, y, kernel, state, stepper, guards):
    """The step of ``units`` steps of ``guards.step`` from ``at`` (0: an evaluation at the state, the run's
    start or a lost blade's), taken again as one step when a long one ends near the case
    (``far_from_case``; its start restored from ``stepper.saved``); the steps it made. One call site of
    the rule's step (and of the inlined right-hand side)."""
    h, rate, half, saved = guards.step, stepper.rate[0], stepper.rate[1], stepper.saved
    if units > 1:
        copy_into(saved[0], y)
        copy_into(saved[1], rate)
    while True:
        central_step(at.time, y, units * h, kernel, state, rate, half)
        stepper.clock[EVALUATIONS] += 1.0
        if units <= 1 or far_from_case(kernel, state, units * h):
            return units
        copy_into(y, saved[0])
        copy_into(rate, saved[1])
        units = 1


@njit(**HOT)
def integrate_central(y, start, nsteps, stepper, kernel, state, rec, guards):
    """``integrate`` by central-difference steps (``CentralStepper``): the same events, extremes, samples and
    stops after each step; one evaluation a step (and one at the run's start, or when a blade is lost).
    Off the case the steps may be long (``long_step_due``, ``take_central_step``), the samples inside
    them interpolated (``tips_through_step``): the steps do not depend on the samples. The call ends at
    its ``nsteps``-th step or just beyond it (a long step over it). Returns the Counters where it ended
    (its steps: this call's)."""
    at = start
    before = disk_radius(y, kernel)
    taken = 0
    while taken < nsteps:
        if drop_lost_blade(at.time, kernel, state) or stepper.started[0] == 0:
            units = 0  # dy/dt at the state first
        elif long_step_due(at, stepper, kernel, state, guards):
            units = stepper.stride
        else:
            units = 1
        units = take_central_step(at, units, y, kernel, state, stepper, guards)
        if units == 0:
            stepper.started[0] = 1
            continue
        rows = tips_through_step(y, at, units, stepper, kernel, state, rec, guards)
        done = at.steps + units
        at, before = after_step(y, kernel, state, rec, guards, Counters(at.time + units * guards.step, done, rows,
                                                                        at.events, RUNNING), before,
                                sample_due(done, guards))
        taken += units
        if not far_from_case(kernel, state, 0.0):  # a tip on the case or its lining
            stepper.clock[TOUCHED] = at.time
        if at.status != RUNNING:
            return Counters(at.time, taken, at.rows, at.events, at.status)
    return Counters(at.time, taken, at.rows, at.events, RUNNING)
