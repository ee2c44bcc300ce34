"""Stability-map stage (Section 6, Eqs. 38-45, Fig. 16): log-decrement maps over speed and one
parameter with tracked modes, root-found stability boundaries, parametric (Mathieu-Hill) regions
by harmonic balance with Floquet checks. Writes stability_map, boundaries, parametric Parquet
tables and stability.rrd."""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np
import pandas as pd

from solvers import stability
from solvers.blades import blade_forms, no_blade_forms
from solvers.params import Rotor
from solvers.stability import NEUTRAL_GROWTH_RATE

from ..build import (
    RPM,
    Discretisation,
    blade_basis_for,
    discretisation_from,
    grid_rpm,
    linear_model,
    modal_settings_from,
    rotor_from,
    rub_case_from,
    stability_settings_from,
)
from ..context import Job
from ..progress import Progress
from ..settings import ParametricSettings, StabilitySettings
from ..views.stability import record

log = logging.getLogger(__name__)


def map_models(rotor: Rotor, disc: Discretisation, s: StabilitySettings, complete: bool = True) -> stability.MapModels:
    """The models of the map: the configured rotor model with the varied parameter (and the 360 deg rub
    with the complete tip position, or the paper's gap)."""
    return stability.MapModels(rotor=rotor, assemble=lambda r: linear_model(r, disc), parameter=s.parameter,
                               rub_stiffness=s.rub_stiffness, rub_friction=s.rub_friction,
                               rub_interference=s.rub_interference, rub_complete=complete)


def track_rows(name: str, value: float, speeds: np.ndarray, tr: stability.TrackedModes) -> list[dict]:
    """One row per speed and tracked mode of the map at one parameter value."""
    rows = []
    for i, w in enumerate(speeds):
        for k in range(tr.frequency.shape[1]):
            rows.append({"parameter": name, "value": value, "speed_rpm": float(grid_rpm(w)), "mode": k + 1,
                         "frequency_hz": tr.frequency[i, k], "real_part": tr.eigenvalues[i, k].real,
                         "log_decrement": tr.log_decrement[i, k], "whirl": tr.whirl[i, k],
                         "family": "forward" if tr.whirl[i, k] >= 0 else "backward",
                         "shaft_share": tr.shaft_share[i, k], "min_log_decrement": tr.min_all[i],
                         "min_log_decrement_damped": tr.min_damped[i], "neutral_modes": int(tr.neutral[i])})
    return rows


def speed_boundaries(name: str, value: float, model, speeds: np.ndarray, dmin: np.ndarray) -> list[dict]:
    """Where the damped modes' least log decrement crosses 0 along speed, at one parameter value."""
    def f(w: float) -> float:
        return stability.min_log_decrement(model, w, damped_only=True)

    return [{"parameter": name, "value": value, "axis": "speed", "speed_rpm": root / RPM, "parameter_value": value,
             "kind": kind} for root, kind in stability.boundaries(f, speeds, dmin)]


def parameter_boundaries(models: stability.MapModels, values: list[float], speeds: np.ndarray,
                         dmin: np.ndarray) -> list[dict]:
    """Where the damped modes' least log decrement crosses 0 along the parameter, at each speed."""
    rows = []
    for i, w in enumerate(speeds):
        def g(v: float, w=w) -> float:
            return stability.min_log_decrement(models.at(v), w, damped_only=True)

        for root, kind in stability.boundaries(g, values, dmin[:, i], xtol=1e-8):
            rows.append({"parameter": models.parameter, "value": root, "axis": "parameter",
                         "speed_rpm": float(grid_rpm(w)), "parameter_value": root, "kind": kind})
    return rows


def stability_map(job: Job, s: StabilitySettings, models: stability.MapModels, min_shaft_share: float) -> dict:
    """The map over speed and the parameter (tracked modes, least log decrements) and its boundaries;
    returns what the recording shows."""
    speeds = np.linspace(s.speed_rpm_min, s.speed_rpm_max, s.speed_points) * RPM
    values = list(s.parameter_values)
    rows, brows, tracks = [], [], {}
    dmin = np.zeros((len(values), speeds.size))  # least log decrement of the damped modes (boundaries, rrd)
    for iv, value in enumerate(values):
        model = models.at(value)
        tr = stability.track(lambda w, model=model: model, speeds, s.modes, min_shaft_share)
        tracks[value] = tr
        dmin[iv] = tr.min_damped
        rows += track_rows(s.parameter, value, speeds, tr)
        brows += speed_boundaries(s.parameter, value, model, speeds, dmin[iv])
    if len(values) > 1:
        brows += parameter_boundaries(models, values, speeds, dmin)
    write_map(job, s, pd.DataFrame(rows),
              pd.DataFrame(brows, columns=["parameter", "value", "axis", "speed_rpm", "parameter_value", "kind"]))
    return {"speeds": speeds, "values": values, "dmin": dmin, "tracks": tracks, "boundaries": len(brows)}


def write_map(job: Job, s: StabilitySettings, df: pd.DataFrame, bdf: pd.DataFrame) -> None:
    unit = stability.PARAMETERS[s.parameter]
    job.table("stability_map", df, units={"parameter": "-", "value": unit, "speed_rpm": "rpm", "mode": "-",
                                          "frequency_hz": "Hz", "real_part": "1/s", "log_decrement": "-",
                                          "whirl": "-", "family": "-", "shaft_share": "-",
                                          "min_log_decrement": "-", "min_log_decrement_damped": "-",
                                          "neutral_modes": "-"},
              description=f"Log decrement (Eq. 44) of the {s.modes} lowest modes, tracked along speed by "
                          f"eigenvector matching, for each value of {s.parameter}; one row per grid point and mode; "
                          "min_log_decrement is the least over all modes; min_log_decrement_damped the least over "
                          "the modes that are not neutral (|delta| > 1e-8; 0 if all are), which the boundaries and "
                          "the recording's map use; neutral_modes counts the undamped ones (e.g. blade modes no "
                          "damping reaches).",
              extra={"parameter": s.parameter})
    job.table("boundaries", bdf, units={"parameter": "-", "value": unit, "axis": "-", "speed_rpm": "rpm",
                                        "parameter_value": unit, "kind": "-"},
              description="Stability boundaries (least log decrement of the damped modes = 0) located by Brent's "
                          "method between grid points, along speed for each parameter value and along the "
                          "parameter at each speed.")


def parametric_problem(rotor: Rotor, disc: Discretisation, p: ParametricSettings) -> stability.Parametric:
    """The parametric excitation of the settings: the shaft model with rigid blades reduced to its
    lowest undamped modes, or one blade."""
    model = linear_model(rotor, replace(disc, blades="rigid"))
    return stability.Parametric(
        kind=p.kind, model=model, basis=stability.modal_reduction(model.mass, model.stiffness, p.reduced_modes),
        forms=blade_forms(rotor.blades, blade_basis_for(disc, rotor)) if rotor.has_blades else no_blade_forms(),
        order=p.order, case_modes=p.case_modes,
        harmonics=p.harmonics, max_harmonics=p.max_harmonics, spin_softening=disc.spin_softening)


def parametric_rows(problem: stability.Parametric, p: ParametricSettings, amp: float,
                    speeds: np.ndarray) -> list[dict]:
    """The growth rates at one amplitude (Floquet checks at some speeds) and the region boundaries."""
    growth = np.array([problem.growth_rate(w, amp) if w > 0 else np.nan for w in speeds])
    check = set(np.linspace(1, speeds.size - 1, p.floquet_checks).astype(int)) if p.floquet_checks else set()
    rows = []
    for i, w in enumerate(speeds):
        fl = problem.floquet_rate(w, amp) if i in check and w > 0 else np.nan
        rows.append({"kind": p.kind, "amplitude": amp, "speed_rpm": float(grid_rpm(w)),
                     "excitation_hz": problem.excitation_order() * w / (2 * np.pi), "growth_rate_hb": growth[i],
                     "growth_rate_floquet": fl,
                     "unstable": bool(growth[i] > NEUTRAL_GROWTH_RATE) if np.isfinite(growth[i]) else False})
    for a, b, ga, gb in zip(speeds[:-1], speeds[1:], growth[:-1], growth[1:]):
        if np.isfinite(ga) and np.isfinite(gb) and (ga > NEUTRAL_GROWTH_RATE) != (gb > NEUTRAL_GROWTH_RATE):
            def h(w: float) -> float:
                return problem.growth_rate(w, amp) - NEUTRAL_GROWTH_RATE

            root = stability.boundaries(h, [a, b])
            if root:
                rows.append({"kind": p.kind, "amplitude": amp, "speed_rpm": root[0][0] / RPM, "excitation_hz": np.nan,
                             "growth_rate_hb": 0.0, "growth_rate_floquet": np.nan, "unstable": False})
    return rows


def parametric(job: Job, rotor: Rotor, disc: Discretisation, p: ParametricSettings) -> pd.DataFrame:
    """Principal regions of parametric instability for psi(t) = cos(q Omega t) (axial load, torque: the
    shaft model with rigid blades) or F_case = F_max cos(N_c Omega t) (one rotating blade)."""
    speeds = np.linspace(p.speed_rpm_min, p.speed_rpm_max, p.speed_points) * RPM
    problem = parametric_problem(rotor, disc, p)
    rows = [row for amp in p.amplitudes for row in parametric_rows(problem, p, amp, speeds)]
    df = pd.DataFrame(rows).sort_values(["amplitude", "speed_rpm"]).reset_index(drop=True)
    amp_unit = {"axial_load": "N", "torque": "N m", "case_load": "N"}[p.kind]
    job.table("parametric", df, units={"kind": "-", "amplitude": amp_unit, "speed_rpm": "rpm", "excitation_hz": "Hz",
                                       "growth_rate_hb": "1/s", "growth_rate_floquet": "1/s", "unstable": "-"},
              description="Parametric instability (Eqs. 39-41, 45): largest real part of the characteristic "
                          "exponents by harmonic balance (Hill's method, half harmonics, enough of them to cover "
                          "the highest retained mode), on the shaft model (rigid blades) reduced to "
                          "parametric.reduced_modes undamped modes, or one blade (case_load), with Floquet checks "
                          "(monodromy over one excitation period) at some speeds; rows with growth 0 and no "
                          "excitation frequency are region boundaries found by Brent's method.",
              extra={"order": p.order, "harmonics": p.harmonics})
    return df


def run(job: Job) -> None:
    """The stability stage: the map with its boundaries, the parametric regions, stability.rrd."""
    s = stability_settings_from(job.cfg)
    rotor = rotor_from(job.cfg)
    disc = replace(discretisation_from(job.cfg), blade_angles=s.blade_angles)
    complete = rub_case_from(job.cfg).tip_position == "complete"
    bar = Progress("stability", 3, "parts", fmt="{:.0f}")
    bar.advance("map and boundaries")
    data = stability_map(job, s, map_models(rotor, disc, s, complete), modal_settings_from(job.cfg).min_shaft_share)
    bar.advance("parametric regions (Floquet)")
    par = parametric(job, rotor, disc, s.parametric)
    bar.advance("recording")
    record(job, data, par)
    bar.close()
    log.info("stability: %d boundaries, %d unstable parametric points", data["boundaries"], int(par.unstable.sum()))
