"""Shaft contributions from energy, one plane at a time (Eqs. 20-21, 29-32).

Each function returns a scalar matrix over the shaft basis; ``solvers.xy`` turns it into
the x-y pair. Derived from Lagrange's equations, so that mass and conservative stiffness
come out symmetric (the paper's printed Galerkin forms are not, see docs/paper-notes.md).
The section properties (rho A, I_d, I_p, EI) are taken at every quadrature point, so a stepped shaft
(``Shaft.sections``) is integrated section by section on a rule that breaks at its steps
(``ShaftBasis.quadrature(breaks=shaft.breaks)``).
"""

from __future__ import annotations

import numpy as np

from .bases import Quadrature, ShaftBasis
from .params import Shaft


def _weighted(quad: Quadrature, f: np.ndarray, g: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """int weight f g dz over the rule; a weight equal at every point (a uniform shaft) multiplies the plain
    integral, as the paper's constant coefficients do."""
    weight = np.asarray(weight, dtype=float)
    if weight.ndim and np.all(weight == weight[0]):
        return weight[0] * quad.integrate(f, g)
    return quad.integrate(f, g, weight)


def translational_mass(basis: ShaftBasis, shaft: Shaft, quad: Quadrature) -> np.ndarray:
    """int (rho A)_s W_m W_n dz [kg], from T = 1/2 int rho A (u_t^2 + v_t^2) dz."""
    w = basis.evaluate(quad.nodes, 0)
    return _weighted(quad, w, w, shaft.properties_at(quad.nodes).mass_per_length)


def rotary_mass(basis: ShaftBasis, shaft: Shaft, quad: Quadrature) -> np.ndarray:
    """int I_d W_m' W_n' dz [kg], from T = 1/2 int I_d (u_zt^2 + v_zt^2) dz.

    The paper prints -I_d int W_m'' W_n dz, which differs by the boundary term
    I_d W_m'(l) W_n(l) and is not symmetric."""
    w1 = basis.evaluate(quad.nodes, 1)
    return _weighted(quad, w1, w1, shaft.properties_at(quad.nodes).diametral_inertia_per_length)


def gyroscopic(basis: ShaftBasis, shaft: Shaft, quad: Quadrature) -> np.ndarray:
    """int I_p W_m' W_n' dz [kg m^2/m * m = kg m], per unit spin speed.

    From T_gyro = -I_p Omega int v_zt u_z dz: the u equation gets +I_p Omega int W'W' V_t
    (paper: -2 I_d Omega int W_m'' W_n, the same up to the boundary term)."""
    w1 = basis.evaluate(quad.nodes, 1)
    return _weighted(quad, w1, w1, shaft.properties_at(quad.nodes).polar_inertia_per_length)


def curvature(basis: ShaftBasis, quad: Quadrature, weight: np.ndarray | float = 1.0) -> np.ndarray:
    """int weight W_m'' W_n'' dz [weight/m^3]: bending (weight EI) and internal damping (weight 2 zeta H)."""
    w2 = basis.evaluate(quad.nodes, 2)
    return _weighted(quad, w2, w2, np.broadcast_to(np.asarray(weight, dtype=float), quad.nodes.shape))


def bending_stiffness(basis: ShaftBasis, shaft: Shaft, quad: Quadrature) -> np.ndarray:
    """(EI)_s int W_m'' W_n'' dz [N/m], from U = 1/2 int EI (u_zz^2 + v_zz^2) dz.

    Equals the paper's EI [int W_m'''' W_n - W_m'''(l) W_n(l) + W_m''(l) W_n'(l)] after
    integration by parts, for every function with W(0) = W'(0) = 0."""
    return curvature(basis, quad, shaft.properties_at(quad.nodes).bending_stiffness)


def internal_damping(basis: ShaftBasis, shaft: Shaft, quad: Quadrature) -> np.ndarray:
    """2 zeta H int W_m'' W_n'' dz [N s/m] (Eqs. 19-20).

    In the fixed frame it is a symmetric damping on u and v, and Omega times it is the
    circulatory (skew) stiffness coupling u and v (+ in the u equation on V)."""
    return curvature(basis, quad, 2.0 * shaft.internal_damping_ratio * shaft.critical_damping_at(quad.nodes))


def axial_load_stiffness(basis: ShaftBasis, quad: Quadrature) -> np.ndarray:
    """int W_m' W_n' dz [1/m], per unit axial load P (tension positive, Eq. 24).

    From U = 1/2 int P (u_z^2 + v_z^2) dz; equals the paper's
    -P int W_m'' W_n + P W_m'(l) W_n(l) (Eq. 29) when W_m'(0) = 0."""
    w1 = basis.evaluate(quad.nodes, 1)
    return quad.integrate(w1, w1)


def torque_operator(basis: ShaftBasis, quad: Quadrature) -> np.ndarray:
    """A[n, m] = int W_n'' W_m' dz [1/m^2], per unit axial end torque T (Eqs. 20-21, 29-30 corrected).

    An axial (fixed-direction) torque is not conservative, so it has no potential; its generalized
    force is the Galerkin projection of the T v_zzz term of Eq. (20) with the end conditions of a
    torqued rod, EI w_zz = iT w_z and EI w_zzz - iT w_zz = F at z = l (w = u + iv, F the end force):
    with the same conditions at the root, where the torque is held (the supports' loads aside), the
    projection of -iT w_zzz with its end terms is -iT int w' phi'' by parts. The paper's end term
    -W_n'(l) W_m'(l) alone gives EI w_zz = -iT w_z (docs/paper-notes.md). The u equation gets +T A V,
    the v equation -T A U."""
    w1 = basis.evaluate(quad.nodes, 1)
    w2 = basis.evaluate(quad.nodes, 2)
    return quad.integrate(w2, w1)
