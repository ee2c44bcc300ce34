"""A plain fixed-step explicit Runge-Kutta stepper over a Butcher tableau (Python), for small
systems, tests and references; the rotor's compiled integrator uses the same tableaux."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .transient import Tableau


def integrate(f: Callable[[float, np.ndarray], np.ndarray], y0: np.ndarray, step: float, steps: int,
              tableau: Tableau) -> tuple[np.ndarray, np.ndarray]:
    """Times (steps + 1,) and states (steps + 1, n) of y' = f(t, y) from y(0) = y0."""
    y = np.array(y0, dtype=float)
    out = np.empty((steps + 1, y.size))
    out[0] = y
    k = np.zeros((tableau.b.size, y.size))
    t = 0.0
    for i in range(steps):
        for s in range(tableau.b.size):
            k[s] = f(t + tableau.c[s] * step, y + step * (tableau.a[s, :s] @ k[:s]))
        y = y + step * (tableau.b @ k)
        t += step
        out[i + 1] = y
    return np.arange(steps + 1) * step, out
