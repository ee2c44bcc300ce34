"""The x-y pattern of every shaft term, written once.

Shaft coordinates are interleaved as the paper's f vector: (U_0, V_0, U_1, V_1, ...).
A scalar matrix A over the basis (one plane) becomes a matrix over both planes by a
Kronecker product with a 2x2 pattern, so no formula for v is ever written as a copy of u's.
"""

from __future__ import annotations

import numpy as np

#: Same term in the u and the v equation (mass, bending, symmetric damping).
BOTH = np.eye(2)
#: u equation gets +A on V, v equation gets -A on U (gyroscopic, circulatory, torque).
CROSS = np.array([[0.0, 1.0], [-1.0, 0.0]])


def both_planes(a: np.ndarray) -> np.ndarray:
    """kron(A, I2): A acting in the x and in the y plane alike."""
    return np.kron(a, BOTH)


def cross_planes(a: np.ndarray) -> np.ndarray:
    """kron(A, [[0, 1], [-1, 0]]): x equations see +A V, y equations see -A U."""
    return np.kron(a, CROSS)


def planar(a: np.ndarray, s: np.ndarray) -> np.ndarray:
    """kron(A, S) for a general 2x2 S in (x, y), e.g. a bearing stiffness or damping."""
    return np.kron(a, np.asarray(s, dtype=float).reshape(2, 2))
