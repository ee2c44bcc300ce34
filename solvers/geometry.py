"""Deformed geometry of the rotor for display: shaft line, disk rim and blade lines (linear kinematics).

Displacements (shaft deflection, tilt, blade deflection) are multiplied by ``scale``; the rigid
geometry (radii, positions) is not."""

from __future__ import annotations

import numpy as np

from .bases import BladeBasis, ShaftBasis
from .blade_kinematics import blade_angle, blade_points
from .exact_blade import RodForms, rod_shape, rod_work
from .params import Rotor


class CachedBasis:
    """A shaft or blade basis whose values at a set of points are computed once: a replay evaluates the
    same points (the shaft's line, the disk, the blade's points) in every frame. Anything else is the
    basis's own."""

    def __init__(self, basis: ShaftBasis | BladeBasis):
        self.basis = basis
        self._values: dict[tuple, np.ndarray] = {}

    def evaluate(self, x: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """The basis's ``evaluate(x, derivative)``, computed on the first call for these points."""
        points = np.asarray(x, dtype=float)
        key = (derivative, points.shape, points.tobytes())
        if key not in self._values:
            self._values[key] = self.basis.evaluate(x, derivative)
        return self._values[key]

    def __getattr__(self, name: str):
        return getattr(self.basis, name)


def shaft_line(basis: ShaftBasis, shaft_coords: np.ndarray, z: np.ndarray, scale: float = 1.0) -> np.ndarray:
    """(len(z), 3) points (u, v, z) [m] of the shaft axis for interleaved coordinates (U_0, V_0, ...)."""
    w = basis.evaluate(z, 0)  # (nb, nz)
    u = shaft_coords[0::2] @ w
    v = shaft_coords[1::2] @ w
    return np.column_stack([scale * u, scale * v, z])


def disk_state(basis: ShaftBasis, shaft_coords: np.ndarray, z: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The bladed disk's centre (u, v)(z_d) [m] and slopes (u', v')(z_d) [rad], at z_d = ``z`` [m] (None: l)."""
    z = basis.length if z is None else z
    w = basis.evaluate(z, 0)[:, 0]
    w1 = basis.evaluate(z, 1)[:, 0]
    return np.array([shaft_coords[0::2] @ w, shaft_coords[1::2] @ w]), \
        np.array([shaft_coords[0::2] @ w1, shaft_coords[1::2] @ w1])


def disk_rim(rotor: Rotor, centre: np.ndarray, slope: np.ndarray, points: int = 49, scale: float = 1.0) -> np.ndarray:
    """(points, 3) rim of the disk of radius r, tilted by the shaft slope."""
    t = np.linspace(0.0, 2.0 * np.pi, points)
    r = rotor.disk.outer_radius
    x, y = r * np.cos(t), r * np.sin(t)
    axial = -scale * (slope[0] * x + slope[1] * y)
    return np.column_stack([scale * centre[0] + x, scale * centre[1] + y, rotor.disk_position + axial])


def blade_lines(rotor: Rotor, basis: BladeBasis, centre: np.ndarray, slope: np.ndarray, blade_coords: np.ndarray,
                theta: float, points: int = 12, scale: float = 1.0) -> np.ndarray:
    """(N, points, 3) lines [m] of every blade j at angle theta_j (``blade_kinematics.blade_angle``) for the
    rotor angle theta [rad], the disk centre [m] and slopes [rad], and the blade coordinates (N, n):
    P = c + rho e_r - rho s_r e_z + eta n_j (``blade_kinematics.blade_points``)."""
    b = rotor.blades
    s = np.linspace(0.0, b.length, points)
    eta = blade_coords @ basis.evaluate(s, 0)  # (N, points)
    theta_j = blade_angle(theta, np.arange(b.count), b.count)
    return blade_points(centre, slope, b.root_radius + s, eta, theta_j, b.stagger, rotor.disk_position, scale)


def exact_blade_lines(rotor: Rotor, forms: RodForms, centre: np.ndarray, slope: np.ndarray,
                      blade_coords: np.ndarray, theta: float, scale: float = 1.0) -> np.ndarray:
    """(N, Q + 1, 3) lines [m] of the exact blades (``exact_blade``): the root and the blade's Gauss
    points, P = c + R(omega) (X e_r + Y n_j) with the tilt omega = (-v', u', 0) to first order, for the
    blade coordinates (N, n_a + n_e); the disk's displacements (c, tilt) times ``scale``, the blades'
    shapes as they are (they are large)."""
    b = rotor.blades
    work = rod_work(forms.nodes.size)
    zeros = np.zeros(forms.size)
    cb, sb = np.cos(b.stagger), np.sin(b.stagger)
    out = []
    for j, th in enumerate(blade_angle(theta, np.arange(b.count), b.count)):
        rod_shape(0, np.ascontiguousarray(blade_coords[j], dtype=float), zeros, forms, work)
        x = np.concatenate([[forms.root_radius], work.position[0, 0]])
        y = np.concatenate([[0.0], work.position[0, 1]])
        er = np.array([np.cos(th), np.sin(th), 0.0])
        nj = np.array([-cb * np.sin(th), cb * np.cos(th), -sb])
        rho = x[:, None] * er + y[:, None] * nj
        omega = scale * np.array([-slope[1], slope[0], 0.0])
        p = rho + np.cross(omega, rho)
        p[:, :2] += scale * centre
        p[:, 2] += rotor.disk_position
        out.append(p)
    return np.array(out)
