"""Physical parameters of the bladed rotor (SI units throughout).

Frozen dataclasses built by ``pipeline`` from a config; nothing here knows Hydra.
Symbols follow Sinha's paper (Table 1, Appendix A).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: how the blade angles enter the eigenvalue problems (see system.BladedRotor.linear_model)
BLADE_ANGLE_TREATMENTS = ("frozen", "coleman")


#: the root conditions at z = 0: which of the deflection and the slope the root holds
ROOTS = ("clamped", "pinned", "guided", "free")


@dataclass(frozen=True)
class ShaftSection:
    """A uniform hollow tube of the shaft from ``start`` to ``end`` [m] along z.

    outer_radius r_o [m], inner_radius r_i [m], density rho_s [kg/m^3], youngs_modulus E_s [Pa].
    """

    start: float
    end: float
    outer_radius: float
    inner_radius: float
    density: float
    youngs_modulus: float

    @property
    def length(self) -> float:
        return self.end - self.start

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
    def diametral_inertia_per_length(self) -> float:
        """I_d = (rho A)_s (r_o^2 + r_i^2) / 4 [kg m] (Appendix A)."""
        return self.mass_per_length * (self.outer_radius**2 + self.inner_radius**2) / 4.0

    @property
    def polar_inertia_per_length(self) -> float:
        """I_p = 2 I_d [kg m] (Appendix A)."""
        return 2.0 * self.diametral_inertia_per_length


@dataclass(frozen=True)
class ShaftProperties:
    """The shaft's section properties at points z (arrays over the points): mass_per_length (rho A) [kg/m],
    diametral and polar inertia per length I_d, I_p [kg m], bending_stiffness EI [N m^2]."""

    mass_per_length: np.ndarray
    diametral_inertia_per_length: np.ndarray
    polar_inertia_per_length: np.ndarray
    bending_stiffness: np.ndarray


@dataclass(frozen=True)
class Shaft:
    """The shaft: hollow tube sections end to end from z = 0 (bearing 1 and the root) to z = ``length``
    (one section: the paper's uniform shaft, ``Shaft.uniform``).

    sections (``ShaftSection``, contiguous, from 0), internal_damping_ratio zeta [-] (Eq. 19), axial_load
    P_0 [N] (tension positive, Eq. 24), torque T_0 [N m] (positive driving, Eq. 25). The uniform shaft's
    radii, density, modulus and per-length properties are its one section's; a stepped shaft has them per
    section (``properties_at``).
    """

    sections: tuple[ShaftSection, ...]
    internal_damping_ratio: float = 0.0
    axial_load: float = 0.0
    torque: float = 0.0

    def __post_init__(self) -> None:
        sec = tuple(self.sections)
        object.__setattr__(self, "sections", sec)
        if not sec:
            raise ValueError("a shaft needs at least one section")
        if abs(sec[0].start) > 0.0:
            raise ValueError(f"the first shaft section starts at z = {sec[0].start!r} m: must start at 0 (the root)")
        for a, b in zip(sec[:-1], sec[1:]):
            if abs(b.start - a.end) > 1e-9 * max(1.0, abs(a.end)):
                raise ValueError(f"shaft sections must be end to end: one ends at {a.end!r} m, the next starts at "
                                 f"{b.start!r} m")
        for s in sec:
            if not s.end > s.start:
                raise ValueError(f"a shaft section from {s.start!r} to {s.end!r} m: its end must be beyond its start")

    @classmethod
    def uniform(cls, length: float, outer_radius: float, inner_radius: float, density: float,
                youngs_modulus: float, **loads: float) -> Shaft:
        """The uniform hollow shaft of the paper: one section on [0, length] [m] (radii [m], density
        [kg/m^3], modulus [Pa]); ``loads`` internal_damping_ratio, axial_load [N], torque [N m]."""
        section = ShaftSection(0.0, length, outer_radius, inner_radius, density, youngs_modulus)
        return cls((section,), **loads)

    def with_tube(self, **changes) -> Shaft:
        """A copy of a uniform shaft with some of ``uniform``'s arguments changed (length [m], radii [m], density
        [kg/m^3], modulus [Pa], internal_damping_ratio, axial_load [N], torque [N m])."""
        s = self._uniform()
        args = dict(length=s.end, outer_radius=s.outer_radius, inner_radius=s.inner_radius, density=s.density,
                    youngs_modulus=s.youngs_modulus, internal_damping_ratio=self.internal_damping_ratio,
                    axial_load=self.axial_load, torque=self.torque)
        unknown = set(changes) - set(args)
        if unknown:
            raise TypeError(f"Shaft.with_tube: unknown arguments {sorted(unknown)}")
        return Shaft.uniform(**{**args, **changes})

    @property
    def length(self) -> float:
        """l [m]."""
        return self.sections[-1].end

    @property
    def is_uniform(self) -> bool:
        return len(self.sections) == 1

    def _uniform(self) -> ShaftSection:
        if not self.is_uniform:
            raise ValueError("a stepped shaft has no single section property: use Shaft.properties_at(z)")
        return self.sections[0]

    outer_radius = property(lambda self: self._uniform().outer_radius, doc="r_o [m] (uniform shaft)")
    inner_radius = property(lambda self: self._uniform().inner_radius, doc="r_i [m] (uniform shaft)")
    density = property(lambda self: self._uniform().density, doc="rho_s [kg/m^3] (uniform shaft)")
    youngs_modulus = property(lambda self: self._uniform().youngs_modulus, doc="E_s [Pa] (uniform shaft)")
    area = property(lambda self: self._uniform().area, doc="A_s [m^2] (uniform shaft)")
    second_moment = property(lambda self: self._uniform().second_moment, doc="I_s [m^4] (uniform shaft)")
    bending_stiffness = property(lambda self: self._uniform().bending_stiffness, doc="(EI)_s [N m^2] (uniform)")
    mass_per_length = property(lambda self: self._uniform().mass_per_length, doc="(rho A)_s [kg/m] (uniform)")
    diametral_inertia_per_length = property(lambda self: self._uniform().diametral_inertia_per_length,
                                            doc="I_d [kg m] (uniform shaft)")
    polar_inertia_per_length = property(lambda self: self._uniform().polar_inertia_per_length,
                                        doc="I_p [kg m] (uniform shaft)")

    def section_index(self, z: np.ndarray | float) -> np.ndarray:
        """The section each z [m] lies in (a point on a step: the section beyond it)."""
        starts = np.array([s.start for s in self.sections])
        return np.clip(np.searchsorted(starts, np.atleast_1d(z), side="right") - 1, 0, len(self.sections) - 1)

    def properties_at(self, z: np.ndarray | float) -> ShaftProperties:
        """The section properties at the points z [m] (``ShaftProperties``)."""
        idx = self.section_index(z)

        def pick(name: str) -> np.ndarray:
            return np.array([getattr(s, name) for s in self.sections])[idx]

        return ShaftProperties(mass_per_length=pick("mass_per_length"),
                               diametral_inertia_per_length=pick("diametral_inertia_per_length"),
                               polar_inertia_per_length=pick("polar_inertia_per_length"),
                               bending_stiffness=pick("bending_stiffness"))

    @property
    def breaks(self) -> tuple[float, ...]:
        """The section ends from 0 to l [m] (where a quadrature must break)."""
        return (0.0,) + tuple(s.end for s in self.sections)

    @property
    def mass(self) -> float:
        """Shaft mass M_s = sum (rho A l)_s [kg]."""
        return float(sum(s.mass_per_length * s.length for s in self.sections))

    @property
    def polar_inertia(self) -> float:
        """Polar inertia of the whole shaft J_p = sum rho_s pi (r_o^4 - r_i^4) l / 2 [kg m^2]."""
        return float(sum(s.polar_inertia_per_length * s.length for s in self.sections))

    def critical_damping_at(self, z: np.ndarray | float) -> np.ndarray:
        """H = l^2/pi^2 sqrt(EI rho A)_s [kg m^3/s] at the points z (Eq. 19; l the whole shaft's length)."""
        p = self.properties_at(z)
        return self.length**2 / np.pi**2 * np.sqrt(p.bending_stiffness * p.mass_per_length)

    @property
    def critical_damping(self) -> float:
        """H = l^2/pi^2 sqrt(EI rho A)_s [kg m^3/s] (Eq. 19; uniform shaft)."""
        s = self._uniform()
        return self.length**2 / np.pi**2 * np.sqrt(s.bending_stiffness * s.mass_per_length)


@dataclass(frozen=True)
class Disk:
    """The bladed disk: a rigid disk carrying the blade row, at ``position`` z [m] on the shaft (None: the
    shaft's end, z = l, the paper's overhung disk).

    mass M_D [kg], diametral_inertia J_D [kg m^2] about its centre, polar_inertia [kg m^2],
    axial_length D_L [m], outer_radius r [m] (= blade root radius).
    """

    mass: float
    diametral_inertia: float
    polar_inertia: float
    axial_length: float
    outer_radius: float
    position: float | None = None


@dataclass(frozen=True)
class RigidDisk:
    """A rigid disk without blades at ``position`` z [m] on the shaft: mass [kg], diametral_inertia [kg m^2]
    about its centre, polar_inertia [kg m^2], its centre ``axial_offset`` [m] along z from the station it
    is fixed at (the centre moves with u(z) + offset u'(z))."""

    position: float
    mass: float
    diametral_inertia: float
    polar_inertia: float
    axial_offset: float = 0.0
    name: str = ""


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
    """The whole rotor: shaft, bladed disk, blades, bearings and unbalance (at the bladed disk), its
    operating speed [rad/s] (the steady speed before a blade loss, the reference of the gas torque), any
    further rigid ``disks``, and the ``root`` condition at z = 0 (``ROOTS``): clamped (u = u' = 0), pinned
    (u = 0), guided (u' = 0: the paper's shaft, its root's translation held by bearing 1) or free.
    ``blades`` None: a rotor without a blade row (``disk`` is then a rigid disk like the others, the one
    that carries the unbalance)."""

    shaft: Shaft
    disk: Disk
    blades: Blades | None
    bearings: tuple[Bearing, ...]
    unbalance: Unbalance
    speed: float = 0.0
    disks: tuple[RigidDisk, ...] = ()
    root: str = "guided"

    def __post_init__(self) -> None:
        if self.root not in ROOTS:
            raise ValueError(f"root condition {self.root!r} unknown; allowed: {ROOTS}")
        object.__setattr__(self, "disks", tuple(self.disks))

    @property
    def joins(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Where the exact shapes have a jump [m], sorted: (the bending moment's: the shaft's steps, the disks
        (their rotary inertia) and the bearings with a moment stiffness; the shear's: the other bearings)."""
        moment = list(self.shaft.breaks[1:-1]) + [d.position for d in self.disks] + [self.disk_position]
        moment += [b.position for b in self.bearings if any(b.moment_stiffness)]
        force = [b.position for b in self.bearings if not any(b.moment_stiffness)]
        return tuple(sorted(set(map(float, moment)))), tuple(sorted(set(map(float, force))))

    @property
    def has_blades(self) -> bool:
        """Whether the rotor carries a blade row."""
        return self.blades is not None

    @property
    def outer_radius(self) -> float:
        """The rotor's outer radius [m]: the blade tips' R, or the disk's radius without blades."""
        return self.blades.tip_radius if self.blades is not None else self.disk.outer_radius

    @property
    def disk_position(self) -> float:
        """z of the bladed disk [m] (the shaft's end unless placed)."""
        return self.shaft.length if self.disk.position is None else float(self.disk.position)

    def with_bearings(self, bearings: tuple[Bearing, ...]) -> Rotor:
        """A copy with other bearings (used by the bearing fit)."""
        from dataclasses import replace

        return replace(self, bearings=tuple(bearings))
