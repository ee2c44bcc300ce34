"""Assembly of the linear rotor model: named coordinates and the named parts of Eq. (38).

    M f'' + (C_D + Omega C_G) f' + (K_S + Omega^2 K_Omega + Omega K_I + T K_T + P K_P) f = F(t)

``C_D``: bearing and shaft internal damping (symmetric for symmetric bearings);
``C_G``: gyroscopic, per rad/s (skew); ``K_S``: conservative stiffness at rest with the
steady axial load P_0 (symmetric for symmetric bearings); ``K_Omega``: spin stiffening per
(rad/s)^2 (zero until the blades are flexible); ``K_I``: circulatory stiffness of internal
damping per rad/s (skew); ``K_T``: torque operator per N m; ``K_P``: geometric stiffness
per N of axial load (the B_1 pattern of a pulsating axial load).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import bearings as brg
from . import disk, shaft, xy
from .bases import ShaftBasis
from .params import Rotor


@dataclass(frozen=True)
class LinearModel:
    """Matrices of Eq. (38) over named generalized coordinates (see module doc for units)."""

    names: tuple[str, ...]
    mass: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    stiffness: np.ndarray
    spin_stiffness: np.ndarray
    circulatory: np.ndarray
    torque_stiffness: np.ndarray
    axial_stiffness: np.ndarray
    basis: ShaftBasis
    torque: float = 0.0
    parts: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def size(self) -> int:
        return len(self.names)

    def matrices(self, speed: float, torque: float | None = None,
                 axial_load: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C, K) at spin speed Omega [rad/s], torque T [N m] (default: the steady T_0)
        and an extra axial load [N] on top of the P_0 already in K_S."""
        t = self.torque if torque is None else torque
        c = self.damping + speed * self.gyroscopic
        k = (self.stiffness + speed**2 * self.spin_stiffness + speed * self.circulatory
             + t * self.torque_stiffness + axial_load * self.axial_stiffness)
        return self.mass, c, k

    def station(self, z: float) -> np.ndarray:
        """(2, n) operator giving (u(z), v(z)) [m] from the coordinates f."""
        op = np.zeros((2, self.size))
        op[:, : 2 * self.basis.size] = brg.station_operator(self.basis, z)
        return op

    def slope(self, z: float) -> np.ndarray:
        """(2, n) operator giving (u_z(z), v_z(z)) [rad] from the coordinates f."""
        op = np.zeros((2, self.size))
        op[:, : 2 * self.basis.size] = np.kron(self.basis.evaluate(z, 1)[:, 0][None, :], np.eye(2))
        return op

    def disk_load(self, axial_offset: float = 0.0) -> np.ndarray:
        """(2, n): generalized force of a unit lateral force (x, y) at the disk, applied
        ``axial_offset`` [m] from its centre: W(l) + offset W'(l) (the D_L/2 term of Eq. 33)."""
        return self.station(self.basis.length) + axial_offset * self.slope(self.basis.length)


def shaft_coordinate_names(basis: ShaftBasis) -> list[str]:
    """Paper's f ordering: U_0, V_0, U_1, V_1, ... (tilt coordinate labelled 't')."""
    return [f"{c}_{k}" for k in basis.labels for c in ("U", "V")]


def assemble_shaft_disk(rotor: Rotor, basis: ShaftBasis, *, rigid_blades: bool = True,
                        with_bearings: bool = True, shaft_rotary_inertia: bool = True) -> LinearModel:
    """The shaft-disk-bearing model with the blades lumped into the disk as a rigid body.

    Built from energy by quadrature over ``basis`` (Eqs. 20-21, 29-36 re-derived).
    ``shaft_rotary_inertia=False`` drops the I_d and I_p terms of the shaft itself
    (Euler-Bernoulli rather than Rayleigh beam), as the exact references of Tables 2-3 assume."""
    s = rotor.shaft
    q = basis.quadrature()
    body = disk.lumped_disk(rotor.disk, rotor.blades if rigid_blades else None)
    dk = disk.disk_forms(basis, body)
    bearings = rotor.bearings if with_bearings else ()
    ri = 1.0 if shaft_rotary_inertia else 0.0

    parts = {
        "shaft_mass": xy.both_planes(shaft.translational_mass(basis, s, q)),
        "shaft_rotary_mass": ri * xy.both_planes(shaft.rotary_mass(basis, s, q)),
        "disk_mass": xy.both_planes(dk["mass"]),
        "bending": xy.both_planes(shaft.bending_stiffness(basis, s, q)),
        "bearing_stiffness": brg.bearing_stiffness(basis, bearings),
        "bearing_damping": brg.bearing_damping(basis, bearings),
        "internal_damping": xy.both_planes(shaft.internal_damping(basis, s, q)),
        "internal_circulatory": xy.cross_planes(shaft.internal_damping(basis, s, q)),
        "shaft_gyroscopic": ri * xy.cross_planes(shaft.gyroscopic(basis, s, q)),
        "disk_gyroscopic": xy.cross_planes(dk["gyroscopic"]),
        "axial_geometric": xy.both_planes(shaft.axial_load_stiffness(basis, q)),
        "torque": xy.cross_planes(shaft.torque_operator(basis, q)),
    }
    n = 2 * basis.size
    return LinearModel(
        names=tuple(shaft_coordinate_names(basis)),
        mass=parts["shaft_mass"] + parts["shaft_rotary_mass"] + parts["disk_mass"],
        damping=parts["bearing_damping"] + parts["internal_damping"],
        gyroscopic=parts["shaft_gyroscopic"] + parts["disk_gyroscopic"],
        stiffness=parts["bending"] + parts["bearing_stiffness"] + s.axial_load * parts["axial_geometric"],
        spin_stiffness=np.zeros((n, n)),
        circulatory=parts["internal_circulatory"],
        torque_stiffness=parts["torque"],
        axial_stiffness=parts["axial_geometric"],
        basis=basis,
        torque=s.torque,
        parts=parts,
    )
