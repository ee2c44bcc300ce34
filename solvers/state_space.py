"""The first-order form of M f'' + C f' + K f = 0, built in one place (Eq. 43)."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla


def state_matrix(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """A of the first-order form x' = A x, x = (f, f'), of M f'' + C f' + K f = 0 (Eq. 43):
    A = [[0, I], [-M^-1 K, -M^-1 C]], real or complex, with one LU factorisation of M.

    Args:
        mass: M.
        damping: C.
        stiffness: K.

    Returns:
        (2n, 2n) A [1/s]."""
    n = mass.shape[0]
    lu = sla.lu_factor(mass)
    dtype = np.result_type(mass, damping, stiffness, float)
    a = np.zeros((2 * n, 2 * n), dtype=dtype)
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -sla.lu_solve(lu, stiffness)
    a[n:, n:] = -sla.lu_solve(lu, damping)
    return a
