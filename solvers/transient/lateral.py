"""The lateral equations of the shaft and the blades at a given spin acceleration (``coupling`` with the
blade angles exact, in closed form per blade, so that the hot loop assembles no matrix per blade).

For blade j, with c = S_c f, phi = S_phi f (disk centre and slopes), p_t = e_t . phi,
c_b = cos(beta), s_b = sin(beta), y1 = int rhoA Y, yr = int rhoA (r+s) Y:

  blade:  m X'' + c_b y1 (e_t . c'') + s_b yr (e_r . phi'') + 2 Omega s_b yr (e_t . phi')
          + C_b X' + (K_b + Omega^2 K_cf [- Omega^2 c_b^2 m] - F_j G) X + dOmega s_b yr p_t
          = -dOmega c_b yr - mu F_j c_b Y(L)
  shaft:  the same Lagrangian's shaft rows, collected as loads on S_c^T and S_phi^T (``disk_loads``),
          plus the shaft, disk and bearing terms (``shaft_forces``), the unbalances and the contact
          forces -F_j e_r - mu F_j e_t at the tip.

F_j >= 0 is the radial contact force on tip j, which enters the blade's geometric stiffness as the
compressive tip load F_a = -F_j (pulse buckling). The mass matrix is time-varying; its solve is
reduced to the shaft coordinates by a Schur complement of the blade blocks (``effective_mass``),
built from 2x2 sums of the blades' frames, which enter through the disk's four coordinates: while they
turn (a blade lost) its inverse is a rank-4 update of the first one (``update_inverse``). Each function
works on every blade at once (see ``contacts``), with the blade frames of ``contacts.blade_frames`` in
the scratch."""

from __future__ import annotations

import numpy as np
from numba import njit

from .compiled import FAST, HOT_INLINE
from .linalg import cholesky_factor, cholesky_inverse, matvec, small_inverse


@njit(cache=True, inline='always')
def shaft_forces(y, n, kernel, alive, out):
    """out = -C f' - Omega G f' - K f - Omega K_I f - T_0 K_T f - the bearing forces [N]: the shaft's
    right-hand side without the blades and the unbalances (bearings that failed carry nothing)."""
    shaft, brg = kernel.shaft, kernel.bearings
    ns = shaft.centre.shape[1]
    w = y[2 * n + 1]
    qs = y[:ns]
    qsd = y[n:n + ns]
    matvec(shaft.damping, qsd, out, -1.0, False)
    matvec(shaft.gyroscopic, qsd, out, -w, True)
    matvec(shaft.stiffness, qs, out, -1.0, True)
    matvec(shaft.circulatory, qs, out, -w, True)
    matvec(shaft.torque_operator, qs, out, -shaft.torque, True)
    st = brg.station
    for i in range(st.shape[0]):
        if alive[i]:
            _, _, fx, fy = bearing_force(i, y, n, brg)
            for m in range(ns):
                out[m] -= st[i, 0, m] * fx + st[i, 1, m] * fy


@njit(cache=True, inline='always')
def bearing_force(i, y, n, brg):
    """Bearing i's shaft displacement (u, v) [m] and force (f_x, f_y) = K (u, v) + D (u', v') [N] at the
    state y (n: the lateral coordinates' count), by loops (no temporaries in the per-step path)."""
    st, k, c = brg.station, brg.stiffness, brg.damping
    u = v = ud = vd = 0.0
    for m in range(st.shape[2]):
        u += st[i, 0, m] * y[m]
        v += st[i, 1, m] * y[m]
        ud += st[i, 0, m] * y[n + m]
        vd += st[i, 1, m] * y[n + m]
    fx = k[i, 0, 0] * u + k[i, 0, 1] * v + c[i, 0, 0] * ud + c[i, 0, 1] * vd
    fy = k[i, 1, 0] * u + k[i, 1, 1] * v + c[i, 1, 0] * ud + c[i, 1, 1] * vd
    return u, v, fx, fy


@njit(cache=True, inline='always')
def unbalance(t, theta, unb, which):
    """(m_r [kg m], fixed-frame angle [rad]) of unbalance ``which``: 0 the residual one (always), 1 the
    lost blade's (m_r = 0 before the loss)."""
    if which == 0:
        return unb.residual_moment, theta + unb.residual_angle
    return (unb.loss_moment if t >= unb.loss_time else 0.0), theta + unb.loss_angle


@njit(cache=True, inline='always')
def unbalance_force(t, theta, w, wdot, unb):
    """Total force [N] (x, y) of the unbalances at the disk, m_r (Omega^2 e_u - dOmega/dt e_t)."""
    fux = fuy = 0.0
    for which in range(2):
        mr, ang = unbalance(t, theta, unb, which)
        fux += mr * (w * w * np.cos(ang) + wdot * np.sin(ang))
        fuy += mr * (w * w * np.sin(ang) - wdot * np.cos(ang))
    return fux, fuy


@njit(cache=True, inline='always')
def blade_stiffness(w, blades, out):
    """out = (K_b + Omega^2 K_cf [- Omega^2 cos^2(beta) M_b])^T [N/m]: a blade's stiffness at spin w,
    transposed (its column b is out's contiguous row b)."""
    cb, soft = blades.cos_stagger, blades.spin_softening
    kb, kcf, mb = blades.bending, blades.centrifugal, blades.mass
    for a in range(blades.modes):
        for b in range(blades.modes):
            out[b, a] = kb[a, b] + w * w * kcf[a, b]
            if soft:
                out[b, a] -= w * w * cb * cb * mb[a, b]


@njit(cache=True, inline='always')
def tangential_slopes(y, n, kernel, present):
    """p_t = e_t . phi [rad] and p_t' [rad/s] of every present blade, into the scratch."""
    sp, s = kernel.shaft.slope, kernel.scratch
    cos_j, sin_j, pt, pdt = s.cos_angle, s.sin_angle, s.slope_t, s.slope_rate_t
    phx = phy = pdx = pdy = 0.0
    for k in range(sp.shape[1]):
        phx += sp[0, k] * y[k]
        phy += sp[1, k] * y[k]
        pdx += sp[0, k] * y[n + k]
        pdy += sp[1, k] * y[n + k]
    for j in range(present.shape[0]):
        if present[j]:
            et0, et1 = -sin_j[j], cos_j[j]
            pt[j] = et0 * phx + et1 * phy
            pdt[j] = et0 * pdx + et1 * pdy


@njit(cache=True, inline='always')
def blade_right_hand_sides(y, n, wdot, kernel, state):
    """rb_j [N] of every blade (scratch.blade_rhs, columns; an absent blade's is not used), its equation
    without the disk accelerations: -(K(Omega) - F_j G) X - C_b X' - 2 Omega s_b yr p_t' - dOmega s_b yr p_t
    - dOmega c_b yr + Q_eta Y(L), Q_eta the tip's load (``contacts.tip_loads``; -mu F_j c_b in the paper's
    form), from the blades' columns and G X of ``contacts.tip_kinematics`` at this state."""
    blades, s, tips = kernel.blades, kernel.scratch, state.tips
    nb, count, w = blades.modes, blades.count, y[2 * n + 1]
    cb, sb = blades.cos_stagger, blades.sin_stagger
    kw, gx, cbl, ytip, yr = s.blade_stiffness, s.geometric_x, blades.damping, blades.tip, blades.radius_moment
    rb, pt, pdt, tip_load, spin = s.blade_rhs, s.slope_t, s.slope_rate_t, s.load_eta, s.spin_coupling
    X, V, force = s.blade_coords, s.blade_rates, tips.force
    blade_stiffness(w, blades, kw)
    for j in range(count):
        spin[j] = 2.0 * w * sb * pdt[j] + wdot * (sb * pt[j] + cb)
    for a in range(nb):
        row, ga, ya, ta = rb[a], gx[a], yr[a], ytip[a]
        for j in range(count):  # G X_j of ``contacts.tip_kinematics``
            row[j] = force[j] * ga[j] - spin[j] * ya + tip_load[j] * ta
        for b in range(nb):  # K (kw = K^T) and C_b (symmetric) times X_b, X_b' of every blade
            k_ab, c_ab, xb, vb = kw[b, a], cbl[b, a], X[b], V[b]
            for j in range(count):
                row[j] -= k_ab * xb[j] + c_ab * vb[j]


@njit(cache=True, inline='always')
def blade_solves(kernel):
    """M_b^-1 rb_j of every blade (scratch.blade_solve, columns) and the moments y1 . X_j, yr . X_j,
    y1 . X_j', y1 . M_b^-1 rb_j, yr . M_b^-1 rb_j (the blade's coupling to the disk, Eq. 34)."""
    blades, s = kernel.blades, kernel.scratch
    nb, count, minv, y1, yr = blades.modes, blades.count, blades.mass_inv, blades.first_moment, blades.radius_moment
    rb, solve, X, V = s.blade_rhs, s.blade_solve, s.blade_coords, s.blade_rates
    y1x, yrx, y1xd, my1, myr = s.first_x, s.radius_x, s.first_rate, s.first_solve, s.radius_solve
    for j in range(count):
        y1x[j] = yrx[j] = y1xd[j] = my1[j] = myr[j] = 0.0
    for a in range(nb):
        row = solve[a]
        for j in range(count):
            row[j] = 0.0
        for b in range(nb):
            m, rbb = minv[a, b], rb[b]
            for j in range(count):
                row[j] += m * rbb[j]
        f, r, xa, va = y1[a], yr[a], X[a], V[a]
        for j in range(count):
            y1x[j] += f * xa[j]
            yrx[j] += r * xa[j]
            y1xd[j] += f * va[j]
            my1[j] += f * row[j]
            myr[j] += r * row[j]


@njit(cache=True, inline='always')
def disk_loads(t, y, n, wdot, kernel, state):
    """The blades' and the unbalances' loads on the disk, (centre x, centre y, slope x, slope y) [N, N m],
    each blade's as coefficients of e_r, e_t (its inertia and the tip's contact loads of
    ``contacts.tip_loads``) with the Schur correction by its own right-hand side
    (-c_b t_c (y1 M_b^-1 rb) - s_b r_p (yr M_b^-1 rb)), M_b^-1 rb_j into scratch.blade_solve; the sums
    of the blades' frames into scratch.frame_sums. Returns the loads and the present blades' total mass [kg]."""
    blades, s, unb = kernel.blades, kernel.scratch, kernel.unbalance
    theta, w = y[2 * n], y[2 * n + 1]
    cb, sb, j1, j2 = blades.cos_stagger, blades.sin_stagger, blades.radius_first, blades.radius_second
    frames, pt, pdt = s.frame_sums, s.slope_t, s.slope_rate_t
    acx, acy = unbalance_force(t, theta, w, wdot, unb)
    apx, apy = unb.axial_offset * acx, unb.axial_offset * acy
    frames[:] = 0.0
    mass = 0.0
    blade_solves(kernel)
    for j in range(blades.count):
        if not state.present[j]:
            continue
        mass += blades.total_mass
        er = (s.cos_angle[j], s.sin_angle[j])
        et = (-er[1], er[0])
        y1x, yrx = s.first_x[j], s.radius_x[j]
        rc = 2.0 * w * cb * s.first_rate[j] + wdot * cb * y1x + w * w * j1 + s.load_cr[j]
        tc = w * w * cb * y1x - wdot * j1 + s.load_ct[j]
        rp = -2.0 * w * j2 * pdt[j] - w * w * sb * yrx - wdot * j2 * pt[j] + s.load_sr[j]
        tp = s.load_st[j]
        my1, myr = s.first_solve[j], s.radius_solve[j]
        tc -= cb * my1
        rp -= sb * myr
        acx += rc * er[0] + tc * et[0]
        acy += rc * er[1] + tc * et[1]
        apx += rp * er[0] + tp * et[0]
        apy += rp * er[1] + tp * et[1]
        for a in range(2):
            for b in range(2):
                frames[0, a, b] += er[a] * er[b]
                frames[1, a, b] += et[a] * et[b]
                frames[2, a, b] += et[a] * er[b]
    return acx, acy, apx, apy, mass


@njit(cache=True, inline='always')
def disk_block(kernel, blade_mass, out):
    """D (4, 4) [kg, kg m, kg m^2]: what the present blades add to the shaft's effective mass through the
    disk, F = M_0 + P^T D P with P = (S_c; S_phi) (4, n_s) (``effective_mass``): on the centre m_b I -
    c_b^2 a11 sum e_t e_t^T, on the slopes (j2 - s_b^2 a22) sum e_r e_r^T, between them -c_b s_b a12
    sum e_t e_r^T (and its transpose), a = [y1; yr] M_b^-1 [y1, yr]; ``blade_mass`` the present blades'
    total [kg], the frame sums of ``disk_loads`` in the scratch."""
    blades = kernel.blades
    cb, sb, a2 = blades.cos_stagger, blades.sin_stagger, blades.schur
    alpha = blades.radius_second - sb * sb * a2[1, 1]
    beta = cb * cb * a2[0, 0]
    gam = cb * sb * a2[0, 1]
    frames = kernel.scratch.frame_sums
    rr, tt, tr = frames[0], frames[1], frames[2]
    for a in range(2):
        for b in range(2):
            out[a, b] = (blade_mass if a == b else 0.0) - beta * tt[a, b]
            out[a, 2 + b] = -gam * tr[a, b]
            out[2 + a, b] = -gam * tr[b, a]
            out[2 + a, 2 + b] = alpha * rr[a, b]


@njit(cache=True, inline='always')
def disk_row(shaft, r):
    """Column r of P = (S_c; S_phi): the disk centre's and slopes' share of shaft coordinate r."""
    return shaft.centre[0, r], shaft.centre[1, r], shaft.slope[0, r], shaft.slope[1, r]


@njit(cache=True, inline='always')
def effective_mass(kernel, d, out):
    """The shaft's effective mass [kg] with the blade blocks eliminated (their Schur complement),
    M_0 + P^T D P with D = ``disk_block`` (4, 4) in ``d``."""
    shaft = kernel.shaft
    for r in range(shaft.centre.shape[1]):
        pr = disk_row(shaft, r)
        for k in range(r + 1):
            pk = disk_row(shaft, k)
            val = shaft.mass[r, k]
            for a in range(4):
                for b in range(4):
                    val += pr[a] * d[a, b] * pk[b]
            out[r, k] = val
            out[k, r] = val


#: relative change of the blades' mass or frame sums below which the effective mass's factor is kept
FACTOR_TOLERANCE = 1e-13


@njit(cache=True, inline='always')
def factor_is_current(s, blade_mass):
    """Whether ``s.inverse`` is the inverse of the effective mass for these present blades: the effective
    mass depends on the state only through their mass and the frame sums (``effective_mass``), which are
    constant while N >= 3 evenly spaced blades are all present (sum e_r e_r^T = N/2 I at every angle);
    a change beyond FACTOR_TOLERANCE (round-off of the sums) stores the new key and asks for a new inverse."""
    key, frames = s.factor_key, s.frame_sums
    scale = max(abs(blade_mass), 1.0)
    same = abs(key[0] - blade_mass) <= FACTOR_TOLERANCE * scale
    fscale = max(abs(frames[0, 0, 0]) + abs(frames[0, 1, 1]), 1.0)
    for i in range(3):
        for a in range(2):
            for b in range(2):
                same = same and abs(key[1 + 4 * i + 2 * a + b] - frames[i, a, b]) <= FACTOR_TOLERANCE * fscale
    if same:  # NaN (no factor yet) compares unequal
        return True
    key[0] = blade_mass
    for i in range(3):
        for a in range(2):
            for b in range(2):
                key[1 + 4 * i + 2 * a + b] = frames[i, a, b]
    return False


@njit(cache=True, inline='always')
def refresh_inverse(kernel, blade_mass):
    """F^-1 of the effective mass for the present blades' mass [kg] and frame sums and the load response
    F^-1 P^T (n_s, 4) into the scratch: the solves of ``lateral`` and ``spin_rate_response`` become
    products, whose sums run side by side where a triangular solve's wait on each other. The first time
    (``factor_base``) by a Cholesky factor, which becomes the base; afterwards (a blade lost, the frame
    sums turning with the rotor) by the low-rank update of that base (``update_inverse``)."""
    s = kernel.scratch
    disk_block(kernel, blade_mass, s.disk_block)
    if np.isnan(s.base_disk[0, 0]):
        factor_base(kernel)
    else:
        update_inverse(s)


@njit(cache=True, inline='always')
def factor_base(kernel):
    """F_0 = M_0 + P^T D_0 P (D_0 = scratch.disk_block), its Cholesky factor, F_0^-1, W = F_0^-1 P^T and
    Q = P W into the scratch as the base of ``update_inverse``, and as the current inverse."""
    s, shaft = kernel.scratch, kernel.shaft
    ns = shaft.centre.shape[1]
    effective_mass(kernel, s.disk_block, s.effective_mass)
    cholesky_factor(s.effective_mass, s.factor)
    cholesky_inverse(s.factor, s.base_inverse)
    for r in range(ns):
        for c in range(4):
            acc = 0.0
            for k in range(ns):
                acc += s.base_inverse[r, k] * disk_row(shaft, k)[c]
            s.base_response[r, c] = acc
    for a in range(4):
        for c in range(4):
            acc = 0.0
            for k in range(ns):
                acc += disk_row(shaft, k)[a] * s.base_response[k, c]
            s.base_capacity[a, c] = acc
        for c in range(4):
            s.base_disk[a, c] = s.disk_block[a, c]
        for r in range(ns):
            s.load_response[r, a] = s.base_response[r, a]
    for r in range(ns):
        for k in range(ns):
            s.inverse[r, k] = s.base_inverse[r, k]


@njit(cache=True, inline='always')
def update_inverse(s):
    """F^-1 and F^-1 P^T for F = F_0 + P^T E P, E = D - D_0 (4, 4) (scratch.disk_block, base_disk), by the
    Woodbury identity from the base of ``factor_base``: with W = F_0^-1 P^T, Q = P W and C = I + E Q,
    F^-1 P^T = W C^-1 and F^-1 = F_0^-1 - W C^-1 E W^T: a 4x4 inverse and products instead of a factor."""
    ns = s.base_inverse.shape[0]
    d, d0, q, cap, w = s.disk_block, s.base_disk, s.base_capacity, s.capacity, s.base_response
    for a in range(4):
        for c in range(4):
            acc = 1.0 if a == c else 0.0
            for b in range(4):
                acc += (d[a, b] - d0[a, b]) * q[b, c]
            cap[a, c] = acc
    small_inverse(cap, s.capacity_inverse)
    ci, z, rows = s.capacity_inverse, s.load_response, s.update_rows
    for r in range(ns):
        for c in range(4):
            acc = 0.0
            for b in range(4):
                acc += w[r, b] * ci[b, c]
            z[r, c] = acc
    for a in range(4):
        for k in range(ns):
            acc = 0.0
            for b in range(4):
                acc += (d[a, b] - d0[a, b]) * w[k, b]
            rows[a, k] = acc
    for r in range(ns):
        for k in range(ns):
            acc = s.base_inverse[r, k]
            for a in range(4):
                acc -= z[r, a] * rows[a, k]
            s.inverse[r, k] = acc


@njit(cache=True, inline='always')
def disk_acceleration(rate, shaft, n):
    """(c''_x, c''_y, phi''_x, phi''_y) of the disk from the shaft accelerations rate[n:n + n_s]."""
    sc, sp = shaft.centre, shaft.slope
    cx = cy = px = py = 0.0
    for k in range(sc.shape[1]):
        a = rate[n + k]
        cx += sc[0, k] * a
        cy += sc[1, k] * a
        px += sp[0, k] * a
        py += sp[1, k] * a
    return cx, cy, px, py


@njit(cache=True, inline='always')
def blade_accelerations(n, kernel, present, out):
    """X_j'' = M_b^-1 (rb_j - c_b (e_t . c'') y1 - s_b (e_r . phi'') yr) of every blade (0 if absent),
    with the disk accelerations from out[n:n + n_s] and M_b^-1 rb_j from ``disk_loads``."""
    shaft, blades, s = kernel.shaft, kernel.blades, kernel.scratch
    ns, nb = shaft.centre.shape[1], blades.modes
    cb, sb = blades.cos_stagger, blades.sin_stagger
    cddx, cddy, pddx, pddy = disk_acceleration(out, shaft, n)
    solve, cos_j, sin_j = s.blade_solve, s.cos_angle, s.sin_angle
    v1, vr = blades.solved_first, blades.solved_radius
    for j in range(blades.count):
        base = n + ns + j * nb
        if not present[j]:
            for a in range(nb):
                out[base + a] = 0.0
            continue
        er0, er1 = cos_j[j], sin_j[j]
        tcdd = -er1 * cddx + er0 * cddy
        rpdd = er0 * pddx + er1 * pddy
        for a in range(nb):
            out[base + a] = solve[a, j] - cb * tcdd * v1[a] - sb * rpdd * vr[a]


@njit(**HOT_INLINE, fastmath=FAST)
def lateral(t, y, out, wdot, kernel, state):
    """dy/dt of the lateral (shaft and blade) coordinates at the spin acceleration ``wdot`` [rad/s^2], with
    the tips' contact forces in ``state.tips`` and the blade frames in the scratch; out[2n] = Omega,
    out[2n + 1] = wdot."""
    sc, sp = kernel.shaft.centre, kernel.shaft.slope
    ns = sc.shape[1]
    n = ns + kernel.blades.count * kernel.blades.modes
    rs = kernel.scratch.shaft_rhs
    shaft_forces(y, n, kernel, state.alive, rs)
    tangential_slopes(y, n, kernel, state.present)
    blade_right_hand_sides(y, n, wdot, kernel, state)
    acx, acy, apx, apy, mass = disk_loads(t, y, n, wdot, kernel, state)
    for k in range(ns):
        rs[k] += sc[0, k] * acx + sc[1, k] * acy + sp[0, k] * apx + sp[1, k] * apy
    s = kernel.scratch
    if not factor_is_current(s, mass):  # the blades' frame sums moved (a blade is gone): F^-1 anew
        refresh_inverse(kernel, mass)
    matvec(s.inverse, rs, out[n:n + ns], 1.0, False)
    for k in range(n):
        out[k] = y[n + k]
    blade_accelerations(n, kernel, state.present, out)
    out[2 * n] = y[2 * n + 1]
    out[2 * n + 1] = wdot


@njit(cache=True, inline='always')
def spin_rate_loads(t, y, n, kernel, state):
    """d/d(Omega') of ``disk_loads``: the disk's loads (centre x, y [N], slopes x, y [N m]) per unit spin
    acceleration [rad/s^2]. Per blade, with g_j = s_b p_t + c_b (rb_j's part -Omega' g_j yr) and
    a = ``BladeArrays.schur``: r_c' = c_b y1.X, t_c' = -j1 + c_b g_j a_01, r_p' = -j2 p_t + s_b g_j a_11;
    the unbalances' m_r (sin, -cos)(angle), at the axial offset for the slopes; y1 . X_j as ``disk_loads``
    at this state left it."""
    blades, s, unb = kernel.blades, kernel.scratch, kernel.unbalance
    theta = y[2 * n]
    cb, sb, j1, j2, a2 = blades.cos_stagger, blades.sin_stagger, blades.radius_first, blades.radius_second, blades.schur
    acx, acy = unbalance_force(t, theta, 0.0, 1.0, unb)
    apx, apy = unb.axial_offset * acx, unb.axial_offset * acy
    for j in range(blades.count):
        if not state.present[j]:
            continue
        er0, er1 = s.cos_angle[j], s.sin_angle[j]
        g = sb * s.slope_t[j] + cb
        rc = cb * s.first_x[j]
        tc = -j1 + cb * g * a2[0, 1]
        rp = -j2 * s.slope_t[j] + sb * g * a2[1, 1]
        acx += rc * er0 - tc * er1
        acy += rc * er1 + tc * er0
        apx += rp * er0
        apy += rp * er1
    return acx, acy, apx, apy


@njit(**HOT_INLINE, fastmath=FAST)
def spin_rate_response(t, y, out, kernel, state):
    """d(dy/dt)/d(Omega') of the modal blades' ``lateral`` [per rad/s^2] into ``out`` (the equations are
    affine in the spin acceleration): the shaft's F^-1 (S_c^T, S_phi^T) of ``spin_rate_loads``, each
    blade's M_b^-1 (-g_j yr - c_b (e_t . c'') y1 - s_b (e_r . phi'') yr), nothing in the positions; the
    effective mass's load response and p_t as ``lateral`` at this state left them."""
    sc, blades, s = kernel.shaft.centre, kernel.blades, kernel.scratch
    ns, nb, cb, sb = sc.shape[1], blades.modes, blades.cos_stagger, blades.sin_stagger
    n = ns + blades.count * nb
    acx, acy, apx, apy = spin_rate_loads(t, y, n, kernel, state)
    for k in range(n):
        out[k] = 0.0
    z = s.load_response
    for k in range(ns):
        out[n + k] = z[k, 0] * acx + z[k, 1] * acy + z[k, 2] * apx + z[k, 3] * apy
    cddx, cddy, pddx, pddy = disk_acceleration(out, kernel.shaft, n)
    v1, vr = blades.solved_first, blades.solved_radius
    for j in range(blades.count):
        base = n + ns + j * nb
        if not state.present[j]:
            for a in range(nb):
                out[base + a] = 0.0
            continue
        er0, er1 = s.cos_angle[j], s.sin_angle[j]
        tcdd = -er1 * cddx + er0 * cddy
        rpdd = er0 * pddx + er1 * pddy
        g = sb * s.slope_t[j] + cb
        for a in range(nb):
            out[base + a] = -(g + sb * rpdd) * vr[a] - cb * tcdd * v1[a]
    out[2 * n] = 0.0
    out[2 * n + 1] = 1.0
