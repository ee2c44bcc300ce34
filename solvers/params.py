"""Physical parameters of the bladed rotor (SI units throughout).

Frozen dataclasses built by ``pipeline`` from a config; nothing here knows Hydra.
Symbols follow Sinha's paper (Table 1, Appendix A).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: how the blade angles enter the eigenvalue problems (see system.BladedRotor.linear_model)
BLADE_ANGLE_TREATMENTS = ("frozen", "coleman")


@dataclass(frozen=True)
class Shaft:
    """Hollow circular shaft, bearing 1 at z = 0 and the disk at z = ``length``.

    length [m], outer_radius r_o [m], inner_radius r_i [m], density rho_s [kg/m^3],
    youngs_modulus E_s [Pa], internal_damping_ratio zeta [-] (Eq. 19),
    axial_load P_0 [N] (tension positive, Eq. 24), torque T_0 [N m] (positive driving, Eq. 25).
    """

    length: float
    outer_radius: float
    inner_radius: float
    density: float
    youngs_modulus: float
    internal_damping_ratio: float = 0.0
    axial_load: float = 0.0
    torque: float = 0.0

    @property
    def area(self) -> float:
        """Cross-section A_s = pi (r_o^2 - r_i^2) [m^2]."""
        return np.pi * (self.outer_radius**2 - self.inner_radius**2)

    @property
    def second_moment(self) -> float:
        """Area moment I_s = pi/4 (r_o^4 - r_i^4) [m^4]."""
        return 0.25 * np.pi * (self.outer_radius**4 - self.inner_radius**4)

    @property
    def bending_stiffness(self) -> float:
        """(EI)_s [N m^2]."""
        return self.youngs_modulus * self.second_moment

    @property
    def mass_per_length(self) -> float:
        """(rho A)_s [kg/m]."""
        return self.density * self.area

    @property
    def mass(self) -> float:
        """Shaft mass M_s = (rho A l)_s [kg]."""
        return self.mass_per_length * self.length

    @property
    def diametral_inertia_per_length(self) -> float:
        """I_d = (rho A)_s (r_o^2 + r_i^2) / 4 [kg m] (Appendix A)."""
        return self.mass_per_length * (self.outer_radius**2 + self.inner_radius**2) / 4.0

    @property
    def polar_inertia_per_length(self) -> float:
        """I_p = 2 I_d [kg m] (Appendix A)."""
        return 2.0 * self.diametral_inertia_per_length

    @property
    def polar_inertia(self) -> float:
        """Polar inertia of the whole shaft J_p = rho_s pi (r_o^4 - r_i^4) l / 2 [kg m^2]."""
        return 0.5 * self.density * np.pi * (self.outer_radius**4 - self.inner_radius**4) * self.length

    @property
    def critical_damping(self) -> float:
        """H = l^2/pi^2 sqrt(EI rho A)_s [kg m^3/s] (Eq. 19)."""
        return self.length**2 / np.pi**2 * np.sqrt(self.bending_stiffness * self.mass_per_length)


@dataclass(frozen=True)
class Disk:
    """Rigid disk at the shaft end (z = l).

    mass M_D [kg], diametral_inertia J_D [kg m^2] about its centre, polar_inertia [kg m^2],
    axial_length D_L [m], outer_radius r [m] (= blade root radius).
    """

    mass: float
    diametral_inertia: float
    polar_inertia: float
    axial_length: float
    outer_radius: float


@dataclass(frozen=True)
class Blades:
    """N identical uniform blades, span L from root radius r (Section 2).

    count N, mass M_b [kg] each, area A_b [m^2], second_moment I_b [m^4], youngs_modulus E_b [Pa],
    length L [m], root_radius r [m], stagger beta [rad] (chord to engine axis),
    damping_ratio zeta_b [-] (Eq. 2), chord c [m].
    """

    count: int
    mass: float
    area: float
    second_moment: float
    youngs_modulus: float
    length: float
    root_radius: float
    stagger: float
    damping_ratio: float = 0.0
    chord: float = 0.35

    @property
    def mass_per_length(self) -> float:
        """(rho A)_b = M_b / L [kg/m]."""
        return self.mass / self.length

    @property
    def density(self) -> float:
        """rho_b = M_b / (A_b L) [kg/m^3]."""
        return self.mass / (self.area * self.length)

    @property
    def bending_stiffness(self) -> float:
        """(EI)_b [N m^2]."""
        return self.youngs_modulus * self.second_moment

    @property
    def tip_radius(self) -> float:
        """R = r + L [m]."""
        return self.root_radius + self.length


@dataclass(frozen=True)
class Bearing:
    """Bearing i at axial position z_i (Eq. 16).

    stiffness S_i [N/m] and damping D_i [N s/m] are 2x2 in (x, y); moment_stiffness
    (B_xx, B_yy) [N m/rad] for long bearings; capacity [N] (load at which it fails; inf = never).
    """

    position: float
    stiffness: np.ndarray
    damping: np.ndarray = field(default_factory=lambda: np.zeros((2, 2)))
    moment_stiffness: tuple[float, float] = (0.0, 0.0)
    capacity: float = float("inf")
    name: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "stiffness", np.asarray(self.stiffness, dtype=float).reshape(2, 2))
        object.__setattr__(self, "damping", np.asarray(self.damping, dtype=float).reshape(2, 2))


@dataclass(frozen=True)
class Unbalance:
    """Rotating unbalance at the disk: moment m_r [kg m], phase phi [rad] at t = 0,
    axial_offset [m] from the disk centre (the paper's D_L/2 in Eq. 33)."""

    moment: float
    phase: float = 0.0
    axial_offset: float = 0.0


@dataclass(frozen=True)
class Rotor:
    """The whole rotor: shaft, disk, blades, bearings and unbalance, and its operating speed [rad/s]
    (the steady speed before a blade loss, the reference of the gas torque)."""

    shaft: Shaft
    disk: Disk
    blades: Blades
    bearings: tuple[Bearing, ...]
    unbalance: Unbalance
    speed: float = 0.0

    def with_bearings(self, bearings: tuple[Bearing, ...]) -> Rotor:
        """A copy with other bearings (used by the bearing fit)."""
        from dataclasses import replace

        return replace(self, bearings=tuple(bearings))
