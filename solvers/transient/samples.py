"""A stored sample inside a step: the cubic Hermite interpolant of a step (the dense output of the
error-controlled pairs, ``adaptive``, and of the central-difference rule's long steps, ``loop``), and the
sample's row (the state, its tips' diagnostics and bearing loads), so that what is stored never sets
the steps."""

from __future__ import annotations

from numba import njit

from .events import record_row, sample_bearing_loads
from .rhs import tip_state


@njit(cache=True, inline='always')
def hermite(y0, f0, y1, f1, h, theta, out):
    """The cubic Hermite interpolant of a step of h [s] from (y0, f0 = y0') to (y1, f1 = y1') at the
    fraction ``theta`` of it into ``out`` (third order: the dense output of RK4 and its embedded pair, and
    of the central-difference rule, whose step is second order)."""
    t2, t3 = theta * theta, theta * theta * theta
    a0, b0 = 2.0 * t3 - 3.0 * t2 + 1.0, h * (t3 - 2.0 * t2 + theta)
    a1, b1 = 3.0 * t2 - 2.0 * t3, h * (t3 - t2)
    for i in range(y0.shape[0]):
        out[i] = a0 * y0[i] + b0 * f0[i] + a1 * y1[i] + b1 * f1[i]


@njit(cache=True, inline='always')
def record_sample(t, y, kernel, state, rec, row):
    """Store the state y at t [s] with its tips' diagnostics (into ``state.tips``) and bearing loads at
    ``row``; the next row."""
    tip_state(y, kernel, state)
    if row < rec.time.shape[0]:
        sample_bearing_loads(y, kernel, state, rec.bearing_load[row])
    return record_row(t, y, state.tips, rec, row)
