"""Stability of the linear rotor (Section 6, Eqs. 38-45): log-decrement maps with tracked modes,
stability boundaries by root finding, and parametric (Mathieu-Hill) instability by harmonic balance
(Hill's method) checked by Floquet theory."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
import scipy.linalg as sla
from scipy.optimize import brentq

from . import full_rub, modal, tracking
from .blades import BladeForms, clamped_blade_stiffness
from .contact import lining_stiffness_per_tip
from .floquet import multipliers
from .params import Rotor
from .state_space import state_matrix
from .system import LinearModel, disk_operators

# --------------------------------------------------------------------------------------------
# Model variants: the terms a stability map varies
# --------------------------------------------------------------------------------------------


def with_full_rub(model: LinearModel, stiffness: float, friction: float, preload: float = 0.0,
                  complete: bool = True) -> LinearModel:
    """Add a 360 deg rub (Eqs. 20-21, Fig. 3) linearised from the tips' contact (``full_rub``): every tip
    presses a lining of total stiffness K_rub [N/m] with the preload F_0 [N] and slides with Coulomb mu
    [-]. To first order K_rub on the disk centre and the skew F_x = mu K_rub v, F_y = -mu K_rub u, with the
    blades' friction load; the preload adds the blades' geometric softening and, with the complete tip
    position, the disk tilt's -F_0 R N/2 and the case curvature's terms (``full_rub`` docstring).

    Args:
        model: the linear model, with its blade tips (``LinearModel.tips``).
        stiffness: K_rub [N/m] of the whole lining.
        friction: mu [-].
        preload: F_0 [N] on every tip.
        complete: the complete tip position (else the paper's gap c_r - w).

    Returns:
        The model with the rub's stiffness added."""
    if model.tips is None:
        raise ValueError("the 360 deg rub needs a model with its blade tips (rigid blades, or the full set of "
                         "flexible ones)")
    ring, ops = model.tips, disk_operators(model.basis, model.disk_z)
    size = ops.centre.shape[1] + ring.count * ring.modes
    add = full_rub.fixed_frame_stiffness(ring, full_rub.RubContact(stiffness, friction, preload, complete),
                                         ops.centre, ops.slope, size, model.rotor_angle)
    if model.to_physical is not None:
        add = model.to_physical.T @ add @ model.to_physical
    return replace(model, stiffness=model.stiffness + add)


#: what a stability map can vary, with its unit
PARAMETERS = {"internal_damping_ratio": "-", "bearing_damping": "N s/m", "torque": "N m", "axial_load": "N",
              "friction": "-", "rub_stiffness": "N/m"}


def rotor_with(rotor: Rotor, name: str, value: float) -> Rotor:
    """The rotor with one physical parameter of ``PARAMETERS`` set: the shaft's internal damping ratio
    [-], torque [N m] or axial load [N], or the bearing damping [N s/m] (c_xx = c_yy of every bearing but
    the first, the location bearing). The rub's parameters leave the rotor as it is.

    Args:
        rotor: the rotor.
        name: the parameter (``PARAMETERS``).
        value: its value [its unit].

    Returns:
        The changed copy."""
    if name == "internal_damping_ratio":
        return replace(rotor, shaft=replace(rotor.shaft, internal_damping_ratio=value))
    if name == "torque":
        return replace(rotor, shaft=replace(rotor.shaft, torque=value))
    if name == "axial_load":
        return replace(rotor, shaft=replace(rotor.shaft, axial_load=value))
    if name == "bearing_damping":
        brs = tuple(b if i == 0 else replace(b, damping=np.diag([value, value])) for i, b in enumerate(rotor.bearings))
        return rotor.with_bearings(brs)
    return rotor


@dataclass(frozen=True)
class MapModels:
    """The models of a stability map over one parameter: the rotor and how it is assembled (a rotor ->
    LinearModel), the parameter's name (``PARAMETERS``), and the 360 deg rub's K_rub [N/m] and mu that
    hold when the other of the two is varied, the tips' interference with its lining [m] (preload
    2 K_rub / N times it on every tip) and whether the tip position is complete (else the paper's gap)."""

    rotor: Rotor
    assemble: Callable[[Rotor], LinearModel]
    parameter: str
    rub_stiffness: float = 0.0
    rub_friction: float = 0.0
    rub_interference: float = 0.0
    rub_complete: bool = True

    def __post_init__(self) -> None:
        if self.parameter not in PARAMETERS:
            raise ValueError(f"parameter {self.parameter!r} unknown; allowed: {', '.join(PARAMETERS)}")

    def at(self, value: float) -> LinearModel:
        """The model with the parameter at ``value`` [its unit]."""
        model = self.assemble(rotor_with(self.rotor, self.parameter, value))
        if self.parameter not in ("friction", "rub_stiffness"):
            return model
        stiffness = value if self.parameter == "rub_stiffness" else self.rub_stiffness
        friction = value if self.parameter == "friction" else self.rub_friction
        preload = lining_stiffness_per_tip(stiffness, self.rotor.blades.count) * self.rub_interference
        return with_full_rub(model, stiffness, friction, preload, self.rub_complete)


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


def track(model_at: Callable[[float], LinearModel], speeds: Sequence[float], count: int,
          min_shaft_share: float = 0.5) -> TrackedModes:
    """Follow the lowest modes along a speed sweep by their whole eigenvectors among the 3 ``count``
    lowest (``tracking.Eigenvector``), so that crossing branches keep their identity.

    Args:
        model_at: the linear model at a speed [rad/s].
        speeds: the speeds [rad/s].
        count: the modes tracked.
        min_shaft_share: the shaft share of kinetic energy of a shaft-dominated mode [-].

    Returns:
        The ``TrackedModes`` (per speed and branch: eigenvalue, log decrement, frequency, whirl, shaft
        share; per speed the least log decrement of all modes and of the damped ones, the neutral count)."""
    speeds = np.asarray(speeds, dtype=float)
    sets = [modal.modes(model_at(w), w, min_shaft_share=min_shaft_share) for w in speeds]
    first = np.arange(min(sets[0].frequency.size, 3 * count))[:count]
    start = sets[0]
    if speeds.size > 1 and speeds[1] > speeds[0]:
        above = speeds[0] + SEED_SHARE * (speeds[1] - speeds[0])
        start = resolved_clusters(sets[0], modal.modes(model_at(above), above, min_shaft_share=min_shaft_share))
    index = tracking.follow([start, *sets[1:]], first, tracking.Eigenvector(3 * count))
    damped = [least_damped(ms.log_decrement) for ms in sets]

    def picked(name: str) -> np.ndarray:
        return np.array([getattr(ms, name)[index[i]] for i, ms in enumerate([start, *sets[1:]])])

    return TrackedModes(speeds=speeds, eigenvalues=picked("eigenvalues"), log_decrement=picked("log_decrement"),
                        frequency=picked("frequency"), whirl=picked("whirl"), shaft_share=picked("shaft_share"),
                        min_all=np.array([ms.log_decrement.min() for ms in sets]),
                        min_damped=np.array([d[0] for d in damped]), neutral=np.array([d[1] for d in damped]))


#: where the tracking's first set resolves its clusters: this share of the first speed step above it [-]
SEED_SHARE = 1e-6
def clusters(frequency: np.ndarray) -> list[tuple[int, int]]:
    """(start, stop) of every run of more than two equal frequencies (``modal.cluster_labels``): the identical
    blades' modes of several harmonics, which no property of the rotor orders at one speed."""
    labels = modal.cluster_labels(frequency)
    edges = np.concatenate([[0], np.flatnonzero(np.diff(labels)) + 1, [labels.size]])
    return [(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:]) if b - a > 2]


def resolved_clusters(rest: modal.ModeSet, above: modal.ModeSet) -> modal.ModeSet:
    """``rest`` with each cluster's shapes, whirl and shaft share those of the same modes a little above it
    (``above``, where the spin splits a cluster into f +- k Omega, ascending): the limits of the branches that
    leave the cluster, so that tracking from ``rest`` follows the lowest of them, whatever the eigen-solver's
    round-off made of the degenerate shapes. The eigenvalues stay those of ``rest``; a cluster whose places
    ``above`` hold shapes outside its span (another mode moved in; ``in_span``), or a set of another size, leaves
    ``rest`` as it is."""
    if above.frequency.size != rest.frequency.size:
        return rest
    shapes, whirl, share = rest.shapes.copy(), rest.whirl.copy(), rest.shaft_share.copy()
    for a, b in clusters(rest.frequency):
        if in_span(above.shapes[:, a:b], rest.shapes[:, a:b]):
            shapes[:, a:b], whirl[a:b], share[a:b] = above.shapes[:, a:b], above.whirl[a:b], above.shaft_share[a:b]
    return replace(rest, shapes=shapes, whirl=whirl, shaft_share=share)


#: 1 - |projection| of a unit shape on a cluster's span within which it lies in it [-]
SPAN_TOLERANCE = 1e-6


def in_span(shapes: np.ndarray, space: np.ndarray) -> bool:
    """Whether every column of ``shapes`` lies in the span of the columns of ``space`` (to SPAN_TOLERANCE)."""
    q, _ = np.linalg.qr(space)
    unit = shapes / np.linalg.norm(shapes, axis=0)
    return bool(np.all(np.linalg.norm(q.conj().T @ unit, axis=0) >= 1.0 - SPAN_TOLERANCE))


#: |log decrement| below which a mode counts as neutral: an undamped mode (e.g. a blade mode that no
#: damping reaches) computes to about 1e-11, and its sign is rounding noise
NEUTRAL_LOG_DECREMENT = 1e-8
#: growth rate [1/s] below which a parametric state counts as neutral (an undamped one computes to about
#: 1e-13 1/s, of either sign)
NEUTRAL_GROWTH_RATE = 1e-9


def least_damped(log_decrement: np.ndarray) -> tuple[float, int]:
    """The least log decrement over the modes that are not neutral, and the number of neutral modes.
    Neutral modes (|delta| <= NEUTRAL_LOG_DECREMENT, e.g. undamped blade modes) are neither stable nor
    unstable, and left in the least decrement they would hide the damped modes' margin (and give
    boundaries at rounding noise).

    Args:
        log_decrement: the modes' log decrements delta (Eq. 44) [-].

    Returns:
        (least delta of the damped modes, 0 when every mode is neutral; number of neutral modes)."""
    d = np.asarray(log_decrement)
    damped = np.abs(d) > NEUTRAL_LOG_DECREMENT
    return (float(d[damped].min()) if damped.any() else 0.0), int((~damped).sum())


def min_log_decrement(model: LinearModel, speed: float, count: int | None = None, damped_only: bool = False) -> float:
    """The smallest log decrement delta = -2 pi Re/|Im| of the oscillatory modes (Eq. 44).

    Args:
        model: the linear rotor model.
        speed: the spin [rad/s].
        count: only the lowest ``count`` modes (None: all).
        damped_only: over the modes that are not neutral (``least_damped``).

    Returns:
        The least delta [-]."""
    ms = modal.modes(model, speed)
    d = ms.log_decrement if count is None else ms.log_decrement[:count]
    return least_damped(d)[0] if damped_only else float(d.min())


def boundaries(fun: Callable[[float], float], grid: Sequence[float], values: Sequence[float] | None = None,
               xtol: float = 1e-10, zero: float = 1e-9) -> list[tuple[float, str]]:
    """Where ``fun`` (e.g. the least log decrement) goes from stable or neutral (>= -``zero``) to unstable
    (< -``zero``) or back between grid points, located by Brent's method on fun + zero. The small ``zero``
    keeps the round-off of neutral (undamped) modes from counting as instability.

    Args:
        fun: the stability measure of the swept variable (speed [rad/s] or a parameter).
        grid: the grid that brackets the boundaries.
        values: ``fun`` on the grid, if already computed (else evaluated).
        xtol: the root's tolerance relative to the bracket's scale.
        zero: the margin below which a value counts as unstable.

    Returns:
        (variable at the boundary, 'destabilising' or 'stabilising' as the variable grows) each."""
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
    lam = sla.eigvals(state_matrix(big_m, big_c, big_k))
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


class HillProblem(NamedTuple):
    """M x'' + C x' + (K - B cos(nu t)) x = 0 (Eqs. 39-41): mass, damping, stiffness, pump B, and the
    excitation frequency nu [rad/s]."""

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    pump: np.ndarray
    frequency: float


@dataclass(frozen=True)
class Parametric:
    """The principal parametric excitations of Section 6: psi(t) = cos(q Omega t) of an axial load [N] or a
    torque [N m] on the shaft (``model`` with rigid blades, reduced to the undamped modes ``basis``), or a
    case load F_case = F_max cos(N_c Omega t) [N] on one clamped blade (``forms``); the harmonic balance
    takes at least ``harmonics`` and at most ``max_harmonics`` half-harmonics."""

    kind: str
    model: LinearModel
    basis: np.ndarray
    forms: BladeForms
    order: float = 2.0
    case_modes: float = 4.0
    harmonics: int = 4
    max_harmonics: int = 30
    spin_softening: bool = False

    def problem(self, speed: float, amplitude: float) -> HillProblem:
        """The Hill problem at the spin ``speed`` [rad/s] and excitation ``amplitude``."""
        if self.kind == "case_load":
            f = self.forms
            k = clamped_blade_stiffness(f, speed, 0.0, self.spin_softening)
            return HillProblem(f.mass, f.damping, k, amplitude * f.geometric, self.case_modes * speed)
        m, c, k = self.model.matrices(speed)
        pump = -amplitude * (self.model.axial_stiffness if self.kind == "axial_load" else self.model.torque_stiffness)
        return HillProblem(*project(self.basis, m, c, k, pump), self.order * speed)

    def excitation_order(self) -> float:
        """The excitation frequency per unit spin."""
        return self.case_modes if self.kind == "case_load" else self.order

    def growth_rate(self, speed: float, amplitude: float) -> float:
        """Largest real part [1/s] of the characteristic exponents by harmonic balance, with enough
        half-harmonics to cover the highest retained mode (within the bounds)."""
        p = self.problem(speed, amplitude)
        h = min(max(harmonics_needed(p.mass, p.stiffness, p.frequency), self.harmonics), self.max_harmonics)
        return hill_growth_rate(*p, harmonics=h)

    def floquet_rate(self, speed: float, amplitude: float) -> float:
        """The same rate from the Floquet multipliers of one excitation period."""
        return floquet_growth_rate(*self.problem(speed, amplitude))


def hill_growth_rate(mass, damping, stiffness, pump, nu, harmonics: int = 8) -> float:
    """The largest real part of the characteristic exponents of M x'' + C x' + (K - B cos(nu t)) x = 0 by
    harmonic balance (``hill_exponents``, Eqs. 39-41): > 0 inside an instability region.

    Args:
        mass, damping, stiffness: M, C, K.
        pump: B.
        nu: the excitation frequency [rad/s].
        harmonics: half-harmonics -H..H of the balance.

    Returns:
        The growth rate [1/s]."""
    return float(hill_exponents(mass, damping, stiffness, pump, nu, harmonics).real.max())


def floquet_growth_rate(mass, damping, stiffness, pump, nu) -> float:
    """The growth rate of M x'' + C x' + (K - B cos(nu t)) x = 0 from Floquet theory: ln(max |mu|) / T of
    the monodromy over one period T = 2 pi / nu (the check of the harmonic balance).

    Args:
        mass, damping, stiffness: M, C, K.
        pump: B.
        nu: the excitation frequency [rad/s].

    Returns:
        The largest growth rate [1/s] (> 0: unstable)."""
    period = 2.0 * np.pi / nu
    a0 = state_matrix(mass, damping, stiffness)
    a1 = state_matrix(mass, np.zeros_like(damping), -pump) - state_matrix(mass, np.zeros_like(damping),
                                                                           np.zeros_like(pump))

    def a_of_t(t: float) -> np.ndarray:
        return a0 + np.cos(nu * t) * a1

    mu = multipliers(a_of_t, period, 2 * mass.shape[0], rtol=1e-10, atol=1e-12)
    return float(np.log(np.abs(mu).max()) / period)
