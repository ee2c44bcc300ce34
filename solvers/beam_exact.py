"""Exact frequencies of a clamped-free Euler-Bernoulli beam with a tip mass and tip rotary inertia.

The reference for Tables 2-3: y(x) = A (cos - cosh)(lambda x) + B (sin - sinh)(lambda x)
satisfies y(0) = y'(0) = 0; the tip conditions (x = z/l = 1)

    y'' = b lambda^4 y'   (bending moment = rotary inertia J omega^2 y')
    y''' = -a lambda^4 y  (shear = tip mass inertia M omega^2 y)

with a = M/(rho A l), b = J/(rho A l^3) give a 2x2 determinant in lambda; the frequency
parameter is xi = lambda^2 = omega l^2 sqrt(rho A / EI).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq


def tip_body_determinant(lam: float, a: float, b: float) -> float:
    """Frequency determinant (scaled by lambda^-5) for mass ratio a and inertia ratio b."""
    c, s, ch, sh = np.cos(lam), np.sin(lam), np.cosh(lam), np.sinh(lam)
    # phi1 = cos - cosh, phi2 = sin - sinh, derivatives divided by lambda^k
    d1 = np.array([-s - sh, c - ch])  # phi'
    d2 = np.array([-c - ch, -s - sh])  # phi''
    d3 = np.array([s - sh, -c - ch])  # phi'''
    d0 = np.array([c - ch, s - sh])  # phi
    moment = d2 - b * lam**3 * d1
    shear = d3 + a * lam * d0
    return float(moment[0] * shear[1] - moment[1] * shear[0]) / np.cosh(lam) ** 2


def cantilever_tip_body_xi(mass_ratio: float, inertia_ratio: float = 0.0, count: int = 6,
                           step: float = 2e-3) -> np.ndarray:
    """First ``count`` exact xi of the clamped-free beam with tip mass ratio a = M/(rho A l)
    and tip inertia ratio b = J/(rho A l^3), by bracketing sign changes and Brent's method."""
    roots: list[float] = []
    lam = 1e-3
    f0 = tip_body_determinant(lam, mass_ratio, inertia_ratio)
    while len(roots) < count:
        lam1 = lam + step
        f1 = tip_body_determinant(lam1, mass_ratio, inertia_ratio)
        if f0 == 0.0:
            roots.append(lam)
        elif f0 * f1 < 0.0:
            roots.append(brentq(tip_body_determinant, lam, lam1, args=(mass_ratio, inertia_ratio),
                                xtol=1e-14, rtol=1e-14))
        lam, f0 = lam1, f1
        if lam > 200.0:
            raise RuntimeError("cantilever frequency search ran past lambda = 200")
    return np.array(roots) ** 2
