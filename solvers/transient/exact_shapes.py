"""The exact blades' shapes in the kernel, every blade at once (the blade index innermost, so that each
loop runs over the blades in vector lanes): ``exact_blade.rod_shape`` for N blades.

For blade j with coordinates q (angles a, stretches e) and rates q', at the Gauss points s_p:

    psi = A a,  lambda = 1 + E e,  t = lambda (cos, sin) psi,
    t' = lambda' (cos, sin) psi + lambda psi' (-sin, cos) psi,
    t''_quad = 2 lambda' psi' (-sin, cos) psi - lambda psi'^2 (cos, sin) psi    (the part without q'')

and (X, Y) = (r, 0) + I t, their rates I t' and quadratic accelerations I t''_quad (I the spectral
integral). The cosines and sines come from ``sincos``, a polynomial that the compiler vectorises (the
library's scalar sin and cos took 5 us of the 336 points a right-hand side).

Units: SI; angles [rad], positions [m], rates [m/s], accelerations [m/s^2]."""

from __future__ import annotations

import numpy as np
from numba import njit

from .compiled import VECTOR

#: pi / 2 in two parts (fdlibm's pio2_1, pio2_1t): x - k pi/2 exact to ~1e-21 k
PIO2_HI, PIO2_LO = 1.57079632673412561417e+00, 6.07710050650619224932e-11
#: fdlibm's minimax polynomials of sin and cos on [-pi/4, pi/4] (errors below one unit in the last place)
SIN_COEFFS = (-1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04,
              2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10)
COS_COEFFS = (4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05,
              -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11)


@njit(cache=True, inline='always')
def sincos(x):
    """(cos x, sin x) of an angle x [rad], within 2.5e-16 of the library's up to |x| = 20 and 1e-15 up to
    1e4 (``tests/test_exact_blade.py``, compiled as in the kernel's vector loops): x reduced by
    k pi/2 (Cody-Waite, two parts) to |r| <= pi/4, fdlibm's polynomials there, the quadrant by selects
    (no branch, no integer: the compiler vectorises it). NaN gives NaN."""
    k = np.floor(x * (2.0 / np.pi) + 0.5)
    r = (x - k * PIO2_HI) - k * PIO2_LO
    z = r * r
    s1, s2, s3, s4, s5, s6 = SIN_COEFFS
    c1, c2, c3, c4, c5, c6 = COS_COEFFS
    sin_r = r + r * z * (s1 + z * (s2 + z * (s3 + z * (s4 + z * (s5 + z * s6)))))
    cos_r = 1.0 - 0.5 * z + z * z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * (c5 + z * c6)))))
    quadrant = k - 4.0 * np.floor(0.25 * k)  # 0, 1, 2, 3
    odd = quadrant == 1.0 or quadrant == 3.0
    c = sin_r if odd else cos_r
    s = cos_r if odd else sin_r
    c = -c if quadrant == 1.0 or quadrant == 2.0 else c
    s = -s if quadrant >= 2.0 else s
    return c, s


@njit(**VECTOR)
def sincos_rows(x, c, s):
    """c, s = cos x, sin x elementwise for (m, N) arrays (``sincos``)."""
    for p in range(x.shape[0]):
        for j in range(x.shape[1]):
            c[p, j], s[p, j] = sincos(x[p, j])


@njit(cache=True, inline='always')
def coordinate_columns(y, n, kernel, state):
    """Every blade's coordinates and rates as columns, rods.coords (2, n_b, N): the blade index innermost;
    a lost blade's as 0 (straight, at rest: its arrays stay well-posed, its results unused, its tip
    deflection 0 as the modal kernel's; its own coordinates in y keep the rate of the loss)."""
    ns, nb = kernel.shaft.centre.shape[1], kernel.blades.modes
    cols = kernel.rods.coords
    for j in range(kernel.blades.count):
        base = ns + j * nb
        here = state.present[j]
        for a in range(nb):
            cols[0, a, j] = y[base + a] if here else 0.0
            cols[1, a, j] = y[n + base + a] if here else 0.0


@njit(**VECTOR)
def line_fields(forms, coords, line):
    """line (6, Q, N) <- psi, psi', lambda, lambda', cos psi, sin psi at every blade's points from the
    coordinate columns (2, n, N): psi = A a, lambda = 1 + E e."""
    A, E = forms.angle, forms.stretch
    na, ne, count = A.shape[1], E.shape[1], coords.shape[2]
    for p in range(A.shape[0]):
        for j in range(count):
            line[0, p, j] = line[1, p, j] = 0.0
            line[2, p, j], line[3, p, j] = 1.0, 0.0
        for k in range(na):
            a = A[p, k]
            for j in range(count):
                line[0, p, j] += a * coords[0, k, j]
                line[1, p, j] += a * coords[1, k, j]
        for k in range(ne):
            e = E[p, k]
            for j in range(count):
                line[2, p, j] += e * coords[0, na + k, j]
                line[3, p, j] += e * coords[1, na + k, j]
    sincos_rows(line[0], line[4], line[5])


@njit(**VECTOR)
def curve_fields(line, curve):
    """curve (Q, 6, L) <- the tangent t, its rate t' and its acceleration without q'' (module docstring)."""
    for p in range(line.shape[1]):
        for j in range(line.shape[2]):
            dpsi, lam, dlam, c, s = line[1, p, j], line[2, p, j], line[3, p, j], line[4, p, j], line[5, p, j]
            curve[p, 0, j], curve[p, 1, j] = lam * c, lam * s
            curve[p, 2, j] = dlam * c - lam * dpsi * s
            curve[p, 3, j] = dlam * s + lam * dpsi * c
            curve[p, 4, j] = -2.0 * dlam * dpsi * s - lam * dpsi * dpsi * c
            curve[p, 5, j] = 2.0 * dlam * dpsi * c - lam * dpsi * dpsi * s


@njit(**VECTOR)
def integrate_columns(matrix, fields, out):
    """out[p, c, j] = sum_q matrix[p, q] fields[q, c, j] for (Q, m, L) fields: one product over the
    m L columns."""
    nq, flat = fields.shape[0], fields.shape[1] * fields.shape[2]
    rows, into = fields.reshape(nq, flat), out.reshape(nq, flat)
    for p in range(matrix.shape[0]):
        for t in range(flat):
            into[p, t] = 0.0
        for q in range(nq):
            w = matrix[p, q]
            for t in range(flat):
                into[p, t] += w * rows[q, t]


@njit(cache=True, inline='always')
def shapes_of(y, n, kernel, state):
    """Every blade's shape at the state y: rods.coords, line, curve and place (Q, 6, L): the positions
    (X, Y) from the shaft axis, their rates and quadratic accelerations (``exact_blade.rod_shape``)."""
    rods = kernel.rods
    coordinate_columns(y, n, kernel, state)
    line_fields(rods.forms, rods.coords, rods.line)
    curve_fields(rods.line, rods.curve)
    integrate_columns(rods.forms.integral, rods.curve, rods.place)
    for p in range(rods.place.shape[0]):
        for j in range(rods.place.shape[2]):
            rods.place[p, 0, j] += rods.forms.root_radius


@njit(cache=True, inline='always')
def tip_of(j, kernel):
    """(X(L), Y(L), X'(L), Y'(L)) [m, m/s] of blade j: its tip in the blade plane and its rate
    (``exact_blade.tip_place``)."""
    forms, curve = kernel.rods.forms, kernel.rods.curve
    x, y, vx, vy = forms.root_radius, 0.0, 0.0, 0.0
    for p in range(forms.weights.size):
        w = forms.weights[p]
        x += w * curve[p, 0, j]
        y += w * curve[p, 1, j]
        vx += w * curve[p, 2, j]
        vy += w * curve[p, 3, j]
    return x, y, vx, vy
