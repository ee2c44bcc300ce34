"""The kernel's arrays from the bladed rotor and the run's inputs, built once per run."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..blade_kinematics import blade_angle
from ..blades import first_critical_tip_load
from ..exact_blade import RodForms
from ..params import Rotor
from ..system import BladedRotor
from .exact import rod_arrays
from .inputs import RubCase, SpeedProfile, Unbalances
from .structures import (
    BearingArrays,
    BladeArrays,
    ContactLaw,
    Kernel,
    RunState,
    Scratch,
    ShaftArrays,
    SpeedLaw,
    UnbalanceTerms,
    tip_diagnostics,
)


@dataclass(frozen=True)
class TransientModel:
    """The compiled kernel's model (``kernel``) with the names of its coordinates and bearings, the
    disk and blades' mass M_D + N M_b [kg] (the contact frequency of ``stepping``), and the exact
    blades' forms (``rod``; None: the modal blades)."""

    kernel: Kernel
    names: tuple[str, ...] = ()
    bearing_names: tuple[str, ...] = ()
    lumped_mass: float = 0.0
    rod: RodForms | None = None

    @property
    def blade_model(self) -> str:
        """'exact' or 'modal'."""
        return "modal" if self.rod is None else "exact"

    @property
    def ns(self) -> int:
        """Number of shaft coordinates n_s."""
        return self.kernel.shaft.centre.shape[1]

    @property
    def count(self) -> int:
        """Number of blades N."""
        return self.kernel.blades.count

    @property
    def modes(self) -> int:
        """Coordinates per blade n."""
        return self.kernel.blades.modes

    @property
    def size(self) -> int:
        """Number of generalized coordinates n_s + N n (the state has 2 size + 2 entries)."""
        return self.ns + self.count * self.modes

    @property
    def centre(self) -> np.ndarray:
        """S_c (2, n_s): disk centre (u, v)(l) [m] of the shaft coordinates."""
        return self.kernel.shaft.centre

    @property
    def stations(self) -> np.ndarray:
        """(bearings, 2, n_s): the shaft's (u, v) [m] at each bearing."""
        return self.kernel.bearings.station


def shaft_arrays(br: BladedRotor) -> ShaftArrays:
    """The shaft and disk of the bladed rotor without the bearings (the kernel adds those itself)."""
    base = br.base
    sc = br.ops.centre.copy()
    return ShaftArrays(centre=sc, slope=br.ops.slope.copy(), centre_gram=sc.T @ sc, mass=base.mass.copy(),
                       damping=base.parts.internal_damping.copy(), gyroscopic=base.gyroscopic.copy(),
                       stiffness=(base.stiffness - base.parts.bearing_stiffness).copy(),
                       circulatory=base.circulatory.copy(), torque_operator=base.torque_stiffness.copy(),
                       torque=float(base.torque))


def bearing_arrays(br: BladedRotor, rotor: Rotor) -> BearingArrays:
    ns = br.index.shaft
    return BearingArrays(
        station=np.array([br.base.station(b.position)[:, :ns] for b in rotor.bearings]).reshape(-1, 2, ns),
        stiffness=np.array([b.stiffness for b in rotor.bearings]).reshape(-1, 2, 2),
        damping=np.array([b.damping for b in rotor.bearings]).reshape(-1, 2, 2),
        capacity=np.array([b.capacity for b in rotor.bearings], dtype=float))


def blade_arrays(br: BladedRotor, rotor: Rotor, modes: int | None = None) -> BladeArrays:
    """The modal blades' arrays; ``modes`` the coordinates per blade of the state (default the modal
    blade's n; the exact blade's n_a + n_e, whose kernel reads only the rigid-blade numbers here)."""
    f = br.forms
    if not np.allclose(f.damping, f.damping.T, rtol=0.0, atol=1e-12 * max(np.abs(f.damping).max(initial=0.0), 1e-300)):
        raise ValueError("blade damping C_b is not symmetric (the kernel reads its columns as rows)")
    minv = np.linalg.inv(f.mass)
    schur = np.array([[f.first_moment @ minv @ f.first_moment, f.first_moment @ minv @ f.radius_moment],
                      [f.radius_moment @ minv @ f.first_moment, f.radius_moment @ minv @ f.radius_moment]])
    return BladeArrays(
        count=int(br.index.count), modes=int(br.index.per_blade if modes is None else modes),
        cos_stagger=float(np.cos(f.stagger)), sin_stagger=float(np.sin(f.stagger)), total_mass=float(f.total_mass),
        radius_first=float(f.radius_first),
        radius_second=float(f.radius_second), spin_softening=bool(br.spin_softening),
        tip_radius=float(rotor.outer_radius), mass=f.mass.copy(), mass_inv=minv,
        first_moment=f.first_moment.copy(), radius_moment=f.radius_moment.copy(), bending=f.bending.copy(),
        centrifugal=f.centrifugal.copy(), geometric=f.geometric.copy(), damping=f.damping.copy(), tip=f.tip.copy(),
        schur=schur, solved_first=minv @ f.first_moment, solved_radius=minv @ f.radius_moment,
        pitch_cos=np.cos(blade_angle(0.0, np.arange(br.index.count), br.index.count)),
        pitch_sin=np.sin(blade_angle(0.0, np.arange(br.index.count), br.index.count)))


def contact_law(case: RubCase, rotor: Rotor, exact: bool = False, euler_load: float = np.inf) -> ContactLaw:
    """The rub case's numbers for the kernel (whole numbers stay int, e.g. the wear cells; flags bool),
    with the blade chord and the contact's stiffnesses (``series_stiffness``): at the tip, the case's for
    the exact blade, the case's in series with the blade's axial stiffness for the modal blade (with
    ``blade_compliance``); at the disk, the series one for both; the rotating Euler load [N] of the
    euler_load events; the blade's axial transit time 2 L sqrt(rho_b / E_b) [s]."""
    def typed(value):
        if isinstance(value, bool):
            return value
        return value if isinstance(value, int) else float(value)

    derived = ("chord", "complete_tip", "tip_stiffness", "disk_stiffness", "euler_load", "transit_time")
    values = {name: typed(getattr(case, name)) for name in ContactLaw._fields if name not in derived}
    values["clearance"] = float(case.reach)  # no casing: tips that never reach the case
    series = series_stiffness(case, rotor)
    chord = rotor.blades.chord if rotor.has_blades else 0.0
    return ContactLaw(**values, chord=float(chord), complete_tip=case.tip_position == "complete",
                      tip_stiffness=float(case.case_stiffness if exact else series), disk_stiffness=float(series),
                      euler_load=float(euler_load), transit_time=transit_time(rotor))


def transit_time(rotor: Rotor) -> float:
    """2 L / c_b [s]: the time an axial wave takes from a blade's tip to its root and back, c_b =
    sqrt(E_b / rho_b) (0.26 ms for the paper's blade; 0 without a blade row)."""
    b = rotor.blades
    if b is None:
        return 0.0
    return float(2.0 * b.length * np.sqrt(b.density / b.youngs_modulus))


def series_stiffness(case: RubCase, rotor: Rotor) -> float:
    """The case's stiffness k [N/m^e] in series with the blade's axial stiffness E_b A_b / L,
    1 / (1/k + L / (E_b A_b)), for a linear law with ``blade_compliance``; k itself otherwise (a
    Hertz law, or the compliance switched off).

    Args:
        case: the rub case (case_stiffness, case_exponent, blade_compliance).
        rotor: the rotor (its blades' E_b, A_b, L).

    Returns:
        The stiffness [N/m^e]."""
    k = case.case_stiffness
    if not case.blade_compliance or case.case_exponent != 1.0 or not rotor.has_blades:
        return float(k)
    b = rotor.blades
    axial = b.youngs_modulus * b.area / b.length
    return float(1.0 / (1.0 / k + 1.0 / axial))


def rotor_polar_inertia(br: BladedRotor, rotor: Rotor) -> float:
    """The polar inertia of the spin: the blades' N int rhoA (r+s)^2, the disk's J_pD, the other disks' and the
    shaft's.

    Args:
        br: the bladed rotor (its blade forms).
        rotor: the rotor (disk and shaft).

    Returns:
        J [kg m^2]."""
    others = sum(d.polar_inertia for d in rotor.disks)
    return br.index.count * br.forms.radius_second + (rotor.disk.polar_inertia + rotor.shaft.polar_inertia + others)


def speed_law(speed: SpeedProfile, br: BladedRotor, rotor: Rotor) -> SpeedLaw:
    """The speed law with the rotor's polar inertia and the gas coefficient gas_torque / Omega_0^2 at the
    operating speed Omega_0 = ``rotor.speed`` (0 for a rotor at rest)."""
    w0 = rotor.speed
    return SpeedLaw(kind=speed.code(), deceleration=float(speed.deceleration), time_constant=float(speed.time_constant),
                    polar_inertia=float(rotor_polar_inertia(br, rotor)),
                    gas_coefficient=float(speed.gas_torque) / w0**2 if w0 > 0 else 0.0,
                    drive_torque=float(speed.drive_torque), min_speed=float(speed.min_speed),
                    spin_reaction=bool(speed.spin_reaction),
                    table_time=np.asarray(speed.table_time, dtype=float),
                    table_speed=np.asarray(speed.table_speed, dtype=float))


def unbalance_terms(unb: Unbalances) -> UnbalanceTerms:
    return UnbalanceTerms(loss_time=float(unb.loss_time), loss_moment=float(unb.loss_moment),
                          loss_angle=float(unb.loss_angle), removed_blade=int(unb.removed_blade),
                          residual_moment=float(unb.residual_moment), residual_angle=float(unb.residual_angle),
                          axial_offset=float(unb.axial_offset))


def scratch(shaft_size: int, modes: int, count: int) -> Scratch:
    """Fresh work arrays for a model of these sizes (the per-blade ones (N,) unless shaped here)."""
    size, ns = shaft_size + count * modes, shaft_size
    shaped = dict(frame_sums=np.zeros((3, 2, 2)), shaft_rhs=np.zeros(ns), effective_mass=np.zeros((ns, ns)),
                  factor=np.zeros((ns, ns)), inverse=np.zeros((ns, ns)), load_response=np.zeros((ns, 4)),
                  factor_key=np.full(13, np.nan), disk_block=np.zeros((4, 4)), base_disk=np.full((4, 4), np.nan),
                  base_inverse=np.zeros((ns, ns)), base_response=np.zeros((ns, 4)), base_capacity=np.zeros((4, 4)),
                  capacity=np.zeros((4, 4)), capacity_inverse=np.zeros((4, 4)), update_rows=np.zeros((4, ns)),
                  blade_stiffness=np.zeros((modes, modes)), blade_coords=np.zeros((modes, count)),
                  blade_rates=np.zeros((modes, count)), blade_rhs=np.zeros((modes, count)),
                  blade_solve=np.zeros((modes, count)), geometric_x=np.zeros((modes, count)),
                  spare_rate=np.zeros(2 * size + 2))
    return Scratch(**shaped, **{name: np.zeros(count) for name in Scratch._fields if name not in shaped})


def build(br: BladedRotor, rotor: Rotor, case: RubCase, speed: SpeedProfile, unbalances: Unbalances,
          rod: RodForms | None = None) -> TransientModel:
    """The transient's model of the bladed rotor ``br`` (fixed frame; see ``system.assemble_bladed_rotor``)
    of ``rotor`` with the rub case, the speed law and the unbalances.

    Args:
        br: the bladed rotor's matrices and blade forms.
        rotor: its physical description (bearings, blade tip radius and chord, polar inertias,
            operating speed [rad/s]).
        case: the case, its lining and the contact laws (``RubCase``).
        speed: the spin-speed law (``SpeedProfile``; Eq. 25 for the torque balance).
        unbalances: the residual and the lost blade's unbalance (``Unbalances``, e.g. ``unbalances_of``).
        rod: the exact blades' forms (``exact_blade.rod_forms``), or None for the modal blades of ``br``.

    Returns:
        The kernel's model, to ``run``."""
    ns, count = br.index.shaft, br.index.count
    modes = br.index.per_blade if rod is None else rod.size
    kernel = Kernel(shaft=shaft_arrays(br), bearings=bearing_arrays(br, rotor), blades=blade_arrays(br, rotor, modes),
                    contact=contact_law(case, rotor, rod is not None, first_critical_tip_load(br.forms, rotor.speed)),
                    speed=speed_law(speed, br, rotor),
                    unbalance=unbalance_terms(unbalances), scratch=scratch(ns, modes, count),
                    rods=rod_arrays(rod, count, disk_operator(br)))
    names = br.names if rod is None else exact_names(br, rod)
    return TransientModel(kernel=kernel, names=names, bearing_names=tuple(b.name for b in rotor.bearings),
                          lumped_mass=rotor.disk.mass + count * br.forms.total_mass, rod=rod)


def disk_operator(br: BladedRotor) -> np.ndarray:
    """S (4, n_s): the disk centre (u, v)(l) [m] and slopes (u', v')(l) [rad] of the shaft coordinates."""
    return np.vstack([br.ops.centre, br.ops.slope])


def exact_names(br: BladedRotor, rod: RodForms) -> tuple[str, ...]:
    """The coordinates' names with exact blades: the shaft's, then per blade its angle and stretch
    coefficients ('blade3_a2', 'blade3_e0')."""
    per_blade = [f"a{k}" for k in range(rod.angle_count)] + [f"e{k}" for k in range(rod.size - rod.angle_count)]
    return tuple(br.names[:br.index.shaft]) + tuple(f"blade{j + 1}_{c}" for j in range(br.index.count)
                                                     for c in per_blade)



def new_state(kernel: Kernel, present: np.ndarray | None = None, alive: np.ndarray | None = None,
              wear: np.ndarray | None = None) -> RunState:
    """A run's starting state: every blade present and bearing intact (unless given), no wear."""
    count = kernel.blades.count
    return RunState(present=np.ones(count, dtype=np.bool_) if present is None else present,
                    alive=np.ones(kernel.bearings.capacity.size, dtype=np.bool_) if alive is None else alive,
                    wear=np.zeros(kernel.contact.wear_bins) if wear is None else wear,
                    tips=tip_diagnostics(count), in_contact=np.zeros(count, dtype=np.int64),
                    cut_cell=np.full(count, -1, dtype=np.int64), cut_depth=np.zeros(count),
                    beyond_euler=np.zeros(count, dtype=np.int64))


def fresh(model: TransientModel) -> Kernel:
    """The model's kernel with its own work arrays (two runs never share them)."""
    k = model.kernel
    return k._replace(scratch=scratch(model.ns, model.modes, model.count),
                      rods=rod_arrays(model.rod, model.count, k.rods.operator))
