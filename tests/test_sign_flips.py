"""Guards on the solver's signs and factors, each through a reference computed here and not by the
solver's own formula: closed forms (spinning Rayleigh shaft, Euler and Greenhill loads, Jeffcott rotors,
the Mathieu tongue), the independent Chebyshev beam of ``solvers.beam_reference``, and the matrix model
of ``solvers.transient.reference`` for the compiled transient kernel.

Each test's docstring names the flip it guards. Whirl senses are read here from the eigenvectors, with
U, V the complex amplitudes of the x and y coordinates: forward q+ = U + iV, backward q- = U - iV (the
spin is positive about +z, from x towards y). All units SI.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.linalg import null_space
from scipy.optimize import brentq
from scipy.special import mathieu_a, mathieu_b

from solvers import beam_reference, stability, transient
from solvers.bases import BladeBasis, ShaftBasis
from solvers.blades import blade_forms, clamped_blade_frequencies
from solvers.params import Bearing, Blades, Disk, Rotor, Shaft, Unbalance
from solvers.state_space import state_matrix
from solvers.system import assemble_bladed_rotor, assemble_shaft_disk
from solvers.transient.reference import matrix_rhs

#: a placeholder blade set: the shaft-only models below lump nothing into the disk (rigid_blades=False)
NO_BLADES = Blades(count=1, mass=1.0, area=1.0, second_moment=1.0, youngs_modulus=1.0, length=1.0,
                   root_radius=1.0, stagger=0.0)
#: a bare disk (no mass, no inertia): the shaft alone
NO_DISK = Disk(mass=0.0, diametral_inertia=0.0, polar_inertia=0.0, axial_length=0.0, outer_radius=1.0)
#: a solid steel shaft, 2 m long, 0.1 m in diameter
STEEL = Shaft.uniform(length=2.0, outer_radius=0.05, inner_radius=0.0, density=7800.0, youngs_modulus=2.0e11)


def _shaft_model(shaft: Shaft, basis: ShaftBasis, disk: Disk = NO_DISK, bearings=(), rotary_inertia=False):
    """The solver's shaft-disk-bearing model of a shaft alone (no blades lumped)."""
    rotor = Rotor(shaft=shaft, disk=disk, blades=NO_BLADES, bearings=tuple(bearings), unbalance=Unbalance(0.0))
    return assemble_shaft_disk(rotor, basis, rigid_blades=False, shaft_rotary_inertia=rotary_inertia)


def _held(model, stations=(), slopes=()) -> np.ndarray:
    """Orthonormal basis Z of the coordinates with (u, v) = 0 at ``stations`` and (u', v') = 0 at
    ``slopes`` [m]: exact supports (f = Z g) instead of penalty bearings."""
    rows = [model.station(z) for z in stations] + [model.slope(z) for z in slopes]
    return null_space(np.vstack(rows))


def _eigen(m, c, k, z=None):
    """Eigenvalues lambda with Im > 0 [1/s] of M f'' + C f' + K f = 0 (on f = Z g if given), ascending in
    Im, and their whirl (|q+|^2 - |q-|^2) / (|q+|^2 + |q-|^2) in [-1, 1] from the full eigenvectors."""
    if z is not None:
        m, c, k = (z.T @ a @ z for a in (m, c, k))
    lam, vec = sla.eig(state_matrix(m, c, k))
    shapes = vec[: m.shape[0]] if z is None else z @ vec[: m.shape[0]]
    u, v = shapes[0::2], shapes[1::2]
    fw = np.sum(np.abs(u + 1j * v) ** 2, axis=0)
    bw = np.sum(np.abs(u - 1j * v) ** 2, axis=0)
    keep = lam.imag > 0
    order = np.argsort(lam.imag[keep])
    return lam[keep][order], ((fw - bw) / (fw + bw))[keep][order]


# ------------------------------------------------------------------------------------------------
# 1, 2: the shaft's own gyroscopic term and its polar inertia I_p = 2 I_d
# ------------------------------------------------------------------------------------------------

def _rayleigh_whirl(shaft: Shaft, speed: float, mode: int) -> tuple[float, float]:
    """(forward, backward) whirl [rad/s] of mode ``mode`` of a spinning simply supported Rayleigh shaft:
    with W = sin(k z), k = mode pi / l exact, (rhoA + I_d k^2) w^2 -+ I_p Omega k^2 w - EI k^4 = 0,
    I_d = rhoA (r_o^2 + r_i^2) / 4 and I_p = 2 I_d for a circular section."""
    ro, ri = shaft.outer_radius, shaft.inner_radius
    rho_a = shaft.density * np.pi * (ro**2 - ri**2)
    i_d = rho_a * (ro**2 + ri**2) / 4.0
    ei = shaft.youngs_modulus * np.pi * (ro**4 - ri**4) / 4.0
    k = mode * np.pi / shaft.length
    me, g = rho_a + i_d * k**2, 2.0 * i_d * speed * k**2
    root = np.sqrt(g**2 + 4.0 * me * ei * k**4)
    return (g + root) / (2.0 * me), (-g + root) / (2.0 * me)


def test_spinning_simply_supported_shaft_whirl_split():
    """Flips 1 (sign of the shaft's gyroscopic I_p int W'W', system.shaft_gyroscopic) and 2 (I_p = I_d
    instead of 2 I_d): a spinning simply supported Rayleigh shaft without a disk (root slope free, exact
    pin supports) whirls at the closed form of ``_rayleigh_whirl``: forward rises, backward falls, by a
    split proportional to I_p. Flipping the sign swaps the senses, halving I_p halves the split."""
    shaft = STEEL.with_tube(length=1.0, outer_radius=0.1)
    model = _shaft_model(shaft, ShaftBasis("legendre", shaft.length, 10, root_slope="free"), rotary_inertia=True)
    z = _held(model, stations=(0.0, shaft.length))
    speed = 1.0e4
    lam, whirl = _eigen(*model.matrices(speed), z)
    assert np.all(np.abs(lam.real) < 1e-8 * lam.imag), "a conservative gyroscopic system"
    forward, backward = lam.imag[whirl > 0.99], lam.imag[whirl < -0.99]
    for mode in (1, 2):
        fw, bw = _rayleigh_whirl(shaft, speed, mode)
        rest = _rayleigh_whirl(shaft, 0.0, mode)[0]
        assert bw < rest < fw
        np.testing.assert_allclose(forward[mode - 1], fw, rtol=1e-7, err_msg=f"forward whirl of mode {mode}")
        np.testing.assert_allclose(backward[mode - 1], bw, rtol=1e-7, err_msg=f"backward whirl of mode {mode}")


# ------------------------------------------------------------------------------------------------
# 3: the axial load, steady P_0 in K_S and the pattern P int W'W' (tension positive)
# ------------------------------------------------------------------------------------------------

def _loaded_stiffness(route: str, shaft: Shaft, basis: ShaftBasis, load: float):
    """(model, K [N/m]) of the shaft under the axial load ``load`` [N] (tension +), as the steady P_0 of
    the shaft (K_S) or as the extra load on the axial_stiffness pattern of LinearModel.matrices."""
    if route == "steady":
        model = _shaft_model(replace(shaft, axial_load=load), basis)
        return model, model.matrices(0.0)[2]
    model = _shaft_model(shaft, basis)
    return model, model.matrices(0.0, axial_load=load)[2]


@pytest.mark.parametrize("route", ["steady", "pattern"])
@pytest.mark.parametrize("fraction", [0.5, -0.5])
def test_axial_load_pinned_pinned_frequencies(route, fraction):
    """Flip 3 (sign of P_0 in K_S, system.assemble_shaft_disk, and of the geometric pattern
    axial_stiffness, P int W'W'): a pinned-pinned Euler-Bernoulli shaft under the axial load P has the
    exact frequencies rhoA w^2 = EI k^4 + P k^2, k = j pi / l: tension (P > 0) stiffens, compression
    softens. P = +-P_E / 2, P_E = pi^2 EI / l^2."""
    ei, rho_a, ell = STEEL.bending_stiffness, STEEL.mass_per_length, STEEL.length
    load = fraction * np.pi**2 * ei / ell**2
    model, k = _loaded_stiffness(route, STEEL, ShaftBasis("legendre", ell, 10, root_slope="free"), load)
    z = _held(model, stations=(0.0, ell))
    w = np.sqrt(sla.eigh(z.T @ k @ z, z.T @ model.mass @ z, eigvals_only=True))[::2][:2]  # each a u, v pair
    kj = np.arange(1, 3) * np.pi / ell
    exact = np.sqrt((ei * kj**4 + load * kj**2) / rho_a)
    np.testing.assert_allclose(w, exact, rtol=1e-8, err_msg=f"P = {load:.4g} N (tension +)")


@pytest.mark.parametrize("route", ["steady", "pattern"])
def test_cantilever_euler_buckling_under_compression(route):
    """Flip 3 (as above): the clamped-free shaft buckles under the compression P_cr = pi^2 EI / (4 l^2)
    (Euler): the critical load of K(P) is compressive and equals P_cr, and there the lowest frequency is
    zero; under the same load in tension it is higher than at rest."""
    ei, ell = STEEL.bending_stiffness, STEEL.length
    p_cr = np.pi**2 * ei / (4.0 * ell**2)
    basis = ShaftBasis("legendre", ell, 10, include_translation=False)
    model0, k0 = _loaded_stiffness(route, STEEL, basis, 0.0)
    _, k1 = _loaded_stiffness(route, STEEL, basis, 1.0)
    mu = sla.eigh(k1 - k0, k0, eigvals_only=True)  # (K0 + P K1) x = 0  <=>  K1 x = -(1/P) K0 x
    critical = -1.0 / mu[np.argmax(np.abs(mu))]
    assert critical == pytest.approx(-p_cr, rel=1e-8), "the first critical load is Euler's, compressive"
    w2_rest = sla.eigh(k0, model0.mass, eigvals_only=True)[0]
    for load, check in ((-p_cr, lambda w2: abs(w2) < 1e-7 * w2_rest), (p_cr, lambda w2: w2 > 1.5 * w2_rest)):
        w2 = sla.eigh(_loaded_stiffness(route, STEEL, basis, load)[1], model0.mass, eigvals_only=True)[0]
        assert check(w2), f"lowest omega^2 = {w2:.6g} (rest {w2_rest:.6g}) under P = {load:.6g} N"


# ------------------------------------------------------------------------------------------------
# 4a: the torque term of the modal model
# ------------------------------------------------------------------------------------------------

def _greenhill_shape(kappa: float, ell: float, z: np.ndarray) -> np.ndarray:
    """u + iv of the clamped-clamped shaft buckled by the torque T = kappa EI: EI w'''' = i T w''' with
    w = w' = 0 at both ends gives w = -1 - i kappa z + (1 + i x - e^{ix})(z/l)^2 + e^{i kappa z}, x = kappa l,
    at tan(x/2) = x/2. (The Kirchhoff rod: the bending moment of a torque T e_z on the far end is
    EI r' x r'' = T (e_z - t t_z), i.e. EI w'' = i T w' + end forces: a right-handed helix for T > 0.)"""
    x = kappa * ell
    return -1.0 - 1j * kappa * z + (1.0 + 1j * x - np.exp(1j * x)) * (z / ell) ** 2 + np.exp(1j * kappa * z)


def test_greenhill_clamped_clamped_torque_buckling():
    """Flip 4a (sign of the torque term T K_T in LinearModel.matrices / the torque operator): a shaft
    clamped at both ends (exact supports, so the operator's end term drops out) buckles under Greenhill's
    torque T_cr = x EI / l, tan(x/2) = x/2 (x = 8.9868), into the helix of ``_greenhill_shape``, whose
    hand follows the torque's sign (T > 0: the moment +T e_z on the shaft's end at z = l, Eq. 20's
    +T v''' in the u equation). A flipped sign gives the same |T_cr| but the mirror helix."""
    ei, ell = STEEL.bending_stiffness, STEEL.length
    model = _shaft_model(STEEL, ShaftBasis("legendre", ell, 14, include_translation=False))
    z = _held(model, stations=(ell,), slopes=(ell,))
    k0 = z.T @ model.matrices(0.0, torque=0.0)[2] @ z
    k1 = z.T @ model.matrices(0.0, torque=1.0)[2] @ z - k0
    mu = sla.eigvals(k1, k0)
    mu = mu[np.abs(mu.imag) <= 1e-9 * np.abs(mu).max()].real
    t_cr = 1.0 / np.abs(mu).max()
    x = 2.0 * brentq(lambda y: np.tan(y) - y, 4.4, 4.6)
    assert t_cr == pytest.approx(x * ei / ell, rel=1e-7), "Greenhill's critical torque, clamped-clamped"
    _, vec = np.linalg.eigh(0.5 * ((k0 + t_cr * k1) + (k0 + t_cr * k1).T))
    f = z @ vec[:, 0]
    zs = np.linspace(0.0, ell, 41)
    w = (f[0::2] + 1j * f[1::2]) @ model.basis.evaluate(zs, 0)
    ref = _greenhill_shape(t_cr / ei, ell, zs)
    residual = np.linalg.norm(w - (np.vdot(ref, w) / np.vdot(ref, ref)) * ref) / np.linalg.norm(w)
    assert residual < 1e-5, f"the buckled shape is not the right-handed Greenhill helix (residual {residual:.3g})"


# ------------------------------------------------------------------------------------------------
# 5a, 8a: Jeffcott rotors: cross-coupled bearing stiffness, shaft internal damping
# ------------------------------------------------------------------------------------------------

DISK_MASS = 100.0


def _jeffcott(zeta: float = 0.0, bearing: Bearing | None = None):
    """A 100 kg disk (no rotary inertia) on a clamped-free shaft of 1 kg: (model, m, k) with the
    Jeffcott mass m = M_D + (33/140) m_s (Rayleigh's tip-mass correction) and stiffness k = 3 EI / l^3 [N/m]."""
    shaft = STEEL.with_tube(density=STEEL.density / STEEL.mass, internal_damping_ratio=zeta)
    disk = replace(NO_DISK, mass=DISK_MASS)
    model = _shaft_model(shaft, ShaftBasis("legendre", shaft.length, 3, include_translation=False), disk,
                         () if bearing is None else (bearing,))
    return model, DISK_MASS + 33.0 / 140.0 * shaft.mass, 3.0 * shaft.bending_stiffness / shaft.length**3


def test_cross_coupled_bearing_destabilises_forward_whirl():
    """Flip 5a (k_xy and k_yx swapped in bearings.bearing_stiffness): the disk on a bearing with the
    stiffness [[k_b, q], [-q, k_b]] and damping c: in z = u + iv, m z'' + c z' + (k + k_b - i q) z = 0.
    With q > 0 the forward root s = i w + q w / (2 k) - c / (2 m) + ... grows; the backward mode decays
    at the conjugate of the other root. Swapping k_xy, k_yx makes the backward mode the growing one."""
    probe_m, probe_k = _jeffcott()[1:]
    kb, c = probe_k, 0.01 * 2.0 * np.sqrt(2.0 * probe_k * probe_m)
    q = 0.05 * (probe_k + kb)
    bearing = Bearing(position=STEEL.length, stiffness=np.array([[kb, q], [-q, kb]]), damping=c * np.eye(2))
    model, m, k = _jeffcott(bearing=bearing)
    lam, whirl = _eigen(*model.matrices(0.0))
    roots = np.roots([m, c, k + kb - 1j * q])
    fw, bw = roots[np.argmax(roots.imag)], np.conj(roots[np.argmin(roots.imag)])  # bw: z ~ e^{-i w t}
    grow, decay = np.argmin(np.abs(lam - fw)), np.argmin(np.abs(lam - bw))
    assert fw.real > 0 > bw.real
    assert lam[grow] == pytest.approx(fw, rel=1e-5) and lam[decay] == pytest.approx(bw, rel=1e-5)
    assert whirl[grow] > 0.99, f"the growing mode (Re = {lam[grow].real:.4g} 1/s) must whirl forward: {whirl[grow]:.3f}"
    assert whirl[decay] < -0.99, f"the decaying mode must whirl backward: {whirl[decay]:.3f}"


def test_internal_damping_onset_and_forward_whirl():
    """Flip 8a (sign of the internal damping's circulatory term, system.internal_circulatory): the
    Jeffcott rotor with rotating damping c_i (the shaft's 2 zeta H int W''W'', H = l^2/pi^2 sqrt(EI rhoA)
    of Eq. 19, so c_i = 2 zeta H k / EI) and stationary damping c_e (a damper at the disk):
    m z'' + (c_i + c_e) z' + (k - i Omega c_i) z = 0. Below Omega = w_n (1 + c_e / c_i) every mode decays;
    above it the forward mode grows at the closed-form root. A flipped sign makes the backward mode grow."""
    _, m, k = _jeffcott()
    wn = np.sqrt(k / m)
    ci, ce = 0.05 * 2.0 * np.sqrt(k * m), 0.02 * 2.0 * np.sqrt(k * m)
    shaft = STEEL.with_tube(density=STEEL.density / STEEL.mass)
    h = shaft.length**2 / np.pi**2 * np.sqrt(shaft.bending_stiffness * shaft.mass_per_length)
    zeta = ci * shaft.bending_stiffness / (2.0 * h * k)
    model, _, _ = _jeffcott(zeta, Bearing(position=STEEL.length, stiffness=np.zeros((2, 2)), damping=ce * np.eye(2)))
    onset = wn * (1.0 + ce / ci)

    def growth(speed):
        return sla.eigvals(state_matrix(*model.matrices(speed))).real.max()

    assert growth(0.9 * onset) < 0, "below the onset every mode decays"
    assert brentq(growth, 0.5 * onset, 1.5 * onset, xtol=1e-12) == pytest.approx(onset, rel=1e-5)
    speed = 1.1 * onset
    lam, whirl = _eigen(*model.matrices(speed))
    i = np.argmax(lam.real)
    roots = np.roots([m, ci + ce, k - 1j * speed * ci])  # z = u + iv ~ e^{st}; forward: Im s > 0
    assert lam[i] == pytest.approx(roots[np.argmax(roots.imag)], rel=1e-5)
    assert whirl[i] > 0.99, f"above the onset the growing mode must whirl forward: whirl {whirl[i]:.3f}"


# ------------------------------------------------------------------------------------------------
# 6a, 6c: spin softening of the blades
# ------------------------------------------------------------------------------------------------

SPEED = 100 * np.pi


@pytest.mark.parametrize("softening", [True, False])
def test_collective_blade_modes_against_the_chebyshev_beam(rotor, softening):
    """Flip 6a (sign of the spin softening -Omega^2 cos^2(beta) rhoA eta^2 in BladedRotor.parts): the
    collective (0-nodal-diameter) modes of the coupled rotor in multi-blade coordinates do not move the
    disk, so they are the rotating cantilever's in-plane modes: the independent Chebyshev collocation of
    the strong form (beam_reference) with kappa = cos^2(beta) (0 without softening), within 0.05 %."""
    r = replace(rotor, blades=replace(rotor.blades, count=3))
    br = assemble_bladed_rotor(r, ShaftBasis("legendre", r.shaft.length, 2),
                               BladeBasis("geometric", r.blades.length, 4), spin_softening=softening)
    lm = br.linear_model("coleman")
    idx = [i for i, name in enumerate(lm.names) if name.startswith("B0_")]
    m, c, k = (a[np.ix_(idx, idx)] for a in lm.matrices(SPEED))
    lam = sla.eigvals(state_matrix(m, c, k))
    ours = np.sort(lam.imag[lam.imag > 0])[:2]
    kappa = np.cos(r.blades.stagger) ** 2 if softening else 0.0
    ref = beam_reference.rotating_cantilever_frequencies(beam_reference.RotatingBeam.of(r.blades), SPEED,
                                                         kappa=kappa, count=2)
    np.testing.assert_allclose(ours, ref, rtol=5e-4)


def test_clamped_blade_with_softening_against_the_chebyshev_beam(rotor):
    """Flip 6c (sign of the softening in blades.clamped_blade_stiffness, the blade alone of Table 4 and the
    case-load Hill problem): the same Chebyshev reference with kappa = cos^2(beta), within 0.05 %."""
    blades = rotor.blades
    forms = blade_forms(blades, BladeBasis("geometric", blades.length, 4))
    ours = clamped_blade_frequencies(forms, SPEED, spin_softening=True)[:2]
    ref = beam_reference.rotating_cantilever_frequencies(beam_reference.RotatingBeam.of(blades), SPEED,
                                                         kappa=np.cos(blades.stagger) ** 2, count=2)
    np.testing.assert_allclose(ours, ref, rtol=5e-4)


# ------------------------------------------------------------------------------------------------
# 7: the harmonic balance (Hill's method with half harmonics)
# ------------------------------------------------------------------------------------------------

def _tongue(eps: float, c: float) -> tuple[float, float]:
    """Edges of the first instability tongue of x'' + c x' + (delta + eps cos t) x = 0 by the solver's
    harmonic balance (growth rate above a threshold far below the tongue's rates)."""
    def rate(delta):
        lam = stability.hill_exponents(np.eye(1), c * np.eye(1), delta * np.eye(1), -eps * np.eye(1), 1.0,
                                       harmonics=10)
        assert lam.size, f"no characteristic exponent in the strip |Im| <= nu/2 at delta = {delta:.4g}"
        return lam.real.max() - 1e-7

    for delta in (0.05, 0.6):
        assert rate(delta) < 0, f"outside the first tongue (delta = {delta}) it must not grow: {rate(delta):.4g} 1/s"
    assert rate(0.25) > 0, f"at delta = 1/4, inside the first tongue, it must grow: {rate(0.25):.4g} 1/s"
    return brentq(rate, 0.05, 0.25, xtol=1e-12), brentq(rate, 0.25, 0.6, xtol=1e-12)


def test_undamped_mathieu_tongue_edges():
    """Flip 7 (the half-harmonic shift s = i k nu / 2 in stability.hill_exponents, its s^2 M term): the
    undamped first tongue of x'' + (delta + eps cos t) x = 0 lies between Mathieu's characteristic values
    a_1(q) / 4 and b_1(q) / 4, q = -2 eps (scipy.special; t = 2 tau), i.e. 1/4 -+ eps/2 - eps^2/8 + ..."""
    eps = 0.2
    lo, hi = _tongue(eps, 0.0)
    exact = sorted((mathieu_a(1, -2 * eps) / 4.0, mathieu_b(1, -2 * eps) / 4.0))
    np.testing.assert_allclose((lo, hi), exact, rtol=1e-7, atol=0)
    assert (lo, hi) == pytest.approx((0.25 - eps / 2, 0.25 + eps / 2), abs=eps**2 / 4)


def test_damped_mathieu_tongue_edges():
    """Flip 7 (the shift's sign in one of the damping terms of the shifted blocks, (C + 2 s M) lambda and
    s C, which a consistent shift of lambda by s = i k nu / 2 must carry alike): the damped first tongue of
    x'' + c x' + (delta + eps cos t) x = 0 has the edges 1/4 -+ sqrt(eps^2 - c^2) / 2 + O(eps^2) (from the
    harmonic balance of cos(t/2), sin(t/2)); outside it every solution decays."""
    eps, c = 0.2, 0.1
    lo, hi = _tongue(eps, c)
    half = 0.5 * np.sqrt(eps**2 - c**2)
    assert (lo, hi) == pytest.approx((0.25 - half, 0.25 + half), abs=eps**2 / 4)
    assert hi - lo == pytest.approx(2 * half, rel=0.02)


# ------------------------------------------------------------------------------------------------
# 4b, 5b, 6b, 8b: the compiled transient kernel against the matrix model
# ------------------------------------------------------------------------------------------------

def _cross_coupled(bearings):
    """Each bearing made anisotropic with unequal cross-coupling: S = k [[1, 0.3], [-0.1, 0.7]], and
    D = [[2e4, 3e3], [-1e3, 1e4]] N s/m."""
    return tuple(replace(b, stiffness=b.stiffness[0, 0] * np.array([[1.0, 0.3], [-0.1, 0.7]]),
                         damping=np.array([[2e4, 3e3], [-1e3, 1e4]])) for b in bearings)


#: name -> (shaft changes, cross-coupled bearings, spin softening)
FEATURES = {
    "torque": (dict(torque=2.0e5), False, False),
    "cross_coupled_bearings": ({}, True, False),
    "spin_softening": ({}, False, True),
    "internal_damping_and_axial_load": (dict(internal_damping_ratio=0.01, axial_load=-1.0e5), False, False),
    "all": (dict(torque=2.0e5, internal_damping_ratio=0.01, axial_load=-1.0e5), True, True),
}


@pytest.mark.parametrize("feature", list(FEATURES))
def test_compiled_kernel_matches_the_matrix_model_with_every_term_on(rotor, feature):
    """Flips 4b (sign of the shaft torque in the kernel, lateral.shaft_forces), 5b (k_xy, k_yx swapped in
    the kernel's bearing forces), 6b (sign of the kernel's spin softening, lateral.blade_stiffness), 8b
    (sign of the kernel's internal-damping circulatory force): the compiled right-hand side at a random
    state equals the one assembled from BladedRotor.parts (transient.reference.matrix_rhs) with a nonzero
    torque T_0, anisotropic cross-coupled bearings, spin softening, internal damping, P_0 (unlike
    test_transient, where all are off); matrix_rhs's torque term is the modal model's T_0 K_T (whose sign
    the Greenhill test guards)."""
    changes, coupled, softening = FEATURES[feature]
    r = replace(rotor, blades=replace(rotor.blades, count=4), shaft=rotor.shaft.with_tube(**changes))
    if coupled:
        r = r.with_bearings(_cross_coupled(r.bearings))
    br = assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, 3), BladeBasis("geometric", 1.0, 2),
                               spin_softening=softening)
    decel = 25.0
    tm = transient.build(br, r, transient.RubCase(clearance=10.0),
                         transient.SpeedProfile("constant_deceleration", deceleration=decel), transient.Unbalances())
    rng = np.random.default_rng(3)
    n = tm.size
    y = np.concatenate([rng.normal(size=n) * 1e-3, rng.normal(size=n) * 1e-1, [0.7, 280.0]])
    ours, _ = transient.rhs(tm, 0.5, y)
    ref = matrix_rhs(br, y, -decel)
    np.testing.assert_allclose(ours, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max(), err_msg=feature)


# ---------------------------------------------------------------------------------------------
# The torque's end term: a cantilever under an axial end torque and an end force
# ---------------------------------------------------------------------------------------------


def _torqued_cantilever_deflection(ei: float, ell: float, torque: float, force: complex, z_end: float) -> complex:
    """w(z_end) [m], w = u + iv, of a clamped-free rod (EI [N m^2], length l [m]) under the axial end
    torque T [N m] (moment T e_z at z = l, fixed in direction) and the lateral end force F [N] (complex):
    the rod's statics give the bending moment EI w'' = iT w' + (l - z) F at every section, so with
    k = T/EI the slope p = w' solves p' - ik p = (l - z) F / EI, p(0) = 0 (closed form), and w is its
    integral (Gauss-Legendre, 400 points)."""
    k = torque / ei
    x, weights = np.polynomial.legendre.leggauss(400)
    z, weights = 0.5 * z_end * (x + 1.0), 0.5 * z_end * weights
    slope = ((ell - z) * (np.exp(1j * k * z) - 1.0) / (1j * k) + np.exp(1j * k * z) * (z / (1j * k) + 1.0 / k**2)
             - 1.0 / k**2)
    return complex(force / ei * np.sum(weights * slope))


@pytest.mark.parametrize("kl", [0.8, 2.0])
def test_a_torqued_cantilever_deflects_as_the_rod_statics_say(rotor, kl):
    """The torque's end term (shaft.torque_operator): a shaft clamped at z = 0 (a 1e14 N/m bearing on the
    clamped Legendre basis), an axial end torque T = kl EI / l and an end force; the static deflection at
    mid-span and at the tip equals the closed form of the torqued rod (to 1e-6). The paper's end term
    -W_n'(l) W_m'(l) misses it by 80-140 %, the torque's sign flipped by 50-90 %, the operator transposed
    by 20-50 % at mid-span."""
    from solvers.params import Bearing

    r = rotor.with_bearings((Bearing(position=0.0, stiffness=np.eye(2) * 1e14),))
    ell, ei = r.shaft.length, r.shaft.youngs_modulus * r.shaft.second_moment
    model = assemble_shaft_disk(r, ShaftBasis("legendre", ell, 16), rigid_blades=True)
    torque, force = kl * ei / ell, np.array([1e5, 3e4])
    tip = model.station(ell)
    q = np.linalg.solve(model.matrices(0.0, torque=torque)[2], tip.T @ force)
    for z in (ell / 2, ell):
        u, v = model.station(z) @ q
        exact = _torqued_cantilever_deflection(ei, ell, torque, complex(*force), z)
        assert abs(u + 1j * v - exact) < 1e-6 * abs(exact), f"z = {z:.3f} m: {u + 1j * v} vs {exact}"
