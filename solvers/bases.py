"""Shape functions with their derivatives, and the quadrature rule they are integrated with.

Shaft bases (Eqs. 26-27): functions W_k(z) on [0, l] that the lateral deflections
u = sum U_k W_k, v = sum V_k W_k are expanded in.

* ``paper``: W_0 = 1 and W_m = 1 - cos(alpha_m z), alpha_m = (2m-1) pi / (2 l) (Eqs. 26-27).
  Every W_m has W_m(0) = W_m'(0) = 0 and W_m''(l) = 0: the root slope is clamped and no
  function can carry a tip moment, so a disk with rotary inertia converges slowly (Table 3).
* ``legendre``: W_0 = 1 and W_k with W_k'' = P_{k-1}(2z/l - 1) (shifted Legendre),
  W_k(0) = W_k'(0) = 0: complete in the clamped energy space, bending stiffness matrix
  diagonal, converges fast for any tip mass and rotary inertia.

Either can add the rigid tilt W = z/l (``root_slope="free"``), so that the slope at z = 0
is held only by bearing moment stiffness instead of being clamped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import Legendre

SHAFT_BASES = ("paper", "legendre")
ROOT_SLOPES = ("clamped", "free")


@dataclass(frozen=True)
class Quadrature:
    """Gauss-Legendre rule on [a, b]: nodes [m] and weights [m]."""

    nodes: np.ndarray
    weights: np.ndarray

    @classmethod
    def gauss(cls, a: float, b: float, n: int) -> Quadrature:
        x, w = np.polynomial.legendre.leggauss(n)
        half = 0.5 * (b - a)
        return cls(nodes=a + half * (x + 1.0), weights=half * w)

    def integrate(self, f: np.ndarray, g: np.ndarray, weight: np.ndarray | float = 1.0) -> np.ndarray:
        """Matrix of integrals int weight f_i g_j dz for rows f (nf, nq) and g (ng, nq)."""
        return (f * (self.weights * weight)) @ g.T


@dataclass(frozen=True)
class ShaftBasis:
    """Shape functions W_k(z) on [0, length] [m]; ``evaluate(z, d)`` gives d^d W_k/dz^d."""

    kind: str
    length: float
    flex_count: int
    root_slope: str = "clamped"
    include_translation: bool = True

    def __post_init__(self) -> None:
        if self.kind not in SHAFT_BASES:
            raise ValueError(f"shaft basis {self.kind!r} unknown; allowed: {SHAFT_BASES}")
        if self.root_slope not in ROOT_SLOPES:
            raise ValueError(f"root_slope {self.root_slope!r} unknown; allowed: {ROOT_SLOPES}")
        if self.flex_count < 1:
            raise ValueError(f"shaft mode count must be >= 1, got {self.flex_count}")
        if self.kind == "legendre":
            polys = []
            for k in range(1, self.flex_count + 1):
                w = Legendre.basis(k - 1, domain=[0.0, 1.0]).integ(2, lbnd=0.0)
                polys.append([w.deriv(d) if d else w for d in range(5)])
            object.__setattr__(self, "_polys", polys)

    @property
    def labels(self) -> list[str]:
        """Index of each function: '0' (translation), 't' (tilt), then '1'..'m'."""
        out = ["0"] if self.include_translation else []
        if self.root_slope == "free":
            out.append("t")
        return out + [str(k) for k in range(1, self.flex_count + 1)]

    @property
    def size(self) -> int:
        return len(self.labels)

    def evaluate(self, z: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """Array (size, len(z)) of the ``derivative``-th derivative of every W_k at z [m]."""
        z = np.atleast_1d(np.asarray(z, dtype=float))
        ell = self.length
        rows = []
        if self.include_translation:
            rows.append(np.ones_like(z) if derivative == 0 else np.zeros_like(z))
        if self.root_slope == "free":
            rows.append([z / ell, np.full_like(z, 1.0 / ell)][derivative] if derivative < 2 else np.zeros_like(z))
        rows.extend(self._flex(z, derivative))
        return np.array(rows)

    def _flex(self, z: np.ndarray, d: int) -> list[np.ndarray]:
        ell = self.length
        if self.kind == "paper":
            out = []
            for m in range(1, self.flex_count + 1):
                a = (2 * m - 1) * np.pi / (2 * ell)
                c, s = np.cos(a * z), np.sin(a * z)
                # W = 1 - cos, W' = a sin, W'' = a^2 cos, W''' = -a^3 sin, W'''' = -a^4 cos
                out.append([1.0 - c, a * s, a**2 * c, -(a**3) * s, -(a**4) * c][d])
            return out
        x = z / ell
        return [p[d](x) / ell**d for p in self._polys]

    def quadrature(self, points: int | None = None) -> Quadrature:
        """A Gauss rule on [0, l] exact for products of these functions (machine precision)."""
        n = points or max(48, 3 * self.flex_count + 32)
        return Quadrature.gauss(0.0, self.length, n)


BLADE_BASES = ("geometric", "tip_load")


@dataclass(frozen=True)
class BladeBasis:
    """Blade shape functions Y_n(s) on [0, L] (Eq. 13), s from the root:

        Y_n = a_1n s^3 + a_2n s^2 + a_3n s + sin(beta_n s),  beta_n = (2n - 1) pi / (2L)

    ``geometric``: a_1n = 0, a_2n = beta_n^2 sin(beta_n L)/2, a_3n = -beta_n (Y(0) = Y'(0) = 0,
    and also Y''(L) = 0). ``tip_load``: the full form, whose a_1n, a_2n also satisfy the tip
    shear condition EI Y'''(L) - F_a Y'(L) = 0 for the signed tip force ``tip_force`` F_a [N]
    (tension +, compression -); at F_a = 0 both forms coincide.
    """

    kind: str
    length: float
    count: int
    bending_stiffness: float = 1.0
    tip_force: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in BLADE_BASES:
            raise ValueError(f"blade basis {self.kind!r} unknown; allowed: {BLADE_BASES}")
        if self.count < 1:
            raise ValueError(f"blade mode count must be >= 1, got {self.count}")

    def coefficients(self) -> np.ndarray:
        """(count, 4) array of (a_1n, a_2n, a_3n, beta_n)."""
        ell, ei, fa = self.length, self.bending_stiffness, self.tip_force
        out = []
        for n in range(1, self.count + 1):
            b = (2 * n - 1) * np.pi / (2 * ell)
            sn = np.sin(b * ell)
            a1 = 0.0
            if self.kind == "tip_load" and fa != 0.0:
                den = 6.0 * ei + 3.0 * fa * ell**2
                if abs(den) < 1e-12 * ei:
                    raise ValueError(f"tip_load basis singular at F_a = {fa:g} N (6 EI + 3 F_a L^2 = 0)")
                a1 = b * fa * (ell * b * sn - 1.0) / den
            a2 = -3.0 * a1 * ell + 0.5 * b**2 * sn
            out.append((a1, a2, -b, b))
        return np.array(out)

    def evaluate(self, s: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """Array (count, len(s)) of the ``derivative``-th derivative of every Y_n at s [m]."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        rows = []
        for a1, a2, a3, b in self.coefficients():
            poly = np.polynomial.Polynomial([0.0, a3, a2, a1]).deriv(derivative)
            trig = [np.sin(b * s), b * np.cos(b * s), -(b**2) * np.sin(b * s), -(b**3) * np.cos(b * s),
                    b**4 * np.sin(b * s)][derivative]
            rows.append(poly(s) + trig)
        return np.array(rows)

    @property
    def size(self) -> int:
        return self.count

    def quadrature(self, points: int | None = None) -> Quadrature:
        return Quadrature.gauss(0.0, self.length, points or max(48, 3 * self.count + 32))
