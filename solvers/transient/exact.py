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

M_j the exact blade's mass (``exact_mass``), B_j the coupling (translation: (R^T e_i) . (e_r, n_j) times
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
from ..exact_blade import RodForms
from .compiled import HOT, VECTOR
from .contacts import disk_motion
from .exact_mass import solve_columns
from .exact_shapes import integrate_columns, shapes_of, tip_of
from .lateral import shaft_forces, unbalance_force
from .linalg import cholesky_apply

#: the blade columns' lane count is the blade count rounded up to a multiple of this (the lanes beyond the
#: N blades hold a straight blade at rest, never read): a vector loop over 28 blades ran mostly in its
#: scalar remainder and took 1.6x as long as one over 32 lanes
LANES = 16


class RodArrays(NamedTuple):
    """The exact blades in the kernel (``active`` False: the modal blades, the rest placeholders), the
    blade index innermost over L >= N lanes (``exact_shapes``, ``exact_mass``, ``LANES``).

    forms: one blade's ``RodForms``; coords (2, n, L): q, q'; line (6, Q, L): psi,
    psi', lambda, lambda', cos psi, sin psi; curve (Q, 6, L): t, t', t''_quad; place (Q, 6, L): (X, Y), their
    rates and quadratic accelerations [m, m/s, m/s^2]; shape and jacobian (2, Q, n, L): G = dt/dq and
    J = I G [m]; mass and factor (n, n, L): M_j and its Cholesky factor; frames (4, L): cos, sin of
    theta_j and of the stagger; moments (3, n, L); coupling B_j and solved M_j^-1 B_j (n, 4, L); loads and
    tails (Q, 4, L): the loads per unit length and their tails [N/m, N]; tips (2, L): R^T F along
    (e_r, n_j) [N]; spare (4, L); resultants (12, L) (``point_loads``); blade_force (n, 2, L): M_j^-1 r_j
    and M_j^-1 r_j'; per blade (N, 3): tip_vector rho(L) [m], tip_force F [N, fixed frame]; disk_mass A
    (4, 4); disk_force (2, 4): r and r'; operator S (4, n_s); effective_mass and shaft_factor (n_s, n_s)."""

    active: bool
    forms: RodForms
    coords: np.ndarray
    line: np.ndarray
    curve: np.ndarray
    place: np.ndarray
    shape: np.ndarray
    jacobian: np.ndarray
    mass: np.ndarray
    factor: np.ndarray
    frames: np.ndarray
    moments: np.ndarray
    coupling: np.ndarray
    solved: np.ndarray
    loads: np.ndarray
    tails: np.ndarray
    tips: np.ndarray
    spare: np.ndarray
    resultants: np.ndarray
    blade_force: np.ndarray
    tip_vector: np.ndarray
    tip_force: np.ndarray
    disk_mass: np.ndarray
    disk_force: np.ndarray
    operator: np.ndarray
    effective_mass: np.ndarray
    shaft_factor: np.ndarray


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
    """Every blade's shape (``exact_shapes.shapes_of``), each present tip on the case and the force there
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
    shapes_of(y, n, kernel, state)
    torque = 0.0
    for j in range(blades.count):
        x, yy, xd, yd = tip_of(j, kernel)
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


@njit(**VECTOR)
def point_loads(w, wdot, disk, forms, frames, place, loads, resultants):
    """Every blade's loads per unit length at its points, ``loads`` (Q, 4, L) [N/m]: rows 0-1 the load
    g = -rho A a . (e_r, n_j) of the points' known acceleration (the spinning blade's without M q'',
    Omega = w [rad/s], Omega' = wdot [rad/s^2]; the tilt rate's Coriolis 2 omega' x rho', omega' =
    (-disk.svy, disk.svx, 0) of the disk's motion ``disk``; the in-plane spin softening only with
    ``forms.spin_softening``, as ``exact_blade.inertia_loads``), rows 2-3 its derivative by Omega',
    rho A c_b (Y, -X) [N/m per rad/s^2]; and their resultants (12, L): int rho A a [N] and
    int rho A rho x a [N m] in rows 0-5, then the same of a' = -c_b Y e_r + X e_t (the acceleration per
    unit Omega') in rows 6-11 (row 8 zero) [N, N m per rad/s^2]. ``frames`` (4, L): cos, sin theta_j,
    cos, sin stagger."""
    rho_a, cb = forms.mass_per_length, forms.cos_stagger
    soft = cb * cb if forms.spin_softening else 0.0
    wd0, wd1 = -disk.svy, disk.svx
    for r in range(12):
        for j in range(frames.shape[1]):
            resultants[r, j] = 0.0
    for p in range(place.shape[0]):
        wp = rho_a * forms.weights[p]
        for j in range(place.shape[2]):
            ct, st, sb = frames[0, j], frames[1, j], frames[3, j]
            x, yy, xd, yd, xq, yq = (place[p, 0, j], place[p, 1, j], place[p, 2, j], place[p, 3, j], place[p, 4, j],
                                     place[p, 5, j])
            ar = xq - 2.0 * w * cb * yd - w * w * x - wdot * cb * yy
            at = 2.0 * w * xd + wdot * x - w * w * cb * yy
            vr, vt = xd - w * cb * yy, w * x
            # e_r = (ct, st, 0), e_t = (-st, ct, 0), n_j = (-cb st, cb ct, -sb)
            c0, c1, c2 = cross(wd0, wd1, 0.0, vr * ct - vt * st - yd * cb * st, vr * st + vt * ct + yd * cb * ct,
                               -yd * sb)
            a0 = ar * ct - at * st - yq * cb * st + 2.0 * c0
            a1 = ar * st + at * ct + yq * cb * ct + 2.0 * c1
            a2 = -yq * sb + 2.0 * c2
            loads[p, 0, j] = -rho_a * (xq - 2.0 * w * cb * yd - wdot * cb * yy - w * w * x) \
                - 2.0 * rho_a * (c0 * ct + c1 * st)
            loads[p, 1, j] = -rho_a * (yq + 2.0 * w * cb * xd + wdot * cb * x - w * w * soft * yy) \
                - 2.0 * rho_a * (-c0 * cb * st + c1 * cb * ct - c2 * sb)
            loads[p, 2, j] = rho_a * cb * yy
            loads[p, 3, j] = -rho_a * cb * x
            r0, r1, r2 = x * ct - yy * cb * st, x * st + yy * cb * ct, -yy * sb
            m0, m1, m2 = cross(r0, r1, r2, a0, a1, a2)
            e0, e1 = -cb * yy * ct - x * st, -cb * yy * st + x * ct
            n0, n1, n2 = cross(r0, r1, r2, e0, e1, 0.0)
            resultants[0, j] += wp * a0
            resultants[1, j] += wp * a1
            resultants[2, j] += wp * a2
            resultants[3, j] += wp * m0
            resultants[4, j] += wp * m1
            resultants[5, j] += wp * m2
            resultants[6, j] += wp * e0
            resultants[7, j] += wp * e1
            resultants[9, j] += wp * n0
            resultants[10, j] += wp * n1
            resultants[11, j] += wp * n2


@njit(**VECTOR)
def project_columns(forms, line, tails, tips, spare, forces):
    """forces (n, 2, L) <- int dt/dq . G ds of every blade for the tails G (Q, 4, L) of its two loads
    (``point_loads``; the first with the tip force ``tips`` (2, L) [N] along (e_r, n_j) added), as
    ``exact_blade.tail_projection``: column 0 [N m per unit coordinate] from the tails [N], column 1 its
    derivative by Omega' [per rad/s^2]; ``spare`` (4, L) work rows."""
    A, E, w = forms.angle, forms.stretch, forms.weights
    na, ne, count = A.shape[1], E.shape[1], tails.shape[2]
    for k in range(na + ne):
        for c in range(2):
            for j in range(count):
                forces[k, c, j] = 0.0
    for p in range(w.size):
        for j in range(count):
            c, s, lam = line[4, p, j], line[5, p, j], line[2, p, j]
            gx, gy = tails[p, 0, j] + tips[0, j], tails[p, 1, j] + tips[1, j]
            hx, hy = tails[p, 2, j], tails[p, 3, j]
            spare[0, j] = w[p] * lam * (-s * gx + c * gy)
            spare[1, j] = w[p] * (c * gx + s * gy)
            spare[2, j] = w[p] * lam * (-s * hx + c * hy)
            spare[3, j] = w[p] * (c * hx + s * hy)
        for k in range(na):
            a = A[p, k]
            for j in range(count):
                forces[k, 0, j] += a * spare[0, j]
                forces[k, 1, j] += a * spare[2, j]
        for k in range(ne):
            e = E[p, k]
            for j in range(count):
                forces[na + k, 0, j] += e * spare[1, j]
                forces[na + k, 1, j] += e * spare[3, j]


@njit(**VECTOR)
def strain_columns(forms, coords, forces):
    """forces[:, 0] -= K q + C q' [N m] of every blade: its bending and stretch, elastic and Kelvin-Voigt
    (``exact_blade.strain_forces``), for the coordinate columns (2, n, N)."""
    na, ne, count = forms.angle.shape[1], forms.stretch.shape[1], coords.shape[2]
    for k in range(na):
        for m in range(na):
            kb, cbd = forms.bending[k, m], forms.bending_damping[k, m]
            for j in range(count):
                forces[k, 0, j] -= kb * coords[0, m, j] + cbd * coords[1, m, j]
    for k in range(ne):
        for m in range(ne):
            ka, cad = forms.axial[k, m], forms.axial_damping[k, m]
            for j in range(count):
                forces[na + k, 0, j] -= ka * coords[0, na + m, j] + cad * coords[1, na + m, j]


@njit(cache=True, inline='always')
def tip_loads(disk, kernel):
    """rods.tips (2, N) <- every present tip's force R^T F along (e_r, n_j) [N] (0 for a lost blade)."""
    rods, blades = kernel.rods, kernel.blades
    cb, sb = blades.cos_stagger, blades.sin_stagger
    for j in range(blades.count):
        f = rods.tip_force[j]
        b0, b1, b2 = body_force(-disk.sy, disk.sx, f[0], f[1], f[2])
        ct, st = rods.frames[0, j], rods.frames[1, j]
        rods.tips[0, j] = b0 * ct + b1 * st
        rods.tips[1, j] = -b0 * cb * st + b1 * cb * ct - b2 * sb


@njit(cache=True, inline='always')
def disk_loads(disk, kernel, state):
    """rods.disk_force (2, 4) <- sum over the present blades of r_dj - B_j^T M_j^-1 r_j, for the loads
    (row 0) and their derivative by Omega' (row 1): the disk's -(R int rho A a)_xy + F_xy on the centre and
    -Omega_i . int rho A rho x a + Omega_i . (rho(L) x R^T F) on the slopes (``rods.resultants``), with
    M_j^-1 r_j in ``rods.blade_force``."""
    rods = kernel.rods
    w0, w1 = -disk.sy, disk.sx
    for c in range(2):
        for i in range(4):
            rods.disk_force[c, i] = 0.0
    for j in range(kernel.blades.count):
        if not state.present[j]:
            continue
        f, t, res = rods.tip_force[j], rods.tip_vector[j], rods.resultants
        b0, b1, b2 = body_force(w0, w1, f[0], f[1], f[2])
        mt0, mt1, mt2 = cross(t[0], t[1], t[2], b0, b1, b2)
        for c in range(2):
            r = 6 * c
            ra0, ra1, _ = rotate(w0, w1, res[r, j], res[r + 1, j], res[r + 2, j], 1)
            k0, k1, k2 = -res[r + 3, j], -res[r + 4, j], -res[r + 5, j]
            if c == 0:
                k0, k1, k2 = k0 + mt0, k1 + mt1, k2 + mt2
            load = (f[0] - ra0 if c == 0 else -ra0, f[1] - ra1 if c == 0 else -ra1, k1 + 0.5 * disk.sy * k2,
                    -k0 - 0.5 * disk.sx * k2)
            for i in range(4):
                acc = 0.0
                for k in range(rods.blade_force.shape[0]):
                    acc += rods.coupling[k, i, j] * rods.blade_force[k, c, j]
                rods.disk_force[c, i] += load[i] - acc


@njit(cache=True, inline='always')
def blade_loads(y, n, wdot, disk, kernel, state):
    """Every blade's right-hand sides at the spin rate ``wdot`` [rad/s^2] and their derivative by it:
    r_j and r_j' into ``rods.blade_force`` (n, 2, N) as M_j^-1 r_j, and the disk's loads (``disk_loads``)
    into ``rods.disk_force``. The blade's load -rho A a . (e_r, n_j) of its points' known acceleration
    (``point_loads``), the tip's R^T F and the strain's (``strain_columns``)."""
    rods = kernel.rods
    point_loads(y[2 * n + 1], wdot, disk, rods.forms, rods.frames, rods.place, rods.loads, rods.resultants)
    integrate_columns(rods.forms.tail, rods.loads, rods.tails)
    tip_loads(disk, kernel)
    project_columns(rods.forms, rods.line, rods.tails, rods.tips, rods.spare, rods.blade_force)
    strain_columns(rods.forms, rods.coords, rods.blade_force)
    solve_columns(rods.factor, rods.blade_force)
    disk_loads(disk, kernel, state)


@njit(cache=True, inline='always')
def solve_lateral(n, c, fux, fuy, rs, out, kernel, state):
    """out[n:2n]: the shaft's accelerations F^-1 (rs + S^T loads), loads the blades' disk loads of column
    c (``rods.disk_force[c]``: 0 the equations, 1 their derivative by Omega') with the unbalance force
    (fux, fuy) [N] at the disk (and its moment at the axial offset), and each present blade's
    M_j^-1 r_j - M_j^-1 B_j S f'' (a lost blade's 0)."""
    rods, unb, blades = kernel.rods, kernel.unbalance, kernel.blades
    ns, nb = kernel.shaft.centre.shape[1], blades.modes
    d = rods.disk_force[c]
    loads = (d[0] + fux, d[1] + fuy, d[2] + unb.axial_offset * fux, d[3] + unb.axial_offset * fuy)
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
    Y, X = rods.solved, rods.blade_force
    for j in range(blades.count):
        base = n + ns + j * nb
        for k in range(nb):
            if state.present[j]:
                out[base + k] = X[k, c, j] - (Y[k, 0, j] * d0 + Y[k, 1, j] * d1 + Y[k, 2, j] * d2 + Y[k, 3, j] * d3)
            else:
                out[base + k] = 0.0


@njit(**HOT)
def rod_lateral(t, y, out, wdot, kernel, state):
    """dy/dt of the lateral coordinates with the exact blades at the spin rate ``wdot`` [rad/s^2], after
    ``rod_contacts`` and ``rod_masses`` at this state; out[2n] = Omega, out[2n + 1] = wdot. Leaves the
    blades' loads' derivative by Omega' for ``rod_spin_response``."""
    shaft, blades = kernel.shaft, kernel.blades
    n = shaft.centre.shape[1] + blades.count * blades.modes
    theta, w = y[2 * n], y[2 * n + 1]
    disk = disk_motion(y, shaft.centre, shaft.slope, n)
    blade_loads(y, n, wdot, disk, kernel, state)
    fux, fuy = unbalance_force(t, theta, w, wdot, kernel.unbalance)
    rs = kernel.scratch.shaft_rhs
    shaft_forces(y, n, kernel, state.alive, rs)
    solve_lateral(n, 0, fux, fuy, rs, out, kernel, state)
    for k in range(n):
        out[k] = y[n + k]
    out[2 * n] = w
    out[2 * n + 1] = wdot


@njit(**HOT)
def rod_spin_response(t, y, out, kernel, state):
    """d(dy/dt)/d(Omega') of ``rod_lateral`` [per rad/s^2] into ``out`` (its equations are affine in the spin
    acceleration), after ``rod_lateral`` at this state: the blades' Omega' loads that it left
    (``point_loads``) and the unbalance's m_r (sin, -cos), nothing in the positions."""
    shaft, blades = kernel.shaft, kernel.blades
    ns = shaft.centre.shape[1]
    n = ns + blades.count * blades.modes
    fux, fuy = unbalance_force(t, y[2 * n], 0.0, 1.0, kernel.unbalance)
    rs = kernel.scratch.shaft_rhs
    for k in range(ns):
        rs[k] = 0.0
    solve_lateral(n, 1, fux, fuy, rs, out, kernel, state)
    for k in range(n):
        out[k] = 0.0
    out[2 * n] = 0.0
    out[2 * n + 1] = 1.0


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
    active = forms is not None
    forms = forms if active else placeholder_forms()
    nb, q, ns = forms.size, forms.nodes.size, operator.shape[1]
    blades = count if active else 1
    lanes = -(-blades // LANES) * LANES
    return RodArrays(active=active, forms=forms,
                     coords=np.zeros((2, nb, lanes)), line=np.zeros((6, q, lanes)), curve=np.zeros((q, 6, lanes)),
                     place=np.zeros((q, 6, lanes)), shape=np.zeros((2, q, nb, lanes)),
                     jacobian=np.zeros((2, q, nb, lanes)), mass=np.zeros((nb, nb, lanes)),
                     factor=np.zeros((nb, nb, lanes)), frames=np.zeros((4, lanes)),
                     moments=np.zeros((3, nb, lanes)), coupling=np.zeros((nb, 4, lanes)),
                     solved=np.zeros((nb, 4, lanes)), loads=np.zeros((q, 4, lanes)), tails=np.zeros((q, 4, lanes)),
                     tips=np.zeros((2, lanes)), spare=np.zeros((4, lanes)), resultants=np.zeros((12, lanes)),
                     blade_force=np.zeros((nb, 2, lanes)), tip_vector=np.zeros((blades, 3)),
                     tip_force=np.zeros((blades, 3)), disk_mass=np.zeros((4, 4)), disk_force=np.zeros((2, 4)),
                     operator=np.ascontiguousarray(operator, dtype=float), effective_mass=np.zeros((ns, ns)),
                     shaft_factor=np.zeros((ns, ns)))
