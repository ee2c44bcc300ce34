"""Blade-disk coupling from the kinematics of one blade at angle theta_j (Eqs. 4-12, 33-36 re-derived).

A point of blade j at radius rho = r + s is (shared/MODEL.md)

    P = c + R_tilt R_theta [ (rho - w(s)) e_r + eta n_j ],   w = 1/2 int_0^s eta'^2,
    n_j = cos(beta) e_t - sin(beta) e_z,

with c = (u(l), v(l)) the disk centre and R_tilt the small rotation of the disk by the shaft slopes
phi = (-v'(l), u'(l), 0). To second order in the small quantities, with c_r = c.e_r, c_t = c.e_t,
s_r = (u', v').e_r, s_t = (u', v').e_t (all at z = l, e_r = e_r(theta_j)):

    T_j = int rhoA [ 1/2 |c_t|^2 + cos(b) (eta_t c_t,t - Omega eta c_r,t) + 1/2 eta_t^2
                     + 1/2 rho^2 (s_r,t)^2 + rho sin(b) eta_t s_r,t ] ds          (first-order velocities)
          + Omega^2 int rhoA rho (e_r . P2) - dOmega/dt int rhoA rho (e_t . P2)    (second-order positions)
          + int rhoA [Omega^2 rho c_r - dOmega/dt rho (c_t + cos(b) eta)] ds          (linear terms)

where s_r,t = d/dt s_r = (u'_t, v'_t).e_r + Omega s_t, and e_r . P2 = -w - 1/2 rho s_r^2 - sin(b) eta s_r.
The last group are the rigid-blade unbalance (zero over a full set of blades) and the load of an
angular acceleration. Written as L = 1/2 q_t' M q_t + q_t' N q + 1/2 q' P q - V + q' g, Lagrange gives

    M q_tt + (dM/dt + N - N' + C_d) q_t + (dN/dt + K - P) q = g.

Every theta-dependent block is built by one function for blade j, and summed over j.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .blade_kinematics import blade_angle
from .blades import BladeForms

#: complex-step size for exact theta-derivatives of the trigonometric coefficients
_H = 1e-30


@dataclass(frozen=True)
class DiskOperators:
    """(2, n_s) operators of the shaft coordinates: disk centre c = (u, v)(l) [m] and slopes (u', v')(l)."""

    centre: np.ndarray
    slope: np.ndarray


@dataclass(frozen=True)
class BladeLagrangian:
    """Blocks of blade j's Lagrangian per power of Omega, over (shaft coords f, blade coords X_j).

    mass_* [kg]: M; gyro_*: N per rad/s; spin_*: P per (rad/s)^2; unbalance: Omega^2 g [kg m];
    accel_*: g per rad/s^2."""

    mass_ff: np.ndarray
    mass_xf: np.ndarray
    gyro_ff: np.ndarray
    gyro_fx: np.ndarray
    gyro_xf: np.ndarray
    spin_ff: np.ndarray
    spin_xf: np.ndarray
    unbalance_f: np.ndarray
    accel_f: np.ndarray


def blade_lagrangian(ops: DiskOperators, forms: BladeForms, theta: complex) -> BladeLagrangian:
    """The theta-dependent blocks of one blade's Lagrangian at angle theta [rad] (complex allowed,
    for complex-step derivatives). See the module docstring for the terms."""
    er = np.array([np.cos(theta), np.sin(theta)])
    et = np.array([-np.sin(theta), np.cos(theta)])
    rc, tc = er @ ops.centre, et @ ops.centre
    rp, tp = er @ ops.slope, et @ ops.slope
    cb, sb = np.cos(forms.stagger), np.sin(forms.stagger)
    y1, yr = forms.first_moment, forms.radius_moment
    j0, j1, j2 = forms.total_mass, forms.radius_first, forms.radius_second
    return BladeLagrangian(
        mass_ff=j0 * ops.centre.T @ ops.centre + j2 * np.outer(rp, rp),
        mass_xf=cb * np.outer(y1, tc) + sb * np.outer(yr, rp),
        gyro_ff=j2 * np.outer(rp, tp),
        gyro_fx=-cb * np.outer(rc, y1),
        gyro_xf=sb * np.outer(yr, tp),
        spin_ff=j2 * (np.outer(tp, tp) - np.outer(rp, rp)),
        spin_xf=-sb * np.outer(yr, rp),
        unbalance_f=j1 * rc,
        accel_f=-j1 * tc,
    )


def blade_lagrangian_rate(ops: DiskOperators, forms: BladeForms, theta: float) -> BladeLagrangian:
    """d/dtheta of every block, exactly, by the complex step."""
    b = blade_lagrangian(ops, forms, theta + 1j * _H)
    return BladeLagrangian(**{k: np.imag(v) / _H for k, v in b.__dict__.items()})


def real_part(b: BladeLagrangian) -> BladeLagrangian:
    return BladeLagrangian(**{k: np.real(v) for k, v in b.__dict__.items()})


@dataclass(frozen=True)
class BladeIndex:
    """Where the coordinates live: shaft coords 0..n_s-1, blade j's n coords after them."""

    shaft: int
    per_blade: int
    count: int

    @property
    def size(self) -> int:
        return self.shaft + self.per_blade * self.count

    def blade(self, j: int) -> slice:
        """Slice of blade j (0-based) in the coordinate vector."""
        start = self.shaft + j * self.per_blade
        return slice(start, start + self.per_blade)


@dataclass(frozen=True)
class PeriodicBlades:
    """Fixed-frame contributions of all blades to the EOM at one rotor angle, split by powers of Omega:

    M; gyroscopic (per rad/s) N1 - N1' (skew) and mass_rate dM/dtheta (symmetric), so that
    C = Omega (N1 - N1' + dM/dtheta); spin_stiffness (per (rad/s)^2) -P2 (symmetric) and
    gyro_rate dN1/dtheta, so that K = Omega^2 (dN1/dtheta - P2); accel_stiffness (per rad/s^2) N1
    (the dOmega/dt part of dN/dt); spin_load (per (rad/s)^2) and accel_load (per rad/s^2) the
    generalized forces. The *_rate terms exist only because the blade angles move: freezing the
    angles drops them."""

    mass: np.ndarray
    gyroscopic: np.ndarray
    mass_rate: np.ndarray
    spin_stiffness: np.ndarray
    gyro_rate: np.ndarray
    accel_stiffness: np.ndarray
    spin_load: np.ndarray
    accel_load: np.ndarray


def blade_angles(count: int, theta: float) -> np.ndarray:
    """theta_j = theta + 2 pi j / N for j = 1..N (the paper's numbering; blade N sits at theta), as
    ``blade_kinematics.blade_angle`` of every blade."""
    return blade_angle(theta, np.arange(count), count)


def periodic_blade_terms(ops: DiskOperators, forms: BladeForms, index: BladeIndex, theta: float,
                         present: np.ndarray | None = None) -> PeriodicBlades:
    """Sum of every blade's Lagrangian blocks at rotor angle theta [rad], turned into EOM terms.

    ``present`` (bool per blade) drops lost blades."""
    n, ns = index.size, index.shaft
    m = np.zeros((n, n))
    dm = np.zeros((n, n))
    c = np.zeros((n, n))
    ks = np.zeros((n, n))
    kr = np.zeros((n, n))
    ka = np.zeros((n, n))
    gs = np.zeros(n)
    ga = np.zeros(n)
    f = slice(0, ns)
    for j, th in enumerate(blade_angles(index.count, theta)):
        if present is not None and not present[j]:
            continue
        x = index.blade(j)
        b = real_part(blade_lagrangian(ops, forms, th))
        db = blade_lagrangian_rate(ops, forms, th)
        # mass M and dM/dtheta
        for mat, blk in ((m, b), (dm, db)):
            mat[f, f] += blk.mass_ff
            mat[x, f] += blk.mass_xf
            mat[f, x] += blk.mass_xf.T
        m[x, x] += forms.mass
        # N1 (per Omega) as a full matrix over (f, X_j) and its theta-derivative
        n1 = np.zeros((n, n))
        dn1 = np.zeros((n, n))
        for mat, blk in ((n1, b), (dn1, db)):
            mat[f, f] += blk.gyro_ff
            mat[f, x] += blk.gyro_fx
            mat[x, f] += blk.gyro_xf
        c += n1 - n1.T
        ka += n1
        # P2 (per Omega^2), symmetric
        p2 = np.zeros((n, n))
        p2[f, f] += b.spin_ff
        p2[x, f] += b.spin_xf
        p2[f, x] += b.spin_xf.T
        p2[x, x] -= forms.centrifugal
        ks -= p2
        kr += dn1
        gs[f] += b.unbalance_f
        ga[f] += b.accel_f
        ga[x] += -np.cos(forms.stagger) * forms.radius_moment
    return PeriodicBlades(mass=m, gyroscopic=c, mass_rate=dm, spin_stiffness=ks, gyro_rate=kr,
                          accel_stiffness=ka, spin_load=gs, accel_load=ga)
