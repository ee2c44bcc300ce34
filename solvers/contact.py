"""Blade-tip contact and friction laws (Sections 2, 4; Eqs. 3, 22-23), as small compiled functions
of the state that the transient integrator calls per blade.

Radial reach of blade tip j beyond the undeformed tip radius R (linear in the disk motion, with the
radial shortening of the bent blade):
    d_j = c . e_r(theta_j) - 1/2 int_0^L eta_j'^2 ds = c . e_r - 1/2 X_j' G X_j,   G = int Y'Y'^T
Rigid case at R + clearance: penalty force k_pen (d_j - clearance)_+^e (+ c_pen d_j' while in contact),
e = 1 (linear) or 3/2 (Hertz).
Filler lining between R + gap and the case: elastic k_f (d_j - gap - wear)_+ while skating
(k_f < 2 tau c), force 2 tau c (d_j - gap - wear)_+ and permanent wear while cutting (Section 4).
Friction opposes the tip's sliding velocity v ~ Omega R: mu(v) regularised by tanh(v / v_eps), with
a Stribeck drop from mu_static to mu_dynamic over v_s.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline='always')
def penalty_force(penetration: float, rate: float, stiffness: float, damping: float, exponent: float = 1.0) -> float:
    """Normal force [N] >= 0 of a penalty wall for penetration delta [m] and its rate [m/s]:
    k delta^e + c delta' with e = 1 (linear, k [N/m]) or e = 3/2 (Hertz, k [N/m^1.5], the paper's
    concluding remark)."""
    if penetration <= 0.0:
        return 0.0
    elastic = stiffness * penetration if exponent == 1.0 else stiffness * penetration**exponent
    f = elastic + damping * rate
    return f if f > 0.0 else 0.0


@njit(cache=True, inline='always')
def friction_coefficient(velocity: float, mu_static: float, mu_dynamic: float, v_eps: float,
                         v_stribeck: float) -> float:
    """Signed Coulomb coefficient mu(v) = [mu_d + (mu_s - mu_d) exp(-|v|/v_s)] tanh(v/v_eps)."""
    mag = mu_dynamic + (mu_static - mu_dynamic) * np.exp(-abs(velocity) / v_stribeck)
    return mag * np.tanh(velocity / v_eps)


@njit(cache=True, inline='always')
def lining_stiffness_per_tip(filler_stiffness: float, count: int) -> float:
    """2 K_rub / N [N/m]: the stiffness of a lining of total stiffness K_rub [N/m] under one of N tips
    (so that all N tips together give K_rub for a full circle, Eq. 20)."""
    return 2.0 * filler_stiffness / count


@njit(cache=True, inline='always')
def filler_force(penetration: float, stiffness: float, shear_strength: float, chord: float) -> tuple[float, bool]:
    """Force [N] of the filler lining and whether the tip cuts it: skating if k_f < 2 tau c (elastic),
    cutting otherwise (force limited to 2 tau eps c, Section 4)."""
    if penetration <= 0.0 or stiffness <= 0.0:
        return 0.0, False
    shear = 2.0 * shear_strength * chord
    if stiffness <= shear:
        return stiffness * penetration, False
    return shear * penetration, True


@njit(cache=True, inline='always')
def plough_torque(force: float, speed: float, tip_radius: float, stagger: float, density: float,
                  shear_strength: float) -> float:
    """Ploughing torque [N m] of a cutting tip (Eq. 23): 1/2 rho_c (Omega R cos b)^2 (F_a / 2 tau) cos b R."""
    if force <= 0.0 or shear_strength <= 0.0:
        return 0.0
    v = speed * tip_radius * np.cos(stagger)
    return 0.5 * density * v * v * (force / (2.0 * shear_strength)) * np.cos(stagger) * tip_radius
