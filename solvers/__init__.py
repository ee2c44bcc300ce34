"""tiprub's numerical core: the bladed rotor of Sinha's paper and its analyses, with no knowledge of
configs, files or viewers (arrays and dataclasses in SI units in, arrays and dataclasses out).

The public API is re-exported here (imported on first use, so that ``import solvers.params`` stays
light); each name's docstring lists its arguments and returns with units and the paper's equations:

- the model: ``Rotor`` (``Shaft``, ``Disk``, ``Blades``, ``Bearing``, ``Unbalance``), the bases
  (``ShaftBasis``, ``BladeBasis``), ``assemble_shaft_disk``, ``assemble_bladed_rotor`` -> ``LinearModel``,
  ``BladedRotor`` (Eq. 38 in ``equation_38``);
- modes: ``modes``, ``campbell``, ``critical_speeds``, ``unbalance_response`` (Eqs. 42-44, 47),
  ``follow`` (the mode tracker), ``fit_bearing_stiffness``;
- stability: ``track``, ``boundaries``, ``min_log_decrement``, ``with_full_rub``, ``MapModels``,
  ``Parametric`` (Eqs. 39-45), ``multipliers`` (Floquet);
- the blade-loss transient: the package ``solvers.transient`` (``build``, ``run``, ``summarise``,
  its inputs ``RubCase``, ``SpeedProfile``, ``RunOptions``, ``BladeLoss``, ``Unbalances``) and
  ``Integrator``;
- the independent references: ``cantilever_tip_body_xi``, ``spinning_tip_disk_xi`` (exact frequency
  equations), ``rotating_cantilever_frequencies`` (Chebyshev collocation).
"""

from __future__ import annotations

import hashlib
import importlib
import os
from pathlib import Path


def _key_numba_cache() -> None:
    """Give numba's on-disk cache a directory per version of this package's source.

    numba checks a cached function against its own file only: an edit in a function it calls or inlines
    from another file (the transient kernel's contacts, its laws, its kinematics) would run the old
    machine code, silently. With the directory keyed by a hash of every module of ``solvers/``, an edit
    anywhere compiles anew (under ``NUMBA_CACHE_DIR`` if the user set one, else ``solvers/__pycache__``)."""
    import numba

    here = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for path in sorted(here.rglob("*.py")):
        h.update(str(path.relative_to(here)).encode())
        h.update(path.read_bytes())
    root = os.environ.get("NUMBA_CACHE_DIR") or str(here / "__pycache__")
    numba.config.CACHE_DIR = str(Path(root) / f"numba-{h.hexdigest()[:16]}")


_key_numba_cache()

#: public name -> the module that defines it
_EXPORTS = {
    **dict.fromkeys(("Shaft", "Disk", "Blades", "Bearing", "Unbalance", "Rotor", "BLADE_ANGLE_TREATMENTS"), "params"),
    **dict.fromkeys(("ShaftBasis", "BladeBasis", "SHAFT_BASES", "BLADE_BASES", "ROOT_SLOPES"), "bases"),
    **dict.fromkeys(("LinearModel", "BladedRotor", "ShaftDiskParts", "FixedFrameParts", "Equation38", "equation_38",
                     "assemble_shaft_disk", "assemble_bladed_rotor", "periodic_state_matrix"), "system"),
    **dict.fromkeys(("BladeForms", "blade_forms", "clamped_blade_frequencies", "critical_tip_loads"), "blades"),
    **dict.fromkeys(("ModeSet", "modes", "mode_sets", "campbell", "critical_speeds", "unbalance_response",
                     "track_branches", "Branches", "undamped_frequencies", "nodal_diameter"), "modal"),
    **dict.fromkeys(("follow", "FrequencyAndShape", "Eigenvector"), "tracking"),
    "state_matrix": "state_space",
    **dict.fromkeys(("track", "TrackedModes", "boundaries", "min_log_decrement", "least_damped", "with_full_rub",
                     "MapModels", "rotor_with", "Parametric", "HillProblem", "hill_growth_rate",
                     "floquet_growth_rate"), "stability"),
    **dict.fromkeys(("monodromy", "multipliers"), "floquet"),
    "fit_bearing_stiffness": "fit",
    **dict.fromkeys(("Tableau", "RK4", "RK6", "Integrator", "integrate"), "rk"),
    **dict.fromkeys(("InputError", "from_mapping"), "rules"),
    **dict.fromkeys(("cantilever_tip_body_xi", "spinning_tip_disk_xi"), "beam_exact"),
    "rotating_cantilever_frequencies": "beam_reference",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
