"""The kinematics of one blade, written once: its angle, frame and tip position relative to the case
(shared/MODEL.md; coupling.py derives the equations of motion from the same kinematics).

Blade j (0-based) of N sits at theta_j = theta + 2 pi (j + 1) / N (the paper's numbering: blade N at
the rotor angle theta), with the radial and tangential unit vectors e_r = (cos, sin)(theta_j),
e_t = (-sin, cos)(theta_j). A point at radius rho = r + s of the bent blade is, to the order the model
keeps (c the disk centre, s_r = e_r . (u', v')(l) the disk tilt, eta the deflection along the stagger
normal n_j = cos(beta) e_t - sin(beta) e_z):

    P(s) = c + rho e_r - rho s_r e_z + eta(s) n_j           (``blade_points``, the display)

The tip's radial reach beyond the undeformed tip radius R on the circular case (centred on the fixed
axis) follows from the tip's exact position, the displaced and tilted disk carrying the deflected,
staggered blade, P = c + R_tilt(phi) [(R - w) e_r + eta n_j], w = 1/2 X' G X (G = int Y'Y'^T) the blade's
radial shortening, phi = (-v', u') the disk tilt: to second order in the small quantities, with
c_r, c_t = c . e_r, c . e_t, s_r, s_t the slopes (u', v')(l) along e_r, e_t, and eta = eta(L),

    p_r = R + c_r - w - sin(b) eta s_r - 1/2 R s_r^2,   p_t = c_t + cos(b) eta - sin(b) eta s_t - 1/2 R s_r s_t
    d_j = |p| - R = c_r - w - sin(b) eta s_r - 1/2 R s_r^2 + (c_t + cos(b) eta)^2 / (2 R)    (``tip_reach``)

(the tilt lowers the rim by R s_r^2 / 2 and tips the blade's normal deflection out by -sin(b) eta s_r; a
tip displaced tangentially by delta comes delta^2 / 2R closer to the case). The paper's gap keeps only
d_j = c_r - w (``complete=False``). The stagger's hand: for beta > 0 (Fig. 1) a positive eta moves the
tip along +e_t and towards -z, the blade's leading edge forward; beta < 0 is the other hand.

The functions are compiled (the transient kernel calls them per blade) and take plain numbers, so
that Python code (the display, the tests' contact potential) calls the very same ones."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit


@njit(cache=True, inline='always')
def blade_angle(theta, j, count):
    """theta_j = theta + 2 pi (j + 1) / N [rad] of blade j (0-based; j may be an array)."""
    return theta + 2.0 * np.pi * (j + 1) / count


class TipPlace(NamedTuple):
    """Where one tip is, in its blade's frame e_r, e_t: the disk centre's c_r, c_t [m], the disk slopes'
    s_r, s_t [rad], the tip deflection eta = eta(L) [m], and X'GX [m] (twice the blade's shortening w)."""

    c_r: float
    c_t: float
    s_r: float
    s_t: float
    eta: float
    shortening2: float


class TipGradient(NamedTuple):
    """The reach's derivatives (with d d / d c_r = 1 and d d / d w = -1): along c_t [-], s_r [m], eta [-],
    and the rotor angle theta [m/rad] (at fixed fixed-frame coordinates)."""

    c_t: float
    s_r: float
    eta: float
    theta: float


@njit(cache=True, inline='always')
def tip_reach(place, tip_radius, cos_stagger, sin_stagger, complete):
    """d_j [m], the tip's radial reach beyond the tip radius R [m] (the module docstring): the complete
    second-order form, or the paper's c_r - w (``complete`` False)."""
    d = place.c_r - 0.5 * place.shortening2
    if not complete:
        return d
    delta = place.c_t + cos_stagger * place.eta
    return (d - sin_stagger * place.eta * place.s_r - 0.5 * tip_radius * place.s_r * place.s_r
            + delta * delta / (2.0 * tip_radius))


@njit(cache=True, inline='always')
def reach_gradient(place, tip_radius, cos_stagger, sin_stagger, complete):
    """The derivatives of ``tip_reach`` (``TipGradient``); the paper's form has only d d / d theta = c_t."""
    if not complete:
        return TipGradient(0.0, 0.0, 0.0, place.c_t)
    delta = place.c_t + cos_stagger * place.eta
    lever = sin_stagger * place.eta + tip_radius * place.s_r
    return TipGradient(delta / tip_radius, -lever, -sin_stagger * place.s_r + cos_stagger * delta / tip_radius,
                       place.c_t - lever * place.s_t - delta * place.c_r / tip_radius)


class TipLoads(NamedTuple):
    """A tip's contact loads as generalized forces [N, N m]: coefficients of the disk centre's e_r, e_t,
    of the slopes' e_r, e_t and of the blade's Y(L) (the blade's own -F d w / d X = F G X aside)."""

    c_r: float
    c_t: float
    s_r: float
    s_t: float
    eta: float


@njit(cache=True, inline='always')
def tip_loads(place, gradient, force, mu_force, tip_radius, cos_stagger, sin_stagger, complete):
    """The generalized forces (``TipLoads``) of the tip's normal force F = ``force`` [N] along the case's
    normal and its friction mu F = ``mu_force`` [N] along the case against the sliding (the tip moving
    along +e_t): the normal force's are -F grad d (``reach_gradient`` as ``gradient``), the friction's
    -mu F (dP/dq . e_tau), e_tau the case's tangent at the tip, to first order in the displacements. The
    paper's form has -F e_r and -mu F (e_t + cos(b) Y(L))."""
    if not complete:
        return TipLoads(-force, -mu_force, 0.0, 0.0, -(mu_force * cos_stagger))
    delta = place.c_t + cos_stagger * place.eta
    return TipLoads(-force + mu_force * delta / tip_radius,
                    -force * gradient.c_t - mu_force,
                    -force * gradient.s_r + 0.5 * mu_force * tip_radius * place.s_t,
                    mu_force * (sin_stagger * place.eta + 0.5 * tip_radius * place.s_r),
                    -force * gradient.eta - mu_force * (cos_stagger - sin_stagger * place.s_t))


@njit(cache=True, inline='always')
def tip_sliding_velocity(er0: float, er1: float, cdx: float, cdy: float, speed: float, tip_radius: float,
                         cos_stagger: float, tip_rate: float) -> float:
    """Tangential velocity [m/s] of the tip on the case: Omega R + e_t . c' + cos(beta) eta'(L), for the
    disk-centre velocity c' [m/s], the spin Omega [rad/s], the tip radius R [m] and the tip's
    deflection rate eta'(L) [m/s] (its tangential part cos(beta) eta')."""
    return speed * tip_radius + (-er1 * cdx + er0 * cdy) + cos_stagger * tip_rate


@njit(cache=True, inline='always')
def lining_cell(theta_j: float, bins: int) -> int:
    """The circumferential cell (of ``bins``) of the lining under a tip at the angle theta_j [rad]."""
    two_pi = 2.0 * np.pi
    return int((theta_j % two_pi) / two_pi * bins) % bins


def blade_points(centre: np.ndarray, slope: np.ndarray, rho: np.ndarray, eta: np.ndarray, theta_j: np.ndarray,
                 stagger: float, z_disk: float, scale: float = 1.0) -> np.ndarray:
    """(N, points, 3) points P(s) [m] of N blades at the angles ``theta_j`` (N,) [rad] with deflections
    ``eta`` (N, points) [m] at the radii ``rho`` (points,) [m], on a disk at z = ``z_disk`` [m] with
    centre (u, v) [m] and slopes (u', v') [rad]; the displacements (c, tilt, eta) times ``scale``."""
    er = np.stack([np.cos(theta_j), np.sin(theta_j)], axis=1)  # (N, 2)
    et = np.stack([-np.sin(theta_j), np.cos(theta_j)], axis=1)
    s_r = er @ slope  # (N,)
    cb, sb = np.cos(stagger), np.sin(stagger)
    xy = scale * centre[None, None, :] + rho[None, :, None] * er[:, None, :] \
        + scale * cb * eta[:, :, None] * et[:, None, :]
    zz = z_disk - scale * rho[None, :] * s_r[:, None] - scale * sb * eta
    return np.concatenate([xy, zz[:, :, None]], axis=2)
