"""Config -> solver inputs: physical parameters in SI, the discretisation, and the transient's inputs
(each section built by the dataclass it mirrors, ``solvers.rules.from_mapping``, which checks its rules).

The rotor section's rules are here (``ROTOR_RULES``, ``BEARING_RULES``) beside ``rotor_from`` that reads
it: the rotor config is not yet a mirror of ``solvers.params`` (``stagger_deg``, ``phase_deg``,
``speed_rpm``, the redundant ``tip_radius``, bearings as named stations)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from omegaconf import DictConfig, OmegaConf

from solvers import transient
from solvers.bases import BLADE_BASES, SHAFT_BASES, BladeBasis, ShaftBasis
from solvers.exact_blade import BLADE_MODELS, RodForms, modal_rod_forms
from solvers.params import (
    BLADE_ANGLE_TREATMENTS,
    ROOTS,
    Bearing,
    Blades,
    Disk,
    RigidDisk,
    Rotor,
    Shaft,
    ShaftSection,
    Unbalance,
)
from solvers.reduction import ReducedBasis, ReducedBladeBasis, reduced_blade_basis, reduced_shaft_basis
from solvers.rk import Integrator
from solvers.rules import RPM, Choice, Flag, InputError, Maybe, Number, check, from_mapping, param
from solvers.system import BladedRotor, LinearModel, assemble_bladed_rotor, assemble_shaft_disk

from .settings import ModalSettings, ParametricSettings, StabilitySettings, TransientDisplay

CM = 0.01  # m per cm


def grid_rpm(speed):
    """Speed-grid values [rad/s] in rpm, rounded to 1e-9 rpm: linspace in rad/s gives 3000.0000000000005
    rpm, and the tables' grid points should compare equal to their nominal values."""
    return np.round(np.asarray(speed) / RPM, 9)


@dataclass(frozen=True)
class Discretisation:
    """Mode counts and basis choices of the Galerkin model (the ``model`` section): m shaft functions
    W_1..W_m (Eqs. 26-27) of the ``paper`` (1 - cos) or ``legendre`` basis (with the functions the rotor's
    root condition keeps), with or without the shaft's rotary inertia, reduced to its modes below
    ``shaft_cutoff_hz`` and static shapes when that is set; n blade functions Y_1..Y_n (Eq. 13) per blade of
    the ``geometric`` or ``tip_load`` basis, likewise reduced below ``blade_cutoff_hz``; the blades flexible
    or lumped rigidly into the disk; the
    blade angles frozen (the paper's eigen-analysis) or exact in multi-blade coordinates (``coleman``);
    the in-plane spin softening on or off. ``blade_model`` is the transient's blade: ``modal`` (the n
    functions above, linear with second-order shortening) or ``exact`` (geometrically exact and axially
    extensible, ``solvers.exact_blade``: ``exact_bending_modes`` bending modes and ``exact_axial_modes``
    axial modes with the static shapes of a tip load, on ``exact_points`` points along the blade); the
    modal and stability stages, linear, use the modal blade either way."""

    shaft_modes: int = param(rule=Number("-", ge=1, le=60, integer=True))
    blade_modes: int = param(rule=Number("-", ge=1, le=20, integer=True))
    shaft_basis: str = param(rule=Choice(SHAFT_BASES))
    shaft_rotary_inertia: bool = param(rule=Flag())
    shaft_cutoff_hz: float | None = param(None, Maybe(Number("Hz", gt=0)))
    blade_cutoff_hz: float | None = param(None, Maybe(Number("Hz", gt=0)))
    blades: str = param("flexible", Choice(("flexible", "rigid")))
    blade_basis: str = param("geometric", Choice(BLADE_BASES))
    blade_angles: str = param("coleman", Choice(BLADE_ANGLE_TREATMENTS))
    spin_softening: bool = param(True, Flag())
    blade_model: str = param("modal", Choice(BLADE_MODELS))
    exact_bending_modes: int = param(6, Number("-", ge=1, le=19, integer=True))
    exact_axial_modes: int = param(1, Number("-", ge=0, le=19, integer=True))
    exact_points: int = param(12, Number("-", ge=4, le=64, integer=True))

    def __post_init__(self) -> None:
        check(self)

    def relations(self):
        return [(self.exact_points >= self.exact_bending_modes + 3,
                 f"exact_points = {self.exact_points!r}: must be >= exact_bending_modes + 3 = "
                 f"{self.exact_bending_modes + 3} (the blade's mass needs more points than angle functions)",
                 ("exact_points", "exact_bending_modes"))]

    def rod_forms(self, rotor: Rotor) -> RodForms | None:
        """The exact blades' forms (``exact_blade.modal_rod_forms``), or None for the modal blade."""
        if self.blade_model != "exact":
            return None
        return modal_rod_forms(rotor.blades, self.exact_bending_modes, self.exact_axial_modes, self.exact_points,
                               self.spin_softening)

    def shaft_basis_for(self, rotor: Rotor, *, kind: str | None = None,
                        modes: int | None = None) -> ShaftBasis | ReducedBasis:
        """The shaft basis of ``rotor`` (its length and root condition) with this discretisation's kind and m,
        reduced to its modes below ``shaft_cutoff_hz`` and the static shapes at the bearings and the disk
        (``solvers.reduction``) when that is set."""
        steps, stations = rotor.joins
        basis = ShaftBasis.for_root(kind or self.shaft_basis, rotor.shaft.length, modes or self.shaft_modes,
                                    rotor.root, steps=steps, stations=stations)
        return basis if self.shaft_cutoff_hz is None else reduced_shaft_basis(rotor, basis, self.shaft_cutoff_hz)


def basis_warnings(rotor: Rotor, disc: Discretisation) -> list[str]:
    """What the configured shaft basis cannot carry on this rotor (the results then converge slowly with m):
    the paper's basis (W''(l) = 0) has no moment at the shaft's end, where a disk's rotary inertia puts one;
    the global functions (paper, legendre) follow the jumps of W'' at a step, or at a disk or moment bearing
    inside the span, only slowly. The spline basis carries both."""
    out = []
    ell = rotor.shaft.length
    end_inertia = any(abs(d.position - ell) <= 1e-9 * ell and d.diametral_inertia > 0 for d in rotor.disks)
    end_inertia |= abs(rotor.disk_position - ell) <= 1e-9 * ell
    if disc.shaft_basis == "paper" and end_inertia:
        out.append("model.shaft_basis = 'paper': its functions have W''(l) = 0 and carry no moment at the shaft's "
                   "end, where a disk's rotary inertia puts one; the frequencies converge slowly with "
                   "model.shaft_modes (Table 3); model.shaft_basis=legendre or spline converge fast")
    inside = [z for z in rotor.joins[0] if 1e-9 * ell < z < ell * (1 - 1e-9)]
    if disc.shaft_basis != "spline" and inside:
        out.append(f"model.shaft_basis = {disc.shaft_basis!r}: global functions follow the jumps of the bending "
                   f"moment at z = {', '.join(f'{z:g}' for z in inside)} m (a step of the shaft, a disk inside the "
                   "span, a moment bearing) only slowly, by a few per cent at m = 12; model.shaft_basis=spline "
                   "carries them")
    return out


def blade_basis_for(disc: Discretisation, rotor: Rotor, tip_force: float = 0.0) -> BladeBasis | ReducedBladeBasis:
    """The blade basis of the discretisation (F_a-dependent for ``tip_load``) [tip_force N, tension +], reduced
    to its modes below ``blade_cutoff_hz`` at the rotor's operating speed and the static shapes of a tip
    force and the disk's inertial loads (``solvers.reduction.reduced_blade_basis``) when that is set."""
    basis = BladeBasis(disc.blade_basis, rotor.blades.length, disc.blade_modes, rotor.blades.bending_stiffness,
                       tip_force)
    if disc.blade_cutoff_hz is None:
        return basis
    return reduced_blade_basis(rotor.blades, basis, disc.blade_cutoff_hz, rotor.speed, disc.spin_softening)


def rigid_blade_basis(rotor: Rotor) -> BladeBasis:
    """No blade functions: the blades rigid, each a body of its own (``model.blades=rigid`` in the transient)."""
    return BladeBasis("geometric", rotor.blades.length, 0)


def linear_model(rotor: Rotor, disc: Discretisation) -> LinearModel:
    """The time-invariant model for eigen-analysis: blades rigid (lumped) or flexible
    (frozen angles or multi-blade coordinates); the shaft-disk model without a blade row."""
    basis = disc.shaft_basis_for(rotor)
    if disc.blades == "rigid" or not rotor.has_blades:
        return assemble_shaft_disk(rotor, basis, rigid_blades=True, shaft_rotary_inertia=disc.shaft_rotary_inertia)
    return bladed_rotor(rotor, disc).linear_model(disc.blade_angles)


def bladed_rotor(rotor: Rotor, disc: Discretisation) -> BladedRotor:
    """The fixed-frame (time-periodic) bladed rotor: the blades flexible, or rigid bodies of their own
    (``model.blades=rigid``), or none (a rotor without a blade row)."""
    if not rotor.has_blades:
        blade_basis = None
    else:
        blade_basis = blade_basis_for(disc, rotor) if disc.blades == "flexible" else rigid_blade_basis(rotor)
    return assemble_bladed_rotor(rotor, disc.shaft_basis_for(rotor), blade_basis,
                                 spin_softening=disc.spin_softening, shaft_rotary_inertia=disc.shaft_rotary_inertia)


POS_M = Number("m", gt=0)
#: the physical range of a structural material's modulus (soft polymers to diamond) and density (foams to
#: osmium): a value outside it is a unit slip (GPa as Pa), not a rotor
MODULUS = Number("Pa", ge=1e6, le=1.2e12)
DENSITY = Number("kg/m^3", ge=10, le=2.3e4)

#: the rotor section's rules (not yet a mirror of solvers.params, see the module docstring); the shaft's
#: keys are ``UNIFORM_SHAFT_RULES`` (one tube) or ``rotor.shaft.sections`` (``SECTION_RULES``)
ROTOR_RULES: dict[str, Any] = {
    "rotor.speed_rpm": Number("rpm", ge=0, le=1e6),
    "rotor.root": Choice(ROOTS),
    "rotor.shaft.internal_damping_ratio": Number("-", ge=0, lt=1),
    "rotor.shaft.axial_load": Number("N"),
    "rotor.shaft.torque": Number("N m"),
    "rotor.disk.mass": Number("kg", ge=0),
    "rotor.disk.axial_length": Number("m", ge=0),
    "rotor.disk.outer_radius": POS_M,
    "rotor.disk.diametral_inertia": Number("kg m^2", ge=0),
    "rotor.disk.polar_inertia": Number("kg m^2", ge=0),
    "rotor.blades.count": Number("-", ge=1, le=400, integer=True),
    "rotor.blades.mass": Number("kg", gt=0),
    "rotor.blades.area": Number("m^2", gt=0),
    "rotor.blades.second_moment": Number("m^4", gt=0),
    "rotor.blades.youngs_modulus": MODULUS,
    "rotor.blades.length": POS_M,
    "rotor.blades.tip_radius": POS_M,
    "rotor.blades.stagger_deg": Number("deg", ge=-90, le=90),
    "rotor.blades.damping_ratio": Number("-", ge=0, lt=1),
    "rotor.blades.chord": POS_M,
    "rotor.unbalance.moment": Number("kg m", ge=0),
    "rotor.unbalance.phase_deg": Number("deg"),
    "rotor.unbalance.axial_offset": Number("m"),
}

#: a tube's fields (of the uniform shaft, and of each section of a stepped one)
TUBE_RULES: dict[str, Number] = {
    "outer_radius": POS_M,
    "inner_radius": Number("m", ge=0),
    "density": DENSITY,
    "youngs_modulus": MODULUS,
}

#: the uniform shaft's keys (a rotor without ``rotor.shaft.sections``: the paper's one tube)
UNIFORM_SHAFT_RULES: dict[str, Any] = {"rotor.shaft.length": POS_M,
                                       **{f"rotor.shaft.{k}": rule for k, rule in TUBE_RULES.items()}}

#: the fields of a shaft section (``rotor.shaft.sections.<name>``: a tube from start to end along z)
SECTION_RULES: dict[str, Number] = {"start": Number("m", ge=0), "end": POS_M, **TUBE_RULES}

#: the fields of a rigid disk without blades (``rotor.disks.<name>``)
DISK_RULES: dict[str, Number] = {
    "position": Number("m", ge=0),
    "mass": Number("kg", ge=0),
    "diametral_inertia": Number("kg m^2", ge=0),
    "polar_inertia": Number("kg m^2", ge=0),
    "axial_offset": Number("m"),
}

#: the fields of a bearing station of the bearing section
BEARING_RULES: dict[str, Number] = {
    "position": Number("m", ge=0),
    **{f"k{a}": Number("N/m") for a in ("xx", "xy", "yx", "yy")},
    **{f"c{a}": Number("N s/m", ge=0) for a in ("xx", "yy")},  # a direct damping < 0 feeds the whirl
    **{f"c{a}": Number("N s/m") for a in ("xy", "yx")},
    "bxx": Number("N m/rad", ge=0),
    "byy": Number("N m/rad", ge=0),
    "capacity": Number("N", gt=0),
}


def bearing_entries(cfg: DictConfig) -> dict[str, Mapping[str, Any]]:
    """Bearing stations of the ``bearing`` group: every mapping entry, keyed by name."""
    out = {k: v for k, v in OmegaConf.to_container(cfg.bearing, resolve=True).items() if isinstance(v, dict)}
    if not out:
        raise InputError("bearing: no bearing stations (entries like b1: {position: ..., kxx: ...})", ["bearing"])
    return out


def section(cfg: DictConfig, name: str) -> dict[str, Any]:
    """The config section ``name`` (dotted) as plain data."""
    node = OmegaConf.select(cfg, name)
    return OmegaConf.to_container(node, resolve=True) if node is not None else {}


def rub_case_from(cfg: DictConfig) -> transient.RubCase:
    """The rub case of the ``rub`` group, with the rigid case at ``clearance`` [cm] from the tips."""
    return from_mapping(transient.RubCase, section(cfg, "rub"), "rub.", clearance=float(cfg.clearance) * CM)


def speed_profile_from(cfg: DictConfig) -> transient.SpeedProfile:
    return from_mapping(transient.SpeedProfile, section(cfg, "speed"), "speed.")


def integrator_from(cfg: DictConfig) -> Integrator:
    return from_mapping(Integrator, section(cfg, "integrator"), "integrator.")


def run_options_from(cfg: DictConfig) -> transient.RunOptions:
    return from_mapping(transient.RunOptions, section(cfg, "transient"), "transient.")


def blade_loss_from(cfg: DictConfig) -> transient.BladeLoss:
    return from_mapping(transient.BladeLoss, section(cfg, "transient"), "transient.")


def transient_display_from(cfg: DictConfig) -> TransientDisplay:
    return from_mapping(TransientDisplay, section(cfg, "transient"), "transient.")


def modal_settings_from(cfg: DictConfig) -> ModalSettings:
    return from_mapping(ModalSettings, section(cfg, "modal"), "modal.")


def stability_settings_from(cfg: DictConfig) -> StabilitySettings:
    """The stability section with its parametric subsection."""
    parametric = from_mapping(ParametricSettings, section(cfg, "stability.parametric"), "stability.parametric.")
    return from_mapping(StabilitySettings, section(cfg, "stability"), "stability.", parametric=parametric)


def bearings_from(cfg: DictConfig) -> tuple[Bearing, ...]:
    """Bearing stations sorted by position."""
    out = []
    for name, b in bearing_entries(cfg).items():
        out.append(Bearing(
            position=float(b["position"]),
            stiffness=np.array([[b["kxx"], b["kxy"]], [b["kyx"], b["kyy"]]], dtype=float),
            damping=np.array([[b["cxx"], b["cxy"]], [b["cyx"], b["cyy"]]], dtype=float),
            moment_stiffness=(float(b["bxx"]), float(b["byy"])),
            capacity=float(b["capacity"]),
            name=name,
        ))
    return tuple(sorted(out, key=lambda b: b.position))


def named_entries(cfg: DictConfig, key: str) -> dict[str, dict[str, Any]]:
    """The named entries (mappings) of the config mapping ``key`` (``rotor.disks``, ``rotor.shaft.sections``),
    in their order; none if the key is absent or null."""
    data = section(cfg, key)
    return {str(k): v for k, v in (data or {}).items() if isinstance(v, dict)}


def has_sections(cfg: DictConfig) -> bool:
    """The shaft is given as sections (``rotor.shaft.sections``), not as one tube."""
    return OmegaConf.select(cfg, "rotor.shaft.sections") is not None


def shaft_from(cfg: DictConfig) -> Shaft:
    """The shaft of a validated config: its sections in their order, or the one tube of the uniform keys."""
    s = cfg.rotor.shaft
    loads = dict(internal_damping_ratio=s.internal_damping_ratio, axial_load=s.axial_load, torque=s.torque)
    if not has_sections(cfg):
        return Shaft.uniform(length=s.length, outer_radius=s.outer_radius, inner_radius=s.inner_radius,
                             density=s.density, youngs_modulus=s.youngs_modulus, **loads)
    sections = tuple(ShaftSection(**{k: float(v[k]) for k in SECTION_RULES})
                     for v in named_entries(cfg, "rotor.shaft.sections").values())
    return Shaft(sections=sections, **loads)


def disks_from(cfg: DictConfig) -> tuple[RigidDisk, ...]:
    """The rotor's rigid disks without blades (``rotor.disks``), sorted by position."""
    out = [RigidDisk(name=name, **{k: float(v.get(k, 0.0)) for k in DISK_RULES})
           for name, v in named_entries(cfg, "rotor.disks").items()]
    return tuple(sorted(out, key=lambda d: d.position))


def has_blade_row(cfg: DictConfig) -> bool:
    """The rotor carries a blade row (``rotor.blades`` is not null)."""
    return OmegaConf.select(cfg, "rotor.blades") is not None


def blades_from(cfg: DictConfig) -> Blades | None:
    """The blade row of a validated config (None: ``rotor.blades: null``, a rotor without one), its root at the
    bladed disk's outer radius."""
    if not has_blade_row(cfg):
        return None
    b = cfg.rotor.blades
    return Blades(count=int(b.count), mass=b.mass, area=b.area, second_moment=b.second_moment,
                  youngs_modulus=b.youngs_modulus, length=b.length, root_radius=cfg.rotor.disk.outer_radius,
                  stagger=np.radians(b.stagger_deg), damping_ratio=b.damping_ratio, chord=b.chord)


def rotor_from(cfg: DictConfig) -> Rotor:
    """The physical rotor of a validated config, in SI."""
    r = cfg.rotor
    d, u = r.disk, r.unbalance
    position = OmegaConf.select(cfg, "rotor.disk.position")
    return Rotor(
        shaft=shaft_from(cfg),
        disk=Disk(mass=d.mass, diametral_inertia=d.diametral_inertia, polar_inertia=d.polar_inertia,
                  axial_length=d.axial_length, outer_radius=d.outer_radius,
                  position=None if position is None else float(position)),
        blades=blades_from(cfg),
        bearings=bearings_from(cfg),
        unbalance=Unbalance(moment=u.moment, phase=np.radians(u.phase_deg), axial_offset=u.axial_offset),
        speed=float(r.speed_rpm) * RPM,
        disks=disks_from(cfg),
        root=str(OmegaConf.select(cfg, "rotor.root", default="guided")),
    )


def discretisation_from(cfg: DictConfig) -> Discretisation:
    return from_mapping(Discretisation, section(cfg, "model"), "model.")


@dataclass(frozen=True)
class TransientSetup:
    """The transient of a validated config, built and ready to run: the rotor, its discretisation, the
    bladed rotor, the rub case, the blade loss, the run options, the integrator and the kernel's model."""

    rotor: Rotor
    disc: Discretisation
    bladed: BladedRotor
    case: transient.RubCase
    loss: transient.BladeLoss
    options: transient.RunOptions
    integrator: Integrator
    model: transient.TransientModel
    #: the step choices made, by ``check`` (the config's check and the run's use the same one)
    steps: dict[bool, transient.StepChoice] = field(default_factory=dict, compare=False, repr=False)

    def step(self, check: bool = True) -> transient.StepChoice:
        """The run's step (``solvers.transient.stepping``): 'auto' chosen, a fixed one checked; chosen once."""
        if check not in self.steps:
            self.steps[check] = transient.step_of(self.model, self.integrator, self.options.duration,
                                                  self.rotor.speed, check)
        return self.steps[check]

    def initial_state(self) -> np.ndarray:
        """The steady unbalance response at the operating speed, before the blade is lost (the exact blades
        at their centrifugal equilibrium with the modal blades' deflection carried over)."""
        ub = self.rotor.unbalance
        y0 = transient.steady_unbalance_state(self.bladed, self.rotor.speed, self.loss.initial_unbalance(self.rotor),
                                              ub.phase, ub.axial_offset)
        if self.model.rod is None:
            return y0
        return transient.exact_initial_state(self.model, self.bladed, blade_basis_for(self.disc, self.rotor), y0)


#: the last config's transient (its resolved YAML, the setup): the config check and the stage build it once
_last_setup: list[tuple[str, TransientSetup]] = []


def transient_setup_from(cfg: DictConfig) -> TransientSetup:
    """The transient of a config (its sections checked as they are built); the same config as the call
    before (the job's config check, then its stage) gives the same setup, with its step chosen once."""
    key = OmegaConf.to_yaml(cfg, resolve=True)
    if _last_setup and _last_setup[0][0] == key:
        return _last_setup[0][1]
    rotor, disc = rotor_from(cfg), discretisation_from(cfg)
    br = bladed_rotor(rotor, disc)
    case, loss = rub_case_from(cfg), blade_loss_from(cfg)
    model = transient.build(br, rotor, case, speed_profile_from(cfg), transient.unbalances_of(loss, rotor),
                            rod=disc.rod_forms(rotor))
    setup = TransientSetup(rotor=rotor, disc=disc, bladed=br, case=case, loss=loss, options=run_options_from(cfg),
                           integrator=integrator_from(cfg), model=model)
    _last_setup[:] = [(key, setup)]
    return setup
