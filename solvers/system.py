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

from dataclasses import dataclass

import numpy as np

from . import bearings as brg
from . import disk, shaft, xy
from .bases import BladeBasis, ShaftBasis
from .blades import BladeForms, blade_forms, no_blade_forms
from .coupling import BladeIndex, DiskOperators, periodic_blade_terms
from .full_rub import TipRing
from .multiblade import harmonic_labels, transform
from .params import BLADE_ANGLE_TREATMENTS, Rotor
from .state_space import state_matrix


@dataclass(frozen=True)
class ShaftDiskParts:
    """The energy terms of the shaft-disk-bearing model, both planes, over the shaft coordinates:
    masses [kg] of the shaft (translation, rotary inertia I_d) and the disk (M_D, J_D); bending and
    bearing stiffness [N/m]; bearing and internal damping [N s/m] and the internal damping's
    circulatory pattern (per rad/s); gyroscopic terms of the shaft (I_p) and the disk (J_p) per rad/s;
    the axial-load geometric stiffness per N and the torque operator per N m (Eqs. 20-21, 29-36)."""

    shaft_mass: np.ndarray
    shaft_rotary_mass: np.ndarray
    disk_mass: np.ndarray
    bending: np.ndarray
    bearing_stiffness: np.ndarray
    bearing_damping: np.ndarray
    internal_damping: np.ndarray
    internal_circulatory: np.ndarray
    shaft_gyroscopic: np.ndarray
    disk_gyroscopic: np.ndarray
    axial_geometric: np.ndarray
    torque: np.ndarray


@dataclass(frozen=True)
class LinearModel:
    """Matrices of Eq. (38) over named generalized coordinates (see module doc for units); ``parts``
    the shaft-disk-bearing terms they were summed from (the shaft-disk model), ``tip_geometric`` the
    blades' geometric stiffness per N of compressive tip load on every blade (the bladed model)."""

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
    parts: ShaftDiskParts | None = None
    tip_geometric: np.ndarray | None = None
    blade_count: int = 0
    blade_modes: int = 0
    to_physical: np.ndarray | None = None
    #: a constant orthogonal transform T under which the matrices are block diagonal (the multi-blade
    #: transform of a frozen model: only the 1-ND pair couples to the shaft), used to split eigenproblems
    decoupling: np.ndarray | None = None
    #: the blade tips (for the 360 deg rub, ``stability.with_full_rub``) and the rotor angle [rad] at which
    #: the fixed-frame coordinates are taken (frozen, or of ``to_physical``)
    tips: TipRing | None = None
    rotor_angle: float = 0.0
    #: z of the bladed disk [m] (None: the shaft's end), where the unbalance and the blades act
    disk_position: float | None = None

    @property
    def disk_z(self) -> float:
        """z of the bladed disk [m]."""
        return self.basis.length if self.disk_position is None else self.disk_position

    def physical_blades(self, shapes: np.ndarray) -> np.ndarray:
        """Blade deflection coordinates X (N, n, modes) of each mode in the physical (per-blade)
        coordinates, undoing the multi-blade transform if there is one."""
        phys = shapes if self.to_physical is None else self.to_physical @ shapes
        ns = 2 * self.basis.size
        return phys[ns:].reshape(self.blade_count, self.blade_modes, -1)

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
        """(2, n): generalized force of a unit lateral force (x, y) at the bladed disk (z_d), applied
        ``axial_offset`` [m] from its centre: W(z_d) + offset W'(z_d) (the D_L/2 term of Eq. 33)."""
        return self.station(self.disk_z) + axial_offset * self.slope(self.disk_z)


def shaft_coordinate_names(basis: ShaftBasis) -> list[str]:
    """Paper's f ordering: U_0, V_0, U_1, V_1, ... (tilt coordinate labelled 't')."""
    return [f"{c}_{k}" for k in basis.labels for c in ("U", "V")]


def assemble_shaft_disk(rotor: Rotor, basis: ShaftBasis, *, rigid_blades: bool = True,
                        with_bearings: bool = True, shaft_rotary_inertia: bool = True) -> LinearModel:
    """The shaft-disk-bearing model, built from energy by quadrature over ``basis`` (Eqs. 20-21, 29-36
    re-derived).

    Args:
        rotor: the physical rotor (SI).
        basis: the shaft basis.
        rigid_blades: lump the blades into the disk as a rigid body (else the disk alone: the bladed
            model adds the blades).
        with_bearings: include the bearings (Eqs. 16-18).
        shaft_rotary_inertia: keep the shaft's I_d and I_p terms (Rayleigh beam); False gives the
            Euler-Bernoulli shaft the exact references of Tables 2-3 assume.

    Returns:
        The ``LinearModel`` of Eq. (38) over the shaft coordinates, with its ``parts``."""
    s = rotor.shaft
    q = basis.quadrature(breaks=s.breaks)
    body = disk.lumped_disk(rotor.disk, rotor.blades if rigid_blades else None)
    dk = disk.disk_forms(basis, body, rotor.disk_position)
    others = disk.rigid_disks_forms(basis, rotor.disks)
    bearings = rotor.bearings if with_bearings else ()
    ri = 1.0 if shaft_rotary_inertia else 0.0

    parts = ShaftDiskParts(
        shaft_mass=xy.both_planes(shaft.translational_mass(basis, s, q)),
        shaft_rotary_mass=ri * xy.both_planes(shaft.rotary_mass(basis, s, q)),
        disk_mass=xy.both_planes(dk["mass"] + others["mass"]),
        bending=xy.both_planes(shaft.bending_stiffness(basis, s, q)),
        bearing_stiffness=brg.bearing_stiffness(basis, bearings),
        bearing_damping=brg.bearing_damping(basis, bearings),
        internal_damping=xy.both_planes(shaft.internal_damping(basis, s, q)),
        internal_circulatory=xy.cross_planes(shaft.internal_damping(basis, s, q)),
        shaft_gyroscopic=ri * xy.cross_planes(shaft.gyroscopic(basis, s, q)),
        disk_gyroscopic=xy.cross_planes(dk["gyroscopic"] + others["gyroscopic"]),
        axial_geometric=xy.both_planes(shaft.axial_load_stiffness(basis, q)),
        torque=xy.cross_planes(shaft.torque_operator(basis, q)),
    )
    n = 2 * basis.size
    return LinearModel(
        names=tuple(shaft_coordinate_names(basis)),
        mass=parts.shaft_mass + parts.shaft_rotary_mass + parts.disk_mass,
        damping=parts.bearing_damping + parts.internal_damping,
        gyroscopic=parts.shaft_gyroscopic + parts.disk_gyroscopic,
        stiffness=parts.bending + parts.bearing_stiffness + s.axial_load * parts.axial_geometric,
        spin_stiffness=np.zeros((n, n)),
        circulatory=parts.internal_circulatory,
        torque_stiffness=parts.torque,
        axial_stiffness=parts.axial_geometric,
        basis=basis,
        torque=s.torque,
        parts=parts,
        tips=rigid_tip_ring(rotor) if rigid_blades else None,
        disk_position=rotor.disk_position,
    )


def rigid_tip_ring(rotor: Rotor) -> TipRing | None:
    """The tips of rigid (lumped) blades: no blade coordinates (None: no blade row)."""
    b = rotor.blades
    if b is None:
        return None
    return TipRing(count=b.count, tip_radius=b.tip_radius, stagger=b.stagger, tip=np.zeros(0),
                   geometric=np.zeros((0, 0)))


# --------------------------------------------------------------------------------------------
# The bladed rotor: shaft, disk and N flexible blades (Sections 2 and 5)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class FixedFrameParts:
    """The named parts of Eq. (38) of the bladed rotor in the fixed frame at one rotor angle theta, over
    all coordinates (shaft, then blade by blade). At constant speed the full time-periodic equations are

        M f'' + (C_D + Omega (C_G + dM/dtheta)) f' + (K_S + Omega^2 (K_Omega + dN1/dtheta) + Omega K_I) f = 0

    mass M [kg]; damping C_D [N s/m]; gyroscopic C_G per rad/s and mass_rate dM/dtheta; stiffness K_S
    [N/m] at rest; spin_stiffness K_Omega per (rad/s)^2 and gyro_rate dN1/dtheta; circulatory K_I per
    rad/s; torque_stiffness per N m; axial_stiffness per N; tip_geometric per N of compressive tip load
    on every present blade; accel_stiffness N1 per rad/s^2 (the dOmega/dt part of dN/dt); spin_load per
    (rad/s)^2 and accel_load per rad/s^2 the generalized forces of the spin (the rigid-blade unbalance
    of an incomplete blade set) and of its rate."""

    mass: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    mass_rate: np.ndarray
    stiffness: np.ndarray
    spin_stiffness: np.ndarray
    gyro_rate: np.ndarray
    circulatory: np.ndarray
    torque_stiffness: np.ndarray
    axial_stiffness: np.ndarray
    tip_geometric: np.ndarray
    accel_stiffness: np.ndarray
    spin_load: np.ndarray
    accel_load: np.ndarray


def blade_coordinate_names(count: int, per_blade: int) -> list[str]:
    """Blade by blade, as the paper's f: X<mode>_<blade>, e.g. X1_1, X2_1, ..., X1_2, ..."""
    return [f"X{k}_{j}" for j in range(1, count + 1) for k in range(1, per_blade + 1)]


@dataclass(frozen=True)
class BladedRotor:
    """Shaft-disk-bearing model plus N flexible blades in the fixed frame (time-periodic).

    ``base`` holds the shaft, the disk's own M_D, J_D, J_pD and the bearings over the shaft
    coordinates; the blades add their mass, coupling, spin and strain terms from
    ``coupling.periodic_blade_terms`` at each rotor angle."""

    base: LinearModel
    ops: DiskOperators
    forms: BladeForms
    index: BladeIndex
    spin_softening: bool = False
    present: tuple[bool, ...] | None = None
    tips: TipRing | None = None

    @property
    def names(self) -> tuple[str, ...]:
        return self.base.names + tuple(blade_coordinate_names(self.index.count, self.index.per_blade))

    def _embed(self, a: np.ndarray) -> np.ndarray:
        out = np.zeros((self.index.size, self.index.size))
        out[: self.index.shaft, : self.index.shaft] = a
        return out

    def _blade_constant(self, matrix: np.ndarray) -> np.ndarray:
        """The same per-blade matrix on every (present) blade's diagonal block."""
        out = np.zeros((self.index.size, self.index.size))
        for j in range(self.index.count):
            if self.present is None or self.present[j]:
                s = self.index.blade(j)
                out[s, s] = matrix
        return out

    def parts(self, theta: float) -> FixedFrameParts:
        """The named parts of Eq. (38) in the fixed frame at rotor angle theta [rad] (``FixedFrameParts``)."""
        pb = periodic_blade_terms(self.ops, self.forms, self.index, theta,
                                  None if self.present is None else np.array(self.present))
        soft = np.zeros_like(self.forms.mass)
        if self.spin_softening:
            soft = -np.cos(self.forms.stagger) ** 2 * self.forms.mass
        return FixedFrameParts(
            mass=self._embed(self.base.mass) + pb.mass,
            damping=self._embed(self.base.damping) + self._blade_constant(self.forms.damping),
            gyroscopic=self._embed(self.base.gyroscopic) + pb.gyroscopic,
            mass_rate=pb.mass_rate,
            stiffness=self._embed(self.base.stiffness) + self._blade_constant(self.forms.bending),
            spin_stiffness=pb.spin_stiffness + self._blade_constant(soft),
            gyro_rate=pb.gyro_rate,
            circulatory=self._embed(self.base.circulatory),
            torque_stiffness=self._embed(self.base.torque_stiffness),
            axial_stiffness=self._embed(self.base.axial_stiffness),
            tip_geometric=self._blade_constant(self.forms.geometric),
            accel_stiffness=pb.accel_stiffness,
            spin_load=pb.spin_load,
            accel_load=pb.accel_load,
        )

    def linear_model(self, angles: str = "frozen", theta: float = 0.0) -> LinearModel:
        """Time-invariant model for eigen-analysis: the fixed-frame equations frozen at rotor angle
        ``theta`` (the paper's way: the blade angles are parameters, so the dM/dt and dN/dt terms of
        their motion are dropped and the model stays conservative), or exact in multi-blade
        coordinates (``coleman``, N >= 3), which keeps every term. Without a blade row both are the
        shaft-disk model."""
        if angles not in BLADE_ANGLE_TREATMENTS:
            raise ValueError(f"blade angle treatment {angles!r} unknown; allowed: {BLADE_ANGLE_TREATMENTS}")
        p = self.parts(theta)
        full_set = self.index.count >= 3 and (self.present is None or all(self.present))
        common = dict(basis=self.base.basis, torque=self.base.torque, blade_count=self.index.count,
                      blade_modes=self.index.per_blade, tips=self.tips if full_set else None, rotor_angle=theta,
                      disk_position=self.base.disk_position)
        if angles == "coleman" and self.index.count > 0:
            return LinearModel(**self._coleman(p, theta), **common,
                               to_physical=transform(self.index.shaft, self.index.per_blade, self.index.count, theta))
        decoupling = transform(self.index.shaft, self.index.per_blade, self.index.count, theta) if full_set else None
        return LinearModel(names=self.names, mass=p.mass, damping=p.damping, gyroscopic=p.gyroscopic,
                           stiffness=p.stiffness, spin_stiffness=p.spin_stiffness, circulatory=p.circulatory,
                           torque_stiffness=p.torque_stiffness, axial_stiffness=p.axial_stiffness,
                           tip_geometric=p.tip_geometric, decoupling=decoupling, **common)

    def _coleman(self, p: FixedFrameParts, theta: float) -> dict:
        """The LinearModel matrices and names in multi-blade coordinates f = T(theta) z (all terms kept)."""
        if self.index.count < 3:
            raise ValueError("multi-blade coordinates need N >= 3 blades")
        if self.present is not None and not all(self.present):
            raise ValueError("multi-blade coordinates need the full set of identical blades")
        ns, nb, nc = self.index.shaft, self.index.per_blade, self.index.count
        t0, t1, t2 = (transform(ns, nb, nc, theta, d) for d in range(3))
        m, cd, g = p.mass, p.damping, p.gyroscopic + p.mass_rate
        ks, kw, ki = p.stiffness, p.spin_stiffness + p.gyro_rate, p.circulatory
        names = list(self.base.names) + [f"B{h}_{k}" for h in harmonic_labels(nc) for k in range(1, nb + 1)]
        return dict(
            names=tuple(names),
            mass=t0.T @ m @ t0,
            damping=t0.T @ cd @ t0,
            gyroscopic=t0.T @ (2.0 * m @ t1 + g @ t0),
            stiffness=t0.T @ ks @ t0,
            circulatory=t0.T @ (cd @ t1 + ki @ t0),
            spin_stiffness=t0.T @ (m @ t2 + g @ t1 + kw @ t0),
            torque_stiffness=t0.T @ p.torque_stiffness @ t0,
            axial_stiffness=t0.T @ p.axial_stiffness @ t0,
            tip_geometric=t0.T @ p.tip_geometric @ t0,
        )


def disk_operators(basis: ShaftBasis, position: float | None = None) -> DiskOperators:
    """The bladed disk centre's and slopes' (2, n_s) operators on the shaft coordinates, at z = ``position``
    [m] (None: the shaft's end)."""
    z = basis.length if position is None else position
    return DiskOperators(centre=brg.station_operator(basis, z),
                         slope=np.kron(basis.evaluate(z, 1)[:, 0][None, :], np.eye(2)))


def assemble_bladed_rotor(rotor: Rotor, basis: ShaftBasis, blade_basis: BladeBasis | None, *,
                          spin_softening: bool = False, shaft_rotary_inertia: bool = True) -> BladedRotor:
    """The linear bladed rotor: the shaft and disk (blades not lumped) and N flexible blades in the
    fixed frame (time-periodic; Sections 2 and 5, Eqs. 4-12, 33-36 re-derived from the energies).

    Args:
        rotor: the physical rotor (SI); without a blade row (``rotor.blades`` None) the model has no blade
            and is the shaft-disk model.
        basis: the shaft basis W_1..W_m (Eqs. 26-27) with the translation W_0.
        blade_basis: the blade basis Y_1..Y_n (Eq. 13); no functions: rigid blades, each a body of its own
            (lost one by one, touching the case at its rigid tip).
        spin_softening: keep the in-plane -Omega^2 cos^2(beta) rhoA eta^2 term (the paper leaves it out).
        shaft_rotary_inertia: keep the shaft's I_d, I_p terms (Rayleigh beam).

    Returns:
        The ``BladedRotor``: its ``parts(theta)`` at any rotor angle, its ``linear_model`` frozen or in
        multi-blade coordinates."""
    base = assemble_shaft_disk(rotor, basis, rigid_blades=False, shaft_rotary_inertia=shaft_rotary_inertia)
    ops = disk_operators(basis, rotor.disk_position)
    if rotor.blades is None:
        index = BladeIndex(shaft=2 * basis.size, per_blade=0, count=0)
        return BladedRotor(base=base, ops=ops, forms=no_blade_forms(), index=index, spin_softening=spin_softening)
    forms = blade_forms(rotor.blades, blade_basis)
    index = BladeIndex(shaft=2 * basis.size, per_blade=blade_basis.size, count=rotor.blades.count)
    tips = TipRing(count=rotor.blades.count, tip_radius=rotor.blades.tip_radius, stagger=rotor.blades.stagger,
                   tip=forms.tip, geometric=forms.geometric)
    return BladedRotor(base=base, ops=ops, forms=forms, index=index, spin_softening=spin_softening, tips=tips)


def periodic_state_matrix(rotor: BladedRotor, speed: float, theta0: float = 0.0):
    """A(t) of the exact fixed-frame equations at constant speed, theta = theta0 + Omega t (for Floquet
    analysis of the bladed rotor).

    Args:
        rotor: the bladed rotor.
        speed: the spin Omega [rad/s].
        theta0: the rotor angle [rad] at t = 0.

    Returns:
        A function t [s] -> the state matrix (2n, 2n) [1/s]."""
    def a_of_t(t: float) -> np.ndarray:
        p = rotor.parts(theta0 + speed * t)
        c = p.damping + speed * (p.gyroscopic + p.mass_rate)
        k = p.stiffness + speed**2 * (p.spin_stiffness + p.gyro_rate) + speed * p.circulatory
        return state_matrix(p.mass, c, k)

    return a_of_t


@dataclass(frozen=True)
class Equation38:
    """The named matrices of Eq. (38) at one spin speed, in the paper's symbols: M (symmetric); C_D the
    bearing, internal and blade damping; C_G = Omega x gyroscopic (skew); K_S = stiffness + Omega^2 spin
    stiffness (symmetric for symmetric bearings); K_I = Omega x internal-damping circulatory + T_0 x skew
    part of the torque operator (skew); B_1 the axial-load pattern per N (symmetric); B_2 the torque
    pattern per N m (the paper calls it skew, see docs/paper-notes.md); F the generalized force of a
    unit rotating force at the disk as (F_x, F_y) columns (n, 2)."""

    M: np.ndarray
    C_D: np.ndarray
    C_G: np.ndarray
    K_S: np.ndarray
    K_I: np.ndarray
    B_1: np.ndarray
    B_2: np.ndarray
    F: np.ndarray


def equation_38(model: LinearModel, speed: float) -> Equation38:
    """The matrices of Eq. (38) of ``model`` at spin speed Omega = ``speed`` [rad/s] (``Equation38``)."""
    torque = model.torque_stiffness
    return Equation38(
        M=model.mass, C_D=model.damping, C_G=speed * model.gyroscopic,
        K_S=model.stiffness + speed**2 * model.spin_stiffness,
        K_I=speed * model.circulatory + model.torque * 0.5 * (torque - torque.T),
        B_1=model.axial_stiffness, B_2=torque, F=model.disk_load().T,
    )
