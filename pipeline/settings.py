"""The stages' own settings (config sections ``modal``, ``stability``, the display part of ``transient``,
``debug``), each a dataclass whose fields are the section's keys with their rules (``solvers.rules``),
in the units the keys name (rpm, Hz, dimensionless ratios): what to compute and show, not physics. The
physics inputs are the solvers' dataclasses (``solvers.transient.inputs``, ``solvers.rk.Integrator``);
the discretisation is ``pipeline.build.Discretisation``."""

from __future__ import annotations

from dataclasses import dataclass

from solvers.params import BLADE_ANGLE_TREATMENTS
from solvers.rules import Choice, Either, Flag, ListOf, Maybe, Number, Text, check, param
from solvers.stability import PARAMETERS as STABILITY_PARAMETERS

PARAMETRIC_KINDS = ("axial_load", "torque", "case_load")
FAULTS = ("none", "sigterm", "sigkill", "raise")


def speed_axis(s) -> list:
    """The relation of a speed axis' ends (speed_rpm_min, speed_rpm_max [rpm])."""
    return [(s.speed_rpm_max > s.speed_rpm_min, f"speed_rpm_max = {s.speed_rpm_max!r}: must be > "
             f"speed_rpm_min = {s.speed_rpm_min!r} [rpm]", ("speed_rpm_max", "speed_rpm_min"))]


def _ratios() -> ListOf:
    return ListOf(Number("-", ge=0))


@dataclass(frozen=True)
class ModalSettings:
    """The modal-check stage: the grids of Tables 2-3 and Fig. 7 (ratios to the shaft's (rho A l)_s and
    (rho A l^3)_s, non-dimensional spin), the convergence study, the Campbell diagram, the unbalance
    response (Fig. 6) at a bearing station, the mode shapes shown, Table 4's speed, the Chebyshev
    reference's points, the share of kinetic energy that makes a mode 'shaft bending', and the bearing
    fit's targets and free bearings."""

    table2_mass_ratios: tuple[float, ...] = param(rule=_ratios())
    table3_mass_ratio: float = param(rule=Number("-", ge=0))
    table3_inertia_ratios: tuple[float, ...] = param(rule=_ratios())
    fig7_mass_ratio: float = param(rule=Number("-", ge=0))
    fig7_polar_ratio: float = param(rule=Number("-", ge=0))
    fig7_inertia_ratio: float = param(rule=Number("-", ge=0))
    fig7_max_speed: float = param(rule=Number("-", gt=0))
    fig7_points: int = param(rule=Number("-", ge=2, le=1000, integer=True))
    convergence_mode_counts: tuple[int, ...] = param(rule=ListOf(Number("-", ge=1, le=60, integer=True)))
    campbell_max_rpm: float = param(rule=Number("rpm", gt=0))
    campbell_points: int = param(rule=Number("-", ge=2, le=2000, integer=True))
    campbell_modes: int = param(rule=Number("-", ge=1, le=10, integer=True))
    campbell_max_hz: float = param(rule=Number("Hz", gt=0))
    unbalance_max_rpm: float = param(rule=Number("rpm", gt=0))
    unbalance_points: int = param(rule=Number("-", ge=2, le=100000, integer=True))
    unbalance_station: str = param(rule=Text())
    mode_shape_count: int = param(rule=Number("-", ge=1, le=20, integer=True))
    table4_speed_rpm: float = param(rule=Number("rpm", ge=0))
    reference_points: int = param(rule=Number("-", ge=16, le=48, integer=True))
    min_shaft_share: float = param(rule=Number("-", gt=0, le=1))
    fit_targets_hz: tuple[float, ...] = param(rule=ListOf(Number("Hz", gt=0), min_len=2))
    fit_free: tuple[str, ...] = param(rule=ListOf(Text(), min_len=0))
    critical_max_rpm: float | str = param("auto", Either((Choice(("auto",)), Number("rpm", gt=0))))

    def __post_init__(self) -> None:
        check(self)

    def relations(self):
        return [(len(self.fit_free) <= len(self.fit_targets_hz),
                 f"fit_free = {list(self.fit_free)!r}: at most as many free bearings as fit_targets_hz",
                 ("fit_free", "fit_targets_hz"))]


@dataclass(frozen=True)
class ParametricSettings:
    """Parametric (Mathieu-Hill) instability: psi(t) = cos(q Omega t) of an axial load [N] or torque
    [N m] on the shaft (rigid blades), or a case load F_max cos(N_c Omega t) [N] on one blade; the
    amplitudes, the speed axis, the harmonic balance's half-harmonics (at least ``harmonics``, at most
    ``max_harmonics``), the undamped shaft modes kept, and the speeds checked by Floquet multipliers."""

    kind: str = param(rule=Choice(PARAMETRIC_KINDS))
    order: float = param(rule=Number("-", gt=0))
    case_modes: float = param(rule=Number("-", gt=0))
    amplitudes: tuple[float, ...] = param(rule=ListOf(Number("-")))
    speed_rpm_min: float = param(rule=Number("rpm", ge=0))
    speed_rpm_max: float = param(rule=Number("rpm", gt=0))
    speed_points: int = param(rule=Number("-", ge=2, le=2000, integer=True))
    reduced_modes: int = param(rule=Number("-", ge=1, le=100, integer=True))
    harmonics: int = param(rule=Number("-", ge=1, le=40, integer=True))
    max_harmonics: int = param(rule=Number("-", ge=1, le=200, integer=True))
    floquet_checks: int = param(rule=Number("-", ge=0, le=100, integer=True))

    def __post_init__(self) -> None:
        check(self)

    def relations(self):
        return speed_axis(self)


@dataclass(frozen=True)
class StabilitySettings:
    """The stability map: the blade-angle treatment of its eigen-analysis, the parameter it varies
    (``STABILITY_PARAMETERS``) and its values, the speed axis, the modes tracked, the 360 deg rub's
    K_rub [N/m] and mu when the other of the two is varied and the tips' interference with its lining [m];
    ``parametric`` is its own section."""

    blade_angles: str = param(rule=Choice(BLADE_ANGLE_TREATMENTS))
    parameter: str = param(rule=Choice(tuple(STABILITY_PARAMETERS)))
    parameter_values: tuple[float, ...] = param(rule=ListOf(Number("-")))
    speed_rpm_min: float = param(rule=Number("rpm", ge=0))
    speed_rpm_max: float = param(rule=Number("rpm", gt=0))
    speed_points: int = param(rule=Number("-", ge=2, le=2000, integer=True))
    modes: int = param(rule=Number("-", ge=1, le=100, integer=True))
    rub_stiffness: float = param(rule=Number("N/m", ge=0))
    rub_friction: float = param(rule=Number("-", ge=0))
    rub_interference: float = param(rule=Number("m", ge=0, le=0.1))
    parametric: ParametricSettings | None = param(None, None, config=False)

    def __post_init__(self) -> None:
        check(self)

    def relations(self):
        return speed_axis(self)


@dataclass(frozen=True)
class TransientDisplay:
    """What the transient stage shows besides its tables: frames of the 3D replay in transient.rrd and the
    magnification of the shaft's displacement in its main view."""

    replay_frames: int = param(rule=Number("-", ge=2, le=100000, integer=True))
    #: the shaft's and disk's displacement times this in the replay's main view (true scale beside it)
    replay_magnification: float = param(rule=Number("-", ge=1, le=1000))

    def __post_init__(self) -> None:
        check(self)


@dataclass(frozen=True)
class DebugSettings:
    """Fault injection for the fault-tolerance tests: ``fault`` at ``fault_at`` of the transient's
    duration, in the sweep job ``fault_job`` only (None: every job); ``skip_step_check``: run a fixed
    integrator.step beyond the method's stability limit (the run then fails as numerically unstable)."""

    fault: str = param(rule=Choice(FAULTS))
    fault_at: float = param(rule=Number("-", ge=0, le=1))
    fault_job: int | None = param(rule=Maybe(Number("-", ge=0, integer=True)))
    skip_step_check: bool = param(False, Flag())

    def __post_init__(self) -> None:
        check(self)
