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

from ..blade_kinematics import blade_angle, lining_cell, tip_reach, tip_reach_rate, tip_sliding_velocity
from ..contact import filler_force, friction_coefficient, lining_stiffness_per_tip, penalty_force, plough_torque


class DiskMotion(NamedTuple):
    """Disk centre c = (x, y) [m] and its velocity (vx, vy) [m/s]."""

    x: float
    y: float
    vx: float
    vy: float


@njit(cache=True, inline='always')
def disk_motion(y, centre, n):
    """The disk centre and its velocity from the shaft coordinates f = y[:n_s] and f' = y[n:n + n_s]."""
    cx = cy = cdx = cdy = 0.0
    for k in range(centre.shape[1]):
        qk = y[k]
        qdk = y[n + k]
        cx += centre[0, k] * qk
        cy += centre[1, k] * qk
        cdx += centre[0, k] * qdk
        cdy += centre[1, k] * qdk
    return DiskMotion(cx, cy, cdx, cdy)


@njit(cache=True, inline='always')
def blade_frames(theta, scratch):
    """theta_j and (cos, sin)(theta_j) of every blade at the rotor angle theta [rad], into the scratch."""
    angle, cos_j, sin_j = scratch.blade_angle, scratch.cos_angle, scratch.sin_angle
    count = angle.shape[0]
    for j in range(count):
        th = blade_angle(theta, j, count)
        angle[j] = th
        cos_j[j] = np.cos(th)
        sin_j[j] = np.sin(th)


@njit(cache=True, inline='always')
def tip_kinematics(y, n, kernel, present, deflection):
    """Every tip's deflection eta_j(L) [m] (into ``deflection``) and, for the present blades, its radial
    reach d_j [m], reach rate [m/s] and sliding velocity on the case [m/s] (into the scratch)."""
    sc, blades, s = kernel.shaft.centre, kernel.blades, kernel.scratch
    geo, ytip, nb, cb, R = blades.geometric, blades.tip, blades.modes, blades.cos_stagger, blades.tip_radius
    cos_j, sin_j, reach, rate, slide = s.cos_angle, s.sin_angle, s.reach, s.reach_rate, s.slide
    w = y[2 * n + 1]
    disk = disk_motion(y, sc, n)
    for j in range(blades.count):
        base = sc.shape[1] + j * nb
        tip = 0.0
        for a in range(nb):
            tip += ytip[a] * y[base + a]
        deflection[j] = tip
        if not present[j]:
            continue
        xgx = gxd = tipd = 0.0  # X'GX, X'G X', eta'(L)
        for a in range(nb):
            ga = 0.0
            for b in range(nb):
                ga += geo[a, b] * y[base + b]
            xgx += y[base + a] * ga
            gxd += ga * y[n + base + a]
            tipd += ytip[a] * y[n + base + a]
        reach[j] = tip_reach(cos_j[j], sin_j[j], disk.x, disk.y, xgx)
        rate[j] = tip_reach_rate(cos_j[j], sin_j[j], disk.x, disk.y, disk.vx, disk.vy, w, gxd)
        slide[j] = tip_sliding_velocity(cos_j[j], sin_j[j], disk.vx, disk.vy, w, R, cb, tipd)


@njit(cache=True, inline='always')
def tip_forces(speed, kernel, state):
    """Every tip's contact force (case and lining), lining part, cutting flag, friction and ploughing
    torques (``state.tips``) from its kinematics in the scratch; returns the total rub torque [N m]."""
    law, blades, s, tips = kernel.contact, kernel.blades, kernel.scratch, state.tips
    R, stagger = blades.tip_radius, np.arccos(blades.cos_stagger)
    force, filler, cutting = tips.force, tips.filler, tips.cutting
    friction, plough = tips.friction_torque, tips.plough_torque
    present, wear, reach, rate, slide, angle = state.present, state.wear, s.reach, s.reach_rate, s.slide, s.blade_angle
    lining = lining_stiffness_per_tip(law.filler_stiffness, blades.count)
    torque = 0.0
    for j in range(blades.count):
        force[j] = filler[j] = cutting[j] = friction[j] = plough[j] = 0.0
        if not present[j]:
            continue
        f_case = penalty_force(reach[j] - law.clearance, rate[j], law.penalty_stiffness, law.penalty_damping,
                               law.penalty_exponent)
        cell = lining_cell(angle[j], law.wear_bins)
        f_fill, cuts = filler_force(reach[j] - law.filler_gap - wear[cell], lining, law.shear_strength, law.chord)
        force[j] = f_case + f_fill
        filler[j] = f_fill
        cutting[j] = 1.0 if cuts else 0.0
        mu = friction_coefficient(slide[j], law.friction_static, law.friction_dynamic, law.friction_velocity,
                                  law.stribeck_velocity)
        friction[j] = mu * force[j] * R
        if cuts:
            plough[j] = plough_torque(f_fill, speed, R, stagger, law.filler_density, law.shear_strength)
        torque += friction[j] + plough[j]
    return torque


@njit(cache=True, inline='always')
def tip_contacts(y, kernel, state):
    """Every tip's contact at the state y (``state.tips``), with the blade frames already in the
    scratch (``blade_frames``); returns the total rub torque [N m] (friction + ploughing)."""
    n = kernel.shaft.centre.shape[1] + kernel.blades.count * kernel.blades.modes
    tip_kinematics(y, n, kernel, state.present, state.tips.deflection)
    return tip_forces(y[2 * n + 1], kernel, state)
