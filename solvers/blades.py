"""One flexible blade as a rotating cantilever beam-column (Section 2, Eqs. 1-2, 13).

Energy forms of a blade of span L from root radius r, deflecting by eta(s) = sum X_n Y_n(s):
  strain  1/2 int EI eta''^2 ds
  centrifugal tension  1/2 Omega^2 int tau(s) eta'^2 ds,  tau(s) = int_s^L (rho A)(r + x) dx
  axial tip force F_a (tension +)  1/2 F_a int eta'^2 ds  (compressive F_a < 0 softens; buckling)
  spin softening of the in-plane part  -1/2 Omega^2 cos^2(beta) int rho A eta^2 ds  (off in the paper)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .bases import BladeBasis
from .params import Blades


@dataclass(frozen=True)
class BladeForms:
    """Integrals of one blade over its basis (units in brackets).

    mass  int rhoA Y Y^T [kg]; first_moment  int rhoA Y [kg]; radius_moment  int rhoA (r+s) Y [kg m];
    bending  EI int Y''Y''^T [N/m]; geometric  int Y'Y'^T [1/m] (per N of tip force);
    centrifugal  int tau Y'Y'^T [kg] (per (rad/s)^2); damping  2 zeta_b C_c int Y''Y''^T [N s/m];
    tip  Y(L) [-]; total_mass [kg], radius_first int rhoA (r+s) [kg m], radius_second int rhoA (r+s)^2
    [kg m^2]; stagger beta [rad]."""

    mass: np.ndarray
    first_moment: np.ndarray
    radius_moment: np.ndarray
    bending: np.ndarray
    geometric: np.ndarray
    centrifugal: np.ndarray
    damping: np.ndarray
    tip: np.ndarray
    total_mass: float
    radius_first: float
    radius_second: float
    stagger: float

    @property
    def size(self) -> int:
        return self.mass.shape[0]


def centrifugal_tension_per_speed2(blades: Blades, s: np.ndarray) -> np.ndarray:
    """tau(s) = (rho A)_b [r (L - s) + (L^2 - s^2)/2] [kg]: tension T(s) = Omega^2 tau(s) (Eq. 1)."""
    r, ell = blades.root_radius, blades.length
    return blades.mass_per_length * (r * (ell - s) + 0.5 * (ell**2 - s**2))


def frequency_scale(blades: Blades) -> float:
    """omega per unit frequency parameter xi = omega L^2 sqrt(rhoA / EI): sqrt(EI / rhoA)_b / L^2 [rad/s]."""
    return np.sqrt(blades.bending_stiffness / blades.mass_per_length) / blades.length**2


def euler_tip_loads(blades: Blades, count: int) -> np.ndarray:
    """Compressive tip loads [N] at which a clamped-free column of the blade's EI buckles, at rest:
    (2k - 1)^2 pi^2 EI / (4 L^2), k = 1..count."""
    return np.array([((2 * k - 1) * np.pi / (2 * blades.length)) ** 2 * blades.bending_stiffness
                     for k in range(1, count + 1)])


def southwell_coefficient(rest: float, spinning: float, speed: float) -> float:
    """phi of Southwell's omega^2 = omega_0^2 + phi Omega^2 [-] from a frequency at rest and one at the spin
    Omega = ``speed`` (all [rad/s])."""
    return (spinning**2 - rest**2) / speed**2


def implied_bending_ratio(xi: float, frequency_hz: float, length: float) -> float:
    """(EI / rhoA) [m^4/s^2] that a frequency parameter xi and a frequency [Hz] of a beam of ``length`` [m]
    imply: omega = xi sqrt(EI / rhoA) / L^2."""
    return (2 * np.pi * frequency_hz / xi * length**2) ** 2


def implied_bending_stiffness(first_load: float, length: float) -> float:
    """EI [N m^2] that a first Euler load [N] of a clamped-free column of ``length`` [m] implies:
    P_1 = pi^2 EI / (4 L^2)."""
    return first_load * (2 * length / np.pi) ** 2


def no_blade_forms() -> BladeForms:
    """The forms of a rotor without a blade row: no coordinates, no mass."""
    return BladeForms(mass=np.zeros((0, 0)), first_moment=np.zeros(0), radius_moment=np.zeros(0),
                      bending=np.zeros((0, 0)), geometric=np.zeros((0, 0)), centrifugal=np.zeros((0, 0)),
                      damping=np.zeros((0, 0)), tip=np.zeros(0), total_mass=0.0, radius_first=0.0, radius_second=0.0,
                      stagger=0.0)


def critical_damping(blades: Blades) -> float:
    """C_c = L^2/pi^2 sqrt(EI rho A)_b [kg m^3/s] (Eq. 2)."""
    return blades.length**2 / np.pi**2 * np.sqrt(blades.bending_stiffness * blades.mass_per_length)


def blade_forms(blades: Blades, basis: BladeBasis) -> BladeForms:
    """All integrals of one blade over its basis by Gauss quadrature on [0, L] (Section 2, Eqs. 1-2, 13).

    Args:
        blades: the blades (SI).
        basis: the blade basis Y_1..Y_n.

    Returns:
        The ``BladeForms`` (mass, strain, centrifugal and geometric stiffness, damping, the coupling
        moments)."""
    q = basis.quadrature()
    s = q.nodes
    y, y1, y2 = (basis.evaluate(s, d) for d in range(3))
    rho_a = blades.mass_per_length
    radius = blades.root_radius + s
    curv = q.integrate(y2, y2)
    ones = np.ones((1, s.size))
    return BladeForms(
        mass=rho_a * q.integrate(y, y),
        first_moment=rho_a * q.integrate(y, ones)[:, 0],
        radius_moment=rho_a * q.integrate(y, ones, radius)[:, 0],
        bending=blades.bending_stiffness * curv,
        geometric=q.integrate(y1, y1),
        centrifugal=q.integrate(y1, y1, centrifugal_tension_per_speed2(blades, s)),
        damping=2.0 * blades.damping_ratio * critical_damping(blades) * curv,
        tip=basis.evaluate(blades.length, 0)[:, 0],
        total_mass=rho_a * blades.length,
        radius_first=float(rho_a * q.integrate(ones, ones, radius)[0, 0]),
        radius_second=float(rho_a * q.integrate(ones, ones, radius**2)[0, 0]),
        stagger=blades.stagger,
    )


def clamped_blade_stiffness(forms: BladeForms, speed: float, tip_force: float = 0.0,
                            spin_softening: bool = False) -> np.ndarray:
    """K = EI int Y''Y'' + Omega^2 int tau Y'Y' + F_a int Y'Y' [- Omega^2 cos^2 beta M] [N/m]."""
    k = forms.bending + speed**2 * forms.centrifugal + tip_force * forms.geometric
    if spin_softening:
        k = k - speed**2 * np.cos(forms.stagger) ** 2 * forms.mass
    return k


def clamped_blade_frequencies(forms: BladeForms, speed: float, tip_force: float = 0.0,
                              spin_softening: bool = False) -> np.ndarray:
    """Natural frequencies of one blade clamped at a root that only spins (Table 4).

    Args:
        forms: the blade's forms (``blade_forms``).
        speed: the spin Omega [rad/s].
        tip_force: an axial tip force F_a [N], tension positive.
        spin_softening: keep the in-plane spin softening.

    Returns:
        (n,) frequencies [rad/s], ascending."""
    w2 = sla.eigh(clamped_blade_stiffness(forms, speed, tip_force, spin_softening), forms.mass, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0.0, None))


def critical_tip_loads(forms: BladeForms, speed: float, spin_softening: bool = False) -> np.ndarray:
    """Compressive tip loads at which the blade's stiffness becomes singular (buckling, Table 4):
    (EI int Y''Y'' + Omega^2 int tau Y'Y') x = P int Y'Y' x.

    Args:
        forms: the blade's forms.
        speed: the spin Omega [rad/s].
        spin_softening: keep the in-plane spin softening.

    Returns:
        (n,) loads P [N], ascending (none for rigid blades)."""
    if forms.size == 0:
        return np.zeros(0)
    k0 = clamped_blade_stiffness(forms, speed, 0.0, spin_softening)
    return np.sort(sla.eigh(k0, forms.geometric, eigvals_only=True))


def first_critical_tip_load(forms: BladeForms, speed: float, spin_softening: bool = False) -> float:
    """The lowest of ``critical_tip_loads`` [N]; inf for rigid blades (no functions: they never buckle)."""
    loads = critical_tip_loads(forms, speed, spin_softening)
    return float(loads[0]) if loads.size else float("inf")


def critical_tip_loads_tipload_basis(blades: Blades, count: int, speed: float, spin_softening: bool = False,
                                     iterations: int = 50) -> np.ndarray:
    """Critical loads with the F_a-dependent basis of Eq. (13): for each mode k the fixed point
    P_k = k-th eigenvalue with the basis built at F_a = -P_k."""
    out = []
    start = critical_tip_loads(blade_forms(blades, BladeBasis("geometric", blades.length, count)), speed,
                               spin_softening)
    for k in range(count):
        p = start[k]
        for _ in range(iterations):
            basis = BladeBasis("tip_load", blades.length, count, blades.bending_stiffness, -p)
            new = critical_tip_loads(blade_forms(blades, basis), speed, spin_softening)[k]
            if abs(new - p) <= 1e-12 * p:
                p = new
                break
            p = new
        out.append(p)
    return np.array(out)
