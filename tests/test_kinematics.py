"""Independent check of the blade-disk coupling: the hand-expanded Lagrangian of solvers.coupling
against the kinetic energy of the exact nonlinear kinematics, computed numerically.

Exact position of a blade point (shared/MODEL.md), with R_tilt = expm([phi]x), phi = (-v', u', 0):
    P = c + R_tilt R_theta [ (rho - w(s)) e_r + eta n ],   w(s) = 1/2 int_0^s eta'^2
Velocities by complex-step differentiation along (q_t, Omega). The model's Lagrangian equals
T_exact up to the total time derivative of G = int rhoA Omega rho e_t . (P - P0) (dropped in the
derivation) and terms of third order in the small coordinates."""

import numpy as np
import pytest
from scipy.linalg import expm

from solvers.bases import BladeBasis, Quadrature, ShaftBasis
from solvers.blades import blade_forms
from solvers.coupling import DiskOperators, blade_lagrangian
from solvers.system import assemble_bladed_rotor

SPEED = 100 * np.pi


def _skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


class ExactBlade:
    def __init__(self, rotor, shaft_basis, blade_basis):
        self.b = rotor.blades
        self.sb, self.bb = shaft_basis, blade_basis
        self.ell = rotor.shaft.length
        self.q = blade_basis.quadrature(40)
        s = self.q.nodes
        self.y = blade_basis.evaluate(s, 0)
        y1 = blade_basis.evaluate(s, 1)
        # G(s) = int_0^s Y'Y'^T by a Gauss rule on [0, s] for every node s
        self.g = np.array([self._g_upto(si) for si in s])
        self.rho = self.b.root_radius + s
        self.y1 = y1

    def _g_upto(self, s):
        q = Quadrature.gauss(0.0, s, 40)
        d = self.bb.evaluate(q.nodes, 1)
        return q.integrate(d, d)

    def positions(self, f, x, theta):
        """(nq, 3) exact positions (complex-safe)."""
        w0, w1 = self.sb.evaluate(self.ell, 0)[:, 0], self.sb.evaluate(self.ell, 1)[:, 0]
        c = np.array([f[0::2] @ w0, f[1::2] @ w0, 0.0 * f[0]])
        a, bb = f[0::2] @ w1, f[1::2] @ w1
        rt = expm(_skew(np.array([-bb, a, 0.0 * a])))
        cb, sb = np.cos(self.b.stagger), np.sin(self.b.stagger)
        er = np.array([np.cos(theta), np.sin(theta), 0.0 * theta])
        et = np.array([-np.sin(theta), np.cos(theta), 0.0 * theta])
        n = cb * et - sb * np.array([0.0, 0.0, 1.0])
        eta = x @ self.y
        w = 0.5 * np.einsum("i,kij,j->k", x, self.g, x)
        local = (self.rho - w)[:, None] * er[None, :] + eta[:, None] * n[None, :]
        return c[None, :] + local @ rt.T

    def kinetic(self, f, x, fd, xd, theta, speed):
        h = 1e-20
        p = self.positions(f + 1j * h * fd, x + 1j * h * xd, theta + 1j * h * speed)
        v = np.imag(p) / h
        return 0.5 * self.b.mass_per_length * np.sum(self.q.weights * np.sum(v**2, axis=1))

    def g_total(self, f, x, theta, speed):
        p = self.positions(f, x, theta)
        p0 = self.positions(0 * f, 0 * x, theta)
        et = np.array([-np.sin(theta), np.cos(theta), 0.0 * theta])
        return self.b.mass_per_length * speed * np.sum(self.q.weights * self.rho * ((p - p0) @ et))

    def g_rate(self, f, x, fd, xd, theta, speed):
        h = 1e-20
        return np.imag(self.g_total(f + 1j * h * fd, x + 1j * h * xd, theta + 1j * h * speed, speed)) / h


def _model_lagrangian(br, theta, speed, f, x, fd, xd):
    forms = br.forms
    b = blade_lagrangian(br.ops, forms, theta)
    b = type(b)(**{k: np.real(v) for k, v in b.__dict__.items()})
    q, qd = np.concatenate([f, x]), np.concatenate([fd, xd])
    ns, n = f.size, x.size
    m = np.zeros((ns + n, ns + n))
    m[:ns, :ns], m[ns:, :ns], m[:ns, ns:], m[ns:, ns:] = b.mass_ff, b.mass_xf, b.mass_xf.T, forms.mass
    n1 = np.zeros_like(m)
    n1[:ns, :ns], n1[:ns, ns:], n1[ns:, :ns] = b.gyro_ff, b.gyro_fx, b.gyro_xf
    p2 = np.zeros_like(m)
    p2[:ns, :ns], p2[ns:, :ns], p2[:ns, ns:] = b.spin_ff, b.spin_xf, b.spin_xf.T
    p2[ns:, ns:] = -forms.centrifugal + np.cos(forms.stagger) ** 2 * forms.mass  # exact kinematics soften
    g = np.concatenate([b.unbalance_f, np.zeros(n)])
    return 0.5 * qd @ m @ qd + speed * qd @ n1 @ q + 0.5 * speed**2 * q @ p2 @ q + speed**2 * g @ q


@pytest.mark.parametrize("theta", [0.0, 0.7, 2.4])
def test_coupling_matches_exact_kinematics(rotor, theta):
    sb = ShaftBasis("legendre", rotor.shaft.length, 3)
    bb = BladeBasis("geometric", rotor.blades.length, 3)
    br = assemble_bladed_rotor(rotor, sb, bb)
    exact = ExactBlade(rotor, sb, bb)
    rng = np.random.default_rng(7)
    f, x = rng.normal(size=2 * sb.size), rng.normal(size=bb.size)
    fd, xd = rng.normal(size=2 * sb.size) * 30, rng.normal(size=bb.size) * 30
    t0 = exact.kinetic(0 * f, 0 * x, 0 * fd, 0 * xd, theta, SPEED)
    residuals, quadratic = [], []
    for eps in (1e-4, 5e-5):
        args = (eps * f, eps * x, eps * fd, eps * xd)
        t = exact.kinetic(*args, theta, SPEED) - t0 - exact.g_rate(*args, theta, SPEED)
        lm = _model_lagrangian(br, theta, SPEED, *args)
        residuals.append(t - lm)
        quadratic.append(abs(lm))
    assert abs(residuals[0]) < 2e-3 * quadratic[0]
    # what is left is third order: halving eps divides it by ~8
    assert 5.0 < residuals[0] / residuals[1] < 11.0


def test_disk_operators_are_the_shaft_end(rotor):
    sb = ShaftBasis("paper", rotor.shaft.length, 3)
    br = assemble_bladed_rotor(rotor, sb, BladeBasis("geometric", rotor.blades.length, 2))
    assert isinstance(br.ops, DiskOperators)
    f = np.arange(2 * sb.size, dtype=float)
    w = sb.evaluate(rotor.shaft.length, 0)[:, 0]
    np.testing.assert_allclose(br.ops.centre @ f, [f[0::2] @ w, f[1::2] @ w])
    assert blade_forms(rotor.blades, BladeBasis("geometric", rotor.blades.length, 2)).size == 2
