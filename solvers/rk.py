"""Explicit Runge-Kutta methods as data: Butcher tableaux, the integrator settings of a run, and a plain
fixed-step stepper over a tableau (Python, for small systems, tests and references). The rotor's
compiled integrator (``solvers.transient``) takes the same tableaux."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .rules import Choice, Number, check, param


@dataclass(frozen=True)
class Tableau:
    """Explicit Runge-Kutta method: nodes c, coefficients A (strictly lower triangular), weights b, and
    its order."""

    name: str
    order: int
    c: np.ndarray
    a: np.ndarray
    b: np.ndarray

    @property
    def stages(self) -> int:
        return self.b.size

    def arrays(self) -> TableauArrays:
        """The tableau as the compiled integrator takes it."""
        return TableauArrays(a=np.ascontiguousarray(self.a, dtype=float), b=np.ascontiguousarray(self.b, dtype=float),
                             c=np.ascontiguousarray(self.c, dtype=float))


class TableauArrays(NamedTuple):
    """A, b, c of a tableau for numba."""

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray


RK4 = Tableau("rk4", 4, np.array([0.0, 0.5, 0.5, 1.0]),
              np.array([[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1.0, 0]], dtype=float),
              np.array([1, 2, 2, 1], dtype=float) / 6.0)

#: Butcher's 7-stage sixth-order method (J.C. Butcher, J. Austral. Math. Soc. 4, 1964), the paper's choice.
RK6 = Tableau("rk6", 6, np.array([0.0, 1 / 3, 2 / 3, 1 / 3, 0.5, 0.5, 1.0]),
              np.array([[0, 0, 0, 0, 0, 0, 0],
                        [1 / 3, 0, 0, 0, 0, 0, 0],
                        [0, 2 / 3, 0, 0, 0, 0, 0],
                        [1 / 12, 1 / 3, -1 / 12, 0, 0, 0, 0],
                        [-1 / 16, 9 / 8, -3 / 16, -3 / 8, 0, 0, 0],
                        [0, 9 / 8, -3 / 8, -3 / 4, 1 / 2, 0, 0],
                        [9 / 44, -9 / 11, 63 / 44, 18 / 11, 0, -16 / 11, 0]], dtype=float),
              np.array([11 / 120, 0, 27 / 40, 27 / 40, -4 / 15, -4 / 15, 11 / 120]))

TABLEAUX = {"rk4": RK4, "rk6": RK6}


@dataclass(frozen=True)
class Integrator:
    """The integrator of a run (conf/integrator/*.yaml): ``method`` (a name of ``TABLEAUX``) with a fixed
    ``step`` [s] (step-size study: benchmarks/step_study.py)."""

    method: str = param("rk4", Choice(tuple(TABLEAUX)))
    step: float = param(2.0e-5, Number("s", gt=0, le=1e-3))

    def __post_init__(self) -> None:
        check(self)

    @property
    def tableau(self) -> Tableau:
        return TABLEAUX[self.method]


def integrate(f: Callable[[float, np.ndarray], np.ndarray], y0: np.ndarray, step: float, steps: int,
              tableau: Tableau) -> tuple[np.ndarray, np.ndarray]:
    """y' = f(t, y) from y(0) = ``y0`` by ``steps`` fixed steps of ``step`` [s] with ``tableau``.

    Returns (times (steps + 1,) [s], states (steps + 1, n))."""
    y = np.array(y0, dtype=float)
    out = np.empty((steps + 1, y.size))
    out[0] = y
    k = np.zeros((tableau.stages, y.size))
    t = 0.0
    for i in range(steps):
        for s in range(tableau.stages):
            k[s] = f(t + tableau.c[s] * step, y + step * (tableau.a[s, :s] @ k[:s]))
        y = y + step * (tableau.b @ k)
        t += step
        out[i + 1] = y
    return np.arange(steps + 1) * step, out
