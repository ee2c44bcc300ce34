"""The exact blades' configuration-dependent masses, their couplings to the disk and the shaft's effective
mass, every blade at once (the blade index innermost, so that each product runs over the blades in vector
loops).

Blade j's points move by dX_p = J_X[p] dq, dY_p = J_Y[p] dq (``jacobians``): with the tangent
t = lambda (cos, sin) psi and the positions (X, Y)(s_p) = (r, 0) + sum_q I_pq t_q (the spectral integral
of ``exact_blade``), J = I G with G = dt/dq at the points,

    G_X = [-lambda sin(psi) A | cos(psi) E],   G_Y = [lambda cos(psi) A | sin(psi) E]

(A, E the angle and stretch functions at the points). The kinetic energy 1/2 int rho A |(X, Y)'|^2 by
the Gauss rule gives the mass

    M_j = sum_p rho A w_p (J_X[p]^T J_X[p] + J_Y[p]^T J_Y[p])

(equal to ``exact_blade.rod_mass``, A^T (H o lambda lambda^T o cos(psi_p - psi_q)) A etc. with
H = rho A I^T W I, by that factorisation of H; O(Q^2 n) either way, here as one product of I with every
blade's G). The blade's coupling to the disk needs the same Jacobians' moments: int rho A J (the
translation along e_r and n_j) and int rho A J . (-Y, X) (the rotation about the chord).

Units: SI; J [m per unit coordinate], M [kg m^2 per unit coordinates^2]."""

from __future__ import annotations

import numpy as np
from numba import njit

from .compiled import HOT, VECTOR
from .exact_shapes import integrate_columns
from .linalg import cholesky_factor


@njit(**VECTOR)
def jacobians(forms, line, shape, jac):
    """G = dt/dq (2, Q, n, N) of every blade at its points (``line``: lambda, cos psi, sin psi in rows
    2, 4, 5), then J = I G (2, Q, n, N) [m]: the points' displacements per unit coordinate along (e_r, n_j)."""
    A, E, integral = forms.angle, forms.stretch, forms.integral
    na, ne, nq, count = A.shape[1], E.shape[1], A.shape[0], line.shape[2]
    for p in range(nq):
        for k in range(na):
            a = A[p, k]
            for j in range(count):
                lam = a * line[2, p, j]
                shape[0, p, k, j] = -lam * line[5, p, j]
                shape[1, p, k, j] = lam * line[4, p, j]
        for k in range(ne):
            e = E[p, k]
            for j in range(count):
                shape[0, p, na + k, j] = e * line[4, p, j]
                shape[1, p, na + k, j] = e * line[5, p, j]
    for c in range(2):  # J = I G, over the blades' (n, N) columns as one row of n N
        integrate_columns(integral, shape[c], jac[c])


@njit(**VECTOR)
def masses_of(forms, jac, mass):
    """M (n, n, N) of every blade: sum_p rho A w_p (J_X[p]^T J_X[p] + J_Y[p]^T J_Y[p])."""
    nb, count = jac.shape[2], jac.shape[3]
    for k in range(nb):
        for m in range(k, nb):
            for j in range(count):
                mass[k, m, j] = 0.0
            for p in range(forms.weights.size):
                wp = forms.mass_per_length * forms.weights[p]
                for j in range(count):
                    mass[k, m, j] += wp * (jac[0, p, k, j] * jac[0, p, m, j] + jac[1, p, k, j] * jac[1, p, m, j])
            for j in range(count):
                mass[m, k, j] = mass[k, m, j]


@njit(**VECTOR)
def factor_columns(mass, factor):
    """The lower Cholesky factors (n, n, N) of every blade's mass (n, n, N)."""
    nb, count = mass.shape[0], mass.shape[2]
    for i in range(nb):
        for c in range(i + 1):
            for j in range(count):
                factor[i, c, j] = mass[i, c, j]
            for k in range(c):
                for j in range(count):
                    factor[i, c, j] -= factor[i, k, j] * factor[c, k, j]
            if i == c:
                for j in range(count):
                    factor[i, i, j] = np.sqrt(factor[i, i, j])
            else:
                for j in range(count):
                    factor[i, c, j] /= factor[c, c, j]


@njit(**VECTOR)
def solve_columns(factor, rhs):
    """Solve M_j x = b for every blade j and each of the m right-hand sides rhs (n, m, N), with the factors
    (n, n, N) of ``factor_columns``; x overwrites rhs."""
    nb, m, count = rhs.shape[0], rhs.shape[1], rhs.shape[2]
    for i in range(m):
        for r in range(nb):
            for k in range(r):
                for j in range(count):
                    rhs[r, i, j] -= factor[r, k, j] * rhs[k, i, j]
            for j in range(count):
                rhs[r, i, j] /= factor[r, r, j]
        for r in range(nb - 1, -1, -1):
            for k in range(r + 1, nb):
                for j in range(count):
                    rhs[r, i, j] -= factor[k, r, j] * rhs[k, i, j]
            for j in range(count):
                rhs[r, i, j] /= factor[r, r, j]


@njit(**VECTOR)
def couplings(forms, place, jac, frames, sx, sy, moments, coupling):
    """Every blade's coupling B_j (n, 4, N) to the disk's (c_x, c_y, phi_x, phi_y) at the slopes (sx, sy)
    [rad]: the moments (3, n, N) int rho A J_X, int rho A J_Y (translation along e_r, n_j) and
    int rho A (-Y J_X + X J_Y) (rotation about the chord), then

        B[:, 0] = (R^T e_x) . e_r m_X + (R^T e_x) . n_j m_Y   (R^T e_x = (1, 0, sx); e_y likewise)
        B[:, 2] = (Omega_x . c_j) m_chord,  Omega_x = (0, 1, sy / 2);   Omega_y = (-1, 0, -sx / 2)

    ``frames`` (4, N): cos theta_j, sin theta_j, and cos, sin of the stagger in rows 2, 3."""
    nb, count = jac.shape[2], jac.shape[3]
    for k in range(nb):
        for j in range(count):
            moments[0, k, j] = moments[1, k, j] = moments[2, k, j] = 0.0
        for p in range(forms.weights.size):
            wp = forms.mass_per_length * forms.weights[p]
            for j in range(count):
                jx, jy = jac[0, p, k, j], jac[1, p, k, j]
                moments[0, k, j] += wp * jx
                moments[1, k, j] += wp * jy
                moments[2, k, j] += wp * (place[p, 0, j] * jy - place[p, 1, j] * jx)
    for j in range(count):
        ct, st, cb, sb = frames[0, j], frames[1, j], frames[2, j], frames[3, j]
        # e_r = (ct, st, 0), n_j = (-cb st, cb ct, -sb), chord c_j = (-sb st, sb ct, cb)
        ux0, ux1 = ct, -cb * st - sx * sb
        uy0, uy1 = st, cb * ct - sy * sb
        omega_x = sb * ct + 0.5 * sy * cb
        omega_y = sb * st - 0.5 * sx * cb
        for k in range(nb):
            m0, m1, m2 = moments[0, k, j], moments[1, k, j], moments[2, k, j]
            coupling[k, 0, j] = ux0 * m0 + ux1 * m1
            coupling[k, 1, j] = uy0 * m0 + uy1 * m1
            coupling[k, 2, j] = omega_x * m2
            coupling[k, 3, j] = omega_y * m2


@njit(**VECTOR)
def schur_block(coupling, solved, present, out):
    """out (4, 4) -= sum over the present blades of B_j^T M_j^-1 B_j."""
    nb, count = coupling.shape[0], present.shape[0]
    for a in range(4):
        for b in range(4):
            acc = 0.0
            for k in range(nb):
                for j in range(count):
                    if present[j]:
                        acc += coupling[k, a, j] * solved[k, b, j]
            out[a, b] -= acc


@njit(cache=True, inline='always')
def add_disk_mass(j, kernel, out):
    """A_j of blade j: its mass m_b on the centre, int rho A rho_z on centre-slope, and its rotary inertia
    on the slopes [[int (rho_z^2 + rho_x^2), int rho_x rho_y], [., int (rho_z^2 + rho_y^2)]] rho A (zeroth
    order in the tilt), added to ``out`` (4, 4); rho = X e_r + Y n_j."""
    forms, place, blades = kernel.rods.forms, kernel.rods.place, kernel.blades
    ct, st = kernel.scratch.cos_angle[j], kernel.scratch.sin_angle[j]
    cb, sb = blades.cos_stagger, blades.sin_stagger
    rho_a, w = forms.mass_per_length, forms.weights
    m = rz = xx = yy = zz = xy = 0.0
    for p in range(w.size):
        x, y = place[p, 0, j], place[p, 1, j]
        r0, r1, r2 = x * ct - y * cb * st, x * st + y * cb * ct, -y * sb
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
def blade_frames_columns(kernel, frames):
    """frames (4, N) <- cos theta_j, sin theta_j, cos beta, sin beta of every blade."""
    s, blades = kernel.scratch, kernel.blades
    for j in range(blades.count):
        frames[0, j], frames[1, j] = s.cos_angle[j], s.sin_angle[j]
        frames[2, j], frames[3, j] = blades.cos_stagger, blades.sin_stagger


@njit(**HOT)
def rod_masses(y, kernel, state):
    """Every blade's mass M_j (its factor into ``rods.factor``), coupling B_j and M_j^-1 B_j
    (``rods.coupling``, ``rods.solved``), A = sum_j (A_j - B_j^T M_j^-1 B_j) over the present blades
    into ``rods.disk_mass``, and the shaft's effective mass M_0 + S^T A S with its Cholesky factor
    (``rods.shaft_factor``), after ``rod_contacts`` (the blades' shapes) at this state; returns the
    lateral size n."""
    rods, shaft = kernel.rods, kernel.shaft
    ns = shaft.centre.shape[1]
    n = ns + kernel.blades.count * kernel.blades.modes
    sx = sy = 0.0
    for k in range(ns):
        sx += shaft.slope[0, k] * y[k]
        sy += shaft.slope[1, k] * y[k]
    jacobians(rods.forms, rods.line, rods.shape, rods.jacobian)
    masses_of(rods.forms, rods.jacobian, rods.mass)
    factor_columns(rods.mass, rods.factor)
    blade_frames_columns(kernel, rods.frames)
    couplings(rods.forms, rods.place, rods.jacobian, rods.frames, sx, sy, rods.moments, rods.coupling)
    solved = rods.solved
    for k in range(solved.shape[0]):
        for i in range(4):
            for j in range(solved.shape[2]):
                solved[k, i, j] = rods.coupling[k, i, j]
    solve_columns(rods.factor, solved)
    rods.disk_mass[:, :] = 0.0
    for j in range(kernel.blades.count):
        if state.present[j]:
            add_disk_mass(j, kernel, rods.disk_mass)
    schur_block(rods.coupling, solved, state.present, rods.disk_mass)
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
