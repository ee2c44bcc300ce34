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
