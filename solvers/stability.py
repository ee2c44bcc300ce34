"""Stability of the linear rotor (Section 6, Eqs. 38-45): log-decrement maps with tracked modes,
stability boundaries by root finding, and parametric (Mathieu-Hill) instability by harmonic balance
(Hill's method) checked by Floquet theory."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as sla
from scipy.optimize import brentq, linear_sum_assignment

from . import modal, xy
from .floquet import multipliers, state_matrix_of
from .system import LinearModel

# --------------------------------------------------------------------------------------------
# Model variants: the terms a stability map varies
# --------------------------------------------------------------------------------------------


def with_full_rub(model: LinearModel, stiffness: float, friction: float, tip_preload: float = 0.0) -> LinearModel:
    """Add a 360 deg rub (Eqs. 20-21): an isotropic radial stiffness K_rub at the disk and the skew
    friction terms F_x = mu K_rub v, F_y = -mu K_rub u (Fig. 3), plus a compressive preload [N] on every
    blade tip (its geometric softening; ``tip_preload`` needs the bladed model's ``tip_geometric``)."""
    w = model.basis.evaluate(model.basis.length, 0)[:, 0]
    ns = 2 * model.basis.size
    add = np.zeros_like(model.stiffness)
    add[:ns, :ns] = stiffness * (xy.both_planes(np.outer(w, w)) - friction * xy.cross_planes(np.outer(w, w)))
    if tip_preload and model.tip_geometric is not None:
        add -= tip_preload * model.tip_geometric
    return replace(model, stiffness=model.stiffness + add)


# --------------------------------------------------------------------------------------------
# Log-decrement maps with mode tracking
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TrackedModes:
    """Branches followed along a speed sweep: eigenvalues (speeds, modes) [1/s], log decrement,
    frequency [Hz], whirl and shaft share, in a fixed branch order; per speed, the least log decrement
    of all modes (``min_all``), of the damped ones (``min_damped``, see ``least_damped``) and the
    number of neutral modes."""

    speeds: np.ndarray
    eigenvalues: np.ndarray
    log_decrement: np.ndarray
    frequency: np.ndarray
    whirl: np.ndarray
    shaft_share: np.ndarray
    min_all: np.ndarray
    min_damped: np.ndarray
    neutral: np.ndarray


def _shaft_shapes(model: LinearModel, ms: modal.ModeSet, idx: np.ndarray) -> np.ndarray:
    v = ms.shapes[:, idx]
    return v / np.maximum(np.linalg.norm(v, axis=0), 1e-300)


def track(model_at: Callable[[float], LinearModel], speeds: Sequence[float], count: int,
          min_shaft_share: float = 0.5) -> TrackedModes:
    """Follow the ``count`` lowest modes along ``speeds`` [rad/s] by matching eigenvectors between
    neighbouring speeds (Hungarian assignment on 1 - MAC, MAC = |phi_a^H phi_b|^2 with unit vectors),
    so that crossing branches keep their identity; ``min_all`` is the least log decrement of all modes."""
    speeds = np.asarray(speeds, dtype=float)
    out = {k: np.zeros((speeds.size, count), dtype=complex if k == "lam" else float)
           for k in ("lam", "delta", "freq", "whirl", "share")}
    min_all, min_damped, neutral = np.zeros(speeds.size), np.zeros(speeds.size), np.zeros(speeds.size, dtype=int)
    prev = None
    for i, w in enumerate(speeds):
        model = model_at(w)
        ms = modal.modes(model, w, min_shaft_share=min_shaft_share)
        pool = np.arange(min(len(ms.frequency), 3 * count))
        vec = _shaft_shapes(model, ms, pool)
        if prev is None:
            pick = pool[:count]
        else:
            mac = np.abs(prev.conj().T @ vec) ** 2
            rows, cols = linear_sum_assignment(1.0 - mac)
            pick = np.empty(count, dtype=int)
            pick[rows] = pool[cols]
        prev = _shaft_shapes(model, ms, pick)
        out["lam"][i] = ms.eigenvalues[pick]
        out["delta"][i] = ms.log_decrement[pick]
        out["freq"][i] = ms.frequency[pick]
        out["whirl"][i] = ms.whirl[pick]
        out["share"][i] = ms.shaft_share[pick]
        min_all[i] = ms.log_decrement.min()
        min_damped[i], neutral[i] = least_damped(ms.log_decrement)
    return TrackedModes(speeds=speeds, eigenvalues=out["lam"], log_decrement=out["delta"], frequency=out["freq"],
                        whirl=out["whirl"], shaft_share=out["share"], min_all=min_all, min_damped=min_damped,
                        neutral=neutral)


#: |log decrement| below which a mode counts as neutral: an undamped mode (e.g. a blade mode that no
#: damping reaches) computes to about 1e-11, and its sign is rounding noise
NEUTRAL_LOG_DECREMENT = 1e-8


def least_damped(log_decrement: np.ndarray) -> tuple[float, int]:
    """(least log decrement over the modes that are not neutral, number of neutral modes); 0 when
    every mode is neutral. Neutral modes are neither stable nor unstable, and left in the least
    decrement they would hide the damped modes' margin (and give boundaries at rounding noise)."""
    d = np.asarray(log_decrement)
    damped = np.abs(d) > NEUTRAL_LOG_DECREMENT
    return (float(d[damped].min()) if damped.any() else 0.0), int((~damped).sum())


def min_log_decrement(model: LinearModel, speed: float, count: int | None = None, damped_only: bool = False) -> float:
    """Smallest log decrement delta = -2 pi Re/|Im| over the (lowest ``count``) oscillatory modes (Eq. 44);
    ``damped_only``: over the modes that are not neutral (``least_damped``)."""
    ms = modal.modes(model, speed)
    d = ms.log_decrement if count is None else ms.log_decrement[:count]
    return least_damped(d)[0] if damped_only else float(d.min())


def boundaries(fun: Callable[[float], float], grid: Sequence[float], values: Sequence[float] | None = None,
               xtol: float = 1e-10, zero: float = 1e-9) -> list[tuple[float, str]]:
    """Where ``fun`` (e.g. the minimum log decrement) goes from stable or neutral (>= -``zero``) to
    unstable (< -``zero``) or back between grid points, located by Brent's method on fun + zero;
    each with 'destabilising' or 'stabilising' as the variable grows. The small ``zero`` keeps the
    round-off of neutral (undamped) modes from counting as instability."""
    grid = np.asarray(grid, dtype=float)
    vals = np.array([fun(x) for x in grid]) if values is None else np.asarray(values, dtype=float)
    out = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
        if np.isfinite(fa) and np.isfinite(fb) and (fa >= -zero) != (fb >= -zero):
            ga, gb = fun(a) + zero, fun(b) + zero
            if ga * gb >= 0:  # the grid values came from another measure (e.g. tracked branches)
                continue
            root = brentq(lambda x: fun(x) + zero, a, b, xtol=xtol * max(abs(a), abs(b), 1.0), rtol=1e-12)
            out.append((root, "destabilising" if ga > 0 else "stabilising"))
    return out


# --------------------------------------------------------------------------------------------
# Parametric instability: M x'' + C x' + (K - B cos(nu t)) x = 0   (Eqs. 39-41, 45)
# --------------------------------------------------------------------------------------------


def hill_exponents(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray, pump: np.ndarray, nu: float,
                   harmonics: int = 8) -> np.ndarray:
    """Characteristic exponents lambda by harmonic balance (Hill's method, the form of Eq. 40):
    x = e^{lambda t} sum_{k=-H..H} c_k e^{i k nu t / 2}. Each k gives
    [M (lambda + i k nu/2)^2 + C (lambda + i k nu/2) + K] c_k - (B/2)(c_{k-2} + c_{k+2}) = 0,
    a quadratic eigenproblem in lambda; the exponents in the strip |Im lambda| <= nu/2 are returned
    (each Floquet exponent once, modulo i nu, when H nu/2 exceeds the highest frequency: see
    ``harmonics_needed``)."""
    n = mass.shape[0]
    ks = np.arange(-harmonics, harmonics + 1)
    nk = ks.size
    big_m = np.kron(np.eye(nk), mass).astype(complex)
    big_c = np.zeros((nk * n, nk * n), dtype=complex)
    big_k = np.zeros((nk * n, nk * n), dtype=complex)
    for a, k in enumerate(ks):
        s = 1j * k * nu / 2.0
        blk = slice(a * n, (a + 1) * n)
        big_c[blk, blk] = damping + 2.0 * s * mass
        big_k[blk, blk] = stiffness + s * damping + s**2 * mass
        for b in (a - 2, a + 2):
            if 0 <= b < nk:
                big_k[blk, b * n:(b + 1) * n] -= 0.5 * pump
    size = nk * n
    a_mat = np.zeros((2 * size, 2 * size), dtype=complex)
    a_mat[:size, size:] = np.eye(size)
    a_mat[size:, :size] = -np.linalg.solve(big_m, big_k)
    a_mat[size:, size:] = -np.linalg.solve(big_m, big_c)
    lam = sla.eigvals(a_mat)
    return lam[np.abs(lam.imag) <= nu / 2.0 + 1e-9 * max(nu, 1.0)]


def harmonics_needed(mass: np.ndarray, stiffness: np.ndarray, nu: float, extra: int = 3) -> int:
    """Half-harmonics H such that H nu / 2 covers the highest natural frequency (plus ``extra``)."""
    w2 = sla.eigh(0.5 * (stiffness + stiffness.T), 0.5 * (mass + mass.T), eigvals_only=True)
    return int(np.ceil(2.0 * np.sqrt(max(w2.max(), 0.0)) / nu)) + extra


def modal_reduction(mass: np.ndarray, stiffness: np.ndarray, count: int) -> np.ndarray:
    """(n, count) mass-normalised undamped modes of (K, M) for projecting a large model."""
    _, phi = sla.eigh(0.5 * (stiffness + stiffness.T), 0.5 * (mass + mass.T))
    return phi[:, :count]


def project(basis: np.ndarray, *mats: np.ndarray) -> list[np.ndarray]:
    return [basis.T @ m @ basis for m in mats]


def hill_growth_rate(mass, damping, stiffness, pump, nu, harmonics: int = 8) -> float:
    """Largest real part [1/s] of the Hill exponents: > 0 inside an instability region."""
    return float(hill_exponents(mass, damping, stiffness, pump, nu, harmonics).real.max())


def floquet_growth_rate(mass, damping, stiffness, pump, nu) -> float:
    """The same rate from Floquet theory: ln(max |mu|) / T of the monodromy over T = 2 pi / nu."""
    period = 2.0 * np.pi / nu
    a0 = state_matrix_of(mass, damping, stiffness)
    a1 = state_matrix_of(mass, np.zeros_like(damping), -pump) - state_matrix_of(mass, np.zeros_like(damping),
                                                                                 np.zeros_like(pump))

    def a_of_t(t: float) -> np.ndarray:
        return a0 + np.cos(nu * t) * a1

    mu = multipliers(a_of_t, period, 2 * mass.shape[0], rtol=1e-10, atol=1e-12)
    return float(np.log(np.abs(mu).max()) / period)
