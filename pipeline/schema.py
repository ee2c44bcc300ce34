"""Validation of a composed config before any work: every error names the key, the value and the rule.

Each section's rules live with the dataclass it builds (``SECTIONS``: the rub case, the speed law, the
integrator, the run options and blade loss, the discretisation, the stages' settings) and are checked
by building it; the rotor's are in ``pipeline.build`` (``ROTOR_RULES``, ``BEARING_RULES``). This module
keeps the job's own keys (``stage``, ``clearance``, ...), the rules that relate sections, the check of
unknown keys (Hydra rejects most, but appends a key given with ``+``), and the keys of earlier versions
(``RENAMED``: an old key fails with a message naming the new one, on the command line and in a config
file alike)."""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, ListConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from solvers import transient
from solvers.rk import Integrator
from solvers.rules import Choice, Flag, InputError, ListOf, Number, config_fields, from_mapping
from solvers.transient.run import MAX_STEPS

from .build import (
    BEARING_RULES,
    DISK_RULES,
    ROTOR_RULES,
    SECTION_RULES,
    UNIFORM_SHAFT_RULES,
    Discretisation,
    bearing_entries,
    has_blade_row,
    has_sections,
    named_entries,
    section,
    transient_setup_from,
)
from .settings import DebugSettings, ModalSettings, ParametricSettings, StabilitySettings, TransientDisplay

STAGES = ("modal", "stability", "transient", "stiffness")

#: a config value that breaks a rule (the solvers' InputError: their inputs check themselves)
ConfigError = InputError


@dataclass(frozen=True)
class Renamed:
    """Where a key of an earlier version went: its new key (or the config group that replaced it), a
    note (a unit, an option to choose); ``removed`` when nothing takes its place."""

    key: str
    note: str = ""
    removed: bool = False

    def message(self, old: str) -> str:
        if self.removed:
            return f"{old}: removed; {self.note}"
        if "." not in self.key:
            return f"{old}: replaced by the config group {self.key}: choose {self.key}=<option>{self.note}"
        return f"{old}: renamed {self.key}" + (f" ({self.note})" if self.note else "")


_SPEEDS = " (" + " | ".join(transient.SPEED_PROFILES) + ")"

#: old key -> its new home (version 0.1 before the inputs became config groups, issue 12)
RENAMED: dict[str, Renamed] = {
    "transient.step": Renamed("integrator.step", "[s]"),
    "transient.method": Renamed("integrator.method", "or choose integrator=rk4 | rk6"),
    "transient.penalty_stiffness": Renamed("rub.case_stiffness", "[N/m^e]"),
    "transient.penalty_exponent": Renamed("rub.case_exponent"),
    "transient.penalty_damping": Renamed("rub.case_damping", "[N s/m]"),
    "rub.penalty_stiffness": Renamed("rub.case_stiffness", "[N/m^e], the case's local stiffness at one tip"),
    "rub.penalty_exponent": Renamed("rub.case_exponent"),
    "rub.penalty_damping": Renamed("rub.case_damping", "[N s/m]"),
    "transient.friction_velocity": Renamed("rub.friction_velocity", "[m/s]"),
    "transient.stribeck_velocity": Renamed("rub.stribeck_velocity", "[m/s]"),
    "transient.speed_profile": Renamed("speed", _SPEEDS),
    "transient.deceleration_rpm_per_s": Renamed("speed.deceleration", "[rpm/s]"),
    "transient.time_constant": Renamed("speed.time_constant", "[s]"),
    "transient.table_time": Renamed("speed.table_time", "[s]"),
    "transient.table_rpm": Renamed("speed.table_speed", "[rpm]"),
    "transient.gas_torque": Renamed("speed.gas_torque", "[N m]"),
    "transient.drive_torque": Renamed("speed.drive_torque", "[N m]"),
    "transient.min_rpm": Renamed("speed.min_speed", "[rpm]"),
    "transient.spin_reaction": Renamed("speed.spin_reaction"),
    "transient.loss_angle_deg": Renamed("transient.loss_angle", "[deg]"),
    "model.root_slope": Renamed("rotor.root", "the root condition is the rotor's: model.root_slope=clamped is "
                                "rotor.root=guided, free is rotor.root=free (clamped and pinned also)"),
    "rub.full_circumference": Renamed("rub.filler_gap", "a 360 deg rub is a lining in interference with every tip, "
                                      "rub.filler_gap < 0 (rub=full_360)", removed=True),
}

#: config section -> the inputs built from it (each checks its own keys)
SECTIONS: dict[str, tuple[type, ...]] = {
    "rub": (transient.RubCase,),
    "speed": (transient.SpeedProfile,),
    "integrator": (Integrator,),
    "transient": (transient.RunOptions, transient.BladeLoss, TransientDisplay),
    "model": (Discretisation,),
    "modal": (ModalSettings,),
    "stability": (StabilitySettings,),
    "stability.parametric": (ParametricSettings,),
    "debug": (DebugSettings,),
}

#: the job's own keys
JOB_RULES: dict[str, Any] = {
    "clearance": Number("cm", ge=0, le=1000),
    "fit_bearings": Flag(),
    "resume": Flag(),
}


def unit_of(key: str) -> str:
    """The unit of a config key as its rule states it (``clearance``: cm, ``rotor.speed_rpm``: rpm,
    ``bearing.b2.kxx``: N/m, ``rub.case_stiffness``: N/m, ...); '-' for a choice, a flag, a group option
    or a key without a number's rule."""
    key = key.lstrip("+~")
    rule = JOB_RULES.get(key) or ROTOR_RULES.get(key) or UNIFORM_SHAFT_RULES.get(key)
    parts = key.split(".")
    if rule is None and len(parts) == 3 and parts[0] == "bearing":
        rule = BEARING_RULES.get(parts[2])
    if rule is None:
        rule = entry_field_rule(parts)
    if rule is None:
        prefix = max((p for p in SECTIONS if key.startswith(p + ".")), key=len, default=None)
        name = key[len(prefix) + 1:] if prefix else None
        for cls in SECTIONS.get(prefix, ()):
            rule = next((f.metadata["rule"] for f in config_fields(cls) if f.name == name), None) or rule
    rule = getattr(rule, "item", rule)  # a list of numbers: its items' unit
    for option in getattr(rule, "rules", ()):  # 'auto' or a number: the number's unit
        rule = option if hasattr(option, "unit") else rule
    return getattr(rule, "unit", None) or "-"


#: the rotor's named entries: (the mapping's dotted key, the rules of an entry's fields)
ENTRIES = (("rotor.shaft.sections", SECTION_RULES), ("rotor.disks", DISK_RULES))


def entry_field_rule(parts: list[str]) -> Any:
    """The rule of a named entry's field (``rotor.disks.<name>.mass``, ``rotor.shaft.sections.<name>.end``), or
    None."""
    for key, rules in ENTRIES:
        depth = key.count(".") + 1
        if len(parts) == depth + 2 and ".".join(parts[:depth]) == key:
            return rules.get(parts[-1])
    return None


def _get(cfg: DictConfig, key: str) -> Any:
    node = OmegaConf.select(cfg, key, throw_on_missing=False, default="__absent__")
    if isinstance(node, str) and node == "__absent__":
        raise ConfigError(f"{key}: missing from the config", [key])
    return OmegaConf.to_object(node) if isinstance(node, (DictConfig, ListConfig)) else node


CONF_DIR = Path(__file__).resolve().parents[1] / "conf"
SKIP = ("defaults", "hydra")
GROUPS = ("rotor", "rub", "bearing", "speed", "integrator")
#: the config files tiprub ships (conf/<group>/<name>.yaml): the keys it reads are theirs, not those of a file
#: of your own beside them, whose misspelled key would otherwise count as known
SHIPPED = {
    "rotor": ("overhung_fan", "sinha_fan"),
    "rub": ("air_gap", "filler_10", "filler_20", "filler_5", "full_360", "none"),
    "bearing": ("damped", "damped_paper", "overhung_fan", "rolling_element", "rolling_element_paper", "squeeze_film"),
    "speed": ("constant", "constant_deceleration", "exponential", "table", "torque_balance"),
    "integrator": ("cd", "dp54", "rk4", "rk43", "rk6"),
    "experiment": ("clearance_study", "converged", "filler_study", "full_rub", "paper"),
}


def shipped(group: str) -> list[Path]:
    """The shipped files of a config group."""
    return [CONF_DIR / group / f"{name}.yaml" for name in SHIPPED[group]]


def _leaves(node: Any, prefix: str = "") -> list[str]:
    """Dotted paths of the leaves of a config mapping (lists are leaves)."""
    if not isinstance(node, (dict, DictConfig)):
        return [prefix]
    out = []
    for k, v in node.items():
        if prefix == "" and k in SKIP or k == "defaults":
            continue
        out += _leaves(v, f"{prefix}.{k}" if prefix else str(k))
    return out


@lru_cache(maxsize=1)
def known_keys() -> tuple[frozenset[str], frozenset[str]]:
    """Every setting tiprub reads, from the shipped configs (``SHIPPED``): (dotted keys, bearing-station fields).
    The main config, every shipped option of the config groups, and the shipped experiments."""
    keys: set[str] = set()
    fields = set(BEARING_RULES)
    keys.update(_leaves(OmegaConf.to_container(OmegaConf.load(CONF_DIR / "config.yaml"))))
    keys.add("rotor.blades")  # null: a rotor without a blade row
    for group in GROUPS:
        for path in shipped(group):
            data = OmegaConf.to_container(OmegaConf.load(path)) or {}
            if "@package _global_" in path.read_text().split("\n", 1)[0]:  # a rotor that sets other sections too
                keys.update(k for k in _leaves(data) if not k.startswith("bearing."))
                continue
            for k, v in data.items():
                if k == "defaults":
                    continue
                if group == "bearing" and isinstance(v, dict):
                    fields.update(v)
                else:
                    keys.update(_leaves(v, f"{group}.{k}"))
    for path in shipped("experiment"):
        data = OmegaConf.to_container(OmegaConf.load(path)) or {}
        keys.update(k for k in _leaves(data) if not k.startswith("bearing."))
    return frozenset(keys), frozenset(fields)


def renamed_key(key: str) -> str | None:
    """The message for an old key (or a key under an old section), None for a current one."""
    for old, new in RENAMED.items():
        if key == old or key.startswith(old + "."):
            return new.message(old)
    return None


def check_overrides(overrides: Iterable[str]) -> None:
    """Refuse command-line overrides (``key=value``, ``+key=...``, ``~key``) of an old key, naming its new
    home: Hydra itself would fail on them with 'not in struct' before tiprub sees the config."""
    for item in overrides:
        key = item.lstrip("+~").split("=", 1)[0]
        message = renamed_key(key)
        if message is not None and "/" not in key:
            raise ConfigError(message, [key])


def check_known_keys(cfg: DictConfig) -> None:
    """Reject a key no part of tiprub reads (e.g. ``+transient.stepp=1e-5``, which Hydra's ``+``
    appends without complaint) naming the closest known keys, and an old key naming its new home."""
    keys, fields = known_keys()
    for key in _leaves(OmegaConf.to_container(cfg, resolve=False)):
        parts = key.split(".")
        if key in keys or (parts[0] == "bearing" and len(parts) == 3 and parts[2] in fields) \
                or entry_field_rule(parts) is not None:
            continue
        message = renamed_key(key)
        if message is not None:
            raise ConfigError(message, [key])
        close = difflib.get_close_matches(key, sorted(keys), n=2, cutoff=0.85)
        hint = f"; did you mean {' or '.join(close)}?" if close else ""
        raise ConfigError(f"{key}: unknown key (tiprub reads no such setting){hint}", [key])


def _check(cond: bool, msg: str) -> None:
    if not cond:
        raise ConfigError(msg)


def check_sections(cfg: DictConfig) -> None:
    """Build every input of ``SECTIONS`` from its section (each checks its own rules)."""
    for name, inputs in SECTIONS.items():
        data = section(cfg, name)
        for cls in inputs:
            extra = {"clearance": 0.0} if cls is transient.RubCase else {}
            from_mapping(cls, data, f"{name}.", **extra)


def stages_of(cfg: DictConfig) -> list[str]:
    """The stages a job runs, in order."""
    stage = _get(cfg, "stage")
    stages = [stage] if isinstance(stage, str) else stage
    _check(isinstance(stages, list) and len(stages) > 0, f"stage = {stage!r}: must be a stage name or a list of them")
    for s in stages:
        Choice(STAGES).check("stage", s)
    _check(len(set(stages)) == len(stages), f"stage = {stage!r}: each stage at most once")
    return stages


def check_stiffness_stage(cfg: DictConfig, stages: list[str]) -> None:
    """stage=stiffness runs alone, on an existing sweep directory."""
    if "stiffness" not in stages:
        return
    _check(stages == ["stiffness"], f"stage = {stages!r}: stiffness runs alone, on an existing sweep_dir")
    from .aggregate import is_sweep

    sd = _get(cfg, "sweep_dir")
    _check(isinstance(sd, str) and is_sweep(Path(sd)),
           f"sweep_dir = {sd!r}: must be an existing sweep directory for stage=stiffness (one with "
           "multirun.yaml, or numbered job directories <num>_... holding .hydra/)")


def check_rotor(cfg: DictConfig) -> dict[str, Any]:
    """The rotor's rules, its relations, and its bearing stations; returns the stations."""
    blades = OmegaConf.select(cfg, "rotor.blades", default="__absent__")
    _check(not (isinstance(blades, str) and blades == "__absent__"),
           "rotor.blades: missing from the config: give the blade row's mapping (count, mass, ...), or null for a "
           "rotor without one")
    _check(blades is None or isinstance(blades, DictConfig),
           f"rotor.blades = {blades!r}: must be the blade row's mapping (count, mass, ...) or null (no blade row)")
    for key, rule in ROTOR_RULES.items():
        if blades is not None or not key.startswith("rotor.blades."):
            rule.check(key, _get(cfg, key))
    r = cfg.rotor
    length = check_shaft(cfg)
    if blades is not None:
        tip = r.disk.outer_radius + r.blades.length
        _check(abs(r.blades.tip_radius - tip) <= 1e-9 * max(1.0, tip),
               f"rotor.blades.tip_radius = {r.blades.tip_radius!r}: must equal rotor.disk.outer_radius + "
               f"rotor.blades.length = {tip!r} [m] (R = r + L)")
    position = OmegaConf.select(cfg, "rotor.disk.position")
    if position is not None:
        Number("m", ge=0).check("rotor.disk.position", position)
        on_shaft("rotor.disk.position", position, length)
    for name, d in named_entries(cfg, "rotor.disks").items():
        check_entry(f"rotor.disks.{name}", d, DISK_RULES, optional=("axial_offset",))
        on_shaft(f"rotor.disks.{name}.position", d["position"], length)
    bearings = bearing_entries(cfg)
    for name, b in bearings.items():
        check_entry(f"bearing.{name}", b, BEARING_RULES)
        on_shaft(f"bearing.{name}.position", b["position"], length)
    check_bearing_stations(bearings)
    check_support(str(r.root), bearings)
    return bearings


def on_shaft(key: str, z: float, length: tuple[float, str]) -> None:
    """z [m] on the shaft, 0 <= z <= its length (the value and the key that sets it)."""
    _check(0.0 <= z <= length[0], f"{key} = {z!r}: must lie on the shaft, 0 <= z <= {length[1]} = {length[0]!r} [m]")


def check_entry(key: str, entry: dict[str, Any], rules: dict[str, Number], optional: tuple[str, ...] = ()) -> None:
    """A named entry (a bearing station, a shaft section, a disk): no unknown field, every field given (but the
    ``optional`` ones) and within its rule."""
    unknown = sorted(set(entry) - set(rules) - {"name"})
    _check(not unknown, f"{key}: unknown keys {unknown}; allowed: {', '.join(rules)}")
    for field, rule in rules.items():
        if field in optional and field not in entry:
            continue
        _check(field in entry, f"{key}.{field}: missing")
        rule.check(f"{key}.{field}", entry[field])


def check_shaft(cfg: DictConfig) -> tuple[float, str]:
    """The shaft: one tube (the uniform keys) or sections end to end from z = 0 (``rotor.shaft.sections``), each
    with r_i < r_o; returns its length [m] and the key that sets it."""
    uniform = [k for k in UNIFORM_SHAFT_RULES if OmegaConf.select(cfg, k) is not None]
    if not has_sections(cfg):
        for key, rule in UNIFORM_SHAFT_RULES.items():
            rule.check(key, _get(cfg, key))
        tubes = {"rotor.shaft": (cfg.rotor.shaft.inner_radius, cfg.rotor.shaft.outer_radius)}
        length = (float(cfg.rotor.shaft.length), "rotor.shaft.length")
    else:
        _check(not uniform, f"{(uniform or [''])[0]}: give the shaft either as rotor.shaft.sections or as one "
               "tube (length, outer_radius, inner_radius, density, youngs_modulus), not both")
        sections = named_entries(cfg, "rotor.shaft.sections")
        _check(len(sections) > 0, "rotor.shaft.sections: no section (entries like s1: {start: 0.0, end: ..., "
               "outer_radius: ..., inner_radius: ..., density: ..., youngs_modulus: ...})")
        tubes, end, previous = {}, 0.0, None
        for name, sec in sections.items():
            key = f"rotor.shaft.sections.{name}"
            check_entry(key, sec, SECTION_RULES)
            where = "the shaft's root, z = 0" if previous is None else f"the end of {previous} = {end!r} m"
            _check(abs(sec["start"] - end) <= 1e-9 * max(1.0, end),
                   f"{key}.start = {sec['start']!r}: must equal {where} (sections run end to end, no gap and no "
                   "overlap, in the order given)")
            _check(sec["end"] > sec["start"], f"{key}.end = {sec['end']!r}: must be > {key}.start = "
                   f"{sec['start']!r} [m]")
            tubes[key], end, previous = (sec["inner_radius"], sec["outer_radius"]), float(sec["end"]), key
        length = (end, f"{previous}.end")
    for key, (inner, outer) in tubes.items():
        _check(inner < outer, f"{key}.inner_radius = {inner!r}: must be < {key}.outer_radius = {outer!r} [m]")
    return length


def check_bearing_stations(bearings: dict[str, Any]) -> None:
    """No two bearings at one z (one station's stiffness is one bearing's: merge them)."""
    seen: dict[float, str] = {}
    for name, b in bearings.items():
        z = float(b["position"])
        other = next((n for zz, n in seen.items() if abs(zz - z) <= 1e-9 * max(1.0, abs(z))), None)
        _check(other is None, f"bearing.{name}.position = {z!r}: bearing.{other} is at the same z (two bearings at "
               "one station: give their sum as one bearing)")
        seen[z] = name


def check_support(root: str, bearings: dict[str, Any]) -> None:
    """A rotor that is not clamped at its root needs bearings that hold it: a guided root (its slope held) at
    least one bearing with stiffness; a pinned root (its deflection held) one off z = 0 or a moment stiffness
    at the root; a free root two at different z, or one with a moment stiffness."""
    def stiff(b: dict[str, Any]) -> bool:
        return b["kxx"] > 0 and b["kyy"] > 0

    def moment(b: dict[str, Any]) -> bool:
        return b["bxx"] > 0 and b["byy"] > 0

    held = [b for b in bearings.values() if stiff(b)]
    stations = {round(float(b["position"]), 9) for b in held}
    holds = {"clamped": True, "guided": len(held) >= 1,
             "pinned": any(b["position"] > 0 for b in held) or any(moment(b) for b in bearings.values()),
             "free": len(stations) >= 2 or any(stiff(b) and moment(b) for b in bearings.values())}[root]
    need = {"guided": "at least one bearing with kxx, kyy > 0",
            "pinned": "a bearing with kxx, kyy > 0 at z > 0 (or bxx, byy > 0)",
            "free": "bearings with kxx, kyy > 0 at two stations (or one with bxx, byy > 0 too)"}.get(root, "")
    _check(holds, f"rotor.root = {root!r}: the bearings do not hold the rotor (no support): a {root} root needs "
           f"{need}, or rotor.root=clamped")


def check_relations(cfg: DictConfig, stages: list[str], bearings: dict[str, Any]) -> None:
    """The rules that relate sections."""
    Choice(tuple(bearings)).check("modal.unbalance_station", _get(cfg, "modal.unbalance_station"))
    ListOf(Choice(tuple(bearings)), min_len=0).check("modal.fit_free", _get(cfg, "modal.fit_free"))
    if not has_blade_row(cfg):
        check_bladeless(cfg, stages)
        return
    count = cfg.rotor.blades.count
    _check(not (cfg.model.blade_angles == "coleman" and cfg.model.blades == "flexible" and count < 3),
           f"rotor.blades.count = {count!r}: model.blade_angles = 'coleman' needs >= 3 blades (or model.blade_angles="
           "frozen)")
    _check(not ("transient" in stages and cfg.model.blades == "rigid" and cfg.model.blade_model == "exact"),
           "model.blade_model = 'exact' with model.blades = 'rigid': the exact blade is a flexible one; use "
           "model.blade_model=modal with rigid blades")
    loss, duration = cfg.transient.loss_time, cfg.transient.duration
    _check(not ("transient" in stages and cfg.transient.blade_loss and loss >= duration),
           f"transient.loss_time = {loss!r}: must be < transient.duration = {duration!r} [s] (the blade is lost "
           "during the run)")
    _check(not ("transient" in stages and count < 3),
           f"rotor.blades.count = {count!r}: the transient needs >= 3 blades (its steady initial state is solved in "
           "multi-blade coordinates)")
    _check(not ("stability" in stages and cfg.stability.blade_angles == "coleman" and count < 3),
           f"rotor.blades.count = {count!r}: stability.blade_angles = 'coleman' needs >= 3 blades (or "
           "stability.blade_angles=frozen)")


def check_bladeless(cfg: DictConfig, stages: list[str]) -> None:
    """A rotor without a blade row (``rotor.blades: null``): nothing may ask for blades or their tips."""
    needs = "this rotor has no blade row (rotor.blades: null)"
    if "transient" in stages:
        _check(not cfg.rub.casing, f"rub.casing = true: {needs}, so no tip can touch a case; use rub=none")
        _check(not cfg.transient.blade_loss, f"transient.blade_loss = true: {needs}, so no blade can be lost; use "
               "transient.blade_loss=false (the rotor's own unbalance from the start)")
        _check(cfg.model.blade_model == "modal", f"model.blade_model = {cfg.model.blade_model!r}: {needs}")
    if "stability" in stages:
        parameter, kind = cfg.stability.parameter, cfg.stability.parametric.kind
        _check(parameter not in ("friction", "rub_stiffness"),
               f"stability.parameter = {parameter!r}: the 360 deg rub acts on the blade tips, and {needs}")
        _check(kind != "case_load", f"stability.parametric.kind = {kind!r}: the case load acts on a blade, and {needs}")


def check_basis(cfg: DictConfig) -> None:
    """The shaft basis can be built for this rotor (the spline basis needs enough functions for its joins)."""
    from .build import discretisation_from, rotor_from

    try:
        discretisation_from(cfg).shaft_basis_for(rotor_from(cfg))
    except ValueError as err:
        raise ConfigError(f"model.shaft_modes = {cfg.model.shaft_modes!r}: {err}", ["model.shaft_modes"]) from err


def check_step(cfg: DictConfig, stages: list[str]) -> None:
    """The transient's step (``solvers.transient.stepping``): a fixed integrator.step beyond the method's
    stability limit for the model is refused (unless debug.skip_step_check), and with the step fixed or
    chosen, the run has 1 to ``transient.run.MAX_STEPS`` steps and no more decimation than steps."""
    if "transient" not in stages:
        return
    choice = transient_setup_from(cfg).step(check=not cfg.debug.skip_step_check)
    h, duration = choice.step, cfg.transient.duration
    kind = "step ceiling" if choice.adaptive else "step"
    given = "integrator.step (the step ceiling)" if choice.adaptive else "integrator.step"
    what = given if not choice.automatic else f"the {kind} chosen for the model ({h:.3g} s)"
    worst, worst_what = h, what
    if choice.adaptive and choice.contact_step < h:  # the whole run with a tip on the case, at most
        worst = choice.contact_step
        worst_what = f"the step ceiling chosen for the model while a tip touches the case ({worst:.3g} s)"
    _check(duration / worst <= MAX_STEPS, f"transient.duration = {duration!r}: more than {MAX_STEPS:.0e} steps of "
           f"{worst_what} (the model's fastest mode needs that step: a stiffer case, rub.case_stiffness, or bearing "
           "asks for a smaller one)")
    steps = round(duration / h)
    _check(steps >= 1, f"transient.duration = {duration!r}: shorter than half a step ({what} = {h!r} s): a run of "
           "no step")
    _check(cfg.transient.decimate <= steps, f"transient.decimate = {cfg.transient.decimate!r}: must be <= the run's "
           f"{steps} steps (transient.duration / {what})")


def validate(cfg: DictConfig) -> None:
    """Raise ConfigError on the first broken rule (checked in a fixed order), on a key that no part of
    tiprub reads, on a key of an earlier version, or on a config that does not compose into values (a
    section removed with ``~``, an interpolation that does not resolve), naming the key."""
    try:
        OmegaConf.to_container(cfg, resolve=True)
        check_config(cfg)
    except OmegaConfBaseException as err:
        key = getattr(err, "full_key", None) or "the config"
        reason = " ".join(str(err).splitlines()[0].split())
        raise ConfigError(f"{key}: {reason}", [key]) from err


def check_config(cfg: DictConfig) -> None:
    """``validate``'s rules, in order, on a config whose values resolve."""
    check_known_keys(cfg)
    for key, rule in JOB_RULES.items():
        rule.check(key, _get(cfg, key))
    stages = stages_of(cfg)
    check_stiffness_stage(cfg, stages)
    bearings = check_rotor(cfg)
    check_sections(cfg)
    check_relations(cfg, stages, bearings)
    check_basis(cfg)
    check_step(cfg, stages)
