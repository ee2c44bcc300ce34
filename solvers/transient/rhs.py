"""The right-hand side of the blade-loss transient: contacts -> speed rate -> lateral equations, for the
state y = (f, X, f', X', theta, Omega) (shaft coordinates, blade coordinates, their rates, rotor angle,
spin)."""

from __future__ import annotations

import numpy as np
from numba import njit

from .compiled import FAST, HOT_INLINE
from .contacts import blade_frames, tip_contacts
from .exact import rod_contacts, rod_lateral, rod_spin_response
from .exact_mass import rod_masses
from .lateral import disk_acceleration, lateral, spin_rate_response, unbalance
from .speed import TORQUE_BALANCE, speed_rate


@njit(cache=True, inline='always')
def unbalance_reaction(t, y, rate, kernel):
    """sum_k m_k e_t(theta + phi_k) . (c'' + offset phi'') [N m]: the torque with which the unbalances'
    lateral acceleration acts against the spin (the theta equation of the unbalance's kinetic energy
    m_k Omega e_t . (c' + offset phi')); c'', phi'' from ``rate``."""
    shaft, unb = kernel.shaft, kernel.unbalance
    n = shaft.centre.shape[1] + kernel.blades.count * kernel.blades.modes
    theta = y[2 * n]
    cx, cy, px, py = disk_acceleration(rate, shaft, n)
    total = 0.0
    for which in range(2):
        mr, ang = unbalance(t, theta, unb, which)
        et0, et1 = -np.sin(ang), np.cos(ang)
        total += mr * (et0 * (cx + unb.axial_offset * px) + et1 * (cy + unb.axial_offset * py))
    return total


@njit(cache=True, inline='always')
def contacts_of(y, kernel, state):
    """The tips on the case at y (the modal or the exact blades); the rub torque against the spin [N m]."""
    if kernel.rods.active:
        return rod_contacts(y, kernel, state)
    return tip_contacts(y, kernel, state)


@njit(cache=True, inline='always')
def lateral_of(t, y, out, wdot, kernel, state):
    """The lateral equations of the modal or the exact blades at the spin rate ``wdot``."""
    if kernel.rods.active:
        rod_lateral(t, y, out, wdot, kernel, state)
    else:
        lateral(t, y, out, wdot, kernel, state)


@njit(cache=True, inline='always')
def spin_response_of(t, y, out, kernel, state):
    """d(dy/dt)/d(Omega') into ``out``, after the lateral equations at this state: the modal blades'
    (``spin_rate_response``) and the exact blades' (``rod_spin_response``) in closed form."""
    if kernel.rods.active:
        rod_spin_response(t, y, out, kernel, state)
    else:
        spin_rate_response(t, y, out, kernel, state)


@njit(**HOT_INLINE, fastmath=FAST)
def rhs(t, y, out, kernel, state):
    """dy/dt into ``out``, the tips' diagnostics into ``state.tips``. With ``spin_reaction`` under the
    torque balance the spin equation carries the unbalances' reaction,
    J Omega' = T - sum_k m_k e_t . (c'' + offset phi''), solved with the lateral equations at once:
    both are affine in Omega', so the lateral solve and its derivative by Omega' (``spin_response_of``)
    give the exact Omega'."""
    law = kernel.speed
    n = kernel.shaft.centre.shape[1] + kernel.blades.count * kernel.blades.modes
    w = y[2 * n + 1]
    blade_frames(y[2 * n], kernel.blades, kernel.scratch)
    rub_torque = contacts_of(y, kernel, state)
    if kernel.rods.active:
        rod_masses(y, kernel, state)
    wdot = speed_rate(t, w, law, rub_torque)
    held = w <= law.min_speed and wdot == 0.0
    plain = not law.spin_reaction or law.kind != TORQUE_BALANCE or held
    spare = out if plain else kernel.scratch.spare_rate
    lateral_of(t, y, spare, wdot, kernel, state)
    if plain:
        return
    r0 = unbalance_reaction(t, y, spare, kernel)
    spin_response_of(t, y, out, kernel, state)
    slope = unbalance_reaction(t, y, out, kernel)
    jp = law.polar_inertia
    wd = (jp * wdot - r0 + wdot * slope) / (jp + slope)
    if w <= law.min_speed and wd < 0.0:
        wd = 0.0
    for k in range(2 * n):
        out[k] = spare[k] + (wd - wdot) * out[k]
    out[2 * n] = w
    out[2 * n + 1] = wd


@njit(**HOT_INLINE, fastmath=FAST)
def tip_state(y, kernel, state):
    """The tips' diagnostics (``state.tips``: forces, lining part, cutting, friction and ploughing torques,
    deflections) at the state y, as ``rhs`` leaves them, without the equations of motion."""
    n = kernel.shaft.centre.shape[1] + kernel.blades.count * kernel.blades.modes
    blade_frames(y[2 * n], kernel.blades, kernel.scratch)
    contacts_of(y, kernel, state)
