"""Eigenproblems of the linear rotor: natural frequencies, complex modes with whirl direction,
Campbell diagram, critical speeds and the steady unbalance response (Eq. 47)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.linalg as sla
from scipy.optimize import brentq

from . import tracking
from .state_space import state_matrix
from .system import LinearModel

TWO_PI = 2.0 * np.pi


def undamped_frequencies(mass: np.ndarray, stiffness: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The undamped natural frequencies and modes of K phi = omega^2 M phi (symmetric parts).

    Args:
        mass: M [kg].
        stiffness: K [N/m].

    Returns:
        (omega [rad/s] ascending, mass-normalised modes)."""
    w2, phi = sla.eigh(0.5 * (stiffness + stiffness.T), 0.5 * (mass + mass.T))
    return np.sqrt(np.clip(w2, 0.0, None)), phi


def coupled_blocks(*mats: np.ndarray, tol: float = 1e-12) -> list[np.ndarray]:
    """Index sets of the coordinates that the matrices couple (connected components of the graph
    of entries above ``tol`` times each matrix's largest), each ascending."""
    from scipy.sparse.csgraph import connected_components

    link = np.zeros(mats[0].shape, dtype=bool)
    for a in mats:
        scale = np.abs(a).max()
        if scale > 0:
            link |= np.abs(a) > tol * scale
    count, labels = connected_components(link, directed=False)
    return [np.flatnonzero(labels == i) for i in range(count)]


def eigen_blockwise(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray,
                    transform: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues and displacement eigenvectors (n, 2n) of M f'' + C f' + K f = 0, solved block by
    block where the matrices (after the orthogonal ``transform`` T, f = T z) decouple: the same
    spectrum as one solve of the whole state matrix, at a fraction of the cost."""
    if transform is not None:
        mass, damping, stiffness = (transform.T @ a @ transform for a in (mass, damping, stiffness))
    n = mass.shape[0]
    lams, vecs = [], []
    for idx in coupled_blocks(mass, damping, stiffness):
        sub = np.ix_(idx, idx)
        lam, v = sla.eig(state_matrix(mass[sub], damping[sub], stiffness[sub]))
        full = np.zeros((n, lam.size), dtype=complex)
        full[idx] = v[: idx.size]
        lams.append(lam)
        vecs.append(full)
    vec = np.hstack(vecs)
    return np.concatenate(lams), (vec if transform is None else transform @ vec)


@dataclass(frozen=True)
class ModeSet:
    """Oscillatory modes at one operating point, ascending in damped frequency.

    eigenvalues lambda [1/s] (Im > 0), frequency [Hz] = Im(lambda)/2pi,
    log_decrement delta = -2 pi Re/|Im| (Eq. 44), damping_ratio = -Re/|lambda|,
    whirl in [-1, 1] (+1 pure forward, -1 pure backward circular whirl),
    shapes (n, modes) complex displacement eigenvectors."""

    eigenvalues: np.ndarray
    frequency: np.ndarray
    log_decrement: np.ndarray
    damping_ratio: np.ndarray
    whirl: np.ndarray
    shapes: np.ndarray
    shaft_share: np.ndarray
    min_shaft_share: float = 0.5


def whirl_measure(model: LinearModel, shapes: np.ndarray) -> np.ndarray:
    """Forward-minus-backward share of each mode's shaft kinetic energy, in [-1, 1].

    With U, V the complex amplitudes over the shaft basis, q+ = (U + iV)/2 rotates with the
    spin (forward) and q- = (U - iV)/2 against it; energies q^H M_plane q."""
    nb = model.basis.size
    mp = model.mass[: 2 * nb : 2, : 2 * nb : 2]
    u, v = shapes[0 : 2 * nb : 2], shapes[1 : 2 * nb : 2]
    qp, qm = 0.5 * (u + 1j * v), 0.5 * (u - 1j * v)
    ep = np.real(np.einsum("im,ij,jm->m", qp.conj(), mp, qp))
    em = np.real(np.einsum("im,ij,jm->m", qm.conj(), mp, qm))
    tot = ep + em
    return np.where(tot > 0, (ep - em) / np.where(tot > 0, tot, 1.0), 0.0)


def shaft_share(model: LinearModel, shapes: np.ndarray) -> np.ndarray:
    """Share of each mode's kinetic energy phi^H M phi carried by the shaft coordinates, in [0, 1]
    (the rest is in the blades' own coordinates)."""
    ns = 2 * model.basis.size
    mphi = model.mass @ shapes
    total = np.real(np.einsum("im,im->m", shapes.conj(), mphi))
    shaft = np.real(np.einsum("im,im->m", shapes[:ns].conj(), mphi[:ns]))
    return np.clip(shaft / np.where(total > 0, total, 1.0), 0.0, 1.0)


def nodal_diameter(model: LinearModel, shapes: np.ndarray) -> np.ndarray:
    """The dominant nodal diameter of each mode's blade motion (a DFT of the blade amplitudes over the blade
    index, the energy of harmonics k and N - k pooled).

    Args:
        model: the linear model (its blade count and multi-blade transform).
        shapes: (n, modes) mode shapes in the model's coordinates.

    Returns:
        (modes,) nodal diameters; -1 where the model has no flexible blades."""
    if model.blade_count == 0:
        return np.full(shapes.shape[1], -1)
    x = model.physical_blades(shapes)  # (N, n, modes)
    n = model.blade_count
    spec = np.abs(np.fft.fft(x, axis=0)) ** 2  # (k, n, modes)
    energy = spec.sum(axis=1)
    k = np.arange(n)
    nd = np.minimum(k, n - k)
    pooled = np.zeros((n // 2 + 1, energy.shape[1]))
    np.add.at(pooled, nd, energy)
    return np.argmax(pooled, axis=0)


def _circularise(model: LinearModel, lam: np.ndarray, vec: np.ndarray, tol: float = 1e-7) -> np.ndarray:
    """Within each (near-)degenerate pair, rotate the eigenvectors into the most forward and
    the most backward combinations, so that doublets at rest split cleanly into whirl senses."""
    vec = vec.copy()
    nb = model.basis.size
    mp = model.mass[: 2 * nb : 2, : 2 * nb : 2]
    i = 0
    while i < len(lam) - 1:
        if abs(lam[i + 1] - lam[i]) <= tol * max(abs(lam[i]), 1.0):
            pair = vec[:, i : i + 2]
            u, v = pair[0 : 2 * nb : 2], pair[1 : 2 * nb : 2]
            qp, qm = 0.5 * (u + 1j * v), 0.5 * (u - 1j * v)
            hp = qp.conj().T @ mp @ qp
            hm = qm.conj().T @ mp @ qm
            if np.linalg.eigvalsh(hp + hm).min() <= 1e-12 * max(np.trace(hp + hm).real, 1e-300):
                i += 2  # no whirl to sort (e.g. two blade modes that do not move the shaft)
                continue
            mu, x = sla.eigh(hp, hp + hm)
            vec[:, i : i + 2] = pair @ x[:, ::-1]
            i += 2
        else:
            i += 1
    return vec


def modes(model: LinearModel, speed: float, torque: float | None = None,
          axial_load: float = 0.0, min_shaft_share: float = 0.5) -> ModeSet:
    """The complex modes at one operating point (Eqs. 42-44), solved block by block where the model
    decouples; doublets at rest split into their forward and backward combinations.

    Args:
        model: the linear rotor model.
        speed: the spin Omega [rad/s].
        torque: the shaft torque T [N m] (None: the model's steady T_0).
        axial_load: an axial load [N] on top of the steady P_0.
        min_shaft_share: the share of kinetic energy in the shaft from which a mode is shaft-dominated
            (and has a whirl family) [-].

    Returns:
        The ``ModeSet``: eigenvalues [1/s], frequencies [Hz], log decrements, damping ratios, whirl,
        shapes and shaft shares of the oscillatory modes, ascending in frequency."""
    m, c, k = model.matrices(speed, torque, axial_load)
    lam, vec = eigen_blockwise(m, c, k, model.decoupling)
    keep = lam.imag > 1e-9 * np.maximum(np.abs(lam), 1.0)
    lam, vec = lam[keep], vec[:, keep]
    order = np.argsort(lam.imag)
    lam, vec = lam[order], vec[:, order]
    vec = _circularise(model, lam, vec)
    whirl = whirl_measure(model, vec)
    return ModeSet(
        eigenvalues=lam,
        frequency=lam.imag / TWO_PI,
        log_decrement=-TWO_PI * lam.real / np.abs(lam.imag),
        damping_ratio=-lam.real / np.abs(lam),
        whirl=whirl,
        shapes=vec,
        shaft_share=shaft_share(model, vec),
        min_shaft_share=min_shaft_share,
    )


#: relative frequency difference within which modes are one cluster of equal frequencies [-]
CLUSTER = 1e-9


def cluster_labels(frequency: np.ndarray) -> np.ndarray:
    """Per mode of an ascending ``frequency`` array, the index of its run of equal frequencies (consecutive
    ones within CLUSTER of each other: a doublet at rest, the identical blades' modes of several harmonics)."""
    f = np.asarray(frequency)
    if f.size == 0:
        return np.zeros(0, dtype=int)
    return np.concatenate([[0], np.cumsum(np.diff(f) > CLUSTER * np.maximum(np.abs(f[1:]), 1.0))])


def whirl_family(ms: ModeSet, family: str) -> np.ndarray:
    """Indices of the shaft-dominated forward (whirl >= 0) or backward (whirl < 0) modes, ascending
    (modes whose shaft share is below the set's ``min_shaft_share`` belong to neither)."""
    shaft = ms.shaft_share >= ms.min_shaft_share
    if family == "forward":
        return np.flatnonzero(shaft & (ms.whirl >= 0.0))
    if family == "backward":
        return np.flatnonzero(shaft & (ms.whirl < 0.0))
    raise ValueError(f"whirl family {family!r} unknown; allowed: forward, backward")


def mode_sets(model: LinearModel, speeds: np.ndarray, min_shaft_share: float = 0.5) -> list[ModeSet]:
    """The complex modes at every speed of a sweep.

    Args:
        model: the linear rotor model.
        speeds: the speeds [rad/s].
        min_shaft_share: the shaft share of kinetic energy of a shaft-dominated mode [-].

    Returns:
        One ``ModeSet`` per speed."""
    return [modes(model, float(w), min_shaft_share=min_shaft_share) for w in np.asarray(speeds, dtype=float)]


@dataclass(frozen=True)
class Branches:
    """Mode branches of a speed sweep: the lowest shaft-dominated modes at the first speed, each
    followed by continuity (signed whirl frequency extrapolated linearly, and the shaft mode shape),
    so that a branch keeps its name where modes cross, veer or pass through zero frequency. A branch
    is named forward or backward by its whirl at the first speed where that is decided, and numbered
    within its family by its frequency at the first speed. ``index[i, b]`` is branch b's mode in the
    i-th ModeSet."""

    family: tuple[str, ...]
    mode: tuple[int, ...]
    index: np.ndarray

    def select(self, family: str, mode: int) -> int | None:
        """Column of the branch (family, mode), or None."""
        for b, (f, m) in enumerate(zip(self.family, self.mode)):
            if f == family and m == mode:
                return b
        return None


def track_branches(model: LinearModel, sets: list[ModeSet], count: int) -> Branches:
    """Follow the lowest shaft-dominated modes of ``sets[0]`` through a speed sweep by signed whirl
    frequency and shaft shape (``tracking.FrequencyAndShape``); a branch is named forward or backward by
    its whirl at the first speed where that is decided, and numbered within its family by its frequency
    at the first speed.

    Args:
        model: the linear rotor model (its shaft size).
        sets: one ModeSet per speed, ascending.
        count: branches kept per whirl family.

    Returns:
        The ``Branches`` (family, number, and each branch's mode index per speed)."""
    first = np.flatnonzero(sets[0].shaft_share >= sets[0].min_shaft_share)[: 2 * count + 2]
    nb = first.size
    index = tracking.follow(sets, first, tracking.FrequencyAndShape(2 * model.basis.size))
    whirl = np.array([ms.whirl[index[i]] for i, ms in enumerate(sets)])  # (speeds, branches)
    names = []
    for b in range(nb):
        sure = np.flatnonzero(np.abs(whirl[:, b]) >= tracking.DECISIVE_WHIRL)
        w = whirl[sure[0], b] if sure.size else whirl[:, b].mean()
        names.append("forward" if w >= 0.0 else "backward")
    family, mode, keep = [], [], []
    for fam in ("forward", "backward"):
        members = [b for b in range(nb) if names[b] == fam][:count]  # ascending frequency at sets[0]
        for j, b in enumerate(members):
            family.append(fam)
            mode.append(j + 1)
            keep.append(b)
    return Branches(family=tuple(family), mode=tuple(mode), index=index[:, keep])


def campbell(model: LinearModel, speeds: np.ndarray, count: int = 2, min_shaft_share: float = 0.5,
             sets: list[ModeSet] | None = None) -> dict[str, np.ndarray]:
    """The Campbell diagram (Fig. 7): whirl frequencies of the first ``count`` shaft-dominated forward and
    backward modes at each speed, followed as branches (``track_branches``: a branch keeps the family and
    number it has at the first speed; ``whirl`` says how it whirls at each speed).

    Args:
        model: the linear rotor model.
        speeds: the speeds [rad/s], ascending from rest.
        count: branches per whirl family.
        min_shaft_share: the shaft share of kinetic energy of a shaft-dominated mode [-].
        sets: the ModeSets of ``speeds`` (``mode_sets``), if already solved.

    Returns:
        Arrays keyed 'speed' [rad/s], 'family', 'mode', 'frequency' [Hz], 'log_decrement', 'whirl'."""
    speeds = np.asarray(speeds, dtype=float)
    sets = sets if sets is not None else mode_sets(model, speeds, min_shaft_share)
    br = track_branches(model, sets, count)
    rows: dict[str, list] = {k: [] for k in ("speed", "family", "mode", "frequency", "log_decrement", "whirl")}
    for i, (w, ms) in enumerate(zip(speeds, sets)):
        for b, (fam, mode) in enumerate(zip(br.family, br.mode)):
            k = br.index[i, b]
            rows["speed"].append(w)
            rows["family"].append(fam)
            rows["mode"].append(mode)
            rows["frequency"].append(ms.frequency[k])
            rows["log_decrement"].append(ms.log_decrement[k])
            rows["whirl"].append(ms.whirl[k])
    return {k: np.array(v) for k, v in rows.items()}


class Crossings(NamedTuple):
    """Branch ``mode`` of a whirl family on a speed grid: its mode's ``index`` in each ModeSet, and the grid
    intervals i (``brackets``) whose ends [speeds[i], speeds[i + 1]] bracket a crossing of the order x spin line."""

    mode: int
    index: np.ndarray
    brackets: np.ndarray


def crossing_brackets(model: LinearModel, speeds: np.ndarray, sets: list[ModeSet], family: str, count: int,
                      order: float = 1.0) -> list[Crossings]:
    """Where the branches 1..count of a whirl family cross the ``order`` x spin line on the grid ``speeds``
    [rad/s] (its ``sets``), for each branch the family has (``Crossings``)."""
    br = track_branches(model, sets, count)
    out = []
    for mode in range(1, count + 1):
        col = br.select(family, mode)
        if col is None:
            continue
        idx = br.index[:, col]
        vals = np.array([TWO_PI * ms.frequency[k] - order * w for w, ms, k in zip(speeds, sets, idx)])
        out.append(Crossings(mode, idx, np.flatnonzero(vals[:-1] * vals[1:] < 0)))
    return out


def critical_speeds(model: LinearModel, speeds: np.ndarray | float, family: str = "forward", count: int = 2,
                    order: float = 1.0, min_shaft_share: float = 0.5,
                    sets: list[ModeSet] | None = None) -> list[tuple[int, float]]:
    """Speeds where branch ``mode`` of a whirl family (``track_branches``) crosses the ``order`` x spin
    line, bracketed on a speed grid and located by Brent's method, the branch followed inside a bracket
    by interpolating its frequency between the bracket's ends.

    Args:
        model: the linear rotor model.
        speeds: the speed grid [rad/s] that brackets the crossings, or its top [rad/s] (61 speeds from rest).
        family: 'forward' or 'backward'.
        count: the branches of the family to search (modes 1..count).
        order: the excitation order (1 for the unbalance's 1X line).
        min_shaft_share: the shaft share of kinetic energy of a shaft-dominated mode [-].
        sets: the ModeSets of ``speeds`` (``mode_sets``), if already solved.

    Returns:
        (mode, critical speed [rad/s]) of every crossing found."""
    if np.ndim(speeds) == 0:
        speeds, sets = np.linspace(0.0, float(speeds), 61), None
    speeds = np.asarray(speeds, dtype=float)
    sets = sets if sets is not None else mode_sets(model, speeds, min_shaft_share)
    out = []
    for mode, idx, brackets in crossing_brackets(model, speeds, sets, family, count, order):
        for i in brackets:
            lo, hi = speeds[i], speeds[i + 1]
            ends = [(sets[j], idx[j]) for j in (i, i + 1)]
            f_ends = [abs(tracking.signed_frequency(m)[k]) for m, k in ends]
            shapes = [tracking.shaft_magnitudes(m.shapes[:, [k]], 2 * model.basis.size) for m, k in ends]

            def g(w: float, lo=lo, hi=hi, f_ends=f_ends, shapes=shapes) -> float:
                """The branch at w: nearest (magnitude, shape) to its values interpolated between the ends."""
                t = (w - lo) / (hi - lo)
                ms = modes(model, w, min_shaft_share=min_shaft_share)
                predicted = np.array([(1.0 - t) * f_ends[0] + t * f_ends[1]])
                cost = tracking.branch_cost(ms, predicted, np.array([False]), shapes[0 if t < 0.5 else 1],
                                            2 * model.basis.size)
                return TWO_PI * ms.frequency[int(np.argmin(cost[0]))] - order * w

            ga, gb = g(lo), g(hi)
            if ga * gb >= 0.0:  # the branch cannot be followed inside this bracket (grid too coarse)
                continue
            root = brentq(g, lo, hi, xtol=1e-6, rtol=1e-9)
            # a branch that jumps between grid points (a mode lost to a veering) is no crossing
            if abs(g(root)) <= 1e-6 * max(root, 1.0):
                out.append((mode, root))
    return out


def unbalance_response(model: LinearModel, speeds: np.ndarray, moment: float, phase: float = 0.0,
                       axial_offset: float = 0.0) -> np.ndarray:
    """The steady response to a rotating unbalance m_r Omega^2 at the disk (Eq. 47): the force
    F_x = m_r Omega^2 cos(Omega t + phi), F_y = m_r Omega^2 sin(Omega t + phi), i.e. complex amplitude
    m_r Omega^2 e^{i phi} (e_x - i e_y), solved from (K - Omega^2 M + i Omega C) f = F.

    Args:
        model: the linear rotor model.
        speeds: the spins Omega [rad/s].
        moment: m_r [kg m].
        phase: phi [rad].
        axial_offset: where the unbalance acts, from the disk centre [m] (the D_L/2 term of Eq. 33).

    Returns:
        (len(speeds), n) complex amplitudes f [m]: each coordinate is Re(f e^{i Omega t})."""
    load = model.disk_load(axial_offset)
    out = []
    for w in np.asarray(speeds, dtype=float):
        m, c, k = model.matrices(w)
        f = moment * w**2 * np.exp(1j * phase) * (load[0] - 1j * load[1])
        out.append(np.linalg.solve(k - w**2 * m + 1j * w * c, f))
    return np.array(out)
