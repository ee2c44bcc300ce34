"""The error control of an embedded Runge-Kutta pair (``rk.RK43``, ``rk.DP54``), compiled, shared by the
transient's loop (``transient.adaptive``) and the plain stepper ``rk.integrate_adaptive``: the local
error's norm, the next step from it, and the landing on a sample time (Hairer, Norsett, Wanner, Solving
ODEs I, II.4)."""

from __future__ import annotations

import numpy as np
from numba import njit

#: the step's growth and shrink limits per step, and the controller's safety factor
GROW_MAX, SHRINK_MIN, SAFETY = 4.0, 0.2, 0.9


@njit(cache=True, inline='always')
def error_norm(y, new, stages, h, e, scale, tolerance):
    """The local error estimate h sum_s e_s k_s (``stages`` k, (s, len(y))), each component over its
    scale atol_i + tolerance max(|y_i|, |y_new_i|) (``scale`` the atol_i), root mean square (as scipy's
    solve_ivp): <= 1 the step is accepted; NaN when not finite."""
    total = 0.0
    for i in range(y.shape[0]):
        err = 0.0
        for s in range(e.shape[0]):
            if e[s] != 0.0:
                err += e[s] * stages[s, i]
        ratio = h * err / (scale[i] + tolerance * max(abs(y[i]), abs(new[i])))
        total += ratio * ratio
    return np.sqrt(total / y.shape[0])


@njit(cache=True, inline='always')
def next_step(h, err, exponent, rejected):
    """The step after one of h [s] with the error ratio ``err``: h (SAFETY / err)^exponent within
    [SHRINK_MIN, GROW_MAX] h (``exponent`` 1 / (embedded order + 1)), not grown right after a rejection;
    SHRINK_MIN h for a non-finite error."""
    if not np.isfinite(err):
        return SHRINK_MIN * h
    factor = GROW_MAX if err == 0.0 else SAFETY * err ** (-exponent)
    factor = min(GROW_MAX, max(SHRINK_MIN, factor))
    if rejected:
        factor = min(factor, 1.0)
    return h * factor


@njit(cache=True, inline='always')
def landing(h, remaining):
    """The step [s] towards a sample ``remaining`` [s] away, and whether it lands there: the whole rest
    when it is within h, half of it when within 2 h (no sliver of a step before the sample), else h."""
    if remaining <= h:
        return remaining, True
    if remaining < 2.0 * h:
        return 0.5 * remaining, False
    return h, False
