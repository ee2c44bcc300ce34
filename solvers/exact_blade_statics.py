"""The exact blade on a root that only spins: its equilibria (centrifugal, under a tip load, the
elastica by the tip rotation), its linearisation about them, natural frequencies and critical tip loads.

All from ``exact_blade.rod_equations`` (M q'' = f): an equilibrium is f(q, 0) = 0, the tangent
stiffness K = -df/dq and the gyroscopic-plus-damping matrix -df/dq' by central differences. Tip loads
are dead loads of fixed direction in the blade frame: a compressive load P pushes the tip along -e_r."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.optimize import brentq

from .exact_blade import RodForms, rod_equations, rod_shape, rod_work, tip_place

#: relative step of the central differences
STEP = 1e-7


@dataclass(frozen=True)
class RodState:
    """One blade's configuration q (n_a + n_e,) and what it gives: the tip (X, Y) [m] in the blade
    plane (X from the shaft axis), the tip rotation psi(L) [rad] and the tip's shortening r + L - X(L)
    [m]."""

    q: np.ndarray
    tip_x: float
    tip_y: float
    tip_rotation: float
    shortening: float


def equations(forms: RodForms, q: np.ndarray, qd: np.ndarray, speed: float = 0.0, accel: float = 0.0,
              tip: tuple[float, float] = (0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """(M, f) of M q'' = f at (q, q'), spin ``speed`` [rad/s], spin rate ``accel`` [rad/s^2], tip force
    ``tip`` (along e_r, n_j) [N]."""
    n = forms.size
    mass, force = np.zeros((n, n)), np.zeros(n)
    rod_equations(np.asarray(q, float), np.asarray(qd, float), (float(speed), float(accel)),
                  (float(tip[0]), float(tip[1])), forms, rod_work(forms.nodes.size), mass, force)
    return mass, force


def static_force(forms: RodForms, q: np.ndarray, speed: float = 0.0, tip: tuple[float, float] = (0.0, 0.0)):
    """f(q, 0): the static generalized force [N m] (zero at an equilibrium)."""
    return equations(forms, q, np.zeros(forms.size), speed, 0.0, tip)[1]


def rod_state(forms: RodForms, q: np.ndarray) -> RodState:
    """The tip's place of the configuration q."""
    work = rod_work(forms.nodes.size)
    rod_shape(0, np.asarray(q, float), np.zeros(forms.size), forms, work)
    x, y, _, _ = tip_place(0, forms, work)
    psi_tip = float(forms.tip_angle @ np.asarray(q, float)[:forms.angle_count])
    return RodState(q=np.asarray(q, float).copy(), tip_x=float(x), tip_y=float(y), tip_rotation=psi_tip,
                    shortening=float(forms.root_radius + forms.length - x))


def jacobian(fun, x: np.ndarray) -> np.ndarray:
    """d fun / dx by central differences with steps STEP max(1, |x_i|)."""
    x = np.asarray(x, float)
    cols = []
    for i in range(x.size):
        h = STEP * max(1.0, abs(x[i]))
        xp, xm = x.copy(), x.copy()
        xp[i] += h
        xm[i] -= h
        cols.append((fun(xp) - fun(xm)) / (2 * h))
    return np.array(cols).T


def newton(fun, x0: np.ndarray, tol: float = 1e-11, iterations: int = 60) -> np.ndarray:
    """A root of fun by Newton's method with the central-difference Jacobian and a halving line search
    on |fun|; raises RuntimeError when it does not converge to |dx| <= tol max(1, |x|)."""
    x = np.asarray(x0, float).copy()
    r = fun(x)
    for _ in range(iterations):
        dx = np.linalg.solve(jacobian(fun, x), -r)
        step = 1.0
        while step > 1e-4:
            trial = fun(x + step * dx)
            if np.linalg.norm(trial) < np.linalg.norm(r) or step * np.abs(dx).max() < tol:
                break
            step *= 0.5
        x = x + step * dx
        r = fun(x)
        if step * np.abs(dx).max() <= tol * max(1.0, np.abs(x).max()):
            return x
    raise RuntimeError(f"Newton did not converge (|f| = {np.linalg.norm(r):.3g})")


def equilibrium(forms: RodForms, speed: float = 0.0, tip: tuple[float, float] = (0.0, 0.0),
                start: np.ndarray | None = None) -> RodState:
    """The equilibrium f(q, 0) = 0 nearest ``start`` (default: undeformed) at the spin ``speed`` [rad/s]
    under the dead tip force ``tip`` [N]."""
    q0 = np.zeros(forms.size) if start is None else start
    return rod_state(forms, newton(lambda q: static_force(forms, q, speed, tip), q0))


def elastica(forms: RodForms, tip_rotation: float, speed: float = 0.0) -> tuple[float, RodState]:
    """The buckled blade under a compressive dead tip load P (along -e_r) whose tip has turned by
    ``tip_rotation`` [rad]: solved for (q, P) with psi(L) prescribed.

    Returns:
        (P [N], the state)."""
    na, row = forms.angle_count, forms.tip_angle
    p_euler = np.pi**2 * forms.bending_rigidity / (4.0 * forms.length**2)
    x0 = np.zeros(forms.size + 1)
    x0[0] = tip_rotation / row[0]
    x0[-1] = 1.0 + tip_rotation**2 / 8.0

    def residual(x):
        f = static_force(forms, x[:-1], speed, (-x[-1] * p_euler, 0.0))
        return np.append(f / p_euler, row @ x[:na] - tip_rotation)

    x = newton(residual, x0)
    return float(x[-1] * p_euler), rod_state(forms, x[:-1])


def tangent_matrices(forms: RodForms, state: RodState, speed: float = 0.0,
                     tip: tuple[float, float] = (0.0, 0.0)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(M, D, K) of the linearisation M x'' + D x' + K x = 0 about the equilibrium ``state``: M(q), the
    gyroscopic-plus-damping D = -df/dq' and the tangent stiffness K = -df/dq."""
    q = state.q
    mass = equations(forms, q, np.zeros(forms.size), speed, 0.0, tip)[0]
    stiff = -jacobian(lambda x: static_force(forms, x, speed, tip), q)
    damp = -jacobian(lambda v: equations(forms, q, v, speed, 0.0, tip)[1], np.zeros(forms.size))
    return mass, damp, 0.5 * (stiff + stiff.T)


def natural_frequencies(forms: RodForms, speed: float = 0.0, tip: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """The blade's natural frequencies [rad/s], ascending, about its equilibrium at the spin ``speed``
    under the tip force ``tip``: the imaginary parts of the linearisation's eigenvalues (Coriolis
    included)."""
    state = equilibrium(forms, speed, tip)
    mass, damp, stiff = tangent_matrices(forms, state, speed, tip)
    n = forms.size
    minv = np.linalg.inv(mass)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ stiff, -minv @ damp]])
    lam = np.linalg.eigvals(a)
    return np.sort(np.abs(lam.imag[lam.imag > 0]))


def lowest_stiffness(forms: RodForms, load: float, speed: float, k: int) -> float:
    """The k-th smallest eigenvalue (0-based) of (K, M) about the straight blade under the compressive
    tip load ``load`` [N] at the spin ``speed`` [rad/s]."""
    tip = (-load, 0.0)
    state = equilibrium(forms, speed, tip)
    mass, _, stiff = tangent_matrices(forms, state, speed, tip)
    return float(sla.eigh(stiff, mass, eigvals_only=True)[k])


def critical_tip_loads(forms: RodForms, speed: float, estimates: np.ndarray) -> np.ndarray:
    """The compressive tip loads [N] at which the straight blade's k-th stiffness eigenvalue vanishes
    (buckling), each bracketed around its estimate (e.g. the modal blade's, ``blades.critical_tip_loads``)
    by [0.8, 1.25] x and found by Brent's method."""
    out = []
    for k, guess in enumerate(estimates):
        out.append(brentq(lambda p, k=k: lowest_stiffness(forms, p, speed, k), 0.8 * guess, 1.25 * guess,
                          xtol=1e-10 * guess, rtol=1e-12))
    return np.array(out)
