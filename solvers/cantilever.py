"""The cantilever shaft with a rigid tip body (Section 7.1, Tables 2-3, and spinning: Fig. 7), through the
full assembly."""

from __future__ import annotations

import numpy as np

from . import modal
from .bases import ShaftBasis
from .params import Blades, Disk, Rotor, Shaft, Unbalance
from .system import assemble_shaft_disk

_NO_BLADES = Blades(count=1, mass=1.0, area=1.0, second_moment=1.0, youngs_modulus=1.0, length=1.0,
                    root_radius=1.0, stagger=0.0)


def frequency_scale(shaft: Shaft) -> float:
    """omega per unit xi: sqrt(EI / rho A) / l^2 [rad/s]."""
    return np.sqrt(shaft.bending_stiffness / shaft.mass_per_length) / shaft.length**2


def tip_body_model(shaft: Shaft, mass_ratio: float, inertia_ratio: float = 0.0, polar_ratio: float = 0.0, *,
                   basis: str = "paper", modes: int = 6):
    """The clamped Euler-Bernoulli shaft with a rigid tip body of mass M_D = a (rho A l)_s, diametral
    inertia J_D = b (rho A l^3)_s and polar inertia J_p = b_p (rho A l^3)_s, through the same assembly
    as the rotor (shaft, disk terms) with the translation W_0 removed (clamped root) and no bearings."""
    scale = shaft.mass_per_length * shaft.length**3
    disk = Disk(mass=mass_ratio * shaft.mass, diametral_inertia=inertia_ratio * scale,
                polar_inertia=polar_ratio * scale, axial_length=0.0, outer_radius=1.0)
    rotor = Rotor(shaft=shaft, disk=disk, blades=_NO_BLADES, bearings=(), unbalance=Unbalance(0.0))
    b = ShaftBasis(basis, shaft.length, modes, include_translation=False)
    return assemble_shaft_disk(rotor, b, rigid_blades=False, with_bearings=False, shaft_rotary_inertia=False)


def tip_disk_campbell(shaft: Shaft, mass_ratio: float, inertia_ratio: float, polar_ratio: float,
                      speeds: np.ndarray, *, basis: str = "paper", modes: int = 6, count: int = 2) -> dict:
    """Fig. 7: whirl frequency parameters xi of the first ``count`` forward and backward branches of
    the spinning tip-disk cantilever (``tip_body_model``) at non-dimensional spins s = Omega l^2
    sqrt(rho A / EI) ``speeds``; the arrays of ``modal.campbell`` with 'speed' and 'frequency' made
    non-dimensional."""
    model = tip_body_model(shaft, mass_ratio, inertia_ratio, polar_ratio, basis=basis, modes=modes)
    scale = frequency_scale(shaft)
    c = modal.campbell(model, np.asarray(speeds, dtype=float) * scale, count, min_shaft_share=0.0)
    return {**c, "speed": c["speed"] / scale, "frequency": 2 * np.pi * c["frequency"] / scale}


def tip_body_xi(shaft: Shaft, mass_ratio: float, inertia_ratio: float = 0.0, *, basis: str = "paper",
                modes: int = 6, count: int = 6) -> np.ndarray:
    """Frequency parameters xi = omega l^2 sqrt(rho A / EI) of a clamped Euler-Bernoulli shaft with
    a tip body of mass M_D = a (rho A l)_s and diametral inertia J_D = b (rho A l^3)_s, at rest
    (``tip_body_model``); returns the first ``count`` (<= modes) values."""
    model = tip_body_model(shaft, mass_ratio, inertia_ratio, basis=basis, modes=modes)
    n = model.basis.size
    w, _ = modal.undamped_frequencies(model.mass[::2, ::2], model.stiffness[::2, ::2])
    assert w.shape[0] == n
    xi = w / frequency_scale(shaft)
    out = np.full(count, np.nan)
    out[: min(count, n)] = xi[:count]
    return out
