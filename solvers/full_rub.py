"""The 360 deg rub of the stability analysis (Section 6, Eqs. 20-21, Fig. 3), linearised from the tips'
own contact: every tip of N presses a lining of total stiffness K_rub with the preload F_0 and slides
along the case with Coulomb friction mu.

One tip's loads are the transient's (``blade_kinematics.tip_loads``): the normal force F = F_0 + k_f d,
k_f = 2 K_rub / N (``contact.lining_stiffness_per_tip``), d the tip's reach on the case
(``blade_kinematics.tip_reach``: the complete second-order position, or the paper's c_r - w), and mu F
along the case against the sliding; the blade also feels F G X (its compressive tip load). In the
blade's own coordinates q = (c_r, c_t, s_r, s_t, X) (disk centre and slopes along e_r, e_t of the blade,
its modal coordinates) they are the same function for every tip, so their linearisation about the
centred rotor, K_tip = -dQ/dq at q = 0, is one matrix (``tip_stiffness``). To first order in the
displacements it holds

    k_f on c_r (summed over the tips: K_rub on the disk centre, Eq. 20),
    mu k_f on (c_t, c_r) (summed: F_x = mu K_rub v, F_y = -mu K_rub u, Fig. 3) and mu k_f cos(b) Y(L) on
        (X, c_r) (Eq. 12's mu F cos b blade load varying with the normal force),
    -F_0 G (the preload's geometric softening of the blade),

and with the complete position the preload's second-order terms: -F_0 R on the tilt s_r (summed:
-F_0 R N / 2 on each slope, the R u_z^2 of Eqs. 20-21), F_0 / R on (c_t + cos(b) eta) (the case's
curvature), -F_0 sin(b) on (eta, s_r), and the friction's moments on the tilt. The paper linearises
R u_z^2 as e R u_z with an assumed rotation factor e (0.01-0.1); about the centred rotor there is no
steady tilt, and the tilt acts through the preload instead. Without preload the complete and the
paper's position give the same matrix.

The fixed frame collects sum_j L_j^T K_tip L_j, L_j(theta) taking the model's coordinates to blade j's
(``fixed_frame_stiffness``); multi-blade coordinates take T^T K T (time-invariant for N >= 3, test).
The friction coefficient is taken constant (the tips slide at about Omega R: a Stribeck drop there
would add a damping term) and the linearisation is about q = 0, not about the small static deflection
that the preload's friction mu F_0 cos(b) gives each blade."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .blade_kinematics import TipPlace, blade_angle, reach_gradient, tip_loads, tip_reach
from .contact import lining_stiffness_per_tip

#: coordinates of one tip besides its blade's modal coordinates: c_r, c_t, s_r, s_t
DISK_PARTS = 4


@dataclass(frozen=True)
class TipRing:
    """The blade tips of a model: count N, tip radius R [m], stagger beta [rad], and per blade Y(L) [-]
    (n,) and G = int Y'Y'^T [1/m] (n, n) of its modal basis (n = 0: rigid blades)."""

    count: int
    tip_radius: float
    stagger: float
    tip: np.ndarray
    geometric: np.ndarray

    @property
    def modes(self) -> int:
        return self.tip.size


@dataclass(frozen=True)
class RubContact:
    """The 360 deg rub: K_rub [N/m] of the whole lining, Coulomb mu [-], the preload F_0 [N] of every
    tip, and the tip position (``complete`` or the paper's gap)."""

    stiffness: float
    friction: float
    preload: float = 0.0
    complete: bool = True


def tip_force(q: np.ndarray, ring: TipRing, rub: RubContact) -> np.ndarray:
    """One tip's generalized forces (c_r, c_t, s_r, s_t [N, N m], then on X [N]) at its coordinates q
    = (c_r, c_t, s_r, s_t [m, rad], X): the loads of ``blade_kinematics.tip_loads`` with F = F_0 + k_f d
    and the blade's F G X."""
    x = q[DISK_PARTS:]
    place = TipPlace(q[0], q[1], q[2], q[3], float(ring.tip @ x), float(x @ ring.geometric @ x))
    cb, sb, radius = np.cos(ring.stagger), np.sin(ring.stagger), ring.tip_radius
    reach = tip_reach(place, radius, cb, sb, rub.complete)
    force = rub.preload + lining_stiffness_per_tip(rub.stiffness, ring.count) * reach
    loads = tip_loads(place, reach_gradient(place, radius, cb, sb, rub.complete), force, rub.friction * force,
                      radius, cb, sb, rub.complete)
    on_blade = loads.eta * ring.tip + force * (ring.geometric @ x)
    return np.concatenate([[loads.c_r, loads.c_t, loads.s_r, loads.s_t], on_blade])


def tip_stiffness(ring: TipRing, rub: RubContact, step: float = 1e-6) -> np.ndarray:
    """K_tip = -dQ/dq at q = 0 [N/m, N, N m] of one tip (``tip_force``), by central differences with the
    step [m, rad]: Q is a polynomial of third degree in q, so the difference is exact to O(step^2)."""
    size = DISK_PARTS + ring.modes
    out = np.zeros((size, size))
    for k in range(size):
        dq = np.zeros(size)
        dq[k] = step
        out[:, k] = -(tip_force(dq, ring, rub) - tip_force(-dq, ring, rub)) / (2.0 * step)
    return out


def blade_map(ring: TipRing, centre: np.ndarray, slope: np.ndarray, size: int, j: int, theta: float) -> np.ndarray:
    """L_j (4 + n, size): blade j's coordinates (c_r, c_t, s_r, s_t, X_j) from the model's fixed-frame
    ones, with the disk centre ``centre`` and slopes ``slope`` (2, n_s) operators on the shaft's and the
    blades in order after them, at the rotor angle theta [rad]."""
    th = blade_angle(theta, j, ring.count)
    er, et = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
    ns, n = centre.shape[1], ring.modes
    out = np.zeros((DISK_PARTS + n, size))
    out[:DISK_PARTS, :ns] = np.vstack([er @ centre, et @ centre, er @ slope, et @ slope])
    out[DISK_PARTS:, ns + j * n: ns + (j + 1) * n] = np.eye(n)
    return out


def fixed_frame_stiffness(ring: TipRing, rub: RubContact, centre: np.ndarray, slope: np.ndarray, size: int,
                          theta: float) -> np.ndarray:
    """The rub's stiffness [N/m] over the model's fixed-frame coordinates (shaft, then blade by blade) at
    the rotor angle theta [rad]: sum_j L_j^T K_tip L_j."""
    k_tip = tip_stiffness(ring, rub)
    out = np.zeros((size, size))
    for j in range(ring.count):
        lj = blade_map(ring, centre, slope, size, j, theta)
        out += lj.T @ k_tip @ lj
    return out
