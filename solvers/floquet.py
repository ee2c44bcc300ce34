"""Floquet analysis of a linear periodic system x' = A(t) x: monodromy matrix and multipliers."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.integrate import solve_ivp


def monodromy(system: Callable[[float], np.ndarray], period: float, size: int, rtol: float = 1e-11,
              atol: float = 1e-13) -> np.ndarray:
    """The monodromy matrix Phi(T) of Phi' = A(t) Phi, Phi(0) = I, by DOP853 on the flattened matrix ODE.

    Args:
        system: A(t), the state matrix of the periodic system at time t [s].
        period: the period T [s].
        size: the order of A.
        rtol, atol: the integrator's tolerances.

    Returns:
        (size, size) Phi(T)."""

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return (system(t) @ y.reshape(size, size)).ravel()

    sol = solve_ivp(rhs, (0.0, period), np.eye(size).ravel(), method="DOP853", rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"monodromy integration failed: {sol.message}")
    return sol.y[:, -1].reshape(size, size)


def multipliers(system: Callable[[float], np.ndarray], period: float, size: int, **kw) -> np.ndarray:
    """The Floquet multipliers of x' = A(t) x (eigenvalues of the monodromy matrix); |mu| > 1 means
    unstable.

    Args:
        system: A(t) [1/s] at time t [s].
        period: the period T [s].
        size: the order of A.
        kw: the tolerances of ``monodromy``.

    Returns:
        (size,) complex multipliers."""
    return np.linalg.eigvals(monodromy(system, period, size, **kw))
