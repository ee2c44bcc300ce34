"""Multi-blade (Coleman) coordinates for N identical blades.

Blade j's coordinate X_j = sum_c B[j, c] p_c with the orthonormal real Fourier basis over the blade
angles theta_j = theta + 2 pi j/N: a collective column 1/sqrt(N), cyclic pairs sqrt(2/N) cos(k theta_j),
sqrt(2/N) sin(k theta_j) for nodal diameters k = 1..(N-1)//2, and a differential column
(-1)^j / sqrt(N) for even N. With N >= 3 identical blades on an isotropic rotor the transformed
equations are time-invariant: only the k = 1 pair couples to the shaft's lateral motion."""

from __future__ import annotations

import numpy as np

from .coupling import blade_angles


def harmonic_labels(count: int) -> list[str]:
    """Names of the multi-blade columns: '0', '1c', '1s', ..., 'd' (even N)."""
    out = ["0"]
    for k in range(1, (count - 1) // 2 + 1):
        out += [f"{k}c", f"{k}s"]
    if count % 2 == 0:
        out.append("d")
    return out


def coleman_matrix(count: int, theta: float, derivative: int = 0) -> np.ndarray:
    """(N, N) matrix B(theta) (or its 1st/2nd theta-derivative) of the transform X = B p."""
    th = blade_angles(count, theta)
    j = np.arange(1, count + 1)
    cols = [np.full(count, 1.0 / np.sqrt(count)) * (1.0 if derivative == 0 else 0.0)]
    a = np.sqrt(2.0 / count)
    for k in range(1, (count - 1) // 2 + 1):
        c, s = np.cos(k * th), np.sin(k * th)
        if derivative == 0:
            cols += [a * c, a * s]
        elif derivative == 1:
            cols += [-a * k * s, a * k * c]
        else:
            cols += [-a * k**2 * c, -a * k**2 * s]
    if count % 2 == 0:
        # (-1)^j is cos(pi j) = cos((N/2)(theta_j - theta)): a standing pattern in the rotor frame
        cols.append(((-1.0) ** j) / np.sqrt(count) * (1.0 if derivative == 0 else 0.0))
    return np.column_stack(cols)


def transform(shaft_size: int, per_blade: int, count: int, theta: float, derivative: int = 0) -> np.ndarray:
    """Full transform T = blkdiag(I_shaft, B(theta) kron I_n) (or its theta-derivative)."""
    b = np.kron(coleman_matrix(count, theta, derivative), np.eye(per_blade))
    n = shaft_size + b.shape[0]
    t = np.zeros((n, n))
    if derivative == 0:
        t[:shaft_size, :shaft_size] = np.eye(shaft_size)
    t[shaft_size:, shaft_size:] = b
    return t
