"""Exact frequencies of a clamped-free Euler-Bernoulli beam with a tip mass and tip rotary inertia.

The reference for Tables 2-3: y(x) = A (cos - cosh)(lambda x) + B (sin - sinh)(lambda x)
satisfies y(0) = y'(0) = 0; the tip conditions (x = z/l = 1)

    y'' = b lambda^4 y'   (bending moment = rotary inertia J omega^2 y')
    y''' = -a lambda^4 y  (shear = tip mass inertia M omega^2 y)

with a = M/(rho A l), b = J/(rho A l^3) give a 2x2 determinant in lambda; the frequency
parameter is xi = lambda^2 = omega l^2 sqrt(rho A / EI).
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from scipy.optimize import brentq


def tip_body_determinant(lam, a: float, b):
    """Frequency determinant (scaled by lambda^-5) for mass ratio a and inertia ratio b, at one lambda or
    an array of them (``b`` a scalar or an array like ``lam``)."""
    c, s, ch, sh = np.cos(lam), np.sin(lam), np.cosh(lam), np.sinh(lam)
    # phi1 = cos - cosh, phi2 = sin - sinh, derivatives divided by lambda^k
    d1 = (-s - sh, c - ch)  # phi'
    d2 = (-c - ch, -s - sh)  # phi''
    d3 = (s - sh, -c - ch)  # phi'''
    d0 = (c - ch, s - sh)  # phi
    moment = [d2[i] - b * lam**3 * d1[i] for i in range(2)]
    shear = [d3[i] + a * lam * d0[i] for i in range(2)]
    return (moment[0] * shear[1] - moment[1] * shear[0]) / np.cosh(lam) ** 2


#: the highest lambda the frequency search goes to
LAMBDA_MAX = 200.0
#: grid points the search evaluates at once
SCAN_CHUNK = 4096


def scan_grid(start: float, step: float, growth: float) -> Iterator[np.ndarray]:
    """The search grid lambda_0 = start, lambda_{k+1} = min(lambda_k growth, lambda_k + step), to just past
    LAMBDA_MAX (geometric while lambda (growth - 1) < step, then arithmetic), in overlapping chunks of
    SCAN_CHUNK + 1 points (each begins with the last point of the one before)."""
    knee = step / (growth - 1.0) if np.isfinite(growth) else start
    head = np.array([start])
    if start < knee:  # the geometric part: start growth^k while below the knee, and one step past it
        geometric = start * growth ** np.arange(1, int(np.ceil(np.log(knee / start) / np.log(growth))) + 1)
        head = np.concatenate([head, geometric[geometric <= knee * growth]])
    yield head
    last, total = head[-1], int(np.ceil((LAMBDA_MAX - head[-1]) / step)) + 1
    for lo in range(0, total, SCAN_CHUNK):
        yield last + step * np.arange(lo, min(lo + SCAN_CHUNK, total) + 1)


def _roots(det, count: int, start: float, step: float, growth: float = np.inf) -> np.ndarray:
    """First ``count`` roots lambda of ``det`` (vectorised over lambda) above ``start``, bracketed by sign
    changes on the grid ``scan_grid`` (steps of min(lambda (growth - 1), step)) evaluated a chunk at a
    time, and located by Brent's method (to lambda = LAMBDA_MAX)."""
    roots: list[float] = []
    for lam in scan_grid(start, step, growth):
        if lam.size < 2:
            continue
        f = det(lam)
        for k in np.flatnonzero((f[:-1] == 0.0) | (f[:-1] * f[1:] < 0.0)):
            roots.append(float(lam[k]) if f[k] == 0.0 else brentq(det, lam[k], lam[k + 1], xtol=1e-14, rtol=1e-14))
            if len(roots) == count:
                return np.array(roots)
    raise RuntimeError(f"cantilever frequency search ran past lambda = {LAMBDA_MAX:g}")


def cantilever_tip_body_xi(mass_ratio: float, inertia_ratio: float = 0.0, count: int = 6,
                           step: float = 2e-3) -> np.ndarray:
    """Exact frequency parameters xi = omega l^2 sqrt(rho A / EI) of the clamped-free Euler-Bernoulli
    beam with a tip body (the reference of Tables 2-3), by bracketing sign changes of the frequency
    determinant and Brent's method.

    Args:
        mass_ratio: a = M / (rho A l) [-].
        inertia_ratio: b = J / (rho A l^3) [-].
        count: how many.
        step: the bracketing step in lambda = sqrt(xi).

    Returns:
        (count,) xi, ascending."""
    return _roots(lambda lam: tip_body_determinant(lam, mass_ratio, inertia_ratio), count, 1e-3, step) ** 2


def spinning_tip_disk_xi(mass_ratio: float, inertia_ratio: float, polar_ratio: float, speed: float,
                         whirl: str, count: int = 2, step: float = 2e-3) -> np.ndarray:
    """Exact whirl frequency parameters xi = |omega| l^2 sqrt(rho A / EI) of the clamped-free
    Euler-Bernoulli shaft with a spinning rigid tip disk (the reference of Fig. 7).

    An isotropic shaft whirls in circles: in complex coordinates u + iv = y(x) e^{i omega t}, with
    omega > 0 forward and < 0 backward. The disk's moment is then -(J_D omega^2 - J_p Omega omega) y',
    i.e. the tip condition of ``tip_body_determinant`` with the effective inertia ratio
    b_eff = b - b_p s / (+-xi).

    Args:
        mass_ratio: a = M_D / (rho A l) [-].
        inertia_ratio: b = J_D / (rho A l^3) [-].
        polar_ratio: b_p = J_p / (rho A l^3) [-].
        speed: the non-dimensional spin s = Omega l^2 sqrt(rho A / EI).
        whirl: 'forward' or 'backward'.
        count: how many.
        step: the bracketing step in lambda.

    Returns:
        (count,) xi of that whirl direction, ascending."""
    sign = {"forward": 1.0, "backward": -1.0}[whirl]

    def det(lam: float) -> float:
        return tip_body_determinant(lam, mass_ratio, inertia_ratio - sign * polar_ratio * speed / lam**2)

    # a backward branch falls towards zero frequency with spin: start low, geometric steps at first
    return _roots(det, count, 1e-4, step, growth=1.02) ** 2
