"""Blade-loss run-down transient of the bladed rotor with tip rub (Eq. 46, Sections 3-4, 7.2).

The equations are those of ``coupling`` with the blade angles theta_j(t) = theta(t) + 2 pi j / N exact,
written per blade in closed form (so the hot loop never assembles a matrix per blade). For blade j,
with c = S_c f, phi = S_phi f (disk centre and slopes), p_r = e_r . phi, p_t = e_t . phi,
c_b = cos(beta), s_b = sin(beta), y1 = int rhoA Y, yr = int rhoA (r+s) Y:

  blade:  m X'' + c_b y1 (e_t . c'') + s_b yr (e_r . phi'') + 2 Omega s_b yr (e_t . phi')
          + C_b X' + (K_b + Omega^2 K_cf [- Omega^2 c_b^2 m] - F_j G) X + dOmega s_b yr p_t
          = -dOmega c_b yr - mu F_j c_b Y(L)
  shaft:  sum over blades of the same Lagrangian's shaft rows (see ``_blade_loads``), plus the shaft,
          disk and bearing terms, the unbalance and the contact forces -F_j e_r - mu F_j e_t at the tip.

F_j >= 0 is the radial contact force on tip j (rigid case by penalty, filler lining), entering the
blade's geometric stiffness as the compressive tip load F_a = -F_j (pulse buckling). The mass
matrix is time-varying; its solve is reduced to the shaft coordinates by a Schur complement built
from 2x2 sums over the blades. The integrator is an explicit fixed-step Runge-Kutta given by its
Butcher tableau (RK4, or Butcher's sixth-order method as in the paper), compiled with numba.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from .contact import filler_force, friction_coefficient, penalty_force, plough_torque
from .params import SPEED_PROFILES
from .system import BladedRotor

# --------------------------------------------------------------------------------------------
# Butcher tableaux: solvers are data
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Tableau:
    """Explicit Runge-Kutta method: c, A (lower triangular), b, and its order."""

    name: str
    order: int
    c: np.ndarray
    a: np.ndarray
    b: np.ndarray


RK4 = Tableau("rk4", 4, np.array([0.0, 0.5, 0.5, 1.0]),
              np.array([[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1.0, 0]], dtype=float),
              np.array([1, 2, 2, 1], dtype=float) / 6.0)

#: Butcher's 7-stage sixth-order method (J.C. Butcher, J. Austral. Math. Soc. 4, 1964).
RK6 = Tableau("rk6", 6, np.array([0.0, 1 / 3, 2 / 3, 1 / 3, 0.5, 0.5, 1.0]),
              np.array([[0, 0, 0, 0, 0, 0, 0],
                        [1 / 3, 0, 0, 0, 0, 0, 0],
                        [0, 2 / 3, 0, 0, 0, 0, 0],
                        [1 / 12, 1 / 3, -1 / 12, 0, 0, 0, 0],
                        [-1 / 16, 9 / 8, -3 / 16, -3 / 8, 0, 0, 0],
                        [0, 9 / 8, -3 / 8, -3 / 4, 1 / 2, 0, 0],
                        [9 / 44, -9 / 11, 63 / 44, 18 / 11, 0, -16 / 11, 0]], dtype=float),
              np.array([11 / 120, 0, 27 / 40, 27 / 40, -4 / 15, -4 / 15, 11 / 120]))

TABLEAUX = {"rk4": RK4, "rk6": RK6}

# --------------------------------------------------------------------------------------------
# Inputs
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SpeedProfile:
    """Spin speed law. ``constant``; ``constant_deceleration`` at ``deceleration`` [rad/s^2] (> 0
    slows down, < 0 accelerates); ``exponential``: dOmega/dt = -Omega / ``time_constant`` [s];
    ``table``: piecewise-linear Omega(t) through (``table_time`` [s], ``table_speed`` [rad/s]);
    ``torque_balance``: J dOmega/dt = drive - gas_coefficient Omega^2 - friction and ploughing
    torques (Eq. 25), J = ``polar_inertia`` [kg m^2], gas_coefficient [N m s^2]; with
    ``spin_reaction`` the unbalances' reaction on the spin, - sum_k m_k e_t . (c'' + offset phi''),
    joins the torques (not in the paper; the blades' and the disk tilt's own reactions, quadratic in
    the lateral motion, are left out)."""

    kind: str = "constant"
    deceleration: float = 0.0
    time_constant: float = 1.0
    table_time: tuple[float, ...] = (0.0, 1.0)
    table_speed: tuple[float, ...] = (0.0, 0.0)
    polar_inertia: float = 1.0
    gas_coefficient: float = 0.0
    drive_torque: float = 0.0
    min_speed: float = 0.0
    spin_reaction: bool = False

    def code(self) -> int:
        return SPEED_PROFILES.index(self.kind)


@dataclass(frozen=True)
class RubCase:
    """Case and lining: clearance [m] from the tip radius to the rigid case; penalty stiffness
    [N/m^e] with exponent e (1 linear, 1.5 Hertz) and damping [N s/m] of the case; filler per-blade
    stiffness [N/m] from ``filler_gap`` [m] (negative: interference, every tip in contact: the 360 deg
    rub); shear strength tau [Pa], density rho_c [kg/m^3] and blade chord c [m] for skating/cutting
    and ploughing; friction coefficients and regularisation velocities [m/s]; ``wear_bins``
    circumferential cells of the lining wear."""

    clearance: float
    penalty_stiffness: float = 1.0e9
    penalty_damping: float = 0.0
    penalty_exponent: float = 1.0
    filler_stiffness: float = 0.0
    filler_gap: float = 0.0
    shear_strength: float = 5.0e6
    filler_density: float = 500.0
    chord: float = 0.35
    mu_static: float = 0.1
    mu_dynamic: float = 0.01
    friction_velocity: float = 0.1
    stribeck_velocity: float = 1.0
    wear_bins: int = 360


@dataclass(frozen=True)
class BladeLoss:
    """At ``time`` [s] an unbalance ``moment`` m_r [kg m] appears at ``angle`` [rad] in the rotor frame
    (its fixed-frame angle is theta(t) + angle, so theta(t_loss) + angle at the loss instant), applied
    ``axial_offset`` [m] from the disk centre. With ``remove_blade`` >= 0 that blade (0-based) loses its
    mass and stiffness instead, and its rigid-blade unbalance appears by itself."""

    time: float = 0.0
    moment: float = 0.0
    angle: float = 0.0
    remove_blade: int = -1
    axial_offset: float = 0.0


@dataclass(frozen=True)
class RunOptions:
    """duration [s], step [s], method ('rk4'|'rk6'), record every ``decimate`` steps, a run whose
    disk-centre radius exceeds ``divergence_limit`` [m] stops as diverged; bearings fail when their
    load exceeds capacity if ``bearing_failure``; ``chunks`` kernel calls (progress granularity)."""

    duration: float
    step: float
    method: str = "rk4"
    decimate: int = 10
    divergence_limit: float = 1.0
    bearing_failure: bool = True
    chunks: int = 50


# parameter vector layout of the kernel
(P_CB, P_SB, P_J0, P_J1, P_J2, P_SOFT, P_R, P_CLR, P_KPEN, P_CPEN, P_KF, P_GAPF, P_TAU, P_RHOC, P_CHORD,
 P_MUS, P_MUD, P_VEPS, P_VS, P_PROF, P_DECEL, P_TAU_EXP, P_JP, P_KGAS, P_TDRIVE, P_WMIN, P_TLOSS, P_MR,
 P_PHI, P_OFFSET, P_MR0, P_PHI0, P_T0, P_NBINS, P_DIVERGE, P_FAILURE, P_REMOVE, P_REACT, P_EXP) = range(39)
NPARAM = 39


@dataclass
class TransientModel:
    """Everything the compiled kernel needs, as arrays (built once by ``build``)."""

    ns: int
    nb: int
    count: int
    sc: np.ndarray
    sp: np.ndarray
    m0: np.ndarray
    c0: np.ndarray
    g0: np.ndarray
    k0: np.ndarray
    ki: np.ndarray
    kt: np.ndarray
    stations: np.ndarray
    bear_k: np.ndarray
    bear_c: np.ndarray
    capacity: np.ndarray
    mb: np.ndarray
    mb_inv: np.ndarray
    y1: np.ndarray
    yr: np.ndarray
    kb: np.ndarray
    kcf: np.ndarray
    geo: np.ndarray
    cbl: np.ndarray
    ytip: np.ndarray
    a2: np.ndarray
    table_t: np.ndarray
    table_w: np.ndarray
    params: np.ndarray
    names: tuple[str, ...] = ()
    bearing_names: tuple[str, ...] = ()

    @property
    def size(self) -> int:
        return self.ns + self.count * self.nb


def build(br: BladedRotor, rotor, case: RubCase, speed: SpeedProfile, loss: BladeLoss,
          residual_unbalance: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> TransientModel:
    """Arrays of the kernel from the bladed rotor (fixed frame) and the rub, speed and loss settings.
    ``residual_unbalance`` = (moment [kg m], phase [rad], axial offset [m]) acts throughout."""
    base = br.base
    f = br.forms
    ns = br.index.shaft
    stations = np.array([br.base.station(b.position)[:, :ns] for b in rotor.bearings]).reshape(-1, 2, ns)
    p = np.zeros(NPARAM)
    p[P_CB], p[P_SB] = np.cos(f.stagger), np.sin(f.stagger)
    p[P_J0], p[P_J1], p[P_J2] = f.total_mass, f.radius_first, f.radius_second
    p[P_SOFT] = 1.0 if br.spin_softening else 0.0
    p[P_R] = rotor.blades.tip_radius
    p[P_CLR], p[P_KPEN], p[P_CPEN] = case.clearance, case.penalty_stiffness, case.penalty_damping
    p[P_EXP] = case.penalty_exponent
    p[P_KF], p[P_GAPF], p[P_TAU], p[P_RHOC], p[P_CHORD] = (case.filler_stiffness, case.filler_gap,
                                                           case.shear_strength, case.filler_density, case.chord)
    p[P_MUS], p[P_MUD], p[P_VEPS], p[P_VS] = (case.mu_static, case.mu_dynamic, case.friction_velocity,
                                              case.stribeck_velocity)
    p[P_PROF], p[P_DECEL], p[P_TAU_EXP] = speed.code(), speed.deceleration, speed.time_constant
    p[P_JP], p[P_KGAS], p[P_TDRIVE], p[P_WMIN] = (speed.polar_inertia, speed.gas_coefficient, speed.drive_torque,
                                                  speed.min_speed)
    p[P_TLOSS], p[P_MR], p[P_PHI], p[P_OFFSET] = loss.time, loss.moment, loss.angle, loss.axial_offset
    p[P_REMOVE] = loss.remove_blade
    p[P_REACT] = 1.0 if speed.spin_reaction else 0.0
    p[P_MR0], p[P_PHI0] = residual_unbalance[0], residual_unbalance[1]
    p[P_T0] = base.torque
    p[P_NBINS] = case.wear_bins
    minv = np.linalg.inv(f.mass)
    a2 = np.array([[f.first_moment @ minv @ f.first_moment, f.first_moment @ minv @ f.radius_moment],
                   [f.radius_moment @ minv @ f.first_moment, f.radius_moment @ minv @ f.radius_moment]])
    return TransientModel(
        ns=ns, nb=br.index.per_blade, count=br.index.count,
        sc=br.ops.centre.copy(), sp=br.ops.slope.copy(),
        m0=base.mass.copy(), c0=(base.parts["internal_damping"]).copy(), g0=base.gyroscopic.copy(),
        k0=(base.stiffness - base.parts["bearing_stiffness"]).copy(), ki=base.circulatory.copy(),
        kt=base.torque_stiffness.copy(), stations=stations,
        bear_k=np.array([b.stiffness for b in rotor.bearings]).reshape(-1, 2, 2),
        bear_c=np.array([b.damping for b in rotor.bearings]).reshape(-1, 2, 2),
        capacity=np.array([b.capacity for b in rotor.bearings], dtype=float),
        mb=f.mass.copy(), mb_inv=minv, y1=f.first_moment.copy(), yr=f.radius_moment.copy(),
        kb=f.bending.copy(), kcf=f.centrifugal.copy(), geo=f.geometric.copy(), cbl=f.damping.copy(),
        ytip=f.tip.copy(), a2=a2, table_t=np.asarray(speed.table_time, dtype=float),
        table_w=np.asarray(speed.table_speed, dtype=float), params=p, names=br.names,
        bearing_names=tuple(b.name for b in rotor.bearings),
    )


# --------------------------------------------------------------------------------------------
# The compiled right-hand side
# --------------------------------------------------------------------------------------------


@njit(cache=True)
def _speed_rate(t, w, prof, p, table_t, table_w, torque_rub):
    """dOmega/dt [rad/s^2] of the speed profile (torque_rub: friction + ploughing torque [N m])."""
    if prof == 0:
        return 0.0
    if prof == 1:
        if w <= p[P_WMIN] and p[P_DECEL] > 0.0:
            return 0.0
        return -p[P_DECEL]
    if prof == 2:
        return -w / p[P_TAU_EXP] if w > p[P_WMIN] else 0.0
    if prof == 3:
        n = table_t.shape[0]
        if t <= table_t[0] or t >= table_t[n - 1]:
            return 0.0
        for i in range(n - 1):
            if table_t[i] <= t < table_t[i + 1]:
                return (table_w[i + 1] - table_w[i]) / (table_t[i + 1] - table_t[i])
        return 0.0
    rate = (p[P_TDRIVE] - p[P_KGAS] * w * abs(w) - torque_rub) / p[P_JP]
    if w <= p[P_WMIN] and rate < 0.0:
        return 0.0
    return rate


@njit(cache=True)
def _mv(a, x, out, scale, accumulate):
    """out (+)= scale * a @ x without temporaries."""
    for r in range(a.shape[0]):
        acc = 0.0
        for k in range(a.shape[1]):
            acc += a[r, k] * x[k]
        if accumulate:
            out[r] += scale * acc
        else:
            out[r] = scale * acc


@njit(cache=True)
def _cholesky_solve(a, b, work):
    """Solve a x = b for symmetric positive definite a (overwrites work with the factor); returns x in b."""
    n = a.shape[0]
    for i in range(n):
        for j in range(i + 1):
            acc = a[i, j]
            for k in range(j):
                acc -= work[i, k] * work[j, k]
            if i == j:
                work[i, i] = np.sqrt(acc)
            else:
                work[i, j] = acc / work[j, j]
    for i in range(n):
        acc = b[i]
        for k in range(i):
            acc -= work[i, k] * b[k]
        b[i] = acc / work[i, i]
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for k in range(i + 1, n):
            acc -= work[k, i] * b[k]
        b[i] = acc / work[i, i]


@njit(cache=True)
def _contacts(t, y, m, p, present, wear, diag):
    """Contact, filler, friction and ploughing per blade at (t, y): fills ``diag`` (see ``_rhs``) and
    returns the total rub torque [N m] (friction + ploughing)."""
    ns, nb, count, sc, sp = m[0], m[1], m[2], m[3], m[4]
    geo, ytip = m[21], m[23]
    n = ns + count * nb
    theta = y[2 * n]
    w = y[2 * n + 1]
    cb = p[P_CB]
    R = p[P_R]
    nbins = int(p[P_NBINS])
    two_pi = 2.0 * np.pi
    c0x = c0y = cdx = cdy = phx = phy = pdx = pdy = 0.0
    for k in range(ns):
        qk = y[k]
        qdk = y[n + k]
        c0x += sc[0, k] * qk
        c0y += sc[1, k] * qk
        cdx += sc[0, k] * qdk
        cdy += sc[1, k] * qdk
        phx += sp[0, k] * qk
        phy += sp[1, k] * qk
        pdx += sp[0, k] * qdk
        pdy += sp[1, k] * qdk

    # -- contact forces first (the torque balance needs them) --
    torque_rub = 0.0
    for j in range(count):
        base = ns + j * nb
        tip = 0.0
        for a in range(nb):
            tip += ytip[a] * y[base + a]
        diag[j, 3] = tip
        for col in (0, 1, 2, 4, 5):
            diag[j, col] = 0.0
        if not present[j]:
            continue
        th = theta + two_pi * (j + 1) / count
        er0, er1 = np.cos(th), np.sin(th)
        xgx = 0.0
        gxd = 0.0
        tipd = 0.0
        for a in range(nb):
            ga = 0.0
            for b in range(nb):
                ga += geo[a, b] * y[base + b]
            xgx += y[base + a] * ga
            gxd += ga * y[n + base + a]
            tipd += ytip[a] * y[n + base + a]
        reach = er0 * c0x + er1 * c0y - 0.5 * xgx
        rate = er0 * cdx + er1 * cdy + w * (-er1 * c0x + er0 * c0y) - gxd
        f_case = penalty_force(reach - p[P_CLR], rate, p[P_KPEN], p[P_CPEN], p[P_EXP])
        cell = int((th % two_pi) / two_pi * nbins) % nbins
        f_fill, cutting = filler_force(reach - p[P_GAPF] - wear[cell], p[P_KF], p[P_TAU], p[P_CHORD])
        force = f_case + f_fill
        vrel = w * R + (-er1 * cdx + er0 * cdy) + cb * tipd
        mu = friction_coefficient(vrel, p[P_MUS], p[P_MUD], p[P_VEPS], p[P_VS])
        diag[j, 0] = force
        diag[j, 1] = f_fill
        diag[j, 2] = 1.0 if cutting else 0.0
        diag[j, 4] = mu * force * R
        if cutting:
            diag[j, 5] = plough_torque(f_fill, w, R, np.arccos(cb), p[P_RHOC], p[P_TAU])
        torque_rub += diag[j, 4] + diag[j, 5]
    return torque_rub


@njit(cache=True)
def _unbalance(t, theta, p, kk):
    """(m_r [kg m], fixed-frame angle [rad]) of unbalance kk: 0 the residual one (always), 1 the lost
    blade's (m_r = 0 before the loss)."""
    if kk == 0:
        return p[P_MR0], theta + p[P_PHI0]
    return (p[P_MR] if t >= p[P_TLOSS] else 0.0), theta + p[P_PHI]


@njit(cache=True)
def _disk_acceleration(out, sc, sp, n, ns):
    """(c''_x, c''_y, phi''_x, phi''_y) of the disk from the shaft accelerations out[n:n+ns]."""
    cx = cy = px = py = 0.0
    for k in range(ns):
        a = out[n + k]
        cx += sc[0, k] * a
        cy += sc[1, k] * a
        px += sp[0, k] * a
        py += sp[1, k] * a
    return cx, cy, px, py


@njit(cache=True)
def _lateral(t, y, out, m, p, present, alive, diag, wdot):
    """dy/dt of the lateral (shaft and blade) coordinates for a given spin acceleration wdot [rad/s^2],
    with the contact forces already in ``diag``; out[2n] = Omega, out[2n+1] = wdot."""
    (ns, nb, count, sc, sp, m0, c0, g0, k0, ki, kt, stations, bear_k, bear_c, capacity, mb, mb_inv, y1, yr, kb,
     kcf, geo, cbl, ytip, a2, table_t, table_w, scsc, work) = m
    rs, meff, chol, kw, vx, rb, tmpb, spare = work
    n = ns + count * nb
    theta = y[2 * n]
    w = y[2 * n + 1]
    cb, sb = p[P_CB], p[P_SB]
    j1, j2 = p[P_J1], p[P_J2]
    R = p[P_R]
    two_pi = 2.0 * np.pi
    phx = phy = pdx = pdy = 0.0
    for k in range(ns):
        phx += sp[0, k] * y[k]
        phy += sp[1, k] * y[k]
        pdx += sp[0, k] * y[n + k]
        pdy += sp[1, k] * y[n + k]

    # -- shaft right-hand side without the blades --
    qs = y[:ns]
    qsd = y[n:n + ns]
    _mv(c0, qsd, rs, -1.0, False)
    _mv(g0, qsd, rs, -w, True)
    _mv(k0, qs, rs, -1.0, True)
    _mv(ki, qs, rs, -w, True)
    _mv(kt, qs, rs, -p[P_T0], True)
    for i in range(stations.shape[0]):
        if alive[i]:
            u = v = ud = vd = 0.0
            for k in range(ns):
                u += stations[i, 0, k] * qs[k]
                v += stations[i, 1, k] * qs[k]
                ud += stations[i, 0, k] * qsd[k]
                vd += stations[i, 1, k] * qsd[k]
            fx = bear_k[i, 0, 0] * u + bear_k[i, 0, 1] * v + bear_c[i, 0, 0] * ud + bear_c[i, 0, 1] * vd
            fy = bear_k[i, 1, 0] * u + bear_k[i, 1, 1] * v + bear_c[i, 1, 0] * ud + bear_c[i, 1, 1] * vd
            for k in range(ns):
                rs[k] -= stations[i, 0, k] * fx + stations[i, 1, k] * fy
    # unbalances: residual (always) and the lost blade's (after the loss), F = m_r (W^2 e_u - dW e_t)
    fux = fuy = 0.0
    for kk in range(2):
        mr, ang = _unbalance(t, theta, p, kk)
        fux += mr * (w * w * np.cos(ang) + wdot * np.sin(ang))
        fuy += mr * (w * w * np.sin(ang) - wdot * np.cos(ang))
    # blade loads collected as coefficients of S_c^T (ac) and S_phi^T (apc); 2x2 sums for the mass
    acx, acy = fux, fuy
    apx, apy = p[P_OFFSET] * fux, p[P_OFFSET] * fuy
    err00 = err01 = err11 = ett00 = ett01 = ett11 = etr00 = etr01 = etr10 = etr11 = 0.0
    j0_sum = 0.0
    for a in range(nb):
        for b in range(nb):
            kw[a, b] = kb[a, b] + w * w * kcf[a, b]
            if p[P_SOFT] > 0.0:
                kw[a, b] -= w * w * cb * cb * mb[a, b]
    for j in range(count):
        if not present[j]:
            continue
        base = ns + j * nb
        j0_sum += p[P_J0]
        th = theta + two_pi * (j + 1) / count
        er0, er1 = np.cos(th), np.sin(th)
        et0, et1 = -er1, er0
        pt = et0 * phx + et1 * phy
        pdt = et0 * pdx + et1 * pdy
        y1x = yrx = y1xd = 0.0
        for a in range(nb):
            y1x += y1[a] * y[base + a]
            yrx += yr[a] * y[base + a]
            y1xd += y1[a] * y[n + base + a]
        force = diag[j, 0]
        mu_f = diag[j, 4] / R
        for a in range(nb):
            acc = 0.0
            for b in range(nb):
                acc += (kw[a, b] - force * geo[a, b]) * y[base + b] + cbl[a, b] * y[n + base + b]
            rb[j, a] = (-acc - 2.0 * w * sb * pdt * yr[a] - wdot * sb * pt * yr[a] - wdot * cb * yr[a]
                        - mu_f * cb * ytip[a])
        coef_rc = 2.0 * w * cb * y1xd + wdot * cb * y1x + w * w * j1 - force
        coef_tc = w * w * cb * y1x - wdot * j1 - mu_f
        coef_rp = -2.0 * w * j2 * pdt - w * w * sb * yrx - wdot * j2 * pt
        # Schur correction of the right-hand side: - c_b t_c (y1 m^-1 rb) - s_b r_p (yr m^-1 rb)
        my1 = myr = 0.0
        for a in range(nb):
            acc = 0.0
            for b in range(nb):
                acc += mb_inv[a, b] * rb[j, b]
            tmpb[a] = acc
            my1 += y1[a] * acc
            myr += yr[a] * acc
        coef_tc -= cb * my1
        coef_rp -= sb * myr
        acx += coef_rc * er0 + coef_tc * et0
        acy += coef_rc * er1 + coef_tc * et1
        apx += coef_rp * er0
        apy += coef_rp * er1
        err00 += er0 * er0
        err01 += er0 * er1
        err11 += er1 * er1
        ett00 += et0 * et0
        ett01 += et0 * et1
        ett11 += et1 * et1
        etr00 += et0 * er0
        etr01 += et0 * er1
        etr10 += et1 * er0
        etr11 += et1 * er1
    for k in range(ns):
        rs[k] += sc[0, k] * acx + sc[1, k] * acy + sp[0, k] * apx + sp[1, k] * apy
    # Schur complement of the blade blocks: the shaft's effective mass
    a11, a12, a22 = a2[0, 0], a2[0, 1], a2[1, 1]
    alpha = j2 - sb * sb * a22
    beta_ = cb * cb * a11
    gam = cb * sb * a12
    for r in range(ns):
        pr0, pr1 = sp[0, r], sp[1, r]
        cr0, cr1 = sc[0, r], sc[1, r]
        for k in range(r + 1):
            pk0, pk1 = sp[0, k], sp[1, k]
            ck0, ck1 = sc[0, k], sc[1, k]
            prr = pr0 * (err00 * pk0 + err01 * pk1) + pr1 * (err01 * pk0 + err11 * pk1)
            ctt = cr0 * (ett00 * ck0 + ett01 * ck1) + cr1 * (ett01 * ck0 + ett11 * ck1)
            ctp = cr0 * (etr00 * pk0 + etr01 * pk1) + cr1 * (etr10 * pk0 + etr11 * pk1)
            ptc = pr0 * (etr00 * ck0 + etr10 * ck1) + pr1 * (etr01 * ck0 + etr11 * ck1)
            val = m0[r, k] + j0_sum * scsc[r, k] + alpha * prr - beta_ * ctt - gam * (ctp + ptc)
            meff[r, k] = val
            meff[k, r] = val
    for k in range(ns):
        out[n + k] = rs[k]
    _cholesky_solve(meff, out[n:n + ns], chol)
    cddx, cddy, pddx, pddy = _disk_acceleration(out, sc, sp, n, ns)
    for k in range(n):
        out[k] = y[n + k]
    for j in range(count):
        base = n + ns + j * nb
        if not present[j]:
            for a in range(nb):
                out[base + a] = 0.0
            continue
        th = theta + two_pi * (j + 1) / count
        er0, er1 = np.cos(th), np.sin(th)
        tcdd = -er1 * cddx + er0 * cddy
        rpdd = er0 * pddx + er1 * pddy
        for a in range(nb):
            vx[a] = rb[j, a] - cb * tcdd * y1[a] - sb * rpdd * yr[a]
        _mv(mb_inv, vx, out[base:base + nb], 1.0, False)
    out[2 * n] = w
    out[2 * n + 1] = wdot


@njit(cache=True)
def _unbalance_reaction(t, y, out, m, p):
    """sum_k m_k e_t(theta + phi_k) . (c'' + offset phi'') [N m]: the torque the unbalances' lateral
    acceleration exerts against the spin (the theta equation of the unbalance's kinetic energy
    m_k Omega e_t . (c' + offset phi')); c'', phi'' from ``out``."""
    ns, count, nb = m[0], m[2], m[1]
    sc, sp = m[3], m[4]
    n = ns + count * nb
    theta = y[2 * n]
    cx, cy, px, py = _disk_acceleration(out, sc, sp, n, ns)
    total = 0.0
    for kk in range(2):
        mr, ang = _unbalance(t, theta, p, kk)
        et0, et1 = -np.sin(ang), np.cos(ang)
        total += mr * (et0 * (cx + p[P_OFFSET] * px) + et1 * (cy + p[P_OFFSET] * py))
    return total


@njit(cache=True)
def _rhs(t, y, out, m, p, present, alive, wear, diag):
    """dy/dt for y = (f, X, f', X', theta, Omega); fills ``diag`` per blade: [0] contact force F_j,
    [1] filler part, [2] cutting flag, [3] tip deflection eta_j(L), [4] friction torque, [5] plough torque.
    With ``P_REACT`` in torque-balance mode the spin equation carries the unbalances' reaction,
    J Omega' = T - sum_k m_k e_t . (c'' + offset phi''), solved with the lateral equations at once
    (both are affine in Omega': two lateral solves)."""
    ns, nb, count = m[0], m[1], m[2]
    table_t, table_w = m[25], m[26]
    spare = m[28][7]
    n = ns + count * nb
    w = y[2 * n + 1]
    torque_rub = _contacts(t, y, m, p, present, wear, diag)
    prof = int(p[P_PROF])
    wdot = _speed_rate(t, w, prof, p, table_t, table_w, torque_rub)
    held = w <= p[P_WMIN] and wdot == 0.0
    if p[P_REACT] == 0.0 or prof != 4 or held:
        _lateral(t, y, out, m, p, present, alive, diag, wdot)
        return
    _lateral(t, y, spare, m, p, present, alive, diag, wdot)
    r0 = _unbalance_reaction(t, y, spare, m, p)
    _lateral(t, y, out, m, p, present, alive, diag, wdot + 1.0)
    slope = _unbalance_reaction(t, y, out, m, p) - r0
    jp = p[P_JP]
    wd = (jp * wdot - r0 + wdot * slope) / (jp + slope)
    if w <= p[P_WMIN] and wd < 0.0:
        wd = 0.0
    for k in range(2 * n):
        out[k] = spare[k] + (wd - wdot) * (out[k] - spare[k])
    out[2 * n] = w
    out[2 * n + 1] = wd


@njit(cache=True)
def _leave_cell(wear, cut_cell, cut_depth, j):
    """Blade j leaves the lining cell it was cutting: the cell keeps the deepest incursion."""
    c = cut_cell[j]
    if c >= 0 and cut_depth[j] > wear[c]:
        wear[c] = cut_depth[j]
    cut_cell[j] = -1


@njit(cache=True)
def _integrate(y, t0, nsteps, h, tab_a, tab_b, tab_c, m, p, present, alive, wear, decimate, rec_t, rec_y,
               rec_diag, rec_bear, rec_start, events, ev_start, diag, contact_state, cut_cell, cut_depth):
    """Advance ``nsteps`` fixed steps from (t0, y); records every ``decimate`` steps into rec_* from
    row rec_start; events rows (time, kind, index, value): kind 1 contact start, 2 contact end,
    3 bearing failure, 4 divergence. Returns (t, steps done, rows recorded, events, status).

    Wear of a cut lining: blade j cutting in lining cell ``cut_cell[j]`` keeps its deepest incursion
    there in ``cut_depth[j]`` and leaves it in ``wear`` when it moves on (or stops cutting), so that a
    tip cuts against the groove of the blades before it, not against its own last step."""
    ns, nb, count = m[0], m[1], m[2]
    stations, bear_k, bear_c = m[11], m[12], m[13]
    ny = y.shape[0]
    stages = tab_b.shape[0]
    k = np.zeros((stages, ny))
    tmp = np.zeros(ny)
    t = t0
    row = rec_start
    nev = ev_start
    status = 0
    n = ns + count * nb
    cap = p[P_NBINS]
    remove = int(p[P_REMOVE])
    for step in range(nsteps):
        if remove >= 0 and t >= p[P_TLOSS] and present[remove]:
            present[remove] = False
        for s in range(stages):
            tmp[:] = y
            for r in range(s):
                if tab_a[s, r] != 0.0:
                    tmp += h * tab_a[s, r] * k[r]
            _rhs(t + tab_c[s] * h, tmp, k[s], m, p, present, alive, wear, diag)
        for s in range(stages):
            if tab_b[s] != 0.0:
                y += h * tab_b[s] * k[s]
        t += h
        # post-step bookkeeping on the accepted state
        _rhs(t, y, tmp, m, p, present, alive, wear, diag)
        for j in range(count):
            incontact = diag[j, 0] > 0.0
            if incontact != (contact_state[j] > 0):
                if nev < events.shape[0]:
                    events[nev, 0] = t
                    events[nev, 1] = 1.0 if incontact else 2.0
                    events[nev, 2] = j
                    events[nev, 3] = diag[j, 0]
                    nev += 1
                contact_state[j] = 1 if incontact else 0
            if diag[j, 2] > 0.0:  # cutting: the lining keeps the incursion once the tip moves on
                th = y[2 * n] + 2.0 * np.pi * (j + 1) / count
                cell = int((th % (2.0 * np.pi)) / (2.0 * np.pi) * cap) % int(cap)
                x = y[ns + j * nb: ns + (j + 1) * nb]
                c = m[3] @ y[:ns]
                reach = np.cos(th) * c[0] + np.sin(th) * c[1] - 0.5 * (x @ (m[21] @ x))
                inc = reach - p[P_GAPF]
                if cell != cut_cell[j]:
                    _leave_cell(wear, cut_cell, cut_depth, j)
                    cut_cell[j] = cell
                    cut_depth[j] = inc
                elif inc > cut_depth[j]:
                    cut_depth[j] = inc
            elif cut_cell[j] >= 0:
                _leave_cell(wear, cut_cell, cut_depth, j)
        qs = y[:ns]
        qsd = y[n:n + ns]
        for i in range(stations.shape[0]):
            uv = stations[i] @ qs
            uvd = stations[i] @ qsd
            fb = bear_k[i] @ uv + bear_c[i] @ uvd
            load = np.sqrt(fb[0] ** 2 + fb[1] ** 2) if alive[i] else 0.0
            if (step + 1) % decimate == 0 and row < rec_bear.shape[0]:
                rec_bear[row, i] = load
            if alive[i] and p[P_FAILURE] > 0.0 and load > m[14][i]:
                alive[i] = False
                if nev < events.shape[0]:
                    events[nev, 0] = t
                    events[nev, 1] = 3.0
                    events[nev, 2] = i
                    events[nev, 3] = load
                    nev += 1
        if (step + 1) % decimate == 0 and row < rec_t.shape[0]:
            rec_t[row] = t
            rec_y[row] = y
            rec_diag[row] = diag
            row += 1
        c = m[3] @ y[:ns]
        radius = np.sqrt(c[0] ** 2 + c[1] ** 2)
        if not np.isfinite(radius) or not np.all(np.isfinite(y)) or radius > p[P_DIVERGE]:
            status = 1
            if nev < events.shape[0]:
                events[nev, 0] = t
                events[nev, 1] = 4.0
                events[nev, 2] = -1
                events[nev, 3] = radius
                nev += 1
            return t, step + 1, row, nev, status
    return t, nsteps, row, nev, status


# --------------------------------------------------------------------------------------------
# Python driver
# --------------------------------------------------------------------------------------------


EVENT_KINDS = {1: "contact_start", 2: "contact_end", 3: "bearing_failure", 4: "diverged"}


class TransientFailed(RuntimeError):
    """A run stopped by an exception (a signal, a failing callback): ``result`` holds the samples up
    to the last completed chunk, with status 'failed' and the cause as its reason."""

    def __init__(self, result: TransientResult):
        super().__init__(result.reason)
        self.result = result


@dataclass
class TransientResult:
    """Recorded samples (every ``decimate`` steps) and events of one run.

    time [s], state (rows, 2n + 2): (f, X, f', X', theta [rad], Omega [rad/s]); diag (rows, N, 6):
    per-blade contact force [N], filler part [N], cutting flag, tip deflection eta(L) [m], friction
    torque [N m], ploughing torque [N m]; bearing_load (rows, nb) [N]; events list of dicts;
    status 'ok' | 'diverged' | 'failed' (see TransientFailed); reason text; steps taken; final wear of
    the lining (bins) [m]."""

    time: np.ndarray
    state: np.ndarray
    diag: np.ndarray
    bearing_load: np.ndarray
    events: list[dict]
    status: str
    reason: str
    steps: int
    wear: np.ndarray
    bearings_alive: np.ndarray
    model: TransientModel = field(repr=False)

    def shaft(self) -> np.ndarray:
        return self.state[:, : self.model.ns]

    def disk_centre(self) -> np.ndarray:
        """(rows, 2) disk-centre displacement (u, v)(l) [m]."""
        return self.shaft() @ self.model.sc.T

    def bearing_displacement(self) -> np.ndarray:
        """(rows, bearings, 2) shaft displacement (u, v) at each bearing [m] (Fig. 8: v at bearing 3)."""
        return np.einsum("bik,tk->tbi", self.model.stations, self.shaft())

    def speed(self) -> np.ndarray:
        return self.state[:, -1]

    def angle(self) -> np.ndarray:
        return self.state[:, -2]


def bearing_loads(model: TransientModel, y: np.ndarray) -> np.ndarray:
    """|S_i (u, v) + D_i (u', v')| [N] of every bearing at state y (all bearings intact)."""
    n = model.size
    uv = model.stations @ y[: model.ns]
    uvd = model.stations @ y[n:n + model.ns]
    f = np.einsum("bij,bj->bi", model.bear_k, uv) + np.einsum("bij,bj->bi", model.bear_c, uvd)
    return np.hypot(f[:, 0], f[:, 1])


def _rhs_model(m: TransientModel) -> tuple:
    """The model as the kernel's tuple (order matters: see ``_rhs``), with its scratch arrays."""
    work = (np.zeros(m.ns), np.zeros((m.ns, m.ns)), np.zeros((m.ns, m.ns)), np.zeros((m.nb, m.nb)), np.zeros(m.nb),
            np.zeros((m.count, m.nb)), np.zeros(m.nb), np.zeros(2 * m.size + 2))
    return (m.ns, m.nb, m.count, m.sc, m.sp, m.m0, m.c0, m.g0, m.k0, m.ki, m.kt, m.stations, m.bear_k, m.bear_c,
            m.capacity, m.mb, m.mb_inv, m.y1, m.yr, m.kb, m.kcf, m.geo, m.cbl, m.ytip, m.a2, m.table_t, m.table_w,
            m.sc.T @ m.sc, work)


def rhs(model: TransientModel, t: float, y: np.ndarray, present: np.ndarray | None = None,
        alive: np.ndarray | None = None, wear: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """dy/dt and the per-blade diagnostics at (t, y) (for tests and baselines)."""
    present = np.ones(model.count, dtype=np.bool_) if present is None else present
    alive = np.ones(model.capacity.size, dtype=np.bool_) if alive is None else alive
    wear = np.zeros(int(model.params[P_NBINS])) if wear is None else wear
    out = np.zeros_like(y)
    diag = np.zeros((model.count, 6))
    _rhs(t, np.ascontiguousarray(y, dtype=float), out, _rhs_model(model), model.params, present, alive, wear, diag)
    return out, diag


def run(model: TransientModel, y0: np.ndarray, options: RunOptions,
        progress: Callable[[float, float], None] | None = None) -> TransientResult:
    """Integrate from y0 at t = 0 with fixed steps; stops early (status 'diverged') on NaN or runaway.

    The loss removes ``remove_blade`` (if set in the params) at t_loss: handled by the caller via
    ``present``; here all blades start present. ``progress(t, duration)`` is called between chunks."""
    tab = TABLEAUX[options.method]
    p = model.params.copy()
    p[P_DIVERGE] = options.divergence_limit
    p[P_FAILURE] = 1.0 if options.bearing_failure else 0.0
    nsteps = int(round(options.duration / options.step))
    rows = nsteps // options.decimate + 1
    ny = y0.size
    rec_t = np.zeros(rows)
    rec_y = np.zeros((rows, ny))
    rec_diag = np.zeros((rows, model.count, 6))
    rec_bear = np.zeros((rows, model.capacity.size))
    events = np.zeros((20000, 4))
    present = np.ones(model.count, dtype=np.bool_)
    alive = np.ones(model.capacity.size, dtype=np.bool_)
    wear = np.zeros(int(p[P_NBINS]))
    diag = np.zeros((model.count, 6))
    contact_state = np.zeros(model.count, dtype=np.int64)
    cut_cell = np.full(model.count, -1, dtype=np.int64)
    cut_depth = np.zeros(model.count)
    y = np.array(y0, dtype=float)
    # first row: the initial state
    out = np.zeros(ny)
    rm = _rhs_model(model)
    _rhs(0.0, y, out, rm, p, present, alive, wear, diag)
    rec_t[0], rec_y[0], rec_diag[0] = 0.0, y, diag
    rec_bear[0] = bearing_loads(model, y)
    row, nev, t, done, status = 1, 0, 0.0, 0, 0
    per_chunk = max(1, -(-nsteps // max(options.chunks, 1)))
    per_chunk = max(options.decimate, (per_chunk // options.decimate) * options.decimate)

    def result(state: str, reason: str) -> TransientResult:
        for j in range(model.count):  # the cells still being cut keep their groove
            _leave_cell(wear, cut_cell, cut_depth, j)
        ev = [{"time": float(e[0]), "kind": EVENT_KINDS[int(e[1])], "index": int(e[2]), "value": float(e[3])}
              for e in events[:nev]]
        return TransientResult(time=rec_t[:row], state=rec_y[:row], diag=rec_diag[:row],
                               bearing_load=rec_bear[:row], events=ev, status=state, reason=reason, steps=done,
                               wear=wear, bearings_alive=alive, model=model)

    try:
        while done < nsteps and status == 0:
            todo = min(per_chunk, nsteps - done)
            t, steps, row, nev, status = _integrate(y, t, todo, options.step, tab.a, tab.b, tab.c, rm, p, present,
                                                    alive, wear, options.decimate, rec_t, rec_y, rec_diag, rec_bear,
                                                    row, events, nev, diag, contact_state, cut_cell, cut_depth)
            done += steps
            if progress is not None:
                progress(t, options.duration)
    except Exception as err:  # e.g. SIGTERM raised in the progress callback: keep what was computed
        raise TransientFailed(result("failed", f"{type(err).__name__}: {err}")) from err
    reason = "" if status == 0 else f"disk-centre radius beyond {options.divergence_limit} m or non-finite state"
    return result("ok" if status == 0 else "diverged", reason)


def steady_unbalance_state(br: BladedRotor, speed: float, moment: float, phase: float = 0.0,
                           axial_offset: float = 0.0) -> np.ndarray:
    """Initial state y0 = (f, X, f', X', theta = 0, Omega): the exact steady response to a rotating
    unbalance m_r at constant speed (Eq. 47), solved in multi-blade coordinates where the bladed
    rotor is time-invariant (N >= 3 identical blades, isotropic rotor), then mapped to the blades."""
    from .modal import unbalance_response
    from .multiblade import transform

    n = br.index.size
    y0 = np.zeros(2 * n + 2)
    y0[-1] = speed
    if moment == 0.0 or speed == 0.0:
        return y0
    lm = br.linear_model("coleman", 0.0)
    p_hat = unbalance_response(lm, np.array([speed]), moment, phase, axial_offset)[0]
    t0 = transform(br.index.shaft, br.index.per_blade, br.index.count, 0.0, 0)
    t1 = transform(br.index.shaft, br.index.per_blade, br.index.count, 0.0, 1)
    p0, pd0 = p_hat.real, (1j * speed * p_hat).real
    y0[:n] = t0 @ p0
    y0[n:2 * n] = t0 @ pd0 + speed * (t1 @ p0)
    return y0
