"""Error-controlled steps of an embedded Runge-Kutta pair (``rk.RK43``, ``rk.DP54``; first-same-as-last)
for the transient: each step's local error, estimated by the pair, is kept within the tolerance by
rejecting the step and retrying a shorter one; the step never exceeds the ceiling (the method's
stability on the rotor's fastest mode, ``stepping``) nor, while a tip touches the case, the contact's
resolution; while a tip touches, the contact loads' extremes also take each step's midpoint (its dense
output, ``refine_loads``); the samples are its dense output (the steps do not depend on them) and the last step lands
on the run's end. Accepted steps go through the same post-step events as the fixed-step loop
(``loop.after_step``)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..embedded import error_norm, landing, next_step
from .compiled import FAST, HOT
from .events import RUNNING, UNSTABLE, disk_radius, track_loads
from .linalg import copy_into
from .loop import after_step, combine, drop_lost_blade
from .rhs import rhs, tip_state
from .samples import hermite, record_sample
from .structures import Counters

#: a step below this share of the ceiling ends the run as numerically unstable
MIN_STEP_SHARE = 1e-7
#: carry: [next step's proposal [s], whether stage 0 holds f(t, y) (1/0), the next sample's index]
PROPOSAL, FIRST_STAGE, NEXT_SAMPLE = 0, 1, 2
#: stats: accepted steps, rejected steps, right-hand-side evaluations
ACCEPTED, REJECTED, EVALUATIONS = 0, 1, 2


class Control(NamedTuple):
    """The error control of a run: ``tolerance`` (relative) and ``scale`` (2n + 2,), each state
    component's absolute tolerance (m, m/s, rad, rad/s); the step's ceiling ``max_step`` [s], its ceiling
    while a tip touches the case ``contact_step`` [s], and the floor below which the run fails
    ``min_step`` [s]; samples every ``sample_interval`` [s]; the run's ``end`` [s], which the last step
    lands on; ``exponent`` 1 / (embedded order + 1); and the loop's memory between calls (``carry``,
    ``stats``; see PROPOSAL, ACCEPTED)."""

    tolerance: float
    scale: np.ndarray
    max_step: float
    contact_step: float
    min_step: float
    sample_interval: float
    end: float
    exponent: float
    carry: np.ndarray
    stats: np.ndarray


class Stepper(NamedTuple):
    """An error-controlled run's pair (``rk.TableauArrays``), its ``Control`` and its work array
    ``stages`` (s + 2, len(y)): the s stages, the trial state, a sample's interpolated state."""

    tableau: object
    control: Control
    stages: np.ndarray


def new_control(tolerance: float, scale: np.ndarray, max_step: float, contact_step: float, sample_interval: float,
                end: float, embedded_order: int) -> Control:
    """A fresh Control, the first step proposed at the ceiling."""
    return Control(tolerance=float(tolerance), scale=np.ascontiguousarray(scale, dtype=float), max_step=float(max_step),
                   contact_step=float(min(contact_step, max_step)), min_step=MIN_STEP_SHARE * float(max_step),
                   sample_interval=float(sample_interval), end=float(end), exponent=1.0 / (embedded_order + 1),
                   carry=np.array([float(max_step), 0.0, 1.0]), stats=np.zeros(3, dtype=np.int64))


@njit(cache=True, inline='always')
def trial_step(t, y, h, first, kernel, state, stepper):
    """The pair's stages from ``first`` (0: stage 0 = f(t, y) too; 1: it is in stages[0] already) and its
    propagated solution into the trial row of ``stepper.stages``; the last stage is f(t + h, new)
    (first-same-as-last) and leaves the tips' diagnostics at the new state. The right-hand side has one
    call site (it is inlined)."""
    tableau, stages = stepper.tableau, stepper.stages
    a, b, c = tableau.a, tableau.b, tableau.c
    new = stages[b.shape[0]]
    for s in range(first, b.shape[0]):
        combine(y, h, a[s], stages, s, new)
        rhs(t + c[s] * h, new, stages[s], kernel, state)
    combine(y, h, b, stages, b.shape[0], new)


@njit(cache=True, inline='always')
def ceiling(state, control):
    """The largest step now [s]: the contact's resolution while a tip touches the case, else the ceiling."""
    for j in range(state.in_contact.shape[0]):
        if state.in_contact[j] > 0:
            return control.contact_step
    return control.max_step


@njit(cache=True, inline='always')
def touching(state):
    """Whether a tip touches the case at the end of the accepted step (its diagnostics) or touched at its
    start (the contact state of the step before)."""
    for j in range(state.in_contact.shape[0]):
        if state.in_contact[j] > 0 or state.tips.force[j] > 0.0:
            return True
    return False


@njit(cache=True, inline='always')
def refine_loads(t, h, y, stages, kernel, state, peaks):
    """The tips' loads at the midpoint of the accepted step from y (stages[0] = f(t, y)) to stages[s] (f
    there: stages[s - 1]), interpolated (``hermite``, into the work row stages[s + 1]), into the extremes
    (``events.track_loads``): an impact's peak between two steps of the ceiling is missed by a quarter as
    much. ``state.tips`` and the scratch are the step's end's again afterwards (the second pass; one
    call site of the inlined ``tip_state``)."""
    s = stages.shape[0] - 2
    mid = stages[s + 1]
    hermite(y, stages[0], stages[s], stages[s - 1], h, 0.5, mid)
    for end in range(2):
        tip_state(stages[s] if end else mid, kernel, state)
        if not end:
            track_loads(t + 0.5 * h, mid[mid.shape[0] - 1], state.tips, peaks)


@njit(cache=True, inline='always')
def record_samples(at, h, y, stages, kernel, state, rec, control):
    """Store every sample time in (at.time, at.time + h] of the accepted step from y (stages[0] =
    f(t, y)) to stages[s] (f there: stages[s - 1]), interpolated (``hermite``; stages[s + 1] the work
    row), from row ``at.rows``; the next row. ``state.tips`` holds the last sample's afterwards."""
    carry, s, t = control.carry, stages.shape[0] - 2, at.time
    row = at.rows
    while carry[NEXT_SAMPLE] * control.sample_interval <= t + h:
        when = carry[NEXT_SAMPLE] * control.sample_interval
        hermite(y, stages[0], stages[s], stages[s - 1], h, (when - t) / h, stages[s + 1])
        row = record_sample(when, stages[s + 1], kernel, state, rec, row)
        carry[NEXT_SAMPLE] += 1.0
    return row


@njit(**HOT, fastmath=FAST)
def integrate_adaptive(y, start, until, kernel, state, rec, guards, stepper):
    """Advance the state y from ``start`` (Counters) to the time ``until`` [s] or just beyond it (the
    run's end exactly) by error-controlled steps of the embedded pair of ``stepper`` (``Stepper``),
    storing the samples by dense output (``record_samples``: the steps do not
    depend on the samples) and stopping early as the fixed loop does (``loop.after_step``); a step driven
    below ``control.min_step`` stops the run as numerically unstable. Returns the Counters where it
    ended (its steps: this call's accepted ones)."""
    tableau, control, stages = stepper.tableau, stepper.control, stepper.stages
    carry, stats, s = control.carry, control.stats, tableau.b.shape[0]
    new = stages[s]
    at, accepted, rejected = start, 0, False
    before = disk_radius(y, kernel)
    while at.time < until:
        if drop_lost_blade(at.time, kernel, state):
            carry[FIRST_STAGE] = 0.0
        first = 1 if carry[FIRST_STAGE] == 1.0 else 0
        h, last = landing(min(carry[PROPOSAL], ceiling(state, control)), control.end - at.time)
        trial_step(at.time, y, h, first, kernel, state, stepper)
        stats[EVALUATIONS] += s - first
        carry[FIRST_STAGE] = 1.0
        err = error_norm(y, new, stages, h, tableau.e, control.scale, control.tolerance)
        if not err <= 1.0:
            stats[REJECTED] += 1
            carry[PROPOSAL] = next_step(h, err, control.exponent, True)
            rejected = True
            if carry[PROPOSAL] < control.min_step:
                return Counters(at.time, accepted, at.rows, at.events, UNSTABLE)
            continue
        if not last:
            carry[PROPOSAL] = next_step(h, err, control.exponent, rejected)
        rejected = False
        accepted += 1
        stats[ACCEPTED] += 1
        alive = state.alive.sum()
        t = control.end if last else at.time + h
        if touching(state):
            refine_loads(at.time, h, y, stages, kernel, state, rec.peaks)
        moved, before = after_step(new, kernel, state, rec, guards, Counters(t, start.steps + accepted, at.rows,
                                                                             at.events, RUNNING), before, False)
        if moved.status != RUNNING:
            copy_into(y, new)
            return Counters(t, accepted, moved.rows, moved.events, moved.status)
        if alive != state.alive.sum() or state.tips.cutting.sum() > 0.0:
            carry[FIRST_STAGE] = 0.0  # a bearing failed or the lining's wear moved: f(t, y) anew
        rows = record_samples(Counters(at.time, 0, moved.rows, 0, RUNNING), h, y, stages, kernel, state, rec, control)
        if last and rows > 0 and rec.time[min(rows, rec.time.shape[0]) - 1] != t:
            rows = record_sample(t, new, kernel, state, rec, rows)  # the run's end
        at = Counters(t, moved.steps, rows, moved.events, RUNNING)
        copy_into(y, new)
        copy_into(stages[0], stages[s - 1])  # first same as last
    return Counters(at.time, accepted, at.rows, at.events, RUNNING)
