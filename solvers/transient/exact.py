"""The transient's lateral equations with geometrically exact blades (``solvers.exact_blade``) on the
disk that translates and tilts, by Kane's equations of every point of every blade.

A point of blade j at arc length s is, in the fixed frame (first order in the disk tilt for the
velocities, second order for the tip's place on the case),

    P(s) = c + R(omega) rho(s),   rho = X(s) e_r + Y(s) n_j   (untilted, spinning with theta_j)

with c the disk centre, omega = (-v', u', 0) the tilt's rotation vector from the disk slopes
phi = (u', v'), R = exp([omega]x). Its generalized coordinates are the shaft's d = (c_x, c_y, phi_x,
phi_y) = S f (``S`` the disk operator) and the blade's q_j. In the tilted frame the acceleration is

    R^T P'' = R^T c'' + alpha_b x rho + 2 omega' x rho' + rho''      (Omega_b x (Omega_b x rho) dropped)

and the partial velocities are R^T e_i (c_i), Omega_i x rho (phi_i; Omega_x = (0, 1, phi_y / 2),
Omega_y = (-1, 0, -phi_x / 2): the rotation vector's body rates to first order) and E J_k (q_k).
Kane's equations -int rho A v . (R^T P'') + v . (R^T F) = 0 for each give, per blade,

    M_j q_j'' + B_j d''  = r_j        (blade)
    B_j^T q_j'' + A_j d'' = r_dj      (its load on the disk)

M_j the exact blade's mass (``rod_mass``), B_j the coupling (translation: (R^T e_i) . (e_r, n_j) times
int rho A J; tilt: (Omega_i . c_j) int rho A J . (-Y, X), c_j the chord), A_j the blade's mass and
rotary inertia on the disk (its deformed shape), r_j, r_dj the rest (spin, Coriolis, the tilt rate's
Coriolis 2 omega' x rho', the tip force F in the fixed frame). Each blade is eliminated (its Schur
complement), leaving the shaft's (M_0 + S^T A S) f'' = rhs + S^T r with A = sum (A_j - B_j^T M_j^-1 B_j),
r = sum (r_dj - B_j^T M_j^-1 r_j). Terms of second order in the shaft's small motion are dropped; the
blade's deflection is kept whole.

The tip on the case: P_L = c + R rho(L) (R to second order), its reach |P_L,xy| - R_tip beyond the tip
radius, the case's normal and tangent at the tip exact; F = -F_n n - mu F_n tau."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..blade_kinematics import lining_cell
from ..contact import filler_force, friction_coefficient, lining_stiffness_per_tip, penalty_force, plough_torque
from ..exact_blade import (
    RodForms,
    RodWork,
    inertia_loads,
    integrate_rows,
    rod_mass,
    rod_shape,
    strain_forces,
    tail_projection,
    tip_place,
)
from .compiled import HOT
from .contacts import disk_motion
from .lateral import shaft_forces, unbalance_force
from .linalg import cholesky_apply, cholesky_factor


class RodArrays(NamedTuple):
    """The exact blades in the kernel (``active`` False: the modal blades, the rest placeholders).

    forms: one blade's ``RodForms``; work: N blades' ``RodWork``; span (Q,): L - s_q [m]; per blade
    (N, ...): factor (n, n) of M_j, coupling B_j (n, 4), solved M_j^-1 B_j (n, 4), blade_force r_j then
    M_j^-1 r_j (n), tip_vector rho(L) (3) [m], tip_force F (3) [N, fixed frame]; disk_mass A (4, 4) and
    disk_force r (4); operator S (4, n_s); effective_mass and shaft_factor (n_s, n_s); mass (n, n),
    tail (2, Q), moments (2, n) and vector (n) work arrays."""

    active: bool
    forms: RodForms
    work: RodWork
    span: np.ndarray
    factor: np.ndarray
    coupling: np.ndarray
    solved: np.ndarray
    blade_force: np.ndarray
    tip_vector: np.ndarray
    tip_force: np.ndarray
    disk_mass: np.ndarray
    disk_force: np.ndarray
    operator: np.ndarray
    effective_mass: np.ndarray
    shaft_factor: np.ndarray
    mass: np.ndarray
    tail: np.ndarray
    moments: np.ndarray
    vector: np.ndarray


@njit(cache=True, inline='always')
def cross(a0, a1, a2, b0, b1, b2):
    """a x b of two 3-vectors given by their components."""
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True, inline='always')
def blade_vectors(cos_t, sin_t, cb, sb):
    """e_r, e_t, n_j = c_b e_t - s_b e_z and the chord c_j = c_b e_z + s_b e_t of a blade at theta_j, as
    12 components."""
    return (cos_t, sin_t, 0.0, -sin_t, cos_t, 0.0, -cb * sin_t, cb * cos_t, -sb, -sb * sin_t, sb * cos_t, cb)


@njit(cache=True, inline='always')
def rotate(w0, w1, v0, v1, v2, order):
    """R(omega) v for omega = (w0, w1, 0): v + omega x v (+ omega x (omega x v) / 2 with ``order`` 2)."""
    a0, a1, a2 = cross(w0, w1, 0.0, v0, v1, v2)
    if order == 1:
        return v0 + a0, v1 + a1, v2 + a2
    b0, b1, b2 = cross(w0, w1, 0.0, a0, a1, a2)
    return v0 + a0 + 0.5 * b0, v1 + a1 + 0.5 * b1, v2 + a2 + 0.5 * b2


@njit(cache=True, inline='always')
def case_force(j, px, py, vx, vy, speed, kernel, state):
    """Tip j's force on the case at the fixed-frame place (px, py) [m] and velocity (vx, vy) [m/s]
    (``state.tips``: normal force, lining part, cutting, friction and ploughing torques); returns
    (F_x, F_y) [N] (-F_n along the case's normal, -mu F_n along its tangent) and the reach d [m]."""
    law, blades, tips = kernel.contact, kernel.blades, state.tips
    radius = np.sqrt(px * px + py * py)
    nx, ny = px / radius, py / radius
    reach = radius - blades.tip_radius
    rate = nx * vx + ny * vy
    slide = -ny * vx + nx * vy
    f_case = penalty_force(reach - law.clearance, rate, law.tip_stiffness, law.case_damping,
                           law.case_exponent)
    cell = lining_cell(kernel.scratch.blade_angle[j], law.wear_bins)
    lining = lining_stiffness_per_tip(law.filler_stiffness, blades.count)
    f_fill, cuts = filler_force(reach - law.filler_gap - state.wear[cell], lining, law.shear_strength, law.chord)
    fn = f_case + f_fill
    mu = friction_coefficient(slide, law.friction_static, law.friction_dynamic, law.friction_velocity,
                              law.stribeck_velocity)
    tips.force[j], tips.filler[j], tips.cutting[j] = fn, f_fill, 1.0 if cuts else 0.0
    tips.friction_torque[j] = mu * fn * radius
    tips.plough_torque[j] = 0.0
    if cuts:
        tips.plough_torque[j] = plough_torque(f_fill, speed, blades.tip_radius, np.arccos(blades.cos_stagger),
                                              law.filler_density, law.shear_strength)
    s = kernel.scratch
    s.reach[j], s.reach_rate[j], s.slide[j] = reach, rate, slide
    return -fn * nx + mu * fn * ny, -fn * ny - mu * fn * nx, reach


@njit(**HOT)
def rod_contacts(y, kernel, state):
    """Every present blade's shape (``rod_shape``), its tip on the case and the force there
    (``rods.tip_force``, ``state.tips``); returns the rub torque against the spin [N m]: the tip forces'
    moment about the spin axis, -(R^T F) . (e_z x rho(L)), and the ploughing torques."""
    rods, blades, s = kernel.rods, kernel.blades, kernel.scratch
    ns = kernel.shaft.centre.shape[1]
    nb = blades.modes
    n = ns + blades.count * nb
    w = y[2 * n + 1]
    disk = disk_motion(y, kernel.shaft.centre, kernel.shaft.slope, n)
    w0, w1, wd0, wd1 = -disk.sy, disk.sx, -disk.svy, disk.svx
    cb, sb = blades.cos_stagger, blades.sin_stagger
    torque = 0.0
    for j in range(blades.count):
        base = ns + j * nb
        rod_shape(j, y[base:base + nb], y[n + base:n + base + nb], rods.forms, rods.work)
        x, yy, xd, yd = tip_place(j, rods.forms, rods.work)
        state.tips.deflection[j] = yy
        for k in range(3):
            rods.tip_force[j, k] = 0.0
        if not state.present[j]:
            state.tips.force[j] = state.tips.filler[j] = state.tips.cutting[j] = 0.0
            state.tips.friction_torque[j] = state.tips.plough_torque[j] = 0.0
            continue
        v = blade_vectors(s.cos_angle[j], s.sin_angle[j], cb, sb)
        r0, r1, r2 = x * v[0] + yy * v[6], x * v[1] + yy * v[7], yy * v[8]
        rods.tip_vector[j, 0], rods.tip_vector[j, 1], rods.tip_vector[j, 2] = r0, r1, r2
        vr, vt = xd - w * cb * yy, w * x
        d0, d1, d2 = vr * v[0] + vt * v[3] + yd * v[6], vr * v[1] + vt * v[4] + yd * v[7], yd * v[8]
        p0, p1, _ = rotate(w0, w1, r0, r1, r2, 2)
        t0, t1, _ = cross(wd0, wd1, 0.0, r0, r1, r2)
        u0, u1, _ = cross(w0, w1, 0.0, d0, d1, d2)
        fx, fy, _ = case_force(j, disk.x + p0, disk.y + p1, disk.vx + d0 + t0 + u0, disk.vy + d1 + t1 + u1, w,
                               kernel, state)
        rods.tip_force[j, 0], rods.tip_force[j, 1] = fx, fy
        b0, b1, _ = body_force(w0, w1, fx, fy, 0.0)
        torque -= b1 * r0 - b0 * r1  # the generalized force on theta: (R^T F) . (e_z x rho) = b_y r_x - b_x r_y
        torque += state.tips.plough_torque[j]
    return torque


@njit(cache=True, inline='always')
def body_force(w0, w1, f0, f1, f2):
    """R^T F = F - omega x F (first order) of a fixed-frame force F."""
    a0, a1, a2 = cross(w0, w1, 0.0, f0, f1, f2)
    return f0 - a0, f1 - a1, f2 - a2


@njit(cache=True, inline='always')
def blade_mass(j, sx, sy, kernel):
    """Blade j's mass M_j (its Cholesky factor into ``rods.factor[j]``), coupling B_j and M_j^-1 B_j, and
    A_j - B_j^T M_j^-1 B_j added to ``rods.disk_mass``, at the disk slopes (sx, sy) [rad]."""
    rods, blades = kernel.rods, kernel.blades
    forms, work, nb = rods.forms, rods.work, blades.modes
    rod_mass(j, forms, work, rods.mass)
    cholesky_factor(rods.mass, rods.factor[j])
    v = blade_vectors(kernel.scratch.cos_angle[j], kernel.scratch.sin_angle[j], blades.cos_stagger, blades.sin_stagger)
    rho_a, tail, span = forms.mass_per_length, rods.tail, rods.span
    pos = work.position[j]
    # int rho A J (the translation's) and int rho A J . (-Y, X) (the rotation about the chord's)
    for c in range(2):
        for p in range(span.size):
            tail[c, p] = rho_a * span[p] if c == 0 else 0.0
    tail_projection(j, tail, 0.0, 0.0, forms, work, rods.moments[0])
    for p in range(span.size):
        tail[0, p], tail[1, p] = 0.0, rho_a * span[p]
    tail_projection(j, tail, 0.0, 0.0, forms, work, rods.moments[1])
    chord_loads(j, forms, work, tail)
    tail_projection(j, tail, 0.0, 0.0, forms, work, rods.vector)
    omega_x = v[10] + 0.5 * sy * v[11]                         # Omega_x . c_j, Omega_x = (0, 1, sy / 2)
    omega_y = -v[9] - 0.5 * sx * v[11]                        # Omega_y . c_j, Omega_y = (-1, 0, -sx / 2)
    ux = (v[0] + sx * v[2], v[6] + sx * v[8])                 # (R^T e_x) . (e_r, n_j), R^T e_x = (1, 0, sx)
    uy = (v[1] + sy * v[2], v[7] + sy * v[8])
    B = rods.coupling[j]
    for k in range(nb):
        B[k, 0] = ux[0] * rods.moments[0, k] + ux[1] * rods.moments[1, k]
        B[k, 1] = uy[0] * rods.moments[0, k] + uy[1] * rods.moments[1, k]
        B[k, 2] = omega_x * rods.vector[k]
        B[k, 3] = omega_y * rods.vector[k]
    Y = rods.solved[j]
    for i in range(4):
        for k in range(nb):
            Y[k, i] = B[k, i]
        cholesky_apply(rods.factor[j], Y[:, i])
    add_disk_mass(pos, v, forms, rods.disk_mass)
    for a in range(4):
        for b in range(4):
            acc = 0.0
            for k in range(nb):
                acc += B[k, a] * Y[k, b]
            rods.disk_mass[a, b] -= acc


@njit(cache=True, inline='always')
def chord_loads(j, forms, work, tail):
    """tail (2, Q) <- the tail of rho A (-Y, X): the load whose generalized force is int rho A J . (-Y, X)."""
    rho_a, pos = forms.mass_per_length, work.position[j]
    for p in range(pos.shape[1]):
        work.load[j, 0, p] = -rho_a * pos[1, p]
        work.load[j, 1, p] = rho_a * pos[0, p]
    integrate_rows(forms.tail, work.load[j], tail)


@njit(cache=True, inline='always')
def add_disk_mass(pos, v, forms, out):
    """A_j: the blade's mass m_b on the centre, int rho A rho_z on centre-slope, and its rotary inertia on
    the slopes [[int (rho_z^2 + rho_x^2), int rho_x rho_y], [., int (rho_z^2 + rho_y^2)]] rho A (zeroth
    order in the tilt), added to ``out``."""
    rho_a, w = forms.mass_per_length, forms.weights
    m = rz = xx = yy = zz = xy = 0.0
    for p in range(w.size):
        x, y = pos[0, p], pos[1, p]
        r0, r1, r2 = x * v[0] + y * v[6], x * v[1] + y * v[7], y * v[8]
        wp = rho_a * w[p]
        m += wp
        rz += wp * r2
        xx += wp * r0 * r0
        yy += wp * r1 * r1
        zz += wp * r2 * r2
        xy += wp * r0 * r1
    out[0, 0] += m
    out[1, 1] += m
    out[0, 2] += rz
    out[2, 0] += rz
    out[1, 3] += rz
    out[3, 1] += rz
    out[2, 2] += zz + xx
    out[3, 3] += zz + yy
    out[2, 3] += xy
    out[3, 2] += xy


@njit(cache=True, inline='always')
def point_accelerations(j, w, wdot, wd0, wd1, v, forms, work):
    """The known acceleration a = rho''_k + 2 omega' x rho' [m/s^2] of blade j's points (tilted frame;
    rho''_k the spinning blade's without M q'', omega' = (wd0, wd1, 0) the tilt rate), its in-plane
    load added to work.load[j] (-rho A 2 (omega' x rho') . (e_r, n_j); ``inertia_loads`` gave the rest),
    and its resultants: (int rho A a, int rho A rho x a) as six numbers [N, N m]."""
    cb = v[11]
    pos, vel, acc, g = work.position[j], work.velocity[j], work.acceleration[j], work.load[j]
    rho_a, weights = forms.mass_per_length, forms.weights
    s0 = s1 = s2 = h0 = h1 = h2 = 0.0
    for p in range(weights.size):
        x, yy, xd, yd = pos[0, p], pos[1, p], vel[0, p], vel[1, p]
        ar = acc[0, p] - 2.0 * w * cb * yd - w * w * x - wdot * cb * yy
        at = 2.0 * w * xd + wdot * x - w * w * cb * yy
        an = acc[1, p]
        vr, vt = xd - w * cb * yy, w * x
        c0, c1, c2 = cross(wd0, wd1, 0.0, vr * v[0] + vt * v[3] + yd * v[6], vr * v[1] + vt * v[4] + yd * v[7],
                           yd * v[8])
        a0 = ar * v[0] + at * v[3] + an * v[6] + 2.0 * c0
        a1 = ar * v[1] + at * v[4] + an * v[7] + 2.0 * c1
        a2 = an * v[8] + 2.0 * c2
        g[0, p] -= rho_a * 2.0 * (c0 * v[0] + c1 * v[1])
        g[1, p] -= rho_a * 2.0 * (c0 * v[6] + c1 * v[7] + c2 * v[8])
        m0, m1, m2 = cross(x * v[0] + yy * v[6], x * v[1] + yy * v[7], yy * v[8], a0, a1, a2)
        wp = rho_a * weights[p]
        s0 += wp * a0
        s1 += wp * a1
        s2 += wp * a2
        h0 += wp * m0
        h1 += wp * m1
        h2 += wp * m2
    return s0, s1, s2, h0, h1, h2


@njit(cache=True, inline='always')
def blade_loads(j, y, base, n, wdot, disk, kernel):
    """Blade j's right-hand sides at the spin rate ``wdot`` [rad/s^2]: r_j - into ``rods.blade_force[j]``
    as M_j^-1 r_j - and its load on the disk r_dj - B_j^T M_j^-1 r_j, added to ``rods.disk_force``.

    The blade's load -rho A a . (e_r, n_j) of its points' known acceleration a (``point_accelerations``;
    the spin softening as ``inertia_loads``) and the tip's R^T F; the disk's -(R int rho A a)_xy + F_xy on
    the centre and -Omega_i . int rho A rho x a + Omega_i . (rho(L) x R^T F) on the slopes."""
    rods, blades = kernel.rods, kernel.blades
    forms, work, nb = rods.forms, rods.work, blades.modes
    w = y[2 * n + 1]
    v = blade_vectors(kernel.scratch.cos_angle[j], kernel.scratch.sin_angle[j], blades.cos_stagger,
                      blades.sin_stagger)
    w0, w1 = -disk.sy, disk.sx
    inertia_loads(j, w, wdot, forms, work)
    s0, s1, s2, h0, h1, h2 = point_accelerations(j, w, wdot, -disk.svy, disk.svx, v, forms, work)
    f = rods.tip_force[j]
    b0, b1, b2 = body_force(w0, w1, f[0], f[1], f[2])
    out = rods.blade_force[j]
    integrate_rows(forms.tail, work.load[j], work.resultant[j])
    tail_projection(j, work.resultant[j], b0 * v[0] + b1 * v[1] + b2 * v[2], b0 * v[6] + b1 * v[7] + b2 * v[8],
                    forms, work, out)
    strain_forces(y[base:base + nb], y[n + base:n + base + nb], forms, out)
    cholesky_apply(rods.factor[j], out)
    t = rods.tip_vector[j]
    mt0, mt1, mt2 = cross(t[0], t[1], t[2], b0, b1, b2)
    ra0, ra1, _ = rotate(w0, w1, s0, s1, s2, 1)
    k0, k1, k2 = mt0 - h0, mt1 - h1, mt2 - h2
    disk_load = (f[0] - ra0, f[1] - ra1, k1 + 0.5 * disk.sy * k2, -k0 - 0.5 * disk.sx * k2)
    for i in range(4):
        acc_i = 0.0
        for k in range(nb):
            acc_i += rods.coupling[j, k, i] * out[k]
        rods.disk_force[i] += disk_load[i] - acc_i


@njit(**HOT)
def rod_masses(y, kernel, state):
    """Every present blade's mass and coupling (``blade_mass``), and the shaft's effective mass
    M_0 + S^T A S with its Cholesky factor (``rods.shaft_factor``)."""
    rods, shaft = kernel.rods, kernel.shaft
    ns = shaft.centre.shape[1]
    n = ns + kernel.blades.count * kernel.blades.modes
    sx = sy = 0.0
    for k in range(ns):
        sx += shaft.slope[0, k] * y[k]
        sy += shaft.slope[1, k] * y[k]
    rods.disk_mass[:, :] = 0.0
    for j in range(kernel.blades.count):
        if state.present[j]:
            blade_mass(j, sx, sy, kernel)
    S, A, meff = rods.operator, rods.disk_mass, rods.effective_mass
    for r in range(ns):
        for c in range(r + 1):
            acc = shaft.mass[r, c]
            for a in range(4):
                sa = S[a, r]
                if sa != 0.0:
                    for b in range(4):
                        acc += sa * A[a, b] * S[b, c]
            meff[r, c] = acc
            meff[c, r] = acc
    cholesky_factor(meff, rods.shaft_factor)
    return n


@njit(**HOT)
def rod_lateral(t, y, out, wdot, kernel, state):
    """dy/dt of the lateral coordinates with the exact blades at the spin rate ``wdot`` [rad/s^2], after
    ``rod_contacts`` and ``rod_masses`` at this state; out[2n] = Omega, out[2n + 1] = wdot."""
    rods, shaft, blades, unb = kernel.rods, kernel.shaft, kernel.blades, kernel.unbalance
    ns, nb = shaft.centre.shape[1], blades.modes
    n = ns + blades.count * nb
    theta, w = y[2 * n], y[2 * n + 1]
    disk = disk_motion(y, shaft.centre, shaft.slope, n)
    rods.disk_force[:] = 0.0
    for j in range(blades.count):
        if state.present[j]:
            blade_loads(j, y, ns + j * nb, n, wdot, disk, kernel)
    fux, fuy = unbalance_force(t, theta, w, wdot, unb)
    loads = (rods.disk_force[0] + fux, rods.disk_force[1] + fuy, rods.disk_force[2] + unb.axial_offset * fux,
             rods.disk_force[3] + unb.axial_offset * fuy)
    rs = kernel.scratch.shaft_rhs
    shaft_forces(y, n, kernel, state.alive, rs)
    S = rods.operator
    for k in range(ns):
        out[n + k] = rs[k] + S[0, k] * loads[0] + S[1, k] * loads[1] + S[2, k] * loads[2] + S[3, k] * loads[3]
    cholesky_apply(rods.shaft_factor, out[n:n + ns])
    d0 = d1 = d2 = d3 = 0.0
    for k in range(ns):
        a = out[n + k]
        d0 += S[0, k] * a
        d1 += S[1, k] * a
        d2 += S[2, k] * a
        d3 += S[3, k] * a
    dd = (d0, d1, d2, d3)
    for j in range(blades.count):
        base = n + ns + j * nb
        for k in range(nb):
            if state.present[j]:
                Y = rods.solved[j]
                out[base + k] = rods.blade_force[j, k] - (Y[k, 0] * dd[0] + Y[k, 1] * dd[1] + Y[k, 2] * dd[2]
                                                          + Y[k, 3] * dd[3])
            else:
                out[base + k] = 0.0
    for k in range(n):
        out[k] = y[n + k]
    out[2 * n] = w
    out[2 * n + 1] = wdot


def placeholder_forms() -> RodForms:
    """A one-point, one-function RodForms that the modal kernel carries (never evaluated)."""
    one, eye = np.zeros(1), np.zeros((1, 1))
    return RodForms(nodes=one, weights=one, integral=eye, tail=eye, angle=eye, stretch=eye, bending=eye, axial=eye,
                    bending_damping=eye, axial_damping=eye, mass_kernel=eye, mass_per_length=0.0, root_radius=0.0,
                    length=1.0, cos_stagger=1.0, spin_softening=False, bending_rigidity=0.0, axial_rigidity=0.0,
                    tip_angle=one, angle_basis=eye, stretch_basis=eye)


def rod_arrays(forms: RodForms | None, count: int, operator: np.ndarray) -> RodArrays:
    """The kernel's exact-blade arrays for N = ``count`` blades of ``forms`` (None: the placeholder of a
    modal kernel) on the disk operator S (4, n_s) [m, rad per shaft coordinate]."""
    from ..exact_blade import rod_work

    active = forms is not None
    forms = forms if active else placeholder_forms()
    nb, q, ns = forms.size, forms.nodes.size, operator.shape[1]
    blades = count if active else 1
    return RodArrays(active=active, forms=forms, work=rod_work(q, blades), span=forms.length - forms.nodes,
                     factor=np.zeros((blades, nb, nb)), coupling=np.zeros((blades, nb, 4)),
                     solved=np.zeros((blades, nb, 4)), blade_force=np.zeros((blades, nb)),
                     tip_vector=np.zeros((blades, 3)), tip_force=np.zeros((blades, 3)), disk_mass=np.zeros((4, 4)),
                     disk_force=np.zeros(4), operator=np.ascontiguousarray(operator, dtype=float),
                     effective_mass=np.zeros((ns, ns)), shaft_factor=np.zeros((ns, ns)), mass=np.zeros((nb, nb)),
                     tail=np.zeros((2, q)), moments=np.zeros((2, nb)), vector=np.zeros(nb))
