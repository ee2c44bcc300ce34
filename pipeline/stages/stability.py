"""Stability-map stage (Section 6, Eqs. 38-45, Fig. 16): log-decrement maps over speed and one
parameter with tracked modes, root-found stability boundaries, parametric (Mathieu-Hill) regions
by harmonic balance with Floquet checks. Writes stability_map, boundaries, parametric Parquet
tables and stability.rrd."""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np
import pandas as pd
import rerun as rr
import rerun.blueprint as rrb

from solvers import stability
from solvers.blades import blade_forms, clamped_blade_stiffness
from solvers.params import Rotor
from solvers.system import LinearModel

from ..build import RPM, Discretisation, blade_basis_for, discretisation_from, grid_rpm, linear_model, rotor_from
from ..context import Job
from ..io.recording import recording, send_series

log = logging.getLogger(__name__)

PARAMETERS = ("internal_damping_ratio", "bearing_damping", "torque", "axial_load", "friction", "rub_stiffness")
PARAMETRIC_KINDS = ("axial_load", "torque", "case_load")
UNITS = {"internal_damping_ratio": "-", "bearing_damping": "N s/m", "torque": "N m", "axial_load": "N",
         "friction": "-", "rub_stiffness": "N/m"}


def rotor_with(rotor: Rotor, name: str, value: float) -> Rotor:
    """The rotor with one physical parameter set (bearing damping: cxx = cyy of every bearing but b1)."""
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


def model_for(rotor: Rotor, disc: Discretisation, cfg, name: str, value: float) -> LinearModel:
    model = linear_model(rotor_with(rotor, name, value), disc)
    s = cfg.stability
    if name == "friction":
        return stability.with_full_rub(model, float(s.rub_stiffness), value)
    if name == "rub_stiffness":
        return stability.with_full_rub(model, value, float(s.rub_friction))
    return model


def stability_map(job: Job, rotor: Rotor, disc: Discretisation) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    cfg = job.cfg
    s = cfg.stability
    name = s.parameter
    speeds = np.linspace(float(s.speed_rpm_min), float(s.speed_rpm_max), int(s.speed_points)) * RPM
    values = [float(v) for v in s.parameter_values]
    rows, brows, tracks = [], [], {}
    dmin = np.zeros((len(values), speeds.size))  # least log decrement of the damped modes (boundaries, rrd)
    for iv, value in enumerate(values):
        model = model_for(rotor, disc, cfg, name, value)
        tr = stability.track(lambda w, model=model: model, speeds, int(s.modes), float(cfg.modal.min_shaft_share))
        tracks[value] = tr
        dmin[iv] = tr.min_damped
        for i, w in enumerate(speeds):
            for k in range(tr.frequency.shape[1]):
                rows.append({"parameter": name, "value": value, "speed_rpm": float(grid_rpm(w)), "mode": k + 1,
                             "frequency_hz": tr.frequency[i, k], "real_part": tr.eigenvalues[i, k].real,
                             "log_decrement": tr.log_decrement[i, k], "whirl": tr.whirl[i, k],
                             "family": "forward" if tr.whirl[i, k] >= 0 else "backward",
                             "shaft_share": tr.shaft_share[i, k], "min_log_decrement": tr.min_all[i],
                             "min_log_decrement_damped": dmin[iv, i], "neutral_modes": int(tr.neutral[i])})

        def f(w: float, model=model) -> float:
            return stability.min_log_decrement(model, w, damped_only=True)

        for root, kind in stability.boundaries(f, speeds, dmin[iv]):
            brows.append({"parameter": name, "value": value, "axis": "speed", "speed_rpm": root / RPM,
                          "parameter_value": value, "kind": kind})
    # boundaries across the parameter at each speed
    if len(values) > 1:
        for i, w in enumerate(speeds):
            def g(v: float, w=w) -> float:
                return stability.min_log_decrement(model_for(rotor, disc, cfg, name, v), w, damped_only=True)

            for root, kind in stability.boundaries(g, values, dmin[:, i], xtol=1e-8):
                brows.append({"parameter": name, "value": root, "axis": "parameter", "speed_rpm": float(grid_rpm(w)),
                              "parameter_value": root, "kind": kind})
    df = pd.DataFrame(rows)
    bdf = pd.DataFrame(brows, columns=["parameter", "value", "axis", "speed_rpm", "parameter_value", "kind"])
    unit = UNITS[name]
    job.table("stability_map", df, units={"parameter": "-", "value": unit, "speed_rpm": "rpm", "mode": "-",
                                          "frequency_hz": "Hz", "real_part": "1/s", "log_decrement": "-",
                                          "whirl": "-", "family": "-", "shaft_share": "-",
                                          "min_log_decrement": "-", "min_log_decrement_damped": "-",
                                          "neutral_modes": "-"},
              description=f"Log decrement (Eq. 44) of the {int(s.modes)} lowest modes, tracked along speed by "
                          f"eigenvector matching, for each value of {name}; one row per grid point and mode; "
                          "min_log_decrement is the least over all modes; min_log_decrement_damped the least over "
                          "the modes that are not neutral (|delta| > 1e-8; 0 if all are), which the boundaries and "
                          "the recording's map use; neutral_modes counts the undamped ones (e.g. blade modes no "
                          "damping reaches).",
              extra={"parameter": name})
    job.table("boundaries", bdf, units={"parameter": "-", "value": unit, "axis": "-", "speed_rpm": "rpm",
                                        "parameter_value": unit, "kind": "-"},
              description="Stability boundaries (least log decrement of the damped modes = 0) located by Brent's "
                          "method between grid points, along speed for each parameter value and along the "
                          "parameter at each speed.")
    return df, bdf, {"speeds": speeds, "values": values, "dmin": dmin, "tracks": tracks}


def parametric(job: Job, rotor: Rotor, disc: Discretisation) -> pd.DataFrame:
    """Principal regions of parametric instability for psi(t) = cos(q Omega t) (axial load, torque: the
    shaft model with rigid blades) or F_case = F_max cos(N_c Omega t) (one rotating blade)."""
    p = job.cfg.stability.parametric
    kind = p.kind
    speeds = np.linspace(float(p.speed_rpm_min), float(p.speed_rpm_max), int(p.speed_points)) * RPM
    rows = []
    rigid = replace(disc, blades="rigid")
    model = linear_model(rotor, rigid)
    basis = stability.modal_reduction(model.mass, model.stiffness, int(p.reduced_modes))
    forms = blade_forms(rotor.blades, blade_basis_for(disc, rotor))

    def system(w: float, amp: float):
        """(M, C, K, B, nu) of the parametric problem at speed w [rad/s]."""
        if kind == "case_load":
            k = clamped_blade_stiffness(forms, w, 0.0, disc.spin_softening)
            return forms.mass, forms.damping, k, amp * forms.geometric, float(p.case_modes) * w
        m, c, k = model.matrices(w)
        pump = -amp * (model.axial_stiffness if kind == "axial_load" else model.torque_stiffness)
        return (*stability.project(basis, m, c, k, pump), float(p.order) * w)

    def rate(w: float, amp: float) -> float:
        m, c, k, b, nu = system(w, amp)
        h = min(max(stability.harmonics_needed(m, k, nu), int(p.harmonics)), int(p.max_harmonics))
        return stability.hill_growth_rate(m, c, k, b, nu, harmonics=h)

    for amp in [float(a) for a in p.amplitudes]:
        growth = np.array([rate(w, amp) if w > 0 else np.nan for w in speeds])
        growth = np.array(growth)
        check = set(np.linspace(1, speeds.size - 1, int(p.floquet_checks)).astype(int)) if p.floquet_checks else set()
        for i, w in enumerate(speeds):
            fl = stability.floquet_growth_rate(*system(w, amp)) if i in check and w > 0 else np.nan
            rows.append({"kind": kind, "amplitude": amp, "speed_rpm": float(grid_rpm(w)),
                         "excitation_hz": (float(p.case_modes) if kind == "case_load" else float(p.order)) * w
                         / (2 * np.pi), "growth_rate_hb": growth[i], "growth_rate_floquet": fl,
                         "unstable": bool(growth[i] > 1e-9) if np.isfinite(growth[i]) else False})
        for a, b, ga, gb in zip(speeds[:-1], speeds[1:], growth[:-1], growth[1:]):
            if np.isfinite(ga) and np.isfinite(gb) and (ga > 1e-9) != (gb > 1e-9):
                def h(w: float, amp=amp) -> float:
                    return rate(w, amp) - 1e-9

                root = stability.boundaries(h, [a, b])
                if root:
                    rows.append({"kind": kind, "amplitude": amp, "speed_rpm": root[0][0] / RPM,
                                 "excitation_hz": np.nan, "growth_rate_hb": 0.0, "growth_rate_floquet": np.nan,
                                 "unstable": False})
    df = pd.DataFrame(rows).sort_values(["amplitude", "speed_rpm"]).reset_index(drop=True)
    amp_unit = {"axial_load": "N", "torque": "N m", "case_load": "N"}[kind]
    job.table("parametric", df, units={"kind": "-", "amplitude": amp_unit, "speed_rpm": "rpm", "excitation_hz": "Hz",
                                       "growth_rate_hb": "1/s", "growth_rate_floquet": "1/s", "unstable": "-"},
              description="Parametric instability (Eqs. 39-41, 45): largest real part of the characteristic "
                          "exponents by harmonic balance (Hill's method, half harmonics, enough of them to cover "
                          "the highest retained mode), on the shaft model (rigid blades) reduced to "
                          "parametric.reduced_modes undamped modes, or one blade (case_load), with Floquet checks "
                          "(monodromy over one excitation period) at some speeds; rows with growth 0 and no "
                          "excitation frequency are region boundaries found by Brent's method.",
              extra={"order": float(p.order), "harmonics": int(p.harmonics)})
    return df


def record(job: Job, data: dict, par: pd.DataFrame) -> None:
    bp = rrb.Blueprint(rrb.Horizontal(
        rrb.Vertical(rrb.TensorView(origin="/map", name="Minimum log decrement (parameter x speed)"),
                     rrb.TimeSeriesView(origin="/parametric", name="Parametric growth rate [1/s]")),
        rrb.Vertical(rrb.TimeSeriesView(origin="/locus/frequency", name="Root locus: frequency [Hz]"),
                     rrb.TimeSeriesView(origin="/locus/log_decrement", name="Root locus: log decrement"))),
        collapse_panels=True)
    path = job.out_dir / "stability.rrd"
    with recording(path, "tiprub", job.recording_id, bp, job.meta) as rec:
        rec.log("map/min_log_decrement", rr.Tensor(data["dmin"], dim_names=["parameter", "speed"]), static=True)
        rpm = np.round(data["speeds"] / RPM).astype(int)
        for value, tr in data["tracks"].items():
            tag = f"{value:g}".replace(".", "p").replace("-", "m")
            send_series(rec, f"locus/frequency/value_{tag}", "speed_rpm", rpm, tr.frequency, sequence=True)
            send_series(rec, f"locus/log_decrement/value_{tag}", "speed_rpm", rpm, tr.log_decrement, sequence=True)
        for amp, g in par[par.excitation_hz.notna()].groupby("amplitude"):
            send_series(rec, f"parametric/amplitude_{amp:g}".replace(".", "p").replace("+", ""), "speed_rpm",
                        np.round(g.speed_rpm).astype(int), np.nan_to_num(g.growth_rate_hb.to_numpy()), sequence=True)
    job.written.append(path)


def run(job: Job) -> None:
    rotor = rotor_from(job.cfg)
    disc = replace(discretisation_from(job.cfg), blade_angles=job.cfg.stability.blade_angles)
    _, bdf, data = stability_map(job, rotor, disc)
    par = parametric(job, rotor, disc)
    record(job, data, par)
    log.info("stability: %d boundaries, %d unstable parametric points", len(bdf), int(par.unstable.sum()))
