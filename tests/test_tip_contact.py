"""The tip against the case (issue 13): the reach against the exact position of the tip, the contact
loads against the gradient of the contact potential, and the friction's direction."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from solvers import transient
from solvers.bases import BladeBasis, ShaftBasis
from solvers.blade_kinematics import TipPlace, blade_angle, tip_reach
from solvers.system import assemble_bladed_rotor

R, BETA = 1.5, np.radians(60.0)


def exact_reach(c, slope, theta_j, eta, w, tip_radius=R, stagger=BETA):
    """|P_xy| - R of the tip P = c + R_tilt [(R - w) e_r + eta n_j] with the tilt an exact rotation
    (rotation vector phi = (-v', u', 0), no series), n_j = cos(b) e_t - sin(b) e_z."""
    er = np.array([np.cos(theta_j), np.sin(theta_j), 0.0])
    et = np.array([-np.sin(theta_j), np.cos(theta_j), 0.0])
    normal = np.cos(stagger) * et - np.sin(stagger) * np.array([0.0, 0.0, 1.0])
    tilt = Rotation.from_rotvec([-slope[1], slope[0], 0.0]).as_matrix()
    p = np.array([c[0], c[1], 0.0]) + tilt @ ((tip_radius - w) * er + eta * normal)
    return float(np.hypot(p[0], p[1]) - tip_radius)


def place(c, slope, theta_j, eta, w):
    er, et = np.array([np.cos(theta_j), np.sin(theta_j)]), np.array([-np.sin(theta_j), np.cos(theta_j)])
    return TipPlace(er @ c, et @ c, er @ slope, et @ slope, eta, 2.0 * w)


def reach(c, slope, theta_j, eta, w, complete=True):
    return tip_reach(place(c, slope, theta_j, eta, w), R, np.cos(BETA), np.sin(BETA), complete)


@pytest.mark.parametrize("theta_j", [0.3, 2.1, 4.4])
def test_tip_reach_is_the_exact_position_to_second_order(theta_j):
    """Against the exact tip of a displaced, tilted disk with a deflected staggered blade: the
    second-order reach misses it by a third-order amount (halving every displacement divides the miss
    by about 8), the paper's gap by a second-order one (by about 4)."""
    c0, s0, eta0, w0 = np.array([0.04, -0.03]), np.array([0.02, 0.015]), 0.12, 0.01

    def misses(eps):
        exact = exact_reach(eps * c0, eps * s0, theta_j, eps * eta0, eps**2 * w0)
        return (abs(reach(eps * c0, eps * s0, theta_j, eps * eta0, eps**2 * w0) - exact),
                abs(reach(eps * c0, eps * s0, theta_j, eps * eta0, eps**2 * w0, complete=False) - exact))

    (a1, _), (a2, p2), (a3, p3) = misses(1.0), misses(0.5), misses(0.25)
    assert a1 / a2 == pytest.approx(8.0, rel=0.15) and a2 / a3 == pytest.approx(8.0, rel=0.08)
    assert p2 / p3 == pytest.approx(4.0, rel=0.1)
    assert a3 < 0.1 * p3


def test_a_tip_moved_along_the_case_comes_delta_squared_over_2R_closer():
    """A tip moved tangentially by delta (the disk moved along e_t, or the blade bent by delta / cos b)
    reaches delta^2 / (2R) further out, as on a circle of radius R."""
    for delta in (0.01, 0.05, 0.2):
        exact = np.hypot(R, delta) - R
        by_disk = reach(np.array([-np.sin(0.7), np.cos(0.7)]) * delta, np.zeros(2), 0.7, 0.0, 0.0)
        by_blade = reach(np.zeros(2), np.zeros(2), 0.7, delta / np.cos(BETA), 0.0)
        for d in (by_disk, by_blade):
            assert d == pytest.approx(delta**2 / (2 * R), rel=1e-12)
            assert d == pytest.approx(exact, rel=delta**2 / R**2)


def _model(rotor, clearance, complete=True):
    r = replace(rotor, blades=replace(rotor.blades, count=6))
    br = assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, 3), BladeBasis("geometric", 1.0, 2))
    case = transient.RubCase(clearance=clearance, friction_static=0.0, friction_dynamic=0.0,
                             tip_position="complete" if complete else "paper")
    return br, transient.build(br, r, case, transient.SpeedProfile("constant"), transient.Unbalances())


def _contact_potential(br, q, theta, clearance, stiffness, complete=True):
    """V = sum_j k (d_j - clearance)_+^2 / 2 with the reach of blade_kinematics (checked above)."""
    c = br.ops.centre @ q[: br.index.shaft]
    s = br.ops.slope @ q[: br.index.shaft]
    forms = br.forms
    v = 0.0
    for j in range(br.index.count):
        x = q[br.index.blade(j)]
        th = blade_angle(theta, j, br.index.count)
        p = place(c, s, th, forms.tip @ x, 0.5 * x @ forms.geometric @ x)
        gap = tip_reach(p, R, np.cos(forms.stagger), np.sin(forms.stagger), complete) - clearance
        v += 0.5 * stiffness * max(gap, 0.0) ** 2
    return v


@pytest.mark.parametrize("complete", [True, False])
def test_contact_loads_are_the_gradient_of_the_contact_potential(rotor, complete):
    """Without friction the kernel's contact loads on every coordinate (the disk centre, its tilt: the
    contact's moment on the disk, and the blades) are -grad V of the penalty potential, by central
    differences; the spin's, -dV/dtheta, is the kernel's rub torque. The loads are read off the
    kernel's accelerations, M (a - a_free), with the case out of reach for a_free."""
    br, tm = _model(rotor, clearance=0.002, complete=complete)
    _, free = _model(rotor, clearance=10.0, complete=complete)
    n = tm.size
    rng = np.random.default_rng(7)
    q = np.zeros(n)
    ns = br.index.shaft
    q[:ns] = np.linalg.lstsq(br.ops.centre, np.array([0.005, 0.002]), rcond=None)[0]  # the disk moved 5.4 mm
    q[:ns] += rng.normal(size=ns) * 2e-4
    q[ns:] = rng.normal(size=n - ns) * 1e-3
    theta, w = 0.4, 200.0
    y = np.concatenate([q, np.zeros(n), [theta, w]])
    a, tips = transient.rhs(tm, 0.0, y)
    a0, _ = transient.rhs(free, 0.0, y)
    assert (tips.force > 0).sum() >= 2, "some tips press the case"
    loads = br.parts(theta).mass @ (a[n:2 * n] - a0[n:2 * n])
    k, h = tm.kernel.contact.tip_stiffness, 1e-7
    grad = np.array([(_contact_potential(br, q + h * e, theta, 0.002, k, complete)
                      - _contact_potential(br, q - h * e, theta, 0.002, k, complete)) / (2 * h) for e in np.eye(n)])
    np.testing.assert_allclose(loads, -grad, rtol=1e-5, atol=1e-5 * np.abs(grad).max())
    tilt = slice(0, br.index.shaft)
    assert np.abs(br.ops.slope @ loads[tilt]).max() > 1e-3 * np.abs(br.ops.centre @ loads[tilt]).max() or not complete


@pytest.mark.parametrize("w,lateral", [(300.0, 0.05), (-300.0, 0.05), (0.0, 2.0), (0.0, -2.0)])
def test_friction_opposes_the_sliding_and_decelerates_the_rotor(rotor, w, lateral):
    """One tip pressed on the case, the rotor spinning either way or at rest with the disk sliding the tip
    along the case (``lateral`` [m/s] along e_t): the friction's loads (the difference of the kernel's
    rates with mu = 0.1 and mu = 0) do work -mu F |v| on the motion, v the tip's sliding velocity on the
    case Omega R + e_t . c' + cos(b) eta'(L) (they oppose the sliding: dissipation), and at rest
    laterally their torque slows the spin (dOmega/dt of the sign opposite to Omega)."""
    r = replace(rotor, blades=replace(rotor.blades, count=6), speed=abs(w))
    br = assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, 3), BladeBasis("geometric", 1.0, 2))
    speed = transient.SpeedProfile("torque_balance", gas_torque=0.0)
    n, ns, j = br.index.size, br.index.shaft, 2
    th = blade_angle(0.0, j, 6)
    er, et = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
    q, qd = np.zeros(n), np.zeros(n)
    q[:ns] = np.linalg.lstsq(br.ops.centre, 0.003 * er, rcond=None)[0]  # the disk moved towards tip j
    qd[:ns] = np.linalg.lstsq(br.ops.centre, lateral * et, rcond=None)[0]  # and sliding along the case
    qd[ns:] = np.random.default_rng(3).normal(size=n - ns) * 0.05
    J = transient.rotor_polar_inertia(br, r)

    def rates(mu, qdot):
        case = transient.RubCase(clearance=0.002, friction_static=mu, friction_dynamic=mu)
        tm = transient.build(br, r, case, speed, transient.Unbalances())
        return transient.rhs(tm, 0.0, np.concatenate([q, qdot, [0.0, w]]))

    (with_mu, tips), (without, _) = rates(0.1, qd), rates(0.0, qd)
    assert tips.force[j] > 0 and (tips.force > 0).sum() == 1
    power = qd @ (br.parts(0.0).mass @ (with_mu[n:2 * n] - without[n:2 * n])) + J * w * (with_mu[-1] - without[-1])
    slide = w * R + et @ (br.ops.centre @ qd[:ns]) + np.cos(BETA) * (br.forms.tip @ qd[br.index.blade(j)])
    assert abs(slide) > 1.0
    assert power < 0
    assert power == pytest.approx(-0.1 * tips.force[j] * abs(slide), rel=0.02)
    if w != 0.0:
        (spin_mu, _), (spin_0, _) = rates(0.1, np.zeros(n)), rates(0.0, np.zeros(n))
        assert np.sign(spin_mu[-1] - spin_0[-1]) == -np.sign(w)
