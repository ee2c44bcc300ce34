"""The kinematics of one blade, written once: its angle, frame and tip position relative to the case
(shared/MODEL.md; coupling.py derives the equations of motion from the same kinematics).

Blade j (0-based) of N sits at theta_j = theta + 2 pi (j + 1) / N (the paper's numbering: blade N at
the rotor angle theta), with the radial and tangential unit vectors e_r = (cos, sin)(theta_j),
e_t = (-sin, cos)(theta_j). A point at radius rho = r + s of the bent blade is, to the order the model
keeps (c the disk centre, s_r = e_r . (u', v')(l) the disk tilt, eta the deflection along the stagger
normal n_j = cos(beta) e_t - sin(beta) e_z):

    P(s) = c + rho e_r - rho s_r e_z + eta(s) n_j           (``blade_points``, the display)

and the tip's radial reach beyond the undeformed tip radius R, with the blade's second-order radial
shortening 1/2 int eta'^2 = 1/2 X' G X (G = int Y'Y'^T):

    d_j = e_r . c - 1/2 X_j' G X_j                           (``tip_reach``; contact when d_j > gap)

The functions are compiled (the transient kernel calls them per blade) and take plain numbers, so
that Python code (the display, the tests' contact potential) calls the very same ones."""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def blade_angle(theta, j, count):
    """theta_j = theta + 2 pi (j + 1) / N [rad] of blade j (0-based; j may be an array)."""
    return theta + 2.0 * np.pi * (j + 1) / count


@njit(cache=True)
def tip_reach(er0: float, er1: float, cx: float, cy: float, shortening2: float) -> float:
    """d_j = e_r . c - 1/2 X'GX [m]: radial reach of the tip beyond R for the disk centre c [m] and the
    blade's quadratic form ``shortening2`` = X'GX [m] (twice its radial shortening)."""
    return er0 * cx + er1 * cy - 0.5 * shortening2


@njit(cache=True)
def tip_reach_rate(er0: float, er1: float, cx: float, cy: float, cdx: float, cdy: float, speed: float,
                   shortening_rate: float) -> float:
    """d_j' = e_r . c' + Omega e_t . c - X'G X' [m/s], for the disk centre c [m], its velocity c' [m/s],
    the spin Omega [rad/s] and ``shortening_rate`` = X'G X' [m/s]."""
    return er0 * cdx + er1 * cdy + speed * (-er1 * cx + er0 * cy) - shortening_rate


@njit(cache=True)
def tip_sliding_velocity(er0: float, er1: float, cdx: float, cdy: float, speed: float, tip_radius: float,
                         cos_stagger: float, tip_rate: float) -> float:
    """Tangential velocity [m/s] of the tip on the case: Omega R + e_t . c' + cos(beta) eta'(L), for the
    disk-centre velocity c' [m/s], the spin Omega [rad/s], the tip radius R [m] and the tip's
    deflection rate eta'(L) [m/s] (its tangential part cos(beta) eta')."""
    return speed * tip_radius + (-er1 * cdx + er0 * cdy) + cos_stagger * tip_rate


@njit(cache=True)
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
