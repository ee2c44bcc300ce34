"""Following modes along a sweep (of speed, or of a parameter): one tracker, ``follow``, which continues a
set of branches from each set of modes to the next by a joint (Hungarian) assignment on a cost, and the
two matching rules it is used with:

- ``FrequencyAndShape`` (the Campbell diagram, critical speeds): the signed whirl frequency, extrapolated
  linearly once the whirl is decided, and the magnitudes of the shaft coordinates (MAC), so that a branch
  keeps its name where modes cross, veer, or pass through zero frequency and turn from backward to
  forward whirl;
- ``Eigenvector`` (the stability map): the whole complex eigenvector (MAC over every coordinate) among
  the lowest modes, so that blade modes, which barely move the shaft, are followed too.

A mode set is a ``modal.ModeSet`` (frequency [Hz], whirl, shapes)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
from scipy.optimize import linear_sum_assignment

#: |whirl| from which a mode's whirl direction counts as decided (straight-line modes of anisotropic
#: bearings at rest have whirl 0: forward or backward is decided only once they spin)
DECISIVE_WHIRL = 0.5


def signed_frequency(ms: Any) -> np.ndarray:
    """Whirl frequency [Hz] signed by the whirl direction (+ forward, - backward). It is the same for an
    eigenvalue and its conjugate and continuous when a backward branch passes through zero frequency
    and turns forward (the eigenvalue kept, Im > 0, then switches to the other of the pair)."""
    return np.where(ms.whirl >= 0.0, ms.frequency, -ms.frequency)


def shaft_magnitudes(shapes: np.ndarray, shaft_size: int) -> np.ndarray:
    """|phi| of the first ``shaft_size`` (shaft) coordinates, unit columns: blind to the conjugation and
    the whirl direction."""
    a = np.abs(shapes[:shaft_size])
    return a / np.maximum(np.linalg.norm(a, axis=0), 1e-300)


def unit_shapes(shapes: np.ndarray) -> np.ndarray:
    """The complex eigenvectors as unit columns."""
    return shapes / np.maximum(np.linalg.norm(shapes, axis=0), 1e-300)


def branch_cost(ms: Any, predicted: np.ndarray, decided: np.ndarray, magnitudes: np.ndarray,
                shaft_size: int) -> np.ndarray:
    """Cost [branches, modes] of continuing branches with predicted signed frequencies [Hz] and shaft
    magnitudes ``magnitudes`` by the modes of ``ms``: relative frequency miss (floor 1 Hz) + 1 - MAC. The
    miss compares signed frequencies where both the branch (``decided``) and the mode whirl decidedly,
    magnitudes otherwise."""
    s = signed_frequency(ms)
    p = predicted[:, None]
    sure = decided[:, None] & (np.abs(ms.whirl)[None, :] >= DECISIVE_WHIRL)
    miss = np.where(sure, np.abs(s[None, :] - p), np.abs(np.abs(s)[None, :] - np.abs(p)))
    mac = (magnitudes.T @ shaft_magnitudes(ms.shapes, shaft_size)) ** 2
    return miss / np.maximum(np.abs(p), 1.0) + (1.0 - mac)


class MatchRule(Protocol):
    """How ``follow`` matches branches to the next set of modes."""

    def start(self, ms: Any, picked: np.ndarray) -> None: ...

    def candidates(self, ms: Any) -> np.ndarray: ...

    def cost(self, ms: Any, candidates: np.ndarray) -> np.ndarray: ...

    def advance(self, ms: Any, picked: np.ndarray) -> None: ...


def follow(sets: Sequence[Any], first: np.ndarray, rule: MatchRule) -> np.ndarray:
    """index[i, b]: the mode of ``sets[i]`` that continues branch b, which starts at mode ``first[b]`` of
    ``sets[0]``; at each set the branches take the candidates of ``rule`` by a joint assignment of least
    total ``rule.cost``."""
    index = np.zeros((len(sets), len(first)), dtype=int)
    index[0] = first
    rule.start(sets[0], index[0])
    for i in range(1, len(sets)):
        candidates = rule.candidates(sets[i])
        rows, cols = linear_sum_assignment(rule.cost(sets[i], candidates))
        index[i, rows] = candidates[cols]
        rule.advance(sets[i], index[i])
    return index


@dataclass
class FrequencyAndShape:
    """Match by the signed whirl frequency (extrapolated linearly where the branch's whirl has been
    decided for two sets) and the shaft magnitudes (``branch_cost``); every mode is a candidate."""

    shaft_size: int
    history: list[np.ndarray] = field(default_factory=list)
    decided: list[np.ndarray] = field(default_factory=list)
    magnitudes: np.ndarray | None = None

    def start(self, ms: Any, picked: np.ndarray) -> None:
        self.history, self.decided = [], []
        self.advance(ms, picked)

    def candidates(self, ms: Any) -> np.ndarray:
        return np.arange(ms.frequency.size)

    def cost(self, ms: Any, candidates: np.ndarray) -> np.ndarray:
        h, d = self.history, self.decided
        steady = d[-1] & (d[-2] if len(d) > 1 else False)
        predicted = np.where(steady, 2.0 * h[-1] - h[-2] if len(h) > 1 else h[-1], h[-1])
        return branch_cost(ms, predicted, d[-1], self.magnitudes, self.shaft_size)[:, candidates]

    def advance(self, ms: Any, picked: np.ndarray) -> None:
        self.history.append(signed_frequency(ms)[picked])
        self.decided.append(np.abs(ms.whirl[picked]) >= DECISIVE_WHIRL)
        self.magnitudes = shaft_magnitudes(ms.shapes[:, picked], self.shaft_size)


@dataclass
class Eigenvector:
    """Match by the whole eigenvector (1 - MAC, MAC = |phi_a^H phi_b|^2 of unit vectors) among the
    ``pool`` lowest modes."""

    pool: int
    previous: np.ndarray | None = None

    def start(self, ms: Any, picked: np.ndarray) -> None:
        self.advance(ms, picked)

    def candidates(self, ms: Any) -> np.ndarray:
        return np.arange(min(ms.frequency.size, self.pool))

    def cost(self, ms: Any, candidates: np.ndarray) -> np.ndarray:
        return 1.0 - np.abs(self.previous.conj().T @ unit_shapes(ms.shapes[:, candidates])) ** 2

    def advance(self, ms: Any, picked: np.ndarray) -> None:
        self.previous = unit_shapes(ms.shapes[:, picked])
