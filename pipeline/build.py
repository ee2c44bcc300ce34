"""Config -> solver inputs: physical parameters in SI and the discretisation options."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from omegaconf import DictConfig

from solvers.bases import BladeBasis, ShaftBasis
from solvers.params import Bearing, Blades, Disk, Rotor, Shaft, Unbalance
from solvers.system import BladedRotor, LinearModel, assemble_bladed_rotor, assemble_shaft_disk

from .schema import bearing_entries

RPM = 2.0 * np.pi / 60.0  # rad/s per rpm
CM = 0.01  # m per cm


def grid_rpm(speed):
    """Speed-grid values [rad/s] in rpm, rounded to 1e-9 rpm: linspace in rad/s gives 3000.0000000000005
    rpm, and the tables' grid points should compare equal to their nominal values."""
    return np.round(np.asarray(speed) / RPM, 9)


@dataclass(frozen=True)
class Discretisation:
    """Mode counts and basis choices of the Galerkin model."""

    shaft_modes: int
    blade_modes: int
    shaft_basis: str
    root_slope: str
    shaft_rotary_inertia: bool
    blades: str = "flexible"
    blade_basis: str = "geometric"
    blade_angles: str = "frozen"
    spin_softening: bool = False

    def shaft_basis_for(self, length: float, *, include_translation: bool = True,
                        kind: str | None = None, modes: int | None = None) -> ShaftBasis:
        return ShaftBasis(kind or self.shaft_basis, length, modes or self.shaft_modes,
                          root_slope=self.root_slope if include_translation else "clamped",
                          include_translation=include_translation)


def blade_basis_for(disc: Discretisation, rotor: Rotor, tip_force: float = 0.0) -> BladeBasis:
    """The blade basis of the discretisation (F_a-dependent for ``tip_load``) [tip_force N, tension +]."""
    return BladeBasis(disc.blade_basis, rotor.blades.length, disc.blade_modes, rotor.blades.bending_stiffness,
                      tip_force)


def linear_model(rotor: Rotor, disc: Discretisation) -> LinearModel:
    """The time-invariant model for eigen-analysis: blades rigid (lumped) or flexible
    (frozen angles or multi-blade coordinates)."""
    basis = disc.shaft_basis_for(rotor.shaft.length)
    if disc.blades == "rigid":
        return assemble_shaft_disk(rotor, basis, rigid_blades=True, shaft_rotary_inertia=disc.shaft_rotary_inertia)
    return bladed_rotor(rotor, disc).linear_model(disc.blade_angles)


def bladed_rotor(rotor: Rotor, disc: Discretisation) -> BladedRotor:
    """The fixed-frame (time-periodic) bladed rotor."""
    return assemble_bladed_rotor(rotor, disc.shaft_basis_for(rotor.shaft.length), blade_basis_for(disc, rotor),
                                 spin_softening=disc.spin_softening, shaft_rotary_inertia=disc.shaft_rotary_inertia)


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


def rotor_from(cfg: DictConfig) -> Rotor:
    """The physical rotor of a validated config, in SI."""
    r = cfg.rotor
    s, d, b, u = r.shaft, r.disk, r.blades, r.unbalance
    return Rotor(
        shaft=Shaft(length=s.length, outer_radius=s.outer_radius, inner_radius=s.inner_radius,
                    density=s.density, youngs_modulus=s.youngs_modulus,
                    internal_damping_ratio=s.internal_damping_ratio, axial_load=s.axial_load,
                    torque=s.torque),
        disk=Disk(mass=d.mass, diametral_inertia=d.diametral_inertia, polar_inertia=d.polar_inertia,
                  axial_length=d.axial_length, outer_radius=d.outer_radius),
        blades=Blades(count=int(b.count), mass=b.mass, area=b.area, second_moment=b.second_moment,
                      youngs_modulus=b.youngs_modulus, length=b.length, root_radius=d.outer_radius,
                      stagger=np.radians(b.stagger_deg), damping_ratio=b.damping_ratio, chord=b.chord),
        bearings=bearings_from(cfg),
        unbalance=Unbalance(moment=u.moment, phase=np.radians(u.phase_deg), axial_offset=u.axial_offset),
        speed=float(r.speed_rpm) * RPM,
    )


def discretisation_from(cfg: DictConfig) -> Discretisation:
    m = cfg.model
    return Discretisation(shaft_modes=int(m.shaft_modes), blade_modes=int(m.blade_modes),
                          shaft_basis=m.shaft_basis, root_slope=m.root_slope,
                          shaft_rotary_inertia=bool(m.shaft_rotary_inertia), blades=m.blades,
                          blade_basis=m.blade_basis, blade_angles=m.blade_angles,
                          spin_softening=bool(m.spin_softening))
