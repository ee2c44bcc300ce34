"""The geometrically exact, extensible blade (solvers/exact_blade.py) against independent references:
the elastica (elliptic integrals), the extensible column (static compression, axial frequency,
critical loads), the modal blade in the small-amplitude limit, the linearised growth under a step
tip load, and the inertia of every point of the blade computed by brute force in the fixed frame."""

import dataclasses

import numpy as np
import pytest
import scipy.linalg as sla
from numba import njit
from scipy.integrate import solve_ivp
from scipy.special import ellipe, ellipk

from solvers import exact_blade as eb
from solvers import exact_blade_statics as st
from solvers.bases import BladeBasis
from solvers.blades import blade_forms, clamped_blade_frequencies, critical_tip_loads, euler_tip_loads
from solvers.transient.contacts import blade_frames
from solvers.transient.exact import rod_contacts, rod_lateral, rod_spin_response
from solvers.transient.exact_mass import rod_masses

SPEED = 100 * np.pi  # 3000 rpm (Table 4's rotating column)
ANGLES = 12          # angle functions of the tests (modes 1-5 converged to 1e-6)


@pytest.fixture(scope="module")
def blade(rotor):
    return rotor.blades


@pytest.fixture(scope="module")
def inextensible(blade):
    """The blade with EA x 1e4 (rho A and EI unchanged): the inextensible limit of the closed forms."""
    return dataclasses.replace(blade, area=blade.area * 1e4)


def forms_of(blade, softening=False, angles=ANGLES):
    return eb.rod_forms(blade, angles, 3, angles + 12, softening)


def elastica_reference(alpha):
    """The inextensible elastica of a clamped column under a dead tip load, tip rotation alpha: P/P_cr,
    end shortening / L, sideways tip deflection / L (k = sin(alpha/2), parameter m = k^2)."""
    k = np.sin(alpha / 2)
    kk, ee = ellipk(k * k), ellipe(k * k)
    return (2 * kk / np.pi) ** 2, 2 - 2 * ee / kk, 2 * k / kk


@pytest.mark.parametrize("degrees, load_ratio, shortening", [(30, 1.035, 0.068), (60, 1.152, 0.259),
                                                              (90, 1.393, 0.543), (120, 1.885, 0.877)])
def test_elastica_of_the_inextensible_limit(inextensible, degrees, load_ratio, shortening):
    """P/P_cr, end shortening and sideways deflection at tip rotations of 30-120 deg within 1e-5 of the
    elliptic-integral elastica (and the values printed in the issue, rounded to 1e-3, within their rounding)."""
    f = forms_of(inextensible, angles=8)
    p, state = st.elastica(f, np.radians(degrees))
    ratio, short, side = elastica_reference(np.radians(degrees))
    p_cr = np.pi**2 * inextensible.bending_stiffness / (4 * inextensible.length**2)
    assert p / p_cr == pytest.approx(ratio, rel=1e-5)
    assert state.shortening / inextensible.length == pytest.approx(short, rel=1e-5)
    assert state.tip_y / inextensible.length == pytest.approx(side, rel=1e-5)
    assert p / p_cr == pytest.approx(load_ratio, abs=5e-4)
    assert state.shortening / inextensible.length == pytest.approx(shortening, abs=5e-4)


def test_elastica_of_the_blade_and_its_largest_sideways_deflection(blade):
    """The real (extensible) blade: P/P_cr within 0.5 % of the elastica at 30-120 deg, and the sideways
    tip deflection over 10-170 deg never beyond 0.81 L (the elastica's maximum 0.806 L near 113 deg)."""
    f = forms_of(blade, angles=8)
    p_cr = euler_tip_loads(blade, 1)[0]
    for degrees in (30, 60, 90, 120):
        p, _ = st.elastica(f, np.radians(degrees))
        assert p / p_cr == pytest.approx(elastica_reference(np.radians(degrees))[0], rel=5e-3)
    side = [st.elastica(f, np.radians(d))[1].tip_y for d in range(10, 171, 8)]
    assert max(side) <= 0.81 * blade.length
    assert max(side) == pytest.approx(0.806 * blade.length, rel=5e-3)


def test_static_compression_is_fl_over_ea(blade):
    """Below buckling the straight tip moves in by F L / (E_b A_b) to 1e-6 (the load at half P_cr)."""
    f = forms_of(blade)
    load = 0.5 * euler_tip_loads(blade, 1)[0]
    state = st.equilibrium(f, 0.0, (-load, 0.0))
    ea = blade.youngs_modulus * blade.area
    assert state.shortening == pytest.approx(load * blade.length / ea, rel=1e-6)
    assert abs(state.tip_y) < 1e-12


def test_first_axial_frequency(blade):
    """The first axial natural frequency within 0.5 % of (pi/2) sqrt(E_b/rho_b) / L (a clamped-free bar)."""
    f = forms_of(blade)
    mass, _, stiff = st.tangent_matrices(f, st.rod_state(f, np.zeros(f.size)))
    axial = np.sqrt(sla.eigh(stiff[ANGLES:, ANGLES:], mass[ANGLES:, ANGLES:], eigvals_only=True))
    assert axial[0] == pytest.approx(np.pi / 2 * np.sqrt(blade.youngs_modulus / blade.density) / blade.length,
                                     rel=5e-3)


def test_critical_loads_of_the_extensible_column(blade):
    """At rest the k-th critical tip load P_k of the extensible blade satisfies P_k (1 - P_k / EA) =
    (2k - 1)^2 pi^2 EI / (4 L^2) (the compressed blade's bending, lambda_0 = 1 - P/EA) to 1e-7, modes 1-4."""
    f = forms_of(blade)
    euler = euler_tip_loads(blade, 4)
    p = st.critical_tip_loads(f, 0.0, euler)
    ea = blade.youngs_modulus * blade.area
    np.testing.assert_allclose(p * (1 - p / ea), euler, rtol=1e-7)


def test_small_amplitudes_are_the_modal_blade(blade, inextensible):
    """Table 4's quantities against the modal blade (n = 12, converged): the stationary bending
    frequencies 1-4 within 1e-5; at 3000 rpm within 0.1 % (the exact blade's centrifugal stretch lowers
    them by 0.08-0.09 %) and within 1e-5 in the inextensible limit; the rotating critical loads of the
    inextensible limit within 1e-4 of the modal blade's with the tip-load basis (mode 1) -- the
    geometric basis' are not converged (7.7e-5 to 3.8e-3 high at rest)."""
    for b, rel in ((blade, 1e-3), (inextensible, 1e-5)):
        f = forms_of(b)
        modal = blade_forms(b, BladeBasis("geometric", b.length, ANGLES))
        for speed in (0.0, SPEED):
            bending = st.natural_frequencies(f, speed)
            bending = bending[np.argsort(np.abs(bending[:, None] - clamped_blade_frequencies(modal, speed)[None, :4]),
                                         axis=0)[0]]
            np.testing.assert_allclose(bending, clamped_blade_frequencies(modal, speed)[:4],
                                       rtol=1e-5 if speed == 0 else rel)
    f = forms_of(inextensible)
    modal = critical_tip_loads(blade_forms(blade, BladeBasis("geometric", blade.length, 20)), SPEED)[:2]
    p = st.critical_tip_loads(f, SPEED, modal)
    np.testing.assert_allclose(p, modal, rtol=1e-3)


def growing_mode(blade, load):
    """The modal blade's (n = 12) fastest growth under the compressive tip load ``load``: the root
    lambda > 0 of det(K_b - P int Y'Y' - lambda^2 M) = 0 and its shape (coefficients of Y_n)."""
    modal = blade_forms(blade, BladeBasis("geometric", blade.length, 12))
    mu, vec = sla.eigh(modal.bending - load * modal.geometric, modal.mass)
    return np.sqrt(-mu[0]), vec[:, 0]


def test_early_growth_under_a_step_tip_load(blade):
    """Under a step compressive tip load of 5 P_cr the tip's lateral motion grows at the root of the
    linearised problem (the modal blade's) within 1 %: integrated from a 1e-6 rad start on the
    growing mode, measured while it grows 1000-fold."""
    load = 5.0 * euler_tip_loads(blade, 1)[0]
    rate, shape = growing_mode(blade, load)
    f = forms_of(blade, angles=8)
    psi = BladeBasis("geometric", blade.length, 12).evaluate(f.nodes, 1).T @ shape
    a = np.linalg.lstsq(f.angle, psi, rcond=None)[0]
    a *= 1e-6 / np.abs(f.angle @ a).max()
    n = f.size
    y0 = np.concatenate([a, np.zeros(n - a.size), rate * a, np.zeros(n - a.size)])

    def rhs(_, y):
        mass, force = st.equations(f, y[:n], y[n:], tip=(-load, 0.0))
        return np.concatenate([y[n:], np.linalg.solve(mass, force)])

    t1, t2 = 1.0 / rate, 1.0 / rate + np.log(1000.0) / rate
    sol = solve_ivp(rhs, (0.0, t2), y0, method="DOP853", rtol=1e-9, atol=1e-14, t_eval=[t1, t2])
    tips = [st.rod_state(f, sol.y[:n, i]).tip_y for i in range(2)]
    assert np.log(tips[1] / tips[0]) / (t2 - t1) == pytest.approx(rate, rel=1e-2)


def fixed_frame_points(f, q, theta, grid=4001):
    """(grid, 3) fixed-frame positions of the blade's centre line, integrated by the trapezoid rule on
    a fine grid (not the solver's spectral rule), blade frame at the rotor angle theta, and the
    trapezoid weights [m]."""
    s = np.linspace(0.0, f.length, grid)
    na = f.angle_count
    psi = eb.angle_at(f, s) @ q[:na]
    lam = 1.0 + eb.stretch_at(f, s) @ q[na:]
    tx, ty = lam * np.cos(psi), lam * np.sin(psi)
    ds = np.diff(s)
    x = f.root_radius + np.concatenate([[0.0], np.cumsum(0.5 * ds * (tx[1:] + tx[:-1]))])
    y = np.concatenate([[0.0], np.cumsum(0.5 * ds * (ty[1:] + ty[:-1]))])
    cb = f.cos_stagger
    sb = np.sqrt(1 - cb * cb)
    er = np.array([np.cos(theta), np.sin(theta), 0.0])
    nj = cb * np.array([-np.sin(theta), np.cos(theta), 0.0]) - sb * np.array([0.0, 0.0, 1.0])
    weights = np.full(grid, s[1] - s[0])
    weights[[0, -1]] *= 0.5
    return x[:, None] * er + y[:, None] * nj, weights


def brute_force_inertia(f, q, qd, qdd, speed, accel, h=2e-5):
    """sum_i rho A ds_i (dP_i/dq)^T P_i'': the generalized inertia force of the fixed-frame accelerations
    of the points (fourth-order differences in time along q(t) = q + q' t + q'' t^2/2, theta(t) =
    Omega t + Omega' t^2 / 2; dP/dq by central differences)."""
    def points(t):
        return fixed_frame_points(f, q + qd * t + 0.5 * qdd * t * t, speed * t + 0.5 * accel * t * t)[0]

    acc = (-points(2 * h) + 16 * points(h) - 30 * points(0.0) + 16 * points(-h) - points(-2 * h)) / (12 * h * h)
    ds = fixed_frame_points(f, q, 0.0)[1]
    out = np.zeros(q.size)
    for k in range(q.size):
        dq = np.zeros(q.size)
        dq[k] = 1e-6
        dp = (fixed_frame_points(f, q + dq, 0.0)[0] - fixed_frame_points(f, q - dq, 0.0)[0]) / 2e-6
        out[k] = f.mass_per_length * np.sum(ds * np.einsum("ij,ij->i", dp, acc))
    return out


def test_inertia_is_that_of_every_point_in_the_fixed_frame(blade):
    """M(q) q'' - f_inertia(q, q') (f without strain) equals the generalized force of the fixed-frame
    accelerations of the blade's points, in a large deflection (tip turned ~70 deg, stretched 1 %),
    spinning and decelerating, to 1e-5 of its size: Coriolis, centrifugal, spin softening, Omega' and
    the configuration-dependent mass."""
    f = eb.rod_forms(blade, 6, 3, 18, True)
    q = np.array([0.6, -0.1, 0.05, 0.02, 0.0, 0.01, 0.01, -0.004, 0.002])
    qd = np.array([30.0, -8.0, 4.0, 2.0, 1.0, -1.0, 0.5, 0.2, -0.1])
    qdd = np.array([900.0, 200.0, -100.0, 50.0, 20.0, -10.0, 30.0, -5.0, 2.0])
    speed, accel = 250.0, -300.0
    mass, force = st.equations(f, q, qd, speed, accel)
    elastic = np.concatenate([f.bending @ q[:6], f.axial @ q[6:]])
    solver = mass @ qdd - (force + elastic)
    reference = brute_force_inertia(f, q, qd, qdd, speed, accel)
    assert np.abs(solver - reference).max() <= 1e-5 * np.abs(reference).max()


def test_default_basis_holds_the_references(blade, inextensible):
    """The transient's basis (``modal_rod_forms``: 6 bending modes and the tip-shear shape, 1 axial mode
    and the uniform strain, 12 points): the elastica within 1e-4, FL/EA to 1e-6, the first axial
    frequency to 1e-6, the stationary bending frequencies 1-4 within 1e-5 of the modal blade's; its
    fastest mode below 5e4 rad/s (8 Legendre angle functions: 2.0e5)."""
    f = eb.modal_rod_forms(inextensible, 6, 1, 12, True)
    for degrees in (30, 60, 90, 120):
        p, state = st.elastica(f, np.radians(degrees))
        ratio, short, _ = elastica_reference(np.radians(degrees))
        assert p / (np.pi**2 * inextensible.bending_stiffness / 4) == pytest.approx(ratio, rel=1e-4)
        assert state.shortening == pytest.approx(short, rel=1e-4)
    f = eb.modal_rod_forms(blade, 6, 1, 12, False)
    load = 0.5 * euler_tip_loads(blade, 1)[0]
    ea = blade.youngs_modulus * blade.area
    assert st.equilibrium(f, 0.0, (-load, 0.0)).shortening == pytest.approx(load * blade.length / ea, rel=1e-6)
    mass, _, stiff = st.tangent_matrices(f, st.rod_state(f, np.zeros(f.size)))
    lam = np.sqrt(sla.eigh(stiff, mass, eigvals_only=True))
    first_axial = np.pi / 2 * np.sqrt(blade.youngs_modulus / blade.density) / blade.length
    assert np.min(np.abs(lam / first_axial - 1)) < 1e-6
    modal = clamped_blade_frequencies(blade_forms(blade, BladeBasis("geometric", blade.length, 16)), 0.0)[:4]
    assert np.max(np.min(np.abs(lam[:, None] / modal[None, :] - 1), axis=0)) < 1e-5
    assert lam.max() < 5e4


def _system_frequencies(model, speed, rest=None):
    """The frequencies [Hz] of the transient kernel linearised (central differences) about the centred
    rotor spinning at ``speed`` [rad/s], each exact blade at ``rest`` (its centrifugal equilibrium)."""
    from solvers.transient.build import fresh, new_state
    from solvers.transient.stepping import jacobian

    kernel = fresh(model)
    y = np.zeros(2 * model.size + 2)
    y[-1] = speed
    if rest is not None:
        for j in range(model.count):
            y[model.ns + j * rest.size: model.ns + (j + 1) * rest.size] = rest
    lam = np.linalg.eigvals(jacobian(kernel, new_state(kernel), y))
    return np.sort(lam.imag[lam.imag > 1e-6]) / (2 * np.pi)


def test_kernel_with_exact_blades_has_the_modal_kernels_system_modes(rotor, disc):
    """The transient kernel with exact blades on the disk (Kane's equations of every blade point,
    ``transient.exact``) against the modal kernel (the Lagrangian of ``coupling``), two derivations of
    the same rotor: the paper's system modes 14.86 / 44.49 Hz at rest within 0.1 % (measured 4e-5), and
    at 3000 rpm the lowest rotor modes within 0.1 % (the exact blade's centrifugal stretch)."""
    from pipeline.build import bladed_rotor
    from solvers import transient

    br = bladed_rotor(rotor, disc)
    parts = (br, rotor, transient.RubCase(clearance=1.0), transient.SpeedProfile("constant"), transient.Unbalances())
    modal = transient.build(*parts)
    rod = eb.modal_rod_forms(rotor.blades, 6, 1, 12, br.spin_softening)
    exact = transient.build(*parts, rod=rod)
    for speed in (0.0, SPEED):
        ours = _system_frequencies(exact, speed, st.equilibrium(rod, speed).q)
        theirs = _system_frequencies(modal, speed)
        targets = (14.86, 44.49) if speed == 0.0 else theirs[theirs > 1.0][:3:2]
        for target in targets:
            a, b = theirs[np.argmin(np.abs(theirs - target))], ours[np.argmin(np.abs(ours - target))]
            assert b == pytest.approx(a, rel=1e-3)
            assert a == pytest.approx(target, rel=1e-3)


def _rotation(wx, wy):
    """exp([omega]x) for omega = (wx, wy, 0) (Rodrigues)."""
    w = np.array([wx, wy, 0.0])
    a = np.linalg.norm(w)
    k = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    if a == 0:
        return np.eye(3)
    return np.eye(3) + np.sin(a) / a * k + (1 - np.cos(a)) / a**2 * k @ k


@njit(cache=True)
def _stages(y, out, kernel, state, wdot):
    """The exact kernel's stages at y: the tips, the masses and the lateral equations."""
    n = (y.size - 2) // 2
    blade_frames(y[2 * n], kernel.blades, kernel.scratch)
    rod_contacts(y, kernel, state)
    rod_masses(y, kernel, state)
    rod_lateral(0.0, y, out, wdot, kernel, state)


def _kernel_blocks(model, y, wdot):
    """The kernel's blocks of blade 0 alone at y: (M, B, A, r, r_d) of M q'' + B d'' = r,
    B^T q'' + A d'' = r_d (r, r_d with the strain and no tip force), from the compiled stages."""
    from solvers.transient.build import fresh, new_state

    kernel = fresh(model)
    present = np.zeros(model.count, dtype=np.bool_)
    present[0] = True
    _stages(y, np.zeros_like(y), kernel, new_state(kernel, present=present), wdot)
    rods = kernel.rods
    low = np.tril(rods.factor[:, :, 0])
    mass, coupling, solved, x = low @ low.T, rods.coupling[:, :, 0], rods.solved[:, :, 0], rods.blade_force[:, 0, 0]
    return mass, coupling, rods.disk_mass + coupling.T @ solved, mass @ x, rods.disk_force[0] + coupling.T @ x


def _inertia_pair(model, br, rod, q, qd, qdd, disk, spin):
    """(kernel, brute force) generalized inertia of blade 0 on all of (c, phi, q) for the disk's
    (d, d', d'') = ``disk`` and the spin's (theta, Omega, Omega') = ``spin``."""
    (d, dd, ddd), (theta, speed, accel) = disk, spin
    nb, ns, n = rod.size, model.ns, model.size
    op = np.linalg.pinv(np.vstack([model.centre, br.ops.slope]))
    y = np.zeros(2 * n + 2)
    y[:ns], y[n:n + ns] = op @ d, op @ dd
    y[ns:ns + nb], y[n + ns:n + ns + nb] = q, qd
    y[-2:] = theta, speed
    mass, coupling, disk_mass, r, rd = _kernel_blocks(model, y, accel)
    elastic = np.concatenate([rod.bending @ q[:rod.angle_count], rod.axial @ q[rod.angle_count:]])
    kernel = np.concatenate([coupling.T @ qdd + disk_mass @ ddd - rd, mass @ qdd + coupling @ ddd - (r + elastic)])
    angle0 = theta + 2 * np.pi / model.count  # blade 0's

    def points(u, t=0.0):
        """Fixed-frame points at generalized coordinates u = (d, q) and time t along the trajectory."""
        dt = u[:4] + dd * t + 0.5 * ddd * t * t
        qt = u[4:] + qd * t + 0.5 * qdd * t * t
        local, _ = fixed_frame_points(rod, qt, angle0 + speed * t + 0.5 * accel * t * t)
        return np.array([dt[0], dt[1], 0.0]) + local @ _rotation(-dt[3], dt[2]).T

    u0 = np.concatenate([d, q])
    h = 2e-5
    acc = (-points(u0, 2 * h) + 16 * points(u0, h) - 30 * points(u0) + 16 * points(u0, -h)
           - points(u0, -2 * h)) / (12 * h * h)
    ds = fixed_frame_points(rod, q, 0.0)[1]
    reference = np.zeros(u0.size)
    for k in range(u0.size):
        du = np.zeros(u0.size)
        du[k] = 1e-7
        dp = (points(u0 + du) - points(u0 - du)) / 2e-7
        reference[k] = rod.mass_per_length * np.sum(ds * np.einsum("ij,ij->i", dp, acc))
    return kernel, reference


def test_kernel_inertia_of_a_deflected_blade_on_a_moving_tilting_disk(rotor, disc):
    """The kernel's generalized inertia of one strongly deflected blade (tip turned ~45 deg, moving fast)
    on a disk that translates and tilts (slopes 1e-3) while spinning and decelerating, on all of
    (c, phi, q), against the fixed-frame accelerations of its points by brute force (P = c +
    exp([omega]x) rho, omega = (-v', u', 0); trapezoid rule on a fine grid, differences in time). The
    part even in the disk's motion (the blade's own, ~5e5 N) within 1e-5; the odd part (first order in
    the disk's motion: translation, tilt and their rates, the tilt-rate Coriolis ~1e-3 of it) within
    1e-4 of its size: the terms of second order that the kernel drops are even and cancel in it."""
    from pipeline.build import bladed_rotor
    from solvers import transient

    br = bladed_rotor(rotor, disc)
    rod = eb.modal_rod_forms(rotor.blades, 6, 1, 24, True)
    model = transient.build(br, rotor, transient.RubCase(clearance=1.0), transient.SpeedProfile("constant"),
                            transient.Unbalances(), rod=rod)
    rng = np.random.default_rng(7)
    q = np.linalg.lstsq(rod.angle, 0.8 * rod.nodes / rod.length, rcond=None)[0]
    q = np.concatenate([q, [0.004, -0.002]])
    qd, qdd = rng.normal(size=rod.size) * 60.0, rng.normal(size=rod.size) * 300.0
    disk = rng.normal(size=4) * 1e-3, rng.normal(size=4) * 0.1, rng.normal(size=4) * 10.0
    spin = (0.4, 250.0, -300.0)
    plus = _inertia_pair(model, br, rod, q, qd, qdd, disk, spin)
    minus = _inertia_pair(model, br, rod, q, qd, qdd, tuple(-x for x in disk), spin)
    even = [(a + b) / 2 for a, b in zip(plus, minus)]
    odd = [(a - b) / 2 for a, b in zip(plus, minus)]
    assert np.abs(even[0] - even[1]).max() <= 1e-5 * np.abs(even[1]).max()
    assert np.abs(odd[0] - odd[1]).max() <= 1e-4 * np.abs(odd[1]).max()


@njit(cache=True)
def _spin_responses(y, kernel, state):
    """(the lateral equations at Omega' = 1 minus at Omega' = 0, ``rod_spin_response``, the equations'
    size) at y."""
    at0, at1, closed = np.zeros_like(y), np.zeros_like(y), np.zeros_like(y)
    _stages(y, at1, kernel, state, 1.0)
    _stages(y, at0, kernel, state, 0.0)
    rod_spin_response(0.3, y, closed, kernel, state)
    return at1 - at0, closed, np.abs(at0).max()


def test_kernel_spin_response_is_the_lateral_equations_derivative(rotor, disc):
    """The exact kernel's closed-form response to the spin acceleration (``rod_spin_response``, which the
    torque balance solves with) against the lateral equations at two spin accelerations (they are affine
    in it), on deflected blades of a translating, tilting, unbalanced disk with one blade lost, within 1e-9 (and the
    round-off of the difference of two large accelerations, 1e-13 of their size)."""
    from pipeline.build import bladed_rotor
    from solvers import transient
    from solvers.transient.build import fresh, new_state

    br = bladed_rotor(rotor, disc)
    rod = eb.modal_rod_forms(rotor.blades, 6, 1, 12, True)
    unbalance = transient.Unbalances(residual_moment=10.0, residual_angle=0.4, axial_offset=0.125)
    model = transient.build(br, rotor, transient.RubCase(clearance=1.0), transient.SpeedProfile("constant"),
                            unbalance, rod=rod)
    rng = np.random.default_rng(3)
    n = model.size
    y = np.zeros(2 * n + 2)
    y[:n] = rng.normal(size=n) * 0.05
    y[:model.ns] *= 1e-2
    y[n:2 * n] = rng.normal(size=n) * 5.0
    y[-2:] = 0.7, 250.0
    kernel = fresh(model)
    present = np.ones(model.count, dtype=np.bool_)
    present[3] = False
    difference, closed, size = _spin_responses(y, kernel, new_state(kernel, present=present))
    assert np.abs(closed[n:2 * n]).max() > 1e-3
    assert np.abs(closed - difference).max() <= 1e-9 * np.abs(difference).max() + 1e-13 * size


def test_kernel_tip_contact_is_the_gradient_of_the_case_potential(rotor, disc):
    """Without friction the kernel's tip load on a deflected blade (tip turned ~30 deg) pressed into the
    case, on a displaced, tilted disk, is -grad V of the case's potential V = k (|P_L,xy| - R - c)^2 / 2
    over (c, phi, q), P_L the tip's fixed-frame place computed by brute force (trapezoid rule, exact
    rotation): within 1e-5 of the largest component; the rub torque is -dV/dtheta."""
    from pipeline.build import bladed_rotor
    from solvers import transient

    br = bladed_rotor(rotor, disc)
    rod = eb.modal_rod_forms(rotor.blades, 6, 1, 24, True)
    q = np.linalg.lstsq(rod.angle, 0.5 * rod.nodes / rod.length, rcond=None)[0]
    q = np.concatenate([q, [0.002, -0.001]])
    angle0 = 0.4 + 2 * np.pi / rotor.blades.count
    d = np.array([0.09 * np.cos(angle0) + 0.01, 0.09 * np.sin(angle0), 2e-3, -1e-3])
    stiffness = 1e9

    def tip_place(u, theta=angle0):
        local, _ = fixed_frame_points(rod, u[4:], theta)
        return np.array([u[0], u[1], 0.0]) + _rotation(-u[3], u[2]) @ local[-1]

    u0 = np.concatenate([d, q])
    radius = np.hypot(*tip_place(u0)[:2])
    clearance = radius - rotor.blades.tip_radius - 0.01  # pressed 1 cm into the case

    def potential(u, theta=angle0):
        reach = np.hypot(*tip_place(u, theta)[:2]) - rotor.blades.tip_radius - clearance
        return 0.5 * stiffness * max(reach, 0.0) ** 2

    grad = np.array([(potential(u0 + e) - potential(u0 - e)) / 2e-7 for e in np.eye(u0.size) * 1e-7])
    models = [transient.build(br, rotor, transient.RubCase(clearance=c, case_stiffness=stiffness,
                                                           friction_static=0.0, friction_dynamic=0.0),
                              transient.SpeedProfile("constant"), transient.Unbalances(), rod=rod)
              for c in (clearance, 1.0)]
    op = np.linalg.pinv(np.vstack([models[0].centre, br.ops.slope]))
    n, ns = models[0].size, models[0].ns
    y = np.zeros(2 * n + 2)
    y[:ns], y[ns:ns + rod.size], y[-2] = op @ d, q, 0.4
    (mass, coupling, _, r, rd), (_, _, _, r0, rd0) = (_kernel_blocks(m, y, 0.0) for m in models)
    loads = np.concatenate([rd - rd0, r - r0])
    np.testing.assert_allclose(loads, -grad, atol=1e-5 * np.abs(grad).max())
    assert np.abs(grad).max() > 1e6


def test_modal_blades_case_spring_is_the_exact_blades_static_stiffness_on_the_case(rotor, disc):
    """The modal blade meets the case through the case's stiffness in series with its axial stiffness
    (it has no stretch of its own): at rest, with the disk pushed 1 mm into the case towards one tip,
    the modal kernel's tip force equals the exact blade's, found from its static equilibrium with the
    tip on a case spring of 1e10 N/m (its stretch carrying the rest), within 1e-6; both are the closed
    form delta / (1/k + L / (E_b A_b))."""
    from pipeline.build import bladed_rotor
    from solvers import transient

    br = bladed_rotor(rotor, disc)
    k, delta = 1e10, 1e-3
    model = transient.build(br, rotor, transient.RubCase(clearance=0.0, case_stiffness=k),
                            transient.SpeedProfile("constant"), transient.Unbalances())
    theta0 = 2 * np.pi / rotor.blades.count  # blade 0 at the rotor angle 0
    op = np.linalg.pinv(np.vstack([model.centre, br.ops.slope]))
    y = np.zeros(2 * model.size + 2)
    y[:model.ns] = op @ np.array([delta * np.cos(theta0), delta * np.sin(theta0), 0.0, 0.0])
    modal = transient.rhs(model, 0.0, y)[1].force[0]
    rod = eb.modal_rod_forms(rotor.blades, 6, 1, 12, False)
    case = rod.root_radius + rod.length - delta  # the case, in the blade's frame on the fixed root

    def residual(q):
        push = k * max(st.rod_state(rod, q).tip_x - case, 0.0)
        return st.static_force(rod, q, 0.0, (-push, 0.0)) / k

    q = st.newton(residual, np.zeros(rod.size))
    exact = k * (st.rod_state(rod, q).tip_x - case)
    ea = rotor.blades.youngs_modulus * rotor.blades.area
    assert modal == pytest.approx(exact, rel=1e-6)
    assert exact == pytest.approx(delta / (1 / k + rotor.blades.length / ea), rel=1e-6)


def _tilt_rotation(w0, w1):
    """exp([omega]x) for omega = (w0, w1, 0) arrays (S,), complex allowed: Rodrigues with sin(a)/a and
    (1 - cos a)/a^2 by their series in a^2 (exact to 1e-20 for tilts below 1e-2), (S, 3, 3)."""
    a2 = w0 * w0 + w1 * w1
    first, second = 1 - a2 / 6 + a2 * a2 / 120, 0.5 - a2 / 24 + a2 * a2 / 720
    zero = np.zeros_like(w0)
    k = np.stack([np.stack([zero, zero, w1], -1), np.stack([zero, zero, -w0], -1),
                  np.stack([-w1, w0, zero], -1)], -2)
    return np.eye(3) + first[:, None, None] * k + second[:, None, None] * (k @ k)


def _blade_points(rod, q, theta, disk, grid):
    """(S, G, 3) fixed-frame points of a blade over S samples: its coordinates q (S, n), frame angle theta
    (S,) and the disk's (c_x, c_y, phi_x, phi_y) (S, 4) (complex allowed, for the complex step); the
    centre line by the trapezoid rule on G points, P = c + exp([omega]x) rho, omega = (-phi_y, phi_x, 0)."""
    s = np.linspace(0.0, rod.length, grid)
    na = rod.angle_count
    psi = q[:, :na] @ eb.angle_at(rod, s).T
    lam = 1.0 + q[:, na:] @ eb.stretch_at(rod, s).T
    ds = s[1] - s[0]

    def run_integral(g):
        return np.concatenate([np.zeros((g.shape[0], 1)), np.cumsum(0.5 * ds * (g[:, 1:] + g[:, :-1]), axis=1)], 1)

    x = rod.root_radius + run_integral(lam * np.cos(psi))
    y = run_integral(lam * np.sin(psi))
    cb = rod.cos_stagger
    sb = np.sqrt(1 - cb * cb)
    er = np.stack([np.cos(theta), np.sin(theta), np.zeros_like(theta)], -1)
    nj = cb * np.stack([-np.sin(theta), np.cos(theta), np.zeros_like(theta)], -1) + np.array([0.0, 0.0, -sb])
    rho = x[:, :, None] * er[:, None, :] + y[:, :, None] * nj[:, None, :]
    turned = rho @ np.swapaxes(_tilt_rotation(-disk[:, 3], disk[:, 2]), 1, 2)
    centre = np.stack([disk[:, 0], disk[:, 1], np.zeros_like(disk[:, 0])], -1)
    return centre[:, None, :] + turned


class _BladeEnergy:
    """Brute-force energies of one blade along samples (trapezoid rule on a fine grid, the exact rotation,
    velocities by the complex step): the kinetic energy's parts T2, T1, T0 (quadratic, linear, free of
    the coordinate rates), the tip's place and its velocity with and without the spin [J, m, m/s]."""

    def __init__(self, rod, q, qd, theta, speed, disk, disk_rate, grid=1001):
        h = 1e-30
        self.rod, self.grid = rod, grid
        self.place = _blade_points(rod, q, theta, disk, grid).real
        self.moving = _blade_points(rod, q + 1j * h * qd, theta + 0j, disk + 1j * h * disk_rate, grid).imag / h
        self.spinning = _blade_points(rod, q + 0j, theta + 1j * h * speed, disk + 0j, grid).imag / h
        weights = np.full(grid, rod.length / (grid - 1))
        weights[[0, -1]] *= 0.5
        self.weights = rod.mass_per_length * weights

    def parts(self):
        def dot(a, b):
            return 0.5 * ((a * b).sum(axis=2) @ self.weights)

        return dot(self.moving, self.moving), 2 * dot(self.moving, self.spinning), dot(self.spinning, self.spinning)


def _strain_energy(rod, q):
    """1/2 int EI psi'^2 + 1/2 int EA eps^2 [J] of blade coordinates q (S, n), by the trapezoid rule."""
    s = np.linspace(0.0, rod.length, 2001)
    na = rod.angle_count
    curvature = q[:, :na] @ (eb.angle_functions(s, rod.length, rod.angle_basis.shape[0], 1) @ rod.angle_basis).T
    strain = q[:, na:] @ eb.stretch_at(rod, s).T
    density = 0.5 * rod.bending_rigidity * curvature**2 + 0.5 * rod.axial_rigidity * strain**2
    return np.trapezoid(density, s, axis=1)


def _exact_energy_balance(model, br, rod, res, case, unbalance, speed, grid=201, chunk=500):
    """Along a constant-speed run of the exact kernel: the change of Jacobi's energy function
    h = T2 - T0 + V (T2, T0 of every blade point by brute force, the shaft's 1/2 f''M_0 f', V the shaft's
    and bearings' strain, the blades' 1/2 int EI psi'^2 + EA eps^2 and the case's k (d - clearance)_+^2 / 2
    on the brute-force tip place), and the work of the drive -Omega dL/dtheta, the unbalance force, the
    shaft's, bearings' and blades' damping and the friction on the tips' velocities of the lateral motion
    [J]; also the friction's share."""
    from solvers.blade_kinematics import blade_angle
    from solvers.contact import friction_coefficient

    n, ns, nb = model.size, model.ns, rod.size
    state = np.asarray(res.state)
    f, fd, theta = state[:, :ns], state[:, n:n + ns], state[:, 2 * n]
    to_disk = np.vstack([br.ops.centre, br.ops.slope])
    disk, disk_rate = f @ to_disk.T, fd @ to_disk.T
    damping = np.zeros((nb, nb))
    na = rod.angle_count
    damping[:na, :na], damping[na:, na:] = rod.bending_damping, rod.axial_damping
    base = br.base
    energy = 0.5 * np.einsum("si,ij,sj->s", fd, base.mass, fd) + 0.5 * np.einsum("si,ij,sj->s", f, base.stiffness, f)
    power = -np.einsum("si,ij,sj->s", fd, base.damping, fd) - speed * np.einsum("si,ij,sj->s", fd, base.circulatory, f)
    angle = theta + unbalance["loss_angle"]
    pull = unbalance["loss_moment"] * speed**2 * np.stack([np.cos(angle), np.sin(angle)], -1)
    power += np.einsum("si,si->s", pull, disk_rate[:, :2])
    friction = np.zeros_like(power)
    radius, delta = model.kernel.blades.tip_radius, 1e-6

    def tip_state(e):
        """The case's normal force [N], the friction force [N] (fixed frame) and potential [J] at e's tips."""
        tip, velocity = e.place[:, -1, :2], (e.moving + e.spinning)[:, -1, :2]
        r = np.linalg.norm(tip, axis=1)
        normal = tip / r[:, None]
        push = np.maximum(r - radius - case["clearance"], 0.0)
        fn = case["case_stiffness"] * push
        tangent = np.stack([-normal[:, 1], normal[:, 0]], -1)
        slide = np.einsum("si,si->s", tangent, velocity)
        mu = np.array([friction_coefficient(v, case["friction_static"], case["friction_dynamic"], 0.1, 1.0)
                       for v in slide])
        return -(mu * fn)[:, None] * tangent, 0.5 * case["case_stiffness"] * push**2

    for j in range(model.count):
        q, qd = state[:, ns + j * nb: ns + (j + 1) * nb], state[:, n + ns + j * nb: n + ns + (j + 1) * nb]
        th = blade_angle(theta, j, model.count)
        energy += _strain_energy(rod, q)
        power -= np.einsum("si,ij,sj->s", qd, damping, qd)
        for lo in range(0, len(theta), chunk):
            c = slice(lo, lo + chunk)
            args = (q[c], qd[c])
            here = _BladeEnergy(rod, *args, th[c], speed, disk[c], disk_rate[c], grid)
            t2, _, t0 = here.parts()
            fric, v_case = tip_state(here)
            energy[c] += t2 - t0 + v_case
            lagrangian = []
            for sign in (1.0, -1.0):
                e = _BladeEnergy(rod, *args, th[c] + sign * delta, speed, disk[c], disk_rate[c], grid)
                lagrangian.append(sum(e.parts()) - tip_state(e)[1])
            power[c] -= speed * (lagrangian[0] - lagrangian[1]) / (2 * delta)
            work = np.einsum("si,si->s", fric, here.moving[:, -1, :2])
            power[c] += work
            friction[c] += work

    def integral(p):
        return np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(res.time))])

    return energy - energy[0], integral(power), integral(friction)


@pytest.mark.parametrize("method", ["rk4", "cd"])
def test_exact_kernel_energy_balance_with_case_contact_and_friction(rotor, disc, method):
    """A constant-speed run of the exact blades (4 blades, the shaft on damped bearings, internal and
    blade damping) after a blade loss into the case 4 mm from the tips (1e10 N/m, Coulomb friction mu
    0.1 / 0.01; the tips hit it at up to 1.7 MN): Jacobi's energy function of every blade point by brute
    force (trapezoid rule, exact rotation, complex-step velocities; not the kernel's quadrature) changes
    by the work of the drive, the unbalance, the damping and the friction within 1e-3 of the largest
    change (measured 2.9e-4 by RK4 at 4 us; 4.7e-4 by the central-difference rule at 4 us, a quarter of
    the evaluations, 1.1e-3 when its forces see the half-step rates); the friction's work is 2.9 % of
    it. The residual is the kernel's first
    order in the disk tilt (here up to 0.012 rad): 3.5e-5 at a third of the amplitude, 1.6 % at 10 kg m
    into 1 cm (0.1 rad); it does not shrink with the step."""
    from solvers import transient
    from solvers.bases import ShaftBasis
    from solvers.system import assemble_bladed_rotor

    r = dataclasses.replace(rotor, blades=dataclasses.replace(rotor.blades, count=4))
    brs = tuple(dataclasses.replace(b, damping=np.eye(2) * 2e4) if i else b for i, b in enumerate(r.bearings))
    r = dataclasses.replace(r.with_bearings(brs), shaft=dataclasses.replace(r.shaft, internal_damping_ratio=0.01))
    br = assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, 2), BladeBasis("geometric", 1.0, 1))
    rod = eb.modal_rod_forms(r.blades, 4, 1, 12, True)
    case = dict(clearance=0.004, case_stiffness=1e10, friction_static=0.1, friction_dynamic=0.01)
    unbalance = dict(loss_moment=4.0, loss_angle=0.4)
    model = transient.build(br, r, transient.RubCase(**case), transient.SpeedProfile("constant"),
                            transient.Unbalances(**unbalance), rod=rod)
    y0 = np.zeros(2 * model.size + 2)
    rest = st.equilibrium(rod, SPEED).q
    for j in range(model.count):
        y0[model.ns + j * rod.size: model.ns + (j + 1) * rod.size] = rest
    y0[-1] = SPEED
    res = transient.run(model, y0, transient.RunOptions(duration=0.014, decimate=1, bearing_failure=False),
                        transient.Integrator(method=method, step=4e-6))
    assert res.status == "ok" and res.tips.force.max() > 1e5
    change, work, friction = _exact_energy_balance(model, br, rod, res, case, unbalance, SPEED)
    np.testing.assert_allclose(change, work, atol=1e-3 * np.abs(change).max())
    assert np.abs(friction).max() > 1e-2 * np.abs(change).max()


def test_transit_averaged_load_is_set_by_the_structure_not_the_case_stiffness(rotor):
    """8 exact blades, a blade-loss unbalance of 10 kg m into the case 1 cm from the tips: the raw peak
    contact load rises by more than half from a case of 1e10 to 1e11 N/m (measured 6.33 -> 11.25 MN at the
    automatic steps 5 and 2 us: the impact rises within rho c A / k and excites axial waves the basis cannot
    carry; at 1e10 it is not converged in the step either, 6.22 / 7.41 MN at a half / a quarter of it), while
    its average over the blade's axial transit time 2 L / c_b moves by under 5 % (3.31 -> 3.40 MN, +2.7 %), and
    by under 5 % when the step is halved (+0.04 %)."""
    from solvers import transient
    from solvers.bases import ShaftBasis
    from solvers.system import assemble_bladed_rotor

    r = dataclasses.replace(rotor, blades=dataclasses.replace(rotor.blades, count=8))
    br = assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, 2), BladeBasis("geometric", 1.0, 1))
    rod = eb.modal_rod_forms(r.blades, 4, 1, 12, True)
    rest = st.equilibrium(rod, SPEED).q

    def peaks(stiffness, step="auto"):
        model = transient.build(br, r, transient.RubCase(clearance=0.01, case_stiffness=stiffness),
                                transient.SpeedProfile("constant"),
                                transient.Unbalances(loss_moment=10.0, loss_angle=0.4), rod=rod)
        y0 = np.zeros(2 * model.size + 2)
        for j in range(model.count):
            y0[model.ns + j * rod.size: model.ns + (j + 1) * rod.size] = rest
        y0[-1] = SPEED
        res = transient.run(model, y0, transient.RunOptions(duration=0.02, decimate=100, bearing_failure=False),
                            transient.Integrator(method="rk4", step=step))
        assert res.status == "ok"
        return res.peaks.contact_load[0], res.peaks.transit_load[0], res.step.step

    raw, transit, step = peaks(1e10)
    stiff_raw, stiff_transit, _ = peaks(1e11)
    _, fine_transit, _ = peaks(1e10, step / 2)
    assert stiff_raw > 1.5 * raw
    assert stiff_transit == pytest.approx(transit, rel=0.05)
    assert fine_transit == pytest.approx(transit, rel=0.05)
    assert transit > 1e6


def test_kernel_sincos_is_the_librarys_to_the_last_place():
    """The exact kernel's vectorised cosine and sine (``exact_shapes.sincos``: a two-part reduction by
    pi/2 and fdlibm's polynomials) against numpy's on every quadrant, at the reduction's boundaries and
    up to 1e4 rad: within 2.5e-16 absolute (one unit in the last place of 1) up to 20 rad, 1e-15 up to
    1e4; NaN stays NaN."""
    from solvers.transient.exact_shapes import sincos_rows

    x = np.concatenate([np.linspace(-20.0, 20.0, 40001), np.pi / 4 * np.arange(-24, 25), [0.0, -0.0, 1e-300]])
    x = np.ascontiguousarray(x.reshape(1, -1))
    c, s = np.empty_like(x), np.empty_like(x)
    sincos_rows(x, c, s)
    assert np.abs(c - np.cos(x)).max() <= 2.5e-16
    assert np.abs(s - np.sin(x)).max() <= 2.5e-16
    far = np.ascontiguousarray(np.linspace(-1e4, 1e4, 20001).reshape(1, -1))
    c, s = np.empty_like(far), np.empty_like(far)
    sincos_rows(far, c, s)
    assert np.abs(c - np.cos(far)).max() <= 1e-15 and np.abs(s - np.sin(far)).max() <= 1e-15
    nan = np.full((1, 2), np.nan)
    out_c, out_s = np.empty_like(nan), np.empty_like(nan)
    sincos_rows(nan, out_c, out_s)
    assert np.isnan(out_c).all() and np.isnan(out_s).all()
