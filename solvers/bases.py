"""Shape functions with their derivatives, and the quadrature rule they are integrated with.

Shaft bases (Eqs. 26-27): functions W_k(z) on [0, l] that the lateral deflections
u = sum U_k W_k, v = sum V_k W_k are expanded in.

* ``paper``: W_0 = 1 and W_m = 1 - cos(alpha_m z), alpha_m = (2m-1) pi / (2 l) (Eqs. 26-27).
  Every W_m has W_m(0) = W_m'(0) = 0 and W_m''(l) = 0: the root slope is clamped and no
  function can carry a tip moment, so a disk with rotary inertia converges slowly (Table 3).
* ``legendre``: W_0 = 1 and W_k with W_k'' = P_{k-1}(2z/l - 1) (shifted Legendre),
  W_k(0) = W_k'(0) = 0: complete in the clamped energy space, bending stiffness matrix
  diagonal, converges fast for any tip mass and rotary inertia on a uniform shaft; on a stepped
  shaft, or with bearings and disks inside the span, the exact shapes have jumps in W'' (at a step
  of EI) and in W''' (at a point force) that global polynomials follow only slowly.
* ``spline``: W_0 = 1 and the quintic B-splines with W(0) = W'(0) = 0 on a knot vector that is C1
  where the bending moment jumps (``steps``: a step of EI, a disk's rotary inertia, a bearing's moment
  stiffness: W'' may jump), C2 where the shear jumps (``stations``, the other bearings: W''' may jump)
  and C4 between, the remaining knots spread by length: a piecewise polynomial space that holds the
  exact shapes' jumps, so that it converges fast on any rotor.

Either can add the rigid tilt W = z/l (``root_slope="free"``), so that the slope at z = 0
is held only by bearing moment stiffness instead of being clamped.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import Legendre

SHAFT_BASES = ("paper", "legendre", "spline")
#: the spline basis: degree p of its B-splines (W'' cubic), Gauss points per knot interval (exact for W W)
SPLINE_DEGREE = 5
SPLINE_POINTS = 8
ROOT_SLOPES = ("clamped", "free")
#: the functions a root condition (``solvers.params.ROOTS``) keeps: (the translation W_0, the root slope)
ROOT_FUNCTIONS = {"clamped": (False, "clamped"), "pinned": (False, "free"), "guided": (True, "clamped"),
                  "free": (True, "free")}


@functools.lru_cache(maxsize=64)
def gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    """The n-point Gauss-Legendre nodes and weights on [-1, 1], computed once per n (read-only arrays)."""
    x, w = np.polynomial.legendre.leggauss(n)
    x.flags.writeable = w.flags.writeable = False
    return x, w


@dataclass(frozen=True)
class Quadrature:
    """Gauss-Legendre rule on [a, b]: nodes [m] and weights [m]."""

    nodes: np.ndarray
    weights: np.ndarray

    @classmethod
    def gauss(cls, a: float, b: float, n: int) -> Quadrature:
        x, w = gauss_legendre(n)
        half = 0.5 * (b - a)
        return cls(nodes=a + half * (x + 1.0), weights=half * w)

    @classmethod
    def composite(cls, breaks: tuple[float, ...] | np.ndarray, n: int) -> Quadrature:
        """n Gauss points on each interval between consecutive ``breaks`` [m]."""
        rules = [cls.gauss(a, b, n) for a, b in zip(breaks[:-1], breaks[1:])]
        return cls(nodes=np.concatenate([r.nodes for r in rules]), weights=np.concatenate([r.weights for r in rules]))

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
    #: the spline basis's interior joins [m]: where W'' may jump (C1: steps of EI, disks, moment bearings) and
    #: where W''' may jump (C2: the other bearings)
    steps: tuple[float, ...] = ()
    stations: tuple[float, ...] = ()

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
        if self.kind == "spline":
            knots = spline_knots(self.length, self.flex_count + 2, self.steps, self.stations)
            n = knots.size - SPLINE_DEGREE - 1
            from scipy.interpolate import BSpline  # here: scipy.interpolate takes 0.4 s to import

            object.__setattr__(self, "_spline", BSpline(knots, np.eye(n), SPLINE_DEGREE))
            object.__setattr__(self, "_knots", knots)

    @classmethod
    def for_root(cls, kind: str, length: float, flex_count: int, root: str, steps: tuple[float, ...] = (),
                 stations: tuple[float, ...] = ()) -> ShaftBasis:
        """The basis of a shaft whose root (z = 0) is ``root`` (``ROOT_FUNCTIONS``): clamped (no W_0, no
        tilt), pinned (the tilt z/l), guided (W_0: the root's translation held by the bearings; the paper's)
        or free (both); ``steps`` and ``stations`` [m] the joins of the spline basis."""
        if root not in ROOT_FUNCTIONS:
            raise ValueError(f"root condition {root!r} unknown; allowed: {tuple(ROOT_FUNCTIONS)}")
        translation, slope = ROOT_FUNCTIONS[root]
        return cls(kind, length, flex_count, root_slope=slope, include_translation=translation,
                   steps=tuple(steps), stations=tuple(stations))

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
        if self.kind == "spline":
            if d > SPLINE_DEGREE:
                return list(np.zeros((self.flex_count, z.size)))
            return list(self._spline(np.clip(z, 0.0, ell), nu=d).T[2:])  # B_0, B_1 carry W(0), W'(0)
        x = z / ell
        return [p[d](x) / ell**d for p in self._polys]

    def quadrature(self, points: int | None = None, breaks: tuple[float, ...] | None = None) -> Quadrature:
        """A Gauss rule on [0, l] exact for products of these functions (machine precision), composite over
        the intervals between ``breaks`` [m] (a stepped shaft's section ends: the properties jump there)."""
        if self.kind == "spline":
            joins = np.unique(np.concatenate([self._knots, np.asarray(breaks or (), dtype=float)]))
            return Quadrature.composite(joins, points or SPLINE_POINTS)
        n = points or max(48, 3 * self.flex_count + 32)
        if breaks is None or len(breaks) <= 2:
            return Quadrature.gauss(0.0, self.length, n)
        return Quadrature.composite(breaks, n)


def spline_knots(length: float, count: int, steps: tuple[float, ...], stations: tuple[float, ...]) -> np.ndarray:
    """The knot vector [m] of ``count`` quintic B-splines on [0, length]: ends of multiplicity p + 1, the
    interior ``steps`` of multiplicity p - 1 (C1), the interior ``stations`` of p - 2 (C2), and the knots left
    (simple, C4) spread over the spans between those, each span's share by its length."""
    p, tol = SPLINE_DEGREE, 1e-9 * max(length, 1.0)
    joins: dict[float, int] = {}
    for z, mult in [(z, p - 2) for z in stations] + [(z, p - 1) for z in steps]:
        if tol < z < length - tol:
            key = next((k for k in joins if abs(k - z) <= tol), float(z))
            joins[key] = max(joins.get(key, 0), mult)
    free = count - (p + 1) - sum(joins.values())
    if free < 0:
        raise ValueError(f"shaft mode count {count - 2} is too small for the spline basis of this shaft: its "
                         f"{len(joins)} steps and stations need >= {count - 2 - free}")
    ends = np.array([0.0] + sorted(joins) + [length])
    spans, extra = np.diff(ends), np.zeros(len(ends) - 1, dtype=int)
    for _ in range(free):
        extra[int(np.argmax(spans / (extra + 1)))] += 1
    inner = [z for z, k in joins.items() for _ in range(k)]
    for a, b, k in zip(ends[:-1], ends[1:], extra):
        inner += list(np.linspace(a, b, k + 2)[1:-1])
    return np.concatenate([np.zeros(p + 1), np.sort(inner), np.full(p + 1, length)])


BLADE_BASES = ("geometric", "tip_load")


@dataclass(frozen=True)
class BladeBasis:
    """Blade shape functions Y_n(s) on [0, L] (Eq. 13), s from the root:

        Y_n = a_1n s^3 + a_2n s^2 + a_3n s + sin(beta_n s),  beta_n = (2n - 1) pi / (2L)

    ``geometric``: a_1n = 0, a_2n = beta_n^2 sin(beta_n L)/2, a_3n = -beta_n (Y(0) = Y'(0) = 0,
    and also Y''(L) = 0). ``tip_load``: the full form, whose a_1n, a_2n also satisfy the tip
    shear condition EI Y'''(L) - F_a Y'(L) = 0 for the signed tip force ``tip_force`` F_a [N]
    (tension +, compression -); at F_a = 0 both forms coincide. ``count`` 0: no functions (rigid blades,
    each still a body with its own mass and inertia in the bladed rotor).
    """

    kind: str
    length: float
    count: int
    bending_stiffness: float = 1.0
    tip_force: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in BLADE_BASES:
            raise ValueError(f"blade basis {self.kind!r} unknown; allowed: {BLADE_BASES}")
        if self.count < 0:
            raise ValueError(f"blade mode count must be >= 0 (0: rigid blades), got {self.count}")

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
        return np.array(out).reshape(self.count, 4)

    def evaluate(self, s: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """Array (count, len(s)) of the ``derivative``-th derivative (0 to 4) of every Y_n at s [m]."""
        s = np.atleast_1d(np.asarray(s, dtype=float))[None, :]
        a1, a2, a3, b = (c[:, None] for c in self.coefficients().T)
        sin, cos = np.sin(b * s), np.cos(b * s)
        return [a3 * s + a2 * s**2 + a1 * s**3 + sin,
                a3 + 2.0 * a2 * s + 3.0 * a1 * s**2 + b * cos,
                2.0 * a2 + 6.0 * a1 * s - b**2 * sin,
                6.0 * a1 - b**3 * cos + 0.0 * s,
                b**4 * sin][derivative].reshape(self.count, s.size)

    @property
    def size(self) -> int:
        return self.count

    def quadrature(self, points: int | None = None) -> Quadrature:
        return Quadrature.gauss(0.0, self.length, points or max(48, 3 * self.count + 32))
