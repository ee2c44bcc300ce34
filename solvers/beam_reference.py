"""Independent reference for the rotating blade: Chebyshev collocation of the beam-column

    EI eta'''' - (N(s) eta')' - kappa rho A Omega^2 eta = rho A omega^2 eta,
    N(s) = Omega^2 tau(s) - P  (centrifugal tension minus a compressive tip load P),

clamped at s = 0 (eta = eta' = 0), free at s = L (EI eta'' = 0, EI eta''' - N(L) eta' = 0).
kappa = cos^2(beta) adds spin softening (in-plane bending), kappa = 0 is flapwise.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.linalg as sla


class RotatingBeam(NamedTuple):
    """A uniform blade clamped at the root radius of a spinning disk: length L [m], root_radius r [m],
    ei EI [N m^2], rho_a rho A [kg/m]."""

    length: float
    root_radius: float
    ei: float
    rho_a: float

    @classmethod
    def of(cls, blades) -> RotatingBeam:
        """The beam of a ``params.Blades``."""
        return cls(blades.length, blades.root_radius, blades.bending_stiffness, blades.mass_per_length)


def chebyshev(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev points x_k = cos(pi k / n) on [-1, 1] and the differentiation matrix (Trefethen)."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    d -= np.diag(d.sum(axis=1))
    return x, d


def _operators(beam: RotatingBeam, speed: float, kappa: float, n: int):
    """(A0, A1, B) of the collocated beam-column: (A0 + P A1) eta = omega^2 B eta for a compressive tip load P."""
    length, root_radius, ei, rho_a = beam
    x, d = chebyshev(n)
    s = 0.5 * length * (1.0 - x)  # x = 1 -> s = 0 (root), x = -1 -> s = L (tip)
    d1 = -(2.0 / length) * d
    d2, d3 = d1 @ d1, d1 @ d1 @ d1
    d4 = d2 @ d2
    tau = rho_a * (root_radius * (length - s) + 0.5 * (length**2 - s**2))
    dtau = -rho_a * (root_radius + s)
    a0 = ei * d4 - speed**2 * (np.diag(dtau) @ d1 + np.diag(tau) @ d2) - kappa * rho_a * speed**2 * np.eye(n + 1)
    a1 = d2.copy()  # a compressive P adds +P eta''
    root, tip = 0, n
    rows = {
        root: (np.eye(n + 1)[root], 0.0),
        root + 1: (d1[root], 0.0),
        tip: (ei * d2[tip], 0.0),
        tip - 1: (ei * d3[tip] - speed**2 * tau[tip] * d1[tip], d1[tip]),  # + P eta'(L)
    }
    b = rho_a * np.eye(n + 1)
    for i, (row0, row1) in rows.items():
        a0[i] = row0
        a1[i] = row1 if np.ndim(row1) else 0.0
        b[i] = 0.0
    return a0, a1, b


def rotating_cantilever_frequencies(beam: RotatingBeam, speed: float, tip_compression: float = 0.0,
                                    kappa: float = 0.0, n: int = 32, count: int = 6) -> np.ndarray:
    """The lowest natural frequencies of the rotating beam-column (the module's equation).

    Args:
        beam: the blade (``RotatingBeam``).
        speed: the spin Omega [rad/s].
        tip_compression: a compressive tip load P [N].
        kappa: the spin-softening factor (cos^2 beta for in-plane bending, 0 flapwise) [-].
        n: the Chebyshev collocation order.
        count: how many frequencies.

    Returns:
        (count,) frequencies omega [rad/s], ascending."""
    a0, a1, b = _operators(beam, speed, kappa, n)
    lam = sla.eig(a0 + tip_compression * a1, b, right=False)
    lam = lam[np.isfinite(lam)]
    lam = np.sort(lam[(np.abs(lam.imag) < 1e-6 * np.abs(lam)) & (lam.real > 0)].real)
    return np.sqrt(lam[:count])


def _signed_eigenvalues(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    lam = sla.eig(a, b, right=False)
    lam = lam[np.isfinite(lam)]
    return np.sort(lam[np.abs(lam.imag) <= 1e-6 * np.abs(lam)].real)


def critical_compressive_loads(beam: RotatingBeam, speed: float, kappa: float = 0.0, n: int = 32,
                               count: int = 6) -> np.ndarray:
    """Compressive tip loads of static buckling of the rotating blade: the k-th load is where the k-th
    eigenvalue omega^2(P) of the collocated operator crosses zero (Brent's method), a
    better-conditioned route than the pencil (A0, A1).

    Args:
        beam: the blade (``RotatingBeam``).
        speed: the spin Omega [rad/s].
        kappa: the spin-softening factor [-] (0 flapwise).
        n: the Chebyshev collocation order.
        count: how many loads.

    Returns:
        (count,) loads P [N], ascending."""
    from scipy.optimize import brentq

    ei, length = beam.ei, beam.length
    a0, a1, b = _operators(beam, speed, kappa, n)

    def lam_k(p: float, k: int) -> float:
        return _signed_eigenvalues(a0 + p * a1, b)[k]

    out = []
    lo = 0.0
    for k in range(count):
        hi = max(lo, ei * ((2 * k + 1) * np.pi / (2 * length)) ** 2) * 1.2 + 1.0
        while lam_k(hi, k) > 0:
            hi *= 1.5
        p = brentq(lam_k, lo, hi, args=(k,), xtol=1e-10 * hi, rtol=1e-13)
        out.append(p)
        lo = p
    return np.array(out)
