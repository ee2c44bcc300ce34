"""The blade-loss transient's equations assembled from the fixed-frame matrices with NumPy: the
second method that the compiled per-blade kernel of ``transient`` is checked against, and the plain
scipy baseline of the benchmark. No contact; the spin acceleration is given."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from ..system import BladedRotor


def matrix_rhs(br: BladedRotor, y: np.ndarray, wdot: float,
               unbalances: Iterable[tuple[float, float, float]] = ()) -> np.ndarray:
    """dy/dt for y = (f, X, f', X', theta, Omega) from ``BladedRotor.parts(theta)``:
    M q'' + (C_D + Omega (G + dM/dtheta)) q' + (K + Omega^2 (K_Omega + dN1/dtheta) + Omega K_I
    + Omega' N1 + T_0 K_T) q = Omega^2 g + Omega' g_a + unbalance forces, with Omega' = ``wdot`` [rad/s^2] and
    each unbalance (m_r [kg m], angle [rad] from the rotor angle, axial offset [m]) acting on the disk
    with the inertial force m_r (Omega^2 e_r - Omega' e_t) at theta + angle."""
    n = br.index.size
    q, qd, theta, w = y[:n], y[n:2 * n], y[2 * n], y[2 * n + 1]
    p = br.parts(theta)
    c = p.damping + w * (p.gyroscopic + p.mass_rate)
    k = (p.stiffness + w**2 * (p.spin_stiffness + p.gyro_rate) + w * p.circulatory + wdot * p.accel_stiffness
         + br.base.torque * p.torque_stiffness)
    force = w**2 * p.spin_load + wdot * p.accel_load
    for moment, angle, offset in unbalances:
        ang = theta + angle
        fu = moment * np.array([w**2 * np.cos(ang) + wdot * np.sin(ang), w**2 * np.sin(ang) - wdot * np.cos(ang)])
        force[: br.index.shaft] += br.ops.centre.T @ fu + offset * br.ops.slope.T @ fu
    keep = present_coordinates(br)  # a missing blade's coordinates carry no mass: they stay still
    acc = np.zeros(n)
    rest = force - c @ qd - k @ q
    acc[keep] = np.linalg.solve(p.mass[np.ix_(keep, keep)], rest[keep])
    return np.concatenate([qd, acc, [w, wdot]])


def present_coordinates(br: BladedRotor) -> np.ndarray:
    """Indices of the shaft's and the present blades' coordinates."""
    keep = np.ones(br.index.size, dtype=bool)
    for j in range(br.index.count):
        if br.present is not None and not br.present[j]:
            keep[br.index.blade(j)] = False
    return np.flatnonzero(keep)
