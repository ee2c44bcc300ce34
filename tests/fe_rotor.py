"""An independent finite-element rotor for the tests (issue 18): Rayleigh beam elements on Hermite cubics.

Written for the tests from the textbook element matrices (Nelson and McVaugh, 1976; Friswell, Penny,
Garvey and Lees, *Dynamics of Rotating Machines*, 2010, Section 5.4), not from the Galerkin code of
``solvers``: per plane, the nodal unknowns are the deflection and its slope (w, w'), and an element of
length h carries

    K  = EI/h^3 [[12, 6h, -12, 6h], [6h, 4h^2, -6h, 2h^2], [-12, -6h, 12, -6h], [6h, 2h^2, -6h, 4h^2]]
    M  = rho A h/420 [[156, 22h, 54, -13h], [22h, 4h^2, 13h, -3h^2], [54, 13h, 156, -22h], [-13h, -3h^2, -22h, 4h^2]]
    Mr = I_d/(30 h) [[36, 3h, -36, 3h], [3h, 4h^2, -3h, -h^2], [-36, -3h, 36, -3h], [3h, -h^2, -3h, 4h^2]]

(I_d = rho I the diametral inertia per length), and the gyroscopic matrix I_p/I_d Mr coupling the planes:
the u equation gets +Omega G v', the v equation -Omega G u' (spin from x to y, the kinetic energy's
-I_p Omega v_zt u_z). Rigid disks sit on nodes (M on w, J_d and J_p on w', an axial offset e of the centre
moving the mass to w + e w'); bearings on nodes (2 x 2 stiffness and damping on (u, v), moment stiffness
on the slopes); the root conditions remove nodal unknowns at z = 0. Coordinates: node by node (u, u', v, v').
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DOF = 4  # u, u', v, v' per node


def beam_stiffness(ei: float, h: float) -> np.ndarray:
    return ei / h**3 * np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h**2, -6 * h, 2 * h**2],
                                 [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h**2, -6 * h, 4 * h**2]])


def beam_mass(rho_a: float, h: float) -> np.ndarray:
    return rho_a * h / 420.0 * np.array([[156, 22 * h, 54, -13 * h], [22 * h, 4 * h**2, 13 * h, -3 * h**2],
                                         [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h**2, -22 * h, 4 * h**2]])


def beam_rotary(i_d: float, h: float) -> np.ndarray:
    return i_d / (30.0 * h) * np.array([[36, 3 * h, -36, 3 * h], [3 * h, 4 * h**2, -3 * h, -h**2],
                                        [-36, -3 * h, 36, -3 * h], [3 * h, -h**2, -3 * h, 4 * h**2]])


@dataclass(frozen=True)
class Section:
    """A uniform tube from ``start`` to ``end`` [m]: radii [m], density [kg/m^3], modulus [Pa]."""

    start: float
    end: float
    outer_radius: float
    inner_radius: float
    density: float
    youngs_modulus: float

    @property
    def area(self) -> float:
        return np.pi * (self.outer_radius**2 - self.inner_radius**2)

    @property
    def second_moment(self) -> float:
        return 0.25 * np.pi * (self.outer_radius**4 - self.inner_radius**4)


@dataclass(frozen=True)
class Disk:
    """A rigid disk at ``position`` [m]: mass [kg], diametral and polar inertia [kg m^2], centre offset [m]."""

    position: float
    mass: float
    diametral_inertia: float
    polar_inertia: float
    offset: float = 0.0


@dataclass(frozen=True)
class Support:
    """A bearing at ``position`` [m]: stiffness and damping 2 x 2 in (x, y) [N/m, N s/m], moment stiffness
    (x, y) [N m/rad]."""

    position: float
    stiffness: np.ndarray
    damping: np.ndarray
    moment_stiffness: tuple[float, float] = (0.0, 0.0)


#: nodal unknowns removed at z = 0 by each root condition (per plane: 0 = w, 1 = w')
ROOT_HELD = {"clamped": (0, 1), "pinned": (0,), "guided": (1,), "free": ()}


@dataclass(frozen=True)
class FeRotor:
    """Assembled matrices over the free unknowns: mass [kg], damping [N s/m], gyroscopic per rad/s, stiffness
    [N/m]; ``nodes`` [m]; ``free`` the indices of the kept unknowns among node-by-node (u, u', v, v')."""

    nodes: np.ndarray
    mass: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    stiffness: np.ndarray
    free: np.ndarray

    def station(self, z: float, offset: float = 0.0) -> np.ndarray:
        """(2, n) operator giving (u, v) at the node at z [m] (+ offset times the slope)."""
        k = int(np.argmin(abs(self.nodes - z)))
        assert abs(self.nodes[k] - z) < 1e-9, f"no node at z = {z}"
        full = np.zeros((2, DOF * len(self.nodes)))
        full[0, DOF * k], full[0, DOF * k + 1] = 1.0, offset
        full[1, DOF * k + 2], full[1, DOF * k + 3] = 1.0, offset
        return full[:, self.free]


def mesh(length: float, stations: list[float], elements: int) -> np.ndarray:
    """Nodes on [0, length] [m] through every station, with about ``elements`` elements in all."""
    fixed = np.unique(np.concatenate([[0.0, length], np.asarray(stations, dtype=float)]))
    nodes = [0.0]
    for a, b in zip(fixed[:-1], fixed[1:]):
        k = max(1, int(np.ceil(elements * (b - a) / length)))
        nodes.extend(np.linspace(a, b, k + 1)[1:])
    return np.array(nodes)


def _section_at(sections: list[Section], z: float) -> Section:
    for s in sections:
        if s.start - 1e-12 <= z <= s.end + 1e-12:
            return s
    raise ValueError(f"no section at z = {z}")


def assemble(sections: list[Section], disks: list[Disk], supports: list[Support], root: str,
             elements: int = 120) -> FeRotor:
    """The FE rotor of a stepped shaft on [0, last section's end] with disks and bearings on nodes."""
    length = sections[-1].end
    stations = [s.start for s in sections] + [d.position for d in disks] + [b.position for b in supports]
    nodes = mesh(length, stations, elements)
    n = DOF * len(nodes)
    m, c, g, k = (np.zeros((n, n)) for _ in range(4))
    for e, (za, zb) in enumerate(zip(nodes[:-1], nodes[1:])):
        s, h = _section_at(sections, 0.5 * (za + zb)), zb - za
        rho_a, i_d, ei = s.density * s.area, s.density * s.second_moment, s.youngs_modulus * s.second_moment
        me, ke, re = beam_mass(rho_a, h) + beam_rotary(i_d, h), beam_stiffness(ei, h), beam_rotary(2.0 * i_d, h)
        for plane in (0, 2):
            idx = np.array([DOF * e + plane, DOF * e + plane + 1, DOF * (e + 1) + plane, DOF * (e + 1) + plane + 1])
            m[np.ix_(idx, idx)] += me
            k[np.ix_(idx, idx)] += ke
        u_idx = np.array([DOF * e, DOF * e + 1, DOF * (e + 1), DOF * (e + 1) + 1])
        v_idx = u_idx + 2
        g[np.ix_(u_idx, v_idx)] += re
        g[np.ix_(v_idx, u_idx)] -= re
    for d in disks:
        j = DOF * int(np.argmin(abs(nodes - d.position)))
        for plane in (0, 2):
            w, s = j + plane, j + plane + 1
            m[np.ix_([w, s], [w, s])] += d.mass * np.array([[1.0, d.offset], [d.offset, d.offset**2]])
            m[s, s] += d.diametral_inertia
        g[j + 1, j + 3] += d.polar_inertia
        g[j + 3, j + 1] -= d.polar_inertia
    for b in supports:
        j = DOF * int(np.argmin(abs(nodes - b.position)))
        uv, slopes = np.array([j, j + 2]), np.array([j + 1, j + 3])
        k[np.ix_(uv, uv)] += np.asarray(b.stiffness, dtype=float)
        c[np.ix_(uv, uv)] += np.asarray(b.damping, dtype=float)
        k[slopes, slopes] += np.asarray(b.moment_stiffness, dtype=float)
    held = [plane + q for plane in (0, 2) for q in ROOT_HELD[root]]
    free = np.array([i for i in range(n) if i not in held])
    sub = np.ix_(free, free)
    return FeRotor(nodes=nodes, mass=m[sub], damping=c[sub], gyroscopic=g[sub], stiffness=k[sub], free=free)


def eigenvalues(fe: FeRotor, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (Im > 0, ascending) [1/s] and displacement eigenvectors at spin ``speed`` [rad/s]."""
    n = fe.mass.shape[0]
    minv = np.linalg.inv(fe.mass)
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-minv @ fe.stiffness, -minv @ (fe.damping + speed * fe.gyroscopic)]])
    lam, vec = np.linalg.eig(a)
    keep = lam.imag > 1e-6
    lam, vec = lam[keep], vec[:n, keep]
    order = np.argsort(lam.imag)
    return lam[order], vec[:, order]


def orbit_major_axis(uv: np.ndarray) -> float:
    """Major semi-axis [m] of the ellipse Re((U, V) e^{i w t}) of complex amplitudes (U, V)."""
    u, v = uv
    forward, backward = 0.5 * abs(u + 1j * v), 0.5 * abs(u - 1j * v)  # w = u + iv = q+ e^{iwt} + q- e^{-iwt}
    return forward + backward


def of_rotor(rotor, elements: int = 120) -> FeRotor:
    """The FE model of a ``solvers.params.Rotor`` with its blades rigid: the blade row lumped into the bladed disk
    as N straight radial rods of uniform mass from r to R (mass N M_b, polar inertia N (M_b/L) (R^3 - r^3)/3,
    diametral inertia half of it for N >= 3 evenly spaced), written here, not taken from ``solvers.disk``; a rotor
    without a blade row has its disk alone."""
    b, d = rotor.blades, rotor.disk
    polar = 0.0 if b is None else b.count * b.mass / b.length * (b.tip_radius**3 - b.root_radius**3) / 3.0
    row_mass = 0.0 if b is None else b.count * b.mass
    z_disk = rotor.shaft.length if d.position is None else d.position
    disks = [Disk(z_disk, d.mass + row_mass, d.diametral_inertia + 0.5 * polar, d.polar_inertia + polar)]
    disks += [Disk(x.position, x.mass, x.diametral_inertia, x.polar_inertia, x.axial_offset) for x in rotor.disks]
    sections = [Section(s.start, s.end, s.outer_radius, s.inner_radius, s.density, s.youngs_modulus)
                for s in rotor.shaft.sections]
    supports = [Support(x.position, x.stiffness, x.damping, x.moment_stiffness) for x in rotor.bearings]
    return assemble(sections, disks, supports, rotor.root, elements)
