"""The shaft reduced to its low modes (a Ritz basis over a finer one), for a rotor whose fine basis has stiff
modes that no result needs (the spline basis's short spans between a step and a bearing: modes up to
190 kHz on ``overhung_fan``, which set the transient's explicit step and the rounding of its eigenvalues).

The Ritz vectors are the undamped modes of the shaft-disk-bearing model at rest, blades lumped rigidly,
one plane (the two planes' mean stiffness), below a cut-off frequency, and the static shapes of unit loads
at the bearings and at the bladed disk (a force and a moment: the loads the contact and the bearings put
there), made mass-orthonormal and ordered by frequency. Any such set is a Galerkin basis like the others:
every form is assembled from it by the same quadrature (``ReducedBasis.evaluate``).

The blade likewise (``reduced_blade_basis``): its modes below a cut-off, clamped at a root spinning at the
operating speed, and the static shapes of a tip force and of the disk's inertial loads."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .bases import BladeBasis, Quadrature, ShaftBasis
from .blades import BladeForms, blade_forms, clamped_blade_stiffness
from .params import Blades, Rotor


@dataclass(frozen=True, eq=False)
class RitzFunctions:
    """Functions sum_k T_kj F_k of a finer basis ``parent`` (``transform`` T: parent.size x r), on its length
    and by its quadrature."""

    parent: ShaftBasis | BladeBasis
    transform: np.ndarray

    kind = "reduced"

    @property
    def length(self) -> float:
        return self.parent.length

    @property
    def size(self) -> int:
        return self.transform.shape[1]

    def evaluate(self, x: np.ndarray | float, derivative: int = 0) -> np.ndarray:
        """Array (size, len(x)) of the ``derivative``-th derivative of every function at x [m]."""
        return self.transform.T @ self.parent.evaluate(x, derivative)


@dataclass(frozen=True, eq=False)
class ReducedBasis(RitzFunctions):
    """Functions W~_j = sum_k T_kj W_k of a finer shaft basis ``parent`` (``transform`` T: parent.size x r)."""

    parent: ShaftBasis

    @property
    def labels(self) -> list[str]:
        """'r1'..'rN', ascending in frequency."""
        return [f"r{j}" for j in range(1, self.size + 1)]

    def quadrature(self, points: int | None = None, breaks: tuple[float, ...] | None = None) -> Quadrature:
        return self.parent.quadrature(points, breaks)


def one_plane(rotor: Rotor, basis: ShaftBasis) -> tuple[np.ndarray, np.ndarray]:
    """(M, K) of one plane of the shaft-disk-bearing model at rest with the blades lumped rigidly [kg, N/m]: the
    x plane's mass and the mean of the x and y planes' symmetric stiffness."""
    from .system import assemble_shaft_disk

    model = assemble_shaft_disk(rotor, basis, rigid_blades=True)
    k = 0.5 * (model.stiffness[::2, ::2] + model.stiffness[1::2, 1::2])
    return model.mass[::2, ::2], 0.5 * (k + k.T)


def static_loads(rotor: Rotor, basis: ShaftBasis) -> np.ndarray:
    """(size, loads): the generalized forces of a unit force at each bearing and of a unit force and a unit
    moment at the bladed disk."""
    z = rotor.disk_position
    cols = [basis.evaluate(b.position, 0)[:, 0] for b in rotor.bearings]
    cols += [basis.evaluate(z, 0)[:, 0], basis.evaluate(z, 1)[:, 0]]
    return np.array(cols).T


def reduced_shaft_basis(rotor: Rotor, basis: ShaftBasis, cutoff_hz: float) -> ReducedBasis:
    """The Ritz basis of ``basis`` for ``rotor``: its modes below ``cutoff_hz`` [Hz] and the static shapes of
    ``static_loads``, mass-orthonormal (shapes already in the span dropped), ordered by frequency."""
    m, k = one_plane(rotor, basis)
    return ReducedBasis(parent=basis, transform=ritz_vectors(m, k, cutoff_hz, static_loads(rotor, basis)))


def ritz_vectors(m: np.ndarray, k: np.ndarray, cutoff_hz: float, loads: np.ndarray) -> np.ndarray:
    """(size, r): the undamped modes of (M [kg], K [N/m]) below ``cutoff_hz`` [Hz] and the static shapes
    K^-1 of the generalized ``loads`` (size, loads), mass-orthonormal (shapes already in the span dropped),
    ordered by frequency."""
    w2, phi = sla.eigh(k, m)
    kept = phi[:, np.sqrt(np.clip(w2, 0.0, None)) < 2.0 * np.pi * cutoff_hz]
    shapes = np.linalg.solve(k, loads)
    v = np.hstack([kept, shapes])
    norms = np.sqrt(np.einsum("ij,ij->j", v, m @ v))
    v = v[:, norms > 0.0] / norms[norms > 0.0]  # each of unit modal mass (a load on a held station moves nothing),
    gram_w, gram_v = sla.eigh(v.T @ m @ v)      # so that the drop below measures dependence, not size (~1e-8 m)
    keep = gram_w > 1e-12 * gram_w.max()
    q = v @ gram_v[:, keep] / np.sqrt(gram_w[keep])
    _, rot = sla.eigh(q.T @ k @ q)
    return q @ rot


@dataclass(frozen=True, eq=False)
class ReducedBladeBasis(RitzFunctions):
    """Functions Y~_j = sum_k T_kj Y_k of a finer blade basis ``parent`` (``transform`` T: parent.size x r),
    of s [m] from the root."""

    parent: BladeBasis

    @property
    def count(self) -> int:
        return self.size

    def quadrature(self, points: int | None = None) -> Quadrature:
        return self.parent.quadrature(points)


def blade_static_loads(forms: BladeForms) -> np.ndarray:
    """(size, 3): the generalized forces on a blade of a unit force at its tip, Y(L) (the contact), and of
    the disk's accelerations, int rhoA Y (the centre's, along the blade's normal) and int rhoA (r + s) Y
    (the tilt's) [-, kg, kg m]."""
    return np.array([forms.tip, forms.first_moment, forms.radius_moment]).T


def reduced_blade_basis(blades: Blades, basis: BladeBasis, cutoff_hz: float, speed: float,
                        spin_softening: bool) -> ReducedBladeBasis:
    """The Ritz basis of ``basis`` for one blade clamped at a root spinning at ``speed`` [rad/s] (its
    centrifugal stiffening, and the in-plane softening when ``spin_softening``): its modes below
    ``cutoff_hz`` [Hz] and the static shapes of ``blade_static_loads`` (``ritz_vectors``). The blade's
    stiff high modes go, the tip's static flexibility and the disk's inertial loads stay: the transient's
    peaks converge with fewer coordinates than with the functions themselves (docs/paper-notes.md)."""
    forms = blade_forms(blades, basis)
    k = clamped_blade_stiffness(forms, speed, 0.0, spin_softening)
    return ReducedBladeBasis(parent=basis, transform=ritz_vectors(forms.mass, 0.5 * (k + k.T), cutoff_hz,
                                                                  blade_static_loads(forms)))
