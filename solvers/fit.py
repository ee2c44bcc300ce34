"""Least-squares fit of bearing stiffnesses to target natural frequencies."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import least_squares

from . import modal
from .params import Bearing, Rotor
from .system import LinearModel


@dataclass(frozen=True)
class BearingFit:
    """Fitted bearings, the frequencies [Hz] they give, and the optimiser's status."""

    bearings: tuple[Bearing, ...]
    achieved_hz: np.ndarray
    targets_hz: np.ndarray
    success: bool
    message: str


def rest_frequencies(model: LinearModel, count: int, min_shaft_share: float = 0.5) -> np.ndarray:
    """First ``count`` distinct natural frequencies [Hz] at rest of the shaft-dominated modes
    (shaft share of the kinetic energy >= ``min_shaft_share``; doublets counted once)."""
    ms = modal.modes(model, 0.0)
    share = modal.shaft_share(model, ms.shapes)
    f = np.sort(ms.frequency[share >= min_shaft_share])
    distinct = [f[0]]
    for x in f[1:]:
        if abs(x - distinct[-1]) > 1e-6 * x:
            distinct.append(x)
    return np.array(distinct[:count])


def fit_bearing_stiffness(rotor: Rotor, assemble: Callable[[Rotor], LinearModel], free: Sequence[str],
                          targets_hz: Sequence[float], min_shaft_share: float = 0.5) -> BearingFit:
    """Scale the isotropic stiffness (kxx = kyy, cross terms kept) of the ``free`` bearings so that the
    first shaft-dominated natural frequencies at rest match ``targets_hz``: least squares in log10(k) on
    the relative frequency error, from the current values.

    Args:
        rotor: the rotor (its bearings are the starting values).
        assemble: builds the linear model of a rotor (the configured discretisation).
        free: names of the bearings whose stiffness may change.
        targets_hz: the target frequencies [Hz] (the paper's 14.86 and 44.49 Hz).
        min_shaft_share: the shaft share of kinetic energy of a shaft-dominated mode [-].

    Returns:
        The ``BearingFit``: fitted bearings, achieved and target frequencies [Hz], the optimiser's status."""
    targets = np.asarray(targets_hz, dtype=float)
    names = [b.name for b in rotor.bearings]
    idx = [names.index(n) for n in free]

    def with_k(logk: np.ndarray) -> Rotor:
        brs = list(rotor.bearings)
        for i, lk in zip(idx, logk):
            s = brs[i].stiffness.copy()
            s[0, 0] = s[1, 1] = 10.0**lk
            brs[i] = replace(brs[i], stiffness=s)
        return rotor.with_bearings(tuple(brs))

    def residual(logk: np.ndarray) -> np.ndarray:
        return rest_frequencies(assemble(with_k(logk)), len(targets), min_shaft_share) / targets - 1.0

    x0 = np.log10([max(rotor.bearings[i].stiffness[0, 0], 1.0) for i in idx])
    sol = least_squares(residual, x0, bounds=(np.full(len(idx), 3.0), np.full(len(idx), 12.0)),
                        xtol=1e-12, ftol=1e-12, gtol=1e-12)
    fitted = with_k(sol.x)
    achieved = rest_frequencies(assemble(fitted), len(targets), min_shaft_share)
    return BearingFit(bearings=fitted.bearings, achieved_hz=achieved, targets_hz=targets,
                      success=bool(sol.success), message=str(sol.message))
