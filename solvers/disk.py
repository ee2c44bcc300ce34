"""The rigid disks: the bladed disk (at z = l unless placed), with the blades either rigid (lumped in) or
flexible (own coordinates), and the rotor's other rigid disks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .bases import ShaftBasis
from .params import Blades, Disk, RigidDisk


@dataclass(frozen=True)
class RigidBody:
    """Mass [kg], diametral inertia about the disk centre [kg m^2], polar inertia [kg m^2]."""

    mass: float
    diametral_inertia: float
    polar_inertia: float


def rigid_blade_set(blades: Blades) -> RigidBody:
    """N straight radial blades of uniform (rho A)_b from r to R, as one rigid body.

    Polar inertia N (rho A)_b (R^3 - r^3)/3; for N >= 3 equally spaced blades the
    diametral inertia is half of it (sum of sin^2 over the set is N/2); rotary inertia
    of the thin sections is neglected."""
    polar = blades.count * blades.mass_per_length * (blades.tip_radius**3 - blades.root_radius**3) / 3.0
    return RigidBody(mass=blades.count * blades.mass, diametral_inertia=0.5 * polar, polar_inertia=polar)


def lumped_disk(disk: Disk, blades: Blades | None) -> RigidBody:
    """Disk plus (optionally) rigid blades: M = M_D + N M_b, J and J_p summed."""
    body = RigidBody(disk.mass, disk.diametral_inertia, disk.polar_inertia)
    if blades is None:
        return body
    b = rigid_blade_set(blades)
    return RigidBody(body.mass + b.mass, body.diametral_inertia + b.diametral_inertia,
                     body.polar_inertia + b.polar_inertia)


def disk_forms(basis: ShaftBasis, body: RigidBody, position: float | None = None,
               offset: float = 0.0) -> dict[str, np.ndarray]:
    """One-plane matrices of a rigid body fixed to the shaft at z = ``position`` [m] (None: z = l), its
    centre ``offset`` [m] along z from there, from its kinetic energy
    T = 1/2 M (u_c,t^2 + v_c,t^2) + 1/2 J (u_zt^2 + v_zt^2) - J_p Omega v_zt u_z, u_c = u + offset u_z.

    Returns ``mass`` = M (W + e W')(W + e W')^T + J W' W'^T [kg] and ``gyroscopic`` = J_p W' W'^T [kg m^2]
    (per unit spin speed; paper: 2 J Omega W_m'(l) W_n'(l), i.e. J_p = 2 J for a thin disk)."""
    z = basis.length if position is None else position
    w1 = basis.evaluate(z, 1)[:, 0]
    wc = basis.evaluate(z, 0)[:, 0] + offset * w1
    return {
        "mass": body.mass * np.outer(wc, wc) + body.diametral_inertia * np.outer(w1, w1),
        "gyroscopic": body.polar_inertia * np.outer(w1, w1),
    }


def rigid_disks_forms(basis: ShaftBasis, disks: tuple[RigidDisk, ...]) -> dict[str, np.ndarray]:
    """The one-plane mass [kg] and gyroscopic [kg m^2] matrices of the rotor's other rigid disks, summed."""
    n = basis.size
    out = {"mass": np.zeros((n, n)), "gyroscopic": np.zeros((n, n))}
    for d in disks:
        f = disk_forms(basis, RigidBody(d.mass, d.diametral_inertia, d.polar_inertia), d.position, d.axial_offset)
        out["mass"] += f["mass"]
        out["gyroscopic"] += f["gyroscopic"]
    return out
