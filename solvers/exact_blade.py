"""A geometrically exact, axially extensible blade: the extensible elastica (Reissner's rod without
shear) in the plane of the blade axis e_r and its stagger normal n_j, spinning with the rotor.

The blade's centre line from the root (radius r) is described by its tangent angle psi(s) and stretch
lambda(s) = 1 + eps(s) over the undeformed arc length s in [0, L]:

    X(s) = r + int_0^s lambda cos(psi) ds',   Y(s) = int_0^s lambda sin(psi) ds'

(X along e_r, Y along n_j = cos(beta) e_t - sin(beta) e_z), with psi = sum_k a_k phi_k(s)
(Legendre combinations vanishing at the clamped root, ``angle_functions``; polynomials converge
spectrally both for the vibration modes and for the elastica, while the modal blade's functions Y_k'
converge as 1/n^2 in large deflection and the buckling modes sin((2k-1) pi s / 2L) as 1/n^3 in the
vibration modes) and eps = sum_k e_k E_k(s) (shifted Legendre polynomials, E_0 = 1); the transient uses
a reduced basis of these (``modal_rod_forms``). Rotations and stretch are exact: nothing is expanded in
the deflection.

Energies (per blade; rho A, EI, EA uniform):

    strain      U = 1/2 int EI psi'^2 ds + 1/2 int EA eps^2 ds                 (quadratic in q)
    kinetic     T = 1/2 int rho A [X'^2 + Y'^2 + 2 Omega c_b (X Y' - Y X') + Omega^2 (X^2 + c_b^2 Y^2)] ds

with ' the time rate in the blade frame, c_b = cos(beta): the frame spins at Omega about the shaft
axis, whose components along the blade plane are Omega c_b (about the chord) and -Omega s_b (about
n_j, out of plane). T gives the Coriolis coupling, the centrifugal load (the centrifugal stiffening of
the modal blade comes out of it by itself, as the shortening's work), the in-plane spin softening
Omega^2 c_b^2 Y^2 (``spin_softening`` False drops it, as the paper does) and the Omega' load
-rho A Omega' c_b X. Without deflection the equations linearise to the modal blade's (``blades``),
apart from the stretch (the blade lengthens by int T / EA under its centrifugal tension).

Lagrange's equations are M(q) q'' = f(q, q', Omega, Omega', F): the configuration-dependent mass
M = int rho A J^T J (J = d(X, Y)/dq) and the generalized forces of every other term. Both are built
by quadrature on Q Gauss points: the positions by the spectral integration matrix I (int_0^{s_p} g =
sum_q I_pq g(s_q), exact for polynomials of degree < Q), the generalized forces of the loads per unit
length g(s) through their tails G(s) = int_s^L g + F_tip (f_k = int dt/dq_k . G, t the tangent), so
that nothing of size Q^2 n is formed except the mass.

Units: SI; a_k [rad per unit function value], e_k [-]; forces [N]."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.linalg as sla
from numba import njit
from numpy.polynomial import legendre

from .blades import critical_damping
from .params import Blades

#: the transient's blade models: the modal blade (``blades``) and this one
BLADE_MODELS = ("modal", "exact")


class RodForms(NamedTuple):
    """One blade's constant arrays (the kernel reads them as they are).

    nodes s_q (Q,) [m] and weights w_q (Q,) [m] of the Gauss rule on [0, L]; integral I (Q, Q) [m]:
    int_0^{s_p} g = sum_q I_pq g(s_q); tail (Q, Q) [m]: int_{s_p}^L g = sum_q tail_pq g(s_q);
    angle A (Q, n_a): the angle functions at the points [-]; stretch E (Q, n_e) = E_k(s_q) [-]; bending
    EI int phi'phi'^T
    [N m]; axial EA int E E^T [N m]; bending_damping, axial_damping (Kelvin-Voigt, the modal blade's
    retardation time 2 zeta_b C_c / EI) [N m s]; mass_kernel rho A I^T diag(w) I (Q, Q) [kg m]
    (M = D^T mass_kernel D); mass_per_length rho A [kg/m]; root_radius r [m]; length L [m]; cos_stagger
    c_b; spin_softening (keep Omega^2 c_b^2 Y^2); bending_rigidity EI [N m^2], axial_rigidity EA [N];
    tip_angle (n_a,): psi(L) = tip_angle . a; angle_basis (n_raw, n_a) and stretch_basis (n_raw_e, n_e): the
    functions as combinations of the Legendre ``angle_functions`` and ``stretch_functions``
    (``angle_at``, ``stretch_at``)."""

    nodes: np.ndarray
    weights: np.ndarray
    integral: np.ndarray
    tail: np.ndarray
    angle: np.ndarray
    stretch: np.ndarray
    bending: np.ndarray
    axial: np.ndarray
    bending_damping: np.ndarray
    axial_damping: np.ndarray
    mass_kernel: np.ndarray
    mass_per_length: float
    root_radius: float
    length: float
    cos_stagger: float
    spin_softening: bool
    bending_rigidity: float
    axial_rigidity: float
    tip_angle: np.ndarray
    angle_basis: np.ndarray
    stretch_basis: np.ndarray

    @property
    def angle_count(self) -> int:
        return self.angle.shape[1]

    @property
    def size(self) -> int:
        """Coordinates per blade n_a + n_e."""
        return self.angle.shape[1] + self.stretch.shape[1]


def integration_matrix(x: np.ndarray) -> np.ndarray:
    """(Q, Q) I with int_{-1}^{x_p} g dx = sum_q I_pq g(x_q) for every polynomial g of degree < Q, on the
    nodes x (Q,) in [-1, 1]: the integrals of the Lagrange polynomials through the nodes."""
    q = x.size
    vander = legendre.legvander(x, q - 1)  # V_qj = P_j(x_q)
    integrated = np.empty((q, q))
    for j in range(q):
        unit = np.zeros(q)
        unit[j] = 1.0
        integrated[:, j] = legendre.legval(x, legendre.legint(unit, lbnd=-1.0))
    return integrated @ np.linalg.inv(vander)


def angle_functions(s: np.ndarray, length: float, count: int, derivative: int = 0) -> np.ndarray:
    """(len(s), count) the ``derivative``-th derivative [1/m^d] of the angle functions phi_k(s), k = 1..n_a:
    with x = 2 s / L - 1, phi_1 = P_1 + P_0 = 1 + x and phi_k = P_k - P_(k-2) (Legendre; every one
    vanishes at the clamped root x = -1; degree k)."""
    x = 2.0 * np.atleast_1d(np.asarray(s, float)) / length - 1.0
    out = np.empty((x.size, count))
    for k in range(1, count + 1):
        coef = np.zeros(k + 1)
        coef[k] = 1.0
        coef[k - 2 if k >= 2 else 0] -= 1.0 if k >= 2 else -1.0
        out[:, k - 1] = legendre.legval(x, legendre.legder(coef, derivative)) * (2.0 / length) ** derivative
    return out


def stretch_functions(s: np.ndarray, length: float, count: int) -> np.ndarray:
    """(len(s), count) E_k(s) = P_k(2 s / L - 1), the shifted Legendre polynomials (E_0 = 1: uniform
    strain)."""
    return legendre.legvander(2.0 * s / length - 1.0, count - 1)


def rod_forms(blades: Blades, angle_count: int, stretch_count: int, points: int, spin_softening: bool,
              angle_basis: np.ndarray | None = None, stretch_basis: np.ndarray | None = None) -> RodForms:
    """The exact blade's constant arrays.

    Args:
        blades: the blades (SI).
        angle_count: n_a >= 1 Legendre angle functions phi_k (``angle_functions``).
        stretch_count: n_e >= 1 Legendre stretch functions E_k (``stretch_functions``).
        points: Q Gauss points along the blade (>= 2).
        spin_softening: keep the in-plane Omega^2 c_b^2 Y^2 of the kinetic energy.
        angle_basis: (n_a, K_a) the angle functions as combinations of the phi_k (None: the phi_k).
        stretch_basis: (n_e, K_e) the stretch functions as combinations of the E_k (None: the E_k).

    Returns:
        The ``RodForms``."""
    if angle_count < 1 or stretch_count < 1 or points < 2:
        raise ValueError(f"exact blade needs angle_count, stretch_count >= 1 and points >= 2, got "
                         f"{angle_count}, {stretch_count}, {points}")
    ell = blades.length
    ta = np.eye(angle_count) if angle_basis is None else np.asarray(angle_basis, float)
    te = np.eye(stretch_count) if stretch_basis is None else np.asarray(stretch_basis, float)
    x, w = legendre.leggauss(points)
    s, w = 0.5 * ell * (x + 1.0), 0.5 * ell * w
    integral = 0.5 * ell * integration_matrix(x)
    tail = w[None, :] - integral
    angle = angle_functions(s, ell, angle_count) @ ta
    curvature = angle_functions(s, ell, angle_count, 1) @ ta
    stretch = stretch_functions(s, ell, stretch_count) @ te
    ei, ea = blades.bending_stiffness, blades.youngs_modulus * blades.area
    bending = ei * (curvature.T * w) @ curvature
    axial = ea * (stretch.T * w) @ stretch
    retardation = 2.0 * blades.damping_ratio * critical_damping(blades) / ei
    rho_a = blades.mass_per_length
    return RodForms(nodes=s, weights=w, integral=integral, tail=tail, angle=angle, stretch=stretch,
                    bending=bending, axial=axial, bending_damping=retardation * bending,
                    axial_damping=retardation * axial, mass_kernel=rho_a * (integral.T * w) @ integral,
                    mass_per_length=float(rho_a), root_radius=float(blades.root_radius), length=float(ell),
                    cos_stagger=float(np.cos(blades.stagger)), spin_softening=bool(spin_softening),
                    bending_rigidity=float(ei), axial_rigidity=float(ea),
                    tip_angle=angle_functions(ell, ell, angle_count)[0] @ ta, angle_basis=ta, stretch_basis=te)


def angle_at(forms: RodForms, s: np.ndarray) -> np.ndarray:
    """(len(s), n_a) the blade's angle functions at the arc lengths s [m]."""
    return angle_functions(s, forms.length, forms.angle_basis.shape[0]) @ forms.angle_basis


def stretch_at(forms: RodForms, s: np.ndarray) -> np.ndarray:
    """(len(s), n_e) the blade's stretch functions at the arc lengths s [m]."""
    return stretch_functions(np.atleast_1d(s), forms.length, forms.stretch_basis.shape[0]) @ forms.stretch_basis


#: Legendre functions of the reference space from which the blade's modes are taken, and its points
REFERENCE_FUNCTIONS, REFERENCE_POINTS = 20, 32


def modal_rod_forms(blades: Blades, bending_modes: int, axial_modes: int, points: int,
                    spin_softening: bool) -> RodForms:
    """The exact blade on a reduced basis: the ``bending_modes`` lowest bending modes (in slope) and the
    ``axial_modes`` lowest axial modes of the blade at rest, computed in the Legendre space of
    REFERENCE_FUNCTIONS functions, each set with the static shape of a tip load added (residual
    flexibility): psi = L s - s^2/2 of a tip shear and the uniform strain of a tip thrust. Rotations and
    stretch stay exact; the basis only leaves out the Legendre space's highest Ritz modes, which set an
    explicit method's step (8 Legendre angle functions reach 2.0e5 rad/s, 6 modes and the static shape
    4.3e4 rad/s) and carry nothing the rub excites.

    Args:
        blades: the blades (SI).
        bending_modes: K_b >= 1 bending modes (K_b + 1 angle functions).
        axial_modes: K_e >= 0 axial modes (K_e + 1 stretch functions).
        points: Q Gauss points along the blade.
        spin_softening: keep the in-plane spin softening.

    Returns:
        The ``RodForms`` on this basis."""
    if bending_modes < 1 or axial_modes < 0 or bending_modes >= REFERENCE_FUNCTIONS or points < bending_modes + 3:
        raise ValueError(f"exact blade needs 1 <= bending_modes < {REFERENCE_FUNCTIONS}, axial_modes >= 0 and "
                         f"points >= bending_modes + 3 (its mass needs more points than angle functions), got "
                         f"{bending_modes}, {axial_modes}, {points}")
    nf = REFERENCE_FUNCTIONS
    ref = rod_forms(blades, nf, nf, REFERENCE_POINTS, False)
    mass = ref.mass_kernel  # M = D^T H D; at rest D is (0, phi) for the angles and (E, 0) for the stretch
    bending = lowest_modes(ref.bending, ref.angle.T @ mass @ ref.angle, bending_modes)
    axial = lowest_modes(ref.axial, ref.stretch.T @ mass @ ref.stretch, axial_modes)
    shear = np.linalg.lstsq(ref.angle, ref.length * ref.nodes - 0.5 * ref.nodes**2, rcond=None)[0]
    thrust = np.zeros(nf)
    thrust[0] = 1.0
    return rod_forms(blades, nf, nf, points, spin_softening, orthonormal(np.column_stack([bending, shear])),
                     orthonormal(np.column_stack([axial, thrust])))


def lowest_modes(stiffness: np.ndarray, mass: np.ndarray, count: int) -> np.ndarray:
    """(n, count) the eigenvectors of the ``count`` lowest eigenvalues of (stiffness, mass)."""
    return sla.eigh(stiffness, mass)[1][:, :count]


def orthonormal(columns: np.ndarray) -> np.ndarray:
    """An orthonormal basis (QR) of the span of ``columns``."""
    return np.linalg.qr(columns)[0]


class RodWork(NamedTuple):
    """Work arrays of N blades' evaluations (Q points; blade j in row j): psi, its rate, lambda, its
    rate, cos, sin (N, Q); the tangent and its rate and quadratic acceleration (N, 2, Q); positions
    (X, Y), their rates and quadratic accelerations (N, 2, Q) [m, m/s, m/s^2]; the load per unit length
    g and its tail G (N, 2, Q) [N/m, N]; the axial force N(s) = G . (cos, sin) psi (N, Q) [N]; the
    three (Q, Q) kernels of the mass (shared: one blade at a time)."""

    psi: np.ndarray
    psi_rate: np.ndarray
    stretch: np.ndarray
    stretch_rate: np.ndarray
    cos: np.ndarray
    sin: np.ndarray
    tangent: np.ndarray
    tangent_rate: np.ndarray
    tangent_quadratic: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    load: np.ndarray
    resultant: np.ndarray
    axial_force: np.ndarray
    kernels: np.ndarray


def rod_work(points: int, count: int = 1) -> RodWork:
    """Fresh work arrays for Q = ``points`` and N = ``count`` blades."""
    def vec():
        return np.zeros((count, points))

    def pair():
        return np.zeros((count, 2, points))

    return RodWork(psi=vec(), psi_rate=vec(), stretch=vec(), stretch_rate=vec(), cos=vec(), sin=vec(),
                   tangent=pair(), tangent_rate=pair(), tangent_quadratic=pair(), position=pair(), velocity=pair(),
                   acceleration=pair(), load=pair(), resultant=pair(), axial_force=vec(),
                   kernels=np.zeros((3, points, points)))


@njit(cache=True, inline='always')
def integrate_rows(matrix, g, out):
    """out[c, p] = sum_q matrix[p, q] g[c, q] for both components c."""
    for c in range(2):
        for p in range(matrix.shape[0]):
            acc = 0.0
            for k in range(matrix.shape[1]):
                acc += matrix[p, k] * g[c, k]
            out[c, p] = acc


@njit(cache=True, inline='always')
def rod_shape(j, q, qd, forms, work):
    """Blade j: psi, lambda and their rates at the points, the tangent t = lambda (cos, sin) psi, its rate
    and the acceleration's part quadratic in the rates, 2 lambda' psi' n - lambda psi'^2 (cos, sin) psi
    (n the normal (-sin, cos) psi); and the positions (X, Y) (X from the shaft axis), velocities and
    quadratic accelerations at the points, for its coordinates q and rates qd (n_a + n_e,)."""
    na = forms.angle.shape[1]
    A, E = forms.angle, forms.stretch
    tan, rate, quad = work.tangent[j], work.tangent_rate[j], work.tangent_quadratic[j]
    for p in range(A.shape[0]):
        psi = dpsi = 0.0
        for k in range(na):
            psi += A[p, k] * q[k]
            dpsi += A[p, k] * qd[k]
        lam, dlam = 1.0, 0.0
        for k in range(E.shape[1]):
            lam += E[p, k] * q[na + k]
            dlam += E[p, k] * qd[na + k]
        c, s = np.cos(psi), np.sin(psi)
        work.psi[j, p], work.psi_rate[j, p], work.stretch[j, p], work.stretch_rate[j, p] = psi, dpsi, lam, dlam
        work.cos[j, p], work.sin[j, p] = c, s
        tan[0, p], tan[1, p] = lam * c, lam * s
        rate[0, p] = dlam * c - lam * dpsi * s
        rate[1, p] = dlam * s + lam * dpsi * c
        quad[0, p] = -2.0 * dlam * dpsi * s - lam * dpsi * dpsi * c
        quad[1, p] = 2.0 * dlam * dpsi * c - lam * dpsi * dpsi * s
    integrate_rows(forms.integral, tan, work.position[j])
    integrate_rows(forms.integral, rate, work.velocity[j])
    integrate_rows(forms.integral, quad, work.acceleration[j])
    for p in range(A.shape[0]):
        work.position[j, 0, p] += forms.root_radius


@njit(cache=True, inline='always')
def tip_place(j, forms, work):
    """(X(L), Y(L), X'(L), Y'(L)) [m, m/s] of blade j: its tip in the blade plane and its rate."""
    w = forms.weights
    x, y, vx, vy = forms.root_radius, 0.0, 0.0, 0.0
    for p in range(w.size):
        x += w[p] * work.tangent[j, 0, p]
        y += w[p] * work.tangent[j, 1, p]
        vx += w[p] * work.tangent_rate[j, 0, p]
        vy += w[p] * work.tangent_rate[j, 1, p]
    return x, y, vx, vy


@njit(cache=True, inline='always')
def inertia_loads(j, speed, accel, forms, work):
    """g(s) [N/m] of blade j: minus rho A times the acceleration of each point without its M q'' part, in
    the blade frame spinning at Omega = ``speed`` [rad/s] with Omega' = ``accel`` [rad/s^2], on a root
    that only spins:

        g_X = -rho A (X''_quad - 2 Omega c_b Y' - Omega' c_b Y - Omega^2 X)
        g_Y = -rho A (Y''_quad + 2 Omega c_b X' + Omega' c_b X - Omega^2 c_b^2 Y)

    the Omega^2 c_b^2 Y term only with spin softening."""
    cb, rho_a = forms.cos_stagger, forms.mass_per_length
    soft = cb * cb if forms.spin_softening else 0.0
    pos, vel, acc, g = work.position[j], work.velocity[j], work.acceleration[j], work.load[j]
    for p in range(pos.shape[1]):
        g[0, p] = -rho_a * (acc[0, p] - 2.0 * speed * cb * vel[1, p] - accel * cb * pos[1, p]
                            - speed * speed * pos[0, p])
        g[1, p] = -rho_a * (acc[1, p] + 2.0 * speed * cb * vel[0, p] + accel * cb * pos[0, p]
                            - speed * speed * soft * pos[1, p])


@njit(cache=True, inline='always')
def tail_projection(j, tail, tip_x, tip_y, forms, work, out):
    """out_k = int dt/dq_k . (G + F_tip) ds [N m] of blade j for the tail G(s) = int_s^L g (2, Q) [N] of a
    load per unit length and a tip force (tip_x, tip_y) [N] along (e_r, n_j): the generalized force of
    the load (virtual work: delta(X, Y)(s) = int_0^s delta t)."""
    na, ne = forms.angle.shape[1], forms.stretch.shape[1]
    A, E, w = forms.angle, forms.stretch, forms.weights
    for k in range(na + ne):
        out[k] = 0.0
    for p in range(w.size):
        gx, gy = tail[0, p] + tip_x, tail[1, p] + tip_y
        c, s, lam = work.cos[j, p], work.sin[j, p], work.stretch[j, p]
        shear = w[p] * lam * (-s * gx + c * gy)
        axial = w[p] * (c * gx + s * gy)
        for k in range(na):
            out[k] += A[p, k] * shear
        for k in range(ne):
            out[na + k] += E[p, k] * axial


@njit(cache=True, inline='always')
def generalized_forces(j, q, qd, tip_x, tip_y, forms, work, out):
    """f = int dt/dq . G ds - K q - C q' [N m] of blade j: the loads g (work.load[j]) and the tip force
    (tip_x, tip_y) [N] along (e_r, n_j) through their tails G(s) = int_s^L g + F_tip, the strain's and the
    damping's; the axial force N = G . (cos, sin) psi [N] (tension +) into work."""
    integrate_rows(forms.tail, work.load[j], work.resultant[j])
    tail_projection(j, work.resultant[j], tip_x, tip_y, forms, work, out)
    G = work.resultant[j]
    for p in range(forms.weights.size):
        work.axial_force[j, p] = work.cos[j, p] * (G[0, p] + tip_x) + work.sin[j, p] * (G[1, p] + tip_y)
    strain_forces(q, qd, forms, out)


@njit(cache=True, inline='always')
def strain_forces(q, qd, forms, out):
    """out -= K q + C q' [N m]: the blade's bending and stretch, elastic and Kelvin-Voigt."""
    na, ne = forms.angle.shape[1], forms.stretch.shape[1]
    for k in range(na):
        acc = 0.0
        for m in range(na):
            acc += forms.bending[k, m] * q[m] + forms.bending_damping[k, m] * qd[m]
        out[k] -= acc
    for k in range(ne):
        acc = 0.0
        for m in range(ne):
            acc += forms.axial[k, m] * q[na + m] + forms.axial_damping[k, m] * qd[na + m]
        out[na + k] -= acc


@njit(cache=True, inline='always')
def rod_mass(j, forms, work, out):
    """Blade j's M(q) = int rho A J^T J [kg m^2 per unit coordinates]: M_aa = A^T (H o lambda lambda^T o cos(psi_p -
    psi_q)) A, M_ae = A^T (H o lambda_p sin(psi_q - psi_p)) E, M_ee = E^T (H o cos(psi_p - psi_q)) E, H the
    mass kernel rho A I^T W I."""
    H, A, E, kern = forms.mass_kernel, forms.angle, forms.stretch, work.kernels
    c, s, lam = work.cos[j], work.sin[j], work.stretch[j]
    na, ne, nq = A.shape[1], E.shape[1], A.shape[0]
    for p in range(nq):
        for r in range(nq):
            cosd = c[p] * c[r] + s[p] * s[r]
            kern[0, p, r] = H[p, r] * lam[p] * lam[r] * cosd
            kern[1, p, r] = H[p, r] * lam[p] * (c[p] * s[r] - s[p] * c[r])
            kern[2, p, r] = H[p, r] * cosd
    project(A, kern[0], A, out, 0, 0)
    project(A, kern[1], E, out, 0, na)
    project(E, kern[2], E, out, na, na)
    for k in range(na):
        for m in range(ne):
            out[na + m, k] = out[k, na + m]


@njit(cache=True, inline='always')
def project(left, kernel, right, out, row, col):
    """out[row + k, col + m] = sum_pq left[p, k] kernel[p, q] right[q, m]."""
    nq = kernel.shape[0]
    for k in range(left.shape[1]):
        for m in range(right.shape[1]):
            out[row + k, col + m] = 0.0
    for m in range(right.shape[1]):
        for p in range(nq):
            acc = 0.0
            for r in range(nq):
                acc += kernel[p, r] * right[r, m]
            for k in range(left.shape[1]):
                out[row + k, col + m] += left[p, k] * acc


@njit(cache=True)
def rod_equations(q, qd, spin, tip, forms, work, mass, force):
    """M(q) (into ``mass``) and f (into ``force``) of M q'' = f for one blade (row 0 of ``work``) whose
    root only spins, spin = (Omega [rad/s], Omega' [rad/s^2]), with a tip force tip = (F_r, F_n) [N]
    along (e_r, n_j)."""
    rod_shape(0, q, qd, forms, work)
    inertia_loads(0, spin[0], spin[1], forms, work)
    generalized_forces(0, q, qd, tip[0], tip[1], forms, work, force)
    rod_mass(0, forms, work, mass)
