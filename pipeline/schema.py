"""Validation of a composed config before any work: every error names the key, the value and
the rule. Hydra itself rejects unknown keys (struct mode) and unknown group options, but appends a
key given with ``+``; ``check_known_keys`` rejects those too."""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, ListConfig, OmegaConf

from solvers.bases import BLADE_BASES, ROOT_SLOPES, SHAFT_BASES
from solvers.params import BLADE_ANGLE_TREATMENTS
from solvers.transient import SPEED_PROFILES

STAGES = ("modal", "stability", "transient", "stiffness")


@dataclass(frozen=True)
class Renamed:
    """Where a key of an earlier version went: its new key (or the config group that replaced it)."""

    key: str
    note: str = ""


#: old key -> its new home; an old key fails with a message naming the new one
RENAMED: dict[str, Renamed] = {}


class ConfigError(ValueError):
    """A config value that breaks a rule; the message names key, value and rule."""


@dataclass(frozen=True)
class Number:
    """A finite real number with optional bounds; ``integer`` asks for a whole number."""

    unit: str
    gt: float | None = None
    ge: float | None = None
    le: float | None = None
    lt: float | None = None
    integer: bool = False

    def check(self, key: str, value: Any) -> None:
        kind = "an integer" if self.integer else "a number"
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{key} = {value!r}: must be {kind} [{self.unit}]")
        if self.integer and not float(value).is_integer():
            raise ConfigError(f"{key} = {value!r}: must be an integer [{self.unit}]")
        if not math.isfinite(value):
            raise ConfigError(f"{key} = {value!r}: must be finite [{self.unit}]")
        for bound, op, text in ((self.gt, float.__gt__, ">"), (self.ge, float.__ge__, ">="),
                                (self.lt, float.__lt__, "<"), (self.le, float.__le__, "<=")):
            if bound is not None and not op(float(value), float(bound)):
                raise ConfigError(f"{key} = {value!r}: must be {text} {bound:g} [{self.unit}]")


@dataclass(frozen=True)
class Choice:
    options: tuple[str, ...]

    def check(self, key: str, value: Any) -> None:
        if value not in self.options:
            raise ConfigError(f"{key} = {value!r}: unknown option; allowed: {', '.join(self.options)}")


@dataclass(frozen=True)
class Flag:
    def check(self, key: str, value: Any) -> None:
        if not isinstance(value, bool):
            raise ConfigError(f"{key} = {value!r}: must be true or false")


@dataclass(frozen=True)
class ListOf:
    item: Number | Choice
    min_len: int = 1

    def check(self, key: str, value: Any) -> None:
        if not isinstance(value, (list, tuple)) or len(value) < self.min_len:
            raise ConfigError(f"{key} = {value!r}: must be a list of at least {self.min_len} items")
        for i, v in enumerate(value):
            self.item.check(f"{key}[{i}]", v)


POS_M = Number("m", gt=0)
NONNEG = Number("-", ge=0)

RULES: dict[str, Any] = {
    "clearance": Number("cm", ge=0),
    "fit_bearings": Flag(),
    "resume": Flag(),
    "debug.fault": Choice(("none", "sigterm", "sigkill", "raise")),
    "debug.fault_at": Number("-", ge=0, le=1),
    "model.shaft_modes": Number("-", ge=1, le=60, integer=True),
    "model.blade_modes": Number("-", ge=1, le=20, integer=True),
    "model.shaft_basis": Choice(SHAFT_BASES),
    "model.root_slope": Choice(ROOT_SLOPES),
    "model.shaft_rotary_inertia": Flag(),
    "model.blades": Choice(("flexible", "rigid")),
    "model.blade_basis": Choice(BLADE_BASES),
    "model.blade_angles": Choice(BLADE_ANGLE_TREATMENTS),
    "model.spin_softening": Flag(),
    "rotor.speed_rpm": Number("rpm", ge=0),
    "rotor.shaft.length": POS_M,
    "rotor.shaft.outer_radius": POS_M,
    "rotor.shaft.inner_radius": Number("m", ge=0),
    "rotor.shaft.density": Number("kg/m^3", gt=0),
    "rotor.shaft.youngs_modulus": Number("Pa", gt=0),
    "rotor.shaft.internal_damping_ratio": Number("-", ge=0, lt=1),
    "rotor.shaft.axial_load": Number("N"),
    "rotor.shaft.torque": Number("N m"),
    "rotor.disk.mass": Number("kg", ge=0),
    "rotor.disk.axial_length": Number("m", ge=0),
    "rotor.disk.outer_radius": POS_M,
    "rotor.disk.diametral_inertia": Number("kg m^2", ge=0),
    "rotor.disk.polar_inertia": Number("kg m^2", ge=0),
    "rotor.blades.count": Number("-", ge=1, le=400, integer=True),
    "rotor.blades.mass": Number("kg", gt=0),
    "rotor.blades.area": Number("m^2", gt=0),
    "rotor.blades.second_moment": Number("m^4", gt=0),
    "rotor.blades.youngs_modulus": Number("Pa", gt=0),
    "rotor.blades.length": POS_M,
    "rotor.blades.tip_radius": POS_M,
    "rotor.blades.stagger_deg": Number("deg", ge=-90, le=90),
    "rotor.blades.damping_ratio": Number("-", ge=0, lt=1),
    "rotor.blades.chord": POS_M,
    "rotor.unbalance.moment": Number("kg m", ge=0),
    "rotor.unbalance.phase_deg": Number("deg"),
    "rotor.unbalance.axial_offset": Number("m"),
    "rub.filler_stiffness": Number("N/m", ge=0),
    "rub.full_circumference": Flag(),
    "rub.friction_static": Number("-", ge=0),
    "rub.friction_dynamic": Number("-", ge=0),
    "rub.filler_gap": Number("m", ge=-0.05, le=0.5),
    "rub.shear_strength": Number("Pa", gt=0),
    "rub.filler_density": Number("kg/m^3", ge=0),
    "stability.blade_angles": Choice(BLADE_ANGLE_TREATMENTS),
    "stability.parameter": Choice(("internal_damping_ratio", "bearing_damping", "torque", "axial_load", "friction",
                                   "rub_stiffness")),
    "stability.parameter_values": ListOf(Number("-")),
    "stability.speed_rpm_min": Number("rpm", ge=0),
    "stability.speed_rpm_max": Number("rpm", gt=0),
    "stability.speed_points": Number("-", ge=2, le=2000, integer=True),
    "stability.modes": Number("-", ge=1, le=100, integer=True),
    "stability.rub_stiffness": Number("N/m", ge=0),
    "stability.rub_friction": Number("-", ge=0),
    "stability.parametric.kind": Choice(("axial_load", "torque", "case_load")),
    "stability.parametric.order": Number("-", gt=0),
    "stability.parametric.case_modes": Number("-", gt=0),
    "stability.parametric.amplitudes": ListOf(Number("-")),
    "stability.parametric.speed_rpm_min": Number("rpm", ge=0),
    "stability.parametric.speed_rpm_max": Number("rpm", gt=0),
    "stability.parametric.speed_points": Number("-", ge=2, le=2000, integer=True),
    "stability.parametric.harmonics": Number("-", ge=1, le=40, integer=True),
    "stability.parametric.max_harmonics": Number("-", ge=1, le=200, integer=True),
    "stability.parametric.reduced_modes": Number("-", ge=1, le=100, integer=True),
    "stability.parametric.floquet_checks": Number("-", ge=0, le=100, integer=True),
    "transient.duration": Number("s", gt=0, le=600),
    "transient.step": Number("s", gt=0, le=1e-3),
    "transient.method": Choice(("rk4", "rk6")),
    "transient.decimate": Number("-", ge=1, integer=True),
    "transient.replay_frames": Number("-", ge=2, le=100000, integer=True),
    "transient.loss_time": Number("s", ge=0),
    "transient.loss_angle_deg": Number("deg"),
    "transient.remove_blade": Flag(),
    "transient.residual_unbalance": Number("kg m", ge=0),
    "transient.speed_profile": Choice(SPEED_PROFILES),
    "transient.deceleration_rpm_per_s": Number("rpm/s"),
    "transient.time_constant": Number("s", gt=0),
    "transient.table_time": ListOf(Number("s", ge=0), min_len=2),
    "transient.table_rpm": ListOf(Number("rpm", ge=0), min_len=2),
    "transient.gas_torque": Number("N m", ge=0),
    "transient.drive_torque": Number("N m"),
    "transient.min_rpm": Number("rpm", ge=0),
    "transient.penalty_stiffness": Number("N/m^e", gt=0),
    "transient.penalty_exponent": Number("-", ge=1, le=2),
    "transient.penalty_damping": Number("N s/m", ge=0),
    "transient.friction_velocity": Number("m/s", gt=0),
    "transient.stribeck_velocity": Number("m/s", gt=0),
    "transient.divergence_limit": Number("m", gt=0),
    "transient.bearing_failure": Flag(),
    "transient.spin_reaction": Flag(),
    "modal.table2_mass_ratios": ListOf(Number("-", ge=0)),
    "modal.table3_mass_ratio": Number("-", ge=0),
    "modal.table3_inertia_ratios": ListOf(Number("-", ge=0)),
    "modal.fig7_mass_ratio": Number("-", ge=0),
    "modal.fig7_polar_ratio": Number("-", ge=0),
    "modal.fig7_inertia_ratio": Number("-", ge=0),
    "modal.fig7_max_speed": Number("-", gt=0),
    "modal.fig7_points": Number("-", ge=2, integer=True),
    "modal.convergence_mode_counts": ListOf(Number("-", ge=1, le=60, integer=True)),
    "modal.campbell_max_rpm": Number("rpm", gt=0),
    "modal.campbell_points": Number("-", ge=2, integer=True),
    "modal.campbell_modes": Number("-", ge=1, le=10, integer=True),
    "modal.unbalance_max_rpm": Number("rpm", gt=0),
    "modal.unbalance_points": Number("-", ge=2, integer=True),
    "modal.mode_shape_count": Number("-", ge=1, le=20, integer=True),
    "modal.fit_targets_hz": ListOf(Number("Hz", gt=0), min_len=2),
    "modal.table4_speed_rpm": Number("rpm", ge=0),
    "modal.reference_points": Number("-", ge=16, le=48, integer=True),
    "modal.min_shaft_share": Number("-", gt=0, le=1),
    "modal.campbell_max_hz": Number("Hz", gt=0),
}

BEARING_RULES: dict[str, Number] = {
    "position": Number("m", ge=0),
    **{f"k{a}": Number("N/m") for a in ("xx", "xy", "yx", "yy")},
    **{f"c{a}": Number("N s/m") for a in ("xx", "xy", "yx", "yy")},
    "bxx": Number("N m/rad", ge=0),
    "byy": Number("N m/rad", ge=0),
    "capacity": Number("N", gt=0),
}


def _get(cfg: DictConfig, key: str) -> Any:
    node = OmegaConf.select(cfg, key, throw_on_missing=False, default="__absent__")
    if isinstance(node, str) and node == "__absent__":
        raise ConfigError(f"{key}: missing from the config")
    return OmegaConf.to_object(node) if isinstance(node, (DictConfig, ListConfig)) else node


def bearing_entries(cfg: DictConfig) -> dict[str, Mapping[str, Any]]:
    """Bearing stations of the ``bearing`` group: every mapping entry, keyed by name."""
    out = {k: v for k, v in OmegaConf.to_container(cfg.bearing, resolve=True).items() if isinstance(v, dict)}
    if not out:
        raise ConfigError("bearing: no bearing stations (entries like b1: {position: ..., kxx: ...})")
    return out


CONF_DIR = Path(__file__).resolve().parents[1] / "conf"
SKIP = ("defaults", "hydra")


def _leaves(node: Any, prefix: str = "") -> list[str]:
    """Dotted paths of the leaves of a config mapping (lists are leaves)."""
    if not isinstance(node, (dict, DictConfig)):
        return [prefix]
    out = []
    for k, v in node.items():
        if prefix == "" and k in SKIP:
            continue
        out += _leaves(v, f"{prefix}.{k}" if prefix else str(k))
    return out


@lru_cache(maxsize=1)
def known_keys() -> tuple[frozenset[str], frozenset[str]]:
    """Every setting tiprub reads, from the shipped configs: (dotted keys, bearing-station fields).
    The main config, every option of the rotor, bearing and rub groups, and the experiments."""
    keys: set[str] = set()
    fields = set(BEARING_RULES)
    keys.update(_leaves(OmegaConf.to_container(OmegaConf.load(CONF_DIR / "config.yaml"))))
    for group in ("rotor", "rub", "bearing"):
        for path in sorted((CONF_DIR / group).glob("*.yaml")):
            data = OmegaConf.to_container(OmegaConf.load(path)) or {}
            for k, v in data.items():
                if group == "bearing" and isinstance(v, dict):
                    fields.update(v)
                else:
                    keys.update(_leaves(v, f"{group}.{k}"))
    for path in sorted((CONF_DIR / "experiment").glob("*.yaml")):
        data = OmegaConf.to_container(OmegaConf.load(path)) or {}
        keys.update(k for k in _leaves(data) if not k.startswith("bearing."))
    return frozenset(keys), frozenset(fields)


def check_known_keys(cfg: DictConfig) -> None:
    """Reject a key no part of tiprub reads (e.g. ``+transient.stepp=1e-5``, which Hydra's ``+``
    appends without complaint), naming the closest known keys."""
    keys, fields = known_keys()
    for key in _leaves(OmegaConf.to_container(cfg, resolve=False)):
        parts = key.split(".")
        if key in keys or (parts[0] == "bearing" and len(parts) == 3 and parts[2] in fields):
            continue
        close = difflib.get_close_matches(key, sorted(keys), n=2, cutoff=0.85)
        hint = f"; did you mean {' or '.join(close)}?" if close else ""
        raise ConfigError(f"{key}: unknown key (tiprub reads no such setting){hint}")


def _check(cond: bool, msg: str) -> None:
    if not cond:
        raise ConfigError(msg)


def validate(cfg: DictConfig) -> None:
    """Raise ConfigError on the first broken rule (checked in a fixed order), or on a key that no
    part of tiprub reads."""
    check_known_keys(cfg)
    for key, rule in RULES.items():
        rule.check(key, _get(cfg, key))
    stage = _get(cfg, "stage")
    stages = [stage] if isinstance(stage, str) else stage
    _check(isinstance(stages, list) and len(stages) > 0, f"stage = {stage!r}: must be a stage name or a list of them")
    for s in stages:
        Choice(STAGES).check("stage", s)
    if "stiffness" in stages:
        _check(stages == ["stiffness"], f"stage = {stage!r}: stiffness runs alone, on an existing sweep_dir")
        from .aggregate import is_sweep

        sd = _get(cfg, "sweep_dir")
        _check(isinstance(sd, str) and is_sweep(Path(sd)),
               f"sweep_dir = {sd!r}: must be an existing sweep directory for stage=stiffness (one with "
               "multirun.yaml, or numbered job directories <num>_... holding .hydra/)")

    r = cfg.rotor
    _check(r.shaft.inner_radius < r.shaft.outer_radius,
           f"rotor.shaft.inner_radius = {r.shaft.inner_radius!r}: must be < rotor.shaft.outer_radius "
           f"= {r.shaft.outer_radius!r} [m]")
    tip = r.disk.outer_radius + r.blades.length
    _check(abs(r.blades.tip_radius - tip) <= 1e-9 * max(1.0, tip),
           f"rotor.blades.tip_radius = {r.blades.tip_radius!r}: must equal rotor.disk.outer_radius + "
           f"rotor.blades.length = {tip!r} [m] (R = r + L)")
    _check(cfg.rub.friction_dynamic <= cfg.rub.friction_static,
           f"rub.friction_dynamic = {cfg.rub.friction_dynamic!r}: must be <= rub.friction_static "
           f"= {cfg.rub.friction_static!r} [-]")

    ell = r.shaft.length
    bearings = bearing_entries(cfg)
    for name, b in bearings.items():
        unknown = sorted(set(b) - set(BEARING_RULES))
        _check(not unknown, f"bearing.{name}: unknown keys {unknown}; allowed: {', '.join(BEARING_RULES)}")
        for key, rule in BEARING_RULES.items():
            _check(key in b, f"bearing.{name}.{key}: missing")
            rule.check(f"bearing.{name}.{key}", b[key])
        _check(b["position"] <= ell,
               f"bearing.{name}.position = {b['position']!r}: must lie on the shaft, 0 <= z <= "
               f"rotor.shaft.length = {ell!r} [m]")
    for key in ("modal.unbalance_station",):
        st = _get(cfg, key)
        Choice(tuple(bearings)).check(key, st)
    tt, tr = _get(cfg, "transient.table_time"), _get(cfg, "transient.table_rpm")
    _check(len(tt) == len(tr),
           f"transient.table_rpm = {tr!r}: needs as many values as transient.table_time ({len(tt)})")
    _check(all(b > a for a, b in zip(tt, tt[1:])), f"transient.table_time = {tt!r}: must increase strictly [s]")
    _check(cfg.transient.duration / cfg.transient.step <= 5e7,
           f"transient.step = {cfg.transient.step!r}: duration / step must be <= 5e7 steps")
    for key in ("stability", "stability.parametric"):
        lo, hi = _get(cfg, f"{key}.speed_rpm_min"), _get(cfg, f"{key}.speed_rpm_max")
        _check(hi > lo, f"{key}.speed_rpm_max = {hi!r}: must be > {key}.speed_rpm_min = {lo!r} [rpm]")
    free = _get(cfg, "modal.fit_free")
    ListOf(Choice(tuple(bearings))).check("modal.fit_free", free)
    _check(not (cfg.model.blade_angles == "coleman" and cfg.model.blades == "flexible" and r.blades.count < 3),
           f"model.blade_angles = 'coleman': needs rotor.blades.count >= 3, got {r.blades.count!r}")
    _check(len(free) <= len(_get(cfg, "modal.fit_targets_hz")),
           f"modal.fit_free = {free!r}: at most as many free bearings as modal.fit_targets_hz")
