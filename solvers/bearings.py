"""Bearings at discrete stations z_i (Eqs. 16-18), through the delta functions of Eqs. (20)-(21)."""

from __future__ import annotations

import numpy as np

from . import xy
from .bases import ShaftBasis
from .params import Bearing


def bearing_stiffness(basis: ShaftBasis, bearings: tuple[Bearing, ...]) -> np.ndarray:
    """sum_i kron(W(z_i) W(z_i)^T, S_i) + B_i W'(z_i) W'(z_i)^T [N/m], both planes.

    From U = 1/2 [u v] S_i [u v]^T + 1/2 (B_xx u_z^2 + B_yy v_z^2) at z_i: the long-bearing
    moment stiffness acts on the slope (the paper's B u_zz in Eq. 17 is a misprint)."""
    n = basis.size
    k = np.zeros((2 * n, 2 * n))
    for b in bearings:
        w = basis.evaluate(b.position, 0)[:, 0]
        w1 = basis.evaluate(b.position, 1)[:, 0]
        k += xy.planar(np.outer(w, w), b.stiffness)
        k += xy.planar(np.outer(w1, w1), np.diag(b.moment_stiffness))
    return k


def bearing_damping(basis: ShaftBasis, bearings: tuple[Bearing, ...]) -> np.ndarray:
    """sum_i kron(W(z_i) W(z_i)^T, D_i) [N s/m], both planes (any 2x2 D_i)."""
    n = basis.size
    c = np.zeros((2 * n, 2 * n))
    for b in bearings:
        w = basis.evaluate(b.position, 0)[:, 0]
        c += xy.planar(np.outer(w, w), b.damping)
    return c


def station_operator(basis: ShaftBasis, z: float) -> np.ndarray:
    """(2, 2n) matrix mapping shaft coordinates to (u(z), v(z)) [m]."""
    return np.kron(basis.evaluate(z, 0)[:, 0][None, :], np.eye(2))

