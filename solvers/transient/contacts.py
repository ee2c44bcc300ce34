"""The tips against the case, per blade (Sections 2, 4; Eqs. 3, 22-23): the radial contact force of the
rigid case (penalty) and the lining (skating or cutting), friction and ploughing, from the blade's
kinematics (``solvers.blade_kinematics``) and the laws of ``solvers.contact``.

Each function works on every blade at once (its loop inside, the arrays taken from the named structures
once): numba passes a named tuple of arrays by value and counts references to each array, which costs
more than the physics in a call made per blade."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..blade_kinematics import (
    TipGradient,
    TipPlace,
    blade_angle,
    lining_cell,
    reach_gradient,
    tip_reach,
    tip_sliding_velocity,
)
from ..blade_kinematics import tip_loads as tip_loads_of
from ..contact import filler_force, friction_coefficient, lining_stiffness_per_tip, penalty_force, plough_torque
from .compiled import FAST, HOT_INLINE


class DiskMotion(NamedTuple):
    """Disk centre c = (x, y) [m] and its velocity (vx, vy) [m/s]; its slopes (u', v')(l) = (sx, sy) [rad]
    and their rates (svx, svy) [rad/s]."""

    x: float
    y: float
    vx: float
    vy: float
    sx: float
    sy: float
    svx: float
    svy: float


@njit(cache=True, inline='always')
def disk_motion(y, centre, slope, n):
    """The disk's centre and slopes and their rates from the shaft coordinates f = y[:n_s] and
    f' = y[n:n + n_s]."""
    cx = cy = cdx = cdy = sx = sy = sdx = sdy = 0.0
    for k in range(centre.shape[1]):
        qk = y[k]
        qdk = y[n + k]
        cx += centre[0, k] * qk
        cy += centre[1, k] * qk
        cdx += centre[0, k] * qdk
        cdy += centre[1, k] * qdk
        sx += slope[0, k] * qk
        sy += slope[1, k] * qk
        sdx += slope[0, k] * qdk
        sdy += slope[1, k] * qdk
    return DiskMotion(cx, cy, cdx, cdy, sx, sy, sdx, sdy)


@njit(cache=True, inline='always')
def blade_frames(theta, blades, scratch):
    """theta_j and (cos, sin)(theta_j) of every blade at the rotor angle theta [rad], into the scratch:
    theta_j = theta + 2 pi (j + 1) / N (``blade_angle``), its cosine and sine by rotating the blades'
    places on the disk (``BladeArrays.pitch_cos``, ``pitch_sin``) by theta."""
    angle, cos_j, sin_j = scratch.blade_angle, scratch.cos_angle, scratch.sin_angle
    count = angle.shape[0]
    ct, st = np.cos(theta), np.sin(theta)
    for j in range(count):
        angle[j] = blade_angle(theta, j, count)
        cos_j[j] = ct * blades.pitch_cos[j] - st * blades.pitch_sin[j]
        sin_j[j] = st * blades.pitch_cos[j] + ct * blades.pitch_sin[j]


@njit(cache=True, inline='always')
def blade_columns(y, n, kernel):
    """The blades' coordinates and rates of the state y as columns, X[a, j] = y[n_s + j n_b + a] and
    X'[a, j] (scratch.blade_coords, blade_rates (n_b, N)): the blade index innermost, so that the products
    of every blade with the same matrices (G, K, C_b, M_b^-1) run over the blades in vector loops."""
    ns, nb = kernel.shaft.centre.shape[1], kernel.blades.modes
    X, V = kernel.scratch.blade_coords, kernel.scratch.blade_rates
    for j in range(kernel.blades.count):
        base = ns + j * nb
        for a in range(nb):
            X[a, j] = y[base + a]
            V[a, j] = y[n + base + a]


@njit(cache=True, inline='always')
def blade_products(kernel, deflection):
    """Of every blade's columns (``blade_columns``): eta_j(L) = Y(L) . X_j [m] (into ``deflection``), its
    rate, G X_j (scratch.geometric_x), X_j^T G X_j and (G X_j) . X_j' (the shortening's, Eq. 3)."""
    blades, s = kernel.blades, kernel.scratch
    geo, ytip, nb, count = blades.geometric, blades.tip, blades.modes, blades.count
    X, V, GX = s.blade_coords, s.blade_rates, s.geometric_x
    tipd, xgx, gxd = s.tip_rate, s.quadratic, s.quadratic_rate
    for j in range(count):
        deflection[j] = tipd[j] = xgx[j] = gxd[j] = 0.0
    for a in range(nb):
        ta, xa, va, ga = ytip[a], X[a], V[a], GX[a]
        for j in range(count):
            deflection[j] += ta * xa[j]
            tipd[j] += ta * va[j]
            ga[j] = 0.0
        for b in range(nb):
            g, xb = geo[a, b], X[b]
            for j in range(count):
                ga[j] += g * xb[j]
        for j in range(count):
            xgx[j] += xa[j] * ga[j]
            gxd[j] += ga[j] * va[j]


@njit(cache=True, inline='always')
def tip_kinematics(y, n, kernel, present, deflection):
    """Every tip's deflection eta_j(L) [m] (into ``deflection``; a lost blade's 0: it has no tip, and its
    coordinates, their accelerations zero, keep the rate of the loss) and, for the present blades, its radial
    reach d_j [m] (``blade_kinematics.tip_reach``), reach rate [m/s], sliding velocity on the case [m/s],
    G X_j [m], the reach's gradient and the disk centre's and slopes' components along the blade (into the
    scratch), with the blades' columns of y (``blade_columns``, left in the scratch for ``lateral``)."""
    sc, sp, blades, s = kernel.shaft.centre, kernel.shaft.slope, kernel.blades, kernel.scratch
    cb, sb = blades.cos_stagger, blades.sin_stagger
    R, complete = blades.tip_radius, kernel.contact.complete_tip
    cos_j, sin_j, reach, rate, slide = s.cos_angle, s.sin_angle, s.reach, s.reach_rate, s.slide
    w = y[2 * n + 1]
    disk = disk_motion(y, sc, sp, n)
    blade_columns(y, n, kernel)
    blade_products(kernel, deflection)
    for j in range(blades.count):
        if not present[j]:
            deflection[j] = 0.0
            continue
        tipd = s.tip_rate[j]
        er0, er1 = cos_j[j], sin_j[j]
        place = TipPlace(er0 * disk.x + er1 * disk.y, -er1 * disk.x + er0 * disk.y, er0 * disk.sx + er1 * disk.sy,
                         -er1 * disk.sx + er0 * disk.sy, deflection[j], s.quadratic[j])
        g = reach_gradient(place, R, cb, sb, complete)
        reach[j] = tip_reach(place, R, cb, sb, complete)
        rate[j] = (er0 * disk.vx + er1 * disk.vy + g.c_t * (-er1 * disk.vx + er0 * disk.vy)
                   + g.s_r * (er0 * disk.svx + er1 * disk.svy) + g.eta * tipd + w * g.theta - s.quadratic_rate[j])
        slide[j] = tip_sliding_velocity(er0, er1, disk.vx, disk.vy, w, R, cb, tipd)
        s.grad_ct[j], s.grad_sr[j], s.grad_eta[j], s.grad_theta[j] = g.c_t, g.s_r, g.eta, g.theta
        s.centre_t[j], s.slope_s_t[j], s.slope_s_r[j] = place.c_t, place.s_t, place.s_r


@njit(cache=True, inline='always')
def tip_forces(speed, kernel, state):
    """Every tip's contact force (case and lining), lining part, cutting flag, friction and ploughing
    torques (``state.tips``) from its kinematics in the scratch, and the loads they put on the disk
    and the blade (``tip_loads``); returns the total rub torque against the spin [N m]: friction,
    ploughing and the normal force's moment about the spin axis (the complete tip position only)."""
    law, blades, s, tips = kernel.contact, kernel.blades, kernel.scratch, state.tips
    R, stagger = blades.tip_radius, np.arccos(blades.cos_stagger)
    force, filler, cutting = tips.force, tips.filler, tips.cutting
    friction, plough = tips.friction_torque, tips.plough_torque
    present, wear, reach, rate, slide, angle = state.present, state.wear, s.reach, s.reach_rate, s.slide, s.blade_angle
    if blades.count == 0:  # no blade row
        return 0.0
    lining = lining_stiffness_per_tip(law.filler_stiffness, blades.count)
    torque = 0.0
    for j in range(blades.count):
        force[j] = filler[j] = cutting[j] = friction[j] = plough[j] = 0.0
        s.load_cr[j] = s.load_ct[j] = s.load_sr[j] = s.load_st[j] = s.load_eta[j] = 0.0
        if not present[j]:
            continue
        f_case = penalty_force(reach[j] - law.clearance, rate[j], law.tip_stiffness, law.case_damping,
                               law.case_exponent)
        f_fill, cuts = 0.0, False
        if reach[j] > law.filler_gap:  # the lining's wear (>= 0) only deepens its gap
            cell = lining_cell(angle[j], law.wear_bins)
            f_fill, cuts = filler_force(reach[j] - law.filler_gap - wear[cell], lining, law.shear_strength,
                                        law.chord)
        if f_case + f_fill <= 0.0:  # no contact: no friction, no ploughing, no loads
            continue
        force[j] = f_case + f_fill
        filler[j] = f_fill
        cutting[j] = 1.0 if cuts else 0.0
        mu = friction_coefficient(slide[j], law.friction_static, law.friction_dynamic, law.friction_velocity,
                                  law.stribeck_velocity)
        friction[j] = mu * force[j] * R
        if cuts:
            plough[j] = plough_torque(f_fill, speed, R, stagger, law.filler_density, law.shear_strength)
        torque += friction[j] + plough[j] + tip_loads(j, kernel, force[j], friction[j] / R, tips.deflection[j])
    return torque


@njit(cache=True, inline='always')
def tip_loads(j, kernel, force, mu_force, eta):
    """The generalized forces of tip j's normal force F = ``force`` [N] (along the case's normal) and
    friction mu F = ``mu_force`` [N] (along the case, against the sliding), with the tip deflection
    ``eta`` [m], as coefficients of the
    disk centre's e_r, e_t, the slopes' e_r, e_t and the blade's Y(L) (into the scratch); returns the
    normal force's moment against the spin, F d d / d theta [N m] (0 in the paper's form). The normal
    force's are -F grad d; the friction's -mu F (dP/dq . e_tau), e_tau the case's tangent, to first
    order in the displacements."""
    s, blades = kernel.scratch, kernel.blades
    place = TipPlace(0.0, s.centre_t[j], s.slope_s_r[j], s.slope_s_t[j], eta, 0.0)
    gradient = TipGradient(s.grad_ct[j], s.grad_sr[j], s.grad_eta[j], s.grad_theta[j])
    q = tip_loads_of(place, gradient, force, mu_force, blades.tip_radius, blades.cos_stagger, blades.sin_stagger,
                     kernel.contact.complete_tip)
    s.load_cr[j], s.load_ct[j], s.load_sr[j], s.load_st[j], s.load_eta[j] = q.c_r, q.c_t, q.s_r, q.s_t, q.eta
    if not kernel.contact.complete_tip:
        return 0.0
    return force * s.grad_theta[j]


@njit(**HOT_INLINE, fastmath=FAST)
def tip_contacts(y, kernel, state):
    """Every tip's contact at the state y (``state.tips``), with the blade frames already in the
    scratch (``blade_frames``); returns the total rub torque [N m] (friction + ploughing)."""
    n = kernel.shaft.centre.shape[1] + kernel.blades.count * kernel.blades.modes
    tip_kinematics(y, n, kernel, state.present, state.tips.deflection)
    return tip_forces(y[2 * n + 1], kernel, state)
